//! The `polycmc` command line: parses arguments, calls [`crate::app`], prints errors once. Exit status: 0 success; 1 bad input (file, key, argument) or I/O error; 2 some
//! sweep points failed; 3 a check against baselines or an `[[expect]]` reference failed; 128 + N
//! (143 SIGTERM, 130 SIGINT) stopped by signal N, finished points recorded (see [`crate::exec::stop`]).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

use crate::app::{self, Dirs, Outcome};
use crate::catalogue::{Catalogue, DynKind};
use crate::config::{self, Experiment, Override};
use crate::error::{Error, Result};
use crate::exec::isolate::Isolation;
use crate::exec::RunOptions;

/// `println!` that ends the process quietly when stdout is closed (`polycmc show FILE | head`).
macro_rules! say {
    ($($arg:tt)*) => {
        write_stdout(format_args!($($arg)*))
    };
}

fn write_stdout(args: std::fmt::Arguments) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_fmt(args).and_then(|_| out.write_all(b"\n")) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: writing to stdout: {e}");
        std::process::exit(1);
    }
}

#[derive(Parser)]
#[command(
    name = "polycmc",
    version,
    about = "Experiments of Polthier's 'Polyhedral Surfaces of Constant Mean Curvature'"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run an experiment file: expand the sweep, run missing points in parallel, write tables and plots.
    Run(RunArgs),
    /// Run (using the cache) and compare the tables with results/baselines/<name>/.
    Check(CheckArgs),
    /// Run (using the cache) and write the tables as the new baselines (refused while an [[expect]] fails).
    Bless(BlessArgs),
    /// Parse and validate only; print the number of points.
    Validate(FileArgs),
    /// Print the expanded points with their ids and canonical parameters.
    Show(FileArgs),
    /// List the experiment kinds: parameters (TOML types, defaults), tables and columns.
    List {
        /// Show only this kind.
        kind: Option<String>,
    },
    /// Assemble the tables of a sharded run from the point records.
    Merge(MergeArgs),
    /// Write (not submit) a SLURM array job running the shards plus a dependent merge job.
    Slurm(SlurmArgs),
    /// Write the HTML report of a finished run: results/out/<name>/index.html (and an index page for a file with `include`).
    Report(ReportArgs),
    /// Serve a report tree read-only over HTTP (default 127.0.0.1:8000), with /__progress showing running sweeps.
    Serve(ServeArgs),
    /// Internal: run one point in this (child) process for an isolating parent `run`.
    #[command(name = "__point", hide = true)]
    Point(PointArgs),
}

#[derive(Args)]
struct PointArgs {
    #[command(flatten)]
    file: FileArgs,
    /// Experiment name (of the file's experiments).
    #[arg(long)]
    name: String,
    /// Sweep index of the point.
    #[arg(long)]
    index: usize,
    /// The experiment's output directory (its cache receives the record).
    #[arg(long)]
    out: PathBuf,
    /// Address-space limit of this process (bytes, setrlimit RLIMIT_AS).
    #[arg(long)]
    address_space: Option<u64>,
}

#[derive(Args)]
struct ReportArgs {
    #[command(flatten)]
    file: FileArgs,
    /// Output parent directory of the run (default: <project>/results/out).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Baseline parent directory (default: <project>/results/baselines).
    #[arg(long)]
    baselines: Option<PathBuf>,
}

#[derive(Args)]
struct ServeArgs {
    /// Directory to serve (e.g. results/out); nothing outside it is reachable.
    dir: PathBuf,
    /// Address to listen on; anything but loopback exposes the files to the network.
    #[arg(long, default_value = "127.0.0.1")]
    bind: std::net::IpAddr,
    /// Port (0: any free port, printed at start).
    #[arg(long, default_value_t = 8000)]
    port: u16,
}

