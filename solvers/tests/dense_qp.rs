//! The dense QP solver against the optimality (KKT) conditions, which for a positive definite
//! `H` single out the one minimum: random QPs with equalities, inequalities and bounds, warm
//! and cold, and the cases that must be refused.

use nalgebra::DMatrix;
use oxotica_solvers::dense_qp::{DenseQp, DenseQpStatus};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

/// A random QP: `H = M^T M + I/10`, rows through a random point `d0` that meets them all
/// (`b_i = a_i^T d0 + slack`, slack 0 for equalities), bounds around `d0` (some infinite).
fn random_qp(rng: &mut StdRng, qp: &mut DenseQp, n: usize, equalities: usize, inequalities: usize) {
    qp.resize(n, equalities, inequalities);
    let m = DMatrix::from_fn(n, n, |_, _| rng.random::<f64>() - 0.5);
    qp.hessian = m.transpose() * &m + DMatrix::identity(n, n) * 0.1;
    let d0: Vec<f64> = (0..n).map(|_| rng.random::<f64>() - 0.5).collect();
    for g in &mut qp.gradient {
        *g = 4.0 * (rng.random::<f64>() - 0.5);
    }
    for i in 0..equalities + inequalities {
        let a: Vec<f64> = (0..n).map(|_| rng.random::<f64>() - 0.5).collect();
        let slack = if i < equalities { 0.0 } else { 0.3 * rng.random::<f64>() };
        let b = a.iter().zip(&d0).map(|(a, d)| a * d).sum::<f64>() + slack;
        qp.set_row(i, &a, b);
    }
    for (i, &center) in d0.iter().enumerate() {
        qp.lower[i] = if rng.random::<f64>() < 0.2 { f64::NEG_INFINITY } else { center - 0.05 - rng.random::<f64>() };
        qp.upper[i] = if rng.random::<f64>() < 0.2 { f64::INFINITY } else { center + 0.05 + rng.random::<f64>() };
    }
}

/// Primal feasibility, non-negative multipliers, complementarity and stationarity
/// `H d + g + sum lambda_i a_i + mu_up - mu_low = 0`.
fn assert_kkt(qp: &DenseQp, equalities: usize, inequalities: usize, rows: &[(Vec<f64>, f64)], at: &str) {
    let n = qp.variables();
    let d = &qp.solution;
    let mut stationarity: Vec<f64> =
        (0..n).map(|i| (0..n).map(|k| qp.hessian[(i, k)] * d[k]).sum::<f64>() + qp.gradient[i]).collect();
    for (i, (a, b)) in rows.iter().enumerate() {
        let value = a.iter().zip(d).map(|(a, d)| a * d).sum::<f64>() - b;
        let lambda = qp.row_multipliers()[i];
        if i < equalities {
            assert!(value.abs() < 1e-9, "{at}: equality {i} off by {value}");
        } else {
            assert!(value < 1e-9, "{at}: inequality {i} violated by {value}");
            assert!(lambda >= 0.0, "{at}: inequality {i} multiplier {lambda}");
            assert!((lambda * value).abs() < 1e-9, "{at}: inequality {i}: multiplier {lambda} at slack {value}");
        }
        for k in 0..n {
            stationarity[k] += lambda * a[k];
        }
    }
    for i in 0..n {
        let (up, low) = (qp.bound_multipliers[i], qp.bound_multipliers[n + i]);
        assert!(d[i] <= qp.upper[i] + 1e-9 && d[i] >= qp.lower[i] - 1e-9, "{at}: bound {i}");
        assert!(up >= 0.0 && low >= 0.0, "{at}: bound multipliers {up}, {low}");
        let gap = |multiplier: f64, slack: f64| if multiplier == 0.0 { 0.0 } else { (multiplier * slack).abs() };
        assert!(
            gap(up, d[i] - qp.upper[i]) < 1e-9 && gap(low, qp.lower[i] - d[i]) < 1e-9,
            "{at}: bound {i} complementarity"
        );
        stationarity[i] += up - low;
    }
    let largest = stationarity.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(largest < 1e-8, "{at}: stationarity residual {largest}");
    assert!(equalities + inequalities == rows.len());
}

fn rows_of(qp: &mut DenseQp, count: usize) -> Vec<(Vec<f64>, f64)> {
    let n = qp.variables();
    let columns: Vec<Vec<f64>> = (0..n).map(|c| qp.column_mut(c).to_vec()).collect();
    let rhs = qp.rhs_mut().to_vec();
    (0..count).map(|i| ((0..n).map(|c| columns[c][i]).collect(), rhs[i])).collect()
}

