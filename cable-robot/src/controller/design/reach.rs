//! The poses a variant can hold: the static equilibrium with the platform
//! at a pose, refused where a cable would have to push.

use nalgebra::SVector;

use mbs_numerics::equilibrium::{static_equilibrium, Equilibrium};

use crate::controller::error::ReachError;
use crate::model::DesignModel;

/// The equilibrium of `model` holding the platform at `z`, refused when a
/// cable would have to push.
pub(super) fn reach<
    M: DesignModel<NY, NC, NU>,
    const NY: usize,
    const NC: usize,
    const NU: usize,
>(
    model: &M,
    z: &[f64; 3],
) -> Result<Equilibrium<NY, NC, NU>, ReachError> {
    // Beyond a quarter turn the cables' anchor points are below the centre
    // of gravity: an equilibrium there is upside down and unstable.
    if !(z[2].abs() < std::f64::consts::FRAC_PI_2) {
        return Err(ReachError::Rotation(z[2]));
    }
    let eq = static_equilibrium(model, &model.prescribed(z), &model.guess(z)).map_err(|e| {
        ReachError::NoEquilibrium {
            pose: *z,
            why: e.to_string(),
        }
    })?;
    let (y, _) = model.full_state(&eq.y, &SVector::zeros());
    if let Some(&length) = [y[1], y[2]].iter().find(|l| !(**l > 0.0)) {
        return Err(ReachError::CableLength { pose: *z, length });
    }
    // Cables only pull: an equilibrium with a pushing cable is no pose.
    if let Some(&tension) = eq.lambda.iter().find(|t| !(**t > 0.0)) {
        return Err(ReachError::Pushing { pose: *z, tension });
    }
    Ok(eq)
}
