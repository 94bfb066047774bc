//! Straightest-geodesic throughput and wave-texture build time.
//!
//! Traces of 3 and 20 mean edge lengths from random face points in random directions on a
//! ~100k-face torus and icosphere, without recording (the throughput path), on one core and on
//! all cores (rayon). Baselines measured in the same run: the same traces with full recording
//! (points, segments, events), and geometry-central's tracer through potpourri3d
//! (bench/potpourri3d_trace.py, run by this bench on the same torus; PYTHON picks the interpreter)
//! with its per-call Python overhead — a zero-length trace — subtracted; skipped with a message
//! when potpourri3d is missing. Then the wave texture of the cube (source at a face centre,
//! T = 2.8) on a ~1024² atlas.

use std::f64::consts::TAU;
use std::time::Instant;

use geom::geodesics::{trace, TraceOptions};
use geom::geodesics::{Direction, FaceCharts, SurfacePoint, TangentVector};
use geom::surfaces;
use geom::waves::build_wave_texture;
use geom::waves::{DistanceCircles, TextureAtlas, WaveParams};
use glam::DVec2;
use rayon::prelude::*;

const TARGET_FACTOR: f64 = 1.5;

/// geometry-central's core time per trace in µs for 3 and 20 edge lengths (overhead-corrected), by
/// running bench/potpourri3d_trace.py now; `None` with a message when it cannot run.
fn geometry_central_core_us() -> Option<Vec<(f64, f64)>> {
    let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../bench/potpourri3d_trace.py");
    let out = std::process::Command::new(&python)
        .arg(&script)
        .env_remove("OPENBLAS_CORETYPE")
        .env_remove("OPENBLAS_L2_SIZE")
        .output();
    let out = match out {
        Ok(o) if o.status.success() => o,
        Ok(o) => {
            let why = String::from_utf8_lossy(&o.stderr).lines().last().unwrap_or("").to_string();
            println!("geometry-central peer skipped: {why}");
            return None;
        }
        Err(e) => {
            println!("geometry-central peer skipped: {python}: {e}");
            return None;
        }
    };
    let text = String::from_utf8_lossy(&out.stdout);
    let field = |line: &str, key: &str| -> Option<f64> {
        line.split_whitespace().find_map(|kv| kv.strip_prefix(key)?.strip_prefix('=')?.parse().ok())
    };
    let rows: Vec<(f64, f64)> = text
        .lines()
        .filter(|l| l.starts_with("RESULT"))
        .filter_map(|l| {
            println!(
                "geometry-central (potpourri3d): {} edge lengths: {} µs per call, {} µs overhead (zero-length trace)",
                field(l, "edges")?,
                field(l, "per_call_us")?,
                field(l, "overhead_us")?
            );
            Some((field(l, "edges")?, field(l, "core_us")?))
        })
        .collect();
    (!rows.is_empty()).then_some(rows)
}

fn starts(s: &FaceCharts, n: usize) -> Vec<TangentVector> {
    let mut state = 0x1234_5678_9abc_def0u64;
    let mut next = || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let f = ((next() * s.mesh.face_count() as f64) as usize).min(s.mesh.face_count() - 1);
            let (a, b) = (next(), next());
            let (a, b) = if a + b > 1.0 { (1.0 - a, 1.0 - b) } else { (a, b) };
            TangentVector {
                point: SurfacePoint::Face { face: f, bary: [1.0 - a - b, a, b] },
                direction: Direction::Face { face: f, dir: DVec2::from_angle(TAU * next()) },
            }
        })
        .collect()
}

fn rate(n: usize, f: impl FnOnce() -> f64) -> (f64, f64) {
    let t = Instant::now();
    let check = f();
    (n as f64 / t.elapsed().as_secs_f64(), check)
}

