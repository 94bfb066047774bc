//! Mesh exchange formats parsed from memory (the runner does the file I/O and the writing).

mod obj;
mod ply;

pub use obj::parse_obj;
pub use ply::parse_ply;
