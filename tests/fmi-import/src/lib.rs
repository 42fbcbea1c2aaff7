//! Checks run from tests/.
