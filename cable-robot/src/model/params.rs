//! Physical parameters of the planar cable robot with their defaults
//! (the project's model specification; `m_p` from the paper).

/// A parameter that cannot work, with the reason.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// Name of the offending parameter, as the FMUs call it.
    pub name: &'static str,
    /// Why it is refused.
    pub reason: String,
}

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "parameter '{}': {}", self.name, self.reason)
    }
}

impl std::error::Error for ParamError {}

/// Parameters of the cable robot (units: m, s, kg, N, rad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CableRobotParams {
    /// Platform mass (kg).
    pub m_p: f64,
    /// Platform inertia about its centre of gravity (kg m^2).
    pub i_p: f64,
    /// Trolley equivalent mass (kg).
    pub m_s: f64,
    /// Equivalent mass of one winch at its cable (kg).
    pub m_w: f64,
    /// Trolley velocity-loop gain (N s/m).
    pub k_s: f64,
    /// Winch velocity-loop gain (N s/m).
    pub k_w: f64,
    /// Half spacing of the cable exits on the trolley (m).
    pub a: f64,
    /// Half spacing of the attachment points on the platform (m).
    pub b: f64,
    /// Height of the attachment points above the centre of gravity (m).
    pub h: f64,
    /// Gravity (m/s^2), acting in +z.
    pub g: f64,
    /// Viscous damping of the platform in x (N s/m).
    pub d_x: f64,
    /// Viscous damping of the platform in z (N s/m).
    pub d_z: f64,
    /// Viscous damping of the platform rotation (N m s/rad).
    pub d_delta: f64,
}

impl Default for CableRobotParams {
    fn default() -> Self {
        Self {
            m_p: 18.9,
            i_p: 2.5,
            m_s: 1000.0,
            m_w: 1000.0,
            k_s: 2.0e4,
            k_w: 2.0e4,
            a: 0.5,
            b: 0.5,
            h: 0.18,
            g: 9.81,
            d_x: 0.0,
            d_z: 0.0,
            d_delta: 0.0,
        }
    }
}

impl CableRobotParams {
    /// Refuse parameters the model cannot work with.
    pub fn validate(&self) -> Result<(), ParamError> {
        let positive: [(&'static str, f64); 6] = [
            ("m_p", self.m_p),
            ("I_p", self.i_p),
            ("m_s", self.m_s),
            ("m_w", self.m_w),
            ("k_s", self.k_s),
            ("k_w", self.k_w),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(ParamError {
                    name,
                    reason: format!("must be a positive finite number, got {v}"),
                });
            }
        }
        let non_negative: [(&'static str, f64); 7] = [
            ("a", self.a),
            ("b", self.b),
            ("h", self.h),
            ("g", self.g),
            ("d_x", self.d_x),
            ("d_z", self.d_z),
            ("d_delta", self.d_delta),
        ];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ParamError {
                    name,
                    reason: format!("must be a finite number >= 0, got {v}"),
                });
            }
        }
        Ok(())
    }
}
