//! Consistent initial states from the independent coordinates
//! `s, x_p, z_p, delta_p` and their velocities.

use nalgebra::DVector;

use super::full::{idx, CableRobot};
use mbs_numerics::model::MultibodyModel;

/// The user's start pose and velocities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StartPose {
    pub s: f64,
    pub x_p: f64,
    pub z_p: f64,
    pub delta_p: f64,
    pub v_s: f64,
    pub v_x_p: f64,
    pub v_z_p: f64,
    pub omega_p: f64,
}

impl Default for StartPose {
    /// The paper's initial pose, at rest.
    fn default() -> Self {
        Self {
            s: 16.0,
            x_p: 16.0,
            z_p: 5.53,
            delta_p: 0.0,
            v_s: 0.0,
            v_x_p: 0.0,
            v_z_p: 0.0,
            omega_p: 0.0,
        }
    }
}

/// `y, y'` with `l_i = |P_i - A_i|` and `l_i'` from `C y' = 0`.
/// Fails (naming the cable) when a cable would have no positive length.
pub fn consistent_state(
    model: &CableRobot,
    pose: &StartPose,
) -> Result<(DVector<f64>, DVector<f64>), String> {
    let cab = model.cables(pose.s, pose.x_p, pose.z_p, pose.delta_p);
    for (i, k) in cab.iter().enumerate() {
        if !(k.len > 1e-6) || !k.len.is_finite() {
            return Err(format!(
                "cable {} would have length {:.6} m; the start pose must leave both cables a positive length",
                i + 1,
                k.len
            ));
        }
        if k.d[1] <= 0.0 {
            return Err(format!(
                "the attachment point of cable {} is not below the trolley (z = {:.4} m)",
                i + 1,
                k.d[1]
            ));
        }
    }
    let y = DVector::from_vec(vec![
        pose.s,
        cab[0].len,
        cab[1].len,
        pose.x_p,
        pose.z_p,
        pose.delta_p,
    ]);
    let mut yd = DVector::from_vec(vec![
        pose.v_s,
        0.0,
        0.0,
        pose.v_x_p,
        pose.v_z_p,
        pose.omega_p,
    ]);
    // C y' = 0 with dc_i/dl_i = 1 gives l_i' = -(C y')_i at l' = 0.
    let c = model.constraint_jacobian(&y);
    let r = &c * &yd;
    yd[idx::L1] = -r[0];
    yd[idx::L2] = -r[1];
    Ok((y, yd))
}
