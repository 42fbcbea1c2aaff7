//! Consistent initial states from the independent coordinates
//! `s, x_p, z_p, delta_p` and their velocities.

use short_float::Short;
use std::f64::consts::PI;

use nalgebra::SVector;

use super::full::{idx, CableRobot};
use mbs_numerics::model::MultibodyModel;
use mbs_numerics::parameters;

/// The platform's home pose `[x_p, z_p, delta_p]`, the paper's initial
/// pose: hanging at rest below the trolley at `s = x_p`.
pub const HOME: [f64; 3] = [16.0, 5.53, 0.0];

parameters! {
    /// The user's start pose and velocities (default: the paper's initial
    /// pose, at rest).
    #[derive(Copy)]
    pub struct StartPose {
        s: "s_start", "m", Finite, HOME[0], "Initial trolley position", range(-1e3, 1e3);
        x_p: "x_p_start", "m", Finite, HOME[0], "Initial platform x (centre of gravity)", range(-1e3, 1e3);
        z_p: "z_p_start", "m", Finite, HOME[1], "Initial platform z (centre of gravity, z down)", range(-1e3, 1e3);
        delta_p: "delta_p_start", "rad", Finite, HOME[2], "Initial platform rotation", range(-PI, PI);
        v_s: "v_s_start", "m/s", Finite, 0.0, "Initial trolley velocity", range(-100.0, 100.0);
        v_x_p: "v_x_p_start", "m/s", Finite, 0.0, "Initial platform velocity in x", range(-100.0, 100.0);
        v_z_p: "v_z_p_start", "m/s", Finite, 0.0, "Initial platform velocity in z", range(-100.0, 100.0);
        omega_p: "omega_p_start", "rad/s", Finite, 0.0, "Initial platform rotation rate", range(-100.0, 100.0);
    }
}

/// `y, y'` with `l_i = |P_i - A_i|` and `l_i'` from `C y' = 0`.
/// Fails (naming the cable) when a cable would have no positive length.
pub fn consistent_state(
    model: &CableRobot,
    pose: &StartPose,
) -> Result<(SVector<f64, 6>, SVector<f64, 6>), String> {
    let cab = model.cables(pose.s, pose.x_p, pose.z_p, pose.delta_p);
    for (i, k) in cab.iter().enumerate() {
        if !(k.len > 1e-6) || !k.len.is_finite() {
            return Err(format!(
                "cable {} would have length {} m; the start pose must leave both cables a positive length",
                i + 1, Short(k.len)));
        }
        if k.d[1] <= 0.0 {
            return Err(format!(
                "the attachment point of cable {} is not below the trolley (z = {} m)",
                i + 1,
                Short(k.d[1])
            ));
        }
    }
    let y = SVector::<f64, 6>::from_column_slice(&[
        pose.s,
        cab[0].len,
        cab[1].len,
        pose.x_p,
        pose.z_p,
        pose.delta_p,
    ]);
    let mut yd = SVector::<f64, 6>::from_column_slice(&[
        pose.v_s,
        0.0,
        0.0,
        pose.v_x_p,
        pose.v_z_p,
        pose.omega_p,
    ]);
    // C y' = 0 with dc_i/dl_i = 1 gives l_i' = -(C y')_i at l' = 0.
    let c = model.constraint_jacobian(&y);
    let r = c * yd;
    yd[idx::L1] = -r[0];
    yd[idx::L2] = -r[1];
    Ok((y, yd))
}
