//! `sleep`: a trivial kind for runner tests and overhead/speedup benchmarks.

use polycmc_engine::kind::{ExperimentKind, KindError, PointContext, PointOutput, Row, TableDoc};
use polycmc_engine::params;

params! {
    /// Parameters of the `sleep` kind.
    pub struct SleepParams {
        /// Value echoed into the table.
        x: f64 = 0.0,
        /// Busy-work iterations (CPU-bound, for speedup benchmarks).
        work: u64 = 0,
        /// Fail on purpose when x equals this value (failure-isolation tests).
        fail_at: Option<f64> = None,
        /// Panic on purpose when x equals this value (panic-isolation tests).
        panic_at: Option<f64> = None,
        /// Sleep this many milliseconds (kill-and-resume tests).
        millis: u64 = 0,
    }
}

/// A trivial kind: echoes x, optionally burns CPU, fails, panics or sleeps.
pub struct Sleep;

impl ExperimentKind for Sleep {
    type Params = SleepParams;
    const NAME: &'static str = "sleep";
    const DOC: &'static str = "Trivial kind for runner tests and benchmarks: echoes x and x², burns `work` iterations";
    const HIDDEN: bool = true;
    fn tables() -> Vec<TableDoc> {
        vec![TableDoc::new(
            "values",
            &[
                ("x", "", "the parameter x, echoed"),
                ("x2", "", "x·x"),
                ("work_result", "", "result of the busy-work loop (x_{i+1} = √(x_i + i))"),
            ],
        )]
    }
    fn run(p: &SleepParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        if p.fail_at == Some(p.x) {
            return Err(KindError(format!("failing on purpose at x = {}", p.x)));
        }
        if p.panic_at == Some(p.x) {
            panic!("panicking on purpose at x = {}", p.x);
        }
        std::thread::sleep(std::time::Duration::from_millis(p.millis));
        let mut acc = 0.0f64;
        for i in 0..p.work {
            acc = (acc + i as f64).sqrt();
        }
        let mut out = PointOutput::default();
        out.push("values", Row::new().float("x", p.x).float("x2", p.x * p.x).float("work_result", acc));
        Ok(out)
    }
}
