//! `conjugation`: discrete conjugation against exact answers — Cor. 139 (Platonic solids on the
//! great S² → dual solids), the great-S² octant → unit-sphere octant, the Clifford rectangle →
//! cylinder of radius ½, Lawson's ξ₂,₂ quadrilateral → hexagonal mirror planes (Fig. 5.5), and the
//! Euclidean discrete half-catenoid → non-conforming helicoid (Thm 103).

use std::f64::consts::PI;

use geom::conjugation::{
    arc_planes, conjugate_conforming, conjugate_nonconforming, conjugate_s3, half_catenoid, quadrilateral_polygon_mesh,
    triangle_polygon_mesh, ArcPlane, ContourPatch,
};
use geom::harmonic::{
    domain_weights, euclidean_gradient, pinkall_polthier_euclidean, pinkall_polthier_s3, EuclideanConstraint,
    HarmonicOptions,
};
use geom::s3::{clifford_quadrilateral, lawson_quadrilateral, octant_triangle};
use geom::surfaces::{icosahedron, octahedron, tetrahedron};
use glam::{DMat3, DVec3, DVec4};

use polycmc_engine::kind::{
    in_range, Artefact, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc,
};
use polycmc_engine::{choice, params};

choice! {
    /// The surface conjugated and the exact answer it is compared with.
    pub enum Case {
        /// Octahedron on the great S² → cube (Cor. 139).
        Octahedron = "octahedron",
        /// Tetrahedron → tetrahedron (Cor. 139).
        Tetrahedron = "tetrahedron",
        /// Icosahedron → dodecahedron (Cor. 139).
        Icosahedron = "icosahedron",
        /// Great-S² octant → unit-sphere octant.
        Octant = "octant",
        /// Clifford rectangle → cylinder of radius ½.
        Clifford = "clifford",
        /// Lawson's ξ₂,₂ quadrilateral → mirror planes at 120° (Fig. 5.5).
        Lawson = "lawson",
        /// Euclidean half-catenoid → non-conforming helicoid (Thm 103).
        Catenoid = "catenoid",
    }
}

params! {
    /// Parameters of the `conjugation` kind.
    pub struct ConjugationParams {
        /// octahedron, tetrahedron, icosahedron, octant, clifford, lawson or catenoid.
        case: Case = Case::Octahedron,
        /// Segments per side (octant, clifford, lawson) or sectors of the half catenoid (rings =
        /// resolution / 2); ignored for the Platonic solids.
        resolution: usize = 8,
        /// Harmonic-map steps (Pinkall–Polthier iteration) before conjugating (not for Platonic solids).
        steps: usize = 5,
        /// Also return the conjugate mesh (dual cells triangulated, or the non-conforming helicoid).
        artefacts: bool = false,
    }
}

/// The conjugation kind.
pub struct Conjugation;

impl ExperimentKind for Conjugation {
    type Params = ConjugationParams;
    const NAME: &'static str = "conjugation";
    const DOC: &'static str = "Discrete conjugation against exact answers: Platonic solids → dual solids (Cor. 139), \
        great-S² octant → unit-sphere octant, Clifford rectangle → cylinder of radius ½, Lawson ξ₂,₂ → planes at \
        120° (Fig. 5.5), discrete catenoid → non-conforming helicoid (Thm 103); one row per measured quantity";
    fn tables() -> Vec<TableDoc> {
        vec![TableDoc::new(
            "conjugation",
            &[
                ("h", "length", "mesh size"),
                ("quantity", "", "what is measured (e.g. mean_radius, edge_length)"),
                ("measured", "", "value on the conjugate surface"),
                ("exact", "", "exact value of the smooth or polar-dual answer"),
                ("error", "", "|measured − exact|"),
                ("reference", "", "thesis statement the exact value comes from"),
            ],
        )]
    }

    fn validate(p: &ConjugationParams) -> Result<(), Rejection> {
        in_range("resolution", p.resolution, 2..=256)?;
        in_range("steps", p.steps, 1..=5000)
    }

