//! Mesh exchange formats parsed from memory (the runner does the file I/O and the writing).

mod obj;

pub use obj::parse_obj;
