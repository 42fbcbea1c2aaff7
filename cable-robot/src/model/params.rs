//! Physical parameters of the planar cable robot with their defaults (the
//! project's model, docs/model.md; `m_p` from the paper), declared once:
//! the names are those of the FMUs' parameters.

use mbs_numerics::parameters;
use mbs_numerics::params::{FieldId, Fields, Slot, Value};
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
    /// sets it with its mass or inertia.
    pub fn stiffest_rate(&self) -> ([FieldId; 2], f64) {
        [
            ([Self::k_s, Self::m_s], self.k_s / self.m_s),
            ([Self::k_w, Self::m_w], self.k_w / self.m_w),
            ([Self::d_x, Self::m_p], self.d_x / self.m_p),
            ([Self::d_z, Self::m_p], self.d_z / self.m_p),
            ([Self::d_delta, Self::i_p], self.d_delta / self.i_p),
        ]
        .into_iter()
        .fold(
            ([Self::k_s, Self::m_s], 0.0),
            |a, b| if b.1 > a.1 { b } else { a },
        )
    }

    /// Refuse a model stiffer than [`MAX_RATE`], naming the gain or
    /// damping at fault and its mass.
    pub fn check_rates(&self) -> Result<(), ([FieldId; 2], String)> {
        let (fields, rate) = self.stiffest_rate();
        if rate > MAX_RATE {
            return Err((
                fields,
                format!(
                    "gives the model a rate of {} 1/s (gain or damping over its mass); at most {} 1/s keeps the integration's work bounded",
                    Short(rate),
                    Short(MAX_RATE)
                ),
            ));
        }
        Ok(())
    }

    /// The parameters to blame for a check these parameters fail
    /// (`passes` false) when the defaults (the paper's robot) pass it:
    /// those whose default alone makes it pass, or every one that differs
    /// when none does alone. `None`: the defaults fail too, the model is not
    /// the cause.
    pub fn culprits(&self, passes: impl Fn(CableRobotParams) -> bool) -> Option<Vec<FieldId>> {
        let default = Self::default();
        if !passes(default) {
            return None;
        }
        let real = |p: &Self, id| match p.get(id) {
            Some(Value::Real(x)) => x,
            _ => f64::NAN,
        };
        let differing: Vec<FieldId> = Self::leaves()
            .into_iter()
            .map(|l| l.id)
            .filter(|&id| real(self, id).to_bits() != real(&default, id).to_bits())
            .collect();
        let alone: Vec<FieldId> = differing
            .iter()
            .copied()
            .filter(|&id| {
                let mut p = *self;
                if let Some(Slot::Real(x)) = p.slot(id) {
                    *x = real(&default, id);
                }
                passes(p)
            })
            .collect();
        Some(if alone.is_empty() { differing } else { alone })
    }

    /// Refuse a model whose derived quantities are not finite and positive
    /// (the platform's weight `m_p g`, its radius of gyration
    /// `sqrt(I_p / m_p)`, the drives' rates), naming the parameters they
    /// derive from. The ranges keep every one finite; values set past the
    /// ranges (a program, not an FMU) meet this check.
    pub fn check_derived(&self) -> Result<(), (Vec<FieldId>, String)> {
        let derived = [
            (
                "the platform's weight m_p g",
                self.m_p * self.g,
                vec![Self::m_p, Self::g],
            ),
            (
                "the platform's radius of gyration sqrt(I_p / m_p)",
                (self.i_p / self.m_p).sqrt(),
                vec![Self::i_p, Self::m_p],
            ),
            (
                "the trolley's rate k_s / m_s",
                self.k_s / self.m_s,
                vec![Self::k_s, Self::m_s],
            ),
            (
                "a winch's rate k_w / m_w",
                self.k_w / self.m_w,
                vec![Self::k_w, Self::m_w],
            ),
        ];
        for (what, value, fields) in derived {
            if !(value.is_finite() && value > 0.0) {
                return Err((
                    fields,
                    format!("{what} must be finite and positive, got {}", Short(value)),
                ));
            }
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
        type P = CableRobotParams;
        assert_eq!(p.stiffest_rate(), ([P::k_s, P::m_s], 20.0));
        assert!(p.check_rates().is_ok());
        p.d_delta = 1e5;
        p.i_p = 2.0;
        let (fields, why) = p.check_rates().unwrap_err();
        assert_eq!(fields, [P::d_delta, P::i_p]);
        assert!(why.contains("50000 1/s"), "{why}");
    }

    #[test]
    fn derived_quantities_must_be_finite_and_positive() {
        type P = CableRobotParams;
        assert!(P::default().check_derived().is_ok());
        // Each in range alone, their product overflows.
        let p = P {
            m_p: 1e300,
            g: 1e300,
            ..P::default()
        };
        let (fields, why) = p.check_derived().unwrap_err();
        assert_eq!(fields, [P::m_p, P::g]);
        assert!(why.contains("m_p g") && why.contains("got inf"), "{why}");
        let p = P {
            i_p: 0.0,
            ..P::default()
        };
        assert_eq!(p.check_derived().unwrap_err().0, [P::i_p, P::m_p]);
        let p = P {
            m_w: f64::INFINITY,
            ..P::default()
        };
        assert_eq!(p.check_derived().unwrap_err().0, [P::k_w, P::m_w]);
    }

    #[test]
    fn culprits_are_the_parameters_whose_default_alone_passes() {
        type P = CableRobotParams;
        let bad = |p: P| p.h <= 1.0 && p.a <= 1.0;
        let p = P {
            h: 5.0,
            a: 5.0,
            b: 0.7,
            ..P::default()
        };
        // Neither alone passes: every differing one is named.
        let all = p.culprits(bad).unwrap();
        assert_eq!(all, [P::a, P::b, P::h]);
        let p = P { a: 0.7, ..p };
        assert_eq!(p.culprits(bad), Some(vec![P::h]));
        assert_eq!(p.culprits(|_| false), None);
    }
}
