//! Small dense linear algebra on column-major slices (nalgebra's `DMatrix` storage), in place
//! and without allocating: the Cholesky factor, solves and the inverse it gives, products.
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

/// `out = (L L^T)^-1` (column-major), column by column through [`solve_with_cholesky`].
pub fn invert_from_cholesky(l: &[f64], out: &mut [f64], n: usize) {
    for (c, column) in out.chunks_exact_mut(n.max(1)).take(n).enumerate() {
        column.fill(0.0);
        column[c] = 1.0;
        solve_with_cholesky(l, column, n);
    }
}

/// `out = alpha a b + beta out` for nalgebra matrices of any storage (views included),
/// column by column without packing: nalgebra's `gemm` of dynamic sizes goes through
/// matrixmultiply, which allocates its packing buffers on every call.
pub fn gemm<SA, SB, SO>(
    alpha: f64,
    a: &nalgebra::Matrix<f64, nalgebra::Dyn, nalgebra::Dyn, SA>,
    b: &nalgebra::Matrix<f64, nalgebra::Dyn, nalgebra::Dyn, SB>,
    beta: f64,
    out: &mut nalgebra::Matrix<f64, nalgebra::Dyn, nalgebra::Dyn, SO>,
) where
    SA: nalgebra::RawStorage<f64, nalgebra::Dyn, nalgebra::Dyn>,
    SB: nalgebra::RawStorage<f64, nalgebra::Dyn, nalgebra::Dyn>,
    SO: nalgebra::RawStorageMut<f64, nalgebra::Dyn, nalgebra::Dyn>,
{
    let (rows, inner, cols) = (a.nrows(), a.ncols(), b.ncols());
    assert!(b.nrows() == inner && out.nrows() == rows && out.ncols() == cols, "gemm: shapes do not match");
    if let (Some(a), Some(b), Some(out)) = (contiguous(a), contiguous(b), contiguous_mut(out)) {
        dense_gemm(alpha, a, b, beta, out, rows, inner);
        return;
    }
    for j in 0..cols {
        for i in 0..rows {
            out[(i, j)] *= beta;
        }
        for k in 0..inner {
            let factor = alpha * b[(k, j)];
            if factor != 0.0 {
                for i in 0..rows {
                    out[(i, j)] += a[(i, k)] * factor;
                }
            }
        }
    }
}

