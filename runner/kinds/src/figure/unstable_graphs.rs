//! Figures 6.1 and 6.2 (thesis §6.1): discrete minimal surfaces that are unstable where the
//! smooth theory would not let them be, with their area-reducing variation — the computed
//! eigenvector φ₀ of the certified normal pencil Q_N φ = λ S_N φ (`minimal_modes::modes`: the
//! lowest pairs above a shift below the spectrum by slicing with two inertia counts) drawn as the
//! colour φ/max|φ| and the field φ₀N (crimson arrows).
//!
//! - 6.1: the discrete Enneper portion |w| < r, r = 1.2 (the gallery's construction: ring disk
//!   of base 8, normal-gauge Newton), certified index 1, and its four congruent quarter pieces
//!   arg w ∈ (jπ/2, (j + 1)π/2) (congruent by w ↦ iw, which the base-8 ring disk keeps exactly),
//!   each stable as a surface with fixed boundary (index 0). The thesis' left surface is in
//!   addition locally a graph (N₃ ≠ 0 on every face); that part is not reproduced: every discrete
//!   Enneper portion with r > 1 tried (r = 1.005 … 1.05 on 4 … 12 rings) has faces with N₃ > 0
//!   near |w| = 1, and below r = 1 the coarse portions are stable (their λ₀ lies above the
//!   smooth one), so the thesis' mesh, which it does not print, is not one of these. The
//!   `max_face_normal_z` row shows how far from a graph the drawn surface is.
//! - 6.2: two discrete minimal catenoids of Thm 107 (explicit, exactly minimal) with the same
//!   boundary — two coaxial k-gons of radius R at z = ±h — and the same simplicial structure: the
//!   thin one (waist r₁) is unstable with index 1, the fat one (waist r₂ > r₁) stable. The waists
//!   are the two roots of R(r) = r cosh(a(r)h/r) (Thm 107's last ring), found by scanning and
//!   bisection; its smooth counterpart is the pair of catenoids a cosh(z/a) through the two
//!   circles, R = a cosh(h/a).
//!
//! `data` rows. 6.1: per panel `lambda` (panel 0: λ₀ of the portion against the gallery's planar
//! reference), `position`, `arrows_normal_fraction` (`minimal_modes::mode_rows`); panel 0 `index`
//! (certified #{λ < −1e-9} against the planar reference's count), `max_face_normal_z` (max N₃
//! over the faces, oriented so that most point down, against the smooth portion's max
//! N₃ = (r² − 1)/(r² + 1) on its rim);
//! panel 2 (the quarter) `quarter_index` (certified, against 0), `quarter_congruence` (max spread
//! of the four quarters' λ₀ over |λ₀|, against 0), `quarter_interlacing` (λ₀(quarter) − λ₀(whole),
//! against |that| — a principal sub-pencil's lowest eigenvalue is not below the whole one's by
//! min–max, so value = reference exactly when ≥ 0). 6.2: per catenoid (panel 0 thin, 1 fat)
//! `lambda` (λ₀ against the smooth catenoid's through the same circles, Lemma 150 by Chebyshev
//! collocation, scaled 1/a²), `index` (against the smooth index 1, 0), `second_difference`
//! ((A(x + εφN) + A(x − εφN) − 2A(x))/ε² against λ₀: at a critical point of area the second
//! difference along the drawn S-normalized field is its eigenvalue, ε = 1e-4 · diameter),
//! `gradient_residual` (max|∇area| at interior vertices over the diameter, against 0: Thm 107's surfaces are exactly
//! minimal), `boundary_radius` (the last ring's radius against R), `area` (against the smooth
//! catenoid's πa(2h + a sinh(2h/a))), `position` and `arrows_normal_fraction`.

use std::f64::consts::PI;

use glam::DVec3;

use geom::operators::{area, area_gradient};
use geom::spectra::catenoid_eigenvalues;
use geom::surfaces::{discrete_catenoid, DiscreteCatenoidParams, ParameterDomain};
use geom::Surface;

use super::common::{check, panel_size, render_mesh, BACKGROUND};
use super::minimal_modes::{key, mode_panel, mode_rows, modes, Modes};
use crate::gallery::{critical_surface_and_reference, EnneperParams, GalleryParams, GalleryStudy, Relaxation};
use crate::spectrum_options::{Operator, Solver};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Image, View};

