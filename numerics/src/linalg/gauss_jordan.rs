//! In-place inverse by Gauss-Jordan elimination with partial pivoting,
//! with `ln |det|` as a by-product, size-generic.
//!
//! The scaled sign iteration needs an inverse and `|det|` per step; one
//! elimination sweep gives both, about twice as fast as nalgebra's LU
//! followed by its inverse at the Hamiltonian's size (`16 x 16`). With
//! partial pivoting the computed inverse is as accurate as one from LU
//! (Higham, "Accuracy and Stability of Numerical Algorithms", 2nd ed.,
//! Sec. 14.4).

use nalgebra::{DefaultAllocator, OMatrix, OVector, U1};

use super::dims::{SquareAllocator, SquareDim};

/// Overwrite `m` with `m^{-1}` and return `ln |det m|`; `None` (with `m`
/// destroyed) if a pivot is zero or the result is not finite.
pub fn invert_in_place<D: SquareDim>(m: &mut OMatrix<f64, D, D>) -> Option<f64>
where
    DefaultAllocator: SquareAllocator<D>,
{
    let dim = m.shape_generic().0;
    let n = dim.value();
    let mut pivot_rows = OVector::<usize, D>::from_element_generic(dim, U1, 0);
    let mut column = OVector::<f64, D>::zeros_generic(dim, U1);
    let mut log_det = 0.0;
    for k in 0..n {
        let mut p = k;
        for i in k + 1..n {
            if m[(i, k)].abs() > m[(p, k)].abs() {
                p = i;
            }
        }
        let pivot = m[(p, k)];
        if pivot == 0.0 || !pivot.is_finite() {
            return None;
        }
        pivot_rows[k] = p;
        m.swap_rows(k, p);
        log_det += pivot.abs().ln();
        // Row k becomes row k of the inverse's factor: scale by 1/pivot,
        // with the identity's column k stored in place of column k.
        let inv = 1.0 / pivot;
        m[(k, k)] = 1.0;
        for j in 0..n {
            m[(k, j)] *= inv;
        }
        for i in 0..n {
            column[i] = if i == k { 0.0 } else { m[(i, k)] };
            if i != k {
                m[(i, k)] = 0.0;
            }
        }
        for j in 0..n {
            let mkj = m[(k, j)];
            if mkj != 0.0 {
                for i in 0..n {
                    m[(i, j)] -= column[i] * mkj;
                }
            }
        }
    }
    // Row interchanges of A are column interchanges of A^{-1}.
    for k in (0..n).rev() {
        m.swap_columns(k, pivot_rows[k]);
    }
    m.iter().all(|v| v.is_finite()).then_some(log_det)
}
