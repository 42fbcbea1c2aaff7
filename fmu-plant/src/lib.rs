//! CableRobotPlant: the planar cable robot of Otto, Rückwald and Seifried as
//! an FMI 2.0 co-simulation FMU. The physics lives in `cable-robot`, the
//! multibody stepping in the `mbs-fmu` kit, the FMI machinery in
//! `fmi-export`; this crate names the robot's variables and writes its
//! sensors ([`plant`]).

pub mod plant;

/// The FMU's model type.
pub type Model = mbs_fmu::MultibodyPlant<plant::CableRobotPlant, 6, 2, 3>;

fmi_export::export_fmu!(crate::Model);
