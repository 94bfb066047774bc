//! `polycmc slurm`: writes (never submits) a SLURM job array running one shard per task, and a
//! merge job that depends on the whole array (`afterany`, so it also runs — and reports the
//! failures recorded in the shard manifests — when tasks fail). Without slurmdbd there is no
//! `sacct`; per-task status is in `manifest.shard-I-of-N.json` and the task logs.
//!
//! A task `exec`s `polycmc run`, so the batch step's signals reach the runner itself:
//! `--signal=B:TERM@<grace + 5>` has SLURM send SIGTERM that many seconds before the time limit,
//! and preemption or `scancel --signal=TERM` send it at once; the runner then stops gracefully
//! within `--grace` (see `exec::stop`), recording its finished points. `--requeue` lets SLURM
//! requeue a preempted task, which (like a resubmission) computes only the points not yet in its
//! cache; `--open-mode=append` keeps the log of the earlier attempt.

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::output::write_atomic;

/// What the scripts run.
#[derive(Debug, Clone)]
pub struct SlurmSpec {
    /// The polycmc executable (absolute).
    pub exe: PathBuf,
    /// The experiment file (absolute).
    pub file: PathBuf,
    /// Experiment name (job names, directories).
    pub name: String,
    /// Output parent directory (absolute), passed as `--out`.
    pub out: PathBuf,
    /// Number of array tasks = shards.
    pub array: usize,
    /// CPUs per task (= `--jobs` of each shard).
    pub cpus_per_task: usize,
    /// Optional partition.
    pub partition: Option<String>,
    /// Optional time limit (`HH:MM:SS`).
    pub time: Option<String>,
    /// `--set` overrides, passed through verbatim.
    pub sets: Vec<String>,
    /// Resource-limit arguments (`--max-memory 8G`, `--max-work 1e14`), passed through verbatim.
    pub limits: Vec<String>,
    /// Grace period of each shard run (`--grace`, whole seconds): SLURM signals the task
    /// (`--signal=B:TERM@grace+5`) that long plus five seconds before its time limit.
    pub grace: u64,
}

/// Writes `task.sh`, `merge.sh` and `submit.sh` into `dir`; returns the path of `submit.sh`.
pub fn write_scripts(spec: &SlurmSpec, dir: &Path) -> Result<PathBuf> {
    if spec.array == 0 {
        return Err(Error::Usage("--array must be at least 1".into()));
    }
    validate(spec, dir)?;
    let q = |p: &Path| shell_quote(&p.display().to_string());
    let sets: String = spec.sets.iter().map(|s| format!(" --set {}", shell_quote(s))).collect::<String>()
        + &spec.limits.iter().map(|s| format!(" {}", shell_quote(s))).collect::<String>();
    let mut header = format!("#!/bin/bash\n#SBATCH --job-name=polycmc-{}\n", spec.name);
    if let Some(p) = &spec.partition {
        header.push_str(&format!("#SBATCH --partition={p}\n"));
    }
    if let Some(t) = &spec.time {
        header.push_str(&format!("#SBATCH --time={t}\n"));
    }
    let task = format!(
        "{header}#SBATCH --array=0-{last}\n#SBATCH --cpus-per-task={cpus}\n#SBATCH --output={logs}/task-%a.log\n#SBATCH --open-mode=append\n#SBATCH --signal=B:TERM@{warn}\n#SBATCH --requeue\nset -euo pipefail\nexec {exe} run {file}{sets} --out {out} --shard \"${{SLURM_ARRAY_TASK_ID}}/{n}\" --jobs {cpus} --quiet --grace {grace}\n",
        last = spec.array - 1,
        cpus = spec.cpus_per_task,
        logs = q(dir),
        exe = q(&spec.exe),
        file = q(&spec.file),
        out = q(&spec.out),
        n = spec.array,
        grace = spec.grace,
        warn = spec.grace + 5,
    );
    let merge = format!(
        "{header}#SBATCH --cpus-per-task=1\n#SBATCH --output={logs}/merge.log\nset -euo pipefail\nexec {exe} merge {file}{sets} --out {out}\n",
        logs = q(dir),
        exe = q(&spec.exe),
        file = q(&spec.file),
        out = q(&spec.out),
    );
    let submit = format!(
        "#!/bin/bash\n# Submits the array and its merge job; prints both job ids.\nset -euo pipefail\ncd {dir}\narray=$(sbatch --parsable task.sh)\nmerge=$(sbatch --parsable --dependency=afterany:${{array}} merge.sh)\necho \"array=${{array}} merge=${{merge}}\"\n",
        dir = q(dir)
    );
    for (name, text) in [("task.sh", task), ("merge.sh", merge), ("submit.sh", submit.clone())] {
        let path = dir.join(name);
        write_atomic(&path, text.as_bytes())?;
        set_executable(&path)?;
    }
    Ok(dir.join("submit.sh"))
}

