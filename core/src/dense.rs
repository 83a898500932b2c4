//! Small dense linear algebra on column-major slices (nalgebra's `DMatrix` storage), in place
//! and without allocating: the Cholesky factor, solves and the inverse it gives, a product.
//! For the few-by-few systems of the dynamics and of DDP's per-node steps, where a general
//! routine's set-up costs more than the arithmetic.

/// `L` with `L L^T = M` in the lower triangle of the column-major `n x n` slice `m` (the upper
/// triangle is left as it was); `Err(j)` when pivot `j` is not positive (left in `m[j, j]`).
pub fn cholesky_in_place(m: &mut [f64], n: usize) -> Result<(), usize> {
    for j in 0..n {
        let mut pivot = m[j * n + j];
        for k in 0..j {
            pivot -= m[k * n + j] * m[k * n + j];
        }
        if pivot.is_nan() || pivot <= 0.0 {
            m[j * n + j] = pivot;
            return Err(j);
        }
        let diagonal = pivot.sqrt();
        m[j * n + j] = diagonal;
        for i in j + 1..n {
            let mut sum = m[j * n + i];
            for k in 0..j {
                sum -= m[k * n + i] * m[k * n + j];
            }
            m[j * n + i] = sum / diagonal;
        }
    }
    Ok(())
}

/// `out = (L L^T)^-1` (column-major), each column through `L y = e_c` and `L^T x = y`.
pub fn invert_from_cholesky(l: &[f64], out: &mut [f64], n: usize) {
    for c in 0..n {
        let column = &mut out[c * n..(c + 1) * n];
        column.fill(0.0);
        for i in c..n {
            let mut sum = if i == c { 1.0 } else { 0.0 };
            for k in c..i {
                sum -= l[k * n + i] * column[k];
            }
            column[i] = sum / l[i * n + i];
        }
        for i in (0..n).rev() {
            let mut sum = column[i];
            for k in i + 1..n {
                sum -= l[i * n + k] * column[k];
            }
            column[i] = sum / l[i * n + i];
        }
    }
}

/// `out = -a b` for column-major `n x n` slices.
pub fn negated_product(a: &[f64], b: &[f64], out: &mut [f64], n: usize) {
    for c in 0..n {
        let column = &mut out[c * n..(c + 1) * n];
        column.fill(0.0);
        for k in 0..n {
            let factor = -b[c * n + k];
            for (o, x) in column.iter_mut().zip(&a[k * n..(k + 1) * n]) {
                *o += x * factor;
            }
        }
    }
}

/// Solves `L L^T x = b` in place (`b` becomes `x`) with `l` from [`cholesky_in_place`].
pub fn solve_with_cholesky(l: &[f64], b: &mut [f64], n: usize) {
    for i in 0..n {
        let mut sum = b[i];
        for k in 0..i {
            sum -= l[k * n + i] * b[k];
        }
        b[i] = sum / l[i * n + i];
    }
    for i in (0..n).rev() {
        let mut sum = b[i];
        for k in i + 1..n {
            sum -= l[i * n + k] * b[k];
        }
        b[i] = sum / l[i * n + i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    #[test]
    fn the_factor_solves_and_inverts() {
        let a = DMatrix::from_fn(5, 5, |i, j| 1.0 / (1.0 + i as f64 + j as f64) + if i == j { 1.0 } else { 0.0 });
        let mut l = a.clone();
        cholesky_in_place(l.as_mut_slice(), 5).unwrap();
        let mut inverse = DMatrix::zeros(5, 5);
        invert_from_cholesky(l.as_slice(), inverse.as_mut_slice(), 5);
        assert!((&a * &inverse - DMatrix::identity(5, 5)).abs().max() < 1e-12);
        let mut x: Vec<f64> = (0..5).map(|i| i as f64 - 2.0).collect();
        let b = nalgebra::DVector::from_column_slice(&x);
        solve_with_cholesky(l.as_slice(), &mut x, 5);
        assert!((&a * nalgebra::DVector::from_column_slice(&x) - b).norm() < 1e-12);
        let mut product = DMatrix::zeros(5, 5);
        negated_product(a.as_slice(), inverse.as_slice(), product.as_mut_slice(), 5);
        assert!((product + DMatrix::identity(5, 5)).abs().max() < 1e-12);
        let mut indefinite = -a;
        assert_eq!(cholesky_in_place(indefinite.as_mut_slice(), 5), Err(0));
    }
}
