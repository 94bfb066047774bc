//! Figure 5.2 (thesis §5.1): discrete analogs of cylinders and Delaunay surfaces, four discrete
//! CMC surfaces in the sense of Def. 113 (∇_p area = H ∇_p vol at every interior vertex p):
//!
//! - (a) the cylinder p_{j,ℓ} = (a cos(2πj/k), a sin(2πj/k), eℓ) cut along (j,ℓ)–(j+1,ℓ+1),
//!   H = a⁻¹(cos(π/k))⁻¹ whatever e (`geom::surfaces::cylinder`);
//! - (b) the cylinder with radii a, b alternating with the parity of j + ℓ, b solved so that
//!   both vertex types have one H (`AlternatingCylinder`);
//! - (c) rings of radii a, b alternating with ℓ, isosceles trapezoids with a face vertex placed
//!   "as symmetric as possible" (`TrapezoidDelaunay`: four symmetric equations solved by Newton);
//! - (d) a discrete unduloid: the smooth unduloid of bulge B and neck n (closed form) sampled and
//!   moved with fixed boundary until ∇area = H∇vol with the smooth H = 2/(n + B) at every vertex
//!   (the gallery's `unduloid` with `relaxation = "full"`, Levenberg–Marquardt).
//!
//! Drawn shaded with their edges (the facets are the point), seen from the side.
//!
//! `data` rows, per panel: `residual` (max_p |∇_p area − H ∇_p vol| over the diameter, H the
//! least-squares fit over every interior vertex (`geom::minimal::CmcFit`), against 0: Def. 113);
//! (a) `mean_curvature` (the fit against the thesis' a⁻¹(cos(π/k))⁻¹) and `h_independent_of_e`
//! (the fit at spacing 2e minus the fit at e, against 0); (b), (c) `mean_curvature` (the fit over
//! every vertex against the solver's H from its two or four symmetric equations); (b)
//! `smooth_cylinder` (H against the smooth 1/a, O(1/k²)); (c) `smooth_unduloid` (H against the
//! smooth unduloid's 2/(a + b) with the same radii: two rings per period do not refine the
//! meridian, so this only says the surface is unduloid-like); (d) `mean_curvature` (the fit
//! against 2/(n + B)) and `area` (against the smooth portion's 2π∫ r(t)² dt, Simpson's rule).

use std::f64::consts::{PI, TAU};

use geom::minimal::CmcFit;
use geom::operators::area;
use geom::surfaces::{cylinder, AlternatingCylinder, TrapezoidDelaunay, Unduloid};
use geom::Surface;

use super::common::{check, options, panel_size, render_mesh, BACKGROUND};
use crate::gallery::{critical_surface_and_reference, GalleryParams, GalleryStudy, Relaxation, UnduloidParams};
use crate::spectrum_options::{Operator, Solver};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, draw_scene, Image, Panel, Scene, View, Wireframe};

params! {
    /// Parameters of Fig. 5.2.
    pub struct DelaunaySurfaces {
        /// Panel width and height in pixels.
        size: u32 = 820,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Sectors k of the three explicit surfaces (even: the alternating cylinder's parity closes).
        sectors: usize = 12,
        /// Rows of quads of (a), (b); (c) has half as many rows of trapezoids (rounded up).
        rings: usize = 6,
        /// Radius b of the odd rings of (c), a = 1 (≠ 1).
        trapezoid_radius: f64 = 0.7,
        /// Sectors of the discrete unduloid (d), bulge 1, neck 0.5.
        unduloid_sectors: usize = 16,
        /// Conformal periods of the unduloid portion (d), bulge in the middle (not an integer:
        /// the gallery rejects portions ending at necks or bulges).
        unduloid_periods: f64 = 1.6,
    }
}

impl DelaunaySurfaces {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("sectors", self.sectors, 4..=64)?;
        if !self.sectors.is_multiple_of(2) {
            return Err(Rejection::new("sectors", "must be even (the alternating cylinder's parity closes)"));
        }
        in_range("rings", self.rings, 1..=64)?;
        if !(self.trapezoid_radius > 0.2 && self.trapezoid_radius < 0.95) {
            return Err(Rejection::new("trapezoid_radius", "must lie in (0.2, 0.95) (Newton converges there)"));
        }
        in_range("unduloid_sectors", self.unduloid_sectors, 6..=48)?;
        if !(self.unduloid_periods > 0.1 && self.unduloid_periods <= 3.0) {
            return Err(Rejection::new("unduloid_periods", "must lie in (0.1, 3]"));
        }
        Ok(())
    }
}

/// The thesis' a = 1 for (a)–(c).
const RADIUS: f64 = 1.0;
/// The unduloid of (d): bulge B and neck n (the gallery's CI unduloid).
const BULGE: f64 = 1.0;
const NECK: f64 = 0.5;

const DEF113: &str = "Def. 113: ∇area = H∇vol at every interior vertex";

/// max_p |∇_p area − H ∇_p vol| over the diameter at the least-squares H, and that H.
fn fit(s: &Surface) -> Result<(f64, f64), KindError> {
    let f = CmcFit::of(s)?;
    Ok((f.max_residual / f.scale, f.mean_curvature))
}

