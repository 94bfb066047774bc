//! Integration tests of the runner as a user meets it: a cache that survives rebuilds and
//! round-trips every float, errors before any work, `list` in TOML terms, bless guarded by the
//! expectations, and the examples of README.md and docs/ (docs/kinds.md generated from `list`).

mod common;

#[path = "../runner/source_hash.rs"]
mod source_hash;

use std::fs;
use std::path::Path;

use common::{polycmc, project_root, OutputText, Sandbox};

fn manifest(path: &Path) -> serde_json::Value {
    serde_json::from_str(&fs::read_to_string(path).unwrap()).unwrap()
}

fn statuses(m: &serde_json::Value) -> Vec<String> {
    m["points"].as_array().unwrap().iter().map(|p| p["status"].as_str().unwrap().to_string()).collect()
}

/// The source hash ignores modification times and sees every change of content, name or set of
/// files.
#[test]
fn source_hash_follows_content_not_builds() {
    let sb = Sandbox::new("srchash");
    sb.write("a/src/x.rs", "fn x() {}\n");
    sb.write("a/src/sub/y.rs", "fn y() {}\n");
    sb.write("a/Cargo.toml", "[package]\n");
    let root = sb.path("");
    let entries = ["a/Cargo.toml", "a/src"];
    let h0 = source_hash::hash_sources(&root, &entries).unwrap();
    std::thread::sleep(std::time::Duration::from_millis(20));
    sb.write("a/src/x.rs", "fn x() {}\n"); // rewritten, same bytes: a touch
    sb.write("a/src/.x.rs.swp", "editor junk"); // hidden files are not source
    assert_eq!(source_hash::hash_sources(&root, &entries).unwrap(), h0, "a touch keeps the hash");
    sb.write("a/src/x.rs", "fn x() { }\n");
    let h1 = source_hash::hash_sources(&root, &entries).unwrap();
    assert_ne!(h1, h0, "a content change changes it");
    sb.write("a/src/z.rs", "");
    assert_ne!(source_hash::hash_sources(&root, &entries).unwrap(), h1, "a new file changes it");
}

/// Run, then run a differently linked executable of the same source (a copy with extra bytes
/// appended: another inode, path and sha256, as after `cargo test` relinks the binary): nothing
/// is recomputed, and the manifest records both the (equal) code version and the (different)
/// executable hashes. The code version is the hash of the current result sources.
#[test]
fn cache_survives_a_relinked_binary_of_the_same_source() {
    let sb = Sandbox::new("relink");
    let file =
        sb.write("experiments/r.toml", "name = \"r\"\nkind = \"sleep\"\n[sweep]\nx = { linspace = [0.0, 1.0, 5] }\n");
    let (f, out) = (file.to_str().unwrap(), sb.path("out"));
    let first = polycmc(&["run", f, "--out", out.to_str().unwrap(), "-q"]);
    assert!(first.status.success(), "{}", first.stderr_text());
    let m1 = manifest(&out.join("r/manifest.json"));
    assert!(statuses(&m1).iter().all(|s| s == "ok"));

    let copy = sb.path("bin/polycmc-relinked");
    fs::create_dir_all(copy.parent().unwrap()).unwrap();
    let mut bytes = fs::read(common::BIN).unwrap();
    bytes.extend_from_slice(b"\0another link of the same source\0");
    fs::write(&copy, &bytes).unwrap();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        fs::set_permissions(&copy, fs::Permissions::from_mode(0o755)).unwrap();
    }
    let second = std::process::Command::new(&copy).args(["run", f, "--out", out.to_str().unwrap(), "-q"]).output();
    let second = second.unwrap();
    assert!(second.status.success(), "{}", second.stderr_text());
    let m2 = manifest(&out.join("r/manifest.json"));
    assert_eq!(statuses(&m2), vec!["cached"; 5], "nothing recomputed");
    assert_ne!(m1["executable_hash"], m2["executable_hash"], "the executables differ");
    assert_eq!(m1["code_version"], m2["code_version"]);
    let expected = source_hash::hash_sources(&project_root(), source_hash::RESULT_SOURCES).unwrap();
    assert_eq!(m1["code_version"].as_str().unwrap(), expected, "code version = hash of the result sources");
}

