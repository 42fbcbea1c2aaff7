//! The paper's two-degree-of-freedom controller, feedback half: LQR
//! designs on the Maggi/QR projection (LTI and LTV) and on the descriptor
//! form (Bender and Laub), each a gain on `[y, y']` for Eq. 30,
//! `u = u_d - K(t) (x - x_d(t))`.

pub mod lqr;
pub mod two_dof;

pub use lqr::{descriptor_lti, maggi_lti, maggi_ltv, GainTable, LqrError};
pub use two_dof::{
    ConfigError, ControllerConfig, ControllerOutputs, Mode, ReferenceSpec, TwoDofController,
};