    /// The harmonic-map steps on the r × r patch and its conjugate (see
    /// [`crate::estimates::harmonic_conjugation`]); the Platonic solids are a few faces.
    fn estimate(p: &ConjugationParams) -> polycmc_engine::kind::Estimate {
        let per_case = match p.case {
            Case::Octahedron | Case::Tetrahedron | Case::Icosahedron => return polycmc_engine::kind::Estimate::small(),
            Case::Lawson | Case::Clifford => 250.0,
            Case::Octant => 80.0,
            Case::Catenoid => 20.0,
        };
        let (bytes, work) = crate::estimates::harmonic_conjugation(per_case, p.resolution as f64, p.steps as f64);
        polycmc_engine::kind::Estimate::new(bytes, work, &["resolution", "steps"])
    }

    fn run(p: &ConjugationParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let mut out = PointOutput::default();
        match p.case {
            Case::Octahedron | Case::Tetrahedron | Case::Icosahedron => platonic(p, &mut out)?,
            Case::Catenoid => catenoid(p, &mut out)?,
            _ => spherical_patch(p, &mut out)?,
        }
        Ok(out)
    }
}

/// One measured quantity; h = 1/resolution (mesh size of the parameter domain) for plots.
fn row(out: &mut PointOutput, h: f64, quantity: &str, measured: f64, exact: f64, reference: &str) {
    out.push(
        "conjugation",
        Row::new()
            .float("h", h)
            .text("quantity", quantity)
            .float("measured", measured)
            .float("exact", exact)
            .float("error", (measured - exact).abs())
            .text("reference", reference),
    );
}

fn platonic(p: &ConjugationParams, out: &mut PointOutput) -> Result<(), KindError> {
    let h = 1.0 / p.resolution as f64;
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let (s, edge, radius) = match p.case {
        Case::Octahedron => (octahedron()?, 1.0 / 3f64.sqrt(), 0.5),
        Case::Tetrahedron => (tetrahedron()?, 2.0 * 6f64.sqrt() / 9.0, 1.0 / 3.0),
        _ => (icosahedron()?, 2.0 / 15f64.sqrt(), phi / 5f64.sqrt()),
    };
    let x: Vec<DVec4> = s.positions.iter().map(|v| v.extend(0.0)).collect();
    let w = domain_weights(&s.mesh, &x)?;
    let c = conjugate_s3(&s.mesh, &w, &x)?;
    let mut longest: f64 = 0.0;
    let mut shortest = f64::INFINITY;
    for h in 0..s.mesh.halfedge_count() {
        if let Some(t) = s.mesh.twin(h) {
            let d = (c.face_points[h / 3] - c.face_points[t / 3]).length();
            longest = longest.max(d);
            shortest = shortest.min(d);
        }
    }
    let n = c.face_points.len() as f64;
    let centre = c.face_points.iter().fold(DVec3::ZERO, |a, &b| a + b) / n;
    let rmax = c.face_points.iter().map(|q| (*q - centre).length()).fold(0.0, f64::max);
    let rmin = c.face_points.iter().map(|q| (*q - centre).length()).fold(f64::INFINITY, f64::min);
    let refr = "Cor. 139: dual Platonic solid";
    row(out, h, "dual_edge_max", longest, edge, refr);
    row(out, h, "dual_edge_min", shortest, edge, refr);
    row(out, h, "circumradius_max", rmax, radius, refr);
    row(out, h, "circumradius_min", rmin, radius, refr);
    row(out, h, "max_closedness", c.closedness.iter().cloned().fold(0.0, f64::max), 0.0, "Thm 137");
    if p.artefacts {
        let (pos, faces) = c.triangulated_dual(&s.mesh, &|_, _, _| None);
        out.artefact(mesh("conjugate", &pos, faces));
    }
    Ok(())
}

