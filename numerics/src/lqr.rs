//! LQR designs for multibody systems in DAE form (paper "Feedback
//! Control", Eqs. 11-12 and 30), all returning a gain on the redundant state
//! `x = [y, y']` for the law `u = u_d - K (x - x_d)`:
//!
//! * [`maggi_lti`]: linearise Eq. 9 at a reference point, restrict it to
//!   the tangent coordinates `xi = T^T x` (`T = blockdiag(J, J)`,
//!   `J = Q_2`), solve the algebraic Riccati equation with the weights
//!   `T^T Q T`, map back `K = K_t T^T`;
//! * [`OnlineDesign`]: the same at every sample along a moving reference,
//!   with the tangent basis kept continuous and Newton-Kleinman warm-started
//!   from the previous sample's solution (the paper's real-time scheme);
//! * [`maggi_ltv`]: the same along a trajectory with the differential
//!   Riccati equation solved backwards, on a tangent basis kept continuous
//!   along the trajectory (`linearise::align_basis`); the basis' rate enters
//!   the tangent dynamics as `T'^T T`;
//! * [`descriptor_lti`]: Bender and Laub (1987) on the linearised DAE of
//!   Eq. 5, `E x' = A x + B u` with `x = [y, y', lambda]`.
//!
//! Sizes: the model's `NY`, `NC`, `NU`; `N = NY - NC`, `NX = 2 NY`,
//! `NT = 2 N`, `NW = NX + NU`, checked at compile time. The Riccati solvers
//! run on stack matrices of the tangent size `NT`.

use nalgebra::{Const, DMatrix, SMatrix, SVector};

use crate::linalg::CholeskyFactor;
use crate::linearise::{align_basis, linearise_dae, linearise_tangent, tangent_basis, tangent_map};
use crate::model::{check_sizes, MultibodyModel};
use crate::riccati::{self, CareOptions, RiccatiError};

/// Why a design failed.
#[derive(Clone, Debug, PartialEq)]
pub enum LqrError {
    /// The Riccati solver refused the problem.
    Riccati(RiccatiError),
    /// A trajectory with fewer than two points.
    ShortTrajectory,
}

impl std::fmt::Display for LqrError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LqrError::Riccati(e) => write!(f, "{e}"),
            LqrError::ShortTrajectory => write!(f, "the trajectory needs at least two points"),
        }
    }
}

impl std::error::Error for LqrError {}

impl From<RiccatiError> for LqrError {
    fn from(e: RiccatiError) -> Self {
        LqrError::Riccati(e)
    }
}

/// The Riccati equations of a tangent system with `NT` states and `NU`
/// inputs on stack matrices.
///
/// The solvers of [`crate::riccati`] are generic over nalgebra dimensions;
/// generic code over `const NT` could call them only under allocator bounds
/// that hide `SMatrix` arithmetic from the compiler. So the calls are made
/// for concrete sizes, listed once in [`riccati_sizes!`]; a model with other
/// sizes adds a pair there.
pub trait TangentRiccati<const NT: usize, const NU: usize> {
    /// The CARE, cold or (with `p0`) warm-started: gain, solution, whether
    /// it started warm, Newton steps.
    fn care(
        a: &SMatrix<f64, NT, NT>,
        b: &SMatrix<f64, NT, NU>,
        q: &SMatrix<f64, NT, NT>,
        r: &SMatrix<f64, NU, NU>,
        p0: Option<&SMatrix<f64, NT, NT>>,
    ) -> Result<CareOut<NT, NU>, RiccatiError>;

    /// One backward interval of the DRE (see [`riccati::dre_step_back`]).
    fn dre_step_back(
        a: &SMatrix<f64, NT, NT>,
        b: &SMatrix<f64, NT, NU>,
        q: &SMatrix<f64, NT, NT>,
        r: &CholeskyFactor<Const<NU>>,
        p_next: &SMatrix<f64, NT, NT>,
        dt: f64,
    ) -> Result<SMatrix<f64, NT, NT>, RiccatiError>;
}

/// Gain, solution, warm start, Newton steps of a CARE.
pub type CareOut<const NT: usize, const NU: usize> =
    (SMatrix<f64, NU, NT>, SMatrix<f64, NT, NT>, bool, usize);

/// The marker the tangent sizes `(NT, NU)` implement [`TangentRiccati`] on.
pub struct Sizes<const NT: usize, const NU: usize>;

