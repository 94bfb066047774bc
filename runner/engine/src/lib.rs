//! The polycmc engine: experiment files → sweeps → parallel runs → tables, plots, baselines,
//! SLURM scripts and reports. It knows no geometry: the experiment kinds live in the catalogue
//! crate (`polycmc-kinds`), which hands the engine a [`catalogue::Catalogue`]; the `polycmc`
//! binary is [`main`]`(&catalogue)`.
//!
//! Public surface: the modules the kinds are written against — [`kind`] (the
//! [`kind::ExperimentKind`] trait, parameters, rows, artefacts, errors), [`catalogue`] and
//! [`choice`] and [`variants`], with the `params!`, `choice!` and `variants!` macros —
//! plus, at this root, the CLI entry point and the few use cases the binary's tests and benchmarks drive in process (load, run,
//! sweep expansion, artefact writing). Every other module is private.
//!
//! Modules, bottom to top (a module uses only the ones before it):
//! - `error`, `canonical` (canonical and shortest round-trip text of values), `input`
//!   (bounded reading of regular files);
//! - `kind`, `choice`, `variants`, `catalogue`: the kinds' API;
//! - `sweep`: sweep tables to points;
//! - `config`: experiment files to [`Experiment`]s;
//! - `output`: what leaves a run — tables, artefacts, plots, point records, and the typed
//!   run files (`points.csv`, `expectations.csv`, `manifest.json`);
//! - `exec`: running points (pool, cache, isolation, lock);
//! - `baseline`: `check`, `bless` and `[[expect]]`;
//! - `app`: the use cases (run, finalize, check, bless, merge);
//! - `report`, `slurm`, `serve`: the HTML report (with its mesh viewers), SLURM scripts, and
//!   the local read-only HTTP server of a results directory;
//! - `cli`: the command line.

mod app;
mod baseline;
mod canonical;
pub mod catalogue;
pub mod choice;
mod cli;
mod config;
mod error;
mod exec;
mod input;
pub mod kind;
mod output;
mod report;
mod serve;
mod slurm;
mod sweep;
pub mod variants;

pub use app::{run, Dirs, Outcome};
pub use cli::main;
pub use config::{load, parse_override, Experiment, Override};
pub use error::{Error, Result};
pub use exec::RunOptions;
pub use output::artefacts::write as write_artefact;
pub use sweep::{
    axis_values, count as sweep_count, parse as parse_sweep, points as sweep_points, AxisValues, SweepError, SweepSpec,
};
