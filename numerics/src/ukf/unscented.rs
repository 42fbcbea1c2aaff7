//! Scaled sigma points and the unscented transform (Julier and Uhlmann
//! 2004, "Unscented filtering and nonlinear estimation", Proc. IEEE 92(3);
//! van der Merwe 2004, "Sigma-point Kalman filters for probabilistic
//! inference in dynamic state-space models", PhD thesis, OGI, sec. 3.2).
//!
//! For a tangent dimension `n` and the parameters `alpha`, `beta`, `kappa`:
//! `lambda = alpha^2 (n + kappa) - n`, the `2n + 1` points are the mean and
//! the mean moved by `+-sqrt(n + lambda)` times the columns of a square root
//! `L` of the covariance (`P = L L^T`), with weights
//! `W_0^m = lambda / (n + lambda)`, `W_0^c = W_0^m + 1 - alpha^2 + beta`,
//! `W_i^m = W_i^c = 1 / (2 (n + lambda))`.
//!
//! The transform replaces the linear propagation of the paper's Eqs. 13-14
//! and the covariances `H Sigma H^T`, `Sigma H^T` of Eq. 15.

use nalgebra::{SMatrix, SVector};

use super::error::UkfError;
use crate::linalg::cholesky::{factor_fixed, solve_fixed};

/// The scaling parameters of the sigma points.
///
/// Defaults `alpha = 1`, `beta = 2`, `kappa = 0`, so `lambda = 0`: the
/// central point has mean weight 0 and covariance weight 2, every other
/// point `1 / (2n)`, all non-negative, and the points lie at
/// `+-sqrt(n)` standard deviations (`sqrt(8) = 2.8` for the cable robot's
/// eight tangent dimensions). Non-negative covariance weights make every
/// predicted covariance a sum of positive semidefinite terms. A small
/// `alpha` (1e-3, van der Merwe's choice for very nonlinear problems) gives
/// `W_0 ~ 1 - n / alpha^2 = -8e6`: the mean is then a difference of huge
/// terms, which amplifies the round-off of the projection onto the
/// constraints by the same factor. `kappa = 3 - n = -5` (Julier and Uhlmann's
/// choice for Gaussian priors) makes `W_0^m = -5 / 3`, again negative.
/// `beta = 2` is optimal for Gaussian distributions.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SigmaParams {
    /// Spread of the points around the mean, `0 < alpha <= 1` typically.
    pub alpha: f64,
    /// Prior knowledge of the distribution (2 for a Gaussian).
    pub beta: f64,
    /// Secondary scaling, `n + kappa > 0`.
    pub kappa: f64,
}

impl Default for SigmaParams {
    fn default() -> Self {
        Self {
            alpha: 1.0,
            beta: 2.0,
            kappa: 0.0,
        }
    }
}

/// Weights and spread of the `NS = 2 NT + 1` sigma points of a tangent
/// dimension `NT`.
#[derive(Clone, Debug, PartialEq)]
pub struct SigmaWeights<const NT: usize, const NS: usize> {
    /// `lambda = alpha^2 (n + kappa) - n`.
    pub lambda: f64,
    /// `sqrt(n + lambda)`, the factor on the columns of `L`.
    pub gamma: f64,
    /// Mean weights, summing to 1.
    pub wm: [f64; NS],
    /// Covariance weights.
    pub wc: [f64; NS],
}

impl<const NT: usize, const NS: usize> SigmaWeights<NT, NS> {
    /// Weights for dimension `NT`; refuses parameters with `n + lambda <= 0`.
    pub fn new(p: &SigmaParams) -> Result<Self, UkfError> {
        const { assert!(NS == 2 * NT + 1, "NS = 2 NT + 1 sigma points") };
        if !(p.alpha.is_finite() && p.alpha > 0.0) {
            return Err(UkfError::InvalidSetting {
                name: "alpha",
                reason: format!("must be a positive finite number, got {}", p.alpha),
            });
        }
        if !p.beta.is_finite() {
            return Err(UkfError::InvalidSetting {
                name: "beta",
                reason: format!("must be finite, got {}", p.beta),
            });
        }
        let nf = NT as f64;
        if !(p.kappa.is_finite() && nf + p.kappa > 0.0) {
            return Err(UkfError::InvalidSetting {
                name: "kappa",
                reason: format!(
                    "n + kappa must be positive (n = {NT}), got kappa = {}",
                    p.kappa
                ),
            });
        }
        let lambda = p.alpha * p.alpha * (nf + p.kappa) - nf;
        let c = nf + lambda;
        let wi = 0.5 / c;
        let mut wm = [wi; NS];
        let mut wc = [wi; NS];
        wm[0] = lambda / c;
        wc[0] = lambda / c + 1.0 - p.alpha * p.alpha + p.beta;
        Ok(Self {
            lambda,
            gamma: c.sqrt(),
            wm,
            wc,
        })
    }

    /// Number of sigma points, `2 NT + 1`.
    pub fn count(&self) -> usize {
        NS
    }

    /// The sigma offsets `0, +gamma L_1, ..., +gamma L_n, -gamma L_1, ...`
    /// as the columns of an `NT x NS` matrix, from a lower triangular
    /// square root `L` of the covariance.
    pub fn offsets(&self, l: &SMatrix<f64, NT, NT>) -> SMatrix<f64, NT, NS> {
        let mut off = SMatrix::<f64, NT, NS>::zeros();
        for j in 0..NT {
            for i in j..NT {
                let v = self.gamma * l[(i, j)];
                off[(i, 1 + j)] = v;
                off[(i, 1 + NT + j)] = -v;
            }
        }
        off
    }
}

