//! The curvature AvoidLookAtSphere gives the SQP (`TaskMap::add_curvature`) against the
//! Hessian of its row by central differences of its analytic Jacobian, along the row's level
//! set (the directions `v` with `grad phi . v = 0`, the only ones the model claims: its radial
//! part is left out on purpose). There the model omits only `-2 p_perp . v^T (d^2 p_perp) v`,
//! the kinematics' own second derivative weighted by the point's distance from the axis, so with
//! the point 0.1 mm off the axis the two agree to that order.

use nalgebra::{DMatrix, Point3};
use oxotica_core::testing::{TestEnvironment, random_state};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

mod support;
use support::{build_yaml, lwr, plugin};

/// Row 0's Jacobian at `x` (one history point).
fn gradient(env: &mut TestEnvironment, map: &mut dyn oxotica_core::TaskMap, x: &[f64]) -> Vec<f64> {
    let (mut phi, mut jacobian) = (Vec::new(), DMatrix::zeros(0, 7));
    env.evaluate(map, x, &mut phi, Some(&mut jacobian));
    jacobian.row(0).iter().copied().collect()
}

#[test]
fn avoid_look_at_sphere_curvature_is_the_hessian_along_the_level_set() {
    let robot = lwr();
    let mut rng = StdRng::seed_from_u64(5);
    let (mut checked, mut largest) = (0, 0.0f64);
    for case in 0..40 {
        let mut env = TestEnvironment::new(robot.clone());
        let mut map = build_yaml(plugin("AvoidLookAtSphere"), "frame: lwr_spray_nozzle\nradius: 0.05").unwrap();
        env.setup(map.as_mut()).unwrap();
        let x = random_state(&robot, &mut rng);
        env.update(&x);
        // A point 0.1 mm off the approach axis, 0.3-0.8 m ahead.
        let frame = env.kinematics.frame_id("lwr_spray_nozzle").unwrap();
        let angle = rng.random::<f64>() * std::f64::consts::TAU;
        let ahead = 0.3 + 0.5 * rng.random::<f64>();
        let in_frame = Point3::new(1e-4 * angle.cos(), 1e-4 * angle.sin(), ahead);
        let point = env.kinematics.pose(frame) * in_frame;
        env.scene.history_mut().log(point);

        let a = gradient(&mut env, map.as_mut(), &x);
        let mut model = DMatrix::zeros(7, 7);
        let ctx = env.context();
        assert!(map.add_curvature(&ctx, &[1.0], &mut model), "AvoidLookAtSphere models its curvature");
        let h = 1e-6;
        let mut hessian = DMatrix::zeros(7, 7);
        for i in 0..7 {
            let (mut plus, mut minus) = (x.clone(), x.clone());
            plus[i] += h;
            minus[i] -= h;
            let (gp, gm) = (gradient(&mut env, map.as_mut(), &plus), gradient(&mut env, map.as_mut(), &minus));
            for k in 0..7 {
                hessian[(k, i)] = (gp[k] - gm[k]) / (2.0 * h);
            }
        }
        let hessian = (&hessian + hessian.transpose()) * 0.5;
        let norm_a: f64 = a.iter().map(|v| v * v).sum();
        for _ in 0..5 {
            // A random direction on the row's level set.
            let mut v: Vec<f64> = (0..7).map(|_| rng.random::<f64>() - 0.5).collect();
            let along: f64 = v.iter().zip(&a).map(|(v, a)| v * a).sum::<f64>() / norm_a.max(1e-300);
            v.iter_mut().zip(&a).for_each(|(v, a)| *v -= along * a);
            let v = nalgebra::DVector::from_vec(v).normalize();
            let (modelled, exact) = ((v.transpose() * &model * &v)[0], (v.transpose() * &hessian * &v)[0]);
            assert!(modelled <= 1e-12, "case {case}: the model bends phi down, got {modelled}");
            let error = (modelled - exact).abs();
            assert!(error <= 1e-3 * (1.0 + exact.abs()), "case {case}: model {modelled} vs exact {exact}");
            largest = largest.max(exact.abs());
            checked += 1;
        }
    }
    // The comparison is not between two zeros.
    assert!(checked == 200 && largest > 0.05, "{checked} directions, largest curvature {largest}");
}
