//! The SQP's dense QP solver on any numbers: sizes, Hessian, gradient, rows and bounds decoded
//! from the bytes (NaN, infinities, huge and zero values among them). It ends Solved,
//! Infeasible or Failed, never panics; a Solved answer from finite data is finite and meets the
//! bounds. Solved again right after (warm-started from its own active set), still no panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use oxotica_solvers::dense_qp::{DenseQp, DenseQpStatus};

/// Numbers from bytes: mostly moderate values, with NaN, infinities, zero and extremes.
struct Numbers<'a>(std::slice::Iter<'a, u8>);

impl Numbers<'_> {
    fn byte(&mut self) -> u8 {
        self.0.next().copied().unwrap_or(0)
    }
    fn value(&mut self) -> f64 {
        match self.byte() {
            250 => f64::NAN,
            251 => f64::INFINITY,
            252 => f64::NEG_INFINITY,
            253 => 1e300,
            254 => -1e-300,
            255 => 0.0,
            b => (b as f64 - 125.0) / 25.0 * if self.byte() % 2 == 0 { 1.0 } else { 1e3 },
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut numbers = Numbers(data.iter());
    let n = 1 + (numbers.byte() % 10) as usize;
    let equalities = (numbers.byte() % 4) as usize;
    let inequalities = (numbers.byte() % 24) as usize;
    let mut qp = DenseQp::new(n);
    qp.resize(n, equalities, inequalities);
    let mut finite = true;
    let take = |numbers: &mut Numbers, finite: &mut bool| {
        let v = numbers.value();
        *finite &= v.is_finite();
        v
    };
    for r in 0..n {
        for c in 0..n {
            qp.hessian[(r, c)] = take(&mut numbers, &mut finite);
        }
    }
    for i in 0..n {
        qp.gradient[i] = take(&mut numbers, &mut finite);
        let (a, b) = (numbers.value(), numbers.value());
        qp.lower[i] = a.min(b);
        qp.upper[i] = a.max(b);
        finite &= !(a.is_nan() || b.is_nan());
    }
    for i in 0..equalities + inequalities {
        let row: Vec<f64> = (0..n).map(|_| take(&mut numbers, &mut finite)).collect();
        let b = take(&mut numbers, &mut finite);
        qp.set_row(i, &row, b);
    }
    let status = qp.solve();
    if status == DenseQpStatus::Solved && finite {
        for i in 0..n {
            let d = qp.solution[i];
            assert!(d.is_finite(), "solution {:?}", qp.solution);
            let slack = 1e-6 * (1.0 + d.abs());
            assert!(d >= qp.lower[i] - slack && d <= qp.upper[i] + slack, "bound {i}: {d} outside [{}, {}]", qp.lower[i], qp.upper[i]);
        }
    }
    let _ = qp.solve();
});
