//! Memory and work models shared by the kinds' [`ExperimentKind::estimate`]s: what a point
//! allocates and loops over, as functions of its size, calibrated against the peak resident
//! memory (VmHWM, `/usr/bin/time -f %M`) of `polycmc run` on one point, release build, this
//! machine (2 cores, 24 GiB). Each model is within a factor ~2 of the measurement and above it:
//!
//! | model | measured point | VmHWM | model |
//! |---|---|---|---|
//! | [`BASE`] | topology cube n = 8 | 62 MiB | 64 MiB |
//! | [`mesh`] | topology cube n = 200 / 400 / 800 (f = 0.48 M / 1.9 M / 7.7 M) | 102 / 378 / 1491 MiB | 178 / 522 / 1895 MiB |
//! | [`mesh`] | topology torus_2to1 n = 400 / 800 (f = 0.64 M / 2.56 M) | 148 / 569 MiB | 217 / 674 MiB |
//! | [`dense_eigen`] | square_spectrum n = 20 / 28 full (dim 1083 / 2187), n = 40 normal dense (1521) | 96 / 350 / 189 MiB | 153 / 429 / 241 MiB |
//! | [`sparse_eigen`] | square_spectrum n = 60 / 120 full sparse (dim 10 443 / 42 483) | 86 / 224 MiB | 104 / 251 MiB |
//! | [`sparse_eigen`] | catenoid_spectrum 448 × 321 normal sparse, 20 modes (dim 142 912; block Krylov–Schur) | 550 MiB | 764 MiB |
//!
//! Work models count nanoseconds of one core of this machine (≈ elementary operations at the
//! ~10⁹ per second these kernels reach), calibrated against the wall time of the same runs:
//!
//! | model | measured points (wall time, one thread) | model / measured |
//! |---|---|---|
//! | [`mesh_work`] | topology torus_2to1 n = 400 / 800 (f = 0.64 M / 2.56 M): 4.45 / 18.5 s | 1.44 / 1.38 |
//! | [`geodesic_polygons`] | cube n = 6, 10 corners, 10⁴ / 3·10⁴ polygons: 4.19 / 12.1 s | 1.86 / 1.87 |
//! | [`geodesic_polygons`] | cube n = 12, 10 corners, 10³ / 10⁴ polygons: 3.70 / 37.0 s; n = 24, 200: 37.1 s | 1.51 / 1.43 / 1.22 |
//! | [`geodesic_polygons`] | cube n = 6, 8 polygons of 10³ / 10⁴ / 3·10⁴ corners: 0.73 / 4.67 / 11.8 s | 1.12 / 1.18 / 1.35 |
//!
//! | [`bisection_hierarchy`] | hierarchy adaptive, tolerance 10⁻⁴ / 10⁻⁵ (1.0·10⁵ / 9.8·10⁵ triangles): 0.25 / 2.88 s | 1.34 / 1.17 |
//! | [`bisection_hierarchy`] | hierarchy interpolation, 2 / 3 keys, tolerance 10⁻⁴ (union 0.98 / 1.30·10⁵): 0.97 / 1.25 s | 1.42 / 1.47 |
//! | [`harmonic_conjugation`] | conjugation lawson r = 64 / 128 / 256, 5 / 5 / 1 steps: 0.56 / 3.48 / 19.9 s; r = 64, 50 steps: 3.42 s | 1.14 / 1.37 / 1.06 / 1.05 |
//! | [`harmonic_conjugation`] | conjugation clifford r = 64 / 128, octant r = 64 / 128, catenoid r = 64 / 256 (5 steps): 0.38 / 3.71, 0.21 / 1.33, 0.07 / 2.47 s | 1.68 / 1.29, 1.14 / 1.17, 1.39 / 1.24 |
//! | [`mesh_spectrum`] | mesh_spectrum, catenoid OBJ of 1536 / 2·10⁴ / 8·10⁴ vertices, 8 modes, normal: 0.06 / 0.48 / 2.52 s; full (1536 / 2·10⁴): 0.57 / 50.6 s | 1.1–1.5 |
//!
//! (these from the CPU time of one-thread runs, `/usr/bin/time -f %U`, on a loaded machine), and
//! with the polygons' memory: 10⁴ / 3·10⁴ polygons 88 / 140 MiB, 3·10⁴ corners 96 MiB (model 1.2–1.4×).
//! A polygon's cost grows as f^2.8 with the faces f of the mesh at a fixed geodesic radius (the
//! region and holonomy walks, and the admissibility scan, over the faces the ring encloses).
//!
//! and the 448 × 321 full catenoid operator (428 736 unknowns, certified slicing), which the
//! experiment's own notes put at ~2 GB: the model gives 2.3 GiB.
//!
//! [`ExperimentKind::estimate`]: polycmc_engine::kind::ExperimentKind::estimate