/// The side view of `s`, shaded, with its edges.
fn side_panel(s: &Surface, size: u32, caption: String) -> Panel {
    let mesh = render_mesh(s);
    let scene = Scene::new(&mesh).wireframe(EDGES);
    let camera = View::new(20.0, 12.0, "").camera(&mesh.positions);
    Panel { image: draw_scene(&scene, &camera, &options(size)), caption }
}

/// Edges drawn dark over the shaded facets.
const EDGES: Wireframe = Wireframe { colour: [0.2, 0.22, 0.28], width: 0.8 };

/// The smooth unduloid portion's area 2π∫_{−τ}^{τ} r(t)² dt (conformal metric r²(dt² + dθ²)),
/// Simpson's rule on 4000 intervals (error ~1e-13 for this analytic r).
fn smooth_area(u: &Unduloid, tau: f64) -> f64 {
    let n = 4000;
    let h = 2.0 * tau / n as f64;
    let f = |i: usize| u.radius(-tau + i as f64 * h).powi(2);
    let inner: f64 = (1..n).map(|i| if i % 2 == 1 { 4.0 * f(i) } else { 2.0 * f(i) }).sum();
    TAU * h / 3.0 * (f(0) + inner + f(n))
}

/// Figure 5.2.
pub(super) fn cylinders_and_delaunay(p: &DelaunaySurfaces, out: &mut PointOutput) -> Result<Image, KindError> {
    let k = p.sectors;
    let e = TAU * RADIUS / k as f64;
    let mut panels = Vec::new();

    // (a) H = 1/(a cos(π/k)) whatever e.
    let a = cylinder(RADIUS, e * p.rings as f64, k, p.rings)?;
    let (res, h) = fit(&a)?;
    let (_, h2) = fit(&cylinder(RADIUS, 2.0 * e * p.rings as f64, k, p.rings)?)?;
    let thesis = 1.0 / (RADIUS * (PI / k as f64).cos());
    check(out, 0, "residual", res, 0.0, DEF113);
    check(out, 0, "mean_curvature", h, thesis, "thesis §5.1: H = a⁻¹(cos(π/k))⁻¹");
    check(out, 0, "h_independent_of_e", h2 - h, 0.0, "thesis §5.1: H does not depend on e");
    panels.push(side_panel(&a, p.size, format!("cylinder, H = {h:.4}")));

    // (b) alternating radii.
    let c = AlternatingCylinder::solve(RADIUS, e, k)?;
    let b = c.surface(p.rings)?;
    let (res, h) = fit(&b)?;
    check(out, 1, "residual", res, 0.0, DEF113);
    check(out, 1, "mean_curvature", h, c.mean_curvature, "the solver's H from the two vertex types");
    check(out, 1, "smooth_cylinder", h, 1.0 / RADIUS, "smooth cylinder of radius a: H = 1/a, O(1/k²)");
    panels.push(side_panel(&b, p.size, format!("radii a, b = {:.4}, H = {h:.4}", c.b)));

    // (c) trapezoids with a face vertex.
    let t = TrapezoidDelaunay::solve(RADIUS, p.trapezoid_radius, k)?;
    let s = t.surface(p.rings.div_ceil(2))?;
    let (res, h) = fit(&s)?;
    check(out, 2, "residual", res, 0.0, DEF113);
    check(out, 2, "mean_curvature", h, t.mean_curvature, "the solver's H from the four symmetric equations");
    let smooth = 2.0 / (RADIUS + p.trapezoid_radius);
    check(out, 2, "smooth_unduloid", h, smooth, "smooth unduloid with radii a, b: H = 2/(a + b)");
    panels.push(side_panel(&s, p.size, format!("trapezoids, H = {h:.4}")));

    // (d) the discrete unduloid.
    let block = GalleryParams::Unduloid(UnduloidParams {
        resolution: p.unduloid_sectors,
        radius: BULGE,
        neck: NECK,
        periods: p.unduloid_periods,
        modes: 1,
        operator: Operator::Normal,
        solver: Solver::Auto,
        sigma: -1.0,
        observed_order: false,
        relaxation: Relaxation::Full,
        export_mesh: false,
        export_modes: false,
        study: GalleryStudy::Convergence,
    });
    let (d, _, _) = critical_surface_and_reference(&block)?;
    let (res, h) = fit(&d)?;
    let u = Unduloid::new(NECK, BULGE)?;
    check(out, 3, "residual", res, 0.0, DEF113);
    check(out, 3, "mean_curvature", h, u.mean_curvature(), "smooth unduloid: H = 2/(n + B)");
    let tau = 0.5 * p.unduloid_periods * u.period();
    check(out, 3, "area", area(&d.mesh, &d.positions), smooth_area(&u, tau), "smooth portion: 2π∫ r(t)² dt");
    panels.push(side_panel(&d, p.size, format!("unduloid, H = {h:.4}")));

    let title = "Figure 5.2: discrete analogs of cylinders and Delaunay surfaces (∇area = H ∇vol at every vertex)";
    Ok(compose(&panels, 4, Some(title), None, BACKGROUND))
}