const FLOATS: &str = "name = \"fl\"\nkind = \"sleep\"\n[sweep]\nx = [nan, inf, -inf, -0.0, 5e-324, 1e308, 0.1]\n";

/// NaN, ±∞, −0.0, subnormals and 1e308 survive the record: a second run recomputes nothing and
/// writes the same CSV, the CSV spells them one fixed way, and a 2-shard run merges to the same
/// table.
#[test]
fn non_finite_and_extreme_floats_are_cached_and_merge() {
    let sb = Sandbox::new("floats");
    let file = sb.write("experiments/fl.toml", FLOATS);
    let f = file.to_str().unwrap();
    let out = sb.path("out");
    assert!(polycmc(&["run", f, "--out", out.to_str().unwrap(), "-q"]).status.success());
    let csv = fs::read_to_string(out.join("fl/values.csv")).unwrap();
    let again = polycmc(&["run", f, "--out", out.to_str().unwrap(), "-q"]);
    assert!(again.status.success(), "{}", again.stderr_text());
    assert!(!again.stderr_text().contains("warning"), "{}", again.stderr_text());
    assert_eq!(statuses(&manifest(&out.join("fl/manifest.json"))), vec!["cached"; 7]);
    assert_eq!(fs::read_to_string(out.join("fl/values.csv")).unwrap(), csv);
    // x, x² per row (x² of NaN is NaN, of −0 is 0, of 5e-324 underflows to 0, of 1e308 is ∞).
    let cols: Vec<(String, String)> = csv
        .lines()
        .skip(1)
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            (c[1].to_string(), c[2].to_string())
        })
        .collect();
    let want = [
        ("NaN", "NaN"),
        ("inf", "inf"),
        ("-inf", "inf"),
        ("-0.0", "0.0"),
        ("5e-324", "0.0"),
        ("1e308", "inf"),
        ("0.1", "0.010000000000000002"),
    ];
    assert_eq!(cols, want.map(|(a, b)| (a.to_string(), b.to_string())));

    let mut args = vec!["merge".to_string(), f.to_string(), "--out".into(), sb.path("merged").to_str().unwrap().into()];
    for i in 0..2 {
        let dir = sb.path(&format!("shard{i}"));
        let r = polycmc(&["run", f, "--out", dir.to_str().unwrap(), "--shard", &format!("{i}/2"), "-q"]);
        assert!(r.status.success(), "{}", r.stderr_text());
        args.extend(["--from".into(), dir.to_str().unwrap().into()]);
    }
    let merged = polycmc(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(merged.status.success(), "{}", merged.stderr_text());
    assert_eq!(fs::read_to_string(sb.path("merged/fl/values.csv")).unwrap(), csv);
}

/// A record edited by hand in its segment file is not trusted: the run names the file,
/// recomputes that point and keeps the others.
#[test]
fn an_edited_record_is_recomputed_with_a_warning() {
    let sb = Sandbox::new("edited");
    let file = sb.write("experiments/e.toml", "name = \"e\"\nkind = \"sleep\"\n[sweep]\nx = [2.5, 3.5]\n");
    let (f, out) = (file.to_str().unwrap(), sb.path("out"));
    assert!(polycmc(&["run", f, "--out", out.to_str().unwrap(), "-q"]).status.success());
    let csv = fs::read_to_string(out.join("e/values.csv")).unwrap();
    let (record, at, payload) = common::segment_records(&out.join("e/.cache"))
        .into_iter()
        .find(|(_, _, payload)| String::from_utf8_lossy(payload).contains("\"6.25\""))
        .expect("the record of x = 2.5");
    let edited = String::from_utf8(payload.clone()).unwrap().replace("\"6.25\"", "\"7.25\"");
    let mut bytes = fs::read(&record).unwrap();
    bytes[at + 40..at + 40 + payload.len()].copy_from_slice(edited.as_bytes());
    fs::write(&record, bytes).unwrap();
    let again = polycmc(&["run", f, "--out", out.to_str().unwrap(), "-q"]);
    let err = again.stderr_text();
    assert!(err.contains("warning") && err.contains(record.file_name().unwrap().to_str().unwrap()), "{err}");
    assert!(err.contains("checksum"), "{err}");
    assert_eq!(statuses(&manifest(&out.join("e/manifest.json"))), ["ok", "cached"]);
    assert_eq!(fs::read_to_string(out.join("e/values.csv")).unwrap(), csv, "the edit never reaches the table");
}