use geom::spectra::SolverChoice;

/// Resident memory of the `polycmc` process before a point allocates anything (bytes).
pub const BASE: f64 = 64.0 * 1048576.0;

/// Bytes per face of a generated surface with its connectivity, geometry and per-face data
/// (measured 170–190 B per face at 2–8 M faces of the cube, 210 B on the torus; 250 B leaves
/// headroom).
const MESH_BYTES_PER_FACE: f64 = 250.0;

/// Peak memory of building and evaluating a triangle mesh with `faces` faces (bytes).
pub fn mesh(faces: f64) -> f64 {
    BASE + MESH_BYTES_PER_FACE * faces
}

/// Work of building a generated surface and its per-face data (ns per face, measured 7.0–7.2).
const MESH_WORK_PER_FACE: f64 = 1e4;

/// Work of building and evaluating a triangle mesh with `faces` faces.
pub fn mesh_work(faces: f64) -> f64 {
    MESH_WORK_PER_FACE * faces
}

/// Work of a point that builds face charts (process start, charts, table): 0.3 s.
const GEODESIC_BASE_WORK: f64 = 3e8;

/// Work per corner of a geodesic polygon (the corner's geodesic from the centre and its side;
/// 30–60 µs measured).
const GEODESIC_CORNER_WORK: f64 = 6.5e4;

/// Memory of a polygon's table row, and of one corner while its polygon is traced (bytes;
/// 2.7 KB and ~90 B measured).
const GEODESIC_ROW_BYTES: f64 = 3000.0;
const GEODESIC_CORNER_BYTES: f64 = 150.0;

/// (Memory, work) of `polygons` geodesic polygons of `corners` corners on a mesh of `faces` faces
/// (Thm 42, Lemma 47): the charts, one row per polygon and the corners of all, plus per polygon
/// 4·10⁻³·f^2.8 (the walks over the enclosed faces) and per corner [`GEODESIC_CORNER_WORK`].
pub fn geodesic_polygons(faces: f64, polygons: f64, corners: f64) -> (f64, f64) {
    let bytes = mesh(faces) + 16.0 * 1048576.0 + polygons * (GEODESIC_ROW_BYTES + GEODESIC_CORNER_BYTES * corners);
    let per_polygon = geodesic_ring_work(faces) + GEODESIC_CORNER_WORK * corners;
    (bytes, GEODESIC_BASE_WORK + mesh_work(faces) + polygons * per_polygon)
}

/// Work of one polygon's walks over the faces its ring encloses, on a mesh of `faces` faces.
fn geodesic_ring_work(faces: f64) -> f64 {
    4e-3 * faces.powf(2.8)
}

/// The parameters [`geodesic_polygons`]' work grows with, the dominant first: `resolution` when
/// the walks over the enclosed faces outweigh the corners, else the larger of `polygons` and
/// `corners`.
pub fn geodesic_polygon_drivers(faces: f64, polygons: f64, corners: f64) -> &'static [&'static str] {
    if geodesic_ring_work(faces) > GEODESIC_CORNER_WORK * corners {
        &["resolution", "polygons", "corners"]
    } else if polygons >= corners {
        &["polygons", "corners", "resolution"]
    } else {
        &["corners", "polygons", "resolution"]
    }
}

