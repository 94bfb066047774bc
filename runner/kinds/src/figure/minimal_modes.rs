//! Figures 6.7–6.9: the area-reducing variation fields of §6.5 on the discrete minimal surfaces
//! the `gallery` kind builds (its construction: `gallery::critical_surface_and_reference`, the
//! same sampled surface made critical by normal-gauge Newton and the same planar reference):
//!
//! - 6.7: the first eigenvector field of an Enneper portion |w| < r (r = 1.2 > 1: index 1);
//! - 6.8: the trinoid portion's three negative eigenvector fields (index 3, λ₁ = λ₂ by the 3-fold
//!   symmetry) and a lower row of overhead views, straight down the 3-fold axis x₃, of those three
//!   and of the fourth (first positive) one;
//! - 6.9: the five negative eigenvector fields of the Costa portion (index 5).
//!
//! Each panel draws the computed eigenvector φ_k of the normal pencil Q_N φ = λ S_N φ (the
//! operator of the gallery's tables and of its `modes` export) as the colour φ/max|φ| on the
//! surface (blue–white–red, with its key) and as the variation field φ_k N (crimson arrows).
//! The eigenpairs are the lowest above a shift lo below the spectrum, found by spectrum slicing
//! with two inertia counts (Sylvester's law; `geom::linalg::lowest_eigenpairs_above`), so each
//! eigenvalue's position in the whole spectrum is certified.
//!
//! `data` rows, per panel k: `lambda` (λ_k against the gallery's planar reference μ_k:
//! Λ⁻²(−Δ₀ − V) on the parameter domain, Richardson of two P1 solutions), `position` (the first
//! position of λ_k's eigenvalue cluster in the solve against the inertia count #{λ < m} at the
//! midpoint m below that cluster, one LBLᵀ), `arrows_normal_fraction` (normal share of the drawn
//! arrows against the render mesh's vertex normals, against 1: the field is φN); per figure
//! `index` (the certified #{λ < −1e-9} against the number of negative planar references) and, for
//! the trinoid, `double_split` |λ₂ − λ₁|/|λ₁| (against 0), `lambda1_over_lambda0` (against the
//! thesis' −1.31/−3.79 — the thesis prints neither its cut-off nor its scale, so only this ratio
//! compares; its scale is not the parameter scale of the project's Weierstrass data) and
//! `axis_symmetry` (max distance of a vertex rotated by 120° about x₃ from the nearest vertex,
//! over the diameter, against 0: the overhead views look down the 3-fold axis).

use glam::{DMat3, DVec3};

use geom::linalg::{lowest_eigenpairs_above, SliceOptions, SymmetricPencil};
use geom::spectra::NormalJacobiOperator;
use geom::Surface;

use super::common::{check, options, panel_size, render_mesh, BACKGROUND};
use crate::gallery::{
    critical_surface_and_reference, CostaParams, EnneperParams, Gallery, GalleryParams, GalleryStudy, Relaxation,
    TrinoidParams,
};
use crate::spectrum_export::normalized;
use crate::spectrum_options::{Operator, Solver, ZERO};
use polycmc_engine::kind::{ExperimentKind, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, draw_scene, Arrows, ColourMap, Image, Mesh, Panel, ScalarField, Scene, Values, View};

