//! `topology`: combinatorial and curvature invariants of generated surfaces and mesh files (OBJ, PLY)
//! (thesis §1.2 eqs. 1.1–1.4, Def. 19, Thm 20, and Thm 42 with the boundary as the curve).

use geom::geometry::{GaussBonnet, IntrinsicGeometry};
use geom::random::SplitMix64;
use geom::Surface;

use polycmc_engine::kind::{require, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc};
use polycmc_engine::params;

use crate::named_meshes::NamedSurface;

/// The surface of a `topology` point: a named surface or the mesh file (OBJ or PLY) at `path`. In TOML a
/// string, `"obj"` or a [`NamedSurface`] name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TopologySurface {
    /// A surface of the registry.
    Named(NamedSurface),
    /// The mesh file at `path` (`.obj` or `.ply`).
    Obj,
}

impl TopologySurface {
    /// The TOML spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            TopologySurface::Named(s) => s.as_str(),
            TopologySurface::Obj => "obj",
        }
    }
}

impl serde::Serialize for TopologySurface {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

impl<'de> serde::Deserialize<'de> for TopologySurface {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        if name == "obj" {
            return Ok(TopologySurface::Obj);
        }
        match NamedSurface::NAMES.iter().position(|n| *n == name) {
            Some(i) => Ok(TopologySurface::Named(NamedSurface::ALL[i])),
            None => Err(serde::de::Error::custom(format!(
                "unknown variant `{name}`, expected one of `{}`, or `obj`",
                NamedSurface::NAMES.join("`, `")
            ))),
        }
    }
}

params! {
    /// Parameters of the `topology` kind.
    pub struct TopologyParams {
        /// Surface: a named surface (see the table at the end of `polycmc list`) or `obj` (the mesh
        /// file at `path`, OBJ or PLY).
        surface: TopologySurface = TopologySurface::Named(NamedSurface::Torus2to1),
        /// Resolution n of the named surface (its sizes as functions of n: `polycmc list`). Ignored for obj.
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
    fn tables() -> Vec<TableDoc> {
        vec![TableDoc::new(
            "topology",
            &[
                ("surface", "", "surface family (or obj)"),
                ("v", "", "vertices"),
                ("e", "", "edges"),
                ("f", "", "faces"),
                ("chi", "", "Euler characteristic v − e + f (eq. 1.1)"),
                ("genus", "", "genus of the closed surface (boundary components capped)"),
                ("boundary_components", "", "boundary components"),
                ("components", "", "connected components"),
                ("total_gauss_curvature", "rad", "Σ over interior vertices of the angle defect K (Def. 19)"),
                ("boundary_turning", "rad", "Σ over boundary vertices of π − θ"),
                ("two_pi_chi", "rad", "2πχ"),
                ("gauss_bonnet_residual", "rad", "Σ K + Σ (π − θ) − 2πχ (Thm 20, Thm 42): zero to rounding"),
                ("area", "length²", "total area"),
            ],
        )]
    }

    fn validate(p: &TopologyParams) -> Result<(), Rejection> {
        require(
            p.surface != TopologySurface::Obj || !p.path.is_empty(),
            "path",
            "surface = \"obj\" needs `path` to an OBJ or PLY file",
        )?;
        if p.surface == TopologySurface::Obj {
            crate::mesh_input::MeshFormat::of(&p.path).map_err(|why| Rejection::new("path", why))?;
        }
        if let TopologySurface::Named(s) = p.surface {
            s.check(p.resolution)?;
        }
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

    /// A named surface: its mesh ([`crate::estimates::mesh`], [`crate::estimates::mesh_work`])
    /// (connectivity, angles, components); an OBJ point is bounded by the input size limit.
    fn estimate(p: &TopologyParams) -> polycmc_engine::kind::Estimate {
        match p.surface {
            TopologySurface::Named(s) => {
                let faces = s.size(p.resolution).1 as f64;
                polycmc_engine::kind::Estimate::new(
                    crate::estimates::mesh(faces),
                    crate::estimates::mesh_work(faces),
                    &["resolution"],
                )
            }
            TopologySurface::Obj => polycmc_engine::kind::Estimate::small(),
        }
    }
}

fn build_surface(p: &TopologyParams, ctx: &PointContext) -> Result<Surface, KindError> {
    match p.surface {
        TopologySurface::Named(s) => s.build(p.resolution),
        TopologySurface::Obj => crate::mesh_input::read_surface(ctx, &p.path),
    }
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