macro_rules! riccati_sizes {
    ($(($nt:literal, $nu:literal)),* $(,)?) => {$(
        impl TangentRiccati<$nt, $nu> for Sizes<$nt, $nu> {
            fn care(
                a: &SMatrix<f64, $nt, $nt>,
                b: &SMatrix<f64, $nt, $nu>,
                q: &SMatrix<f64, $nt, $nt>,
                r: &SMatrix<f64, $nu, $nu>,
                p0: Option<&SMatrix<f64, $nt, $nt>>,
            ) -> Result<CareOut<$nt, $nu>, RiccatiError> {
                let sol = match p0 {
                    Some(p0) => riccati::care_warm(a, b, q, r, None, p0, &CareOptions::default())?,
                    None => riccati::care(a, b, q, r, None)?,
                };
                let warm = matches!(sol.start, riccati::CareStart::Warm);
                Ok((sol.k, sol.p, warm, sol.newton_steps))
            }

            fn dre_step_back(
                a: &SMatrix<f64, $nt, $nt>,
                b: &SMatrix<f64, $nt, $nu>,
                q: &SMatrix<f64, $nt, $nt>,
                r: &CholeskyFactor<Const<$nu>>,
                p_next: &SMatrix<f64, $nt, $nt>,
                dt: f64,
            ) -> Result<SMatrix<f64, $nt, $nt>, RiccatiError> {
                riccati::dre_step_back(a, b, q, r, p_next, dt, 1)
            }
        }
    )*};
}

// Tangent sizes 2 N of models with N = 1 .. 6 degrees of freedom, 1 to 4 inputs.
riccati_sizes!(
    (2, 1),
    (2, 2),
    (4, 1),
    (4, 2),
    (4, 3),
    (6, 1),
    (6, 2),
    (6, 3),
    (6, 4),
    (8, 1),
    (8, 2),
    (8, 3),
    (8, 4),
    (10, 2),
    (10, 3),
    (10, 4),
    (12, 2),
    (12, 3),
    (12, 4),
);

/// The tangent system and weight at a point, with its basis `J`.
struct TangentPoint<
    const NY: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NU: usize,
> {
    a: SMatrix<f64, NT, NT>,
    b: SMatrix<f64, NT, NU>,
    q: SMatrix<f64, NT, NT>,
    t: SMatrix<f64, NX, NT>,
    j: SMatrix<f64, NY, N>,
}

/// Linearise at `(y, y', u)` and restrict to the tangent basis `J`
/// (aligned with `j_ref` when given, so that gains and Riccati solutions of
/// neighbouring points are expressed in nearby coordinates).
#[allow(clippy::type_complexity)]
fn tangent_point<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
>(
    model: &M,
    y: &SVector<f64, NY>,
    yd: &SVector<f64, NY>,
    u: &SVector<f64, NU>,
    q: &SMatrix<f64, NX, NX>,
    j_ref: Option<&SMatrix<f64, NY, N>>,
) -> TangentPoint<NY, N, NX, NT, NU>
where
    M: MultibodyModel<NY, NC, NU>,
{
    const { check_sizes(NY, NC, N, NX, NT) };
    let j = tangent_basis::<M, NY, NC, NU, N>(model, y);
    let j = match j_ref {
        Some(r) => align_basis(&j, r),
        None => j,
    };
    let ts = linearise_tangent::<M, NY, NC, NU, N, NX, NT>(model, y, yd, u, &j);
    TangentPoint {
        a: ts.sys.a,
        b: ts.sys.b,
        q: ts.t.tr_mul(&(q * ts.t)),
        t: ts.t,
        j,
    }
}

/// LTI LQR on the Maggi/QR projection at the reference `(y, y')`, `u`.
#[allow(clippy::too_many_arguments)]
pub fn maggi_lti<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
>(
    model: &M,
    y: &SVector<f64, NY>,
    yd: &SVector<f64, NY>,
    u: &SVector<f64, NU>,
    q: &SMatrix<f64, NX, NX>,
    r: &SMatrix<f64, NU, NU>,
) -> Result<SMatrix<f64, NU, NX>, LqrError>
where
    M: MultibodyModel<NY, NC, NU>,
    Sizes<NT, NU>: TangentRiccati<NT, NU>,
{
    let tp = tangent_point::<M, NY, NC, NU, N, NX, NT, NW>(model, y, yd, u, q, None);
    let (k, ..) = Sizes::<NT, NU>::care(&tp.a, &tp.b, &tp.q, r, None)?;
    Ok(k * tp.t.transpose())
}

/// The LTI design made again at every sample along a moving reference
/// (`controller = 5`): linearise at the current desired state, restrict to
/// a tangent basis aligned with the previous sample's, and solve the CARE
/// by Newton-Kleinman from the previous sample's solution.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OnlineDesign<
    const NY: usize,
    const N: usize,
    const NT: usize,
    const NU: usize,
    const NX: usize,
