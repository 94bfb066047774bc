//! Experiment files: strict parsing with file/line/column in every error, `--set` overrides,
//! `include` of other files, sweep expansion and kind-side validation of every point — all before
//! anything runs.

pub mod columns;
pub mod limits;
mod load;
pub mod model;
mod points;
pub mod spans;

pub use limits::Limits;
pub use load::{load, load_limited, parse_override, Experiment, Override, ResolvedPoint};
pub use points::Points;
