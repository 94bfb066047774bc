//! The polycmc runner library: experiment files → sweeps → parallel runs → tables, plots,
//! baselines. The `polycmc` binary (src/main.rs) is a thin CLI over [`app`].

pub mod app;
pub mod baseline;
pub mod canonical;
pub mod config;
pub mod error;
pub mod exec;
pub mod kind;
pub mod kinds;
pub mod output;
pub mod render;
pub mod slurm;
pub mod sweep;