fn bench_surface(name: &str, surface: &geom::Surface, peer: Option<&[(f64, f64)]>) {
    let s = FaceCharts::new(surface).unwrap();
    let mean_edge = s.geometry.edge_lengths.iter().sum::<f64>() / s.geometry.edge_lengths.len() as f64;
    println!("{name}: {} faces, mean edge {mean_edge:.5}", s.mesh.face_count());
    for edges in [3.0, 20.0] {
        let len = edges * mean_edge;
        let n = if edges < 10.0 { 400_000 } else { 100_000 };
        let st = starts(&s, n);
        let fast = TraceOptions { record: false, ..TraceOptions::default() };
        let full = TraceOptions::default();
        let one = |opts: TraceOptions, st: &[TangentVector]| {
            st.iter().map(|t| trace(&s, t, len, &opts).unwrap().end_chart.1.x).sum::<f64>()
        };
        let (r1, c1) = rate(n, || one(fast, &st));
        let (rr, _) = rate(n / 4, || one(full, &st[..n / 4]));
        let (rp, cp) = rate(n, || st.par_chunks(4096).map(|c| one(fast, c)).collect::<Vec<f64>>().iter().sum::<f64>());
        assert!((c1 - cp).abs() <= 1e-9 * c1.abs().max(1.0), "parallel result differs");
        let threads = rayon::current_num_threads();
        let peer_core = peer.and_then(|p| p.iter().find(|(e, _)| *e == edges)).map(|&(_, us)| us);
        let versus = match peer_core {
            Some(us) => format!(
                "geometry-central core {:.2} µs/trace ({:.0}/s): ×{:.2} (target ×{TARGET_FACTOR})",
                us,
                1e6 / us,
                r1 * us * 1e-6
            ),
            None => "geometry-central: not measured on this surface".into(),
        };
        println!(
            "  {edges:>4} edge lengths: 1 core {r1:>10.0} traces/s ({:.2} µs) | recording {rr:>10.0} (×{:.2}) | \
             {threads} threads {rp:>10.0} (speed-up ×{:.2}) | {versus}",
            1e6 / r1,
            r1 / rr,
            rp / r1,
        );
    }
}

fn main() {
    // ~100k faces each: torus 384 × 130 × 2 = 99 840, icosphere level 7 = 327 680 / level 6 = 81 920.
    // The peer runs on the torus only (bench/potpourri3d_trace.py builds the same torus).
    let peer = geometry_central_core_us();
    bench_surface("torus R=3 r=1 (384×130)", &surfaces::torus(3.0, 1.0, 384, 130).unwrap(), peer.as_deref());
    bench_surface("icosphere level 6", &surfaces::icosphere(1.0, 6).unwrap(), None);
    bench_surface("icosphere level 7", &surfaces::icosphere(1.0, 7).unwrap(), None);

    let cube = surfaces::cube(2.0, 16).unwrap();
    let s = FaceCharts::new(&cube).unwrap();
    let delta = 0.0068;
    let t = Instant::now();
    let atlas = TextureAtlas::new(&s, delta, 1024).unwrap();
    let src = (0..s.mesh.vertex_count()).find(|&v| s.positions[v].distance(glam::DVec3::Z) < 1e-12).unwrap();
    let params = WaveParams {
        dt: 0.05,
        steps: 56,
        initial_particles: 32,
        max_spacing: 0.5 * delta,
        min_spacing: 0.1 * delta,
        min_angle: 1e-9,
        branch_curvature: 0.5,
        max_particles: 5_000_000,
        hit_distance: 0.1,
    };
    let mut wave = DistanceCircles::new(&s, SurfacePoint::Vertex(src), params).unwrap();
    let tex = build_wave_texture(&s, &mut wave, atlas).unwrap();
    let secs = t.elapsed().as_secs_f64();
    println!(
        "wave texture cube T=2.8: atlas {}×{} ({} base texels, δ = {delta}), {} fronts, ≤ {} particles: {secs:.2} s",
        tex.atlas.width,
        tex.atlas.height,
        tex.atlas.base_texel_count(),
        wave.stats.len(),
        wave.stats.iter().map(|s| s.particles).max().unwrap_or(0)
    );
}