#[test]
fn random_qps_end_at_their_kkt_point() {
    let mut rng = StdRng::seed_from_u64(7);
    let mut qp = DenseQp::new(1);
    let mut active_somewhere = 0;
    for case in 0..2000 {
        let n = 1 + case % 12;
        let equalities = rng.random_range(0..=n.min(3)).min(n - 1);
        let inequalities = rng.random_range(0..40);
        random_qp(&mut rng, &mut qp, n, equalities, inequalities);
        qp.cold_start();
        assert_eq!(qp.solve(), DenseQpStatus::Solved, "case {case}");
        let rows = rows_of(&mut qp, equalities + inequalities);
        assert_kkt(&qp, equalities, inequalities, &rows, &format!("case {case}"));
        active_somewhere += usize::from(qp.row_multipliers()[equalities..].iter().any(|&l| l > 0.0));
    }
    // The cases exercise the active-set logic, not just the unconstrained minimum.
    assert!(active_somewhere > 1000, "{active_somewhere} cases with an active inequality");
}

#[test]
fn a_warm_start_reaches_the_same_answer_in_fewer_steps() {
    let mut rng = StdRng::seed_from_u64(11);
    let mut qp = DenseQp::new(1);
    let (mut warm_iterations, mut cold_iterations) = (0, 0);
    for case in 0..300 {
        let n = 7;
        random_qp(&mut rng, &mut qp, n, 1, 60);
        qp.cold_start();
        assert_eq!(qp.solve(), DenseQpStatus::Solved);
        // A nearby QP (the next SQP iteration): the gradient moves a little.
        for g in &mut qp.gradient {
            *g += 0.01 * (rng.random::<f64>() - 0.5);
        }
        qp.warm_start = true;
        assert_eq!(qp.solve(), DenseQpStatus::Solved);
        let warm = qp.solution.clone();
        warm_iterations += qp.iterations;
        qp.warm_start = false;
        assert_eq!(qp.solve(), DenseQpStatus::Solved);
        cold_iterations += qp.iterations;
        let rows = rows_of(&mut qp, 61);
        assert_kkt(&qp, 1, 60, &rows, &format!("case {case}"));
        for (w, c) in warm.iter().zip(&qp.solution) {
            assert!((w - c).abs() < 1e-9, "case {case}: warm {w} cold {c}");
        }
    }
    assert!(warm_iterations <= cold_iterations, "warm {warm_iterations} vs cold {cold_iterations} steps");
}

#[test]
fn contradicting_rows_are_infeasible() {
    let mut qp = DenseQp::new(2);
    qp.resize(2, 0, 2);
    qp.hessian = DMatrix::identity(2, 2);
    // d_0 <= -1 and -d_0 <= -1 (d_0 >= 1).
    qp.set_row(0, &[1.0, 0.0], -1.0);
    qp.set_row(1, &[-1.0, 0.0], -1.0);
    assert_eq!(qp.solve(), DenseQpStatus::Infeasible);
    // A row against a bound.
    qp.resize(2, 0, 1);
    qp.hessian = DMatrix::identity(2, 2);
    qp.set_row(0, &[0.0, 1.0], -2.0);
    qp.lower[1] = -1.0;
    assert_eq!(qp.solve(), DenseQpStatus::Infeasible);
    // Two parallel equalities with different right-hand sides.
    qp.resize(2, 2, 0);
    qp.hessian = DMatrix::identity(2, 2);
    qp.set_row(0, &[1.0, 1.0], 1.0);
    qp.set_row(1, &[2.0, 2.0], 3.0);
    assert_eq!(qp.solve(), DenseQpStatus::Infeasible);
    // The same equality twice is consistent: kept once.
    qp.set_row(1, &[2.0, 2.0], 2.0);
    assert_eq!(qp.solve(), DenseQpStatus::Solved);
    assert!((qp.solution[0] - 0.5).abs() < 1e-12 && (qp.solution[1] - 0.5).abs() < 1e-12, "{:?}", qp.solution);
}

#[test]
fn a_hessian_that_is_not_positive_definite_is_refused() {
    let mut qp = DenseQp::new(2);
    qp.hessian = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
    assert_eq!(qp.solve(), DenseQpStatus::Failed);
    qp.hessian[(0, 0)] = f64::NAN;
    assert_eq!(qp.solve(), DenseQpStatus::Failed);
}

