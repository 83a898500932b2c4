//! Property test: a number whose square overflows (beyond `LARGEST_MAGNITUDE`) is refused
//! wherever a parameter, goal or point is checked, like NaN; every moderate one is taken.

use oxotica_core::Goal;
use oxotica_core::params::{LARGEST_MAGNITUDE, finite, non_negative, point, positive};
use proptest::prelude::*;

/// Magnitudes spread over the whole exponent range, either sign.
fn any_magnitude() -> impl Strategy<Value = f64> {
    (-320.0f64..308.0, any::<bool>(), 1.0f64..9.99).prop_map(|(e, negative, m)| {
        let v = m * 10f64.powf(e.floor());
        if negative { -v } else { v }
    })
}

proptest! {
    #[test]
    fn every_check_refuses_what_squares_to_infinity_and_takes_the_rest(v in any_magnitude(), at in 0usize..3) {
        let moderate = v.abs() <= LARGEST_MAGNITUDE;
        let mut p = [0.1, 0.2, 0.3];
        p[at] = v;
        prop_assert_eq!(finite("offset", &p).is_ok(), moderate);
        prop_assert_eq!(point("offset", p).is_ok(), moderate);
        prop_assert_eq!(Goal::Values(&p).point().is_ok(), moderate);
        prop_assert_eq!(Goal::Values(&p).values(3).is_ok(), moderate);
        prop_assert_eq!(positive("radius", v.abs()).is_ok(), moderate && v != 0.0);
        prop_assert_eq!(non_negative("margin", v.abs()).is_ok(), moderate);
        if moderate {
            // What the checks let through has a finite square (a cost term).
            prop_assert!((v * v).is_finite());
        } else {
            let e = finite("offset", &p).unwrap_err();
            prop_assert_eq!(e.path, format!("offset[{at}]"));
        }
    }
}
