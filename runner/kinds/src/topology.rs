//! `topology`: combinatorial and curvature invariants of generated surfaces and OBJ files
//! (thesis §1.2 eqs. 1.1–1.4, Def. 19, Thm 20, and Thm 42 with the boundary as the curve).

use geom::geometry::{GaussBonnet, IntrinsicGeometry};
use geom::surfaces::{self, DiagonalPattern};
use geom::Surface;

use crate::check::{one_of, require};
use polycmc_engine::kind::{ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row};
use polycmc_engine::params;

params! {
    /// Parameters of the `topology` kind.
    pub struct TopologyParams {
        /// Surface: square, disk, cylinder, catenoid, icosphere, torus, cube, pretzel, or obj.
        surface: String = "torus".to_string(),
        /// Resolution: grid squares per side (square), sectors (disk, cylinder, catenoid, torus:
        /// rings/tube segments are derived from it), segments per icosahedron edge rounded down to a
        /// power of two (icosphere), or squares per cube face edge (cube, pretzel). Ignored for obj.
        resolution: usize = 8,
        /// OBJ file, relative to the experiment file (surface = "obj").
        path: String = String::new(),
        /// Random perturbation amplitude of the vertices, relative to the mean edge length
        /// (Gauss–Bonnet must hold for any geometry). Deterministic (fixed seed per vertex).
        jitter: f64 = 0.0,
    }
}

/// The topology kind.
pub struct Topology;

const SURFACES: [&str; 9] = ["square", "disk", "cylinder", "catenoid", "icosphere", "torus", "cube", "pretzel", "obj"];

impl ExperimentKind for Topology {
    type Params = TopologyParams;
    const NAME: &'static str = "topology";
    const DOC: &'static str =
        "v, e, f, Euler characteristic, genus, boundary components and the Gauss–Bonnet residual \
        Σ_int K + Σ_∂(π − θ) − 2πχ of generated surfaces and OBJ meshes (thesis §1.2, §1.4, Thm 20, Thm 42)";

    fn validate(p: &TopologyParams) -> Result<(), Rejection> {
        one_of("surface", &p.surface, &SURFACES)?;
        require(p.surface != "obj" || !p.path.is_empty(), "path", "surface = \"obj\" needs `path` to an OBJ file")?;
        require(p.surface == "obj" || p.resolution > 0, "resolution", "must be at least 1")?;
        require(p.jitter >= 0.0 && p.jitter < 0.25, "jitter", "must be in [0, 0.25) so that no triangle flips")
    }

    fn input_files(p: &TopologyParams) -> Vec<String> {
        if p.surface == "obj" {
            vec![p.path.clone()]
        } else {
            Vec::new()
        }
    }

    fn run(p: &TopologyParams, ctx: &PointContext) -> Result<PointOutput, KindError> {
        let mut s = build_surface(p, ctx)?;
        jitter(&mut s, p.jitter);
        let m = &s.mesh;
        let g = IntrinsicGeometry::from_positions(m, &s.positions)?;
        let gb = GaussBonnet::evaluate(m, &g);
        let (chi, b) = (m.euler_characteristic(), m.boundary_component_count() as i64);
        let row = Row::new()
            .text("surface", p.surface.as_str())
            .int("v", m.vertex_count() as i64)
            .int("e", m.edge_count() as i64)
            .int("f", m.face_count() as i64)
            .int("chi", chi)
            .int("genus", m.genus())
            .int("boundary_components", b)
            .int("components", m.connected_component_count() as i64)
            .float("total_gauss_curvature", gb.total_curvature)
            .float("boundary_turning", gb.boundary_turning)
            .float("two_pi_chi", gb.two_pi_chi)
            .float("gauss_bonnet_residual", gb.residual())
            .float("area", g.total_area());
        let mut out = PointOutput::default();
        out.push("topology", row);
        Ok(out)
    }
}

fn build_surface(p: &TopologyParams, ctx: &PointContext) -> Result<Surface, KindError> {
    let n = p.resolution;
    let s = match p.surface.as_str() {
        "square" => surfaces::rectangle_grid(1.0, 1.0, n, n, DiagonalPattern::LowerLeftUpperRight)?,
        "disk" => surfaces::disk(1.0, n.max(3), n.div_ceil(2))?,
        "cylinder" => surfaces::cylinder(1.0, 2.0, n.max(3), n)?,
        "catenoid" => surfaces::catenoid_annulus(1.0, 1.2, n.max(3), n)?,
        "icosphere" => surfaces::icosphere(1.0, n.ilog2() as usize)?,
        "torus" => surfaces::torus(3.0, 1.0, 2 * n.max(2), n.max(3))?,
        "cube" => surfaces::cube(1.0, n)?,
        "pretzel" => surfaces::pretzel(1.0, n, 0)?,
        "obj" => {
            let text = ctx.input_text(&p.path)?;
            geom::io::parse_obj(text).map_err(|e| KindError(format!("OBJ `{}`: {e}", p.path)))?
        }
        other => return Err(KindError(format!("unknown surface `{other}`"))),
    };
    Ok(s)
}

/// Moves every vertex by up to `amount` mean edge lengths in a direction fixed by its index
/// (a splitmix64 hash), so the result is reproducible.
fn jitter(s: &mut Surface, amount: f64) {
    if amount == 0.0 {
        return;
    }
    let m = &s.mesh;
    let mean: f64 = (0..m.edge_count())
        .map(|e| {
            let [a, b] = m.edge_vertices(e);
            s.positions[a].distance(s.positions[b])
        })
        .sum::<f64>()
        / m.edge_count() as f64;
    for (i, p) in s.positions.iter_mut().enumerate() {
        let r = |k: u64| unit_hash(i as u64 * 3 + k) * 2.0 - 1.0;
        *p += glam::DVec3::new(r(0), r(1), r(2)) * amount * mean;
    }
}

fn unit_hash(x: u64) -> f64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    (z ^ (z >> 31)) as f64 / u64::MAX as f64
}
