//! The broad phase's lower bound skips exact queries and changes no row: CollisionDistance's
//! `cutoff` rows are the exact rows saturated at `margin - cutoff` (their Jacobian still
//! matches central differences; a cutoff not above the margin is refused naming the key), and
//! SelfCollision's culled hinge rows are the exact `max(0, margin - d)`.

use nalgebra::DMatrix;
use oxotica_core::testing::{TestEnvironment, check_jacobian, random_state};

mod support;
use support::{build_yaml, lwr, plugin};

const LINKS: &str = "links: [lwr_link_3, lwr_link_4, lwr_link_5, lwr_link_6, lwr_link_7, lwr_gripper]";

#[test]
fn a_cutoff_saturates_far_pairs_and_keeps_near_ones_exact() {
    let (margin, cutoff) = (0.05, 0.25);
    let mut exact = build_yaml(plugin("CollisionDistance"), &format!("{LINKS}\nmargin: {margin}")).unwrap();
    let mut cut =
        build_yaml(plugin("CollisionDistance"), &format!("{LINKS}\nmargin: {margin}\ncutoff: {cutoff}")).unwrap();
    let mut env = TestEnvironment::standard(lwr());
    env.setup(exact.as_mut()).unwrap();
    env.setup(cut.as_mut()).unwrap();
    let mut rng = rand::SeedableRng::seed_from_u64(5);
    let (mut phi_exact, mut phi_cut) = (Vec::new(), Vec::new());
    let (mut j_exact, mut j_cut) = (DMatrix::zeros(0, 7), DMatrix::zeros(0, 7));
    let (mut saturated, mut near) = (0, 0);
    for _ in 0..200 {
        let x = random_state(env.kinematics.robot(), &mut rng);
        env.evaluate(exact.as_mut(), &x, &mut phi_exact, Some(&mut j_exact));
        env.evaluate(cut.as_mut(), &x, &mut phi_cut, Some(&mut j_cut));
        for (row, (&e, &c)) in phi_exact.iter().zip(&phi_cut).enumerate() {
            assert!((c - e.max(margin - cutoff)).abs() < 1e-12, "row {row}: {c} vs exact {e}");
            if e < margin - cutoff {
                saturated += 1;
                assert!(j_cut.row(row).iter().all(|&v| v == 0.0), "a saturated row is flat");
            } else {
                near += 1;
                assert_eq!(j_cut.row(row), j_exact.row(row));
            }
        }
    }
    assert!(saturated > 1000 && near > 100, "{saturated} saturated, {near} near");
}

#[test]
fn the_cutoff_rows_match_central_differences() {
    let mut cut = build_yaml(plugin("CollisionDistance"), &format!("{LINKS}\nmargin: 0.05\ncutoff: 0.3")).unwrap();
    let report = check_jacobian(cut.as_mut(), lwr(), 300, 17).unwrap();
    assert!(report.passed(), "{report:?}");
}

#[test]
fn a_cutoff_must_be_above_the_margin() {
    for bad in ["0.05", "0.01", "-1", ".nan", ".inf"] {
        let error = build_yaml(plugin("CollisionDistance"), &format!("margin: 0.05\ncutoff: {bad}")).err().unwrap();
        assert_eq!(error.path, "cutoff", "{error}");
    }
}

#[test]
fn self_collision_culls_only_pairs_its_hinge_zeroes() {
    let margin = 0.05;
    let links =
        "links: [lwr_link_1, lwr_link_2, lwr_link_3, lwr_link_4, lwr_link_5, lwr_link_6, lwr_link_7, lwr_gripper]";
    let mut exact = build_yaml(plugin("SelfCollision"), &format!("{links}\nmargin: {margin}")).unwrap();
    let mut hinge = build_yaml(plugin("SelfCollision"), &format!("{links}\nmargin: {margin}\nhinge: true")).unwrap();
    let mut env = TestEnvironment::standard(lwr());
    env.setup(exact.as_mut()).unwrap();
    env.setup(hinge.as_mut()).unwrap();
    let mut rng = rand::SeedableRng::seed_from_u64(6);
    let (mut phi_exact, mut phi_hinge) = (Vec::new(), Vec::new());
    let (mut j_exact, mut j_hinge) = (DMatrix::zeros(0, 7), DMatrix::zeros(0, 7));
    let (mut clear, mut close) = (0, 0);
    for _ in 0..200 {
        let x = random_state(env.kinematics.robot(), &mut rng);
        env.evaluate(exact.as_mut(), &x, &mut phi_exact, Some(&mut j_exact));
        env.evaluate(hinge.as_mut(), &x, &mut phi_hinge, Some(&mut j_hinge));
        for (row, (&e, &h)) in phi_exact.iter().zip(&phi_hinge).enumerate() {
            assert_eq!(h, e.max(0.0), "row {row}");
            if e > 0.0 {
                close += 1;
                assert_eq!(j_hinge.row(row), j_exact.row(row));
            } else {
                clear += 1;
                assert!(j_hinge.row(row).iter().all(|&v| v == 0.0));
            }
        }
    }
    assert!(clear > 1000 && close > 10, "{clear} clear, {close} within the margin");
}
