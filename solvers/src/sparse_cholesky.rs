//! The Cholesky factorisation `A = L L^T` of a sparse symmetric positive-definite matrix given
//! by its upper triangle in compressed columns, for one pattern: set up once, then numeric
//! factorisations and solves in the same buffers (nothing allocates).
//!
//! Two forms, chosen per pattern:
//! - **Band** for the normal equations of a trajectory, where every entry lies within `kd` of
//!   the diagonal (`kd = 2n - 1` for `n` joints and a transition cost): `L` in LAPACK's lower
//!   band storage (column `j` holds `L_jj .. L_{j+kd, j}` contiguously) and the right-looking
//!   factorisation
//!   ```text
//!   L_jj = sqrt(A_jj),   L_ij = A_ij / L_jj,   A_ik -= L_ij L_kj   (j < k <= i <= j + kd)
//!   ```
//!   whose updates are short contiguous `axpy`s (zero multipliers skipped): no index work,
//!   `n kd^2 / 2` multiply-adds at most. It has no fill outside the band. The columns that
//!   reach the whole band go through kernels compiled per width (`kd + 1` up to 15), the same
//!   operations in the same order with the loops unrolled: 2.3x fewer instructions to
//!   factorise and 3.4x fewer to solve than the general loop at `kd = 7` (a 7-joint arm's
//!   trajectory: 352k -> 150k and 149k -> 44k at T = 100).
//! - **faer**'s sparse Cholesky (natural order, symbolic factorisation once) when the band would
//!   hold much more than the factor's true nonzeros (a row coupling distant steps).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// The band is used while it holds at most this many times the factor's nonzeros: its kernels
/// do a multiply-add in a fraction of faer's indexed update. (The posts trajectory's cost-only
/// normal equations at T = 100, a band of 5 600 for a factor of 1 414: the band's LM 30 %
/// fewer instructions in its solves than faer's.)
const BAND_OVERHEAD: usize = 4;

pub struct SparseCholesky {
    form: Form,
}

enum Form {
    Band(Band),
    Faer { symbolic: Box<SymbolicCholesky<usize>>, factor: Vec<f64>, memory: MemBuffer },
}

/// `L` in lower band storage: `L_{j + r, j}` at `values[j * (kd + 1) + r]`, `0 <= r <= kd`.
struct Band {
    n: usize,
    kd: usize,
    values: Vec<f64>,
    /// Where each entry of the input pattern lands in `values`.
    slot: Vec<usize>,
}

impl SparseCholesky {
    /// For the upper-triangle pattern `column_starts` / `row_indices` (rows ascending, the
    /// diagonal present in every column).
    pub fn new(column_starts: &[usize], row_indices: &[usize]) -> Result<Self, String> {
        let symbolic = symbolic_factor(column_starts, row_indices)?;
        let band = Band::new(column_starts, row_indices);
        if band.values.len() <= BAND_OVERHEAD * symbolic.len_val() {
            return Ok(SparseCholesky { form: Form::Band(band) });
        }
        Ok(SparseCholesky { form: faer_form(symbolic)? })
    }

    /// The faer form whatever the pattern (tests compare the two).
    pub fn faer(column_starts: &[usize], row_indices: &[usize]) -> Result<Self, String> {
        Ok(SparseCholesky { form: faer_form(symbolic_factor(column_starts, row_indices)?)? })
    }

    /// Whether the band form was chosen.
    pub fn is_band(&self) -> bool {
        matches!(self.form, Form::Band(_))
    }

    /// Factorises the matrix with `values` in the pattern; false when it is not positive
    /// definite.
    pub fn factorise(&mut self, column_starts: &[usize], row_indices: &[usize], values: &[f64]) -> bool {
        match &mut self.form {
            Form::Band(band) => band.factorise(values),
            Form::Faer { symbolic, factor, memory } => symbolic
                .factorize_numeric_llt(
                    factor,
                    SparseColMatRef::new(pattern(column_starts, row_indices), values),
                    Side::Upper,
                    LltRegularization::default(),
                    Par::Seq,
                    MemStack::new(memory),
                    Default::default(),
                )
                .is_ok(),
        }
    }

    /// Solves with the last factorisation, in place.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        match &mut self.form {
            Form::Band(band) => band.solve_in_place(rhs),
            Form::Faer { symbolic, factor, memory } => {
                let n = rhs.len();
                LltRef::new(symbolic, factor).solve_in_place_with_conj(
                    Conj::No,
                    MatMut::from_column_major_slice_mut(rhs, n, 1),
                    Par::Seq,
                    MemStack::new(memory),
                );
            }
        }
    }
}