/// (Memory, work) of `traces` straightest geodesics or integrator steps on a mesh of `faces`
/// faces, each a walk across at most ~√f faces of ~200 operations.
pub fn geodesic_traces(faces: f64, traces: f64) -> (f64, f64) {
    (mesh(faces) + 16.0 * 1048576.0, GEODESIC_BASE_WORK + mesh_work(faces) + 200.0 * traces * faces.sqrt())
}

/// Dense n × n f64 matrices alive at once in the generalized symmetric eigensolve (Q, S, their
/// copies, the eigenvectors and faer's workspace): 3.8–7.7 measured, 10 taken.
const DENSE_MATRICES: f64 = 10.0;

/// Peak memory of a dense generalized eigensolve of dimension `dim` (bytes).
pub fn dense_eigen(dim: f64) -> f64 {
    BASE + DENSE_MATRICES * 8.0 * dim * dim
}

/// Work of a dense symmetric eigensolve: ~10·n³ flops (tridiagonalization 4/3 n³, eigenvectors
/// and back-transformation ~6 n³, the Cholesky reduction of the pencil).
pub fn dense_eigen_work(dim: f64) -> f64 {
    10.0 * dim * dim * dim
}

/// Bytes per unknown and per log₂ of the unknowns of a sparse LLᵀ/LBLᵀ factor of a 2-D mesh
/// operator (fill-reducing ordering: O(N log N) fill) with its Lanczos basis: 180–260 measured,
/// 300 taken.
const SPARSE_BYTES_PER_UNKNOWN_LOG: f64 = 300.0;

/// Peak memory of a sparse factorization (and shift-invert Lanczos) of a 2-D mesh operator with
/// `unknowns` unknowns (bytes).
pub fn sparse_eigen(unknowns: f64) -> f64 {
    BASE + SPARSE_BYTES_PER_UNKNOWN_LOG * unknowns * unknowns.max(2.0).log2()
}

/// Bytes per unknown at the peak of the catenoid's full-operator certified point (λ₀ and the
/// index): the operator's triplets, their compressed columns and the merged pattern of the
/// assembly, then one or two factors (see [`catenoid_full_certified`]). Measured (VmHWM):
/// 448 × 321 (428 736 unknowns) 1357 MiB one thread, with the 224 × 161 coarse solve beside it
/// on two threads 1652 MiB (535 584 unknowns in all); 1184 × 847 with 592 × 424 beside it
/// (3 750 912 unknowns) 11 686 MiB. 3300 taken (model / measured 1.02–1.06).
const CATENOID_FULL_BYTES_PER_UNKNOWN: f64 = 3300.0;

/// Peak memory of the catenoid's full-operator certified point whose solves hold `unknowns`
/// unknowns at once (the mesh's, plus the coarse mesh's when its solve runs beside it): linear in
/// the unknowns, the assembly's copies outweighing the O(N log N) factor up to 3·10⁶ unknowns
/// (factors above 2²⁷ entries are held one at a time).
pub fn catenoid_full_certified(unknowns: f64) -> f64 {
    BASE + CATENOID_FULL_BYTES_PER_UNKNOWN * unknowns
}

/// Work of the catenoid's full-operator certified point with a solve of `unknowns` unknowns:
/// 2400·N^{5/4} ns, calibrated on the CPU seconds of 448 × 321 with its 224 × 161 coarse solve
/// (20.5 s on one thread) and 1184 × 847 with 592 × 424 (213 s on two threads; model / measured
/// 1.5 and 1.7): its factorizations and ~12 solves grow more slowly than N^{3/2} at these sizes.
pub fn catenoid_full_certified_work(unknowns: f64) -> f64 {
    2400.0 * unknowns.max(0.0).powf(1.25)
}

/// Work of a sparse factorization of a 2-D mesh operator: nested dissection costs O(N^{3/2})
/// flops (George 1973); 100·N^{3/2} covers the constant and a few dozen Lanczos solves.
pub fn sparse_eigen_work(unknowns: f64) -> f64 {
    100.0 * unknowns.powf(1.5)
}

