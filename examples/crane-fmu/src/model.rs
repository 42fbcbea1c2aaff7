//! The overhead crane of Otto and Seifried (2018) in redundant coordinates:
//! a trolley on a horizontal rail and a point load on a cable of fixed
//! length, `y = [x_c, x_l, z_l]` (z down, the cable's suspension point on
//! the trolley at z = 0), one constraint `c = L - |P_l - P_c| = 0` whose
//! multiplier is the cable tension, the trolley driven by a force.

use nalgebra::{SMatrix, SVector};

use mbs_numerics::model::{cst, MultibodyModel, Scalar};
use mbs_numerics::parameters;
use mbs_numerics::quantity::{Coordinate, Quantity};

parameters! {
    /// The crane's parameters.
    #[derive(Copy)]
    pub struct CraneParams {
        m_c: "m_c", "kg", Positive, 10.0, "Trolley mass", range(0.1, 1e4);
        m_l: "m_l", "kg", Positive, 5.0, "Load mass", range(0.01, 1e4);
        length: "L", "m", Positive, 2.0, "Cable length", range(0.1, 100.0);
        d_c: "d_c", "N.s/m", NonNegative, 0.0, "Viscous friction of the trolley", range(0.0, 1e4);
        g: "g", "m/s2", NonNegative, 9.81, "Gravitational acceleration", range(1.0, 100.0);
    }
}

parameters! {
    /// Where the crane starts: trolley position and velocity, swing angle
    /// (from the vertical, towards +x) and rate.
    #[derive(Copy)]
    pub struct CraneStart {
        x_c: "x_c_start", "m", Finite, 0.0, "Initial trolley position", range(-1e3, 1e3);
        v_c: "v_c_start", "m/s", Finite, 0.0, "Initial trolley velocity", range(-100.0, 100.0);
        phi: "phi_start", "rad", Finite, 0.05, "Initial swing angle", range(-1.5, 1.5);
        phi_dot: "phi_dot_start", "rad/s", Finite, 0.0, "Initial swing rate", range(-10.0, 10.0);
    }
}

const fn q(name: &'static str, unit: &'static str, description: &'static str) -> Quantity {
    Quantity::new(name, unit, description)
}

pub const INPUTS: [Quantity; 1] = [q("F", "N", "Force on the trolley")];
pub const COORDINATES: [Coordinate; 3] = [
    Coordinate::new(
        q("x_c", "m", "Trolley position"),
        q("v_c", "m/s", "Trolley velocity"),
    ),
    Coordinate::new(
        q("x_l", "m", "Load position, x"),
        q("v_x_l", "m/s", "Load velocity, x"),
    ),
    Coordinate::new(
        q("z_l", "m", "Load position, z (down)"),
        q("v_z_l", "m/s", "Load velocity, z"),
    ),
];
pub const TENSION: [Quantity; 1] = [q("T", "N", "Cable tension")];

/// The crane as a multibody model (3 coordinates, 1 constraint, 1 input).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Crane {
    pub p: CraneParams,
}

impl Crane {
    /// `(y, y')` on the constraints for a start.
    pub fn state(&self, s: &CraneStart) -> (SVector<f64, 3>, SVector<f64, 3>) {
        let (l, (sp, cp)) = (self.p.length, s.phi.sin_cos());
        let y = SVector::<f64, 3>::new(s.x_c, s.x_c + l * sp, l * cp);
        let w = l * s.phi_dot;
        let yd = SVector::<f64, 3>::new(s.v_c, s.v_c + w * cp, -w * sp);
        (y, yd)
    }

    /// The swing angle from the vertical, positive towards +x.
    pub fn swing(&self, y: &SVector<f64, 3>) -> f64 {
        (y[1] - y[0]).atan2(y[2])
    }
}

impl MultibodyModel<3, 1, 1> for Crane {
    fn mass_matrix<T: Scalar>(&self, _y: &SVector<T, 3>) -> SMatrix<T, 3, 3> {
        let (mc, ml) = (cst::<T>(self.p.m_c), cst::<T>(self.p.m_l));
        SMatrix::<T, 3, 3>::from_diagonal(&SVector::<T, 3>::new(mc, ml, ml))
    }
    fn forces<T: Scalar>(&self, _y: &SVector<T, 3>, yd: &SVector<T, 3>) -> SVector<T, 3> {
        let p = &self.p;
        SVector::<T, 3>::new(-yd[0] * cst(p.d_c), T::zero(), cst(p.m_l * p.g))
    }
    fn input_matrix<T: Scalar>(&self, _y: &SVector<T, 3>) -> SMatrix<T, 3, 1> {
        SMatrix::<T, 3, 1>::new(T::one(), T::zero(), T::zero())
    }
    fn constraints<T: Scalar>(&self, y: &SVector<T, 3>) -> SVector<T, 1> {
        let (dx, dz) = (y[1] - y[0], y[2]);
        SVector::<T, 1>::new(cst::<T>(self.p.length) - (dx * dx + dz * dz).sqrt())
    }
    fn constraint_jacobian<T: Scalar>(&self, y: &SVector<T, 3>) -> SMatrix<T, 1, 3> {
        let (dx, dz) = (y[1] - y[0], y[2]);
        let r = (dx * dx + dz * dz).sqrt();
        SMatrix::<T, 1, 3>::new(dx / r, -dx / r, -dz / r)
    }
    fn convective<T: Scalar>(&self, y: &SVector<T, 3>, yd: &SVector<T, 3>) -> SVector<T, 1> {
        // d2/dt2 of -|d| at zero acceleration: -(|d'|^2 - (e . d')^2) / |d|.
        let (dx, dz) = (y[1] - y[0], y[2]);
        let (vx, vz) = (yd[1] - yd[0], yd[2]);
        let r = (dx * dx + dz * dz).sqrt();
        let along = (dx * vx + dz * vz) / r;
        SVector::<T, 1>::new(-(vx * vx + vz * vz - along * along) / r)
    }
    fn energy(&self, y: &SVector<f64, 3>, yd: &SVector<f64, 3>) -> f64 {
        let p = &self.p;
        0.5 * (p.m_c * yd[0] * yd[0] + p.m_l * (yd[1] * yd[1] + yd[2] * yd[2])) - p.m_l * p.g * y[2]
    }
    fn actuator_power(
        &self,
        _y: &SVector<f64, 3>,
        yd: &SVector<f64, 3>,
        u: &SVector<f64, 1>,
    ) -> f64 {
        u[0] * yd[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mbs_numerics::dual::jacobian;

    /// The Jacobian and the convective term against dual-number derivatives
    /// of the constraint.
    #[test]
    fn jacobian_and_convective_term_are_the_derivatives_of_the_constraint() {
        let m = Crane::default();
        let y = SVector::<f64, 3>::new(0.3, 0.9, 1.8);
        let yd = SVector::<f64, 3>::new(0.2, -0.4, 0.15);
        let (_, c) = jacobian::<_, 3, 1>(|y| m.constraints(y), &y);
        assert!((c - m.constraint_jacobian(&y)).amax() < 1e-14);
        // d/dt (C y') at fixed y' is the convective term.
        let (_, dc) = jacobian::<_, 3, 3>(|y| m.constraint_jacobian(y).transpose(), &y);
        let cdot_v = (dc * yd).dot(&yd);
        assert!((cdot_v - m.convective(&y, &yd)[0]).abs() < 1e-13);
        let (y0, yd0) = m.state(&CraneStart::default());
        assert!(m.constraints(&y0)[0].abs() < 1e-15);
        assert!((m.constraint_jacobian(&y0) * yd0)[0].abs() < 1e-15);
    }
}