params! {
    /// Parameters of Fig. 6.7.
    pub struct EnneperModes {
        /// Panel width and height in pixels.
        size: u32 = 660,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Rings of the parameter disk (the gallery's `resolution`).
        resolution: usize = 16,
        /// Parameter-disk radius r (> 1: one negative eigenvalue).
        radius: f64 = 1.2,
        /// Rings of the finer planar reference solve (Richardson with half as many).
        reference_rings: usize = 64,
    }
}

params! {
    /// Parameters of Fig. 6.8.
    pub struct TrinoidModes {
        /// Panel width and height in pixels.
        size: u32 = 580,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Grid intervals per side of the fundamental region (the gallery's `resolution`).
        resolution: usize = 16,
        /// Radius ρ of the cut-off circles (the gallery's `cutoff`; ρ < 0.405: index 3).
        cutoff: f64 = 0.3,
        /// Grid intervals of the finer planar reference solve (Richardson with half as many).
        reference_rings: usize = 64,
    }
}

params! {
    /// Parameters of Fig. 6.9.
    pub struct CostaModes {
        /// Panel width and height in pixels.
        size: u32 = 520,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Grid intervals per patch side (the gallery's `resolution`).
        resolution: usize = 16,
        /// Radius ρ of the parameter disks around the ends (the gallery's `cutoff`; index 5 at 0.05).
        cutoff: f64 = 0.05,
        /// Grid intervals of the finer planar reference solve (Richardson with half as many).
        reference_rings: usize = 64,
    }
}

impl EnneperModes {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        Gallery::validate(&self.block())
    }

    fn block(&self) -> GalleryParams {
        let b = gallery_block(self.resolution, self.reference_rings);
        GalleryParams::Enneper(EnneperParams {
            resolution: b.resolution,
            radius: self.radius,
            modes: 2,
            operator: b.operator,
            solver: b.solver,
            sigma: b.sigma,
            observed_order: b.observed_order,
            reference_rings: b.reference_rings,
            relaxation: b.relaxation,
            export_mesh: b.export_mesh,
            export_modes: b.export_modes,
            study: b.study,
        })
    }
}

impl TrinoidModes {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        Gallery::validate(&self.block())
    }

    fn block(&self) -> GalleryParams {
        GalleryParams::Trinoid(TrinoidParams {
            cutoff: self.cutoff,
            ..gallery_block(self.resolution, self.reference_rings)
        })
    }
}

impl CostaModes {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        Gallery::validate(&self.block())
    }

    fn block(&self) -> GalleryParams {
        let b = gallery_block(self.resolution, self.reference_rings);
        GalleryParams::Costa(CostaParams {
            resolution: b.resolution,
            cutoff: self.cutoff,
            modes: 6,
            operator: b.operator,
            solver: b.solver,
            sigma: b.sigma,
            observed_order: b.observed_order,
            reference_rings: b.reference_rings,
            reference_levels: b.reference_levels,
            crossing: b.crossing,
            crossing_width: b.crossing_width,
            relaxation: b.relaxation,
            export_mesh: b.export_mesh,
            export_modes: b.export_modes,
            study: b.study,
        })
    }
}

/// The gallery's keys as these figures use them (the trinoid's block; the other blocks copy
/// them): normal operator, normal-gauge Newton, 4 reference modes.
fn gallery_block(resolution: usize, reference_rings: usize) -> TrinoidParams {
    TrinoidParams {
        resolution,
        cutoff: 0.3,
        modes: 4,
        operator: Operator::Normal,
        solver: Solver::Auto,
        sigma: -1.0,
        observed_order: false,
        reference_rings,
        reference_levels: 2,
        crossing: None,
        crossing_width: 0.01,
        thesis_comparison: false,
        relaxation: Relaxation::NormalGauge,
        export_mesh: false,
        export_modes: false,
        study: GalleryStudy::Convergence,
    }
}

/// Lower end of the spectrum slicing: below every eigenvalue of these portions (the trinoid's
/// λ₀ ≈ −18.7 at ρ = 0.3 is the lowest; the count #{λ < lo} = 0 is checked by the `position`
/// row of panel 0).
const LOWER_END: f64 = -100.0;

/// Eigenvalues closer than this (relative) form one cluster (the symmetric double eigenvalues
/// split by rounding only, ~1e-15).
const CLUSTER: f64 = 1e-8;

/// The lowest `count` normal eigenpairs of a minimal surface, certified by inertia counts.
pub(super) struct Modes {
    pub(super) surface: Surface,
    /// λ_k ascending.
    pub(super) values: Vec<f64>,
    /// φ_k per mesh vertex (0 on the boundary), S-normalized, largest entry positive.
    pub(super) phi: Vec<Vec<f64>>,
    /// φ_k N_p per mesh vertex.
    pub(super) fields: Vec<Vec<DVec3>>,
    /// The certified index #{λ < −ZERO}.
    pub(super) index: usize,
    /// Per k: (first position of λ_k's cluster, #{λ < midpoint below that cluster}).
    pub(super) positions: Vec<(usize, usize)>,
}

pub(super) fn modes(surface: Surface, h: f64, count: usize) -> Result<Modes, KindError> {
    let op = NormalJacobiOperator::new(&surface, h)?;
    let pencil = SymmetricPencil::from_triplets(op.dim(), &op.q, &op.s)?;
    let solved = lowest_eigenpairs_above(&pencil, LOWER_END, count, &SliceOptions::default())?;
    if solved.pairs.values.len() < count || !solved.certified {
        return Err(KindError(format!("the lowest {count} eigenpairs above {LOWER_END} were not certified")));
    }
    let index = pencil.count_below(-ZERO)?.0.below;
    let values: Vec<f64> = solved.pairs.values[..count].to_vec();
    let nv = surface.positions.len();
    let (mut phi, mut fields, mut positions) = (Vec::new(), Vec::new(), Vec::new());
    for (k, x) in solved.pairs.vectors.into_iter().take(count).enumerate() {
        let x = normalized(&op.s, x);
        let (mut f, mut v) = (vec![0.0; nv], vec![DVec3::ZERO; nv]);
        for ((&p, n), &c) in op.interior.vertices.iter().zip(&op.normals).zip(&x) {
            f[p] = c;
            v[p] = c * *n;
        }
        phi.push(f);
        fields.push(v);
        let first = (0..=k).find(|&j| (values[j] - values[k]).abs() <= CLUSTER * values[k].abs()).unwrap_or(k);
        let below = if first == 0 { LOWER_END } else { 0.5 * (values[first - 1] + values[first]) };
        positions.push((solved.lower.below + first, pencil.count_below(below)?.0.below));
    }
    Ok(Modes { surface, values, phi, fields, index, positions })
}