fn mesh(name: &str, pos: &[DVec3], faces: Vec<[usize; 3]>) -> Artefact {
    Artefact::Mesh { name: name.into(), positions: pos.iter().map(|p| p.to_array()).collect(), faces }
}

fn spherical_patch(p: &ConjugationParams, out: &mut PointOutput) -> Result<(), KindError> {
    let h = 1.0 / p.resolution as f64;
    let n = p.resolution;
    let patch = match p.case {
        Case::Octant => ContourPatch::place(&triangle_polygon_mesh(n)?, &octant_triangle()?)?,
        Case::Clifford => ContourPatch::place(&quadrilateral_polygon_mesh(n)?, &clifford_quadrilateral(0.6, 0.6)?)?,
        _ => ContourPatch::place(&quadrilateral_polygon_mesh(n)?, &lawson_quadrilateral()?)?,
    };
    let pp =
        pinkall_polthier_s3(&patch.mesh, &patch.constraints, &patch.positions, p.steps, HarmonicOptions::default())?;
    patch.check_boundary_order(&pp.image)?;
    let c = conjugate_s3(&patch.mesh, &pp.weights, &pp.image)?;
    let pl = arc_planes(&patch, &c)?;
    let spread = pl.iter().map(|q| q.spread).fold(0.0, f64::max);
    row(out, h, "max_plane_spread", spread, 0.0, "Thm 141 (3): conjugate arcs are planar");
    let last = pp.log.last().copied();
    row(out, h, "max_balancing_residual", last.map_or(f64::NAN, |l| l.max_balancing_residual), 0.0, "Thm 125");
    match p.case {
        Case::Octant => {
            let o = meet(&pl[0], &pl[1], &pl[2]);
            let r: Vec<f64> = c.face_points.iter().map(|q| (*q - o).length()).collect();
            let mean = r.iter().sum::<f64>() / r.len() as f64;
            row(out, h, "mean_radius", mean, 1.0, "the great S² conjugates to the unit sphere (H = 1)");
            row(out, h, "max_radius_deviation", r.iter().map(|x| (x - 1.0).abs()).fold(0.0, f64::max), 0.0, "O(h²)");
        }
        Case::Clifford => {
            let axis = pl[1].normal.cross(pl[3].normal).normalize();
            let m = DMat3::from_cols(pl[1].normal, pl[3].normal, axis).transpose();
            let o = m.inverse() * DVec3::new(pl[1].height, pl[3].height, 0.0);
            let r: Vec<f64> = c.face_points.iter().map(|q| (*q - o - (*q - o).dot(axis) * axis).length()).collect();
            row(
                out,
                h,
                "mean_cylinder_radius",
                r.iter().sum::<f64>() / r.len() as f64,
                0.5,
                "Clifford torus ↔ cylinder, H = 1",
            );
            row(out, h, "axis_misalignment", axis.cross(DVec3::X).length(), 0.0, "axis = Lie direction i of arcs 1, 3");
        }
        _ => {
            for (a, b) in [(0, 1), (1, 2), (2, 0)] {
                let ang = pl[a].normal.angle_between(pl[b].normal);
                row(
                    out,
                    h,
                    &format!("plane_angle_{}{}", a + 1, b + 1),
                    ang,
                    2.0 * PI / 3.0,
                    "Fig. 5.5: hexagonal mirror planes",
                );
            }
            row(out, h, "h2_minus_h4", pl[1].height - pl[3].height, 0.0, "arcs 2 and 4 coplanar");
        }
    }
    if p.artefacts {
        let (pos, faces) = c.triangulated_dual(&patch.mesh, &|_, _, _| None);
        out.artefact(mesh("conjugate", &pos, faces));
    }
    Ok(())
}

fn meet(a: &ArcPlane, b: &ArcPlane, c: &ArcPlane) -> DVec3 {
    DMat3::from_cols(a.normal, b.normal, c.normal).transpose().inverse() * DVec3::new(a.height, b.height, c.height)
}