/// Symmetrise in place: `P <- (P + P^T) / 2`.
pub fn symmetrise<const N: usize>(p: &mut SMatrix<f64, N, N>) {
    for i in 0..N {
        for j in (i + 1)..N {
            let v = 0.5 * (p[(i, j)] + p[(j, i)]);
            p[(i, j)] = v;
            p[(j, i)] = v;
        }
    }
}

/// Lower triangular Cholesky factor of a symmetric positive definite
/// matrix (its lower triangle is read), or `None`: the operations of
/// [`crate::linalg::CholeskyFactor::new`] on stack storage
/// ([`factor_fixed`]); the filter factorises two covariances and one
/// innovation covariance per step.
#[inline]
pub fn cholesky_lower<const N: usize>(p: &SMatrix<f64, N, N>) -> Option<SMatrix<f64, N, N>> {
    let mut l = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        for i in j..N {
            l[(i, j)] = p[(i, j)];
        }
    }
    (factor_fixed(&mut l, 0) && l.iter().all(|v| v.is_finite())).then_some(l)
}

/// `(L L^T)^{-1} B` for the factor `L` of [`cholesky_lower`]: the
/// substitutions of [`crate::linalg::CholeskyFactor::solve`]
/// ([`solve_fixed`]).
#[inline]
pub fn cholesky_solve<const N: usize, const C: usize>(
    l: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, C>,
) -> SMatrix<f64, N, C> {
    let mut x = *b;
    solve_fixed(l, 0, &mut x);
    x
}

/// Moments from the unscented transform.
#[derive(Clone, Debug, PartialEq)]
pub struct Moments<const N: usize, const M: usize> {
    /// Mean of `f(x)`.
    pub mean: SVector<f64, M>,
    /// Covariance of `f(x)`.
    pub covariance: SMatrix<f64, M, M>,
    /// Cross covariance of `x` and `f(x)`.
    pub cross_covariance: SMatrix<f64, N, M>,
}

/// The unscented transform of `N(mean, cov)` through `f` in Euclidean
/// coordinates: mean and covariance of `f(x)` and the cross covariance of
/// `x` and `f(x)`, with `NS = 2 N + 1` sigma points.
pub fn unscented_transform<F, const N: usize, const M: usize, const NS: usize>(
    mean: &SVector<f64, N>,
    cov: &SMatrix<f64, N, N>,
    params: &SigmaParams,
    mut f: F,
) -> Result<Moments<N, M>, UkfError>
where
    F: FnMut(&SVector<f64, N>) -> SVector<f64, M>,
{
    let w = SigmaWeights::<N, NS>::new(params)?;
    let l = cholesky_lower(cov).ok_or(UkfError::NotPositiveDefinite {
        what: "input covariance",
    })?;
    let off = w.offsets(&l);
    let ys: [SVector<f64, M>; NS] = std::array::from_fn(|i| f(&(mean + off.column(i))));
    let mut ym = SVector::<f64, M>::zeros();
    for (y, &wm) in ys.iter().zip(&w.wm) {
        ym.axpy(wm, y, 1.0);
    }
    let mut pyy = SMatrix::<f64, M, M>::zeros();
    let mut pxy = SMatrix::<f64, N, M>::zeros();
    for (i, (y, &wc)) in ys.iter().zip(&w.wc).enumerate() {
        let dy = y - ym;
        pyy.ger(wc, &dy, &dy, 1.0);
        pxy.ger(wc, &off.column(i), &dy, 1.0);
    }
    symmetrise(&mut pyy);
    Ok(Moments {
        mean: ym,
        covariance: pyy,
        cross_covariance: pxy,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::CholeskyFactor;

    /// A symmetric positive definite 8 x 8 matrix with entries of very
    /// different sizes (as a covariance of positions and velocities).
    fn spd() -> SMatrix<f64, 8, 8> {
        let a = SMatrix::<f64, 8, 8>::from_fn(|i, j| {
            ((i * 7 + j * 3) as f64 * 0.37).sin() * 10f64.powi(i as i32 % 3 - 2)
        });
        a * a.transpose() + SMatrix::identity() * 1e-6
    }

    #[test]
    fn fixed_size_cholesky_equals_the_generic_one_bit_for_bit() {
        let p = spd();
        let generic = CholeskyFactor::new(&p).unwrap();
        let l = cholesky_lower(&p).unwrap();
        assert_eq!(&l, generic.l());
        assert!((l * l.transpose() - p).amax() <= 1e-14 * p.amax());
        let b = SMatrix::<f64, 8, 3>::from_fn(|i, j| (i as f64 - 2.5) * (j as f64 + 0.5));
        assert_eq!(cholesky_solve(&l, &b), generic.solve(&b));
        // Not positive definite, or not finite: refused as by the generic one.
        let mut bad = p;
        bad[(3, 3)] = -1.0;
        assert!(cholesky_lower(&bad).is_none() && CholeskyFactor::new(&bad).is_none());
        bad[(3, 3)] = f64::NAN;
        assert!(cholesky_lower(&bad).is_none());
    }
}