fn pattern<'a>(column_starts: &'a [usize], row_indices: &'a [usize]) -> SymbolicSparseColMatRef<'a, usize> {
    let n = column_starts.len() - 1;
    SymbolicSparseColMatRef::new_checked(n, n, column_starts, None, row_indices)
}

fn symbolic_factor(column_starts: &[usize], row_indices: &[usize]) -> Result<SymbolicCholesky<usize>, String> {
    let params = CholeskySymbolicParams::default();
    factorize_symbolic_cholesky(pattern(column_starts, row_indices), Side::Upper, SymmetricOrdering::Identity, params)
        .map_err(|e| format!("the symbolic factorisation failed: {e:?}"))
}

fn faer_form(symbolic: SymbolicCholesky<usize>) -> Result<Form, String> {
    let scratch = symbolic
        .factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default())
        .or(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq));
    let memory = MemBuffer::try_new(scratch).map_err(|e| format!("no memory for the factorisation: {e:?}"))?;
    Ok(Form::Faer { factor: vec![0.0; symbolic.len_val()], symbolic: Box::new(symbolic), memory })
}

impl Band {
    fn new(column_starts: &[usize], row_indices: &[usize]) -> Self {
        let n = column_starts.len() - 1;
        let entries =
            || (0..n).flat_map(|j| row_indices[column_starts[j]..column_starts[j + 1]].iter().map(move |&i| (i, j)));
        // The upper entry (i, j), i <= j, is the lower one (j, i): column i, j - i below it.
        let kd = entries().map(|(i, j)| j - i).max().unwrap_or(0);
        let slot = entries().map(|(i, j)| i * (kd + 1) + (j - i)).collect();
        Band { n, kd, values: vec![0.0; n * (kd + 1)], slot }
    }

    fn factorise(&mut self, values: &[f64]) -> bool {
        self.values.fill(0.0);
        for (&slot, &v) in self.slot.iter().zip(values) {
            self.values[slot] += v;
        }
        // Columns before `full` reach the whole band: a kernel for their width where there is
        // one (the loops unrolled, no bounds checks), the general loop for the rest.
        let full = self.n.saturating_sub(self.kd);
        let done = match with_width!(self.kd + 1, factorise_full, &mut self.values, full) {
            Some(false) => return false,
            Some(true) => full,
            None => 0,
        };
        factorise_columns(&mut self.values, self.n, self.kd, done)
    }

    fn solve_in_place(&self, rhs: &mut [f64]) {
        // L y = b, then L^T x = y.
        let full = self.n.saturating_sub(self.kd);
        let done = with_width!(self.kd + 1, forward_full, &self.values, rhs, full).map_or(0, |_| full);
        forward_columns(&self.values, self.kd, rhs, done);
        backward_columns(&self.values, self.kd, rhs, done);
        with_width!(self.kd + 1, backward_full, &self.values, rhs, done);
    }
}

/// Calls `$kernel::<W>(args)` for the band width `W = kd + 1` when a kernel is compiled for it
/// (Some of its result), else None.
macro_rules! with_width {
    ($width:expr, $kernel:ident, $($arg:expr),*) => {
        match $width {
            2 => Some($kernel::<2>($($arg),*)),
            3 => Some($kernel::<3>($($arg),*)),
            4 => Some($kernel::<4>($($arg),*)),
            5 => Some($kernel::<5>($($arg),*)),
            6 => Some($kernel::<6>($($arg),*)),
            7 => Some($kernel::<7>($($arg),*)),
            8 => Some($kernel::<8>($($arg),*)),
            9 => Some($kernel::<9>($($arg),*)),
            10 => Some($kernel::<10>($($arg),*)),
            11 => Some($kernel::<11>($($arg),*)),
            12 => Some($kernel::<12>($($arg),*)),
            13 => Some($kernel::<13>($($arg),*)),
            14 => Some($kernel::<14>($($arg),*)),
            15 => Some($kernel::<15>($($arg),*)),
            _ => None,
        }
    };
}
use with_width;

/// The right-looking factorisation of columns `from..` (each reaching `min(kd, n - 1 - j)`
/// below the diagonal); false on a pivot that is not positive.
fn factorise_columns(values: &mut [f64], n: usize, kd: usize, from: usize) -> bool {
    let width = kd + 1;
    for j in from..n {
        let below = kd.min(n - 1 - j);
        // Column j is scaled, then the columns after it are updated from it.
        let (column, rest) = values[j * width..].split_at_mut(width);
        let d = column[0];
        if !(d.is_finite() && d > 0.0) {
            return false;
        }
        let d = d.sqrt();
        column[0] = d;
        for v in &mut column[1..=below] {
            *v /= d;
        }
        for k in 1..=below {
            let l_kj = column[k];
            if l_kj == 0.0 {
                continue;
            }
            let target = &mut rest[(k - 1) * width..(k - 1) * width + below - k + 1];
            for (t, &l_ij) in target.iter_mut().zip(&column[k..=below]) {
                *t -= l_ij * l_kj;
            }
        }
    }
    true
}