#[test]
fn both_qp_solvers_take_the_same_step_whichever_rows_are_selected() {
    use oxotica_solvers::clarabel_qp::ClarabelQp;
    use oxotica_solvers::subproblem::{QpBackend, QpMatrices, QpOutcome, Subproblem};
    let mut rng = StdRng::seed_from_u64(3);
    let (n, equalities, inequalities) = (5, 1, 12);
    let mut solved = 0;
    for case in 0..50 {
        let m = DMatrix::from_fn(n, n, |_, _| rng.random::<f64>() - 0.5);
        let hessian = m.transpose() * &m + DMatrix::identity(n, n) * 0.1;
        let gradient: Vec<f64> = (0..n).map(|_| 4.0 * (rng.random::<f64>() - 0.5)).collect();
        let equality_jacobian = DMatrix::from_fn(equalities, n, |_, _| rng.random::<f64>() - 0.5);
        let equality: Vec<f64> = (0..equalities).map(|_| 0.1 * (rng.random::<f64>() - 0.5)).collect();
        let inequality_jacobian = DMatrix::from_fn(inequalities, n, |_, _| rng.random::<f64>() - 0.5);
        // c_in > 0 at d = 0 for some rows: the QP must move to meet them.
        let inequality: Vec<f64> = (0..inequalities).map(|_| 0.3 * rng.random::<f64>() - 0.2).collect();
        let (lower, upper) = (vec![-1.0; n], vec![1.0; n]);
        // Every row in order, the rows reversed, and the first half.
        let orders: [Vec<usize>; 3] =
            [(0..inequalities).collect(), (0..inequalities).rev().collect(), (0..inequalities / 2).collect()];
        for selected in &orders {
            let sub = Subproblem {
                matrices: QpMatrices::Dense {
                    hessian: &hessian,
                    equality_jacobian: &equality_jacobian,
                    inequality_jacobian: &inequality_jacobian,
                },
                gradient: &gradient,
                equality: &equality,
                inequality: &inequality,
                selected,
                lower: &lower,
                upper: &upper,
            };
            let mut dense = QpBackend::Dense(Box::new(DenseQp::new(n)));
            let mut clarabel =
                QpBackend::Clarabel(Box::new(ClarabelQp::new(n, equalities, selected.len(), OPTIONS).unwrap()));
            let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
            let (mut la, mut lb) = (vec![0.0; equalities + inequalities], vec![0.0; equalities + inequalities]);
            let outcomes = (dense.solve(&sub, &mut a, &mut la), clarabel.solve(&sub, &mut b, &mut lb));
            assert_eq!(outcomes.0, outcomes.1, "case {case}: the two disagree on feasibility");
            if outcomes.0 != QpOutcome::Solved {
                continue;
            }
            solved += 1;
            for (x, y) in a.iter().zip(&b) {
                assert!((x - y).abs() < 1e-6, "case {case}, {} rows: dense {a:?} vs Clarabel {b:?}", selected.len());
            }
            for (x, y) in la.iter().zip(&lb) {
                assert!((x - y).abs() < 1e-5 * (1.0 + y.abs()), "case {case}: multipliers {la:?} vs {lb:?}");
            }
            if selected.len() == inequalities && selected.iter().enumerate().all(|(i, &r)| i == r) {
                // The same QP in compressed columns (a sparse problem's) gives the same answer.
                let (h, e, i) = (Csc::upper(&hessian), Csc::full(&equality_jacobian), Csc::full(&inequality_jacobian));
                let sparse = Subproblem {
                    matrices: QpMatrices::Sparse {
                        hessian: h.view(),
                        equality_jacobian: e.view(),
                        inequality_jacobian: i.view(),
                    },
                    ..sub
                };
                let mut qp = ClarabelQp::sparse(h.view(), e.view(), i.view(), selected, OPTIONS).unwrap();
                let (mut c, mut lc) = (vec![0.0; n], vec![0.0; equalities + inequalities]);
                assert_eq!(qp.solve(&sparse, &mut c, &mut lc), QpOutcome::Solved, "case {case}: sparse");
                for (x, y) in c.iter().zip(&b) {
                    assert!((x - y).abs() < 1e-7, "case {case}: sparse {c:?} vs dense Clarabel {b:?}");
                }
            }
        }
    }
    assert!(solved >= 60, "{solved} of 150 subproblems feasible");
}

