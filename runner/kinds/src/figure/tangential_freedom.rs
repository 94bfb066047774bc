//! Figure 6.3 (thesis §6.1, Remark 146): two discrete minimal meshes with the same trace. A
//! discrete minimal graph over the square [−1, 1]² with the saddle boundary z = c(x² − y²): the
//! square cut into four triangles by its diagonals, each subdivided into n rows, every interior
//! vertex free (`geom::minimal::relax_to_critical_point`, the full gradient ∇area = 0). The mesh
//! and the boundary are mapped to themselves by the rotations by π about the diagonals
//! (x, y, z) ↦ (y, x, −z), (−y, −x, −z), so the four vertices of the first ring lie on their
//! axes at z = 0 and, with the centre, span the middle planar square Q. In a planar star the area
//! does not depend on the position of its vertex, so (b) — the centre moved inside Q and each of
//! Q's four triangles split at an interior point — is again discrete minimal with the same trace.
//!
//! `data` rows: per panel `gradient_residual` (max_p |∇_p area| over interior vertices, over the
//! diameter, against 0) and `vertices`; panel 0 `planarity` (max |z| over Q's vertices, against
//! 0: the symmetry); panel 1 `area` (against (a)'s), `hausdorff` (max over the vertices and face
//! centroids of either mesh of the distance to the other's faces, against 0), `displacement`
//! (the centre's motion, against the prescribed one), `gauge_steps` (normal-gauge Newton steps
//! from (b), against 0: it is already critical).

use glam::DVec3;

use geom::minimal::{normal_gauge_critical_point, relax_to_critical_point, NewtonOptions, RelaxationOptions};
use geom::operators::{area, area_gradient};
use geom::Surface;

use super::common::{check, panel, panel_size, render_mesh, BACKGROUND};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Image, Scene, Wireframe};

params! {
    /// Parameters of Fig. 6.3.
    pub struct TangentialFreedom {
        /// Panel width and height in pixels.
        size: u32 = 1000,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Rows n of each of the square's four triangles.
        rows: usize = 5,
        /// Height c of the saddle boundary z = c(x² − y²).
        height: f64 = 0.5,
    }
}

impl TangentialFreedom {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("rows", self.rows, 2..=12)?;
        if !(self.height > 0.0 && self.height <= 1.0) {
            return Err(Rejection::new("height", "must lie in (0, 1]"));
        }
        Ok(())
    }
}

/// The four-triangle square with n rows, heights c(x² − y²).
fn saddle_start(n: usize, c: f64) -> Result<Surface, KindError> {
    let corner = [
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(-1.0, 1.0, 0.0),
        DVec3::new(-1.0, -1.0, 0.0),
        DVec3::new(1.0, -1.0, 0.0),
    ];
    let index = |j: usize, q: usize, i: usize| if j == 0 { 0 } else { 1 + 2 * j * (j - 1) + (q * j + i) % (4 * j) };
    let mut positions = vec![DVec3::ZERO];
    for j in 1..=n {
        for q in 0..4 {
            for i in 0..j {
                let (a, b) = (corner[q], corner[(q + 1) % 4]);
                let x = (a + (b - a) * i as f64 / j as f64) * j as f64 / n as f64;
                positions.push(DVec3::new(x.x, x.y, c * (x.x * x.x - x.y * x.y)));
            }
        }
    }
    let mut faces = Vec::new();
    for q in 0..4 {
        for j in 0..n {
            for i in 0..=j {
                faces.push([index(j, q, i), index(j + 1, q, i), index(j + 1, q, i + 1)]);
                if i < j {
                    faces.push([index(j, q, i), index(j + 1, q, i + 1), index(j, q, i + 1)]);
                }
            }
        }
    }
    Ok(Surface::new(positions, faces)?)
}

/// max |∇_p area| over interior vertices.
fn gradient_residual(s: &Surface) -> f64 {
    let g = area_gradient(&s.mesh, &s.positions);
    (0..s.positions.len()).filter(|&v| !s.mesh.is_boundary_vertex(v)).map(|v| g[v].length()).fold(0.0, f64::max)
}

/// Distance from x to the triangle abc (closest point by the region test of Ericson §5.1.5).
fn point_triangle(x: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let segment = |p: DVec3, q: DVec3| {
        let t = ((x - p).dot(q - p) / (q - p).length_squared()).clamp(0.0, 1.0);
        x.distance(p + t * (q - p))
    };
    let n = (b - a).cross(c - a);
    let y = x - (x - a).dot(n) / n.length_squared() * n;
    let inside = [(a, b), (b, c), (c, a)].iter().all(|&(p, q)| (q - p).cross(y - p).dot(n) >= 0.0);
    if inside {
        x.distance(y)
    } else {
        segment(a, b).min(segment(b, c)).min(segment(c, a))
    }
}