/// Every value written into a script is checked: no control characters anywhere (a newline in
/// a path would start a line of its own in the script, which bash runs — quoting does not help),
/// and the `#SBATCH` values, which are not quoted, have SLURM's own formats.
fn validate(spec: &SlurmSpec, dir: &Path) -> Result<()> {
    let paths = [
        ("the executable path", &spec.exe),
        ("the experiment file path", &spec.file),
        ("--out", &spec.out),
        ("the script directory", &dir.to_path_buf()),
    ];
    for (what, p) in paths {
        no_control(what, &p.display().to_string())?;
    }
    no_control("the experiment name", &spec.name)?;
    for s in &spec.sets {
        no_control("--set", s)?;
    }
    for s in &spec.limits {
        no_control("a resource limit", s)?;
    }
    if let Some(p) = &spec.partition {
        no_control("--partition", p)?;
        let word = |w: &str| !w.is_empty() && w.chars().all(|c| c.is_ascii_alphanumeric() || "_.-".contains(c));
        if !p.split(',').all(word) {
            return Err(Error::Usage(format!(
                "--partition `{p}`: expected partition names (letters, digits, _ . -), separated by commas"
            )));
        }
    }
    if let Some(t) = &spec.time {
        no_control("--time", t)?;
        if !valid_time(t) {
            return Err(Error::Usage(format!(
                "--time `{t}`: expected MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS or UNLIMITED"
            )));
        }
    }
    Ok(())
}

fn no_control(what: &str, value: &str) -> Result<()> {
    match value.chars().find(|c| c.is_control()) {
        Some(c) => Err(Error::Usage(format!(
            "{what} `{}` contains the control character {c:?}, which cannot be written into a job script",
            value.escape_debug()
        ))),
        None => Ok(()),
    }
}

/// SLURM's `--time` formats (sbatch(1)): `M`, `M:S`, `H:M:S`, `D-H`, `D-H:M`, `D-H:M:S`, with
/// decimal fields, or `UNLIMITED` / `INFINITE`.
fn valid_time(t: &str) -> bool {
    if matches!(t, "UNLIMITED" | "INFINITE") {
        return true;
    }
    let digits = |f: &str| !f.is_empty() && f.len() <= 9 && f.bytes().all(|b| b.is_ascii_digit());
    let (days, clock) = match t.split_once('-') {
        Some((d, c)) => (Some(d), c),
        None => (None, t),
    };
    let fields: Vec<&str> = clock.split(':').collect();
    days.is_none_or(digits) && !fields.is_empty() && fields.len() <= 3 && fields.iter().all(|f| digits(f))
}

fn set_executable(path: &Path) -> Result<()> {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o755)).map_err(|e| Error::io(path, e))
}

/// Single-quotes a string for bash.
pub fn shell_quote(s: &str) -> String {
    if !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || "/._-+=:,@".contains(c)) {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_formats() {
        for ok in ["30", "30:00", "1:00:00", "2-0", "2-12:30", "2-12:30:00", "UNLIMITED"] {
            assert!(valid_time(ok), "{ok}");
        }
        for bad in ["", "1:2:3:4", "1h", "-1", "1-", "1:00\nrm -rf ~", "1 2"] {
            assert!(!valid_time(bad), "{bad:?}");
        }
    }
}
