//! The controller's model variants seen from the full robot: which variant
//! ([`Variant`]), and for each variant model ([`DesignModel`]) how a full
//! state maps onto its coordinates and back, how its inputs drive the full
//! robot's three drives, and which outputs it prescribes.

use nalgebra::SVector;

use super::full::{idx, CableRobot};
use super::{FixedTrolley, MinimalSway, SynchronousCables};
use mbs_numerics::model::OutputModel;

mbs_numerics::choice! {
    /// The model the controller is designed on.
    pub enum Variant as "ModelVariant", "The model the controller is designed on" {
        /// `y = [s, l1, l2, x_p, z_p, delta_p]`, inputs `[u_s, u_l1, u_l2]`.
        Full = "full", "Full model y = [s, l1, l2, x_p, z_p, delta_p], inputs [u_s, u_l1, u_l2]";
        /// `y = [l1, l2, x_p, z_p, delta_p]`, inputs `[u_l1, u_l2]`, `u_s = 0`.
        FixedTrolley = "fixed_trolley", "Trolley held (u_s = 0): y = [l1, l2, x_p, z_p, delta_p], inputs [u_l1, u_l2]";
        /// `y = [s, l, x_p, z_p]`, inputs `[u_s, u_l]`, `u_l1 = u_l2 = u_l`.
        Synchronous = "synchronous_cables", "Both cables driven together: y = [s, l, x_p, z_p], inputs [u_s, u_l]";
    }
}

/// A model of the robot the controller is designed on, with `NY`
/// coordinates, `NC` constraints and `NU` inputs, and its relation to the
/// full robot `y = [s, l1, l2, x_p, z_p, delta_p]`.
pub trait DesignModel<const NY: usize, const NC: usize, const NU: usize>:
    OutputModel<NY, NC, NU> + Copy + Send + 'static
{
    /// The variant's coordinates and velocities at a full state.
    fn reduce_state(
        &self,
        y: &SVector<f64, 6>,
        yd: &SVector<f64, 6>,
    ) -> (SVector<f64, NY>, SVector<f64, NY>);
    /// The full state at a state of the variant.
    fn full_state(
        &self,
        y: &SVector<f64, NY>,
        yd: &SVector<f64, NY>,
    ) -> (SVector<f64, 6>, SVector<f64, 6>);
    /// The three drive commands `[u_s, u_l1, u_l2]` for the variant's inputs.
    fn expand_input(&self, u: &SVector<f64, NU>) -> SVector<f64, 3>;
    /// The variant's outputs prescribed by `[x_p, z_p, delta_p]`.
    fn prescribed(&self, z: &[f64; 3]) -> SVector<f64, NU>;
    /// A starting guess of the coordinates with the platform hanging at `z`.
    fn guess(&self, z: &[f64; 3]) -> SVector<f64, NY>;
}

impl DesignModel<6, 2, 3> for CableRobot {
    fn reduce_state(
        &self,
        y: &SVector<f64, 6>,
        yd: &SVector<f64, 6>,
    ) -> (SVector<f64, 6>, SVector<f64, 6>) {
        (*y, *yd)
    }
    fn full_state(
        &self,
        y: &SVector<f64, 6>,
        yd: &SVector<f64, 6>,
    ) -> (SVector<f64, 6>, SVector<f64, 6>) {
        (*y, *yd)
    }
    fn expand_input(&self, u: &SVector<f64, 3>) -> SVector<f64, 3> {
        *u
    }
    fn prescribed(&self, z: &[f64; 3]) -> SVector<f64, 3> {
        SVector::<f64, 3>::from_column_slice(z)
    }
    fn guess(&self, z: &[f64; 3]) -> SVector<f64, 6> {
        let l = z[1] - self.p.h;
        SVector::<f64, 6>::from_column_slice(&[z[0], l, l, z[0], z[1], z[2]])
    }
}

impl DesignModel<5, 2, 2> for FixedTrolley {
    fn reduce_state(
        &self,
        y: &SVector<f64, 6>,
        yd: &SVector<f64, 6>,
    ) -> (SVector<f64, 5>, SVector<f64, 5>) {
        (
            y.fixed_rows::<5>(1).into_owned(),
            yd.fixed_rows::<5>(1).into_owned(),
        )
    }
    fn full_state(
        &self,
        y: &SVector<f64, 5>,
        yd: &SVector<f64, 5>,
    ) -> (SVector<f64, 6>, SVector<f64, 6>) {
        (FixedTrolley::embed(y, self.s), FixedTrolley::embed(yd, 0.0))
    }
    fn expand_input(&self, u: &SVector<f64, 2>) -> SVector<f64, 3> {
        SVector::<f64, 3>::new(0.0, u[0], u[1])
    }
    fn prescribed(&self, z: &[f64; 3]) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(z[1], z[2])
    }
    fn guess(&self, z: &[f64; 3]) -> SVector<f64, 5> {
        let l = z[1] - self.full.p.h;
        SVector::<f64, 5>::from_column_slice(&[l, l, self.s, z[1], z[2]])
    }
}

