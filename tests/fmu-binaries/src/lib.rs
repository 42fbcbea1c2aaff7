//! What a shared library is, read from its headers: [`elf`] for the Linux
//! `.so` files, [`pe`] for the Windows DLLs, [`macho`] for the macOS
//! `.dylib` files, and [`glibc`] for comparing symbol versions.

pub mod elf;
pub mod glibc;
pub mod macho;
pub mod pe;