/// Fenced code blocks of a Markdown text: (info string, body).
fn code_blocks(md: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut lines = md.lines();
    while let Some(l) = lines.next() {
        if let Some(info) = l.strip_prefix("```") {
            let body: Vec<&str> = lines.by_ref().take_while(|l| !l.starts_with("```")).collect();
            out.push((info.trim().to_string(), body.join("\n")));
        }
    }
    out
}

/// The Markdown files whose examples are tested: README.md and docs/*.md except the generated
/// docs/kinds.md (checked by `kinds_doc_is_generated_from_list`).
fn documentation_files(root: &Path) -> Vec<std::path::PathBuf> {
    let mut files = vec![root.join("README.md")];
    let mut docs: Vec<_> = fs::read_dir(root.join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md") && !p.ends_with("kinds.md"))
        .collect();
    docs.sort();
    files.extend(docs);
    files
}

/// Runs one documented `polycmc …` command line through `sh` from the project root, the output
/// sent to `out`: files under experiments/ci/ run for real (`run`, `check`, `report`, `merge`,
/// `slurm`); any other file is the main job, minutes long, so its `run` is a `validate`.
fn run_documented_polycmc(root: &Path, line: &str, out: &Path) -> std::process::Output {
    let words: Vec<&str> = line.split_whitespace().collect();
    let ci = words.get(2).is_some_and(|f| f.starts_with("experiments/ci/"));
    let script = format!(
        "polycmc() {{ sub=$1; shift; case $sub in\n\
         run) if [ {ci} = true ]; then '{bin}' run \"$@\" --out '{out}' -q; else '{bin}' validate \"$@\"; fi ;;\n\
         bless) '{bin}' bless \"$@\" --out '{out}' --baselines '{out}/baselines' ;;\n\
         check|merge|report|slurm) '{bin}' $sub \"$@\" --out '{out}' ;;\n\
         *) '{bin}' $sub \"$@\" ;;\n\
         esac; }}\n{line}\n",
        bin = common::BIN,
        out = out.display(),
    );
    std::process::Command::new("sh").arg("-c").arg(script).current_dir(root).output().unwrap()
}

/// A documented `cargo …` line: `cargo run --release -- SUB FILE …` parses and validates its file
/// (`run` becomes `validate`: the full run is the main job, not a test); `cargo install --path
/// runner` installs a binary named `polycmc`; `cargo test`/`cargo bench` name a test or bench
/// target that exists, and every `VAR=value` before them is read by that target's source.
fn check_documented_cargo(root: &Path, line: &str) {
    let mut words: Vec<&str> = line.split_whitespace().collect();
    let env: Vec<&str> = words.iter().take_while(|w| w.contains('=')).map(|w| w.split('=').next().unwrap()).collect();
    words.drain(..env.len());
    let after = |flag: &str| words.iter().position(|w| *w == flag).map(|i| words[i + 1]);
    match words.get(1).copied() {
        Some("run") => {
            let dashes = words.iter().position(|w| *w == "--").expect("cargo run … -- ARGS");
            let mut args: Vec<String> = words[dashes + 1..].iter().map(|s| s.to_string()).collect();
            if args[0] == "run" {
                args[0] = "validate".into();
            }
            args[1] = root.join(&args[1]).to_str().unwrap().to_string();
            let v = polycmc(&args.iter().map(String::as_str).collect::<Vec<_>>());
            assert!(v.status.success(), "`{line}`: {}", v.stderr_text());
        }
        Some("install") => {
            assert_eq!(line, "cargo install --path runner", "untested command `{line}`");
            let manifest = fs::read_to_string(root.join("runner/Cargo.toml")).unwrap();
            assert!(manifest.contains("[[bin]]\nname = \"polycmc\""));
        }
        Some("test") if after("--test").is_none() => {
            assert_eq!(line, "cargo test --release --workspace", "untested command `{line}`");
        }
        Some(sub @ ("test" | "bench")) => {
            let (flag, section) = if sub == "test" { ("--test", "[[test]]") } else { ("--bench", "[[bench]]") };
            let target = after(flag).unwrap();
            let package = after("-p").unwrap_or("polycmc");
            let dir = if package == "polycmc" { "runner" } else { package };
            let manifest = fs::read_to_string(root.join(dir).join("Cargo.toml")).unwrap();
            assert!(
                manifest.contains(&format!("{section}\nname = \"{target}\"")),
                "`{line}`: {dir}/Cargo.toml has no {section} `{target}`"
            );
            let source = if sub == "test" {
                root.join(format!("tests/{target}.rs"))
            } else if package == "polycmc" {
                root.join(format!("runner/benches/{target}.rs"))
            } else {
                root.join(format!("{package}/benches/{target}.rs"))
            };
            let text = fs::read_to_string(&source).unwrap();
            for var in env {
                assert!(text.contains(&format!("\"{var}\"")), "`{line}`: {} never reads {var}", source.display());
            }
        }
        _ => panic!("untested command `{line}`"),
    }
}

/// Every example in README.md and docs/*.md is tested: each TOML block validates with `polycmc
/// validate` (written beside a link to the project's experiments/, so `include` paths resolve);
/// each `polycmc …` line of an `sh` block runs (see [`run_documented_polycmc`]) and succeeds, and
/// every `results/out/…` path the README names then exists; each `cargo …` line is checked by
/// [`check_documented_cargo`]; every subcommand and flag of the command synopsis is one that
/// `polycmc SUB --help` documents; the BibTeX entry has the title of the written citation.
#[test]
fn readme_examples_are_tested() {
    let root = project_root();
    let sb = Sandbox::new("readme");
    fs::create_dir_all(sb.path("studies")).unwrap();
    #[cfg(unix)]
    std::os::unix::fs::symlink(root.join("experiments"), sb.path("experiments")).unwrap();
    let out = sb.path("out");
    let mut tested = std::collections::BTreeMap::<&str, usize>::new();
    for doc in documentation_files(&root) {
        let name = doc.file_name().unwrap().to_string_lossy().into_owned();
        let text = fs::read_to_string(&doc).unwrap();
        for (n, (info, body)) in code_blocks(&text).iter().enumerate() {
            match info.as_str() {
                "toml" => {
                    let file = sb.write(&format!("studies/{}_{n}.toml", name.trim_end_matches(".md")), body);
                    let v = polycmc(&["validate", file.to_str().unwrap()]);
                    assert!(v.status.success(), "{name} TOML block {n} does not validate:\n{}", v.stderr_text());
                    *tested.entry("toml").or_default() += 1;
                }
                "sh" => {
                    for line in body.lines().map(str::trim).filter(|l| !l.is_empty() && !l.starts_with('#')) {
                        if line.starts_with("polycmc ") {
                            let r = run_documented_polycmc(&root, line, &out);
                            assert!(r.status.success(), "{name}: `{line}`:\n{}", r.stderr_text());
                            *tested.entry("polycmc").or_default() += 1;
                        } else if line.starts_with("cargo ") || line.split_whitespace().any(|w| w == "cargo") {
                            check_documented_cargo(&root, line);
                            *tested.entry("cargo").or_default() += 1;
                        } else {
                            panic!("{name}: untested command `{line}`");
                        }
                    }
                }
                "" => {
                    for line in body.lines().filter(|l| l.starts_with("polycmc ")) {
                        check_synopsis_line(line);
                        *tested.entry("synopsis").or_default() += 1;
                    }
                }
                "bibtex" => {
                    let title = body.lines().find_map(|l| l.trim().strip_prefix("title")).expect("a title");
                    let title = title.trim_start_matches([' ', '=', '{']).trim_end_matches([',', '}', ' ']);
                    assert!(text.contains(&format!("> K. Polthier, *{title}*")), "{name}: BibTeX title `{title}`");
                    *tested.entry("bibtex").or_default() += 1;
                }
                other => panic!("{name} code block {n} has an untested language `{other}`"),
            }
        }
        if name == "README.md" {
            for path in inline_code(&text).filter(|c| c.starts_with("results/out/") && !c.contains(['<', '*'])) {
                let made = out.join(path.trim_start_matches("results/out/"));
                assert!(made.exists(), "README names `{path}`, which its commands do not write");
                *tested.entry("output path").or_default() += 1;
            }
        }
    }
    let count = |k: &str| tested.get(k).copied().unwrap_or(0);
    assert!(
        count("toml") >= 10 && count("polycmc") >= 10 && count("cargo") >= 6 && count("synopsis") >= 9,
        "examples found: {tested:?}"
    );
    assert!(count("output path") >= 3 && count("bibtex") == 1, "examples found: {tested:?}");
}

/// The inline code spans of a Markdown text (single backticks).
fn inline_code(md: &str) -> impl Iterator<Item = &str> {
    md.split('`').skip(1).step_by(2)
}

/// A synopsis line `polycmc SUB [--flag …]… # comment`: SUB is a subcommand and its `--help`
/// documents every flag.
fn check_synopsis_line(line: &str) {
    let synopsis = line.split('#').next().unwrap();
    let sub = synopsis.split_whitespace().nth(1).unwrap();
    let help = polycmc(&[sub, "--help"]);
    assert!(help.status.success(), "`polycmc {sub}` is not a subcommand");
    let text = help.stdout_text();
    for flag in synopsis.split(|c: char| c.is_whitespace() || "[]".contains(c)) {
        if flag.starts_with("--") && !flag.starts_with("--set") || flag == "--set" {
            assert!(text.contains(flag), "`polycmc {sub} --help` does not document {flag}");
        }
    }
}

/// docs/kinds.md is `polycmc list KIND` for every kind `polycmc list` shows, then the named
/// surfaces, as the binary prints them. With POLYCMC_BLESS_DOCS=1 the test writes the file.
#[test]
fn kinds_doc_is_generated_from_list() {
    let all = polycmc(&["list"]);
    assert!(all.status.success(), "{}", all.stderr_text());
    let all = all.stdout_text();
    let kinds: Vec<&str> =
        all.lines().filter(|l| !l.is_empty() && l.chars().all(|c| c.is_ascii_lowercase() || c == '_')).collect();
    assert!(kinds.len() >= 10, "kinds found in `polycmc list`: {kinds:?}");
    let mut doc = String::from(
        "# Kinds\n\n<!-- Generated from `polycmc list`; regenerate with\n     \
         POLYCMC_BLESS_DOCS=1 cargo test --release -p polycmc --test ux kinds_doc -->\n\n\
         Every experiment kind with its parameters (TOML types and defaults) and the tables and columns it writes, as \
         `polycmc list KIND` prints them. Every table also has the columns `point` and the swept and derived \
         parameters first.\n\n",
    );
    for k in &kinds {
        doc.push_str(&format!("- [`{k}`](#{k})\n"));
    }
    doc.push_str("- [named surfaces](#named-surfaces)\n");
    for k in &kinds {
        let one = polycmc(&["list", k]);
        assert!(one.status.success(), "`polycmc list {k}`: {}", one.stderr_text());
        doc.push_str(&format!("\n## {k}\n\n```text\n{}\n```\n", one.stdout_text().trim_end()));
    }
    let glossary = all.split("\nnamed surfaces").nth(1).expect("the named-surface table");
    doc.push_str(&format!("\n## named surfaces\n\n```text\nnamed surfaces{}\n```\n", glossary.trim_end()));
    let path = project_root().join("docs/kinds.md");
    if std::env::var("POLYCMC_BLESS_DOCS").is_ok_and(|v| v == "1") {
        fs::write(&path, &doc).unwrap();
    }
    let committed = fs::read_to_string(&path).unwrap_or_default();
    if committed != doc {
        let (a, b): (Vec<&str>, Vec<&str>) = (committed.lines().collect(), doc.lines().collect());
        let at = a.iter().zip(&b).position(|(x, y)| x != y).unwrap_or(a.len().min(b.len()));
        panic!(
            "docs/kinds.md is stale: first difference at line {}:\n  committed: {:?}\n  generated: {:?}\n\
             regenerate it with POLYCMC_BLESS_DOCS=1 cargo test --release -p polycmc --test ux kinds_doc",
            at + 1,
            a.get(at),
            b.get(at)
        );
    }
}

/// `validate` rejects a plot column the kind does not write, with file:line:col, before any work.
#[test]
fn validate_checks_column_names_against_the_declared_tables() {
    let sb = Sandbox::new("columns");
    let base = "name = \"c\"\nkind = \"sleep\"\n[sweep]\nx = [1.0, 2.0]\n";
    let cases = [
        (
            "[[plots]]\nname = \"p\"\ntable = \"values\"\nx = \"hh\"\ny = \"x2\"\n",
            "8:1",
            "key `plots[0].x`",
            "no column `hh`",
        ),
        (
            "[[plots]]\nname = \"p\"\ntable = \"valuez\"\nx = \"x\"\ny = \"x2\"\n",
            "7:1",
            "plots[0].table",
            "no table `valuez`",
        ),
        (
            "[[plots]]\nname = \"p\"\ntable = \"values\"\nx = \"x\"\ny = \"x2\"\nseries = [\"x\", \"colour\"]\n",
            "10:",
            "plots[0].series[1]",
            "no column `colour`",
        ),
        ("[[expect]]\ntable = \"values\"\ncolumn = \"x3\"\nvalue = 1.0\n", "7:1", "expect[0].column", "no column `x3`"),
        ("[checks]\nignore = [\"secs\"]\n", "6:", "checks.ignore[0]", "`secs`"),
        ("[checks]\ncolumns.x4 = { abs = 1.0 }\n", "6:9", "checks.columns.x4", "`x4`"),
    ];
    for (i, (extra, at, key, msg)) in cases.iter().enumerate() {
        let file = sb.write(&format!("experiments/c{i}.toml"), &format!("{base}{extra}"));
        let out = polycmc(&["validate", file.to_str().unwrap()]);
        let err = out.stderr_text();
        assert_eq!(out.status.code(), Some(1), "case {i}: {err}");
        assert!(err.contains(&format!("c{i}.toml:{at}")), "case {i}: position missing in: {err}");
        assert!(err.contains(key) && err.contains(msg), "case {i}: {err}");
    }
    // Swept parameters and `point` are columns of every table.
    let ok = sb.write(
        "experiments/ok.toml",
        &format!(
            "{base}[[plots]]\nname = \"p\"\ntable = \"values\"\nx = \"point\"\ny = \"x\"\nwhere = {{ x = 1.0 }}\n"
        ),
    );
    let v = polycmc(&["validate", ok.to_str().unwrap()]);
    assert!(v.status.success(), "{}", v.stderr_text());
}

/// `list` speaks TOML: types, defaults as literals, tables and columns; `sleep` is hidden unless
/// named.
#[test]
fn list_prints_toml_types_defaults_and_tables() {
    let all = polycmc(&["list"]).stdout_text();
    assert!(!all.lines().any(|l| l == "sleep"), "the test-only kind is hidden");
    assert!(!all.contains(".to_string()") && !all.contains("String::new()") && !all.contains("consts::PI"), "{all}");
    let sq = polycmc(&["list", "square_spectrum"]);
    assert!(sq.status.success());
    let text = sq.stdout_text();
    assert!(text.contains("x0 = float  (default 3.141592653589793)"), "{text}");
    assert!(text.contains("n = integer ≥ 0  (default 15)"), "{text}");
    assert!(text.contains("observed_order = boolean  (default true)"), "{text}");
    let sleep = polycmc(&["list", "sleep"]).stdout_text();
    assert!(sleep.contains("fail_at = float, optional  (default unset)"), "{sleep}");
    assert!(sleep.contains("table `values`") && sleep.contains("x2"), "{sleep}");
    let bad = polycmc(&["list", "nope"]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(bad.stderr_text().contains("unknown kind `nope`"));
}

/// `bless` refuses while an `[[expect]]` fails; `--force-bless` writes anyway. Every line of
/// `expectations.csv` names its point and row.
#[test]
fn bless_is_refused_while_an_expectation_fails() {
    let sb = Sandbox::new("blessguard");
    let text = "name = \"g\"\nkind = \"sleep\"\n[sweep]\nx = [2.0, 3.0]\n[[expect]]\ntable = \"values\"\nwhere = { x = 3.0 }\ncolumn = \"x2\"\nvalue = 9.5\nabs = 0.1\n";
    let file = sb.write("experiments/g.toml", text);
    let f = file.to_str().unwrap();
    let refused = polycmc(&["bless", f, "-q"]);
    assert_eq!(refused.status.code(), Some(3));
    assert!(refused.stderr_text().contains("not blessed"), "{}", refused.stderr_text());
    assert!(!sb.path("results/baselines/g").exists(), "no baseline written");
    let csv = fs::read_to_string(sb.path("results/out/g/expectations.csv")).unwrap();
    assert_eq!(csv.lines().next().unwrap(), "expect,point,row,ok,detail");
    assert!(csv.lines().nth(1).unwrap().starts_with("0,1,1,false,"), "{csv}");
    let forced = polycmc(&["bless", f, "-q", "--force-bless"]);
    assert_eq!(forced.status.code(), Some(3), "the failing expectation still fails the command");
    assert!(sb.path("results/baselines/g/values.csv").is_file());
}

/// `polycmc show FILE | head -1` ends quietly on the closed pipe.
#[test]
fn show_into_a_closed_pipe_exits_quietly() {
    let sb = Sandbox::new("pipe");
    let file = sb
        .write("experiments/p.toml", "name = \"p\"\nkind = \"sleep\"\n[sweep]\nx = { linspace = [0.0, 1.0, 20000] }\n");
    let out = std::process::Command::new("sh")
        .arg("-c")
        .arg(format!(
            "'{}' show '{}' | head -1 >/dev/null; echo \"status ${{PIPESTATUS[0]:-?}}\"",
            common::BIN,
            file.display()
        ))
        .output()
        .unwrap();
    let err = out.stderr_text();
    assert!(!err.contains("panicked") && !err.contains("Broken pipe"), "{err}");
}

/// Every kind declares its tables, `list` shows enum choices in TOML terms, and a real
/// experiment with a mistyped plot column fails `validate` at the column's line and column.
#[test]
fn every_kind_declares_its_tables_and_validate_rejects_a_typo() {
    let all = polycmc(&["list"]).stdout_text();
    assert!(!all.contains("not declared"), "a kind without tables(): {all}");
    let sq = polycmc(&["list", "square_spectrum"]).stdout_text();
    assert!(sq.contains("operator = one of \"full\" | \"normal\"  (default \"full\")"), "{sq}");
    assert!(sq.contains("rel_error: |lambda − smooth| / smooth"), "{sq}");
    let sb = Sandbox::new("typo");
    let text = "name = \"x\"\nkind = \"square_spectrum\"\n[[plots]]\nname = \"p\"\ntable = \"spectrum\"\nx = \"hh\"\ny = \"lambda\"\n";
    let file = sb.write("experiments/x.toml", text);
    let out = polycmc(&["validate", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = out.stderr_text();
    assert!(err.contains("x.toml:6:1: key `plots[0].x`: table `spectrum` has no column `hh`"), "{err}");
}

/// A gallery key of another surface is rejected before any work, at its file:line:col, naming
/// the surfaces that take it (`neck` is the unduloid's); `list gallery` names the takers of each key.
#[test]
fn a_gallery_key_of_another_surface_is_rejected_naming_its_surfaces() {
    let sb = Sandbox::new("inert");
    let text = "name = \"g\"\nkind = \"gallery\"\n[params]\nsurface = \"enneper\"\nradius = 1.2\nneck = 0.3\n";
    let file = sb.write("experiments/g.toml", text);
    let out = polycmc(&["validate", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = out.stderr_text();
    assert!(
        err.contains(
            "g.toml:6:1: key `params.neck`: unknown field `neck`: surface = \"enneper\" does not take it; \
             surface = \"unduloid\" takes it"
        ),
        "{err}"
    );
    let list = polycmc(&["list", "gallery"]).stdout_text();
    assert!(list.contains("neck = float  (default 0.5)\n          (surface = unduloid) Neck radius"), "{list}");
    assert!(list.contains("(surface = trinoid | costa) Radius ρ of the cut-off circles"), "{list}");
}

/// The README's count of the main job's points and experiments is the one `validate` gives.
#[test]
fn readme_states_the_main_jobs_size() {
    let root = project_root();
    let readme = fs::read_to_string(root.join("README.md")).unwrap();
    let claim =
        readme.lines().find_map(|l| l.strip_prefix("# every thesis experiment: ")).expect("the main job's line");
    let out = polycmc(&["validate", root.join("experiments/thesis.toml").to_str().unwrap()]);
    let said = out.stdout_text();
    let counted = said.lines().find_map(|l| l.strip_prefix("ok: ")).expect("validate's summary");
    let counted = counted.replace(" experiment(s)", " experiments");
    assert_eq!(claim, counted, "README says `{claim}`, validate says `{said}`");
}
