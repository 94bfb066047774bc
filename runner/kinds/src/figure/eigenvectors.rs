//! Figures 6.4–6.6: the thesis' eigenvector figures of §6.5, with a `panels` table of the data
//! each panel shows so the picture can be checked against the thesis' numbers:
//!
//! - 6.4: the six lowest positive eigenvectors of S⁻¹Q (Def. 159) on the n = 15 square (ll_ur
//!   diagonals), as scalar fields φ = ⟨v, N⟩ drawn on the graph of φ; `overlap` = |Pφ|/|φ| with P
//!   the orthogonal projection (vertex samples) onto the smooth eigenspace span{sin(mx) sin(ny) :
//!   m² + n² = μ} of the nearest smooth eigenvalue μ (§6.2).
//! - 6.5: the λ₀ < 0 eigenvector of the discrete catenoid (14 meridians, 11 rings, y ∈ [−1.91,
//!   1.91]) as arrows on the surface, the same ℝ³-vectors drawn vertically (length |v_p|, sign of
//!   ⟨v_p, N_p⟩) on the domain grid (θ, y), and the smooth m = 0 Jacobi field f(y) of Lemma 150 on
//!   the same grid. f solves −f'' − 2 cosh⁻²y f = λ cosh²y f, f(−Y) = 0, f'(−Y) = 1 (RK4) at the
//!   smooth λ; `boundary_residual` = |f(Y)|/max|f| checks that λ is the eigenvalue, `overlap` is
//!   the cosine of the angle between ⟨v_p, N_p⟩ and f(y_p) over the interior vertices.
//! - 6.6: the catenoid's tangential eigenvectors λ₁, λ₂, λ₃, its first four normal eigenvectors
//!   after λ₀ (the thesis shows positions 147, 171, 204, 210, which hold tangential vectors in this
//!   spectrum), and those four projected onto the domain grid as in 6.5.

use glam::DVec3;

use geom::spectra::{catenoid_eigenvalues, normal_fraction, rectangle_eigenvalues, JacobiOperator, NORMAL_THRESHOLD};
use geom::surfaces::{discrete_catenoid, rectangle_grid, DiagonalPattern, DiscreteCatenoidParams};
use geom::Surface;

use super::common::{options, panel_size, render_mesh, BACKGROUND, SURFACE};
use crate::spectrum_export::{eigenpairs, normal_component, normal_pairs, normalized, vertex_field};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection, Row};
use polycmc_engine::params;
use polycmc_render::{
    compose, draw_scene, Arrows, ColourMap, Image, Mesh, Panel, ScalarField, Scene, Values, View, Wireframe,
};

params! {
    /// Parameters of Fig. 6.4.
    pub struct SquareModes {
        /// Panel width and height in pixels.
        size: u32 = 620,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Squares per side of the square.
        n: usize = 15,
    }
}

impl SquareModes {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("n", self.n, 4..=40)
    }
}

params! {
    /// Parameters of Figs. 6.5 and 6.6.
    pub struct CatenoidModes {
        /// Panel width and height in pixels.
        size: u32 = 620,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Catenoid meridians.
        meridians: usize = 14,
        /// Catenoid rings including the two boundary rings.
        rings: usize = 11,
        /// Catenoid boundary rings at z = ±height.
        height: f64 = 1.91,
    }
}

impl CatenoidModes {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("meridians", self.meridians, 3..=64)?;
        in_range("rings", self.rings, 3..=64)?;
        if !(self.height > 0.0 && self.height.is_finite()) {
            return Err(Rejection::new("height", "must be finite and > 0"));
        }
        Ok(())
    }
}

/// Thesis' λ₃₉₂ … λ₃₉₇ of the n = 15 square (§6.5).
const THESIS_SQUARE: [f64; 6] = [2.022, 5.094, 5.148, 8.347, 10.434, 10.445];

