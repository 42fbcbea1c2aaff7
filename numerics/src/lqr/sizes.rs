//! A model's sizes, declared once ([`model_sizes!`](crate::model_sizes)):
//! `NY` coordinates, `NC` constraints, `NU` inputs and the sizes that
//! follow, `N = NY - NC` degrees of freedom, `NX = 2 NY` states,
//! `NT = 2 N` tangent states, `NW = NX + NU`; generic code takes them in
//! this canonical order, and [`sized!`](crate::sized) spells a type with
//! all of them for one model.
//!
//! The Riccati solvers of [`crate::riccati`] are generic over nalgebra
//! dimensions; generic code over `const NT` could call them only under
//! allocator bounds that hide `SMatrix` arithmetic from the compiler. So the
//! calls are made at the concrete sizes of each model, which
//! `model_sizes!` emits as the model's [`TangentRiccati`]: the generic
//! numerics admit any size without being edited.

use nalgebra::{Const, SMatrix, SVector};

use crate::linalg::CholeskyFactor;
use crate::riccati::RiccatiError;

/// The sizes of a model, in the canonical order.
pub trait ModelSizes {
    /// Coordinates `y`.
    const NY: usize;
    /// Constraints.
    const NC: usize;
    /// Inputs.
    const NU: usize;
    /// Degrees of freedom, `NY - NC`.
    const N: usize = Self::NY - Self::NC;
    /// States `[y, y']`, `2 NY`.
    const NX: usize = 2 * Self::NY;
    /// Tangent states, `2 N`.
    const NT: usize = 2 * Self::N;
    /// States and inputs, `NX + NU`.
    const NW: usize = Self::NX + Self::NU;
}

/// Gain, solution, warm start, Newton steps of a CARE.
pub type CareOut<const NT: usize, const NU: usize> =
    (SMatrix<f64, NU, NT>, SMatrix<f64, NT, NT>, bool, usize);

/// The Riccati equations of a model's tangent system with `NT` states and
/// `NU` inputs on stack matrices (emitted by
/// [`model_sizes!`](crate::model_sizes)).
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

    /// One backward interval of the DRE (see [`crate::riccati::dre_step_back`]).
    fn dre_step_back(
        a: &SMatrix<f64, NT, NT>,
        b: &SMatrix<f64, NT, NU>,
        q: &SMatrix<f64, NT, NT>,
        r: &CholeskyFactor<Const<NU>>,
        p_next: &SMatrix<f64, NT, NT>,
        dt: f64,
    ) -> Result<SMatrix<f64, NT, NT>, RiccatiError>;
}

/// The descriptor LQR of a model on stack matrices of its pencil's size
/// `2 NY + NC` (emitted by [`model_sizes!`](crate::model_sizes), which
/// knows that size; see [`super::pencil::descriptor_fixed`]).
pub trait PencilLqr<const NY: usize, const NC: usize, const NU: usize, const NX: usize> {
    /// The gain on `[y, y']` at `(y, y', y'', lambda, u)` for the weights
    /// `q` on `[y, y']` and `r`.
    #[allow(clippy::too_many_arguments)] // the reference point is five vectors
    fn descriptor(
        &self,
        y: &SVector<f64, NY>,
        yd: &SVector<f64, NY>,
        ydd: &SVector<f64, NY>,
        lambda: &SVector<f64, NC>,
        u: &SVector<f64, NU>,
        q: &SMatrix<f64, NX, NX>,
        r: &SMatrix<f64, NU, NU>,
    ) -> Result<SMatrix<f64, NU, NX>, super::LqrError>;
}

#[doc(hidden)]
pub mod __private {
    pub use crate::linalg::CholeskyFactor;
    pub use crate::riccati::{self, CareOptions, CareStart, RiccatiError};
    pub use nalgebra::{Const, SMatrix, SVector};
}

