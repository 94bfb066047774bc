//! A `cargo test`-driven fuzzer: the config loader, sweep
//! expansion and the OBJ reader on mutated and generated input, in process. Every input must give
//! a value or a typed error — a panic is a crash, and each execution must stay fast.
//!
//! Deterministic: a fixed xorshift seed per target, so a failure reproduces (the failing input is
//! printed). By default each target runs for `POLYCMC_FUZZ_SECONDS` (default 2) seconds; the
//! benchmark run is `POLYCMC_FUZZ_EXECS=1000000 cargo test --release --test fuzz -- --nocapture`
//! (each target then runs exactly that many executions and prints executions/s and peak memory).

mod common;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::time::{Duration, Instant};

use polycmc_engine::{axis_values, load, parse_override, parse_sweep, sweep_count, sweep_points, Override};

/// xorshift64*: small, fast, deterministic.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
}

/// Tokens that hit edge cases: extremes, separators, deep nesting, odd TOML.
const DICTIONARY: &[&str] = &[
    "9223372036854775807",
    "-9223372036854775808",
    "4294967296",
    "0",
    "-1",
    "1e308",
    "-1e-320",
    "nan",
    "inf",
    "[",
    "]",
    "{",
    "}",
    "=",
    ",",
    "\"",
    "'",
    "\n",
    "[[sweep.zip]]\n",
    "[[sweep.points]]\n",
    "[sweep]\n",
    "[derived]\n",
    "[params]\n",
    "{ range = [0, 1000000, 1] }",
    "{ linspace = [0.0, 1.0, 3] }",
    "{ geomspace = [1e-300, 1e300, 7] }",
    "((((((((((",
    "----------",
    "^",
    "include = [\"x.toml\"]\n",
    "\u{0}",
    "\u{feff}",
    "é",
    "[[plots]]\n",
    "x = 7\n",
];

fn mutate(rng: &mut Rng, seed: &[u8]) -> Vec<u8> {
    let mut s = seed.to_vec();
    for _ in 0..1 + rng.below(4) {
        let at = rng.below(s.len() + 1);
        match rng.below(6) {
            0 if !s.is_empty() => {
                let i = at.min(s.len() - 1);
                s[i] ^= 1 << rng.below(8);
            }
            1 => {
                let end = (at + rng.below(16)).min(s.len());
                s.drain(at..end);
            }
            2 => {
                let end = (at + rng.below(64)).min(s.len());
                let chunk = s[at..end].to_vec();
                s.splice(at..at, chunk);
            }
            3 => {
                let tok = rng.pick(DICTIONARY).repeat(if rng.below(50) == 0 { 5000 } else { 1 });
                s.splice(at..at, tok.bytes());
            }
            _ => {
                let tok = rng.pick(DICTIONARY).as_bytes();
                let end = (at + tok.len()).min(s.len());
                s.splice(at..end, tok.iter().copied());
            }
        }
    }
    s
}

/// Runs `generate` then `exec` on its input until the time budget or the execution count is
/// reached; fails on any panic or an execution slower than `slow`, printing the input.
fn fuzz<T: std::fmt::Debug>(
    name: &str,
    seed: u64,
    slow: Duration,
    mut generate: impl FnMut(&mut Rng) -> T,
    exec: impl Fn(&T),
) {
    let execs: Option<u64> = std::env::var("POLYCMC_FUZZ_EXECS").ok().and_then(|v| v.parse().ok());
    let seconds: f64 = std::env::var("POLYCMC_FUZZ_SECONDS").ok().and_then(|v| v.parse().ok()).unwrap_or(2.0);
    let mut rng = Rng(seed);
    let start = Instant::now();
    let (mut n, mut slowest) = (0u64, Duration::ZERO);
    while execs.map_or(start.elapsed().as_secs_f64() < seconds, |e| n < e) {
        let state = rng.0;
        let input = generate(&mut rng);
        let t = Instant::now();
        let outcome = catch_unwind(AssertUnwindSafe(|| exec(&input)));
        let dt = t.elapsed();
        assert!(outcome.is_ok(), "{name}: crash at execution {n} (rng state {state:#x}) on input:\n{input:?}");
        assert!(dt < slow, "{name}: execution {n} (rng state {state:#x}) took {dt:?} on input:\n{input:?}");
        slowest = slowest.max(dt);
        n += 1;
    }
    let rate = n as f64 / start.elapsed().as_secs_f64();
    let rss = peak_rss_mib();
    eprintln!("fuzz {name}: {n} executions, 0 crashes, {rate:.0}/s, slowest {slowest:?}, peak RSS {rss} MiB");
    assert!(rss < 4096, "memory stays bounded");
}

