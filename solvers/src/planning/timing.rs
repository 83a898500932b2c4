//! A path in time: each straight segment between waypoints traversed rest to rest with a
//! trapezoidal speed profile under per-joint velocity and acceleration limits.
//!
//! Along a segment of length `L` with unit direction `u`, the path speed `s'` may reach at most
//! `v = min_j v_j / |u_j|` and change by at most `a = min_j a_j / |u_j|`: so every joint stays
//! within its limits. The profile accelerates at `a` to `v`, cruises, and brakes at `a` to
//! rest at the waypoint (`L >= v^2 / a`); a shorter segment never reaches `v` and is a triangle
//! (peak `sqrt(a L)`, time `2 sqrt(L / a)`). Stopping at every waypoint is what keeps a
//! simplified path's guarantee (each straight motion was checked), at the price of time: a
//! blended or time-optimal (TOPP-RA) profile along a smoothed path is the next step.

/// A trajectory sampled at a time step.
#[derive(Debug, Clone, PartialEq)]
pub struct TimedPath {
    /// Sample times, from 0 to `duration` (the last sample is at `duration`).
    pub times: Vec<f64>,
    pub states: Vec<Vec<f64>>,
    pub duration: f64,
}

/// Why a path cannot be timed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TimingError {
    #[error("{what}: {why}")]
    Limit { what: &'static str, why: String },
}

/// The time to traverse a segment of length `length` from rest to rest, path speed and
/// acceleration at most `speed` and `acceleration`.
fn segment_time(length: f64, speed: f64, acceleration: f64) -> f64 {
    if length * acceleration >= speed * speed {
        length / speed + speed / acceleration
    } else {
        2.0 * (length / acceleration).sqrt()
    }
}

/// The distance covered `t` into such a segment.
fn segment_distance(t: f64, length: f64, speed: f64, acceleration: f64) -> f64 {
    let total = segment_time(length, speed, acceleration);
    let peak = speed.min((acceleration * length).sqrt());
    let ramp = peak / acceleration;
    if t <= ramp {
        0.5 * acceleration * t * t
    } else if t <= total - ramp {
        0.5 * acceleration * ramp * ramp + peak * (t - ramp)
    } else {
        let left = (total - t).max(0.0);
        length - 0.5 * acceleration * left * left
    }
}

