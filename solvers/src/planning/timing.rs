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

/// The minimum-jerk time law from rest to rest, `s(u) = 10 u^3 - 15 u^4 + 6 u^5` on `[0, 1]`:
/// zero speed and acceleration at both ends, peak speed [`SMOOTH_PEAK_SPEED`] times the mean.
pub fn smooth_time_law(u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    u * u * u * (10.0 + u * (-15.0 + 6.0 * u))
}

/// The minimum-jerk law's peak speed over its mean (at `u = 1/2`).
pub const SMOOTH_PEAK_SPEED: f64 = 1.875;

/// `path` sampled at `steps + 1` instants of equal time from rest to rest: sample `t` at arc
/// length `L s(t / steps)` ([`smooth_time_law`]), the first the path's start and the last its
/// end. Between waypoints a sample lies on the path; consecutive samples on two segments cut
/// the corner between them.
pub fn smooth_samples(path: &[Vec<f64>], steps: usize) -> Vec<Vec<f64>> {
    let Some(first) = path.first() else {
        return Vec::new();
    };
    let lengths: Vec<f64> = path.windows(2).map(|w| super::distance(&w[0], &w[1])).collect();
    let total: f64 = lengths.iter().sum();
    let (mut segment, mut before) = (0, 0.0);
    (0..=steps)
        .map(|t| {
            let s = total * smooth_time_law(t as f64 / steps.max(1) as f64);
            while segment + 1 < lengths.len() && s > before + lengths[segment] {
                before += lengths[segment];
                segment += 1;
            }
            match lengths.get(segment) {
                Some(&length) if length > 0.0 => {
                    let f = ((s - before) / length).clamp(0.0, 1.0);
                    let (a, b) = (&path[segment], &path[segment + 1]);
                    a.iter().zip(b).map(|(x, y)| x + f * (y - x)).collect()
                }
                Some(_) => path[segment + 1].clone(),
                None => first.clone(),
            }
        })
        .collect()
}

/// `path` sampled at `steps + 1` instants of equal time, at rest at every waypoint: segment `k`
/// gets a share of the steps in proportion to its time `max_j |dq_kj| / speeds_j` (at least
/// one, by largest remainders) and is traversed along [`smooth_time_law`]. Every motion
/// between consecutive samples lies on the path: none cuts a corner. `None` when there are
/// fewer steps than segments of non-zero length.
pub fn resting_samples(path: &[Vec<f64>], steps: usize, speeds: &[f64]) -> Option<Vec<Vec<f64>>> {
    let first = path.first()?;
    let segments: Vec<(&[f64], &[f64], f64)> = path
        .windows(2)
        .map(|w| {
            let time = (0..speeds.len()).map(|j| (w[1][j] - w[0][j]).abs() / speeds[j]).fold(0.0, f64::max);
            (w[0].as_slice(), w[1].as_slice(), time)
        })
        .filter(|&(_, _, time)| time > 0.0)
        .collect();
    if segments.is_empty() {
        return Some(vec![first.clone(); steps + 1]);
    }
    if steps < segments.len() {
        return None;
    }
    let steps_of = segment_steps(&segments.iter().map(|s| s.2).collect::<Vec<_>>(), steps);
    let mut samples = vec![first.clone()];
    for (&(a, b, _), &n) in segments.iter().zip(&steps_of) {
        for t in 1..=n {
            let f = smooth_time_law(t as f64 / n as f64);
            samples.push(a.iter().zip(b).map(|(x, y)| x + f * (y - x)).collect());
        }
    }
    Some(samples)
}

/// `steps` split among segments in proportion to `times`, each at least one (`steps >=
/// times.len()`): the floors of the shares, then a step at a time to the segment furthest
/// below its share (or from the one furthest above it, when the floors of one gave too many).
pub fn segment_steps(times: &[f64], steps: usize) -> Vec<usize> {
    let total: f64 = times.iter().sum();
    let exact: Vec<f64> = times.iter().map(|t| steps as f64 * t / total).collect();
    let mut out: Vec<usize> = exact.iter().map(|e| (e.floor() as usize).max(1)).collect();
    let below = |out: &[usize], k: usize| exact[k] - out[k] as f64;
    loop {
        let given: usize = out.iter().sum();
        if given < steps {
            let k = (0..out.len()).max_by(|&a, &b| below(&out, a).total_cmp(&below(&out, b))).expect("a segment");
            out[k] += 1;
        } else if given > steps {
            let k = (0..out.len())
                .filter(|&k| out[k] > 1)
                .min_by(|&a, &b| below(&out, a).total_cmp(&below(&out, b)))
                .expect("more steps than segments");
            out[k] -= 1;
        } else {
            return out;
        }
    }
}