/// A dense matrix in compressed columns (every entry kept), for the sparse QP path.
struct Csc {
    rows: usize,
    starts: Vec<usize>,
    indices: Vec<usize>,
    values: Vec<f64>,
}

impl Csc {
    fn from_columns(m: &DMatrix<f64>, rows_of: impl Fn(usize) -> std::ops::Range<usize>) -> Csc {
        let (mut starts, mut indices, mut values) = (vec![0], Vec::new(), Vec::new());
        for c in 0..m.ncols() {
            for r in rows_of(c) {
                indices.push(r);
                values.push(m[(r, c)]);
            }
            starts.push(indices.len());
        }
        Csc { rows: m.nrows(), starts, indices, values }
    }
    fn full(m: &DMatrix<f64>) -> Csc {
        Csc::from_columns(m, |_| 0..m.nrows())
    }
    /// The nonzero entries only (a banded pattern).
    fn nonzero(m: &DMatrix<f64>) -> Csc {
        Csc::from_entries(m, |r, c| m[(r, c)] != 0.0)
    }
    /// The nonzero upper triangle, the diagonal always (last in each column).
    fn nonzero_upper(m: &DMatrix<f64>) -> Csc {
        Csc::from_entries(m, |r, c| r == c || (r < c && m[(r, c)] != 0.0))
    }
    fn from_entries(m: &DMatrix<f64>, keep: impl Fn(usize, usize) -> bool) -> Csc {
        let (mut starts, mut indices, mut values) = (vec![0], Vec::new(), Vec::new());
        for c in 0..m.ncols() {
            for r in (0..m.nrows()).filter(|&r| keep(r, c)) {
                indices.push(r);
                values.push(m[(r, c)]);
            }
            starts.push(indices.len());
        }
        Csc { rows: m.nrows(), starts, indices, values }
    }
    fn upper(m: &DMatrix<f64>) -> Csc {
        Csc::from_columns(m, |c| 0..c + 1)
    }
    fn view(&self) -> oxotica_solvers::CscView<'_> {
        oxotica_solvers::CscView {
            rows: self.rows,
            columns: self.starts.len() - 1,
            column_starts: &self.starts,
            row_indices: &self.indices,
            values: &self.values,
        }
    }
}

#[test]
fn bounds_that_admit_nothing_are_infeasible_and_nan_ones_fail() {
    let mut qp = DenseQp::new(2);
    qp.hessian = DMatrix::identity(2, 2);
    for (lower, upper, expected) in [
        (1.0, 0.0, DenseQpStatus::Infeasible),
        (f64::NEG_INFINITY, f64::NEG_INFINITY, DenseQpStatus::Infeasible),
        (f64::INFINITY, f64::INFINITY, DenseQpStatus::Infeasible),
        (f64::NAN, 1.0, DenseQpStatus::Failed),
        (f64::NEG_INFINITY, f64::INFINITY, DenseQpStatus::Solved),
        (0.5, 0.5, DenseQpStatus::Solved),
    ] {
        qp.lower[1] = lower;
        qp.upper[1] = upper;
        assert_eq!(qp.solve(), expected, "bounds [{lower}, {upper}]");
    }
    assert_eq!(qp.solution[1], 0.5, "a bound that pins the variable holds it");
}

const OPTIONS: oxotica_solvers::clarabel_qp::ClarabelOptions = oxotica_solvers::clarabel_qp::ClarabelOptions {
    max_iter: 100,
    linear_solver: oxotica_solvers::clarabel_qp::ClarabelLinearSolver::Qdldl,
};

/// Our sparse interior point (trajectories' QPs) against the exact dense active-set solver on
/// random banded QPs: `H = J^T J + 0.1 I` with `J` touching two adjacent blocks a row, rows
/// touching one block or two, every row or every other one selected, the box binding in some
/// (the interior point first solves without it). Warm-started from its own multipliers, it
/// takes the same step in fewer iterations.
/// A banded QP in both forms, for the sparse interior point against the dense solver: `H =
/// J^T J + I/10` of a random cost Jacobian whose rows span two adjacent blocks, the box
/// `[-1, 1]`, no equality rows.
struct BandedQp {
    hessian: DMatrix<f64>,
    inequality_jacobian: DMatrix<f64>,
    inequality: Vec<f64>,
    gradient: Vec<f64>,
    bounds: (Vec<f64>, Vec<f64>),
    no_rows: DMatrix<f64>,
    /// `H`'s upper triangle, the (empty) equality and the inequality Jacobian, nonzeros only.
    csc: [Csc; 3],
}

