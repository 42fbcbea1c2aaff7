//! The unscented Kalman filter on a [`StateSpace`]: the unscented forms of
//! the paper's prediction (Eqs. 13-14) and correction (Eqs. 15-17).
//!
//! Prediction: sigma points `X_i = retract(x, o_i)` from the offsets `o_i` of
//! the covariance's square root ([`SigmaWeights::offsets`]), propagated
//! through the model, `Y_i = f(X_i)`. Their mean is found on the space by
//! iterating `x <- retract(x, sum_i W_i^m difference(x, Y_i))` from the
//! propagated central point, and the covariance
//! `Sigma_- = sum_i W_i^c d_i d_i^T + Q` with `d_i = difference(x, Y_i)`
//! replaces `A Sigma A^T + Q` of Eq. 14.
//!
//! Correction: fresh sigma points around the prediction, `Z_i = h(X_i)`,
//! `z_hat = sum W_i^m Z_i`, `S = sum W_i^c (Z_i - z_hat)(Z_i - z_hat)^T + R`
//! (the `H Sigma H^T + R` of Eq. 15), `P_xz = sum W_i^c o_i (Z_i - z_hat)^T`
//! (the `Sigma H^T`), `K = P_xz S^{-1}` (Eq. 15),
//! `x_+ = retract(x_-, K (z - z_hat))` (Eq. 16) and
//! `Sigma_+ = Sigma_- - K S K^T` (Eq. 17: `(I - K H) Sigma = Sigma - K S K^T`).
//! Every covariance is symmetrised after it is formed and carried to the
//! tangent coordinates of the new mean ([`StateSpace::transport`]).

use nalgebra::{SMatrix, SVector};

use super::error::UkfError;
use super::state_space::StateSpace;
use super::unscented::{cholesky_lower, cholesky_solve, symmetrise, SigmaParams, SigmaWeights};

/// Innovation of one correction, for consistency checks (NIS).
#[derive(Clone, Debug, PartialEq)]
pub struct Innovation<const NZ: usize> {
    /// `z - z_hat`.
    pub residual: SVector<f64, NZ>,
    /// Its predicted covariance `S`.
    pub covariance: SMatrix<f64, NZ, NZ>,
}

impl<const NZ: usize> Innovation<NZ> {
    /// Normalised innovation squared `nu^T S^{-1} nu`.
    pub fn nis(&self) -> f64 {
        match crate::linalg::CholeskyFactor::new(&self.covariance) {
            Some(c) => self.residual.dot(&c.solve(&self.residual)),
            None => f64::NAN,
        }
    }
}

/// The predicted measurement of one correction before it is applied.
#[derive(Clone, Debug, PartialEq)]
pub struct MeasurementPrediction<const NT: usize, const NZ: usize> {
    /// `z - z_hat`.
    pub residual: SVector<f64, NZ>,
    /// Its covariance `S` (measurement noise included).
    pub covariance: SMatrix<f64, NZ, NZ>,
    /// Cross covariance `P_xz` of the state (tangent) and the measurement.
    pub cross_covariance: SMatrix<f64, NT, NZ>,
}

impl<const NT: usize, const NZ: usize> MeasurementPrediction<NT, NZ> {
    /// The innovation of component `i` in standard deviations,
    /// `|nu_i| / sqrt(S_ii)`.
    pub fn normalised(&self, i: usize) -> f64 {
        self.residual[i].abs() / self.covariance[(i, i)].sqrt()
    }
}

/// An unscented Kalman filter with mean `x` (`NP` numbers) on the space
/// `S` and covariance `P` in the `NT` tangent coordinates at `x`, with
/// `NS = 2 NT + 1` sigma points; everything on the stack.
#[derive(Clone, Debug)]
pub struct Ukf<S, const NP: usize, const NT: usize, const NS: usize> {
    pub space: S,
    params: SigmaParams,
    weights: SigmaWeights<NT, NS>,
    x: SVector<f64, NP>,
    p: SMatrix<f64, NT, NT>,
}

/// Iterations of the mean on a curved space; the second one already moves
/// the mean by the square of the first correction.
const MEAN_ITERATIONS: usize = 3;

/// The mean is accepted when its correction is below this fraction of the
/// spread of the points.
const MEAN_TOLERANCE: f64 = 1e-10;

impl<S: StateSpace<NP, NT>, const NP: usize, const NT: usize, const NS: usize> Ukf<S, NP, NT, NS> {
    /// Start from the mean `x0` with covariance `p0` (tangent coordinates at
    /// `x0`, symmetric positive definite).
    pub fn new(
        space: S,
        params: SigmaParams,
        x0: SVector<f64, NP>,
        p0: SMatrix<f64, NT, NT>,
    ) -> Result<Self, UkfError> {
        let weights = SigmaWeights::new(&params)?;
        let mut f = Self {
            space,
            params,
            weights,
            x: SVector::zeros(),
            p: SMatrix::zeros(),
        };
        f.set_state(x0, p0)?;
        Ok(f)
    }

    /// The sigma-point parameters.
    pub fn params(&self) -> &SigmaParams {
        &self.params
    }

