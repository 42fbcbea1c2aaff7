//! CableRobotPlant FMU (under construction).
