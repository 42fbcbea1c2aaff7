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

use nalgebra::{DMatrix, DVector};

use super::error::UkfError;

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
#[derive(Clone, Copy, Debug, PartialEq)]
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

/// Weights and spread of the `2n + 1` sigma points for one dimension.
#[derive(Clone, Debug, PartialEq)]
pub struct SigmaWeights {
    /// Tangent dimension `n`.
    pub n: usize,
    /// `lambda = alpha^2 (n + kappa) - n`.
    pub lambda: f64,
    /// `sqrt(n + lambda)`, the factor on the columns of `L`.
    pub gamma: f64,
    /// Mean weights, `2n + 1` of them, summing to 1.
    pub wm: Vec<f64>,
    /// Covariance weights.
    pub wc: Vec<f64>,
}

impl SigmaWeights {
    /// Weights for dimension `n`; refuses parameters with `n + lambda <= 0`.
    pub fn new(n: usize, p: &SigmaParams) -> Result<Self, UkfError> {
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
        let nf = n as f64;
        if !(p.kappa.is_finite() && nf + p.kappa > 0.0) {
            return Err(UkfError::InvalidSetting {
                name: "kappa",
                reason: format!(
                    "n + kappa must be positive (n = {n}), got kappa = {}",
                    p.kappa
                ),
            });
        }
        let lambda = p.alpha * p.alpha * (nf + p.kappa) - nf;
        let c = nf + lambda;
        let wi = 0.5 / c;
        let mut wm = vec![wi; 2 * n + 1];
        let mut wc = vec![wi; 2 * n + 1];
        wm[0] = lambda / c;
        wc[0] = lambda / c + 1.0 - p.alpha * p.alpha + p.beta;
        Ok(Self {
            n,
            lambda,
            gamma: c.sqrt(),
            wm,
            wc,
        })
    }

    /// Number of sigma points, `2n + 1`.
    pub fn count(&self) -> usize {
        2 * self.n + 1
    }

    /// The sigma offsets `0, +gamma L_1, ..., +gamma L_n, -gamma L_1, ...`
    /// as the columns of an `n x (2n + 1)` matrix, from a lower triangular
    /// square root `L` of the covariance.
    pub fn offsets(&self, l: &DMatrix<f64>) -> DMatrix<f64> {
        let n = self.n;
        let mut off = DMatrix::zeros(n, 2 * n + 1);
        for j in 0..n {
            for i in j..n {
                let v = self.gamma * l[(i, j)];
                off[(i, 1 + j)] = v;
                off[(i, 1 + n + j)] = -v;
            }
        }
        off
    }
}

/// Symmetrise in place: `P <- (P + P^T) / 2`.
pub fn symmetrise(p: &mut DMatrix<f64>) {
    let n = p.nrows();
    for i in 0..n {
        for j in (i + 1)..n {
            let v = 0.5 * (p[(i, j)] + p[(j, i)]);
            p[(i, j)] = v;
            p[(j, i)] = v;
        }
    }
}

/// Lower triangular Cholesky factor of a symmetric positive definite
/// matrix, or `None`.
pub fn cholesky_lower(p: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    if !p.iter().all(|v| v.is_finite()) {
        return None;
    }
    p.clone().cholesky().map(|c| c.unpack())
}

/// Moments from the unscented transform.
#[derive(Clone, Debug, PartialEq)]
pub struct Moments {
    /// Mean of `f(x)`.
    pub mean: DVector<f64>,
    /// Covariance of `f(x)`.
    pub covariance: DMatrix<f64>,
    /// Cross covariance of `x` and `f(x)`.
    pub cross_covariance: DMatrix<f64>,
}

/// The unscented transform of `N(mean, cov)` through `f` in Euclidean
/// coordinates: mean and covariance of `f(x)` and the cross covariance of
/// `x` and `f(x)`.
pub fn unscented_transform<F>(
    mean: &DVector<f64>,
    cov: &DMatrix<f64>,
    params: &SigmaParams,
    mut f: F,
) -> Result<Moments, UkfError>
where
    F: FnMut(&DVector<f64>) -> DVector<f64>,
{
    let n = mean.len();
    let w = SigmaWeights::new(n, params)?;
    let l = cholesky_lower(cov).ok_or(UkfError::NotPositiveDefinite {
        what: "input covariance",
    })?;
    let off = w.offsets(&l);
    let ys: Vec<DVector<f64>> = (0..w.count()).map(|i| f(&(mean + off.column(i)))).collect();
    let m = ys[0].len();
    let mut ym = DVector::zeros(m);
    for (y, &wm) in ys.iter().zip(&w.wm) {
        ym.axpy(wm, y, 1.0);
    }
    let mut pyy = DMatrix::zeros(m, m);
    let mut pxy = DMatrix::zeros(n, m);
    for (i, (y, &wc)) in ys.iter().zip(&w.wc).enumerate() {
        let dy = y - &ym;
        pyy.ger(wc, &dy, &dy, 1.0);
        pxy.ger(wc, &off.column(i).into_owned(), &dy, 1.0);
    }
    symmetrise(&mut pyy);
    Ok(Moments {
        mean: ym,
        covariance: pyy,
        cross_covariance: pxy,
    })
}
