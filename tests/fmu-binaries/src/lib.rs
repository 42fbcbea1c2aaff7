//! What a shared library is, read from its headers: [`elf`] for the
//! linux64 `.so` files, [`pe`] for the win64 DLLs, and [`glibc`] for
//! comparing symbol versions.

pub mod elf;
pub mod glibc;
pub mod pe;
