//! The controller's model variants seen from the full robot: which variant,
//! how a full state maps onto its coordinates, and how its inputs drive the
//! full robot's three drives.

use nalgebra::DVector;

use super::full::idx;
use super::params::CableRobotParams;

/// The model the controller is designed on (`model_variant` of the FMU).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Variant {
    /// `y = [s, l1, l2, x_p, z_p, delta_p]`, inputs `[u_s, u_l1, u_l2]`.
    Full,
    /// `y = [l1, l2, x_p, z_p, delta_p]`, inputs `[u_l1, u_l2]`, `u_s = 0`.
    FixedTrolley,
    /// `y = [s, l, x_p, z_p]`, inputs `[u_s, u_l]`, `u_l1 = u_l2 = u_l`.
    Synchronous,
    /// `q = [s, l, phi]`, inputs `[u_s, u_l]` (ODE comparison controller).
    Minimal,
}

impl Variant {
    /// Coordinates and velocities of the variant at a full state.
    pub fn project(
        self,
        p: &CableRobotParams,
        y: &DVector<f64>,
        yd: &DVector<f64>,
    ) -> (DVector<f64>, DVector<f64>) {
        match self {
            Variant::Full => (y.clone(), yd.clone()),
            Variant::FixedTrolley => (y.rows(1, 5).into_owned(), yd.rows(1, 5).into_owned()),
            Variant::Synchronous => {
                let pick = |v: &DVector<f64>| {
                    DVector::from_vec(vec![
                        v[idx::S],
                        0.5 * (v[idx::L1] + v[idx::L2]),
                        v[idx::XP],
                        v[idx::ZP],
                    ])
                };
                (pick(y), pick(yd))
            }
            Variant::Minimal => {
                // Sway of the attachment midpoint as seen from the trolley.
                let d = y[idx::DELTA];
                let om = yd[idx::DELTA];
                let mx = y[idx::XP] + p.h * d.sin() - y[idx::S];
                let mz = y[idx::ZP] - p.h * d.cos();
                let vx = yd[idx::XP] + p.h * d.cos() * om - yd[idx::S];
                let vz = yd[idx::ZP] + p.h * d.sin() * om;
                let r2 = mx * mx + mz * mz;
                let phi = mx.atan2(mz);
                let phid = (vx * mz - mx * vz) / r2;
                let l = 0.5 * (y[idx::L1] + y[idx::L2]);
                let ld = 0.5 * (yd[idx::L1] + yd[idx::L2]);
                (
                    DVector::from_vec(vec![y[idx::S], l, phi]),
                    DVector::from_vec(vec![yd[idx::S], ld, phid]),
                )
            }
        }
    }

    /// The three drive commands `[u_s, u_l1, u_l2]` for the variant's inputs.
    pub fn expand_input(self, u: &DVector<f64>) -> DVector<f64> {
        match self {
            Variant::Full => u.clone(),
            Variant::FixedTrolley => DVector::from_vec(vec![0.0, u[0], u[1]]),
            Variant::Synchronous | Variant::Minimal => DVector::from_vec(vec![u[0], u[1], u[1]]),
        }
    }

    /// The variant's inputs from the three drive commands.
    pub fn reduce_input(self, u: &DVector<f64>) -> DVector<f64> {
        match self {
            Variant::Full => u.clone(),
            Variant::FixedTrolley => DVector::from_vec(vec![u[1], u[2]]),
            Variant::Synchronous | Variant::Minimal => {
                DVector::from_vec(vec![u[0], 0.5 * (u[1] + u[2])])
            }
        }
    }
}