fn peak_rss_mib() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let kb = status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches(" kB").parse::<u64>().ok());
    kb.unwrap_or(0) / 1024
}

fn seeds(dir: &Path, ext: &str) -> Vec<Vec<u8>> {
    let mut out = Vec::new();
    for d in [dir.to_path_buf(), dir.join("ci")] {
        let mut files: Vec<_> = std::fs::read_dir(&d).into_iter().flatten().flatten().map(|e| e.path()).collect();
        files.sort();
        out.extend(
            files.iter().filter(|p| p.extension().is_some_and(|e| e == ext)).filter_map(|p| std::fs::read(p).ok()),
        );
    }
    assert!(!out.is_empty());
    out
}

#[test]
fn config_loader_survives_mutated_experiment_files() {
    let catalogue = polycmc_kinds::catalogue();
    let seeds = seeds(&common::project_root().join("experiments"), "toml");
    let sb = common::Sandbox::new("fuzz-config");
    let path = sb.path("experiments/f.toml");
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let overrides = ["n=25", "sweep.n=[1, 2]", "sweep.zip[0].n=[3]", "x.y=1", "sweep.points[9].x=1", "params=3"];
    fuzz(
        "config",
        0x5eed_c0f1,
        Duration::from_secs(20),
        |rng| {
            let seed = rng.pick(&seeds).clone();
            let text = String::from_utf8_lossy(&mutate(rng, &seed)).into_owned();
            let sets: Vec<&str> = (0..rng.below(3)).map(|_| *rng.pick(&overrides)).collect();
            (text, sets)
        },
        |(text, sets)| {
            std::fs::write(&path, text).unwrap();
            let sets: Vec<Override> = sets.iter().filter_map(|s| parse_override(s).ok()).collect();
            let _ = load(&catalogue, &path, &sets).map(|exps| exps.len());
        },
    );
}

/// A random sweep table: plain axes and zip groups with extreme generators, and a derived
/// expression from a small grammar (up to 400 levels deep).
fn random_sweep(rng: &mut Rng) -> (toml::Table, toml::Table) {
    let ints = [i64::MIN, i64::MAX, -1, 0, 1, 2, 3, 7, 1 << 62, -(1 << 62), 1_000_000];
    let value = |rng: &mut Rng| -> toml::Value {
        let i = |rng: &mut Rng| toml::Value::Integer(*rng.pick(&ints) / (1 + rng.below(3) as i64));
        let f = |rng: &mut Rng| {
            toml::Value::Float(*rng.pick(&[0.0, -0.0, 1e-300, 1e300, 0.5, -3.0, f64::NAN, f64::INFINITY]))
        };
        let generator = |name: &str, args: Vec<toml::Value>| {
            let mut t = toml::Table::new();
            t.insert(name.into(), toml::Value::Array(args));
            toml::Value::Table(t)
        };
        match rng.below(4) {
            0 => toml::Value::Array((0..rng.below(4)).map(|_| i(rng)).collect()),
            1 => {
                let args = (0..3).map(|_| i(rng)).collect();
                generator("range", args)
            }
            2 => {
                let args = vec![f(rng), f(rng), i(rng)];
                generator(rng.pick::<&str>(&["linspace", "geomspace"]), args)
            }
            _ => {
                let args = (0..rng.below(4)).map(|_| f(rng)).collect();
                generator("range", args)
            }
        }
    };
    let mut sweep = toml::Table::new();
    for k in 0..rng.below(4) {
        sweep.insert(format!("a{k}"), value(rng));
    }
    if rng.below(2) == 0 {
        let mut group = toml::Table::new();
        for k in 0..1 + rng.below(3) {
            group.insert(format!("z{k}"), value(rng));
        }
        sweep.insert("zip".into(), toml::Value::Array(vec![toml::Value::Table(group)]));
    }
    let mut derived = toml::Table::new();
    if rng.below(2) == 0 {
        let depth = rng.below(400);
        let mut e = String::from(*rng.pick(&["a0", "z0", "1", "pi", "q"]));
        for _ in 0..depth {
            e = match rng.below(5) {
                0 => format!("({e})"),
                1 => format!("-{e}"),
                2 => format!("{e} ^ 2"),
                3 => format!("max({e}, 1)"),
                _ => format!("{e} / a1"),
            };
        }
        derived.insert("d".into(), toml::Value::String(e));
    }
    (sweep, derived)
}