const PLANAR: &str = "gallery's planar reference Λ⁻²(−Δ₀ − V), Richardson of P1";
const INERTIA: &str = "inertia count #{λ < midpoint below the cluster} (one LBLᵀ)";
const KEY: &str = "φ / max|φ|";

/// The key of the colour φ/max|φ|.
pub(super) fn key() -> ScalarField {
    ScalarField { range: (-1.0, 1.0), ..ScalarField::new(Values::Vertex(vec![-1.0, 1.0]), ColourMap::Diverging, KEY) }
}

/// Panel k: colour φ_k/max|φ_k|, every `thin`-th arrow φ_k N (the longest 8 % of the framed
/// diameter), seen by `view` framed on `focus` (its caption is appended to the panel's).
pub(super) fn mode_panel(m: &Modes, k: usize, mesh: &Mesh, size: u32, view: &View, focus: &[DVec3]) -> (Panel, Arrows) {
    let max = m.phi[k].iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let scaled: Vec<f64> = m.phi[k].iter().map(|v| v / max).collect();
    let field = ScalarField { values: Values::Vertex(scaled), ..key() };
    let mut arrows = Arrows::at_vertices(mesh, &m.fields[k]);
    arrows.fit(0.08 * Mesh::new(focus.to_vec(), Vec::new()).diameter());
    arrows.width = 1.2;
    let drawn = arrows.clone().every(ARROW_STRIDE);
    let scene = Scene::new(mesh).scalar(&field).arrows(&drawn);
    let image = draw_scene(&scene, &view.camera(focus), &options(size));
    let caption = format!("λ_{{{k}}} = {:.3}{}", m.values[k], view.caption);
    (Panel { image, caption }, arrows)
}

/// Every third vertex carries a drawn arrow (all of them are checked).
const ARROW_STRIDE: usize = 3;

/// The `data` rows of panel k (module doc).
pub(super) fn mode_rows(out: &mut PointOutput, m: &Modes, k: usize, arrows: &Arrows, reference: &[f64]) {
    if let Some(&mu) = reference.get(k) {
        check(out, k, "lambda", m.values[k], mu, PLANAR);
    }
    let (position, count) = m.positions[k];
    check(out, k, "position", position as f64, count as f64, INERTIA);
    check(out, k, "arrows_normal_fraction", arrows.normal_fraction(), 1.0, "the drawn field is φN");
}

/// The `index` row: the certified count against the number of negative references.
fn index_row(out: &mut PointOutput, m: &Modes, reference: &[f64]) {
    let negative = reference.iter().filter(|&&r| r < 0.0).count();
    check(out, 0, "index", m.index as f64, negative as f64, "negative planar reference eigenvalues");
}

/// The gallery's surface of `p`, its lowest `count` modes and its `count` references.
fn gallery_modes(p: &GalleryParams, count: usize) -> Result<(Modes, Vec<f64>), KindError> {
    let (surface, h, reference) = critical_surface_and_reference(p)?;
    Ok((modes(surface, h, count)?, reference))
}

/// A view from azimuth 30°, elevation 20° with no caption.
fn oblique() -> View {
    View::new(30.0, 20.0, "")
}

/// Figure 6.7.
pub(super) fn enneper_mode(p: &EnneperModes, out: &mut PointOutput) -> Result<Image, KindError> {
    let (m, reference) = gallery_modes(&p.block(), 2)?;
    let mesh = render_mesh(&m.surface);
    let mut panels = Vec::new();
    for (k, view) in [(0, oblique()), (0, View::new(0.0, 90.0, ", from above")), (1, oblique())] {
        let (panel, arrows) = mode_panel(&m, k, &mesh, p.size, &view, &mesh.positions);
        if view.caption.is_empty() {
            mode_rows(out, &m, k, &arrows, &reference);
        }
        panels.push(panel);
    }
    index_row(out, &m, &reference);
    let title = format!("Figure 6.7: first eigenvector field of Enneper's portion |w| < {}; λ_1 > 0 right", p.radius);
    Ok(compose(&panels, 3, Some(&title), Some(&key()), BACKGROUND))
}

