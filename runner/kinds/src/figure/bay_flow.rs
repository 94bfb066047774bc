//! Figures 7.4 and 7.5: the Hodge decomposition of a horizontal coastal flow and the vortices
//! read off the potential w of its divergence-free part. The thesis decomposes a simulated flow
//! in the Bay of Gdansk (WL | Delft Hydraulics, not public); these figures decompose a substitute
//! the project builds itself on a rectangular bay [−1.2, 1.2] × [0, 1.4] (`squares` × `squares`
//! grid squares): ξ = ∇f_h + J∇g_h with f a river inflow (a source at the coast, f = −exp(−|x − s|²/σ²))
//! and g a coastal current along the open side plus three wind-driven vortices, two clockwise and
//! one counter-clockwise (g = ±exp(−|x − c|²/σ²); + turns clockwise). The decomposition with zero boundary values
//! (§7.5.1, [`geom::hodge::hodge_decomposition_zero_boundary`]) is then known exactly (module doc
//! of `hodge`): `u_defect`, `w_defect`, `harmonic_defect`, and every decomposition check of that
//! module (orthogonality, Pythagoras, div_h v = rot_h v = 0).
//!
//! `data` rows besides those: `sum_defect` (max |∇u + J∇w + v − ξ| / max |ξ|, against 0: the parts
//! sum to the field); 7.4: `cw_vortices`, `ccw_vortices` (maxima of w above +clip — J∇ of a bump
//! turns clockwise — and minima below −clip, clip = ⅓ max |w| — the thesis' clip plane — against the 2 and 1 vortices put in) and
//! `vortex_*_error` (the extremum of w nearest each vortex centre, against 0 within the mesh size).

use glam::DVec3;

use geom::hodge::{critical_points, CriticalKind};
use geom::surfaces;

use super::common::{check, options, panel_size, render_mesh, BACKGROUND};
use super::diagrams::{category_key, Diagram};
use super::hodge::{
    check_parts, compose_decomposition, extremum_error, from_potentials, gaussian, mesh_size, panels, Decomposed,
};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Image, Panel, RenderOptions, Shading, View};

params! {
    /// Parameters of Figs. 7.4 and 7.5.
    pub struct BayFlow {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Grid squares along each side of the bay.
        squares: usize = 24,
    }
}

impl BayFlow {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("squares", self.squares, 6..=96)
    }
}

const SOURCE: [f64; 2] = [-0.3, 0.0];
/// Vortex centres and amplitudes of g: J∇ of a bump (a > 0, a maximum of w) turns clockwise.
const VORTICES: [([f64; 2], f64); 3] = [([-0.6, 0.7], 1.0), ([0.45, 0.55], -1.0), ([0.7, 1.05], 0.8)];
const CW: [f32; 3] = [0.85, 0.25, 0.2];
const CCW: [f32; 3] = [0.3, 0.65, 0.35];
const LEVEL: [f32; 3] = [0.85, 0.87, 0.9];

/// The substitute bay flow, decomposed (module doc).
fn decomposed(p: &BayFlow, out: &mut PointOutput) -> Result<Decomposed, KindError> {
    let mut s = surfaces::rectangle_grid(2.4, 1.4, p.squares, p.squares, surfaces::DiagonalPattern::Alternating)?;
    s.positions.iter_mut().for_each(|q| *q -= DVec3::new(1.2, 0.0, 0.0));
    let sigma = 0.28;
    let src = gaussian(SOURCE, sigma);
    let f = move |q: DVec3| -src(q);
    let g = move |q: DVec3| {
        // A current along the open side y = 1.4 (stream function rising to the sea), and the vortices.
        let current = 0.4 * (q.y / 1.4).powi(2);
        current + VORTICES.iter().map(|&(c, a)| a * gaussian(c, sigma)(q)).sum::<f64>()
    };
    let d = from_potentials(out, s, &f, &g)?;
    check_parts(out, &d);
    let top = d.field.iter().fold(0.0f64, |a, v| a.max(v.length()));
    let sum = (0..d.field.len())
        .map(|t| (d.parts.exact[t] + d.parts.coexact[t] + d.parts.harmonic[t] - d.field[t]).length())
        .fold(0.0, f64::max);
    check(out, 0, "sum_defect", sum / top, 0.0, "ξ = ∇u + J∇w + v (Thm 176)");
    Ok(d)
}

