//! `hierarchy`: adaptive Rivara hierarchies and interpolation between differently refined key
//! hierarchies (thesis ch. 8: Alg. 177, Thm 180, §8.4, Figs. 8.9 and 8.12).

use glam::DVec3;

use geom::geometry::IntrinsicGeometry;
use geom::hierarchy::{bernstein_weights, interpolate, TriangleHierarchy};
use geom::surfaces;

use polycmc_engine::kind::{Artefact, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc};
use polycmc_engine::{choice, params};

choice! {
    /// What a `hierarchy` point computes.
    pub enum Mode {
        /// Refine an icosahedron towards the unit sphere (Alg. 177).
        Adaptive = "adaptive",
        /// Interpolate view-dependent key hierarchies (Thm 180, §8.4).
        Interpolation = "interpolation",
    }
}
use polycmc_render::{self as render, Camera, RenderOptions};

params! {
    /// Parameters of the `hierarchy` kind.
    pub struct HierarchyParams {
        /// `adaptive`: refine an icosahedron towards the unit sphere until every leaf's centroid is
        /// within `tolerance` of it; `interpolation`: build view-dependent key hierarchies of
        /// `keys` shapes and interpolate them at time `t`.
        mode: Mode = Mode::Adaptive,
        /// Refinement threshold on the radial distance of a leaf's centroid from its surface.
        tolerance: f64 = 1e-3,
        /// Interpolation time in [0, 1] (mode = interpolation).
        t: f64 = 0.5,
        /// Number of key hierarchies (2: linear, 3: quadratic Bernstein): sphere, ellipsoid
        /// (1.5, 1, 0.6), superellipsoid |x|⁴+|y|⁴+|z|⁴ = 1, each refined only where it faces its
        /// own camera (+z, +x, +y).
        keys: usize = 2,
        /// Attach the leaf mesh as an OBJ/PLY artefact and a rendered view coloured by bisection
        /// depth (Figs. 8.9/8.10).
        write_mesh: bool = false,
    }
}

/// Leaves one hierarchy may reach before refinement stops with an error (memory of a few hundred
/// bytes each).
const MAX_LEAVES: f64 = 2e6;

/// (Triangles of the largest hierarchy, memory, work) of a point.
fn bisection_estimate(p: &HierarchyParams) -> (f64, f64, f64) {
    let keys = if p.mode == Mode::Adaptive { 0 } else { p.keys };
    crate::estimates::bisection_hierarchy(p.tolerance, keys)
}

/// The hierarchy kind.
pub struct Hierarchy;

impl ExperimentKind for Hierarchy {
    type Params = HierarchyParams;
    const NAME: &'static str = "hierarchy";
    const DOC: &'static str = "Adaptive Rivara bisection hierarchies (Alg. 177) approximating smooth shapes, and \
        interpolation between view-dependent key hierarchies on the union of their trees (Thm 180, §8.4)";
    fn tables() -> Vec<TableDoc> {
        vec![
            TableDoc::new(
                "adaptive",
                &[
                    ("triangles", "", "leaf triangles"),
                    ("vertices", "", "vertices"),
                    ("depth", "", "bisection depth"),
                    ("conforming", "", "no hanging vertices"),
                    ("chi", "", "Euler characteristic"),
                    ("max_deviation", "length", "max distance of the mesh from the sphere"),
                    ("area_error", "", "relative area error"),
                    ("min_angle_degrees", "°", "smallest triangle angle"),
                ],
            ),
            TableDoc::new(
                "interpolation",
                &[
                    ("union_triangles", "", "leaf triangles of the union of the key trees"),
                    ("conforming", "", "no hanging vertices"),
                    ("area", "length²", "area of the interpolated surface"),
                    ("endpoint_area_defect", "", "max relative area defect at the end points (Thm 180: 0)"),
                    ("key0_triangles", "", "leaf triangles of key 0"),
                    ("key0_area", "length²", "area of key 0"),
                    ("key1_triangles", "", "leaf triangles of key 1"),
                    ("key1_area", "length²", "area of key 1"),
                    ("key2_triangles", "", "leaf triangles of key 2 (keys = 3)"),
                    ("key2_area", "length²", "area of key 2 (keys = 3)"),
                ],
            ),
        ]
    }