/// (Memory, work) of the eigensolve of dimension `dim` on the path geom's `auto` takes (dense up
/// to its dense limit, asked of [`SolverChoice::auto`]), or the dense path if `dense` is forced.
pub fn eigen(dim: f64, dense: bool) -> (f64, f64) {
    // `as usize` saturates: a hostile dimension beyond 2⁶⁴ is simply "sparse".
    if dense || matches!(SolverChoice::auto(dim as usize, 0.0, 1), SolverChoice::Dense) {
        (dense_eigen(dim), dense_eigen_work(dim))
    } else {
        (sparse_eigen(dim), sparse_eigen_work(dim))
    }
}

/// (Memory, work) of `steps` harmonic-map (Pinkall–Polthier, Alg. 98) steps on a mesh of
/// `triangles` triangles, ~triangles/2 vertices: each step one sparse Dirichlet solve of the
/// cotan Laplacian, so the mesh plus one sparse factor at a time, and `steps` factorizations.
/// (Not calibrated against timings; the factor model is [`sparse_eigen`]'s, an upper bound for
/// the scalar Laplacian.)
pub fn harmonic_steps(triangles: f64, steps: f64) -> (f64, f64) {
    let vertices = 0.5 * triangles + 2.0;
    (mesh(triangles).max(sparse_eigen(vertices)), steps * sparse_eigen_work(vertices))
}

/// Triangles of a bisection hierarchy refined until every leaf is within `tolerance` of its
/// surface, per 1/`tolerance`: a flat triangle of edge h deviates ~h²/8 from the unit sphere, so
/// T ∝ area/h² ∝ 1/tolerance; measured T·tolerance = 9.8–10.2 for the adaptive sphere
/// (10⁻³ … 10⁻⁵), 4.6–6.7 for one key of the view-dependent hierarchies (refined only where
/// it faces its camera), and a union of 9.8 / 13.0 over 2 / 3 keys.
const BISECTION_TRIANGLES_PER_INVERSE_TOLERANCE: f64 = 10.5;
const KEY_TRIANGLES_PER_INVERSE_TOLERANCE: f64 = 7.0;

/// Bytes per leaf triangle of a hierarchy with its tree nodes and leaf surface (275 measured at
/// 10⁶ triangles, 300 per union triangle of the key hierarchies).
const BISECTION_BYTES_PER_TRIANGLE: f64 = 400.0;

/// Work per leaf triangle: the deviation scan of every refinement round and the bisection
/// (2.4–2.9 µs measured adaptive), and per union triangle of the key hierarchies with their
/// interpolation (9.6–10 µs).
const BISECTION_WORK_PER_TRIANGLE: f64 = 3200.0;
const KEYS_WORK_PER_UNION_TRIANGLE: f64 = 1.35e4;

/// (Triangles of the largest single hierarchy, memory, work) of refining to `tolerance`: the
/// adaptive sphere (`keys = 0`), or `keys` view-dependent key hierarchies and their union
/// (Alg. 177, §8.4).
pub fn bisection_hierarchy(tolerance: f64, keys: usize) -> (f64, f64, f64) {
    if keys == 0 {
        let t = BISECTION_TRIANGLES_PER_INVERSE_TOLERANCE / tolerance;
        return (t, BASE + BISECTION_BYTES_PER_TRIANGLE * t, BISECTION_WORK_PER_TRIANGLE * t);
    }
    let key = KEY_TRIANGLES_PER_INVERSE_TOLERANCE / tolerance;
    let union = 3.4 * (keys as f64 + 1.0) / tolerance;
    (key, BASE + BISECTION_BYTES_PER_TRIANGLE * union, KEYS_WORK_PER_UNION_TRIANGLE * union)
}

/// Work of `steps` harmonic-map steps (Pinkall–Polthier, Alg. 98) and the conjugation on an
/// r × r contour patch, per r³·(steps + 4): each step's iterative Dirichlet solve costs
/// ~r² unknowns × ~r iterations, and a fixed start-up (the first solve from the flat guess)
/// weighs like four steps. The constant per case (ns): the S³ cases with sliding boundaries
/// (`lawson`, `clifford`) 250, the great-S² `octant` 80, the Euclidean `catenoid` 20; plus
/// 0.05 s for the process.
pub fn harmonic_conjugation(per_case: f64, resolution: f64, steps: f64) -> (f64, f64) {
    let bytes = BASE + 600.0 * resolution * resolution;
    (bytes, 5e7 + per_case * resolution.powi(3) * (steps + 4.0))
}

