//! The full planar cable robot, `y = [s, l1, l2, x_p, z_p, delta_p]`
//! (paper Eq. 20), with two cable constraints `c_i = l_i - |P_i - A_i|`
//! whose multipliers are the cable tensions.

use nalgebra::{SMatrix, SVector};

use super::params::CableRobotParams;
use mbs_numerics::model::{cst, MultibodyModel, Scalar};
use mbs_numerics::quantity::{Coordinate, Quantity};

/// Indices into `y` of the full model.
pub mod idx {
    pub const S: usize = 0;
    pub const L1: usize = 1;
    pub const L2: usize = 2;
    pub const XP: usize = 3;
    pub const ZP: usize = 4;
    pub const DELTA: usize = 5;
}

const fn q(name: &'static str, unit: &'static str, description: &'static str) -> Quantity {
    Quantity::new(name, unit, description)
}

/// The drive commands `u`, in the model's order.
pub const INPUTS: [Quantity; 3] = [
    q("u_s", "m/s", "Trolley setpoint velocity"),
    q("u_l1", "m/s", "Setpoint velocity of winch 1 (left cable)"),
    q("u_l2", "m/s", "Setpoint velocity of winch 2 (right cable)"),
];

/// The coordinates `y` (paper Eq. 20) with their velocities.
pub const COORDINATES: [Coordinate; 6] = [
    Coordinate::new(
        q("s", "m", "Trolley position"),
        q("v_s", "m/s", "Trolley velocity"),
    ),
    Coordinate::new(
        q("l1", "m", "Free length of cable 1"),
        q("v_l1", "m/s", "Rate of cable length 1"),
    ),
    Coordinate::new(
        q("l2", "m", "Free length of cable 2"),
        q("v_l2", "m/s", "Rate of cable length 2"),
    ),
    Coordinate::new(
        q("x_p", "m", "Platform centre of gravity, x"),
        q("v_x_p", "m/s", "Platform velocity, x"),
    ),
    Coordinate::new(
        q("z_p", "m", "Platform centre of gravity, z (down)"),
        q("v_z_p", "m/s", "Platform velocity, z"),
    ),
    Coordinate::new(
        q("delta_p", "rad", "Platform rotation"),
        q("omega_p", "rad/s", "Platform rotation rate"),
    ),
];

/// The reaction forces `lambda`: the cable tensions (Eq. 19).
pub const TENSIONS: [Quantity; 2] = [
    q("F1", "N", "Tension of cable 1 (paper Eq. 19)"),
    q("F2", "N", "Tension of cable 2 (paper Eq. 19)"),
];

/// Geometry of one cable at a configuration.
#[derive(Clone, Copy, Debug)]
pub struct Cable<T: Scalar> {
    /// `d = P_i - A_i`, from the trolley exit to the platform attachment.
    pub d: [T; 2],
    /// `|d|`.
    pub len: T,
    /// Body coordinates `(xi, zeta)` of the attachment point, rotated: `R(delta)(xi, zeta)`.
    pub arm: [T; 2],
}

/// The full cable robot model.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CableRobot {
    pub p: CableRobotParams,
}

// The sizes every design on this model is made at.
mbs_numerics::model_sizes!(CableRobot: NY = 6, NC = 2, NU = 3);

impl CableRobot {
    pub fn new(p: CableRobotParams) -> Self {
        Self { p }
    }

    /// Both cables at `(s, x_p, z_p, delta_p)`.
    pub fn cables<T: Scalar>(&self, s: T, xp: T, zp: T, delta: T) -> [Cable<T>; 2] {
        let (a, b, h) = (cst::<T>(self.p.a), cst::<T>(self.p.b), cst::<T>(self.p.h));
        let (sd, cd) = (delta.sin(), delta.cos());
        let make = |sign: T| {
            // R(delta) (sign b, -h)
            let xi = sign * b;
            let zeta = -h;
            let arm = [cd * xi - sd * zeta, sd * xi + cd * zeta];
            let d = [xp + arm[0] - (s + sign * a), zp + arm[1]];
            let len = (d[0] * d[0] + d[1] * d[1]).sqrt();
            Cable { d, len, arm }
        };
        [make(cst(-1.0)), make(cst(1.0))]
    }

    /// The diagonal of the (constant, diagonal) mass matrix.
    fn masses<T: Scalar>(&self, _y: &SVector<T, 6>) -> SVector<T, 6> {
        let p = &self.p;
        SVector::<T, 6>::from_column_slice(&[
            cst(p.m_s),
            cst(p.m_w),
            cst(p.m_w),
            cst(p.m_p),
            cst(p.m_p),
            cst(p.i_p),
        ])
    }

    fn cables_of<T: Scalar>(&self, y: &SVector<T, 6>) -> [Cable<T>; 2] {
        self.cables(y[idx::S], y[idx::XP], y[idx::ZP], y[idx::DELTA])
    }
}

/// `C(y)` from the cables at `y`.
#[inline]
fn jacobian_of<T: Scalar>(cab: &[Cable<T>; 2]) -> SMatrix<T, 2, 6> {
    let mut c = SMatrix::<T, 2, 6>::zeros();
    for (i, k) in cab.iter().enumerate() {
        let e = [k.d[0] / k.len, k.d[1] / k.len];
        // dP/d delta = R'(delta)(xi, zeta) = (-arm_z, arm_x)
        let dp_dd = [-k.arm[1], k.arm[0]];
        c[(i, idx::S)] = e[0];
        c[(i, idx::L1 + i)] = T::one();
        c[(i, idx::XP)] = -e[0];
        c[(i, idx::ZP)] = -e[1];
        c[(i, idx::DELTA)] = -(e[0] * dp_dd[0] + e[1] * dp_dd[1]);
    }
    c
}