/// `out = alpha a b + beta out` on whole column-major matrices (`a`: `rows x inner`), with
/// AVX2 and FMA where the processor has them (checked at run time; the same loops otherwise).
fn dense_gemm(alpha: f64, a: &[f64], b: &[f64], beta: f64, out: &mut [f64], rows: usize, inner: usize) {
    if rows == 0 || inner == 0 {
        out.iter_mut().for_each(|o| *o *= beta);
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
        // SAFETY: the features the function is compiled for were just detected.
        unsafe { dense_gemm_fma(alpha, a, b, beta, out, rows, inner) };
        return;
    }
    dense_gemm_kernel::<false>(alpha, a, b, beta, out, rows, inner);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn dense_gemm_fma(alpha: f64, a: &[f64], b: &[f64], beta: f64, out: &mut [f64], rows: usize, inner: usize) {
    dense_gemm_kernel::<true>(alpha, a, b, beta, out, rows, inner);
}

/// `y + x f`, fused where the instruction exists (without it `mul_add` is a library call).
#[inline(always)]
fn madd<const FMA: bool>(x: f64, f: f64, y: f64) -> f64 {
    if FMA { x.mul_add(f, y) } else { y + x * f }
}

/// Two output columns at a time, so each column of `a` is read once for both: each output
/// column a sum of `a`'s columns, in slices the compiler vectorises.
#[inline(always)]
fn dense_gemm_kernel<const FMA: bool>(
    alpha: f64,
    a: &[f64],
    b: &[f64],
    beta: f64,
    out: &mut [f64],
    rows: usize,
    inner: usize,
) {
    let mut pairs = out.chunks_exact_mut(2 * rows).zip(b.chunks_exact(2 * inner));
    for (out_pair, b_pair) in &mut pairs {
        let (o0, o1) = out_pair.split_at_mut(rows);
        o0.iter_mut().chain(o1.iter_mut()).for_each(|o| *o *= beta);
        for (k, a_column) in a.chunks_exact(rows).enumerate() {
            let (f0, f1) = (alpha * b_pair[k], alpha * b_pair[inner + k]);
            for ((x, y0), y1) in a_column.iter().zip(o0.iter_mut()).zip(o1.iter_mut()) {
                *y0 = madd::<FMA>(*x, f0, *y0);
                *y1 = madd::<FMA>(*x, f1, *y1);
            }
        }
    }
    let columns = out.len() / rows;
    if columns % 2 == 1 {
        let o = &mut out[(columns - 1) * rows..];
        let b_column = &b[(columns - 1) * inner..];
        o.iter_mut().for_each(|v| *v *= beta);
        for (a_column, &bk) in a.chunks_exact(rows).zip(b_column) {
            let factor = alpha * bk;
            for (y, x) in o.iter_mut().zip(a_column) {
                *y = madd::<FMA>(*x, factor, *y);
            }
        }
    }
}

/// The column-major values of a matrix stored without gaps (a whole `DMatrix`, not a view of
/// some of its rows).
fn contiguous<S: nalgebra::RawStorage<f64, nalgebra::Dyn, nalgebra::Dyn>>(
    m: &nalgebra::Matrix<f64, nalgebra::Dyn, nalgebra::Dyn, S>,
) -> Option<&[f64]> {
    let (rows, cols) = (m.nrows(), m.ncols());
    let (row_stride, column_stride) = m.strides();
    // SAFETY: with unit row stride and a column stride of `rows`, the `rows * cols` values from
    // the first one are exactly the matrix's.
    (row_stride == 1 && (column_stride == rows || cols <= 1))
        .then(|| unsafe { std::slice::from_raw_parts(m.as_ptr(), rows * cols) })
}

fn contiguous_mut<S: nalgebra::RawStorageMut<f64, nalgebra::Dyn, nalgebra::Dyn>>(
    m: &mut nalgebra::Matrix<f64, nalgebra::Dyn, nalgebra::Dyn, S>,
) -> Option<&mut [f64]> {
    let (rows, cols) = (m.nrows(), m.ncols());
    let (row_stride, column_stride) = m.strides();
    // SAFETY: as in `contiguous`, and the borrow is unique.
    (row_stride == 1 && (column_stride == rows || cols <= 1))
        .then(|| unsafe { std::slice::from_raw_parts_mut(m.as_mut_ptr(), rows * cols) })
}

/// `a . b` with four running sums (the compiler keeps them in vector lanes: a plain fold's one
/// sum is a chain of dependent adds).
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    if a.len() < 8 {
        // A Jacobian's few rows: the plain loop, without the chunks' set-up.
        return a.iter().zip(b).map(|(x, y)| x * y).sum();
    }
    let (mut s, n) = ([0.0f64; 4], a.len().min(b.len()));
    let (a4, b4) = (a[..n].chunks_exact(4), b[..n].chunks_exact(4));
    let (a_rest, b_rest) = (a4.remainder(), b4.remainder());
    for (x, y) in a4.zip(b4) {
        for k in 0..4 {
            s[k] += x[k] * y[k];
        }
    }
    let rest: f64 = a_rest.iter().zip(b_rest).map(|(x, y)| x * y).sum();
    (s[0] + s[2]) + (s[1] + s[3]) + rest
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
        gemm(-1.0, &a, &inverse, 0.0, &mut product);
        assert!((product + DMatrix::identity(5, 5)).abs().max() < 1e-12);
        let mut by_gemm = DMatrix::from_element(5, 5, 1.0);
        gemm(2.0, &a, &inverse, -1.0, &mut by_gemm);
        assert!((by_gemm - DMatrix::identity(5, 5) * 2.0 + DMatrix::from_element(5, 5, 1.0)).abs().max() < 1e-12);
        // Views (rows of a taller matrix) go the general way, to the same answer.
        let tall = DMatrix::from_fn(7, 5, |i, j| (i * 5 + j) as f64 * 0.1);
        let mut into_view = DMatrix::zeros(9, 5);
        gemm(1.0, &tall.rows(1, 5), &inverse, 0.0, &mut into_view.rows_mut(2, 5));
        assert!((into_view.rows(2, 5) - tall.rows(1, 5) * &inverse).abs().max() < 1e-12);
        let mut indefinite = -a;
        assert_eq!(cholesky_in_place(indefinite.as_mut_slice(), 5), Err(0));
    }
}