/// The largest joint jerk of `states` sampled every `dt` seconds, by third differences, the
/// motion taken at rest before the first state and after the last (so a start or stop that
/// is not smooth counts too). 0 for fewer than two states.
pub fn peak_jerk(states: &[Vec<f64>], dt: f64) -> f64 {
    let (Some(first), Some(last)) = (states.first(), states.last()) else {
        return 0.0;
    };
    let padded: Vec<&[f64]> =
        [first, first, first].into_iter().chain(states).chain([last, last, last]).map(Vec::as_slice).collect();
    let mut peak = 0.0f64;
    for w in padded.windows(4) {
        for (((d, c), b), a) in w[3].iter().zip(w[2]).zip(w[1]).zip(w[0]) {
            peak = peak.max((d - 3.0 * c + 3.0 * b - a).abs());
        }
    }
    peak / (dt * dt * dt)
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

    #[test]
    fn peak_jerk_is_the_third_difference_from_rest_to_rest() {
        // x = t^3 / 6 sampled at dt: third differences are exactly dt^3 (jerk 1) inside; the
        // stop from full speed after the last sample is far harsher, and counts.
        let dt = 0.1;
        let states: Vec<Vec<f64>> = (0..20).map(|k| vec![(k as f64 * dt).powi(3) / 6.0]).collect();
        let (last, before) = (states[19][0], states[18][0]);
        let stop = (2.0 * last - 3.0 * before + states[17][0]).abs() / (dt * dt * dt);
        let jerk = peak_jerk(&states, dt);
        assert!((jerk - stop).abs() < 1e-9 * stop && stop > 100.0, "{jerk} vs {stop}");
        // A state held has none; a jump of one from rest to rest has third differences 1, -2, 1.
        assert_eq!(peak_jerk(&[vec![2.0], vec![2.0], vec![2.0]], dt), 0.0);
        let step = peak_jerk(&[vec![0.0], vec![1.0]], 0.5);
        assert!((step - 2.0 / 0.125).abs() < 1e-12, "{step}");
        assert_eq!(peak_jerk(&[], dt), 0.0);
    }

    #[test]
    fn smooth_samples_start_and_end_at_rest_on_the_path() {
        let path = vec![vec![0.0, 0.0], vec![1.0, 0.0], vec![1.0, 2.0]];
        let samples = smooth_samples(&path, 40);
        assert_eq!(samples.len(), 41);
        assert_eq!(samples[0], path[0]);
        assert!(samples[40].iter().zip(&path[2]).all(|(a, b)| (a - b).abs() < 1e-12));
        // Every sample on one of the two segments, in order along the path.
        let along = |x: &[f64]| if x[1] == 0.0 { x[0] } else { 1.0 + x[1] };
        for w in samples.windows(2) {
            assert!(w[0][1] == 0.0 || (w[0][0] - 1.0).abs() < 1e-12, "{w:?}");
            assert!(along(&w[1]) >= along(&w[0]) - 1e-12);
        }
        // At rest at both ends: the first and last steps are far shorter than the middle ones.
        let step = |t: usize| super::super::distance(&samples[t], &samples[t + 1]);
        assert!(step(0) < 1e-3 && step(39) < 1e-3 && step(20) > 0.1, "{} {} {}", step(0), step(39), step(20));
        // The peak step is the law's peak speed times the mean step.
        let peak = (0..40).map(step).fold(0.0, f64::max);
        assert!((peak / (3.0 / 40.0) - SMOOTH_PEAK_SPEED).abs() < 0.01, "{peak}");
        assert_eq!(smooth_time_law(0.5), 0.5);
    }

    #[test]
    fn resting_samples_stop_at_every_waypoint_and_never_leave_the_path() {
        let path = vec![vec![0.0, 0.0], vec![1.0, 0.0], vec![1.0, 3.0]];
        let samples = resting_samples(&path, 20, &[1.0, 1.0]).unwrap();
        assert_eq!(samples.len(), 21);
        // Steps in proportion to the times 1 and 3: 5 and 15, the corner a sample.
        assert_eq!(segment_steps(&[1.0, 3.0], 20), vec![5, 15]);
        assert_eq!(samples[5], path[1]);
        assert_eq!(samples[20], path[2]);
        for w in samples[..6].windows(2) {
            assert!(w[0][1] == 0.0 && w[1][1] == 0.0, "{w:?}");
        }
        for w in samples[5..].windows(2) {
            assert!(w[0][0] == 1.0 && w[1][0] == 1.0, "{w:?}");
        }
        // At rest at the corner: the steps either side of it are the shortest of their segments.
        let step = |t: usize| super::super::distance(&samples[t], &samples[t + 1]);
        assert!(step(4) < step(2) && step(5) < step(12), "{} {} {} {}", step(4), step(2), step(5), step(12));
        // Every segment gets a step; too few steps for the segments is refused.
        assert_eq!(segment_steps(&[1.0, 1000.0, 1.0], 3), vec![1, 1, 1]);
        assert_eq!(segment_steps(&[1.0, 1.0, 1.0], 10).iter().sum::<usize>(), 10);
        assert!(resting_samples(&path, 1, &[1.0, 1.0]).is_none());
    }
}