impl BandedQp {
    /// `blocks` blocks of `width` variables; `rows` gives the inequality Jacobian, `values` the
    /// inequality values `c`, both drawn after `H` and before the gradient.
    fn new(
        rng: &mut StdRng,
        (blocks, width): (usize, usize),
        rows: impl FnOnce(&mut StdRng) -> DMatrix<f64>,
        values: impl FnOnce(&mut StdRng, usize) -> Vec<f64>,
    ) -> Self {
        let n = blocks * width;
        let j = DMatrix::from_fn(2 * n, n, |r, c| {
            let block = (r / 2) / width;
            if c / width == block || c / width == (block + 1).min(blocks - 1) { rng.random::<f64>() - 0.5 } else { 0.0 }
        });
        let hessian = j.transpose() * &j + DMatrix::identity(n, n) * 0.1;
        let inequality_jacobian = rows(rng);
        let inequality = values(rng, inequality_jacobian.nrows());
        let gradient: Vec<f64> = (0..n).map(|_| 2.0 * (rng.random::<f64>() - 0.5)).collect();
        let no_rows = DMatrix::zeros(0, n);
        let csc = [Csc::nonzero_upper(&hessian), Csc::nonzero(&no_rows), Csc::nonzero(&inequality_jacobian)];
        BandedQp {
            hessian,
            inequality_jacobian,
            inequality,
            gradient,
            bounds: (vec![-1.0; n], vec![1.0; n]),
            no_rows,
            csc,
        }
    }

    fn dense<'a>(&'a self, selected: &'a [usize]) -> oxotica_solvers::subproblem::Subproblem<'a> {
        oxotica_solvers::subproblem::Subproblem {
            matrices: oxotica_solvers::subproblem::QpMatrices::Dense {
                hessian: &self.hessian,
                equality_jacobian: &self.no_rows,
                inequality_jacobian: &self.inequality_jacobian,
            },
            gradient: &self.gradient,
            equality: &[],
            inequality: &self.inequality,
            selected,
            lower: &self.bounds.0,
            upper: &self.bounds.1,
        }
    }

    fn sparse<'a>(&'a self, selected: &'a [usize]) -> oxotica_solvers::subproblem::Subproblem<'a> {
        let [h, e, i] = &self.csc;
        oxotica_solvers::subproblem::Subproblem {
            matrices: oxotica_solvers::subproblem::QpMatrices::Sparse {
                hessian: h.view(),
                equality_jacobian: e.view(),
                inequality_jacobian: i.view(),
            },
            ..self.dense(selected)
        }
    }

    fn interior_point(&self) -> oxotica_solvers::sparse_qp::SparseIpQp {
        oxotica_solvers::sparse_qp::SparseIpQp::new(self.csc[0].view(), self.csc[2].view()).unwrap()
    }
}

/// The step and multipliers of two solvers agree.
fn assert_same_answer(expected: (&[f64], &[f64]), got: (&[f64], &[f64]), what: &str) {
    for (x, y) in expected.0.iter().zip(got.0) {
        assert!((x - y).abs() < 1e-6, "{what}: step {:?} vs {:?}", expected.0, got.0);
    }
    for (x, y) in expected.1.iter().zip(got.1) {
        assert!((x - y).abs() < 1e-5 * (1.0 + x.abs()), "{what}: multipliers {:?} vs {:?}", expected.1, got.1);
    }
}