/// `path` timed rest to rest at every waypoint and sampled every `dt` seconds.
pub fn trapezoidal(
    path: &[Vec<f64>],
    velocity: &[f64],
    acceleration: &[f64],
    dt: f64,
) -> Result<TimedPath, TimingError> {
    let bad = |what, why: String| Err(TimingError::Limit { what, why });
    if !(dt.is_finite() && dt > 0.0) {
        return bad("time step", format!("must be positive, got {dt}"));
    }
    for (what, limits) in [("velocity limits", velocity), ("acceleration limits", acceleration)] {
        if let Some(v) = limits.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
            return bad(what, format!("must be positive and finite, got {v}"));
        }
    }
    let mut timed = TimedPath { times: Vec::new(), states: Vec::new(), duration: 0.0 };
    let Some(first) = path.first() else {
        return Ok(timed);
    };
    // Each segment's length, path speed and acceleration limits, and time.
    let segments: Vec<(f64, f64, f64, f64)> = path
        .windows(2)
        .map(|w| {
            let length = super::distance(&w[0], &w[1]);
            let share = |j: usize| if length > 0.0 { (w[1][j] - w[0][j]).abs() / length } else { 0.0 };
            let limit = |limits: &[f64]| {
                (0..w[0].len()).filter(|&j| share(j) > 0.0).map(|j| limits[j] / share(j)).fold(f64::INFINITY, f64::min)
            };
            let (speed, accel) = (limit(velocity), limit(acceleration));
            let time = if length > 0.0 { segment_time(length, speed, accel) } else { 0.0 };
            (length, speed, accel, time)
        })
        .collect();
    timed.duration = segments.iter().map(|s| s.3).sum();
    let samples = (timed.duration / dt).ceil() as usize;
    if samples > 10_000_000 {
        return bad("time step", format!("{samples} samples over {:.1} s: raise it", timed.duration));
    }
    let (mut segment, mut begun) = (0, 0.0);
    for k in 0..=samples {
        let t = (k as f64 * dt).min(timed.duration);
        while segment < segments.len() && t > begun + segments[segment].3 {
            begun += segments[segment].3;
            segment += 1;
        }
        let state = match segments.get(segment) {
            None => path.last().expect("a path").clone(),
            Some(&(length, speed, accel, _)) if length > 0.0 => {
                let f = segment_distance(t - begun, length, speed, accel) / length;
                let (a, b) = (&path[segment], &path[segment + 1]);
                a.iter().zip(b).map(|(x, y)| x + f * (y - x)).collect()
            }
            Some(_) => path[segment].clone(),
        };
        timed.times.push(t);
        timed.states.push(state);
    }
    if samples == 0 {
        timed.states[0] = first.clone();
    }
    Ok(timed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_hold_the_waypoints_are_reached_at_rest_and_one_segment_takes_its_formula() {
        let path = vec![vec![0.0, 0.0], vec![1.0, 0.5], vec![1.0, -1.0], vec![1.02, -1.0]];
        let (velocity, acceleration, dt) = ([1.0, 0.5], [2.0, 1.0], 1e-3);
        let timed = trapezoidal(&path, &velocity, &acceleration, dt).unwrap();
        assert_eq!(timed.states.first(), Some(&path[0]));
        assert_eq!(timed.states.last(), Some(&path[3]));
        // Speeds and accelerations by finite differences, within the limits.
        for k in 1..timed.states.len() {
            let h = timed.times[k] - timed.times[k - 1];
            if h < dt * 0.5 {
                continue; // the shortened last step
            }
            for j in 0..2 {
                let speed = (timed.states[k][j] - timed.states[k - 1][j]).abs() / h;
                assert!(speed <= velocity[j] * (1.0 + 1e-9) + 1e-9, "joint {j} at {}: {speed}", timed.times[k]);
                if k >= 2 && timed.times[k - 1] - timed.times[k - 2] > dt * 0.5 {
                    let before = (timed.states[k - 1][j] - timed.states[k - 2][j]) / h;
                    let now = (timed.states[k][j] - timed.states[k - 1][j]) / h;
                    assert!(
                        ((now - before) / h).abs() <= acceleration[j] * 1.001 + 1e-6,
                        "joint {j} at {}",
                        timed.times[k]
                    );
                }
            }
        }
        // The first segment alone: |u| = (2, 1)/sqrt(5), joint 1 binds the speed (0.5 / (1/sqrt 5))
        // and the acceleration (1 / (1/sqrt 5)); L = sqrt(1.25) >= v^2 / a: L / v + v / a.
        let one = trapezoidal(&path[..2], &velocity, &acceleration, dt).unwrap();
        let (length, v, a) = (1.25f64.sqrt(), 0.5 * 5f64.sqrt(), 5f64.sqrt());
        assert!((one.duration - (length / v + v / a)).abs() < 1e-12, "{}", one.duration);
        // The short last segment is a triangle: 2 sqrt(L / a) with a = 2.
        let short = trapezoidal(&path[2..], &velocity, &acceleration, dt).unwrap();
        assert!((short.duration - 2.0 * (0.02f64 / 2.0).sqrt()).abs() < 1e-12);
        // At every waypoint the motion is at rest: the samples around it barely move.
        let at = timed.times.iter().position(|&t| t >= one.duration).unwrap();
        let step = (0..2).map(|j| (timed.states[at + 1][j] - timed.states[at][j]).abs()).fold(0.0, f64::max);
        assert!(step < 1e-5, "{step}");
    }

    #[test]
    fn bad_limits_are_errors() {
        let path = vec![vec![0.0], vec![1.0]];
        assert!(trapezoidal(&path, &[0.0], &[1.0], 0.01).is_err());
        assert!(trapezoidal(&path, &[1.0], &[f64::INFINITY], 0.01).is_err());
        assert!(trapezoidal(&path, &[1.0], &[1.0], 0.0).is_err());
        assert!(trapezoidal(&path, &[1e-9], &[1.0], 1e-6).is_err(), "past the sample count");
    }
}