    /// The weights in use.
    pub fn weights(&self) -> &SigmaWeights<NT, NS> {
        &self.weights
    }

    /// The mean.
    pub fn mean(&self) -> &SVector<f64, NP> {
        &self.x
    }

    /// The covariance in tangent coordinates at the mean.
    pub fn covariance(&self) -> &SMatrix<f64, NT, NT> {
        &self.p
    }

    /// Replace mean and covariance (e.g. to restore a saved state); the
    /// covariance must be symmetric positive definite.
    pub fn set_state(
        &mut self,
        x: SVector<f64, NP>,
        p: SMatrix<f64, NT, NT>,
    ) -> Result<(), UkfError> {
        if !x.iter().all(|v| v.is_finite()) {
            return Err(UkfError::NonFinite { what: "mean" });
        }
        if !p.iter().all(|v| v.is_finite()) {
            return Err(UkfError::NonFinite { what: "covariance" });
        }
        // Every covariance the filter forms is symmetrised.
        if (p - p.transpose()).amax() > 1e-12 * p.amax() {
            return Err(UkfError::NotSymmetric { what: "covariance" });
        }
        cholesky_lower(&p).ok_or(UkfError::NotPositiveDefinite { what: "covariance" })?;
        self.x = x;
        self.p = p;
        Ok(())
    }

    /// Sigma offsets (tangent, columns) and points of the current state.
    fn sigma_points(&self) -> Result<(SMatrix<f64, NT, NS>, [SVector<f64, NP>; NS]), UkfError> {
        let l = cholesky_lower(&self.p).ok_or(UkfError::NotPositiveDefinite {
            what: "state covariance",
        })?;
        let off = self.weights.offsets(&l);
        let mut pts = [self.x; NS];
        for (i, pt) in pts.iter_mut().enumerate().skip(1) {
            *pt = self.space.retract(&self.x, &off.column(i).into_owned())?;
        }
        Ok((off, pts))
    }

    /// Prediction (unscented Eqs. 13-14): propagate the sigma points by `f`
    /// and add the process noise `q` (tangent coordinates at the new mean).
    pub fn predict<F>(&mut self, mut f: F, q: &SMatrix<f64, NT, NT>) -> Result<(), UkfError>
    where
        F: FnMut(&SVector<f64, NP>) -> Result<SVector<f64, NP>, UkfError>,
    {
        self.predict_on(|_, x| f(x), q)
    }

    /// [`Ukf::predict`] with `f` also given the space, right after the
    /// sigma points were made on it (a space may keep by-products of the
    /// retraction the model can use).
    pub fn predict_on<F>(&mut self, mut f: F, q: &SMatrix<f64, NT, NT>) -> Result<(), UkfError>
    where
        F: FnMut(&S, &SVector<f64, NP>) -> Result<SVector<f64, NP>, UkfError>,
    {
        let (_, pts) = self.sigma_points()?;
        let mut ys = [SVector::<f64, NP>::zeros(); NS];
        for (y, x) in ys.iter_mut().zip(&pts) {
            *y = f(&self.space, x)?;
            if !y.iter().all(|v| v.is_finite()) {
                return Err(UkfError::NonFinite {
                    what: "propagated sigma point",
                });
            }
        }
        let (mean, ds, dm) = self.mean_of(&ys[0], &ys)?;
        let mut p = *q;
        for (d, &wc) in ds.iter().zip(&self.weights.wc) {
            let c = d - dm;
            p.ger(wc, &c, &c, 1.0);
        }
        symmetrise(&mut p);
        if !p.iter().all(|v| v.is_finite()) {
            return Err(UkfError::NonFinite {
                what: "predicted covariance",
            });
        }
        self.x = mean;
        self.p = p;
        Ok(())
    }

    /// Weighted mean of points on the space, with the tangent differences
    /// from it and their remaining weighted mean.
    #[allow(clippy::type_complexity)]
    fn mean_of(
        &self,
        start: &SVector<f64, NP>,
        ys: &[SVector<f64, NP>; NS],
    ) -> Result<(SVector<f64, NP>, [SVector<f64, NT>; NS], SVector<f64, NT>), UkfError> {
        let mut m = *start;
        let mut ds = self.space.differences(&m, ys);
        let mut dm = self.weighted_mean(&ds);
        for _ in 0..MEAN_ITERATIONS {
            let scale = ds.iter().map(|d| d.amax()).fold(0.0, f64::max);
            if dm.amax() <= MEAN_TOLERANCE * scale.max(f64::MIN_POSITIVE) {
                break;
            }
            m = self.space.retract(&m, &dm)?;
            ds = self.space.differences(&m, ys);
            dm = self.weighted_mean(&ds);
        }
        Ok((m, ds, dm))
    }

    fn weighted_mean(&self, ds: &[SVector<f64, NT>; NS]) -> SVector<f64, NT> {
        let mut s = SVector::<f64, NT>::zeros();
        for (d, &w) in ds.iter().zip(&self.weights.wm) {
            s.axpy(w, d, 1.0);
        }
        s
    }