#[test]
fn the_sparse_interior_point_takes_the_dense_solvers_step_on_banded_qps() {
    use oxotica_solvers::subproblem::{QpBackend, QpOutcome};
    let mut rng = StdRng::seed_from_u64(11);
    let (blocks, width) = (5, 3);
    let n = blocks * width;
    let mut solved = 0;
    let (mut cold_iterations, mut warm_iterations, mut boxed) = (0, 0, 0);
    for case in 0..40 {
        let inequalities = 2 * blocks;
        let qp = BandedQp::new(
            &mut rng,
            (blocks, width),
            |rng| {
                DMatrix::from_fn(inequalities, n, |r, c| {
                    let block = r / 2;
                    let span = if r % 2 == 0 { block..block + 1 } else { block..(block + 2).min(blocks) };
                    if span.contains(&(c / width)) { rng.random::<f64>() - 0.5 } else { 0.0 }
                })
            },
            |rng, m| (0..m).map(|_| 0.3 * rng.random::<f64>() - 0.2).collect(),
        );
        let mut interior = qp.interior_point();
        for selected in [(0..inequalities).collect::<Vec<_>>(), (0..inequalities).step_by(2).collect()] {
            let (dense, sparse) = (qp.dense(&selected), qp.sparse(&selected));
            let mut exact = QpBackend::Dense(Box::new(DenseQp::new(n)));
            let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
            let (mut la, mut lb) = (vec![0.0; inequalities], vec![0.0; inequalities]);
            let outcome = exact.solve(&dense, &mut a, &mut la);
            interior.warm_start = false;
            let ip = interior.solve(&sparse, &mut b, &mut lb);
            if outcome != QpOutcome::Solved {
                assert_ne!(ip, QpOutcome::Solved, "case {case}: the interior point solved an infeasible QP");
                continue;
            }
            assert_eq!(ip, QpOutcome::Solved, "case {case}, {} rows", selected.len());
            solved += 1;
            assert_same_answer((&a, &la), (&b, &lb), &format!("case {case}: dense vs interior point"));
            cold_iterations += interior.iterations;
            boxed += usize::from(a.iter().any(|v| (v.abs() - 1.0).abs() < 1e-9));
            interior.warm_start = true;
            let mut warm = vec![0.0; n];
            assert_eq!(interior.solve(&sparse, &mut warm, &mut lb), QpOutcome::Solved, "case {case}, warm");
            warm_iterations += interior.iterations;
            for (x, y) in a.iter().zip(&warm) {
                assert!((x - y).abs() < 1e-6, "case {case}: dense {a:?} vs warm interior point {warm:?}");
            }
        }
    }
    assert!(solved >= 40, "{solved} of 80 QPs feasible");
    assert!(warm_iterations < cold_iterations, "warm {warm_iterations} vs cold {cold_iterations} iterations");
    assert!(boxed >= 5, "only {boxed} QPs with the box binding");
}

/// The interior point from a working set: starting from no rows at all, it adds the rows its
/// steps violate until none is, and ends at the step the dense solver takes over every row.
#[test]
fn the_interior_point_from_a_working_set_takes_the_step_over_every_row() {
    use oxotica_solvers::subproblem::{QpBackend, QpOutcome};
    let mut rng = StdRng::seed_from_u64(12);
    let (blocks, width) = (8, 3);
    let n = blocks * width;
    let (mut solved, mut grew, mut smaller) = (0, 0, 0);
    for case in 0..40 {
        // Four rows a block, most far from binding (c well below 0), a few near or violated.
        let inequalities = 4 * blocks;
        let qp = BandedQp::new(
            &mut rng,
            (blocks, width),
            |rng| {
                DMatrix::from_fn(
                    inequalities,
                    n,
                    |r, c| if c / width == r / 4 { rng.random::<f64>() - 0.5 } else { 0.0 },
                )
            },
            |rng, m| (0..m).map(|_| if rng.random::<f64>() < 0.2 { 0.1 * rng.random::<f64>() } else { -0.3 }).collect(),
        );
        let every: Vec<usize> = (0..inequalities).collect();
        let (mut exact_step, mut exact_multipliers) = (vec![0.0; n], vec![0.0; inequalities]);
        let mut dense = QpBackend::Dense(Box::new(DenseQp::new(n)));
        if dense.solve(&qp.dense(&every), &mut exact_step, &mut exact_multipliers) != QpOutcome::Solved {
            continue;
        }
        let mut interior = qp.interior_point();
        let mut working = Vec::new();
        let (mut step, mut multipliers) = (vec![0.0; n], vec![0.0; inequalities]);
        let outcome = interior.solve_from_working_set(&qp.sparse(&every), &mut working, &mut step, &mut multipliers);
        assert_eq!(outcome, QpOutcome::Solved, "case {case}");
        solved += 1;
        let what = format!("case {case}: dense vs working set");
        assert_same_answer((&exact_step, &exact_multipliers), (&step, &multipliers), &what);
        assert!(working.windows(2).all(|w| w[0] < w[1]), "case {case}: the working set stays sorted");
        grew += usize::from(interior.rounds > 1);
        smaller += usize::from(working.len() < inequalities);
    }
    assert!(solved >= 30, "{solved} of 40 QPs feasible");
    assert!(grew >= 20, "only {grew} QPs needed a second round");
    assert!(smaller >= 20, "only {smaller} QPs ended on fewer rows than all");
}