fn catenoid(p: &ConjugationParams, out: &mut PointOutput) -> Result<(), KindError> {
    let h = 1.0 / p.resolution as f64;
    let (s, cons) = half_catenoid(0.8, p.resolution, (p.resolution / 2).max(2))?;
    let pp = pinkall_polthier_euclidean(&s.mesh, &cons, &s.positions, p.steps, HarmonicOptions::default())?;
    let m = &pp.image;
    let w = domain_weights(&s.mesh, m)?;
    let g = euclidean_gradient(&s.mesh, &w, m);
    let residual = (0..m.len())
        .map(|v| match cons[v] {
            EuclideanConstraint::Free => g[v].length(),
            EuclideanConstraint::Plane(n) => (g[v] - g[v].dot(n) * n).length(),
            _ => 0.0,
        })
        .fold(0.0, f64::max);
    row(out, h, "balancing_residual_of_id", residual, 0.0, "Cor. 95: M discrete minimal (iteration limit)");
    let star = conjugate_conforming(&s.mesh, m)?;
    let closed_vs_bal = (0..m.len())
        .filter(|&v| !s.mesh.is_boundary_vertex(v))
        .map(|v| (star.closedness[v] - g[v].length()).abs())
        .fold(0.0, f64::max);
    row(out, h, "closedness_minus_balancing", closed_vs_bal, 0.0, "Thm 103 proof: closedness ⇔ balancing");
    let (mut congruence, mut parallel): (f64, f64) = (0.0, 0.0);
    for f in 0..s.mesh.face_count() {
        let a = s.mesh.face(f).map(|v| m[v]);
        let b = star.corners[f];
        for i in 0..3 {
            congruence = congruence.max(((a[(i + 1) % 3] - a[i]).length() - (b[(i + 1) % 3] - b[i]).length()).abs());
        }
        let na = (a[1] - a[0]).cross(a[2] - a[0]).normalize();
        let nb = (b[1] - b[0]).cross(b[2] - b[0]).normalize();
        parallel = parallel.max((na - nb).length());
    }
    row(out, h, "congruence_error", congruence, 0.0, "Thm 103.4");
    row(out, h, "parallelism_error", parallel, 0.0, "Thm 103.4");
    let star2 = conjugate_nonconforming(&s.mesh, &star.corners)?;
    let shift = star2.positions[0] + m[0];
    let twice = m.iter().zip(&star2.positions).map(|(a, b)| (*a + *b - shift).length()).fold(0.0, f64::max);
    row(out, h, "double_conjugate_plus_m", twice, 0.0, "Thm 103.5: M** = −M");
    let mut line_err: f64 = 0.0;
    for side in [1.0f64, -1.0] {
        let pts: Vec<DVec3> = (0..s.mesh.edge_count())
            .filter(|&e| {
                let [a, b] = s.mesh.edge_vertices(e);
                s.mesh.is_boundary_edge(e)
                    && [a, b]
                        .iter()
                        .all(|&v| cons[v] != EuclideanConstraint::Free && m[v].y.abs() < 1e-9 && m[v].x * side > 0.0)
            })
            .map(|e| star.midpoints[e])
            .collect();
        for q in &pts {
            let d = *q - pts[0];
            line_err = line_err.max((d - d.dot(DVec3::Y) * DVec3::Y).length());
        }
    }
    row(
        out,
        h,
        "meridian_conjugate_line_error",
        line_err,
        0.0,
        "Thm 100.4: planar meridian ↔ straight line ⊥ its plane",
    );
    if p.artefacts {
        let mut pos = Vec::new();
        let mut faces = Vec::new();
        for c in &star.corners {
            let o = pos.len();
            pos.extend_from_slice(c);
            faces.push([o, o + 1, o + 2]);
        }
        out.artefact(mesh("helicoid_nonconforming", &pos, faces));
        out.artefact(mesh("catenoid", m, s.mesh.faces().to_vec()));
    }
    Ok(())
}