/// max over the vertices and face centroids of `from` of the distance to the faces of `to`.
fn one_sided(from: &Surface, to: &Surface) -> f64 {
    let samples = from.positions.iter().copied().chain(
        from.mesh.faces().iter().map(|f| (from.positions[f[0]] + from.positions[f[1]] + from.positions[f[2]]) / 3.0),
    );
    samples
        .map(|x| {
            to.mesh
                .faces()
                .iter()
                .map(|f| point_triangle(x, to.positions[f[0]], to.positions[f[1]], to.positions[f[2]]))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

/// (b): the centre moved by `shift` inside Q, each of Q's four triangles split at an interior point.
fn remeshed(a: &Surface, shift: DVec3) -> Result<Surface, KindError> {
    let mut positions = a.positions.clone();
    positions[0] += shift;
    let mut faces = Vec::new();
    for f in a.mesh.faces() {
        if f.contains(&0) {
            let w = [0.2, 0.5, 0.3];
            let x = w[0] * positions[f[0]] + w[1] * positions[f[1]] + w[2] * positions[f[2]];
            let k = positions.len();
            positions.push(x);
            faces.extend([[f[0], f[1], k], [f[1], f[2], k], [f[2], f[0], k]]);
        } else {
            faces.push(*f);
        }
    }
    Ok(Surface::new(positions, faces)?)
}

const EDGES: Wireframe = Wireframe { colour: [0.1, 0.1, 0.12], width: 1.2 };

/// Figure 6.3.
pub(super) fn two_minimal_meshes(p: &TangentialFreedom, out: &mut PointOutput) -> Result<Image, KindError> {
    let start = saddle_start(p.rows, p.height)?;
    let relaxed = relax_to_critical_point(&start, 0.0, &RelaxationOptions::default())?;
    let a = relaxed.surface;
    let diameter = relaxed.scale;
    let square: Vec<usize> = (0..5).collect();
    let planarity = square.iter().map(|&v| a.positions[v].z.abs()).fold(0.0, f64::max);
    let half = a.positions[1].x.abs().min(a.positions[1].y.abs());
    let shift = DVec3::new(0.45 * half, -0.3 * half, 0.0);
    let b = remeshed(&a, shift)?;
    let mut panels = Vec::new();
    for (k, s) in [&a, &b].into_iter().enumerate() {
        check(
            out,
            k,
            "gradient_residual",
            gradient_residual(s) / diameter,
            0.0,
            "Def. 90: ∇area = 0 at every interior vertex",
        );
        check(
            out,
            k,
            "vertices",
            s.positions.len() as f64,
            (1 + 2 * p.rows * (p.rows + 1) + 4 * k) as f64,
            "1 + 2n(n + 1), + 4 split points",
        );
    }
    check(out, 0, "planarity", planarity, 0.0, "Q's vertices on the axes of the rotations by π: z = 0");
    let (area_a, area_b) = (area(&a.mesh, &a.positions), area(&b.mesh, &b.positions));
    check(out, 1, "area", area_b, area_a, "Remark 146: the same trace, the same area");
    let hausdorff = one_sided(&a, &b).max(one_sided(&b, &a));
    check(out, 1, "hausdorff", hausdorff, 0.0, "the same trace: symmetric distance of samples to the other's faces");
    check(
        out,
        1,
        "displacement",
        b.positions[0].distance(a.positions[0]),
        shift.length(),
        "the prescribed motion of the centre",
    );
    let gauge = normal_gauge_critical_point(&b, 0.0, &NewtonOptions::default())?;
    check(
        out,
        1,
        "gauge_steps",
        (gauge.residuals.len() - 1) as f64,
        0.0,
        "normal-gauge Newton from (b): already critical",
    );
    for (k, s) in [&a, &b].into_iter().enumerate() {
        let mesh = render_mesh(s);
        let scene = Scene::new(&mesh).wireframe(EDGES);
        let caption = format!(
            "{}: {} vertices, area {:.10}, max|∇area| = {:.0e}",
            if k == 0 { "relaxed" } else { "middle square re-meshed" },
            s.positions.len(),
            if k == 0 { area_a } else { area_b },
            gradient_residual(s)
        );
        panels.push(panel(p.size, &scene, &s.positions, (-70.0, 55.0), caption));
    }
    // Close-ups of Q and its neighbours from above.
    for (k, s) in [&a, &b].into_iter().enumerate() {
        let mesh = render_mesh(s);
        let scene = Scene::new(&mesh).wireframe(EDGES);
        let near: Vec<DVec3> = s.positions.iter().copied().filter(|x| x.truncate().length() < 2.2 * half).collect();
        let caption = if k == 0 { "Q from above: 4 triangles" } else { "Q from above: centre moved, 12 triangles" };
        panels.push(panel(p.size, &scene, &near, (-90.0, 89.0), caption.into()));
    }
    let title = "Figure 6.3: two discrete minimal meshes with the same trace (the middle square Q is planar)";
    Ok(compose(&panels, 2, Some(title), None, BACKGROUND))
}