params! {
    /// Parameters of Fig. 6.1.
    pub struct EnneperGraph {
        /// Panel width and height in pixels.
        size: u32 = 720,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Rings of the parameter disk (the gallery's `resolution`).
        resolution: usize = 16,
        /// Parameter-disk radius r (> 1: index 1; the quarters are stable below r = √3).
        radius: f64 = 1.2,
        /// Rings of the finer planar reference solve (Richardson with half as many).
        reference_rings: usize = 64,
    }
}

impl EnneperGraph {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("resolution", self.resolution, 2..=64)?;
        if !(self.radius > 0.0 && self.radius < 3f64.sqrt()) {
            return Err(Rejection::new("radius", "must lie in (0, √3) (an embedded Enneper portion)"));
        }
        in_range("reference_rings", self.reference_rings, 4..=256)
    }

    fn block(&self) -> GalleryParams {
        GalleryParams::Enneper(EnneperParams {
            resolution: self.resolution,
            radius: self.radius,
            modes: 2,
            operator: Operator::Normal,
            solver: Solver::Auto,
            sigma: -1.0,
            observed_order: false,
            reference_rings: self.reference_rings,
            relaxation: Relaxation::NormalGauge,
            export_mesh: false,
            export_modes: false,
            study: GalleryStudy::Critical,
        })
    }
}

params! {
    /// Parameters of Fig. 6.2.
    pub struct CatenoidPair {
        /// Panel width and height in pixels.
        size: u32 = 1080,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Meridians k of both catenoids (Thm 107).
        meridians: usize = 16,
        /// Rings of both catenoids, boundary rings included.
        rings: usize = 13,
        /// Radius R of the two boundary k-gons at z = ±1 (R > 1.51: two smooth catenoids).
        boundary_radius: f64 = 2.0,
    }
}

impl CatenoidPair {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("meridians", self.meridians, 3..=64)?;
        in_range("rings", self.rings, 3..=63)?;
        if !(self.boundary_radius > 1.6 && self.boundary_radius <= 10.0) {
            return Err(Rejection::new("boundary_radius", "must lie in (1.6, 10] (two catenoids through the circles)"));
        }
        Ok(())
    }
}

/// Half height h of the boundary circles of Fig. 6.2.
const HALF_HEIGHT: f64 = 1.0;

/// A view from azimuth 30°, elevation 20°.
fn oblique(caption: &str) -> View {
    View::new(30.0, 20.0, caption)
}

/// The vertices' parameters w of the ring disk the gallery's Enneper portion is sampled on
/// (vertex order kept by the Weierstrass map and Newton).
fn parameters(p: &EnneperGraph) -> Result<Vec<(f64, f64)>, KindError> {
    let disk = ParameterDomain::disk(p.radius, p.resolution, 8)?;
    Ok(disk.points.iter().map(|w| (w.re, w.im)).collect())
}

/// Quarter j of the portion: the faces whose parameter centroid has arg ∈ (jπ/2, (j + 1)π/2),
/// compacted to a surface of their own (the rays arg w = jπ/2 are edge paths of the ring disk).
fn quarter(surface: &Surface, w: &[(f64, f64)], j: usize) -> Result<Surface, KindError> {
    let lo = j as f64 * 0.5 * PI;
    let faces: Vec<[usize; 3]> = surface
        .mesh
        .faces()
        .iter()
        .copied()
        .filter(|f| {
            let (u, v) = f.iter().fold((0.0, 0.0), |a, &i| (a.0 + w[i].0, a.1 + w[i].1));
            let arg = v.atan2(u).rem_euclid(2.0 * PI);
            arg > lo && arg < lo + 0.5 * PI
        })
        .collect();
    let mut map = vec![usize::MAX; surface.positions.len()];
    let mut positions = Vec::new();
    let faces = faces
        .iter()
        .map(|f| {
            f.map(|i| {
                if map[i] == usize::MAX {
                    map[i] = positions.len();
                    positions.push(surface.positions[i]);
                }
                map[i]
            })
        })
        .collect();
    Ok(Surface::new(positions, faces)?)
}

/// Unit face normals of `s` (its orientation).
fn face_normals_z(s: &Surface) -> Vec<f64> {
    s.mesh
        .faces()
        .iter()
        .map(|f| {
            let [a, b, c] = f.map(|i| s.positions[i]);
            (b - a).cross(c - a).normalize().z
        })
        .collect()
}