#[test]
fn sweep_expansion_counts_exactly_and_never_panics() {
    fuzz("sweep", 0x5eed_5eed, Duration::from_secs(2), random_sweep, |(sweep, derived)| {
        if let Ok(spec) = parse_sweep(sweep, derived) {
            if let Ok(n) = sweep_count(&spec) {
                let fixed = toml::Table::new();
                let points = sweep_points(&spec, &fixed, &|_| true).expect("count succeeded");
                // Expanding at most 200 points: the count is exact when it is small.
                let got = points.take(200).count();
                assert!(got == n.min(200), "count {n} but {got} points");
            }
        }
    });
}

#[test]
fn integer_ranges_match_brute_force_enumeration() {
    // Independent reference: walk start, start + step, … while strictly before stop.
    fuzz(
        "range",
        0x5eed_0a0a,
        Duration::from_secs(1),
        |rng| (rng.below(200) as i64 - 100, rng.below(200) as i64 - 100, rng.below(41) as i64 - 20),
        |&(s, e, st)| {
            let text = format!("x = {{ range = [{s}, {e}, {st}] }}");
            let table: toml::Table = toml::from_str(&text).unwrap();
            let got = axis_values(&table["x"]).map(|a| a.to_vec());
            let mut expected = Vec::new();
            let mut v = s;
            while st != 0 && ((st > 0 && v < e) || (st < 0 && v > e)) {
                expected.push(toml::Value::Integer(v));
                v += st;
            }
            match got {
                Ok(values) => assert_eq!(values, expected, "{text}"),
                Err(_) => assert!(expected.is_empty(), "{text}: rejected a range of {} values", expected.len()),
            }
        },
    );
}

#[test]
fn obj_reader_survives_mutated_meshes() {
    let mut seeds = seeds(&common::project_root().join("experiments/data"), "obj");
    seeds.push(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1\nf 1//1 3//1 2//1\n".to_vec());
    fuzz(
        "obj",
        0x5eed_0b1e,
        Duration::from_secs(2),
        |rng| {
            let seed = rng.pick(&seeds).clone();
            String::from_utf8_lossy(&mutate(rng, &seed)).into_owned()
        },
        |text| {
            if let Ok(s) = geom::io::parse_obj(text) {
                // Vertices are positions: never more than the `v` statements.
                let v_lines = text.lines().filter(|l| l.split_whitespace().next() == Some("v")).count();
                assert!(s.positions.len() <= v_lines, "{} vertices from {v_lines} `v` lines", s.positions.len());
            }
        },
    );
}

/// The PLY reader on mutated ASCII and binary files (the committed PLY meshes, and the octahedron
/// in binary little-endian): never a panic, and never more vertices or faces than the bytes hold
/// (every element takes at least one byte).
#[test]
fn ply_reader_survives_mutated_meshes() {
    let mut seeds = seeds(&common::project_root().join("experiments/data"), "ply");
    let mut binary = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n\
        property double z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n"
        .to_vec();
    for c in [0.0f64, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        binary.extend(c.to_le_bytes());
    }
    binary.push(3);
    for v in [0u32, 1, 2] {
        binary.extend(v.to_le_bytes());
    }
    seeds.push(binary);
    fuzz(
        "ply",
        0x5eed_0917,
        Duration::from_secs(2),
        |rng| {
            let seed = rng.pick(&seeds).clone();
            mutate(rng, &seed)
        },
        |bytes| {
            if let Ok(s) = geom::io::parse_ply(bytes) {
                assert!(s.positions.len() + s.mesh.face_count() <= bytes.len());
            }
        },
    );
}
