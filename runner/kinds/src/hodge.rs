//! `hodge`: Hodge–Helmholtz decomposition of discrete vector fields and the singularities of its
//! potentials (thesis ch. 7: Thm 176, §7.5, Figs. 7.1–7.2).

use glam::DVec3;

use geom::geometry::face_points;
use geom::hodge::{self, CoexactSpace, CriticalKind, FaceField};
use geom::random::mix64;
use geom::Surface;

use polycmc_engine::kind::{
    in_range, require, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc,
};
use polycmc_engine::{choice, params};

use crate::named_meshes::NamedSurface;

choice! {
    /// The decomposed vector field.
    pub enum Field {
        /// A source plus a vortex in the plane (Fig. 7.2).
        Test = "test",
        /// Tangential part of the rotation field e_z × x of space (Fig. 7.1).
        Rotation = "rotation",
        /// Random vectors per face (seeded).
        Random = "random",
    }
}

choice! {
    /// Space of the co-exact potential (geom's [`CoexactSpace`]).
    pub enum Space {
        /// S*_h: the complete decomposition.
        Nonconforming = "nonconforming",
        /// S_h: Thm 176 as stated.
        Conforming = "conforming",
    }
}

impl From<Space> for CoexactSpace {
    fn from(s: Space) -> Self {
        match s {
            Space::Nonconforming => CoexactSpace::NonConforming,
            Space::Conforming => CoexactSpace::Conforming,
        }
    }
}
use polycmc_render::{self as render, Camera, RenderOptions};

params! {
    /// Parameters of the `hodge` kind.
    pub struct HodgeParams {
        /// Surface: a named surface (see the table at the end of `polycmc list`); the test field
        /// needs `centred_square` ([−1, 1]²).
        surface: NamedSurface = NamedSurface::CentredSquare,
        /// Resolution n ≥ 2 of the named surface (its sizes as functions of n: `polycmc list`).
        resolution: usize = 32,
        /// Field: `test` (a source at `source` plus a vortex at `vortex`, Fig. 7.2; planar surfaces),
        /// `rotation` (tangential part of the rotation field e_z × x of space, Fig. 7.1), or `random`.
        field: Field = Field::Test,
        /// Space of the co-exact potential: `nonconforming` (S*_h, complete decomposition) or `conforming` (S_h, Thm 176 as stated).
        space: Space = Space::Nonconforming,
        /// Centre of the source of the test field (x, y).
        source: [f64; 2] = [-0.4, -0.2],
        /// Centre of the vortex of the test field (x, y).
        vortex: [f64; 2] = [0.35, 0.3],
        /// Width σ of the Gaussian potentials of the test field.
        width: f64 = 0.35,
        /// Seed of the random field.
        seed: u64 = 1,
        /// Attach rendered views of u, w and |v| (Figs. 7.1/7.2) as PNG artefacts.
        render: bool = false,
    }
}

/// The hodge kind. The potentials solve Neumann problems (the functionals 7.11/7.13 carry no
/// boundary conditions), so on surfaces with boundary the three parts are not mutually
/// L²-orthogonal; on closed surfaces they are, to rounding.
pub struct Hodge;

impl ExperimentKind for Hodge {
    type Params = HodgeParams;
    const NAME: &'static str = "hodge";
    const DOC: &'static str = "Hodge–Helmholtz decomposition ξ = du + δ(wω) + v of a piecewise constant tangent field \
        (thesis Thm 176): component energies, orthogonality, div/rot residuals of v, harmonic dimension check, and the \
        critical points of the potentials u and w as detected sources/sinks and vortices (§7.5, Figs. 7.1–7.2)";
    fn tables() -> Vec<TableDoc> {
        vec![
            TableDoc::new(
                "decomposition",
                &[
                    ("vertices", "", "vertices"),
                    ("faces", "", "faces"),
                    ("genus", "", "genus"),
                    ("h", "length", "mean edge length"),
                    ("energy_field", "", "L² energy of the field"),
                    ("energy_exact", "", "energy of the exact (gradient) part"),
                    ("energy_coexact", "", "energy of the coexact (co-gradient) part"),
                    ("energy_harmonic", "", "energy of the harmonic part"),
                    ("orthogonality_exact_coexact", "", "|⟨exact, coexact⟩| / energy"),
                    ("orthogonality_exact_harmonic", "", "|⟨exact, harmonic⟩| / energy"),
                    ("orthogonality_coexact_harmonic", "", "|⟨coexact, harmonic⟩| / energy"),
                    ("max_div_harmonic", "", "max discrete divergence of the harmonic part"),
                    ("max_rot_harmonic", "", "max discrete rotation of the harmonic part"),
                ],
            ),
            TableDoc::new(
                "critical_points",
                &[
                    ("potential", "", "u (of the exact part) or v (of the coexact part)"),
                    ("vertex", "", "vertex"),
                    ("type", "", "minimum, maximum or saddle"),
                    ("index", "", "index of the critical point"),
                    ("x", "length", "position"),
                    ("y", "length", "position"),
                    ("z", "length", "position"),
                    ("value", "", "potential at the vertex"),
                ],
            ),
            TableDoc::new(
                "singularities",
                &[
                    ("potential", "", "u or v"),
                    ("critical_points", "", "critical points found"),
                    ("index_sum", "", "sum of their indices (Poincaré–Hopf: χ)"),
                    ("centre_error", "length", "distance of the detected source/vortex from the true one (test field)"),
                ],
            ),
        ]
    }

