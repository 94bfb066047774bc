//! Experiment files: strict parsing with file/line/column in every error, `--set` overrides,
//! `include` of other files, sweep expansion and kind-side validation of every point — all before
//! anything runs.

pub mod columns;
mod load;
pub mod model;
pub mod spans;

pub use load::{load, parse_override, Experiment, Override, ResolvedPoint};