/// [`factorise_columns`] for the first `columns` columns, which reach the whole band of width
/// `W`: the same operations in the same order.
fn factorise_full<const W: usize>(values: &mut [f64], columns: usize) -> bool {
    let (chunks, _) = values.as_chunks_mut::<W>();
    for j in 0..columns {
        let [column, rest @ ..] = &mut chunks[j..j + W] else { unreachable!("columns <= n - kd") };
        let d = column[0];
        if !(d.is_finite() && d > 0.0) {
            return false;
        }
        let d = d.sqrt();
        column[0] = d;
        for v in &mut column[1..] {
            *v /= d;
        }
        for (k, target) in (1..W).zip(rest.iter_mut()) {
            let l_kj = column[k];
            if l_kj == 0.0 {
                continue;
            }
            for r in k..W {
                target[r - k] -= column[r] * l_kj;
            }
        }
    }
    true
}

/// `L y = b` over columns `from..`, `b` in `rhs`.
fn forward_columns(values: &[f64], kd: usize, rhs: &mut [f64], from: usize) {
    let (n, width) = (rhs.len(), kd + 1);
    for j in from..n {
        let below = kd.min(n - 1 - j);
        let column = &values[j * width..j * width + below + 1];
        rhs[j] /= column[0];
        let yj = rhs[j];
        for (y, &l) in rhs[j + 1..=j + below].iter_mut().zip(&column[1..]) {
            *y -= l * yj;
        }
    }
}

fn forward_full<const W: usize>(values: &[f64], rhs: &mut [f64], columns: usize) {
    let (chunks, _) = values.as_chunks::<W>();
    for (j, column) in chunks[..columns].iter().enumerate() {
        let window: &mut [f64; W] = (&mut rhs[j..j + W]).try_into().expect("W entries");
        window[0] /= column[0];
        let yj = window[0];
        for r in 1..W {
            window[r] -= column[r] * yj;
        }
    }
}

/// `L^T x = y` over columns `from..` (last to first), `y` in `rhs`.
fn backward_columns(values: &[f64], kd: usize, rhs: &mut [f64], from: usize) {
    let (n, width) = (rhs.len(), kd + 1);
    for j in (from..n).rev() {
        let below = kd.min(n - 1 - j);
        let column = &values[j * width..j * width + below + 1];
        let dot: f64 = rhs[j + 1..=j + below].iter().zip(&column[1..]).map(|(x, l)| x * l).sum();
        rhs[j] = (rhs[j] - dot) / column[0];
    }
}