#[derive(Args)]
struct FileArgs {
    /// Experiment file (TOML).
    file: PathBuf,
    /// Override a value: `params.n=30`, `sweep.n=[15,30]`, `sweep.zip[0].k=[1,2]`, a bare parameter
    /// `n=30` (fixes it, also inside a zip group or point sets), or `NAME.n=30` for one experiment
    /// of an aggregate file (otherwise an override applies to every included file).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Reject (before any work) a point whose estimated peak memory exceeds this: `8G`, `512M`,
    /// bytes (default: half of this machine's RAM).
    #[arg(long, value_name = "SIZE")]
    max_memory: Option<String>,
    /// Reject (before any work) a point whose estimated work exceeds this many elementary
    /// operations, ≈ nanoseconds of one core (default: 2e11, about three minutes).
    #[arg(long, value_name = "OPS")]
    max_work: Option<String>,
}

impl FileArgs {
    /// The `--max-memory` / `--max-work` arguments as given, to pass on to another polycmc.
    fn limit_args(&self) -> Vec<String> {
        let flag = |name: &str, v: &Option<String>| -> Vec<String> {
            v.iter().flat_map(|v| [name.to_string(), v.clone()]).collect()
        };
        [flag("--max-memory", &self.max_memory), flag("--max-work", &self.max_work)].concat()
    }
}

#[derive(Args)]
struct RunArgs {
    #[command(flatten)]
    file: FileArgs,
    /// Worker threads (default: all cores).
    #[arg(long, short)]
    jobs: Option<usize>,
    /// Recompute points even if cached.
    #[arg(long)]
    force: bool,
    /// Run only shard I of N (`I/N`, 0-based): the points with index % N == I.
    #[arg(long, value_name = "I/N")]
    shard: Option<String>,
    /// Output parent directory (default: <project>/results/out).
    #[arg(long)]
    out: Option<PathBuf>,
    /// No progress output.
    #[arg(long, short)]
    quiet: bool,
    /// Also write the HTML report (as `polycmc report`).
    #[arg(long)]
    report: bool,
    /// Run every point in its own child process under an address-space limit (by default only
    /// points estimated above 1 GiB are), so that an allocation failure fails its point alone.
    #[arg(long)]
    isolate: bool,
    /// After SIGTERM or SIGINT, let running points finish for this many seconds, then kill them,
    /// write the manifest and the tables of what finished, and exit 128 + the signal number (a
    /// second signal exits at once).
    #[arg(long, value_name = "SECONDS", default_value_t = crate::exec::stop::DEFAULT_GRACE)]
    grace: f64,
}

#[derive(Args)]
struct CheckArgs {
    #[command(flatten)]
    run: RunArgs,
    /// Baseline parent directory (default: <project>/results/baselines).
    #[arg(long)]
    baselines: Option<PathBuf>,
}

#[derive(Args)]
struct BlessArgs {
    #[command(flatten)]
    check: CheckArgs,
    /// Write the baselines even though an [[expect]] reference fails.
    #[arg(long)]
    force_bless: bool,
}

#[derive(Args)]
struct MergeArgs {
    #[command(flatten)]
    file: FileArgs,
    /// Output parent directory of the merged run (default: <project>/results/out).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Further shard output parent directories to collect point records from.
    #[arg(long = "from")]
    from: Vec<PathBuf>,
}

#[derive(Args)]
struct SlurmArgs {
    #[command(flatten)]
    file: FileArgs,
    /// Number of array tasks (shards).
    #[arg(long)]
    array: usize,
    /// CPUs per task.
    #[arg(long, default_value_t = 1)]
    cpus_per_task: usize,
    /// Output parent directory (default: <project>/results/out).
    #[arg(long)]
    out: Option<PathBuf>,
    /// SLURM partition.
    #[arg(long)]
    partition: Option<String>,
    /// SLURM time limit per task (HH:MM:SS).
    #[arg(long)]
    time: Option<String>,
    /// Grace period of each task's run (`run --grace`); SLURM signals the task this many seconds
    /// plus five before its time limit (`#SBATCH --signal=B:TERM@…`).
    #[arg(long, value_name = "SECONDS", default_value_t = crate::exec::stop::DEFAULT_GRACE as u64)]
    grace: u64,
}