    /// Correction (unscented Eqs. 15-17) with the measurement `z`, the
    /// measurement function `h` and the measurement noise covariance `r`.
    pub fn update<H, const NZ: usize>(
        &mut self,
        h: H,
        z: &SVector<f64, NZ>,
        r: &SMatrix<f64, NZ, NZ>,
    ) -> Result<Innovation<NZ>, UkfError>
    where
        H: FnMut(&SVector<f64, NP>) -> Result<SVector<f64, NZ>, UkfError>,
    {
        let mp = self.predict_measurement(h, z, r)?;
        self.correct(&mp, None)
    }

    /// The first half of the correction: the predicted measurement, the
    /// innovation `z - z_hat` and its covariance `S`, and the cross
    /// covariance `P_xz` (unscented Eq. 15), without changing the state.
    /// The caller may then gate the innovation before [`Ukf::correct`].
    pub fn predict_measurement<H, const NZ: usize>(
        &self,
        mut h: H,
        z: &SVector<f64, NZ>,
        r: &SMatrix<f64, NZ, NZ>,
    ) -> Result<MeasurementPrediction<NT, NZ>, UkfError>
    where
        H: FnMut(&SVector<f64, NP>) -> Result<SVector<f64, NZ>, UkfError>,
    {
        self.predict_measurement_on(|_, x| h(x), z, r)
    }

    /// [`Ukf::predict_measurement`] with `h` also given the space (see
    /// [`Ukf::predict_on`]).
    pub fn predict_measurement_on<H, const NZ: usize>(
        &self,
        mut h: H,
        z: &SVector<f64, NZ>,
        r: &SMatrix<f64, NZ, NZ>,
    ) -> Result<MeasurementPrediction<NT, NZ>, UkfError>
    where
        H: FnMut(&S, &SVector<f64, NP>) -> Result<SVector<f64, NZ>, UkfError>,
    {
        let (off, pts) = self.sigma_points()?;
        let mut zs = [SVector::<f64, NZ>::zeros(); NS];
        for (zi, x) in zs.iter_mut().zip(&pts) {
            *zi = h(&self.space, x)?;
            if !zi.iter().all(|v| v.is_finite()) {
                return Err(UkfError::NonFinite {
                    what: "predicted measurement",
                });
            }
        }
        let mut zm = SVector::<f64, NZ>::zeros();
        for (zi, &w) in zs.iter().zip(&self.weights.wm) {
            zm.axpy(w, zi, 1.0);
        }
        let mut s = *r;
        let mut pxz = SMatrix::<f64, NT, NZ>::zeros();
        for (i, (zi, &wc)) in zs.iter().zip(&self.weights.wc).enumerate() {
            let dz = zi - zm;
            s.ger(wc, &dz, &dz, 1.0);
            if i > 0 {
                pxz.ger(wc, &off.column(i), &dz, 1.0);
            }
        }
        symmetrise(&mut s);
        Ok(MeasurementPrediction {
            residual: z - zm,
            covariance: s,
            cross_covariance: pxz,
        })
    }

    /// The second half of the correction (Eqs. 15-17) with a measurement
    /// predicted by [`Ukf::predict_measurement`] at the current state.
    /// Components with `ignore[i]` set are left out exactly as if they had
    /// not been measured: their rows and columns of `S` become the
    /// identity, their columns of `P_xz` and their innovation zero, so the
    /// gain has zero columns for them and the other components are
    /// weighted as in the reduced update.
    pub fn correct<const NZ: usize>(
        &mut self,
        mp: &MeasurementPrediction<NT, NZ>,
        ignore: Option<&[bool; NZ]>,
    ) -> Result<Innovation<NZ>, UkfError> {
        let mut s = mp.covariance;
        let mut pxz = mp.cross_covariance;
        let mut nu = mp.residual;
        if let Some(ignore) = ignore {
            for (i, _) in ignore.iter().enumerate().filter(|(_, &x)| x) {
                s.row_mut(i).fill(0.0);
                s.column_mut(i).fill(0.0);
                s[(i, i)] = 1.0;
                pxz.column_mut(i).fill(0.0);
                nu[i] = 0.0;
            }
        }
        let l = cholesky_lower(&s).ok_or(UkfError::NotPositiveDefinite {
            what: "innovation covariance",
        })?;
        // K = P_xz S^{-1}, i.e. K^T = S^{-1} P_xz^T (Eq. 15).
        let k = cholesky_solve(&l, &pxz.transpose()).transpose();
        let dx = k * nu;
        let x_new = self.space.retract(&self.x, &dx)?;
        // Eq. 17 in the form Sigma - K S K^T = Sigma - K P_xz^T.
        let p = self.p - k * pxz.transpose();
        let mut p = self.space.transport(&self.x, &x_new, p);
        symmetrise(&mut p);
        if !p.iter().all(|v| v.is_finite()) {
            return Err(UkfError::NonFinite {
                what: "corrected covariance",
            });
        }
        self.x = x_new;
        self.p = p;
        Ok(Innovation {
            residual: nu,
            covariance: s,
        })
    }
}
