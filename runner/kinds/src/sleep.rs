//! `sleep`: a trivial kind for runner tests and overhead/speedup benchmarks.

use polycmc_engine::kind::{Estimate, ExperimentKind, KindError, PointContext, PointOutput, Row, TableDoc};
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
        /// Allocate and touch this many bytes when x equals `allocate_at` (allocation-failure
        /// isolation tests). Deliberately left out of the estimate: it plays a point whose
        /// estimate is too low.
        allocate: u64 = 0,
        /// The x at which `allocate` bytes are allocated.
        allocate_at: Option<f64> = None,
        /// Estimated peak memory reported to the runner (bytes; resource-limit tests).
        estimate_bytes: f64 = 0.0,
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
        if p.allocate_at == Some(p.x) {
            let bytes = usize::try_from(p.allocate).map_err(|e| KindError(e.to_string()))?;
            let mut block = vec![0u8; bytes];
            for i in (0..block.len()).step_by(4096) {
                block[i] = 1;
            }
            std::hint::black_box(&block);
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
    /// `estimate_bytes` as given and `work` iterations ( `allocate` deliberately not counted).
    fn estimate(p: &SleepParams) -> Estimate {
        Estimate::new(p.estimate_bytes, p.work as f64, &["estimate_bytes"])
    }
}