/// Runs the command line with the kinds of `catalogue`.
pub fn main(catalogue: &Catalogue) -> ExitCode {
    let cli = Cli::parse();
    match dispatch(catalogue, cli.command) {
        Ok(code) => ExitCode::from(code),
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
    }
}

fn dispatch(cat: &Catalogue, cmd: Command) -> Result<u8> {
    match cmd {
        Command::Run(a) => run(cat, &a, None),
        Command::Check(a) => run(cat, &a.run, Some((Mode::Check, a.baselines.clone()))),
        Command::Bless(a) => {
            let mode = if a.force_bless { Mode::ForceBless } else { Mode::Bless };
            run(cat, &a.check.run, Some((mode, a.check.baselines.clone())))
        }
        Command::Validate(a) => {
            let exps = load(cat, &a)?;
            for e in &exps {
                say!("{}: kind {}, {} points", e.name, e.kind.name(), e.points.len());
            }
            say!("ok: {} points in {} experiment(s)", exps.iter().map(|e| e.points.len()).sum::<usize>(), exps.len());
            Ok(0)
        }
        Command::Show(a) => {
            let exps = load(cat, &a)?;
            for e in &exps {
                say!("# {} ({}), {} points", e.name, e.kind.name(), e.points.len());
                let (mine, every): (Vec<&String>, Vec<&String>) =
                    e.overrides.iter().partition(|o| o.starts_with(&format!("{}.", e.name)));
                for o in mine {
                    say!("# --set {o} (this experiment only)");
                }
                for o in every {
                    let scope =
                        if exps.len() > 1 { " (applies to every included file; NAME.KEY=… targets one)" } else { "" };
                    say!("# --set {o}{scope}");
                }
                for p in e.points.iter() {
                    say!("{} {} {}", p.index, p.id, crate::canonical::canonical_string(&p.canonical));
                }
            }
            Ok(0)
        }
        Command::List { kind } => list(cat, kind.as_deref()),
        Command::Merge(a) => {
            let dirs = Dirs { out: a.out.clone(), baselines: None };
            let mut code = 0;
            for e in load(cat, &a.file)? {
                let outcome = app::merge(&e, &dirs, &a.from)?;
                say!("{}: merged {} points into {}", e.name, e.points.len(), dirs.out_dir(&e).display());
                code = code.max(expectation_code(&outcome));
            }
            Ok(code)
        }
        Command::Slurm(a) => slurm(cat, &a),
        Command::Point(a) => point(cat, &a),
        Command::Serve(a) => {
            crate::serve::serve(&a.dir, (a.bind, a.port).into(), |addr| {
                say!("serving {} at http://{addr}/ (progress: http://{addr}/__progress); Ctrl-C stops", a.dir.display())
            })?;
            say!("stopped");
            Ok(0)
        }
        Command::Report(a) => {
            let exps = load(cat, &a.file)?;
            let dirs = Dirs { out: a.out.clone(), baselines: a.baselines.clone() };
            println!("{}", crate::report::write(&a.file.file, &exps, &dirs)?.display());
            Ok(0)
        }
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Mode {
    Check,
    Bless,
    ForceBless,
}

fn load(cat: &Catalogue, a: &FileArgs) -> Result<Vec<Experiment>> {
    let overrides: Vec<Override> = a.sets.iter().map(|s| config::parse_override(s)).collect::<Result<_>>()?;
    let limits = config::Limits::from_flags(a.max_memory.as_deref(), a.max_work.as_deref())?;
    config::load_limited(cat, &a.file, &overrides, &limits)
}

fn parse_shard(s: &str) -> Result<(usize, usize)> {
    let bad = || Error::Usage(format!("--shard `{s}`: expected I/N with 0 ≤ I < N"));
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (i.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
}

fn run(cat: &Catalogue, a: &RunArgs, mode: Option<(Mode, Option<PathBuf>)>) -> Result<u8> {
    let exps = load(cat, &a.file)?;
    let shard = a.shard.as_deref().map(parse_shard).transpose()?;
    if shard.is_some() && mode.is_some() {
        return Err(Error::Usage("--shard is for `run`; check and bless need all points (use `merge` first)".into()));
    }
    let jobs = a.jobs.unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1));
    if jobs == 0 {
        return Err(Error::Usage("--jobs must be at least 1".into()));
    }
    let limits = config::Limits::from_flags(a.file.max_memory.as_deref(), a.file.max_work.as_deref())?;
    let isolation = Isolation { all: a.isolate, limits, ..Isolation::default() };
    if !(a.grace.is_finite() && a.grace >= 0.0) {
        return Err(Error::Usage(format!("--grace {}: expected a number of seconds ≥ 0", a.grace)));
    }
    let grace = std::time::Duration::from_secs_f64(a.grace);
    let opts = RunOptions { jobs, force: a.force, shard, quiet: a.quiet, isolation, grace };
    crate::exec::stop::install();
    let dirs = Dirs { out: a.out.clone(), baselines: mode.as_ref().and_then(|m| m.1.clone()) };
    let mut code = 0u8;
    for e in &exps {
        let outcome = app::run(e, &dirs, &opts)?;
        if let Some(sig) = outcome.interrupted {
            eprintln!("{}: interrupted; rerun the same command to compute the rest", e.name);
            return Ok(crate::exec::stop::exit_status(sig));
        }
        if outcome.failed() > 0 {
            code = code.max(2);
        }
        if !outcome.plot_errors.is_empty() {
            code = code.max(1);
        }
        code = code.max(expectation_code(&outcome));
        match mode.as_ref().map(|m| m.0) {
            Some(Mode::Check) if outcome.failed() == 0 => code = code.max(report_check(e, &dirs, &outcome)?),
            Some(Mode::Bless) if outcome.failed() == 0 && outcome.failed_expectations() > 0 => eprintln!(
                "{}: not blessed: {} [[expect]] reference(s) fail (see above); fix them, or pass --force-bless",
                e.name,
                outcome.failed_expectations()
            ),
            Some(Mode::Bless | Mode::ForceBless) if outcome.failed() == 0 => {
                let dir = app::bless(e, &dirs, &outcome)?;
                say!("{}: blessed {} table(s) into {}", e.name, outcome.tables.len(), dir.display());
            }
            Some(_) => eprintln!("{}: not compared: {} point(s) failed", e.name, outcome.failed()),
            None if shard.is_none() => {
                say!("{}: {} table(s) in {}", e.name, outcome.tables.len(), dirs.out_dir(e).display())
            }
            None => say!(
                "{}: shard {}/{} done; run `polycmc merge` when all shards are",
                e.name,
                shard.unwrap().0,
                shard.unwrap().1
            ),
        }
    }
    if a.report && shard.is_none() {
        println!("report: {}", crate::report::write(&a.file.file, &exps, &dirs)?.display());
    }
    Ok(code)
}

/// `__point`: the child side of process isolation (see [`crate::exec::isolate`]); prints one
/// JSON report line.
fn point(cat: &Catalogue, a: &PointArgs) -> Result<u8> {
    if let Some(bytes) = a.address_space {
        crate::exec::isolate::limit_address_space(bytes)
            .map_err(|e| Error::Other(format!("setrlimit(RLIMIT_AS, {bytes}): {e}")))?;
    }
    let exps = load(cat, &a.file)?;
    let exp =
        exps.iter().find(|e| e.name == a.name).ok_or_else(|| Error::Usage(format!("no experiment `{}`", a.name)))?;
    let report = crate::exec::run_child_point(exp, &a.out, a.index)?;
    say!("{}", serde_json::to_string(&report).map_err(|e| Error::Other(e.to_string()))?);
    Ok(0)
}

fn expectation_code(o: &Outcome) -> u8 {
    if o.failed_expectations() > 0 {
        3
    } else {
        0
    }
}

fn report_check(e: &Experiment, dirs: &Dirs, outcome: &Outcome) -> Result<u8> {
    let diffs = app::check(e, dirs, outcome)?;
    if diffs.is_empty() {
        say!(
            "{}: {} table(s) match the baselines; {} expectation(s) hold",
            e.name,
            outcome.tables.len(),
            outcome.expectations.len()
        );
        return Ok(0);
    }
    eprintln!("{}: {} difference(s) from {}:", e.name, diffs.len(), dirs.baseline_dir(e).display());
    for d in diffs.iter().take(50) {
        eprintln!("  {}: {}", d.table, d.message);
    }
    if diffs.len() > 50 {
        eprintln!("  … and {} more", diffs.len() - 50);
    }
    Ok(3)
}

/// `polycmc list [KIND]`: hidden (test-only) kinds only when named.
fn list(cat: &Catalogue, only: Option<&str>) -> Result<u8> {
    let kinds: Vec<&dyn DynKind> = match only {
        Some(name) => vec![cat.find(name).ok_or_else(|| {
            let names: Vec<_> = cat.iter().filter(|k| !k.hidden()).map(|k| k.name()).collect();
            Error::Usage(format!("unknown kind `{name}`; known kinds: {}", names.join(", ")))
        })?],
        None => cat.iter().filter(|k| !k.hidden()).collect(),
    };
    for k in kinds {
        say!("{}", describe_kind(k));
    }
    if only.is_none() {
        for g in cat.glossaries() {
            say!("{}", g.title);
            for (name, doc) in &g.entries {
                say!("    {name:<20} {doc}");
            }
            say!("");
        }
    }
    Ok(0)
}

/// One kind as `list` shows it: doc, parameters with TOML types and defaults, tables.
pub fn describe_kind(k: &dyn DynKind) -> String {
    let mut s = format!("{}\n    {}\n\n    parameters:\n", k.name(), k.doc());
    for p in k.params() {
        let default = p.default.as_ref().map(|d| format!("default {d}")).unwrap_or_else(|| "required".into());
        s.push_str(&format!("      {} = {}  ({default})\n          {}\n", p.name, p.toml_type(), p.doc));
    }
    let tables = k.tables();
    if tables.is_empty() {
        s.push_str("\n    tables: not declared (column names are checked after the run)\n");
    }
    for t in tables {
        s.push_str(&format!(
            "\n    table `{}` (`{}.csv`): point, the swept and derived parameters, then\n",
            t.name, t.name
        ));
        for c in t.columns {
            let unit = if c.unit.is_empty() { String::new() } else { format!(" [{}]", c.unit) };
            s.push_str(&format!("      {}{unit}: {}\n", c.name, c.doc));
        }
    }
    s
}

fn slurm(cat: &Catalogue, a: &SlurmArgs) -> Result<u8> {
    let exps = load(cat, &a.file)?;
    let exe = std::env::current_exe().map_err(|e| Error::Other(format!("cannot find own executable: {e}")))?;
    let file = std::path::absolute(&a.file.file).map_err(|e| Error::io(&a.file.file, e))?;
    for e in &exps {
        let out_parent = match &a.out {
            Some(o) => std::path::absolute(o).map_err(|err| Error::io(o, err))?,
            None => e.root.join("results/out"),
        };
        let spec = crate::slurm::SlurmSpec {
            exe: exe.clone(),
            file: file.clone(),
            name: e.name.clone(),
            out: out_parent.clone(),
            array: a.array,
            cpus_per_task: a.cpus_per_task.max(1),
            partition: a.partition.clone(),
            time: a.time.clone(),
            sets: a.file.sets.clone(),
            limits: a.file.limit_args(),
            grace: a.grace,
        };
        let submit = crate::slurm::write_scripts(&spec, &out_parent.join(&e.name).join("slurm"))?;
        say!("{}", submit.display());
    }
    Ok(0)
}