/// Figure 6.1.
pub(super) fn locally_graph(p: &EnneperGraph, out: &mut PointOutput) -> Result<Image, KindError> {
    let (surface, h, reference) = critical_surface_and_reference(&p.block())?;
    let w = parameters(p)?;
    if w.len() != surface.positions.len() {
        return Err(KindError("the Enneper portion's vertices do not match its ring disk".into()));
    }
    let quarters: Vec<Surface> = (0..4).map(|j| quarter(&surface, &w, j)).collect::<Result<_, _>>()?;
    let whole = modes(surface, h, 2)?;
    let mesh = render_mesh(&whole.surface);
    let mut panels = Vec::new();
    let nz = face_normals_z(&whole.surface);
    // Oriented so that most faces point down (N₃ < 0), as the smooth portion inside |w| < 1.
    let sign = if nz.iter().sum::<f64>() <= 0.0 { 1.0 } else { -1.0 };
    let max_z = nz.iter().map(|z| sign * z).fold(f64::NEG_INFINITY, f64::max);
    for (k, view) in [(0, oblique("")), (0, View::new(-90.0, 90.0, ", from above"))] {
        let (panel, arrows) = mode_panel(&whole, k, &mesh, p.size, &view, &mesh.positions);
        if view.caption.is_empty() {
            mode_rows(out, &whole, k, &arrows, &reference);
        }
        panels.push(panel);
    }
    let negative = reference.iter().filter(|&&r| r < 0.0).count();
    check(out, 0, "index", whole.index as f64, negative as f64, "negative planar reference eigenvalues");
    let r2 = p.radius * p.radius;
    check(out, 0, "max_face_normal_z", max_z, (r2 - 1.0) / (r2 + 1.0), "smooth portion: max N₃ = (r² − 1)/(r² + 1)");
    let pieces: Vec<Modes> = quarters.into_iter().map(|q| modes(q, h, 1)).collect::<Result<_, _>>()?;
    let lambdas: Vec<f64> = pieces.iter().map(|m| m.values[0]).collect();
    let spread =
        lambdas.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b)) - lambdas.iter().fold(f64::INFINITY, |a, &b| a.min(b));
    let piece = &pieces[0];
    let qmesh = render_mesh(&piece.surface);
    let (mut panel, arrows) = mode_panel(piece, 0, &qmesh, p.size, &oblique(""), &mesh.positions);
    panel.caption = format!("one of four congruent quarters: {}", panel.caption);
    panels.push(panel);
    check(out, 2, "arrows_normal_fraction", arrows.normal_fraction(), 1.0, "the drawn field is φN");
    let (position, count) = piece.positions[0];
    check(out, 2, "position", position as f64, count as f64, "inertia count below the cluster");
    check(out, 2, "quarter_index", piece.index as f64, 0.0, "the thesis: the four congruent pieces are stable");
    check(out, 2, "quarter_congruence", spread / lambdas[0].abs(), 0.0, "w ↦ iw maps the quarters onto each other");
    let gap = piece.values[0] - whole.values[0];
    check(out, 2, "quarter_interlacing", gap, gap.abs(), "min–max: a principal sub-pencil's λ₀ is not lower");
    let title = format!(
        "Figure 6.1: Enneper's portion |w| < {} (index {}) and one of its four congruent quarters, which are all stable",
        p.radius, whole.index
    );
    Ok(compose(&panels, 3, Some(&title), Some(&key()), BACKGROUND))
}

/// Thm 107's symmetric catenoid with `rings` rings at z ∈ [−h, h] and waist r.
fn catenoid_params(p: &CatenoidPair, waist: f64) -> Result<DiscreteCatenoidParams, KindError> {
    Ok(DiscreteCatenoidParams::symmetric(p.meridians, p.rings, HALF_HEIGHT, waist)?)
}

/// Radius of the last ring of Thm 107's catenoid of waist r (None where Lemma 105 fails).
fn last_radius(p: &CatenoidPair, waist: f64) -> Option<f64> {
    let c = catenoid_params(p, waist).ok()?;
    c.validate().ok()?;
    c.meridian().last().map(|m| m.0)
}

/// The roots of f on (lo, hi) by a scan of `n` steps and bisection of each sign change, ascending.
fn roots(f: impl Fn(f64) -> Option<f64>, lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let xs: Vec<f64> = (0..=n).map(|i| lo + (hi - lo) * i as f64 / n as f64).collect();
    let mut out = Vec::new();
    for pair in xs.windows(2) {
        let (Some(fa), Some(fb)) = (f(pair[0]), f(pair[1])) else { continue };
        if fa * fb > 0.0 {
            continue;
        }
        let (mut a, mut b, mut fa) = (pair[0], pair[1], fa);
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            let Some(fm) = f(m) else { break };
            if fa * fm <= 0.0 {
                b = m;
            } else {
                (a, fa) = (m, fm);
            }
        }
        out.push(0.5 * (a + b));
    }
    out
}

