//! Robust losses on a cost task's residual, as Ceres applies them: on the block's squared norm
//! `s = |r|^2` (unweighted, in the map's units), the cost is `1/2 w f(s)` instead of `1/2 w s`.
//!
//! * `l2`: `f(s) = s`.
//! * `huber` (`delta`): `f(s) = s` for `s <= delta^2`, else `2 delta sqrt(s) - delta^2` (quadratic
//!   near the goal, linear in `|r|` beyond `delta`: a far goal pulls with a bounded force).
//! * `pseudo_huber` (`delta`): `f(s) = 2 delta^2 (sqrt(1 + s / delta^2) - 1)`, Huber made smooth.
//!
//! Derivatives through the map (`r(q)`, `J = dr/dq`, `g = J^T r`): gradient `w f'(s) g`,
//! Hessian `w (f'(s) J^T J + 2 f''(s) g g^T)`: exact in `r` (the Gauss-Newton part is only the
//! map's own curvature left out), and positive semi-definite for both losses, which are convex
//! in `r`: along `r` the curvature `f' + 2 s f''` is `0` (Huber, beyond `delta`) or
//! `(1 + s / delta^2)^(-3/2)` (pseudo-Huber), across it `f' > 0`.

use serde::Deserialize;

/// A loss on a residual's squared norm.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum RobustLoss {
    #[default]
    L2,
    Huber {
        delta: f64,
    },
    PseudoHuber {
        delta: f64,
    },
}

impl RobustLoss {
    /// `delta` must be a positive distance in the residual's units.
    pub fn check(&self) -> Result<(), String> {
        match *self {
            RobustLoss::L2 => Ok(()),
            RobustLoss::Huber { delta } | RobustLoss::PseudoHuber { delta } if delta.is_finite() && delta > 0.0 => {
                Ok(())
            }
            RobustLoss::Huber { delta } | RobustLoss::PseudoHuber { delta } => {
                Err(format!("delta must be a positive distance in the residual's units, got {delta}"))
            }
        }
    }

    /// `[f(s), f'(s), f''(s)]` at the squared norm `s >= 0`.
    pub fn evaluate(&self, s: f64) -> [f64; 3] {
        match *self {
            RobustLoss::L2 => [s, 1.0, 0.0],
            RobustLoss::Huber { delta } if s <= delta * delta => [s, 1.0, 0.0],
            RobustLoss::Huber { delta } => {
                let root = s.sqrt();
                [2.0 * delta * root - delta * delta, delta / root, -0.5 * delta / (s * root)]
            }
            RobustLoss::PseudoHuber { delta } => {
                let d2 = delta * delta;
                let b = 1.0 + s / d2;
                let root = b.sqrt();
                // 2 delta^2 (root - 1) without the cancellation near s = 0.
                [2.0 * s / (root + 1.0), 1.0 / root, -0.5 / (d2 * b * root)]
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::RobustLoss;

    #[test]
    fn derivatives_match_central_differences_on_both_sides_of_delta() {
        let losses = [RobustLoss::L2, RobustLoss::Huber { delta: 0.3 }, RobustLoss::PseudoHuber { delta: 0.3 }];
        let h = 1e-6;
        for loss in losses {
            for s in [1e-3, 0.05, 0.2, 0.5, 2.0, 30.0] {
                let [_, d1, d2] = loss.evaluate(s);
                let d1_numeric = (loss.evaluate(s + h)[0] - loss.evaluate(s - h)[0]) / (2.0 * h);
                let d2_numeric = (loss.evaluate(s + h)[1] - loss.evaluate(s - h)[1]) / (2.0 * h);
                assert!((d1 - d1_numeric).abs() < 1e-8, "{loss:?} f' at {s}: {d1} vs {d1_numeric}");
                assert!((d2 - d2_numeric).abs() < 1e-6, "{loss:?} f'' at {s}: {d2} vs {d2_numeric}");
            }
        }
    }

    #[test]
    fn huber_is_quadratic_inside_delta_and_linear_in_the_norm_beyond() {
        let huber = RobustLoss::Huber { delta: 0.5 };
        assert_eq!(huber.evaluate(0.16)[0], 0.16);
        // |r| = 2: 2 * 0.5 * 2 - 0.25; continuous at |r| = delta.
        assert!((huber.evaluate(4.0)[0] - 1.75).abs() < 1e-15);
        assert!((huber.evaluate(0.25 + 1e-12)[0] - 0.25).abs() < 1e-11);
        // Pseudo-Huber: ~s near 0, ~2 delta |r| far away.
        let pseudo = RobustLoss::PseudoHuber { delta: 0.5 };
        // 2 delta^2 (sqrt(1 + s / delta^2) - 1) = s - s^2 / (4 delta^2) + ...
        assert!((pseudo.evaluate(1e-6)[0] - (1e-6 - 1e-12)).abs() < 1e-17);
        assert!((pseudo.evaluate(1e4)[0] / (2.0 * 0.5 * 100.0) - 1.0).abs() < 1e-2);
        assert!(RobustLoss::Huber { delta: 0.0 }.check().is_err());
        assert!(RobustLoss::PseudoHuber { delta: f64::NAN }.check().is_err());
    }
}
