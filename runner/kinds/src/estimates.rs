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
//! | [`figure`] | each shipped figure at `scale = 1` (0.10–22.9 s; memory 103–589 MiB): the model's own table, ×1.2 (×1.3 memory); 2.1 / 3.4 / 6.3 at `scale = 2`: 2.94 / 0.44 / 0.84 s, 398 / 213 / 135 MiB | 1.43 / 1.25 / 1.34 (memory 1.14 / 1.75 / 1.33) |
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

/// One shipped figure drawn at `scale = 1` (`experiments/figures.toml`, one figure per
/// `polycmc run … --jobs 1`): CPU time (`/usr/bin/time -f %U`, s), peak resident memory
/// (VmHWM, MiB), the image's width and height (px) and the block's panel `size`.
#[derive(Clone, Copy)]
struct FigureDraw {
    tag: &'static str,
    seconds: f64,
    mib: f64,
    width: f64,
    height: f64,
    size: f64,
}

/// The measured draws (release build, this machine under the load of other builds).
const FIGURE_DRAWS: &[FigureDraw] = &[
    FigureDraw { tag: "2.1", seconds: 0.97, mib: 132.1, width: 1815.0, height: 868.0, size: 920.0 },
    FigureDraw { tag: "2.4", seconds: 0.67, mib: 124.1, width: 1876.0, height: 1019.0, size: 920.0 },
    FigureDraw { tag: "2.5", seconds: 0.80, mib: 123.9, width: 1876.0, height: 1019.0, size: 920.0 },
    FigureDraw { tag: "2.8", seconds: 0.56, mib: 123.7, width: 2808.0, height: 1022.0, size: 920.0 },
    FigureDraw { tag: "2.9", seconds: 0.70, mib: 129.9, width: 1813.0, height: 1725.0, size: 920.0 },
    FigureDraw { tag: "2.10", seconds: 0.88, mib: 181.5, width: 1813.0, height: 800.0, size: 920.0 },
    FigureDraw { tag: "2.11", seconds: 0.96, mib: 128.8, width: 2808.0, height: 1019.0, size: 920.0 },
    FigureDraw { tag: "2.13", seconds: 0.64, mib: 125.5, width: 1826.0, height: 885.0, size: 920.0 },
    FigureDraw { tag: "4.1", seconds: 0.33, mib: 169.7, width: 1810.0, height: 585.0, size: 920.0 },
    FigureDraw { tag: "5.9", seconds: 0.91, mib: 90.5, width: 1820.0, height: 666.0, size: 620.0 },
    FigureDraw { tag: "5.10", seconds: 0.46, mib: 135.5, width: 3270.0, height: 860.0, size: 920.0 },
    FigureDraw { tag: "6.4", seconds: 0.56, mib: 91.4, width: 2039.0, height: 830.0, size: 620.0 },
    FigureDraw { tag: "6.5", seconds: 0.50, mib: 91.2, width: 1814.0, height: 521.0, size: 620.0 },
    FigureDraw { tag: "6.6", seconds: 0.58, mib: 140.7, width: 2111.0, height: 1393.0, size: 620.0 },
    FigureDraw { tag: "7.1", seconds: 0.88, mib: 130.6, width: 2182.0, height: 1429.0, size: 920.0 },
    FigureDraw { tag: "7.2", seconds: 0.79, mib: 130.9, width: 1849.0, height: 1598.0, size: 920.0 },
    FigureDraw { tag: "7.3", seconds: 0.71, mib: 131.2, width: 2321.0, height: 771.0, size: 920.0 },
    FigureDraw { tag: "7.6", seconds: 0.70, mib: 131.0, width: 1881.0, height: 1604.0, size: 920.0 },
    FigureDraw { tag: "8.2", seconds: 0.31, mib: 122.7, width: 2568.0, height: 807.0, size: 920.0 },
    FigureDraw { tag: "8.3", seconds: 0.35, mib: 125.9, width: 3421.0, height: 807.0, size: 920.0 },
    FigureDraw { tag: "8.4", seconds: 0.33, mib: 118.9, width: 2021.0, height: 757.0, size: 920.0 },
    FigureDraw { tag: "8.5", seconds: 0.47, mib: 133.9, width: 1826.0, height: 859.0, size: 920.0 },
    FigureDraw { tag: "8.9", seconds: 0.58, mib: 88.3, width: 1805.0, height: 564.0, size: 620.0 },
    FigureDraw { tag: "8.10", seconds: 1.17, mib: 173.7, width: 1820.0, height: 728.0, size: 620.0 },
    FigureDraw { tag: "8.12", seconds: 0.98, mib: 90.3, width: 1868.0, height: 2092.0, size: 620.0 },
    FigureDraw { tag: "5.8", seconds: 0.44, mib: 145.7, width: 1819.0, height: 973.0, size: 920.0 },
    FigureDraw { tag: "5.11", seconds: 2.65, mib: 103.3, width: 1821.0, height: 1359.0, size: 620.0 },
    FigureDraw { tag: "2.17", seconds: 0.54, mib: 126.4, width: 1870.0, height: 840.0, size: 920.0 },
    FigureDraw { tag: "2.15", seconds: 0.74, mib: 123.5, width: 1876.0, height: 1022.0, size: 920.0 },
    FigureDraw { tag: "2.14", seconds: 0.94, mib: 125.3, width: 2106.0, height: 917.0, size: 920.0 },
    FigureDraw { tag: "2.16", seconds: 0.31, mib: 108.0, width: 1816.0, height: 944.0, size: 920.0 },
    FigureDraw { tag: "4.4", seconds: 0.52, mib: 139.1, width: 1828.0, height: 734.0, size: 920.0 },
    FigureDraw { tag: "4.5", seconds: 0.37, mib: 129.1, width: 2041.0, height: 905.0, size: 920.0 },
    FigureDraw { tag: "5.5", seconds: 0.85, mib: 137.0, width: 1818.0, height: 745.0, size: 920.0 },
    FigureDraw { tag: "6.7", seconds: 1.45, mib: 97.6, width: 1821.0, height: 576.0, size: 660.0 },
    FigureDraw { tag: "6.8", seconds: 1.96, mib: 143.8, width: 1926.0, height: 990.0, size: 580.0 },
    FigureDraw { tag: "6.9", seconds: 22.86, mib: 588.5, width: 1916.0, height: 1200.0, size: 520.0 },
    FigureDraw { tag: "4.2", seconds: 4.43, mib: 119.2, width: 1927.0, height: 1242.0, size: 540.0 },
    FigureDraw { tag: "5.3", seconds: 1.62, mib: 124.7, width: 1822.0, height: 880.0, size: 540.0 },
    FigureDraw { tag: "6.1", seconds: 0.61, mib: 140.5, width: 1907.0, height: 597.0, size: 720.0 },
    FigureDraw { tag: "6.2", seconds: 0.56, mib: 117.1, width: 1891.0, height: 726.0, size: 1080.0 },
    FigureDraw { tag: "5.2", seconds: 0.93, mib: 149.9, width: 1854.0, height: 905.0, size: 820.0 },
    FigureDraw { tag: "2.7", seconds: 0.92, mib: 122.3, width: 2084.0, height: 996.0, size: 900.0 },
    FigureDraw { tag: "1.2", seconds: 0.28, mib: 126.3, width: 3148.0, height: 602.0, size: 620.0 },
    FigureDraw { tag: "2.3", seconds: 0.26, mib: 88.5, width: 3148.0, height: 522.0, size: 620.0 },
    FigureDraw { tag: "8.6", seconds: 0.36, mib: 87.4, width: 2198.0, height: 1234.0, size: 620.0 },
    FigureDraw { tag: "8.7", seconds: 0.47, mib: 127.2, width: 2708.0, height: 602.0, size: 620.0 },
    FigureDraw { tag: "8.8", seconds: 0.27, mib: 87.9, width: 2708.0, height: 606.0, size: 620.0 },
    FigureDraw { tag: "3.2", seconds: 0.19, mib: 138.0, width: 2300.0, height: 785.0, size: 760.0 },
    FigureDraw { tag: "3.3", seconds: 0.15, mib: 136.6, width: 2210.0, height: 712.0, size: 760.0 },
    FigureDraw { tag: "2.12", seconds: 0.50, mib: 122.7, width: 1833.0, height: 999.0, size: 900.0 },
    FigureDraw { tag: "2.6", seconds: 0.42, mib: 130.3, width: 2030.0, height: 867.0, size: 1000.0 },
    FigureDraw { tag: "6.3", seconds: 0.94, mib: 138.3, width: 3888.0, height: 2294.0, size: 1000.0 },
    FigureDraw { tag: "3.4", seconds: 0.16, mib: 143.3, width: 2148.0, height: 784.0, size: 820.0 },
    FigureDraw { tag: "5.6", seconds: 0.17, mib: 144.2, width: 2220.0, height: 781.0, size: 820.0 },
    FigureDraw { tag: "5.7", seconds: 0.24, mib: 147.5, width: 3069.0, height: 820.0, size: 820.0 },
    FigureDraw { tag: "7.4", seconds: 0.18, mib: 120.1, width: 2792.0, height: 650.0, size: 920.0 },
    FigureDraw { tag: "7.5", seconds: 0.66, mib: 130.6, width: 2024.0, height: 1234.0, size: 920.0 },
];