    fn validate(p: &HierarchyParams) -> Result<(), Rejection> {
        if !(p.tolerance > 0.0 && p.tolerance < 1.0) {
            return Err(Rejection::new("tolerance", "must be in (0, 1)"));
        }
        let (triangles, _, _) = bisection_estimate(p);
        if triangles > MAX_LEAVES {
            let least = MAX_LEAVES.recip() * triangles * p.tolerance;
            return Err(Rejection::new(
                "tolerance",
                format!(
                    "needs ≈ {triangles:.1e} triangles in one hierarchy, more than the 2·10⁶ the \
                     refinement allows (use tolerance ≥ {least:.1e})"
                ),
            ));
        }
        if !(0.0..=1.0).contains(&p.t) {
            return Err(Rejection::new("t", "must be in [0, 1]"));
        }
        if !(2..=3).contains(&p.keys) {
            return Err(Rejection::new("keys", "must be 2 or 3"));
        }
        Ok(())
    }

    /// The leaves of the hierarchies (measured ∝ 1/tolerance), their nodes and the
    /// interpolation (see [`crate::estimates::bisection_hierarchy`]); `write_mesh` adds the leaf
    /// mesh's files and its rendered view.
    fn estimate(p: &HierarchyParams) -> polycmc_engine::kind::Estimate {
        let (triangles, bytes, work) = bisection_estimate(p);
        let (bytes, work) = if p.write_mesh {
            (bytes.max(crate::estimates::mesh(triangles)), work + crate::estimates::mesh_work(triangles))
        } else {
            (bytes, work)
        };
        polycmc_engine::kind::Estimate::new(bytes, work, &["tolerance"])
    }

    fn run(p: &HierarchyParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let mut out = PointOutput::default();
        let h = if p.mode == Mode::Adaptive {
            let h = key_hierarchy(Shape::Sphere, None, p.tolerance)?;
            out.push("adaptive", surface_row(&h, Shape::Sphere)?);
            h
        } else {
            let shapes = [Shape::Sphere, Shape::Ellipsoid, Shape::Superellipsoid];
            let cameras = [DVec3::Z, DVec3::X, DVec3::Y];
            let keys: Vec<TriangleHierarchy> = (0..p.keys)
                .map(|i| key_hierarchy(shapes[i], Some(cameras[i]), p.tolerance))
                .collect::<Result<_, _>>()?;
            let refs: Vec<&TriangleHierarchy> = keys.iter().collect();
            let h = interpolate(&refs, &bernstein_weights(p.keys - 1, p.t))?;
            let mut row = Row::new()
                .count("union_triangles", h.leaves().len())
                .bool("conforming", h.is_conforming())
                .float("area", area(&h)?);
            // Thm 180 at the end points: the union at weight eᵢ has exactly the shape of key i.
            let mut defect: f64 = 0.0;
            for i in [0, p.keys - 1] {
                let mut w = vec![0.0; p.keys];
                w[i] = 1.0;
                defect = defect.max((area(&interpolate(&refs, &w)?)? - area(&keys[i])?).abs() / area(&keys[i])?);
            }
            row = row.float("endpoint_area_defect", defect);
            for (i, k) in keys.iter().enumerate() {
                row = row
                    .count(&format!("key{i}_triangles", i = i), k.leaves().len())
                    .float(&format!("key{i}_area"), area(k)?);
            }
            out.push("interpolation", row);
            h
        };
        if p.write_mesh {
            let s = h.leaf_surface()?;
            out.artefact(Artefact::Mesh {
                name: "leaves".into(),
                positions: s.positions.iter().map(|q| q.to_array()).collect(),
                faces: s.mesh.faces().to_vec(),
            });
            let depth: Vec<usize> = h.leaves().into_iter().map(|n| h.path(n).1.len()).collect();
            let max_depth = depth.iter().copied().max().unwrap_or(1).max(1) as f64;
            let camera = Camera::orbit(&s.positions, -45.0, 35.0, 2.8, 40.0);
            let opts = RenderOptions { width: 480, height: 480, ..RenderOptions::default() };
            let img = render::render(&s.positions, s.mesh.faces(), &camera, &opts, |f, _| {
                render::viridis(depth[f] as f64 / max_depth)
            });
            out.artefact(render::png("view_depth", opts.width, opts.height, img));
        }
        Ok(out)
    }
}