    fn validate(p: &HodgeParams) -> Result<(), Rejection> {
        require(
            p.field != Field::Test || p.surface == NamedSurface::CentredSquare,
            "field",
            "the test field (source + vortex in the plane) needs surface = \"centred_square\"",
        )?;
        p.surface.check(p.resolution)?;
        require(p.width > 0.0, "width", "must be > 0")?;
        in_range("resolution", p.resolution, 2..=if p.surface == NamedSurface::Icosphere { 7 } else { 4096 })
    }

    fn run(p: &HodgeParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let s = p.surface.build(p.resolution)?;
        let (m, pos) = (&s.mesh, &s.positions);
        let xi = build_field(p, &s);
        let space = CoexactSpace::from(p.space);
        let d = hodge::hodge_decomposition(m, pos, &xi, space)?;
        let ip = |a: &[DVec3], b: &[DVec3]| hodge::face_inner_product(m, pos, a, b);
        let total = ip(&xi, &xi);
        let interior = |v: Vec<f64>| {
            (0..m.vertex_count()).filter(|&q| !m.is_boundary_vertex(q)).map(|q| v[q].abs()).fold(0.0, f64::max)
        };
        let mut out = PointOutput::default();
        out.push(
            "decomposition",
            Row::new()
                .count("vertices", m.vertex_count())
                .count("faces", m.face_count())
                .int("genus", m.genus())
                .float("h", mean_edge_length(&s))
                .float("energy_field", total)
                .float("energy_exact", ip(&d.exact, &d.exact))
                .float("energy_coexact", ip(&d.coexact, &d.coexact))
                .float("energy_harmonic", ip(&d.harmonic, &d.harmonic))
                .float("orthogonality_exact_coexact", ip(&d.exact, &d.coexact) / total)
                .float("orthogonality_exact_harmonic", ip(&d.exact, &d.harmonic) / total)
                .float("orthogonality_coexact_harmonic", ip(&d.coexact, &d.harmonic) / total)
                .float("max_div_harmonic", interior(hodge::divergence(m, pos, &d.harmonic)))
                .float("max_rot_harmonic", interior(hodge::rotation(m, pos, &d.harmonic))),
        );
        push_critical_points(&mut out, p, &s, "u", &d.u);
        // Critical points are defined for vertex functions: average the midpoint values of w.
        let w_vertex = if space == CoexactSpace::Conforming { d.w.clone() } else { vertex_average(&s, &d.w) };
        push_critical_points(&mut out, p, &s, "w", &w_vertex);
        if p.render {
            render_views(&mut out, p, &s, &d.u, &w_vertex, &d.harmonic);
        }
        Ok(out)
    }

    /// The mesh and the sparse factorizations of the potentials: vertex unknowns (exact part)
    /// and edge-midpoint unknowns (~1.5 f, non-conforming co-exact part), one after the other.
    fn estimate(p: &HodgeParams) -> polycmc_engine::kind::Estimate {
        let (v, f) = p.surface.size(p.resolution);
        let unknowns = (v as f64).max(1.5 * f as f64);
        let bytes = crate::estimates::mesh(f as f64) + crate::estimates::sparse_eigen(unknowns);
        polycmc_engine::kind::Estimate::new(bytes, 2.0 * crate::estimates::sparse_eigen_work(unknowns), &["resolution"])
    }
}

/// Potentials in a diverging colour map (symmetric about 0), |v| in viridis, Lambert shaded.
fn render_views(out: &mut PointOutput, p: &HodgeParams, s: &Surface, u: &[f64], w: &[f64], harmonic: &[DVec3]) {
    let (elevation, azimuth) = if p.surface == NamedSurface::CentredSquare { (90.0, 0.0) } else { (40.0, -60.0) };
    let camera = Camera::orbit(&s.positions, azimuth, elevation, 2.6, 40.0);
    let opts = RenderOptions { width: 480, height: 480, ..RenderOptions::default() };
    let faces = s.mesh.faces();
    for (name, f) in [("view_u", u), ("view_w", w)] {
        let scale = f.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(f64::MIN_POSITIVE);
        let colours: Vec<[f32; 3]> = f.iter().map(|x| render::diverging(0.5 + 0.5 * x / scale)).collect();
        let img = render::render(&s.positions, faces, &camera, &opts, render::vertex_colours(faces, &colours));
        out.artefact(render::png(name, opts.width, opts.height, img));
    }
    let top = harmonic.iter().fold(0.0f64, |m, v| m.max(v.length())).max(f64::MIN_POSITIVE);
    let img = render::render(&s.positions, faces, &camera, &opts, |f, _| render::viridis(harmonic[f].length() / top));
    out.artefact(render::png("view_harmonic", opts.width, opts.height, img));
}

