//! `geodesics`: straightest geodesics on polyhedral surfaces (thesis ch. 2.2–2.4) — the discrete
//! Gauss–Bonnet theorem for geodesic polygons (Thm 42 with partial curvature, Def. 41), the
//! holonomy of parallel translation (Lemma 47), straight lines on a flat patch (Def. 34), and the
//! convergence of the geodesic Euler and Runge–Kutta integrators (Alg. 48, 49; Fig. 2.9).

use std::f64::consts::TAU;

use geom::geodesics::chart_to_ambient;
use geom::geodesics::{geodesic_euler, geodesic_runge_kutta, IntegratorStep, ProjectedField};
use geom::geodesics::{
    holonomy, straightest_geodesic, Direction, FaceCharts, GeodesicPolygon, StopReason, SurfacePoint, TangentVector,
};
use geom::random::SplitMix64;
use glam::{DVec2, DVec3};

use polycmc_engine::kind::{ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc};
use polycmc_engine::{choice, params};

use crate::named_meshes::NamedSurface;

choice! {
    /// What a `geodesics` point computes.
    pub enum Study {
        /// Geodesic polygons: Gauss–Bonnet (Thm 42) and holonomy (Lemma 47).
        GaussBonnet = "gauss_bonnet",
        /// Euler / Runge–Kutta error on the rotation field of the icosphere (Alg. 48, 49).
        Integrators = "integrators",
        /// Straightness on a flat patch (Def. 34).
        FlatLines = "flat_lines",
    }
}

choice! {
    /// Geodesic integrator.
    pub enum Method {
        /// Geodesic Euler method (Alg. 48).
        Euler = "euler",
        /// Geodesic Runge–Kutta method of order 4 (Alg. 49).
        Rk4 = "rk4",
    }
}

params! {
    /// Parameters of the `geodesics` kind.
    pub struct GeodesicsParams {
        /// What to compute: gauss_bonnet (geodesic polygons: Thm 42 and Lemma 47), integrators
        /// (Euler / Runge–Kutta error on the rotation field of the icosphere), flat_lines
        /// (straightness on a flat patch).
        study: Study = Study::GaussBonnet,
        /// Surface: a named surface (see the table at the end of `polycmc list`).
        surface: NamedSurface = NamedSurface::Cube,
        /// Resolution n of the named surface (its sizes as functions of n: `polycmc list`).
        resolution: usize = 6,
        /// gauss_bonnet: geodesic radius of the ring polygons around the centre vertices.
        radius: f64 = 0.6,
        /// gauss_bonnet: corners per polygon.
        corners: usize = 10,
        /// gauss_bonnet: snap corners to vertices (polygons through vertices).
        snap: bool = false,
        /// gauss_bonnet: number of polygons (centres drawn with a fixed seed).
        polygons: usize = 8,
        /// Seed of the deterministic centre / start choice.
        seed: u64 = 1,
        /// integrators: euler or rk4.
        method: Method = Method::Rk4,
        /// integrators: steps per revolution n (h = 2π/n).
        steps: usize = 12,
        /// integrators: latitude of the start point in degrees.
        latitude_deg: f64 = 30.0,
        /// flat_lines: number of random geodesics.
        lines: usize = 200,
    }
}

/// The geodesics kind.
pub struct Geodesics;