/// Figure 6.4.
pub(super) fn square_modes(p: &SquareModes, out: &mut PointOutput) -> Result<Image, KindError> {
    let pi = std::f64::consts::PI;
    let surface = rectangle_grid(pi, pi, p.n, p.n, DiagonalPattern::LowerLeftUpperRight)?;
    let solved = normal_pairs(&surface, 6, 0.0, 18)?;
    let smooth = rectangle_eigenvalues(pi, pi, 40)?;
    let nv = surface.positions.len();
    let field0 = ScalarField::new(Values::Vertex(vec![-1.0, 1.0]), ColourMap::Diverging, "φ / max|φ|");
    let mut panels = Vec::new();
    for (k, (index, lambda, x)) in solved.pairs.iter().enumerate() {
        let mut phi = normal_component(&solved.operator, nv, x);
        let max = phi.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        phi.iter_mut().for_each(|v| *v /= max);
        let mu = smooth.iter().min_by(|a, b| (a.lambda - lambda).abs().total_cmp(&(b.lambda - lambda).abs())).unwrap();
        let basis: Vec<Vec<f64>> = smooth
            .iter()
            .filter(|m| (m.lambda - mu.lambda).abs() < 1e-9)
            .map(|m| surface.positions.iter().map(|q| (m.m as f64 * q.x).sin() * (m.n as f64 * q.y).sin()).collect())
            .collect();
        let graph: Vec<DVec3> =
            surface.positions.iter().zip(&phi).map(|(q, &f)| DVec3::new(q.x, q.y, 0.6 * f)).collect();
        let mesh = Mesh::new(graph, surface.mesh.faces().to_vec());
        let field = ScalarField { values: Values::Vertex(phi.clone()), ..field0.clone() };
        let scene = Scene::new(&mesh).scalar(&field).wireframe(Wireframe { colour: [0.3, 0.3, 0.35], width: 0.6 });
        let view = View::new(-60.0, 30.0, "");
        panels.push(Panel {
            image: draw_scene(&scene, &view.camera(&mesh.positions), &options(p.size)),
            caption: format!("λ_{{{}}} = {:.3}", index, lambda),
        });
        out.push(
            "panels",
            Row::new()
                .count("panel", k)
                .count("index", *index)
                .float("lambda", *lambda)
                .float("thesis", THESIS_SQUARE[k])
                .float("smooth", mu.lambda)
                .float("normal_fraction", normal_fraction(x, &solved.operator.normals))
                .float("overlap", overlap(&phi, &basis)),
        );
    }
    let title = format!("Figure 6.4: first six positive eigenvectors, n = {} square", p.n);
    Ok(compose(&panels, 3, Some(&title), Some(&field0), BACKGROUND))
}

/// |Pφ|/|φ| for the orthogonal projection P onto span(basis) (Gram–Schmidt on the samples).
fn overlap(phi: &[f64], basis: &[Vec<f64>]) -> f64 {
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let mut ortho: Vec<Vec<f64>> = Vec::new();
    for b in basis {
        let mut v = b.clone();
        for o in &ortho {
            let c = dot(&v, o);
            v.iter_mut().zip(o).for_each(|(x, y)| *x -= c * y);
        }
        let n = dot(&v, &v).sqrt();
        ortho.push(v.iter().map(|x| x / n).collect());
    }
    let projected: f64 = ortho.iter().map(|o| dot(phi, o).powi(2)).sum();
    (projected / dot(phi, phi)).sqrt()
}

/// The catenoid of 6.5/6.6.
fn catenoid(p: &CatenoidModes) -> Result<Surface, KindError> {
    Ok(discrete_catenoid(&DiscreteCatenoidParams::symmetric(p.meridians, p.rings, p.height, 1.0)?)?)
}

/// The domain grid (θ, y) of the catenoid (faces across the seam θ = ±π get shifted copies of
/// their vertices with θ < 0) and, per original vertex, its grid position.
fn domain_grid(s: &Surface) -> (Mesh, Vec<DVec3>) {
    let at = |q: DVec3, shift: bool| {
        let t = q.y.atan2(q.x);
        DVec3::new(if shift && t < 0.0 { t + std::f64::consts::TAU } else { t }, q.z, 0.0)
    };
    let mut positions: Vec<DVec3> = s.positions.iter().map(|&q| at(q, false)).collect();
    let base = positions.clone();
    let mut copies = std::collections::BTreeMap::new();
    let faces = s
        .mesh
        .faces()
        .iter()
        .map(|f| {
            let t = f.map(|v| base[v].x);
            let wraps = t.iter().cloned().fold(f64::MIN, f64::max) - t.iter().cloned().fold(f64::MAX, f64::min) > 3.0;
            f.map(|v| {
                if wraps && base[v].x < 0.0 {
                    *copies.entry(v).or_insert_with(|| {
                        positions.push(at(s.positions[v], true));
                        positions.len() - 1
                    })
                } else {
                    v
                }
            })
        })
        .collect();
    (Mesh::new(positions, faces), base)
}

/// Longest arrow on the domain grid, in grid diameters.
const GRID_ARROW: f64 = 0.1;