/// Declares the sizes of a model type once, `model_sizes!(Model: NY = 6,
/// NC = 2, NU = 3);`: its [`ModelSizes`], the Riccati solvers of its
/// tangent size ([`TangentRiccati`]) and the descriptor LQR of its pencil's
/// size ([`PencilLqr`]).
#[macro_export]
macro_rules! model_sizes {
    ($model:ty: NY = $ny:literal, NC = $nc:literal, NU = $nu:literal) => {
        impl $crate::lqr::ModelSizes for $model {
            const NY: usize = $ny;
            const NC: usize = $nc;
            const NU: usize = $nu;
        }
        $crate::__tangent_riccati!($model, { 2 * ($ny - $nc) }, $nu);
        impl $crate::lqr::PencilLqr<$ny, $nc, $nu, { 2 * $ny }> for $model {
            fn descriptor(
                &self,
                y: &$crate::lqr::sizes::__private::SVector<f64, $ny>,
                yd: &$crate::lqr::sizes::__private::SVector<f64, $ny>,
                ydd: &$crate::lqr::sizes::__private::SVector<f64, $ny>,
                lambda: &$crate::lqr::sizes::__private::SVector<f64, $nc>,
                u: &$crate::lqr::sizes::__private::SVector<f64, $nu>,
                q: &$crate::lqr::sizes::__private::SMatrix<f64, { 2 * $ny }, { 2 * $ny }>,
                r: &$crate::lqr::sizes::__private::SMatrix<f64, $nu, $nu>,
            ) -> Result<
                $crate::lqr::sizes::__private::SMatrix<f64, $nu, { 2 * $ny }>,
                $crate::lqr::LqrError,
            > {
                $crate::lqr::pencil::descriptor_fixed::<
                    Self,
                    $ny,
                    $nc,
                    $nu,
                    { 2 * $ny },
                    { 2 * ($ny - $nc) },
                    { 2 * $ny + $nc },
                    { 3 * $nc },
                >(self, y, yd, ydd, lambda, u, q, r)
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __tangent_riccati {
    ($model:ty, $nt:tt, $nu:tt) => {
        impl $crate::lqr::TangentRiccati<$nt, $nu> for $model {
            fn care(
                a: &$crate::lqr::sizes::__private::SMatrix<f64, $nt, $nt>,
                b: &$crate::lqr::sizes::__private::SMatrix<f64, $nt, $nu>,
                q: &$crate::lqr::sizes::__private::SMatrix<f64, $nt, $nt>,
                r: &$crate::lqr::sizes::__private::SMatrix<f64, $nu, $nu>,
                p0: Option<&$crate::lqr::sizes::__private::SMatrix<f64, $nt, $nt>>,
            ) -> Result<$crate::lqr::CareOut<$nt, $nu>, $crate::lqr::sizes::__private::RiccatiError>
            {
                use $crate::lqr::sizes::__private::{riccati, CareOptions, CareStart};
                let sol = match p0 {
                    Some(p0) => riccati::care_warm(a, b, q, r, None, p0, &CareOptions::default())?,
                    None => riccati::care(a, b, q, r, None)?,
                };
                let warm = matches!(sol.start, CareStart::Warm);
                Ok((sol.k, sol.p, warm, sol.newton_steps))
            }

            fn dre_step_back(
                a: &$crate::lqr::sizes::__private::SMatrix<f64, $nt, $nt>,
                b: &$crate::lqr::sizes::__private::SMatrix<f64, $nt, $nu>,
                q: &$crate::lqr::sizes::__private::SMatrix<f64, $nt, $nt>,
                r: &$crate::lqr::sizes::__private::CholeskyFactor<
                    $crate::lqr::sizes::__private::Const<$nu>,
                >,
                p_next: &$crate::lqr::sizes::__private::SMatrix<f64, $nt, $nt>,
                dt: f64,
            ) -> Result<
                $crate::lqr::sizes::__private::SMatrix<f64, $nt, $nt>,
                $crate::lqr::sizes::__private::RiccatiError,
            > {
                $crate::lqr::sizes::__private::riccati::dre_step_back(a, b, q, r, p_next, dt, 1)
            }
        }
    };
}

/// A type generic over a model's sizes, spelled for one model in the
/// canonical order: `sized!(Plan<Model>)` is
/// `Plan<Model, NY, NC, NU, N, NX, NT, NW>`, `sized!(State for Model)` is
/// `State<NY, NC, NU, N, NX, NT, NW>`.
#[macro_export]
macro_rules! sized {
    ($($t:ident)::+ < $m:ty >) => {
        $($t)::+ <
            $m,
            { <$m as $crate::lqr::ModelSizes>::NY },
            { <$m as $crate::lqr::ModelSizes>::NC },
            { <$m as $crate::lqr::ModelSizes>::NU },
            { <$m as $crate::lqr::ModelSizes>::N },
            { <$m as $crate::lqr::ModelSizes>::NX },
            { <$m as $crate::lqr::ModelSizes>::NT },
            { <$m as $crate::lqr::ModelSizes>::NW },
        >
    };
    ($($t:ident)::+ for $m:ty) => {
        $($t)::+ <
            { <$m as $crate::lqr::ModelSizes>::NY },
            { <$m as $crate::lqr::ModelSizes>::NC },
            { <$m as $crate::lqr::ModelSizes>::NU },
            { <$m as $crate::lqr::ModelSizes>::N },
            { <$m as $crate::lqr::ModelSizes>::NX },
            { <$m as $crate::lqr::ModelSizes>::NT },
            { <$m as $crate::lqr::ModelSizes>::NW },
        >
    };
}