impl ExperimentKind for Geodesics {
    type Params = GeodesicsParams;
    const NAME: &'static str = "geodesics";
    const DOC: &'static str = "Straightest geodesics (thesis ch. 2.2–2.4): Gauss–Bonnet for geodesic polygons with \
        partial curvature (Thm 42), holonomy of parallel translation (Lemma 47), straight lines on a flat patch, and \
        geodesic Euler / Runge–Kutta convergence on the rotation field of an icosphere (Alg. 48/49, Fig. 2.9)";
    fn tables() -> Vec<TableDoc> {
        vec![
            TableDoc::new(
                "polygons",
                &[
                    ("polygon", "", "polygon number"),
                    ("centre", "", "vertex the polygon surrounds"),
                    ("centre_curvature", "rad", "Gauss curvature (angle defect) of that vertex"),
                    ("corners", "", "corners of the geodesic polygon"),
                    ("vertex_corners", "", "corners lying on vertices"),
                    ("side_vertex_passages", "", "vertices passed through by the sides (θ/2 rule)"),
                    ("interior_vertices", "", "vertices inside the polygon"),
                    ("interior_curvature", "rad", "Σ K over interior vertices"),
                    ("partial_curvature", "rad", "partial curvature of the vertices on the sides (Def. 41)"),
                    ("geodesic_curvature", "rad", "Σ of the turning angles at the corners"),
                    ("gauss_bonnet_residual", "rad", "Gauss–Bonnet residual of the polygon (Thm 42)"),
                    ("complement_residual", "rad", "the same for the complement region"),
                    ("holonomy_defect", "rad", "rotation of a parallel-transported vector around the polygon"),
                    ("holonomy_error", "rad", "holonomy defect − enclosed curvature"),
                ],
            ),
            TableDoc::new(
                "integrator",
                &[
                    ("method", "", "integrator (geodesic Euler or Runge–Kutta)"),
                    ("n", "", "steps"),
                    ("h", "length", "step size"),
                    ("step_length", "length", "length of one step"),
                    ("mean_edge", "length", "mean edge length of the mesh"),
                    ("error", "length", "distance of the end point from the smooth geodesic's"),
                ],
            ),
            TableDoc::new(
                "flat_lines",
                &[
                    ("lines", "", "straightest geodesics traced"),
                    ("vertex_passages", "", "vertices they passed through"),
                    ("max_deviation", "length", "max distance from the straight line"),
                    ("max_length_error", "length", "max length error"),
                ],
            ),
        ]
    }

    fn validate(p: &GeodesicsParams) -> Result<(), Rejection> {
        p.surface.check(p.resolution)?;
        if !(p.radius.is_finite() && p.radius > 0.0) {
            return Err(Rejection::new("radius", "must be a finite number > 0"));
        }
        if p.corners < 3 {
            return Err(Rejection::new("corners", "a polygon needs at least 3 corners"));
        }
        if p.steps == 0 {
            return Err(Rejection::new("steps", "must be at least 1"));
        }
        if !(p.latitude_deg.abs() < 89.0) {
            return Err(Rejection::new("latitude_deg", "must lie in (−89°, 89°)"));
        }
        if p.study == Study::Integrators && p.surface != NamedSurface::Icosphere {
            return Err(Rejection::new("surface", "the integrators study uses the rotation field of the icosphere"));
        }
        if p.study == Study::FlatLines && p.surface != NamedSurface::Square {
            return Err(Rejection::new("surface", "the flat_lines study needs the flat square"));
        }
        Ok(())
    }

    fn run(p: &GeodesicsParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let surface = p.surface.build(p.resolution)?;
        let s = FaceCharts::new(&surface)?;
        let mut out = PointOutput::default();
        match p.study {
            Study::GaussBonnet => gauss_bonnet(p, &s, &mut out)?,
            Study::Integrators => integrators(p, &s, &mut out)?,
            Study::FlatLines => flat_lines(p, &s, &mut out)?,
        }
        Ok(out)
    }