/// One arrow per vertex, the longest 15 % of the surface's diameter.
fn surface_arrows(mesh: &Mesh, field: &[DVec3]) -> Arrows {
    let mut a = Arrows::at_vertices(mesh, field);
    a.fit(0.15 * mesh.diameter());
    a.width = 2.0;
    a
}

/// Vertical arrows of signed heights on the domain grid.
fn grid_arrows(base: &[DVec3], heights: &[f64], length: f64) -> Arrows {
    let vectors = heights.iter().map(|&h| DVec3::new(0.0, 0.0, h)).collect();
    let mut a = Arrows::new(base.to_vec(), vectors, vec![DVec3::Z; base.len()], 1.0);
    a.fit(length);
    a
}

/// |v_p| with the sign of ⟨v_p, N_p⟩: the thesis' projection of an ℝ³ⁿ field onto the grid.
fn projected_heights(op: &JacobiOperator, nv: usize, x: &[f64]) -> Vec<f64> {
    let field = vertex_field(op, nv, x);
    let phi = normal_component(op, nv, x);
    field.iter().zip(&phi).map(|(v, &f)| v.length() * if f < 0.0 { -1.0 } else { 1.0 }).collect()
}

fn surface_panel(p: &CatenoidModes, mesh: &Mesh, arrows: &Arrows, caption: String) -> Panel {
    let scene = Scene { colour: SURFACE, ..Scene::new(mesh) }.arrows(arrows).wireframe(Wireframe::default());
    let view = View::new(30.0, 12.0, "");
    Panel { image: draw_scene(&scene, &view.camera(&mesh.positions), &options(p.size)), caption }
}

fn grid_panel(p: &CatenoidModes, grid: &Mesh, arrows: &Arrows, caption: String) -> Panel {
    let scene = Scene { colour: SURFACE, ..Scene::new(grid) }.arrows(arrows).wireframe(Wireframe::default());
    let view = View::new(0.0, 25.0, "");
    Panel { image: draw_scene(&scene, &view.camera(&grid.positions), &options(p.size)), caption }
}

/// Thesis' λ₀ ≈ −0.542 of the discrete catenoid (§6.5, Figure 6.5).
const THESIS_LAMBDA0: f64 = -0.542;

/// Figure 6.5.
pub(super) fn catenoid_lambda0(p: &CatenoidModes, out: &mut PointOutput) -> Result<Image, KindError> {
    let surface = catenoid(p)?;
    let solved = normal_pairs(&surface, 1, -1.0, 8)?;
    let (index, lambda, x) = solved.pairs.first().ok_or_else(|| KindError("no normal eigenvector".into()))?;
    let nv = surface.positions.len();
    // Signed like the smooth f > 0: outward (Σ ⟨v_p, N_p⟩ > 0).
    let sign = normal_component(&solved.operator, nv, x).iter().sum::<f64>().signum();
    let x = &x.iter().map(|c| sign * c).collect::<Vec<f64>>();
    let mesh = render_mesh(&surface);
    let arrows = surface_arrows(&mesh, &vertex_field(&solved.operator, nv, x));
    let (grid, base) = domain_grid(&surface);
    let heights = projected_heights(&solved.operator, nv, x);
    let len = GRID_ARROW * grid.diameter();
    let smooth = catenoid_eigenvalues(-p.height, p.height, 0, 1)?[0].lambda;
    let (f, residual) = smooth_jacobi_field(smooth, p.height, &surface.positions);
    let interior: Vec<usize> = solved.operator.interior.vertices.clone();
    let phi = normal_component(&solved.operator, nv, x);
    let a: Vec<f64> = interior.iter().map(|&v| phi[v]).collect();
    let b: Vec<f64> = interior.iter().map(|&v| f[v]).collect();
    let cosine = a.iter().zip(&b).map(|(x, y)| x * y).sum::<f64>()
        / (a.iter().map(|x| x * x).sum::<f64>() * b.iter().map(|x| x * x).sum::<f64>()).sqrt();
    let panels = [
        surface_panel(p, &mesh, &arrows, format!("discrete λ_{{{index}}} = {lambda:.3}")),
        grid_panel(p, &grid, &grid_arrows(&base, &heights, len), "on the domain grid".into()),
        grid_panel(p, &grid, &grid_arrows(&base, &f, len), format!("smooth f(y), λ = {smooth:.3}")),
    ];
    out.push(
        "panels",
        Row::new()
            .count("index", *index)
            .float("lambda", *lambda)
            .float("thesis", THESIS_LAMBDA0)
            .float("smooth", smooth)
            .float("arrows_normal_fraction", arrows.normal_fraction())
            .float("overlap", cosine)
            .float("boundary_residual", residual),
    );
    let title = "Figure 6.5: catenoid eigenvector of λ_0 < 0 and the smooth Jacobi field";
    Ok(compose(&panels, 3, Some(title), None, BACKGROUND))
}