/// `Cdot(y, y') y'` from the cables at `y`.
///
/// `c_i = l_i - |d_i|`: the second derivative of `|d|` along `y'` gives
/// `Cdot y' = -e . (Ddot y') - (|d'|^2 - (e . d')^2) / |d|`,
/// with `Ddot y' = -delta'^2 R(delta)(xi, zeta)`.
#[inline]
fn convective_of<T: Scalar>(cab: &[Cable<T>; 2], yd: &SVector<T, 6>) -> SVector<T, 2> {
    let om = yd[idx::DELTA];
    let mut out = SVector::<T, 2>::zeros();
    for (i, k) in cab.iter().enumerate() {
        let e = [k.d[0] / k.len, k.d[1] / k.len];
        let dd = [
            yd[idx::XP] - om * k.arm[1] - yd[idx::S],
            yd[idx::ZP] + om * k.arm[0],
        ];
        let ed = e[0] * dd[0] + e[1] * dd[1];
        let dd2 = dd[0] * dd[0] + dd[1] * dd[1];
        out[i] = om * om * (e[0] * k.arm[0] + e[1] * k.arm[1]) - (dd2 - ed * ed) / k.len;
    }
    out
}

/// `y = [s, l1, l2, x_p, z_p, delta_p]`, two cable constraints, inputs
/// `[u_s, u_l1, u_l2]`.
impl MultibodyModel<6, 2, 3> for CableRobot {
    fn mass_matrix<T: Scalar>(&self, y: &SVector<T, 6>) -> SMatrix<T, 6, 6> {
        SMatrix::from_diagonal(&self.masses(y))
    }

    fn diagonal_mass<T: Scalar>(&self, y: &SVector<T, 6>) -> Option<SVector<T, 6>> {
        Some(self.masses(y))
    }

    fn forces<T: Scalar>(&self, _y: &SVector<T, 6>, yd: &SVector<T, 6>) -> SVector<T, 6> {
        let p = &self.p;
        SVector::<T, 6>::from_column_slice(&[
            -cst::<T>(p.k_s) * yd[0],
            -cst::<T>(p.k_w) * yd[1],
            -cst::<T>(p.k_w) * yd[2],
            -cst::<T>(p.d_x) * yd[3],
            cst::<T>(p.m_p * p.g) - cst::<T>(p.d_z) * yd[4],
            -cst::<T>(p.d_delta) * yd[5],
        ])
    }

    fn input_matrix<T: Scalar>(&self, _y: &SVector<T, 6>) -> SMatrix<T, 6, 3> {
        let mut b = SMatrix::<T, 6, 3>::zeros();
        b[(0, 0)] = cst(self.p.k_s);
        b[(1, 1)] = cst(self.p.k_w);
        b[(2, 2)] = cst(self.p.k_w);
        b
    }

    fn constraints<T: Scalar>(&self, y: &SVector<T, 6>) -> SVector<T, 2> {
        let cab = self.cables_of(y);
        SVector::<T, 2>::new(y[idx::L1] - cab[0].len, y[idx::L2] - cab[1].len)
    }

    fn constraint_jacobian<T: Scalar>(&self, y: &SVector<T, 6>) -> SMatrix<T, 2, 6> {
        jacobian_of(&self.cables_of(y))
    }

    fn convective<T: Scalar>(&self, y: &SVector<T, 6>, yd: &SVector<T, 6>) -> SVector<T, 2> {
        convective_of(&self.cables_of(y), yd)
    }

    fn kinematics<T: Scalar>(
        &self,
        y: &SVector<T, 6>,
        yd: &SVector<T, 6>,
    ) -> (SMatrix<T, 2, 6>, SVector<T, 2>) {
        let cab = self.cables_of(y);
        (jacobian_of(&cab), convective_of(&cab, yd))
    }

    fn constraints_and_jacobian<T: Scalar>(
        &self,
        y: &SVector<T, 6>,
    ) -> (SVector<T, 2>, SMatrix<T, 2, 6>) {
        let cab = self.cables_of(y);
        (
            SVector::<T, 2>::new(y[idx::L1] - cab[0].len, y[idx::L2] - cab[1].len),
            jacobian_of(&cab),
        )
    }

    fn energy(&self, y: &SVector<f64, 6>, yd: &SVector<f64, 6>) -> f64 {
        let kinetic = 0.5 * yd.dot(&(self.mass_matrix(y) * yd));
        // z points down, so the potential is -m g z.
        kinetic - self.p.m_p * self.p.g * y[idx::ZP]
    }

    fn actuator_power(
        &self,
        _y: &SVector<f64, 6>,
        yd: &SVector<f64, 6>,
        u: &SVector<f64, 3>,
    ) -> f64 {
        self.p.k_s * (u[0] - yd[0]) * yd[0]
            + self.p.k_w * (u[1] - yd[1]) * yd[1]
            + self.p.k_w * (u[2] - yd[2]) * yd[2]
    }
}

impl mbs_numerics::model::OutputModel<6, 2, 3> for CableRobot {
    /// `z = [x_p, z_p, delta_p]` (paper Eq. 21).
    fn outputs<T: Scalar>(&self, y: &SVector<T, 6>) -> SVector<T, 3> {
        SVector::<T, 3>::new(y[idx::XP], y[idx::ZP], y[idx::DELTA])
    }
}
