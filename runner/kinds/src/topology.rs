//! `topology`: combinatorial and curvature invariants of generated surfaces and OBJ files
//! (thesis §1.2 eqs. 1.1–1.4, Def. 19, Thm 20, and Thm 42 with the boundary as the curve).

use geom::geometry::{GaussBonnet, IntrinsicGeometry};
use geom::random::SplitMix64;
use geom::surfaces::{self, DiagonalPattern};
use geom::Surface;

use polycmc_engine::kind::{require, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row};
use polycmc_engine::{choice, params};

choice! {
    /// The surfaces of the `topology` kind (n = `resolution`).
    pub enum TopologySurface {
        /// [0, 1]², n × n squares cut lower left to upper right.
        Square = "square",
        /// Unit disk, max(n, 3) sectors, ⌈n/2⌉ rings.
        Disk = "disk",
        /// Cylinder r = 1, height 2, max(n, 3) sectors, n rings.
        Cylinder = "cylinder",
        /// Catenoid annulus (waist 1, height 1.2), max(n, 3) sectors, n rings.
        Catenoid = "catenoid",
        /// Unit icosphere, subdivision level ⌊log₂ n⌋.
        Icosphere = "icosphere",
        /// Torus R = 3, r = 1, 2·max(n, 2) × max(n, 3) segments.
        Torus = "torus",
        /// Unit cube, n squares per edge.
        Cube = "cube",
        /// Voxel genus-2 pretzel, n squares per unit edge.
        Pretzel = "pretzel",
        /// The OBJ file at `path`.
        Obj = "obj",
    }
}

params! {
    /// Parameters of the `topology` kind.
    pub struct TopologyParams {
        /// Surface: square, disk, cylinder, catenoid, icosphere, torus, cube, pretzel, or obj.
        surface: TopologySurface = TopologySurface::Torus,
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

impl ExperimentKind for Topology {
    type Params = TopologyParams;
    const NAME: &'static str = "topology";
    const DOC: &'static str =
        "v, e, f, Euler characteristic, genus, boundary components and the Gauss–Bonnet residual \
        Σ_int K + Σ_∂(π − θ) − 2πχ of generated surfaces and OBJ meshes (thesis §1.2, §1.4, Thm 20, Thm 42)";

    fn validate(p: &TopologyParams) -> Result<(), Rejection> {
        require(
            p.surface != TopologySurface::Obj || !p.path.is_empty(),
            "path",
            "surface = \"obj\" needs `path` to an OBJ file",
        )?;
        require(p.surface == TopologySurface::Obj || p.resolution > 0, "resolution", "must be at least 1")?;
        require(p.jitter >= 0.0 && p.jitter < 0.25, "jitter", "must be in [0, 0.25) so that no triangle flips")
    }

    fn input_files(p: &TopologyParams) -> Vec<String> {
        if p.surface == TopologySurface::Obj {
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
        let (chi, b) = (m.euler_characteristic(), m.boundary_component_count());
        let row = Row::new()
            .text("surface", p.surface.as_str())
            .count("v", m.vertex_count())
            .count("e", m.edge_count())
            .count("f", m.face_count())
            .int("chi", chi)
            .int("genus", m.genus())
            .count("boundary_components", b)
            .count("components", m.connected_component_count())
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
    let s = match p.surface {
        TopologySurface::Square => surfaces::rectangle_grid(1.0, 1.0, n, n, DiagonalPattern::LowerLeftUpperRight)?,
        TopologySurface::Disk => surfaces::disk(1.0, n.max(3), n.div_ceil(2))?,
        TopologySurface::Cylinder => surfaces::cylinder(1.0, 2.0, n.max(3), n)?,
        TopologySurface::Catenoid => surfaces::catenoid_annulus(1.0, 1.2, n.max(3), n)?,
        TopologySurface::Icosphere => surfaces::icosphere(1.0, n.ilog2() as usize)?,
        TopologySurface::Torus => surfaces::torus(3.0, 1.0, 2 * n.max(2), n.max(3))?,
        TopologySurface::Cube => surfaces::cube(1.0, n)?,
        TopologySurface::Pretzel => surfaces::pretzel(1.0, n, 0)?,
        TopologySurface::Obj => {
            let text = ctx.input_text(&p.path)?;
            geom::io::parse_obj(text).map_err(|e| KindError(format!("OBJ `{}`: {e}", p.path)))?
        }
    };
    Ok(s)
}

/// Moves every vertex by up to `amount` mean edge lengths in a direction fixed by its index
/// (a SplitMix64 hash), so the result is reproducible.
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

/// The first SplitMix64 output seeded with `x`, scaled to [0, 1].
fn unit_hash(x: u64) -> f64 {
    SplitMix64::new(x).next_u64() as f64 / u64::MAX as f64
}
