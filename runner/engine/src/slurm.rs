//! `polycmc slurm`: writes (never submits) a SLURM job array running one shard per task, and a
//! merge job that depends on the whole array (`afterany`, so it also runs — and reports the
//! failures recorded in the shard manifests — when tasks fail). Without slurmdbd there is no
//! `sacct`; per-task status is in `manifest.shard-I-of-N.json` and the task logs.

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
}

/// Writes `task.sh`, `merge.sh` and `submit.sh` into `dir`; returns the path of `submit.sh`.
pub fn write_scripts(spec: &SlurmSpec, dir: &Path) -> Result<PathBuf> {
    if spec.array == 0 {
        return Err(Error::Usage("--array must be at least 1".into()));
    }
    let q = |p: &Path| shell_quote(&p.display().to_string());
    let sets: String = spec.sets.iter().map(|s| format!(" --set {}", shell_quote(s))).collect();
    let mut header = format!("#!/bin/bash\n#SBATCH --job-name=polycmc-{}\n", spec.name);
    if let Some(p) = &spec.partition {
        header.push_str(&format!("#SBATCH --partition={p}\n"));
    }
    if let Some(t) = &spec.time {
        header.push_str(&format!("#SBATCH --time={t}\n"));
    }
    let task = format!(
        "{header}#SBATCH --array=0-{last}\n#SBATCH --cpus-per-task={cpus}\n#SBATCH --output={logs}/task-%a.log\nset -euo pipefail\nexec {exe} run {file}{sets} --out {out} --shard \"${{SLURM_ARRAY_TASK_ID}}/{n}\" --jobs {cpus} --quiet\n",
        last = spec.array - 1,
        cpus = spec.cpus_per_task,
        logs = q(dir),
        exe = q(&spec.exe),
        file = q(&spec.file),
        out = q(&spec.out),
        n = spec.array,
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
