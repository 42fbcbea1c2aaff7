//! Why a filter step failed.

use crate::maggi::ProjectionError;
use short_float::Short;

/// Failure of a prediction or an update.
#[derive(Clone, Debug, PartialEq)]
pub enum UkfError {
    /// A covariance that must be positive definite is not (named by `what`).
    NotPositiveDefinite { what: &'static str },
    /// A covariance that must be symmetric is not (named by `what`).
    NotSymmetric { what: &'static str },
    /// A state `[y, y']` off the constraints: the largest residuals on
    /// position and velocity level.
    OffConstraints { position: f64, velocity: f64 },
    /// A sigma point could not be brought back onto the constraints.
    Projection(ProjectionError),
    /// The model or measurement function returned NaN or infinity.
    NonFinite { what: &'static str },
    /// Vectors or matrices of the wrong size.
    Dimension {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    /// A setting that cannot work.
    InvalidSetting { name: &'static str, reason: String },
}

impl std::fmt::Display for UkfError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            UkfError::NotPositiveDefinite { what } => {
                write!(f, "the {what} is not positive definite")
            }
            UkfError::NotSymmetric { what } => write!(f, "the {what} is not symmetric"),
            UkfError::OffConstraints { position, velocity } => write!(
                f,
                "the estimate is off the constraints (residual {} on position, {} on velocity level)",
            Short(*position), Short(*velocity)),
            UkfError::Projection(e) => e.fmt(f),
            UkfError::NonFinite { what } => write!(f, "the {what} is not finite"),
            UkfError::Dimension {
                what,
                expected,
                got,
            } => write!(f, "{what} has dimension {got}, expected {expected}"),
            UkfError::InvalidSetting { name, reason } => write!(f, "setting '{name}': {reason}"),
        }
    }
}

impl std::error::Error for UkfError {}

impl From<ProjectionError> for UkfError {
    fn from(e: ProjectionError) -> Self {
        UkfError::Projection(e)
    }
}