fn backward_full<const W: usize>(values: &[f64], rhs: &mut [f64], columns: usize) {
    let (chunks, _) = values.as_chunks::<W>();
    for j in (0..columns).rev() {
        let column = &chunks[j];
        let window: &mut [f64; W] = (&mut rhs[j..j + W]).try_into().expect("W entries");
        let dot: f64 = window[1..].iter().zip(&column[1..]).map(|(x, l)| x * l).sum();
        window[0] = (window[0] - dot) / column[0];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng, rngs::StdRng};

    /// A random SPD matrix with the given upper pattern (each column's rows ascending, the
    /// diagonal last): the pattern, its values, and the dense matrix.
    fn random_spd(columns: &[Vec<usize>], rng: &mut StdRng) -> (Vec<usize>, Vec<usize>, Vec<f64>, Vec<Vec<f64>>) {
        let n = columns.len();
        let mut dense = vec![vec![0.0; n]; n];
        for (j, rows) in columns.iter().enumerate() {
            for &i in rows {
                let v = if i == j { n as f64 + rng.random::<f64>() } else { rng.random::<f64>() - 0.5 };
                dense[i][j] = v;
                dense[j][i] = v;
            }
        }
        let (mut starts, mut indices, mut values) = (vec![0], Vec::new(), Vec::new());
        for (j, rows) in columns.iter().enumerate() {
            for &i in rows {
                indices.push(i);
                values.push(dense[i][j]);
            }
            starts.push(indices.len());
        }
        (starts, indices, values, dense)
    }

    fn residual(dense: &[Vec<f64>], x: &[f64], b: &[f64]) -> f64 {
        dense
            .iter()
            .zip(b)
            .map(|(row, bi)| (row.iter().zip(x).map(|(a, v)| a * v).sum::<f64>() - bi).abs())
            .fold(0.0, f64::max)
    }

    fn solve(cholesky: &mut SparseCholesky, pattern: (&[usize], &[usize], &[f64]), b: &[f64]) -> Vec<f64> {
        assert!(cholesky.factorise(pattern.0, pattern.1, pattern.2));
        let mut x = b.to_vec();
        cholesky.solve_in_place(&mut x);
        x
    }

    #[test]
    fn a_block_band_goes_to_the_band_form_and_solves_as_faer_does() {
        let mut rng = StdRng::seed_from_u64(3);
        // Block-tridiagonal, 30 steps of 5, some in-band entries missing.
        let (steps, width) = (30usize, 5usize);
        let n = steps * width;
        let columns: Vec<Vec<usize>> = (0..n)
            .map(|j| {
                let lowest = (j / width).saturating_sub(1) * width;
                (lowest..=j).filter(|&i| i == j || (i * 7 + j * 3) % 4 != 0).collect()
            })
            .collect();
        let (starts, indices, values, dense) = random_spd(&columns, &mut rng);
        let b: Vec<f64> = (0..n).map(|_| rng.random::<f64>() - 0.5).collect();
        let mut band = SparseCholesky::new(&starts, &indices).unwrap();
        let mut faer = SparseCholesky::faer(&starts, &indices).unwrap();
        assert!(band.is_band() && !faer.is_band());
        let x = solve(&mut band, (&starts, &indices, &values), &b);
        let y = solve(&mut faer, (&starts, &indices, &values), &b);
        assert!(residual(&dense, &x, &b) < 1e-12, "{}", residual(&dense, &x, &b));
        let gap = x.iter().zip(&y).map(|(a, c)| (a - c).abs()).fold(0.0, f64::max);
        assert!(gap < 1e-12, "{gap}");
    }

    #[test]
    fn the_width_kernels_give_the_general_loops_factor_and_solution_bit_for_bit() {
        let mut rng = StdRng::seed_from_u64(5);
        for kd in 1usize..=17 {
            let n = 3 * kd + 7;
            // A full band, with some entries zero (the kernels skip zero multipliers as the
            // general loop does).
            let columns: Vec<Vec<usize>> = (0..n)
                .map(|j| (j.saturating_sub(kd)..=j).filter(|&i| i == j || (i + 2 * j) % 5 != 0).collect())
                .collect();
            let (starts, indices, values, _) = random_spd(&columns, &mut rng);
            let mut band = Band::new(&starts, &indices);
            assert_eq!(band.kd, kd);
            let mut general = Band::new(&starts, &indices);
            assert!(band.factorise(&values));
            for (&slot, &v) in general.slot.iter().zip(&values) {
                general.values[slot] += v;
            }
            assert!(factorise_columns(&mut general.values, n, kd, 0));
            assert_eq!(band.values, general.values, "kd {kd}: factor");
            let b: Vec<f64> = (0..n).map(|_| rng.random::<f64>() - 0.5).collect();
            let (mut x, mut y) = (b.clone(), b);
            band.solve_in_place(&mut x);
            forward_columns(&general.values, kd, &mut y, 0);
            backward_columns(&general.values, kd, &mut y, 0);
            assert_eq!(x, y, "kd {kd}: solution");
        }
    }

    #[test]
    fn a_row_coupling_distant_variables_goes_to_faer() {
        let mut rng = StdRng::seed_from_u64(4);
        // A diagonal whose last 10 variables are coupled to the first: the factor fills only
        // among those 10, the band would be the whole matrix.
        let n = 200;
        let columns: Vec<Vec<usize>> = (0..n).map(|j| if j + 10 >= n { vec![0, j] } else { vec![j] }).collect();
        let (starts, indices, values, dense) = random_spd(&columns, &mut rng);
        let mut cholesky = SparseCholesky::new(&starts, &indices).unwrap();
        assert!(!cholesky.is_band());
        let b: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let x = solve(&mut cholesky, (&starts, &indices, &values), &b);
        assert!(residual(&dense, &x, &b) < 1e-10);
    }

    #[test]
    fn an_indefinite_matrix_is_refused() {
        // [[1, 2], [2, 1]]: eigenvalues 3 and -1; [[3, 2], [2, 3]] is fine.
        let (starts, indices) = (vec![0, 1, 3], vec![0, 0, 1]);
        let mut cholesky = SparseCholesky::new(&starts, &indices).unwrap();
        assert!(cholesky.is_band());
        assert!(!cholesky.factorise(&starts, &indices, &[1.0, 2.0, 1.0]));
        assert!(!cholesky.factorise(&starts, &indices, &[f64::NAN, 2.0, 1.0]));
        assert!(cholesky.factorise(&starts, &indices, &[3.0, 2.0, 3.0]));
        let mut x = [5.0, 5.0];
        cholesky.solve_in_place(&mut x);
        assert!((x[0] - 1.0).abs() < 1e-12 && (x[1] - 1.0).abs() < 1e-12, "{x:?}");
    }
}