> {
    /// Basis and Riccati solution of the last design.
    last: Option<(SMatrix<f64, NY, N>, SMatrix<f64, NT, NT>)>,
    /// The gain of the last design, on `[y, y']`.
    pub k: SMatrix<f64, NU, NX>,
    /// Newton-Kleinman steps of the last design (0: the previous solution
    /// solved the new equation to working precision).
    pub newton_steps: usize,
    /// Designs that had to start cold (the first one included).
    pub cold_starts: usize,
}

impl<const NY: usize, const N: usize, const NT: usize, const NU: usize, const NX: usize> Default
    for OnlineDesign<NY, N, NT, NU, NX>
{
    fn default() -> Self {
        Self {
            last: None,
            k: SMatrix::zeros(),
            newton_steps: 0,
            cold_starts: 0,
        }
    }
}

impl<const NY: usize, const N: usize, const NT: usize, const NU: usize, const NX: usize>
    OnlineDesign<NY, N, NT, NU, NX>
{
    /// The design at `(y, y')`, `u`; the gain is also kept in `self.k`.
    #[allow(clippy::too_many_arguments)]
    pub fn update<M, const NC: usize, const NW: usize>(
        &mut self,
        model: &M,
        y: &SVector<f64, NY>,
        yd: &SVector<f64, NY>,
        u: &SVector<f64, NU>,
        q: &SMatrix<f64, NX, NX>,
        r: &SMatrix<f64, NU, NU>,
    ) -> Result<&SMatrix<f64, NU, NX>, LqrError>
    where
        M: MultibodyModel<NY, NC, NU>,
        Sizes<NT, NU>: TangentRiccati<NT, NU>,
    {
        let j_ref = self.last.as_ref().map(|(j, _)| j);
        let tp = tangent_point::<M, NY, NC, NU, N, NX, NT, NW>(model, y, yd, u, q, j_ref);
        let p0 = self.last.as_ref().map(|(_, p)| p);
        let (k, p, warm, steps) = Sizes::<NT, NU>::care(&tp.a, &tp.b, &tp.q, r, p0)?;
        if !warm {
            self.cold_starts += 1;
        }
        self.newton_steps = steps;
        self.k = k * tp.t.transpose();
        self.last = Some((tp.j, p));
        Ok(&self.k)
    }
}

/// A gain table on a uniform grid.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GainTable<const NU: usize, const NX: usize> {
    pub t0: f64,
    pub dt: f64,
    /// `K(t_k)` on `[y, y']`.
    pub k: Vec<SMatrix<f64, NU, NX>>,
}

impl<const NU: usize, const NX: usize> GainTable<NU, NX> {
    /// The gain of the sample at or before `t` (held after the last one).
    pub fn at(&self, t: f64) -> &SMatrix<f64, NU, NX> {
        let i = ((t - self.t0) / self.dt + 1e-9).floor();
        let i = if i.is_finite() && i > 0.0 {
            i as usize
        } else {
            0
        };
        &self.k[i.min(self.k.len() - 1)]
    }
}