    /// The models of [`crate::estimates::geodesic_polygons`] and [`crate::estimates::geodesic_traces`].
    fn estimate(p: &GeodesicsParams) -> polycmc_engine::kind::Estimate {
        use crate::estimates::{geodesic_polygon_drivers, geodesic_polygons, geodesic_traces};
        let faces = p.surface.size(p.resolution).1 as f64;
        let (bytes, work, drivers): (f64, f64, &[&'static str]) = match p.study {
            Study::GaussBonnet => {
                let (polygons, corners) = (p.polygons as f64, p.corners as f64);
                let (bytes, work) = geodesic_polygons(faces, polygons, corners);
                (bytes, work, geodesic_polygon_drivers(faces, polygons, corners))
            }
            Study::Integrators => {
                let (bytes, work) = geodesic_traces(faces, p.steps as f64);
                (bytes, work, &["resolution", "steps"])
            }
            Study::FlatLines => {
                let (bytes, work) = geodesic_traces(faces, p.lines as f64);
                (bytes, work, &["resolution", "lines"])
            }
        };
        polycmc_engine::kind::Estimate::new(bytes, work, drivers)
    }
}

fn gauss_bonnet(p: &GeodesicsParams, s: &FaceCharts, out: &mut PointOutput) -> Result<(), KindError> {
    let chi_surface = s.mesh.euler_characteristic();
    let mut rng = SplitMix64::new(p.seed);
    let (mut done, mut attempts) = (0usize, 0usize);
    while done < p.polygons && attempts < 50 * p.polygons {
        attempts += 1;
        // The first ring surrounds the vertex of largest |K| (a cube or pretzel corner), the
        // others random vertices.
        let centre = if attempts == 1 {
            (0..s.mesh.vertex_count())
                .filter(|&v| !s.is_boundary_vertex(v))
                .max_by(|&a, &b| s.angle_excess(a).abs().total_cmp(&s.angle_excess(b).abs()))
                .unwrap_or(0)
        } else {
            ((rng.next_f64() * s.mesh.vertex_count() as f64) as usize).min(s.mesh.vertex_count() - 1)
        };
        // Keep the rings simple: no other cone point of large curvature inside (Fig. 2.13,
        // Lemma 37.4); the centre itself may be one.
        let c = s.positions[centre];
        let crowded = (0..s.mesh.vertex_count())
            .any(|v| v != centre && s.angle_excess(v).abs() > 0.3 && s.positions[v].distance(c) < 1.2 * p.radius);
        if crowded || s.is_boundary_vertex(centre) {
            continue;
        }
        let corners = GeodesicPolygon::ring_corners(s, centre, p.radius, p.corners, p.snap)?;
        let reversed: Vec<SurfacePoint> = corners.iter().rev().copied().collect();
        let (Ok(poly), Ok(back)) = (GeodesicPolygon::through(s, &corners), GeodesicPolygon::through(s, &reversed))
        else {
            continue; // a corner in the shadow of a hyperbolic vertex (Lemma 37.4)
        };
        let (Ok(region), Ok(complement)) = (poly.left_region(s), back.left_region(s)) else { continue };
        let hol = holonomy(s, &poly, 0.3)?;
        let expected = TAU - region.interior_curvature - region.partial_curvature;
        let passages: usize = poly.sides.iter().map(|t| t.vertices_passed).sum();
        let vertex_corners = corners.iter().filter(|c| matches!(c, SurfacePoint::Vertex(_))).count();
        out.push(
            "polygons",
            Row::new()
                .count("polygon", done)
                .count("centre", centre)
                .float("centre_curvature", s.angle_excess(centre))
                .count("corners", corners.len())
                .count("vertex_corners", vertex_corners)
                .count("side_vertex_passages", passages)
                .count("interior_vertices", region.interior_vertices.len())
                .float("interior_curvature", region.interior_curvature)
                .float("partial_curvature", region.partial_curvature)
                .float("geodesic_curvature", region.geodesic_curvature)
                .float("gauss_bonnet_residual", region.gauss_bonnet_residual(1))
                .float("complement_residual", complement.gauss_bonnet_residual(chi_surface - 1))
                .float("holonomy_defect", hol.defect())
                .float("holonomy_error", hol.defect() - expected),
        );
        done += 1;
    }
    if done == 0 {
        return Err(KindError(format!(
            "no admissible polygon of radius {} found on {} after {attempts} attempts",
            p.radius, p.surface
        )));
    }
    Ok(())
}

fn integrators(p: &GeodesicsParams, s: &FaceCharts, out: &mut PointOutput) -> Result<(), KindError> {
    let field = ProjectedField(|x: DVec3| DVec3::Z.cross(x));
    let lat = p.latitude_deg.to_radians();
    let p0 = DVec3::new(lat.cos(), 0.0, lat.sin());
    let face = s.nearest_face_centroid(p0).unwrap_or(0);
    let y0 = IntegratorStep { face, p: s.chart_point(face, [1.0 / 3.0; 3]) };
    let h = TAU / p.steps as f64;
    let ys = if p.method == Method::Euler {
        geodesic_euler(s, &field, y0, h, p.steps)?
    } else {
        geodesic_runge_kutta(s, &field, y0, h, p.steps)?
    };
    let start = y0.ambient(s).normalize();
    let end = ys.last().map(|y| y.ambient(s).normalize()).unwrap_or(start);
    let mean_edge = s.geometry.edge_lengths.iter().sum::<f64>() / s.geometry.edge_lengths.len() as f64;
    out.push(
        "integrator",
        Row::new()
            .text("method", p.method.as_str())
            .count("n", p.steps)
            .float("h", h)
            .float("step_length", h * lat.cos())
            .float("mean_edge", mean_edge)
            .float("error", end.distance(start)),
    );
    Ok(())
}

fn flat_lines(p: &GeodesicsParams, s: &FaceCharts, out: &mut PointOutput) -> Result<(), KindError> {
    let mut rng = SplitMix64::new(p.seed);
    let (mut worst_dev, mut worst_len, mut vertices) = (0.0f64, 0.0f64, 0usize);
    for k in 0..p.lines {
        // Every other line starts at a vertex, so that lines run through vertices.
        let start = if k % 2 == 0 {
            let v = ((rng.next_f64() * s.mesh.vertex_count() as f64) as usize).min(s.mesh.vertex_count() - 1);
            let w = ((rng.next_f64() * s.mesh.vertex_count() as f64) as usize).min(s.mesh.vertex_count() - 1);
            if s.is_boundary_vertex(v) || v == w {
                continue;
            }
            if k % 4 == 0 {
                // Aimed at another grid vertex: a line of rational slope through more vertices.
                TangentVector::from_ambient(s, SurfacePoint::Vertex(v), s.positions[w] - s.positions[v])
            } else {
                TangentVector::at_vertex_normalized(s, v, TAU * rng.next_f64())
            }
        } else {
            let f = ((rng.next_f64() * s.mesh.face_count() as f64) as usize).min(s.mesh.face_count() - 1);
            let (a, b) = (rng.next_f64(), rng.next_f64());
            let (a, b) = if a + b > 1.0 { (1.0 - a, 1.0 - b) } else { (a, b) };
            TangentVector {
                point: SurfacePoint::Face { face: f, bary: [1.0 - a - b, a, b] },
                direction: Direction::Face { face: f, dir: DVec2::from_angle(TAU * rng.next_f64()) },
            }
        };
        let tr = straightest_geodesic(s, &start, 100.0)?;
        let first = tr.segments.first().map(|g| (g.face, g.b - g.a)).unwrap_or((0, DVec2::X));
        let d = chart_to_ambient(s, first.0, first.1.normalize_or_zero());
        let p0 = start.point.ambient(s);
        for q in tr.ambient_points(s) {
            worst_dev = worst_dev.max(((q - p0) - (q - p0).dot(d) * d).length());
        }
        let boundary = matches!(tr.stop, StopReason::BoundaryEdge { .. } | StopReason::BoundaryVertex { .. });
        let exact = ray_to_square_boundary(p0, d, 4.0);
        if boundary {
            worst_len = worst_len.max((tr.length - exact).abs());
        }
        vertices += tr.vertices_passed;
    }
    out.push(
        "flat_lines",
        Row::new()
            .count("lines", p.lines)
            .count("vertex_passages", vertices)
            .float("max_deviation", worst_dev)
            .float("max_length_error", worst_len),
    );
    Ok(())
}

fn ray_to_square_boundary(p: DVec3, d: DVec3, size: f64) -> f64 {
    let axis = |x: f64, dx: f64| {
        if dx > 0.0 {
            (size - x) / dx
        } else if dx < 0.0 {
            -x / dx
        } else {
            f64::INFINITY
        }
    };
    axis(p.x, d.x).min(axis(p.y, d.y))
}
