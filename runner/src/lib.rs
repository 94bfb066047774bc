//! The polycmc runner library: experiment files → sweeps → parallel runs → tables, plots,
//! baselines. The `polycmc` binary is a thin CLI over it.

pub mod kind;
pub mod kinds;