impl DesignModel<4, 1, 2> for SynchronousCables {
    fn reduce_state(
        &self,
        y: &SVector<f64, 6>,
        yd: &SVector<f64, 6>,
    ) -> (SVector<f64, 4>, SVector<f64, 4>) {
        let pick = |v: &SVector<f64, 6>| {
            SVector::<f64, 4>::new(
                v[idx::S],
                0.5 * (v[idx::L1] + v[idx::L2]),
                v[idx::XP],
                v[idx::ZP],
            )
        };
        (pick(y), pick(yd))
    }
    fn full_state(
        &self,
        y: &SVector<f64, 4>,
        yd: &SVector<f64, 4>,
    ) -> (SVector<f64, 6>, SVector<f64, 6>) {
        let put = |v: &SVector<f64, 4>| {
            SVector::<f64, 6>::from_column_slice(&[v[0], v[1], v[1], v[2], v[3], 0.0])
        };
        (put(y), put(yd))
    }
    fn expand_input(&self, u: &SVector<f64, 2>) -> SVector<f64, 3> {
        SVector::<f64, 3>::new(u[0], u[1], u[1])
    }
    fn prescribed(&self, z: &[f64; 3]) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(z[0], z[1])
    }
    fn guess(&self, z: &[f64; 3]) -> SVector<f64, 4> {
        SVector::<f64, 4>::new(z[0], z[1] - self.p.h, z[0], z[1])
    }
}

impl MinimalSway {
    /// `[s, l, phi]` and rates of the synchronous variant's `[s, l, x_p, z_p]`.
    pub fn from_synchronous(
        &self,
        y: &SVector<f64, 4>,
        yd: &SVector<f64, 4>,
    ) -> (SVector<f64, 3>, SVector<f64, 3>) {
        let (dx, dz) = (y[2] - y[0], y[3] - self.p.h);
        let (vx, vz) = (yd[2] - yd[0], yd[3]);
        let phi = dx.atan2(dz);
        let phid = (vx * dz - dx * vz) / (dx * dx + dz * dz);
        (
            SVector::<f64, 3>::new(y[0], y[1], phi),
            SVector::<f64, 3>::new(yd[0], yd[1], phid),
        )
    }
}

impl DesignModel<3, 0, 2> for MinimalSway {
    /// The sway of the attachment midpoint as seen from the trolley.
    fn reduce_state(
        &self,
        y: &SVector<f64, 6>,
        yd: &SVector<f64, 6>,
    ) -> (SVector<f64, 3>, SVector<f64, 3>) {
        let p = &self.p;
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
            SVector::<f64, 3>::new(y[idx::S], l, phi),
            SVector::<f64, 3>::new(yd[idx::S], ld, phid),
        )
    }
    fn full_state(
        &self,
        q: &SVector<f64, 3>,
        qd: &SVector<f64, 3>,
    ) -> (SVector<f64, 6>, SVector<f64, 6>) {
        let (s, l, phi) = (q[0], q[1], q[2]);
        let (sd, ld, phid) = (qd[0], qd[1], qd[2]);
        let (sp, cp) = phi.sin_cos();
        let y =
            SVector::<f64, 6>::from_column_slice(&[s, l, l, s + l * sp, self.p.h + l * cp, 0.0]);
        let yd = SVector::<f64, 6>::from_column_slice(&[
            sd,
            ld,
            ld,
            sd + ld * sp + l * cp * phid,
            ld * cp - l * sp * phid,
            0.0,
        ]);
        (y, yd)
    }
    fn expand_input(&self, u: &SVector<f64, 2>) -> SVector<f64, 3> {
        SVector::<f64, 3>::new(u[0], u[1], u[1])
    }
    fn prescribed(&self, z: &[f64; 3]) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(z[0], z[1])
    }
    fn guess(&self, z: &[f64; 3]) -> SVector<f64, 3> {
        SVector::<f64, 3>::new(z[0], z[1] - self.p.h, 0.0)
    }
}
