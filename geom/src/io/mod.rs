//! Mesh exchange formats parsed from and written to memory (the runner does the file I/O).

pub mod obj;
