//! numpy at the boundary: arrays in (any numeric dtype, any strides: converted, copied where
//! the layout differs) checked for shape and finiteness with errors naming the argument, and
//! row-major arrays out.

use nalgebra::{Dim, Isometry3, Matrix, RawStorage};
use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArrayLike1, PyArrayLike2, PyArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

/// A float64 vector and matrix handed to Python.
pub type NpVector<'py> = Bound<'py, PyArray1<f64>>;
pub type NpMatrix<'py> = Bound<'py, PyArray2<f64>>;

/// A 1-D array of numbers of length `len` (when given), every value finite.
pub fn vector(obj: &Bound<'_, PyAny>, what: &str, len: Option<usize>) -> PyResult<Vec<f64>> {
    let values = vector_unchecked(obj, what)?;
    if let Some(len) = len
        && values.len() != len
    {
        return Err(PyValueError::new_err(format!("{what} has {} values, expected {len}", values.len())));
    }
    if let Some(i) = values.iter().position(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!("{what}[{i}] is not finite ({})", values[i])));
    }
    Ok(values)
}

/// The numbers of a 1-D array or sequence, whatever their count and values.
pub fn vector_unchecked(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    // A float64 array is read in place (any strides); anything else goes through numpy's
    // conversion (lists, integer arrays), which costs a microsecond more.
    let values: Vec<f64> = match obj.cast::<PyArray1<f64>>() {
        // SAFETY: read and copied at once with the GIL held, so no Python code can write to
        // the array meanwhile (this skips the borrow registry of `readonly`, ~0.3 us a call).
        Ok(array) => unsafe { array.as_array() }.iter().copied().collect(),
        Err(_) => {
            let array: PyArrayLike1<'_, f64, AllowTypeChange> = obj
                .extract()
                .map_err(|_| PyTypeError::new_err(format!("{what} must be a 1-D array or sequence of numbers")))?;
            array.as_array().iter().copied().collect()
        }
    };
    Ok(values)
}

/// A 2-D array of numbers with `cols` columns, every value finite: its rows.
pub fn rows(obj: &Bound<'_, PyAny>, what: &str, cols: usize) -> PyResult<Vec<Vec<f64>>> {
    let rows = rows_unchecked(obj, what, cols)?;
    for (i, row) in rows.iter().enumerate() {
        if let Some(j) = row.iter().position(|v| !v.is_finite()) {
            return Err(PyValueError::new_err(format!("{what}[{i}, {j}] is not finite ({})", row[j])));
        }
    }
    Ok(rows)
}

/// The rows of a 2-D array with `cols` columns, whatever their values.
pub fn rows_unchecked(obj: &Bound<'_, PyAny>, what: &str, cols: usize) -> PyResult<Vec<Vec<f64>>> {
    let array: PyArrayLike2<'_, f64, AllowTypeChange> = obj
        .extract()
        .map_err(|_| PyTypeError::new_err(format!("{what} must be a 2-D array of numbers (one row per state)")))?;
    let view = array.as_array();
    if view.ncols() != cols {
        return Err(PyValueError::new_err(format!("{what} has {} columns, expected {cols}", view.ncols())));
    }
    Ok(view.rows().into_iter().map(|r| r.iter().copied().collect()).collect())
}

/// A 4x4 homogeneous matrix, row-major.
pub fn pose_array<'py>(py: Python<'py>, pose: &Isometry3<f64>) -> Bound<'py, PyArray2<f64>> {
    matrix_array(py, &pose.to_homogeneous())
}

/// Any nalgebra matrix as a row-major numpy array (nalgebra is column-major: copied).
pub fn matrix_array<'py, R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    py: Python<'py>,
    m: &Matrix<f64, R, C, S>,
) -> Bound<'py, PyArray2<f64>> {
    let out = PyArray2::<f64>::zeros(py, [m.nrows(), m.ncols()], false);
    // SAFETY: the array was just created, C-contiguous, and no one else holds it yet.
    let data = unsafe { out.as_slice_mut() }.expect("a new array is contiguous");
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            data[i * m.ncols() + j] = m[(i, j)];
        }
    }
    out
}
