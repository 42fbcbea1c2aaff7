//! Physical parameters of the planar cable robot with their defaults (the
//! project's model, docs/model.md; `m_p` from the paper), declared once:
//! the names are those of the FMUs' parameters.

use mbs_numerics::parameters;
use mbs_numerics::params::FieldId;
use short_float::Short;

parameters! {
    /// Parameters of the cable robot (units: m, s, kg, N, rad).
    #[derive(Copy)]
    pub struct CableRobotParams {
        /// Platform mass (kg).
        m_p: "m_p", "kg", Positive, 18.9, "Platform mass", range(0.1, 1e4);
        /// Platform inertia about its centre of gravity (kg m^2).
        i_p: "I_p", "kg.m2", Positive, 2.5, "Platform inertia about its centre of gravity", range(1e-3, 1e4);
        /// Trolley equivalent mass (kg).
        m_s: "m_s", "kg", Positive, 1000.0, "Trolley equivalent mass (reflected inertia of motor and gearbox)", range(1.0, 1e5);
        /// Equivalent mass of one winch at its cable (kg).
        m_w: "m_w", "kg", Positive, 1000.0, "Equivalent mass of one winch at its cable", range(1.0, 1e5);
        /// Trolley velocity-loop gain (N s/m).
        k_s: "k_s", "N.s/m", Positive, 2.0e4, "Trolley velocity-loop gain", range(1.0, 1e6);
        /// Winch velocity-loop gain (N s/m).
        k_w: "k_w", "N.s/m", Positive, 2.0e4, "Winch velocity-loop gain", range(1.0, 1e6);
        /// Half spacing of the cable exits on the trolley (m).
        a: "a", "m", NonNegative, 0.5, "Half spacing of the cable exits on the trolley", range(0.01, 10.0);
        /// Half spacing of the attachment points on the platform (m).
        b: "b", "m", NonNegative, 0.5, "Half spacing of the attachment points on the platform", range(0.01, 10.0);
        /// Height of the attachment points above the centre of gravity (m).
        h: "h", "m", NonNegative, 0.18, "Height of the attachment points above the platform's centre of gravity", range(0.0, 10.0);
        /// Gravity (m/s^2), acting in +z.
        g: "g", "m/s2", NonNegative, 9.81, "Gravity (acts in +z, z points down)", range(1.0, 100.0);
        /// Viscous damping of the platform in x (N s/m).
        d_x: "d_x", "N.s/m", NonNegative, 0.0, "Viscous damping of the platform in x", range(0.0, 1e5);
        /// Viscous damping of the platform in z (N s/m).
        d_z: "d_z", "N.s/m", NonNegative, 0.0, "Viscous damping of the platform in z", range(0.0, 1e5);
        /// Viscous damping of the platform rotation (N m s/rad).
        d_delta: "d_delta", "N.m.s/rad", NonNegative, 0.0, "Viscous damping of the platform rotation", range(0.0, 1e5);
    }
}

/// The largest rate (1/s) of the model that an explicit integrator must
/// resolve: a drive's velocity loop `k/m` or a damping `d/m`. Above it the
/// plant's steps and the observer's prediction would cost without bound.
pub const MAX_RATE: f64 = 1e4;

impl CableRobotParams {
    /// The stiffest rate of the model (1/s) and the gain or damping that
    /// sets it.
    pub fn stiffest_rate(&self) -> (FieldId, f64) {
        [
            (Self::k_s, self.k_s / self.m_s),
            (Self::k_w, self.k_w / self.m_w),
            (Self::d_x, self.d_x / self.m_p),
            (Self::d_z, self.d_z / self.m_p),
            (Self::d_delta, self.d_delta / self.i_p),
        ]
        .into_iter()
        .fold((Self::k_s, 0.0), |a, b| if b.1 > a.1 { b } else { a })
    }

    /// Refuse a model stiffer than [`MAX_RATE`], naming the gain or
    /// damping at fault and its mass.
    pub fn check_rates(&self) -> Result<(), (FieldId, String)> {
        let (field, rate) = self.stiffest_rate();
        if rate > MAX_RATE {
            return Err((
                field,
                format!(
                    "gives the model a rate of {} 1/s (gain or damping over its mass); at most {} 1/s keeps the integration's work bounded",
                    Short(rate),
                    Short(MAX_RATE)
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stiffest_rate_names_its_gain() {
        let mut p = CableRobotParams::default();
        assert_eq!(p.stiffest_rate(), (CableRobotParams::k_s, 20.0));
        assert!(p.check_rates().is_ok());
        p.d_delta = 1e5;
        p.i_p = 2.0;
        let (field, why) = p.check_rates().unwrap_err();
        assert_eq!(field, CableRobotParams::d_delta);
        assert!(why.contains("50000 1/s"), "{why}");
    }
}