/// LTV LQR along `(y_k, y'_k, u_k)` on the grid `t0 + k dt`; the terminal
/// weight is the algebraic solution at the last point.
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
pub fn maggi_ltv<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
>(
    model: &M,
    traj: &[(SVector<f64, NY>, SVector<f64, NY>, SVector<f64, NU>)],
    t0: f64,
    dt: f64,
    q: &SMatrix<f64, NX, NX>,
    r: &SMatrix<f64, NU, NU>,
) -> Result<GainTable<NU, NX>, LqrError>
where
    M: MultibodyModel<NY, NC, NU>,
    Sizes<NT, NU>: TangentRiccati<NT, NU>,
{
    if traj.len() < 2 {
        return Err(LqrError::ShortTrajectory);
    }
    // Tangent systems on a basis that varies continuously along the trajectory.
    let mut pts: Vec<TangentPoint<NY, N, NX, NT, NU>> = Vec::with_capacity(traj.len());
    for (y, yd, u) in traj {
        let j_ref = pts.last().map(|p| p.j);
        pts.push(tangent_point::<M, NY, NC, NU, N, NX, NT, NW>(
            model,
            y,
            yd,
            u,
            q,
            j_ref.as_ref(),
        ));
    }
    let n = pts.len();
    // xi = T^T x, so xi' = (T^T A T + T'^T T) xi + T^T B u.
    let a = |k: usize| -> SMatrix<f64, NT, NT> {
        let (lo, hi) = (k.saturating_sub(1), (k + 1).min(n - 1));
        let tdot = (tangent_map::<NY, N, NX, NT>(&pts[hi].j)
            - tangent_map::<NY, N, NX, NT>(&pts[lo].j))
            / ((hi - lo) as f64 * dt);
        pts[k].a + tdot.tr_mul(&pts[k].t)
    };
    let r_chol = CholeskyFactor::<Const<NU>>::new(r).ok_or(RiccatiError::RNotPositiveDefinite {
        min_eigenvalue: f64::NAN,
    })?;
    let last = &pts[n - 1];
    let (_, mut p, _, _) = Sizes::<NT, NU>::care(&last.a, &last.b, &last.q, r, None)?;
    let gain = |b: &SMatrix<f64, NT, NU>, p: &SMatrix<f64, NT, NT>| -> SMatrix<f64, NU, NT> {
        r_chol.solve(&b.tr_mul(p))
    };
    let mut gains = vec![SMatrix::<f64, NU, NX>::zeros(); n];
    gains[n - 1] = gain(&last.b, &p) * last.t.transpose();
    // The tangent weight and system vary along the trajectory: march
    // interval by interval with the mean of its end points.
    let mut a_hi = a(n - 1);
    for k in (0..n - 1).rev() {
        let a_lo = a(k);
        let ak = (a_lo + a_hi) * 0.5;
        let bk = (pts[k].b + pts[k + 1].b) * 0.5;
        let qk = (pts[k].q + pts[k + 1].q) * 0.5;
        let p_sym = (p + p.transpose()) * 0.5;
        p = Sizes::<NT, NU>::dre_step_back(&ak, &bk, &qk, &r_chol, &p_sym, dt)?;
        gains[k] = gain(&pts[k].b, &p) * pts[k].t.transpose();
        a_hi = a_lo;
    }
    Ok(GainTable { t0, dt, k: gains })
}

/// Descriptor LQR (Bender and Laub 1987) at a static or moving reference
/// `(y, y', y'', lambda, u)`, returned as a gain on `[y, y']`.
///
/// The design acts on the finite dynamics `xi` of the pencil, with
/// consistent states `x = V xi + F u`; restricted to the `[y, y']` rows,
/// `u = -K_r xi` becomes `u = -(I - G F_yv)^{-1} G x_yv`, `G = K_r V_yv^+`.
/// The pencil has the run-time size `2 NY + NC`; the design is made once.
#[allow(clippy::too_many_arguments)] // the reference point is five vectors
pub fn descriptor_lti<M, const NY: usize, const NC: usize, const NU: usize, const NX: usize>(
    model: &M,
    y: &SVector<f64, NY>,
    yd: &SVector<f64, NY>,
    ydd: &SVector<f64, NY>,
    lambda: &SVector<f64, NC>,
    u: &SVector<f64, NU>,
    q: &SMatrix<f64, NX, NX>,
    r: &SMatrix<f64, NU, NU>,
) -> Result<SMatrix<f64, NU, NX>, LqrError>
where
    M: MultibodyModel<NY, NC, NU>,
{
    const { assert!(NX == 2 * NY, "NX = 2 NY") };
    let sys = linearise_dae(model, y, yd, ydd, lambda, u);
    let nyv = NX;
    let nx = sys.a.nrows();
    let mut qx = DMatrix::zeros(nx, nx);
    qx.view_mut((0, 0), (nyv, nyv))
        .copy_from(&DMatrix::from_column_slice(NX, NX, q.as_slice()));
    let rd = DMatrix::from_column_slice(NU, NU, r.as_slice());
    let lqr = riccati::descriptor_lqr(&sys.e, &sys.a, &sys.b, &qx, &rd)?;
    let v_yv = lqr.finite_basis.rows(0, nyv).into_owned();
    let f_yv = lqr.feedthrough.rows(0, nyv).into_owned();
    let pinv = v_yv
        .pseudo_inverse(1e-12)
        .map_err(|e| RiccatiError::InvalidArgument {
            detail: format!("finite basis restricted to [y, y'] has no pseudo-inverse: {e}"),
        })?;
    let kr = &lqr.reduced_care.k;
    // xi = L x holds on consistent states; on [y, y'] rows use V_yv^+.
    let g = kr * pinv;
    let m = g.nrows();
    let lhs = DMatrix::identity(m, m) - &g * f_yv;
    let k = lhs
        .lu()
        .solve(&g)
        .ok_or_else(|| RiccatiError::InvalidArgument {
            detail: "the descriptor gain has no solution on [y, y']".into(),
        })?;
    Ok(SMatrix::from_column_slice(k.as_slice()))
}
