//! The `polycmc` command line: parses arguments, calls [`crate::app`], prints errors once. Exit status: 0 success; 1 bad input (file, key, argument) or I/O error; 2 some
//! sweep points failed; 3 a check against baselines or an `[[expect]]` reference failed.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

use crate::app::{self, Dirs, Outcome};
use crate::catalogue::Catalogue;
use crate::config::{self, Experiment, Override};
use crate::error::{Error, Result};
use crate::exec::RunOptions;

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
    /// Run (using the cache) and write the tables as the new baselines.
    Bless(CheckArgs),
    /// Parse and validate only; print the number of points.
    Validate(FileArgs),
    /// Print the expanded points with their ids and canonical parameters.
    Show(FileArgs),
    /// List every experiment kind with its parameters.
    List,
    /// Assemble the tables of a sharded run from the point records.
    Merge(MergeArgs),
    /// Write (not submit) a SLURM array job running the shards plus a dependent merge job.
    Slurm(SlurmArgs),
    /// Write the HTML report of a finished run: results/out/<name>/index.html (and an index page for a file with `include`).
    Report(ReportArgs),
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
struct FileArgs {
    /// Experiment file (TOML).
    file: PathBuf,
    /// Override a value: `params.n=30`, `sweep.n=[15,30]`, or a bare parameter `n=30` (fixes it).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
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
        Command::Bless(a) => run(cat, &a.run, Some((Mode::Bless, a.baselines.clone()))),
        Command::Validate(a) => {
            let exps = load(cat, &a)?;
            for e in &exps {
                println!("{}: kind {}, {} points", e.name, e.kind.name(), e.points.len());
            }
            println!(
                "ok: {} points in {} experiment(s)",
                exps.iter().map(|e| e.points.len()).sum::<usize>(),
                exps.len()
            );
            Ok(0)
        }
        Command::Show(a) => {
            for e in load(cat, &a)? {
                println!("# {} ({}), {} points", e.name, e.kind.name(), e.points.len());
                for p in &e.points {
                    println!("{} {} {}", p.index, p.id, crate::canonical::canonical_string(&p.canonical));
                }
            }
            Ok(0)
        }
        Command::List => {
            list(cat);
            Ok(0)
        }
        Command::Merge(a) => {
            let dirs = Dirs { out: a.out.clone(), baselines: None };
            let mut code = 0;
            for e in load(cat, &a.file)? {
                let outcome = app::merge(&e, &dirs, &a.from)?;
                println!("{}: merged {} points into {}", e.name, e.points.len(), dirs.out_dir(&e).display());
                code = code.max(expectation_code(&outcome));
            }
            Ok(code)
        }
        Command::Slurm(a) => slurm(cat, &a),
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
}

fn load(cat: &Catalogue, a: &FileArgs) -> Result<Vec<Experiment>> {
    let overrides: Vec<Override> = a.sets.iter().map(|s| config::parse_override(s)).collect::<Result<_>>()?;
    config::load(cat, &a.file, &overrides)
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
    let opts = RunOptions { jobs, force: a.force, shard, quiet: a.quiet };
    let dirs = Dirs { out: a.out.clone(), baselines: mode.as_ref().and_then(|m| m.1.clone()) };
    let mut code = 0u8;
    for e in &exps {
        let outcome = app::run(e, &dirs, &opts)?;
        if outcome.failed() > 0 {
            code = code.max(2);
        }
        if !outcome.plot_errors.is_empty() {
            code = code.max(1);
        }
        code = code.max(expectation_code(&outcome));
        match mode.as_ref().map(|m| m.0) {
            Some(Mode::Check) if outcome.failed() == 0 => code = code.max(report_check(e, &dirs, &outcome)),
            Some(Mode::Bless) if outcome.failed() == 0 => {
                let dir = app::bless(e, &dirs, &outcome)?;
                println!("{}: blessed {} table(s) into {}", e.name, outcome.tables.len(), dir.display());
            }
            Some(_) => eprintln!("{}: not compared: {} point(s) failed", e.name, outcome.failed()),
            None if shard.is_none() => {
                println!("{}: {} table(s) in {}", e.name, outcome.tables.len(), dirs.out_dir(e).display())
            }
            None => println!(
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

fn expectation_code(o: &Outcome) -> u8 {
    if o.failed_expectations() > 0 {
        3
    } else {
        0
    }
}

fn report_check(e: &Experiment, dirs: &Dirs, outcome: &Outcome) -> u8 {
    let diffs = app::check(e, dirs, outcome);
    if diffs.is_empty() {
        println!(
            "{}: {} table(s) match the baselines; {} expectation(s) hold",
            e.name,
            outcome.tables.len(),
            outcome.expectations.len()
        );
        return 0;
    }
    eprintln!("{}: {} difference(s) from {}:", e.name, diffs.len(), dirs.baseline_dir(e).display());
    for d in diffs.iter().take(50) {
        eprintln!("  {}: {}", d.table, d.message);
    }
    if diffs.len() > 50 {
        eprintln!("  … and {} more", diffs.len() - 50);
    }
    3
}

fn list(cat: &Catalogue) {
    for k in cat.iter() {
        println!("{}\n    {}", k.name(), k.doc());
        for p in k.params() {
            let default = p.default.map(|d| format!(" = {d}")).unwrap_or_else(|| " (required)".into());
            println!("    {:<20} {:<16}{default}\n        {}", p.name, p.ty, p.doc);
        }
        println!();
    }
    for g in cat.glossaries() {
        println!("{}", g.title);
        for (name, doc) in &g.entries {
            println!("    {name:<20} {doc}");
        }
        println!();
    }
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
        };
        let submit = crate::slurm::write_scripts(&spec, &out_parent.join(&e.name).join("slurm"))?;
        println!("{}", submit.display());
    }
    Ok(0)
}
