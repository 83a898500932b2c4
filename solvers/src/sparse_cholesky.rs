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
//!   `n kd^2 / 2` multiply-adds at most. It has no fill outside the band.
//! - **faer**'s sparse Cholesky (natural order, symbolic factorisation once) when the band would
//!   hold much more than the factor's true nonzeros (a row coupling distant steps).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// The band is used while it holds at most this many times the factor's nonzeros.
const BAND_OVERHEAD: usize = 2;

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
        let (n, width) = (self.n, self.kd + 1);
        for j in 0..n {
            let below = self.kd.min(n - 1 - j);
            // Column j is scaled, then the columns after it are updated from it.
            let (column, rest) = self.values[j * width..].split_at_mut(width);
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

    fn solve_in_place(&self, rhs: &mut [f64]) {
        let (n, width) = (self.n, self.kd + 1);
        // L y = b, then L^T x = y.
        for j in 0..n {
            let below = self.kd.min(n - 1 - j);
            let column = &self.values[j * width..j * width + below + 1];
            rhs[j] /= column[0];
            let yj = rhs[j];
            for (y, &l) in rhs[j + 1..=j + below].iter_mut().zip(&column[1..]) {
                *y -= l * yj;
            }
        }
        for j in (0..n).rev() {
            let below = self.kd.min(n - 1 - j);
            let column = &self.values[j * width..j * width + below + 1];
            let dot: f64 = rhs[j + 1..=j + below].iter().zip(&column[1..]).map(|(x, l)| x * l).sum();
            rhs[j] = (rhs[j] - dot) / column[0];
        }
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
