//! The polycmc engine: experiment files → sweeps → parallel runs → tables, plots, baselines,
//! SLURM scripts and rendered images. It knows no geometry: the experiment kinds live in the
//! catalogue crate (`polycmc-kinds`), which hands the engine a [`catalogue::Catalogue`]; the
//! `polycmc` binary is `cli::main(&catalogue)`.

pub mod app;
pub mod baseline;
pub mod canonical;
pub mod catalogue;
pub mod choice;
pub mod cli;
pub mod config;
pub mod error;
pub mod exec;
pub mod input;
pub mod kind;
pub mod output;
pub mod render;
pub mod report;
pub mod serve;
pub mod slurm;
pub mod sweep;
