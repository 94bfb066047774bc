//! `topology`: combinatorial and curvature invariants of generated surfaces and OBJ files
//! (thesis §1.2 eqs. 1.1–1.4, Def. 19, Thm 20, Thm 42). Also `sleep`, a trivial kind for runner
//! tests and overhead benchmarks.

use crate::kind::{ExperimentKind, KindError, PointContext, PointOutput, Row};
use crate::params;

params! {
    /// Parameters of the `topology` kind.
    pub struct TopologyParams {
        /// Surface: square, disk, cylinder, catenoid, icosphere, torus, cube, pretzel, or obj.
        surface: String = "torus".to_string(),
        /// Resolution (grid cells, sectors or subdivision level, depending on the surface).
        resolution: usize = 8,
    }
}

/// The topology kind.
pub struct Topology;

impl ExperimentKind for Topology {
    type Params = TopologyParams;
    const NAME: &'static str = "topology";
    const DOC: &'static str =
        "v, e, f, Euler characteristic, genus, boundary components and the Gauss–Bonnet residual (ch. 1.2, 1.4)";
    fn run(p: &TopologyParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let _ = p;
        Err(KindError("not yet".into()))
    }
}

params! {
    /// Parameters of the `sleep` kind.
    pub struct SleepParams {
        /// Value echoed into the table.
        x: f64 = 0.0,
        /// Busy-work iterations (CPU-bound, for speedup benchmarks).
        work: u64 = 0,
        /// Fail on purpose when x equals this value (failure-isolation tests).
        fail_at: Option<f64> = None,
    }
}

/// A trivial kind: echoes x, optionally burns CPU, optionally fails.
pub struct Sleep;

impl ExperimentKind for Sleep {
    type Params = SleepParams;
    const NAME: &'static str = "sleep";
    const DOC: &'static str = "Trivial kind for runner tests and benchmarks: echoes x and x², burns `work` iterations";
    fn run(p: &SleepParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        if p.fail_at == Some(p.x) {
            return Err(KindError(format!("failing on purpose at x = {}", p.x)));
        }
        let mut acc = 0.0f64;
        for i in 0..p.work {
            acc = (acc + i as f64).sqrt();
        }
        let mut out = PointOutput::default();
        out.push("values", Row::new().float("x", p.x).float("x2", p.x * p.x).float("work_result", acc));
        Ok(out)
    }
}