/// A key shape (radial graphs over the unit sphere).
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum Shape {
    Sphere,
    Ellipsoid,
    Superellipsoid,
    /// r = 1 + 0.25 (x⁴ + y⁴ + z⁴ − 3/5)·5/2: six bumps on the axes (a "star", Fig. 8.12).
    Star,
    /// r = 0.7 + 0.6 x² (unit direction): a "bone" along x (Fig. 8.12).
    Bone,
}

impl Shape {
    /// Radial projection of `p` onto the shape.
    fn project(self, p: DVec3) -> DVec3 {
        let d = p.normalize();
        let r = match self {
            Shape::Sphere => 1.0,
            Shape::Ellipsoid => 1.0 / ((d.x / 1.5).powi(2) + d.y.powi(2) + (d.z / 0.6).powi(2)).sqrt(),
            Shape::Superellipsoid => (d.x.powi(4) + d.y.powi(4) + d.z.powi(4)).powf(-0.25),
            Shape::Star => 1.0 + 0.625 * (d.x.powi(4) + d.y.powi(4) + d.z.powi(4) - 0.6),
            Shape::Bone => 0.7 + 0.6 * d.x * d.x,
        };
        d * r
    }
}

/// Radial distance of a leaf's centroid from the shape.
pub(crate) fn deviation(h: &TriangleHierarchy, n: usize, shape: Shape) -> f64 {
    let c = h.vertices(n).iter().map(|&v| h.positions[v]).sum::<DVec3>() / 3.0;
    (shape.project(c) - c).length()
}

/// Icosahedron refined until every leaf (facing `camera`, if given) deviates less than `tol`.
pub(crate) fn key_hierarchy(shape: Shape, camera: Option<DVec3>, tol: f64) -> Result<TriangleHierarchy, KindError> {
    refined_shape(shape, |h, n| {
        let facing = camera.is_none_or(|c| h.vertices(n).iter().any(|&v| h.positions[v].normalize().dot(c) > 0.0));
        facing && deviation(h, n, shape) > tol
    })
}

/// The icosahedron projected onto `shape`, refined (Alg. 177, new vertices projected onto the
/// shape) at every leaf `marks` until it marks none.
pub(crate) fn refined_shape(
    shape: Shape,
    marks: impl Fn(&TriangleHierarchy, usize) -> bool,
) -> Result<TriangleHierarchy, KindError> {
    // Condition 178.2: every key uses the marking of the unit icosahedron, whatever its shape.
    let base = surfaces::icosahedron()?;
    let marking = TriangleHierarchy::from_surface(&base);
    let roots: Vec<[usize; 3]> = (0..marking.root_count()).map(|r| marking.vertices(r)).collect();
    let mut h =
        TriangleHierarchy::from_marked_roots(base.positions.iter().map(|&q| shape.project(q)).collect(), &roots);
    loop {
        let marked: Vec<usize> = h.leaves().into_iter().filter(|&n| marks(&h, n)).collect();
        if marked.is_empty() {
            return Ok(h);
        }
        if h.leaves().len() as f64 > MAX_LEAVES {
            return Err(KindError("more than 2·10⁶ triangles; raise the tolerance".into()));
        }
        h.refine(&marked, &mut |a, b| shape.project(0.5 * (a + b)))?;
    }
}

pub(crate) fn area(h: &TriangleHierarchy) -> geom::Result<f64> {
    let s = h.leaf_surface()?;
    Ok(IntrinsicGeometry::from_positions(&s.mesh, &s.positions)?.total_area())
}

fn surface_row(h: &TriangleHierarchy, shape: Shape) -> Result<Row, KindError> {
    let s = h.leaf_surface()?;
    let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions)?;
    let max_dev = h.leaves().into_iter().map(|n| deviation(h, n, shape)).fold(0.0, f64::max);
    let min_angle = g.corner_angles.iter().flatten().cloned().fold(f64::INFINITY, f64::min);
    Ok(Row::new()
        .count("triangles", s.mesh.face_count())
        .count("vertices", s.mesh.vertex_count())
        .count("depth", h.leaves().into_iter().map(|n| h.path(n).1.len()).max().unwrap_or(0))
        .bool("conforming", h.is_conforming())
        .int("chi", s.mesh.euler_characteristic())
        .float("max_deviation", max_dev)
        .float("area_error", (g.total_area() - 4.0 * std::f64::consts::PI).abs())
        .float("min_angle_degrees", min_angle.to_degrees()))
}