/// Thesis §6.5: the trinoid's first eigenvalues −3.79, −1.31, −1.31, 0.014 (Figure 6.8).
const THESIS_TRINOID: [f64; 4] = [-3.79, -1.31, -1.31, 0.014];

/// Figure 6.8.
pub(super) fn trinoid_modes(p: &TrinoidModes, out: &mut PointOutput) -> Result<Image, KindError> {
    let (m, reference) = gallery_modes(&p.block(), 4)?;
    let mesh = render_mesh(&m.surface);
    let mut panels = Vec::new();
    for k in 0..3 {
        let (panel, arrows) = mode_panel(&m, k, &mesh, p.size, &oblique(), &mesh.positions);
        mode_rows(out, &m, k, &arrows, &reference);
        panels.push(panel);
    }
    panels.push(Panel { image: Image::new(p.size, p.size, BACKGROUND), caption: String::new() });
    // Straight down the 3-fold axis x₃ (elevation 90°).
    let overhead = View::new(-90.0, 90.0, ", from above");
    for k in 0..4 {
        let (panel, arrows) = mode_panel(&m, k, &mesh, p.size, &overhead, &mesh.positions);
        if k == 3 {
            mode_rows(out, &m, k, &arrows, &reference);
        }
        panels.push(panel);
    }
    index_row(out, &m, &reference);
    let split = (m.values[2] - m.values[1]).abs() / m.values[1].abs();
    check(out, 1, "double_split", split, 0.0, "3-fold symmetry: λ₁ = λ₂");
    let ratio = THESIS_TRINOID[1] / THESIS_TRINOID[0].abs();
    check(out, 1, "lambda1_over_lambda0", m.values[1] / m.values[0].abs(), ratio, "thesis §6.5: −1.31 / 3.79");
    check(out, 0, "axis_symmetry", rotation_defect(&m.surface.positions), 0.0, "rotation by 120° about x₃");
    let title =
        "Figure 6.8: the trinoid's three area-reducing variation fields; below from above, with the first positive one";
    Ok(compose(&panels, 4, Some(title), Some(&key()), BACKGROUND))
}

/// max over vertices p of min_q |R p − q| / diameter, R the rotation by 120° about x₃.
fn rotation_defect(positions: &[DVec3]) -> f64 {
    let r = DMat3::from_rotation_z(std::f64::consts::TAU / 3.0);
    let lo = positions.iter().fold(DVec3::splat(f64::INFINITY), |a, &b| a.min(b));
    let hi = positions.iter().fold(DVec3::splat(f64::NEG_INFINITY), |a, &b| a.max(b));
    let nearest = |x: DVec3| positions.iter().map(|q| q.distance(x)).fold(f64::INFINITY, f64::min);
    positions.iter().map(|&q| nearest(r * q)).fold(0.0, f64::max) / (hi - lo).length()
}

/// The half of the vertices nearest the centre of the bounding box (the Costa portion's ends
/// reach far out; the figure frames its handle and necks).
fn central(positions: &[DVec3]) -> Vec<DVec3> {
    let lo = positions.iter().fold(DVec3::splat(f64::INFINITY), |a, &b| a.min(b));
    let hi = positions.iter().fold(DVec3::splat(f64::NEG_INFINITY), |a, &b| a.max(b));
    let c = 0.5 * (lo + hi);
    let mut by_distance = positions.to_vec();
    by_distance.sort_by(|a, b| a.distance(c).total_cmp(&b.distance(c)));
    by_distance.truncate(positions.len() / 2);
    by_distance
}

/// Figure 6.9.
pub(super) fn costa_modes(p: &CostaModes, out: &mut PointOutput) -> Result<Image, KindError> {
    let (m, reference) = gallery_modes(&p.block(), 6)?;
    let mesh = render_mesh(&m.surface);
    let focus = central(&mesh.positions);
    let mut panels = Vec::new();
    for k in 0..5 {
        let (panel, arrows) = mode_panel(&m, k, &mesh, p.size, &View::new(30.0, 35.0, ""), &focus);
        mode_rows(out, &m, k, &arrows, &reference);
        panels.push(panel);
    }
    let (position, count) = m.positions[5];
    check(out, 5, "position", position as f64, count as f64, INERTIA);
    if let Some(&mu) = reference.get(5) {
        check(out, 5, "lambda", m.values[5], mu, PLANAR);
    }
    index_row(out, &m, &reference);
    let split = (m.values[2] - m.values[1]).abs() / m.values[1].abs();
    check(out, 1, "double_split", split, 0.0, "D4 symmetry: λ₁ = λ₂");
    let title = "Figure 6.9: the five eigenvector fields of the negative eigenvalues of Costa's portion";
    Ok(compose(&panels, 3, Some(title), Some(&key()), BACKGROUND))
}