/// Bytes a figure adds per pixel drawn beyond its image at `scale = 1`: the image, its
/// supersampled panels and the PNG encoder's buffers (measured 25 B per added pixel for 3.4,
/// 59 B for 2.1, from `scale = 1` to `2`).
const FIGURE_BYTES_PER_PIXEL: f64 = 64.0;

/// (Memory, work) of drawing figure `tag` with panels of `size` pixels at least `target`
/// pixels wide (`1800 · scale`). The image at the block's size is the measured one grown
/// with the size, w = w₁ · size / size₁; if that is narrower than `target`, it is drawn again
/// at the size that reaches it, so the image grows by r = max(1, w / w₁, target / w₁) in both
/// directions. Memory: 1.3 × the measured peak plus [`FIGURE_BYTES_PER_PIXEL`] per added
/// pixel; work: 1.2 × the measured time for the first drawing plus 0.8 r² of it for the grown
/// one (whose raster grows as r², the geometry not at all: an upper bound). A figure that is
/// not in the table of measurements takes the largest measured memory and time.
pub fn figure(tag: &str, size: f64, target: f64) -> (f64, f64) {
    let largest = || FigureDraw {
        tag: "",
        seconds: FIGURE_DRAWS.iter().map(|d| d.seconds).fold(0.0, f64::max),
        mib: FIGURE_DRAWS.iter().map(|d| d.mib).fold(0.0, f64::max),
        width: 1800.0,
        height: 1800.0,
        size,
    };
    let d = FIGURE_DRAWS.iter().find(|d| d.tag == tag).copied().unwrap_or_else(largest);
    let grown = d.width * size / d.size;
    let r = (grown.max(target) / d.width).max(1.0);
    let added = d.width * d.height * (r * r - 1.0);
    let bytes = 1.3 * d.mib * 1048576.0 + FIGURE_BYTES_PER_PIXEL * added;
    let work = d.seconds * 1e9 * if r > 1.0 { 1.2 + 0.8 * r * r } else { 1.2 };
    (bytes, work)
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

    /// The figure model against draws at `scale = 2` measured like its table (one figure per
    /// run, CPU time and VmHWM): 2.1 and 3.4 are drawn again wider (r = 1.98, 1.68), 6.3 is
    /// already 3888 pixels wide at its size (r = 1); and at `scale = 1` it is 1.2× / 1.3× the
    /// table.
    #[test]
    fn figure_model_brackets_the_grown_draws() {
        let draw = |tag: &str| *FIGURE_DRAWS.iter().find(|d| d.tag == tag).unwrap();
        // (tag, measured CPU s, measured KiB) at scale 2.
        for (tag, seconds, kib) in [("2.1", 2.94, 407_784.0), ("3.4", 0.44, 217_740.0), ("6.3", 0.84, 137_936.0)] {
            let (bytes, work) = figure(tag, draw(tag).size, 3600.0);
            let (w, m) = (work / (seconds * 1e9), bytes / (kib * 1024.0));
            assert!((1.0..2.0).contains(&w), "{tag}: work model / measured {w:.2}");
            assert!((1.0..2.0).contains(&m), "{tag}: memory model / measured {m:.2}");
        }
        assert_eq!(FIGURE_DRAWS.len(), 58, "every shipped figure is measured");
        for d in FIGURE_DRAWS {
            let (bytes, work) = figure(d.tag, d.size, 1800.0);
            assert!((work / (d.seconds * 1e9) - 1.2).abs() < 1e-12 && (bytes / (d.mib * MIB) - 1.3).abs() < 1e-12);
        }
        // At scale = 1000 the 2.1 image is r ≈ 992 times wider: ~10¹⁴ bytes.
        assert!(figure("2.1", 920.0, 1.8e6).0 > 5e13);
    }
}
