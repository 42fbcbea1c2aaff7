//! Physical parameters of the planar cable robot with their defaults (the
//! project's model, docs/model.md; `m_p` from the paper), declared once:
//! the names are those of the FMUs' parameters.

use mbs_numerics::parameters;

parameters! {
    /// Parameters of the cable robot (units: m, s, kg, N, rad).
    #[derive(Copy)]
    pub struct CableRobotParams {
        /// Platform mass (kg).
        m_p: "m_p", "kg", Positive, 18.9, "Platform mass";
        /// Platform inertia about its centre of gravity (kg m^2).
        i_p: "I_p", "kg.m2", Positive, 2.5, "Platform inertia about its centre of gravity";
        /// Trolley equivalent mass (kg).
        m_s: "m_s", "kg", Positive, 1000.0, "Trolley equivalent mass (reflected inertia of motor and gearbox)";
        /// Equivalent mass of one winch at its cable (kg).
        m_w: "m_w", "kg", Positive, 1000.0, "Equivalent mass of one winch at its cable";
        /// Trolley velocity-loop gain (N s/m).
        k_s: "k_s", "N.s/m", Positive, 2.0e4, "Trolley velocity-loop gain";
        /// Winch velocity-loop gain (N s/m).
        k_w: "k_w", "N.s/m", Positive, 2.0e4, "Winch velocity-loop gain";
        /// Half spacing of the cable exits on the trolley (m).
        a: "a", "m", NonNegative, 0.5, "Half spacing of the cable exits on the trolley";
        /// Half spacing of the attachment points on the platform (m).
        b: "b", "m", NonNegative, 0.5, "Half spacing of the attachment points on the platform";
        /// Height of the attachment points above the centre of gravity (m).
        h: "h", "m", NonNegative, 0.18, "Height of the attachment points above the platform's centre of gravity";
        /// Gravity (m/s^2), acting in +z.
        g: "g", "m/s2", NonNegative, 9.81, "Gravity (acts in +z, z points down)";
        /// Viscous damping of the platform in x (N s/m).
        d_x: "d_x", "N.s/m", NonNegative, 0.0, "Viscous damping of the platform in x";
        /// Viscous damping of the platform in z (N s/m).
        d_z: "d_z", "N.s/m", NonNegative, 0.0, "Viscous damping of the platform in z";
        /// Viscous damping of the platform rotation (N m s/rad).
        d_delta: "d_delta", "N.m.s/rad", NonNegative, 0.0, "Viscous damping of the platform rotation";
    }
}