fn centroid(s: &Surface, f: usize) -> DVec3 {
    face_points(&s.mesh, &s.positions, f).iter().sum::<DVec3>() / 3.0
}

/// The field sampled at face centroids, projected to the faces.
fn build_field(p: &HodgeParams, s: &Surface) -> FaceField {
    let raw: Vec<DVec3> = (0..s.mesh.face_count())
        .map(|f| {
            let x = centroid(s, f);
            match p.field {
                Field::Test => test_field(p, x),
                Field::Rotation => DVec3::Z.cross(x),
                Field::Random => random_vector(p.seed, f),
            }
        })
        .collect();
    hodge::tangential_part(&s.mesh, &s.positions, &raw)
}

/// ∇f + J∇g with f = −exp(−|x − s|²/σ²) (a source at s) and g = exp(−|x − c|²/σ²) (a
/// counter-clockwise vortex around c).
fn test_field(p: &HodgeParams, x: DVec3) -> DVec3 {
    let gauss_grad = |c: [f64; 2]| {
        let d = x - DVec3::new(c[0], c[1], 0.0);
        -2.0 / (p.width * p.width) * (-d.length_squared() / (p.width * p.width)).exp() * d
    };
    -gauss_grad(p.source) + DVec3::Z.cross(gauss_grad(p.vortex))
}

/// A vector in [−½, ½)³ per face: the SplitMix64 output function of an LCG step of the seed.
fn random_vector(seed: u64, f: usize) -> DVec3 {
    let h = |k: u64| {
        let z = (seed ^ 0x5851_F42D_4C95_7F2D).wrapping_mul(6364136223846793005).wrapping_add(3 * f as u64 + k);
        mix64(z) as f64 / u64::MAX as f64 - 0.5
    };
    DVec3::new(h(0), h(1), h(2))
}

fn mean_edge_length(s: &Surface) -> f64 {
    let m = &s.mesh;
    (0..m.edge_count()).map(|e| m.edge_vertices(e)).map(|[a, b]| s.positions[a].distance(s.positions[b])).sum::<f64>()
        / m.edge_count() as f64
}

/// Vertex values of an edge-midpoint function: the mean over the edges at each vertex.
pub(crate) fn vertex_average(s: &Surface, w: &[f64]) -> Vec<f64> {
    let mut sum = vec![0.0; s.mesh.vertex_count()];
    let mut count = vec![0.0; s.mesh.vertex_count()];
    for (e, &we) in w.iter().enumerate() {
        for v in s.mesh.edge_vertices(e) {
            sum[v] += we;
            count[v] += 1.0;
        }
    }
    sum.iter().zip(&count).map(|(s, c)| s / c).collect()
}

/// One row per critical point, plus for the test field the distance of the global minimum of u
/// to the source and of the global maximum of w to the vortex centre.
fn push_critical_points(out: &mut PointOutput, p: &HodgeParams, s: &Surface, name: &str, f: &[f64]) {
    let cps = hodge::critical_points(&s.mesh, f);
    let index_sum: i32 = cps.iter().map(|c| c.index).sum();
    for c in &cps {
        let x = s.positions[c.vertex];
        let kind = match c.kind {
            CriticalKind::Minimum => "minimum",
            CriticalKind::Maximum => "maximum",
            CriticalKind::Saddle => "saddle",
        };
        out.push(
            "critical_points",
            Row::new()
                .text("potential", name)
                .count("vertex", c.vertex)
                .text("type", kind)
                .int("index", i64::from(c.index))
                .float("x", x.x)
                .float("y", x.y)
                .float("z", x.z)
                .float("value", f[c.vertex]),
        );
    }
    let mut row =
        Row::new().text("potential", name).count("critical_points", cps.len()).int("index_sum", i64::from(index_sum));
    if p.field == Field::Test {
        let (target, extreme) =
            if name == "u" { (p.source, CriticalKind::Minimum) } else { (p.vortex, CriticalKind::Maximum) };
        let best = cps.iter().filter(|c| c.kind == extreme).max_by(|a, b| {
            let (va, vb) = (f[a.vertex], f[b.vertex]);
            if extreme == CriticalKind::Minimum {
                vb.total_cmp(&va)
            } else {
                va.total_cmp(&vb)
            }
        });
        let err = best.map_or(f64::NAN, |c| s.positions[c.vertex].distance(DVec3::new(target[0], target[1], 0.0)));
        row = row.float("centre_error", err);
    }
    out.push("singularities", row);
}