/// (Memory, work) of the certified lowest `modes` eigenpairs of the Jacobi operator of a user's
/// mesh of `vertices` vertices read from `file_bytes` bytes (`full`: the 3n operator): parsing
/// (~60 ns per byte), the factorizations and the Krylov iteration. The normal operator costs like
/// [`sparse_eigen_work`] (150·N^{3/2} measured); the full one of a mesh that is not discrete
/// minimal in every direction converges slowly on its 2n near-zero tangential eigenvalues:
/// measured ∝ V^{1.75} (1700 ns·V^{1.75}). Measured at `modes` = 8; the Krylov part is scaled by
/// (modes + 4)/12 beyond that.
pub fn mesh_spectrum(vertices: f64, file_bytes: f64, full: bool, modes: f64) -> (f64, f64) {
    let dim = if full { 3.0 * vertices } else { vertices };
    let solve = if full { 1700.0 * vertices.powf(1.75) } else { 150.0 * vertices.powf(1.5) };
    // The factor of a user's mesh measured 130–150 B per unknown and log₂ unknowns (the
    // generated surfaces' 180–260 include their own construction): 250 taken.
    let bytes = BASE + 250.0 * dim * dim.max(2.0).log2();
    (bytes, 5e7 + 60.0 * file_bytes + solve * ((modes + 4.0) / 12.0).max(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The work models lie above the measured wall times (ns) of the table in the module doc, by
    /// less than 2×.
    #[test]
    fn work_models_bracket_the_timings() {
        let cube = |n: f64| 12.0 * n * n;
        let cases = [
            ("torus 400", mesh_work(640_000.0), 4.45),
            ("torus 800", mesh_work(2_560_000.0), 18.5),
            ("10⁴ polygons n = 6", geodesic_polygons(cube(6.0), 1e4, 10.0).1, 4.19),
            ("3·10⁴ polygons n = 6", geodesic_polygons(cube(6.0), 3e4, 10.0).1, 12.12),
            ("10³ polygons n = 12", geodesic_polygons(cube(12.0), 1e3, 10.0).1, 3.70),
            ("10⁴ polygons n = 12", geodesic_polygons(cube(12.0), 1e4, 10.0).1, 37.03),
            ("200 polygons n = 24", geodesic_polygons(cube(24.0), 200.0, 10.0).1, 37.08),
            ("10³ corners", geodesic_polygons(cube(6.0), 8.0, 1e3).1, 0.73),
            ("10⁴ corners", geodesic_polygons(cube(6.0), 8.0, 1e4).1, 4.67),
            ("3·10⁴ corners", geodesic_polygons(cube(6.0), 8.0, 3e4).1, 11.81),
            ("adaptive 1e-4", bisection_hierarchy(1e-4, 0).2, 0.25),
            ("adaptive 1e-5", bisection_hierarchy(1e-5, 0).2, 2.88),
            ("2 keys 1e-4", bisection_hierarchy(1e-4, 2).2, 0.97),
            ("3 keys 1e-4", bisection_hierarchy(1e-4, 3).2, 1.25),
            ("lawson 64, 5", harmonic_conjugation(250.0, 64.0, 5.0).1, 0.56),
            ("lawson 128, 5", harmonic_conjugation(250.0, 128.0, 5.0).1, 3.48),
            ("lawson 256, 1", harmonic_conjugation(250.0, 256.0, 1.0).1, 19.92),
            ("lawson 64, 50", harmonic_conjugation(250.0, 64.0, 50.0).1, 3.42),
            ("clifford 64, 5", harmonic_conjugation(250.0, 64.0, 5.0).1, 0.38),
            ("clifford 128, 5", harmonic_conjugation(250.0, 128.0, 5.0).1, 3.71),
            ("octant 64, 5", harmonic_conjugation(80.0, 64.0, 5.0).1, 0.21),
            ("octant 128, 5", harmonic_conjugation(80.0, 128.0, 5.0).1, 1.33),
            ("catenoid 64, 5", harmonic_conjugation(20.0, 64.0, 5.0).1, 0.07),
            ("catenoid 256, 5", harmonic_conjugation(20.0, 256.0, 5.0).1, 2.47),
            ("mesh 1536 normal", mesh_spectrum(1536.0, 135777.0, false, 8.0).1, 0.06),
            ("mesh 20000 normal", mesh_spectrum(2e4, 1940398.0, false, 8.0).1, 0.48),
            ("mesh 80000 normal", mesh_spectrum(8e4, 8011085.0, false, 8.0).1, 2.52),
            ("mesh 1536 full", mesh_spectrum(1536.0, 135777.0, true, 8.0).1, 0.57),
            ("mesh 20000 full", mesh_spectrum(2e4, 1940398.0, true, 8.0).1, 50.61),
            (
                "catenoid full 448 + 224",
                catenoid_full_certified_work(428_736.0) + catenoid_full_certified_work(107_184.0),
                20.53,
            ),
            (
                "catenoid full 1184 + 592",
                catenoid_full_certified_work(3_001_440.0) + catenoid_full_certified_work(750_360.0),
                213.0,
            ),
        ];
        for (what, model, seconds) in cases {
            let ratio = model / (seconds * 1e9);
            assert!((1.0..2.0).contains(&ratio), "{what}: model {:.2} s, measured {seconds} s", model / 1e9);
        }
    }

    const MIB: f64 = 1048576.0;

    /// The models lie above the measured VmHWM of the table in the module doc, by less than 2×.
    #[test]
    fn models_bracket_the_measurements() {
        let cases = [
            ("mesh 0.48 M faces", mesh(480_000.0), 102.0),
            ("mesh 1.9 M faces", mesh(1_920_000.0), 378.0),
            ("mesh 7.7 M faces", mesh(7_680_000.0), 1491.0),
            ("torus mesh 0.64 M faces", mesh(640_000.0), 148.2),
            ("torus mesh 2.56 M faces", mesh(2_560_000.0), 569.4),
            ("dense 1083", dense_eigen(1083.0), 96.0),
            ("dense 2187", dense_eigen(2187.0), 350.0),
            ("dense 1521", dense_eigen(1521.0), 189.0),
            ("sparse 10443", sparse_eigen(10443.0), 86.0),
            ("sparse 42483", sparse_eigen(42483.0), 224.0),
            ("catenoid full 448", catenoid_full_certified(428_736.0), 1357.4),
            ("catenoid full 448 + 224", catenoid_full_certified(535_584.0), 1651.9),
            ("catenoid full 1184 + 592", catenoid_full_certified(3_750_912.0), 11686.3),
            ("10⁴ polygons", geodesic_polygons(432.0, 1e4, 10.0).0, 88.2),
            ("3·10⁴ polygons", geodesic_polygons(432.0, 3e4, 10.0).0, 139.7),
            ("3·10⁴ corners", geodesic_polygons(432.0, 8.0, 3e4).0, 96.0),
            ("adaptive 1e-5", bisection_hierarchy(1e-5, 0).1, 334024.0 / 1024.0),
            ("3 keys 1e-4", bisection_hierarchy(1e-4, 3).1, 103364.0 / 1024.0),
            ("lawson 256", harmonic_conjugation(250.0, 256.0, 1.0).0, 90316.0 / 1024.0),
            ("catenoid 256", harmonic_conjugation(20.0, 256.0, 5.0).0, 98108.0 / 1024.0),
            ("mesh 20000 normal", mesh_spectrum(2e4, 1940398.0, false, 8.0).0, 96476.0 / 1024.0),
            ("mesh 80000 normal", mesh_spectrum(8e4, 8011085.0, false, 8.0).0, 223520.0 / 1024.0),
            ("mesh 20000 full", mesh_spectrum(2e4, 1940398.0, true, 8.0).0, 219844.0 / 1024.0),
        ];
        for (what, model, measured) in cases {
            let ratio = model / (measured * MIB);
            assert!((1.0..2.0).contains(&ratio), "{what}: model {:.0} MiB, measured {measured} MiB", model / MIB);
        }
    }
}