/// Figure 7.5.
pub(super) fn bay_decomposition(p: &BayFlow, out: &mut PointOutput) -> Result<Image, KindError> {
    let d = decomposed(p, out)?;
    let panels = panels(p.size, &d, &View::new(-90.0, 90.0, ""), 16.0, &[], out);
    let title = "Fig. 7.5 (substitute flow: the Bay of Gdansk data are not public): a coastal flow decomposed";
    Ok(compose_decomposition(&panels, title))
}

/// Figure 7.4.
pub(super) fn bay_vortices(p: &BayFlow, out: &mut PointOutput) -> Result<Image, KindError> {
    let d = decomposed(p, out)?;
    let w = &d.w_vertex;
    let top = w.iter().fold(0.0f64, |a, x| a.max(x.abs())).max(f64::MIN_POSITIVE);
    let clip = top / 3.0;
    let crit = critical_points(&d.surface.mesh, w);
    let count = |kind: CriticalKind, keep: &dyn Fn(f64) -> bool| {
        crit.iter().filter(|c| c.kind == kind && keep(w[c.vertex])).count() as f64
    };
    let why = "the vortices put in the flow: w's extrema beyond the clip plane ⅓ max|w|";
    check(out, 0, "cw_vortices", count(CriticalKind::Maximum, &|x| x > clip), 2.0, why);
    check(out, 0, "ccw_vortices", count(CriticalKind::Minimum, &|x| x < -clip), 1.0, why);
    let why = "§7.5: the extrema of w locate the vortices (within the mesh size)";
    for (k, &(c, a)) in VORTICES.iter().enumerate() {
        let kind = if a > 0.0 { CriticalKind::Maximum } else { CriticalKind::Minimum };
        check(out, 1, &format!("vortex_{k}_error"), extremum_error(&d.surface, w, kind, c), 0.0, why);
    }
    let h = mesh_size(&d.surface) * std::f64::consts::SQRT_2;
    check(out, 1, "mesh_size", h, h, "diagonal of a grid square: the tolerance of the vortex errors");
    // The graph of w (height 0.5 per max|w|), faces beyond the clip planes coloured by sense.
    let lift = |v: usize| d.surface.positions[v] + DVec3::Z * 0.5 * w[v] / top;
    let mut graph = Diagram::default();
    let mut plan = Diagram::default();
    for t in d.surface.mesh.faces() {
        let mean = t.iter().map(|&v| w[v]).sum::<f64>() / 3.0;
        let colour = if mean > clip {
            CW
        } else if mean < -clip {
            CCW
        } else {
            LEVEL
        };
        graph.triangles.push((t.map(lift), colour));
        graph.outline(t.map(|v| lift(v) + DVec3::Z * 1e-3), [0.45, 0.47, 0.52], 0.5);
        plan.triangles.push((t.map(|v| d.surface.positions[v]), colour));
    }
    let mesh = render_mesh(&d.surface);
    let mut frame = mesh.positions.clone();
    frame.extend(graph.triangles.iter().flat_map(|(t, _)| *t));
    let camera = View::new(-65.0, 35.0, "").camera(&frame);
    let opts = RenderOptions { shading: Shading::Flat, ..options(p.size) };
    let panels = vec![
        Panel { image: graph.draw(&camera, &opts), caption: format!("graph of w clipped at ±{clip:.3}") },
        Panel { image: plan.top_view(p.size, &[]), caption: "vortices located from above".into() },
        category_key(
            &[(CW, "w > clip: clockwise vortex"), (CCW, "w < −clip: counter-clockwise vortex"), (LEVEL, "|w| ≤ clip")],
            p.size,
        ),
    ];
    let title = "Fig. 7.4 (substitute flow: the Bay of Gdansk data are not public): vortices from the potential w";
    Ok(compose(&panels, 3, Some(title), None, BACKGROUND))
}