/// The smooth catenoid's λ₀ (Lemma 150, m = 0) through the circles of radius R at ±h: the waist
/// a solves R = a cosh(h/a), the portion is a·Φ(S¹ × [−h/a, h/a]), so λ₀ = μ₀(h/a)/a².
fn smooth_lambda0(a: f64) -> Result<f64, KindError> {
    let y = HALF_HEIGHT / a;
    let modes = catenoid_eigenvalues(-y, y, 0, 1)?;
    Ok(modes[0].lambda / (a * a))
}

/// Figure 6.2.
pub(super) fn annular_pair(p: &CatenoidPair, out: &mut PointOutput) -> Result<Image, KindError> {
    let r = p.boundary_radius;
    let discrete = roots(|w| last_radius(p, w).map(|x| x - r), 0.05, r, 2000);
    let smooth = roots(|a| Some(a * (HALF_HEIGHT / a).cosh() - r), 0.05, r, 2000);
    if discrete.len() != 2 || smooth.len() != 2 {
        return Err(KindError(format!(
            "expected two catenoids through the circles of radius {r} at z = ±1, found {} discrete, {} smooth",
            discrete.len(),
            smooth.len()
        )));
    }
    let mut panels = Vec::new();
    for (k, (&waist, &a)) in discrete.iter().zip(&smooth).enumerate() {
        let params = catenoid_params(p, waist)?;
        let surface = discrete_catenoid(&params)?;
        let diameter = render_mesh(&surface).diameter();
        let gradient = area_gradient(&surface.mesh, &surface.positions);
        let interior = (0..gradient.len()).filter(|&v| !surface.mesh.is_boundary_vertex(v));
        let residual = interior.map(|v| gradient[v].length()).fold(0.0, f64::max) / diameter;
        let m = modes(surface, 0.0, 2)?;
        let mu = smooth_lambda0(a)?;
        let mesh = render_mesh(&m.surface);
        let label = if k == 0 { "thin, unstable" } else { "fat, stable" };
        let (mut panel, arrows) = mode_panel(&m, 0, &mesh, p.size, &oblique(""), &mesh.positions);
        panel.caption = format!("{label}: waist {waist:.4}, {}", panel.caption);
        panels.push(panel);
        check(out, k, "lambda", m.values[0], mu, "smooth catenoid through the circles (Lemma 150), μ₀(h/a)/a²");
        let (position, count) = m.positions[0];
        check(out, k, "position", position as f64, count as f64, "inertia count below the cluster");
        check(out, k, "arrows_normal_fraction", arrows.normal_fraction(), 1.0, "the drawn field is φN");
        check(out, k, "index", m.index as f64, if k == 0 { 1.0 } else { 0.0 }, "smooth catenoid through the circles");
        let eps = 1e-4 * diameter;
        let moved = |s: f64| -> Vec<DVec3> {
            m.surface.positions.iter().zip(&m.fields[0]).map(|(x, v)| *x + s * eps * *v).collect()
        };
        let a0 = area(&m.surface.mesh, &m.surface.positions);
        let second =
            (area(&m.surface.mesh, &moved(1.0)) + area(&m.surface.mesh, &moved(-1.0)) - 2.0 * a0) / (eps * eps);
        check(out, k, "second_difference", second, m.values[0], "the eigenvalue: φ₀ is S-normalized, ∇area = 0");
        check(out, k, "gradient_residual", residual, 0.0, "Thm 107: exactly minimal");
        let last = m.surface.positions.iter().map(|q| q.truncate().length()).fold(0.0, f64::max);
        check(out, k, "boundary_radius", last, r, "both catenoids span the same two circles");
        let smooth_area = PI * a * (2.0 * HALF_HEIGHT + a * (2.0 * HALF_HEIGHT / a).sinh());
        check(out, k, "area", a0, smooth_area, "smooth catenoid πa(2h + a sinh(2h/a))");
    }
    let title = format!(
        "Figure 6.2: two discrete minimal annuli with the same boundary (k = {} gons of radius {} at z = ±1) and \
         structure; the thin one's area-reducing variation",
        p.meridians, r
    );
    Ok(compose(&panels, 2, Some(&title), Some(&key()), BACKGROUND))
}
