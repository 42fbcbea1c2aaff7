//! Names of a model's physical quantities (coordinates, inputs, reaction
//! forces), with unit and description, declared once next to the model so
//! that every tool built on it (an FMU's variables, a plot's labels) uses
//! the same ones.

/// A named physical quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quantity {
    pub name: &'static str,
    /// Unit in the FMI notation (`m/s2`, `N.s/m`), `""` for none.
    pub unit: &'static str,
    pub description: &'static str,
}

impl Quantity {
    pub const fn new(name: &'static str, unit: &'static str, description: &'static str) -> Self {
        Quantity {
            name,
            unit,
            description,
        }
    }
}

/// A coordinate with its velocity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Coordinate {
    pub position: Quantity,
    pub velocity: Quantity,
}

impl Coordinate {
    pub const fn new(position: Quantity, velocity: Quantity) -> Self {
        Coordinate { position, velocity }
    }
}