/// f(y_p) at every position's height y = z for the m = 0 smooth Jacobi equation at `lambda`
/// (normalized to max |f| = 1 over the positions), and |f(Y)|/max|f| on a fine RK4 grid.
fn smooth_jacobi_field(lambda: f64, height: f64, positions: &[DVec3]) -> (Vec<f64>, f64) {
    const STEPS: usize = 20_000;
    let h = 2.0 * height / STEPS as f64;
    let rhs = |y: f64, f: f64, g: f64| (g, -(lambda * y.cosh().powi(2) + 2.0 / y.cosh().powi(2)) * f);
    let mut samples = Vec::with_capacity(STEPS + 1);
    let (mut y, mut f, mut g) = (-height, 0.0, 1.0);
    samples.push(f);
    for _ in 0..STEPS {
        let k1 = rhs(y, f, g);
        let k2 = rhs(y + h / 2.0, f + h / 2.0 * k1.0, g + h / 2.0 * k1.1);
        let k3 = rhs(y + h / 2.0, f + h / 2.0 * k2.0, g + h / 2.0 * k2.1);
        let k4 = rhs(y + h, f + h * k3.0, g + h * k3.1);
        f += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        g += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        y += h;
        samples.push(f);
    }
    let max = samples.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let residual = samples[STEPS].abs() / max;
    let at = |z: f64| {
        let s = ((z + height) / h).clamp(0.0, STEPS as f64);
        let i = (s.floor() as usize).min(STEPS - 1);
        let t = s - i as f64;
        ((1.0 - t) * samples[i] + t * samples[i + 1]) / max
    };
    (positions.iter().map(|q| at(q.z)).collect(), residual)
}

/// Figure 6.6.
pub(super) fn catenoid_tangential(p: &CatenoidModes, out: &mut PointOutput) -> Result<Image, KindError> {
    let surface = catenoid(p)?;
    let op = JacobiOperator::new(&surface, 0.0)?;
    let all = eigenpairs(&op, -1.0, 220)?;
    let fractions = op.normal_fractions(&all);
    let nv = surface.positions.len();
    let mesh = render_mesh(&surface);
    let (grid, base) = domain_grid(&surface);
    let mut panels = Vec::new();
    let mut projected = Vec::new();
    // The thesis' positions 147, 171, 204, 210 hold tangential vectors in this spectrum (its
    // ordering of the near-degenerate cluster differs), so the second row shows the first four
    // normal eigenvectors after λ₀.
    let normal: Vec<usize> = (1..fractions.len()).filter(|&i| fractions[i] >= NORMAL_THRESHOLD).take(4).collect();
    for (row, indices) in [("tangential", &[1usize, 2, 3][..]), ("normal", &normal[..])] {
        for &i in indices {
            let (Some(&lambda), Some(v)) = (all.values.get(i), all.vectors.get(i)) else {
                return Err(KindError(format!("eigenpair {i} not computed ({} pairs)", all.values.len())));
            };
            let x = normalized(&op.s, v.clone());
            let arrows = surface_arrows(&mesh, &vertex_field(&op, nv, &x));
            panels.push(surface_panel(p, &mesh, &arrows, format!("λ_{{{i}}} = {lambda:.3}")));
            if row == "normal" {
                let heights = projected_heights(&op, nv, &x);
                let a = grid_arrows(&base, &heights, GRID_ARROW * grid.diameter());
                projected.push(grid_panel(p, &grid, &a, format!("λ_{{{i}}} projected")));
            }
            out.push(
                "panels",
                Row::new()
                    .text("row", row)
                    .count("index", i)
                    .float("lambda", lambda)
                    .float("normal_fraction", fractions[i])
                    .float("arrows_normal_fraction", arrows.normal_fraction()),
            );
        }
        if row == "tangential" {
            panels.push(Panel { image: Image::new(p.size, p.size, BACKGROUND), caption: String::new() });
        }
    }
    panels.extend(projected);
    let title = "Figure 6.6: tangential (top) and normal (middle) catenoid eigenvectors, projected (bottom)";
    Ok(compose(&panels, 4, Some(title), None, BACKGROUND))
}
