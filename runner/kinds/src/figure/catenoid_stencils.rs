//! Figures 4.1, 4.4 and 4.5: discrete minimal catenoids and helicoids (thesis §4.3–4.8) with their
//! essential stencils, with a row of the `data` table for every number a picture shows:
//!
//! - 4.1: two complete discrete minimal catenoids (Thm 107) with the same ring spacing δ and
//!   waist r = 1 but different dihedral symmetry k, grown ring by ring from the waist by the
//!   recursion (4.17) of Lemma 105 (start (1, 0), (1 + δ̂², δ), Remark 108) and reflected in the
//!   waist plane. Their growth x(z) = cosh(a z) differs with k: a = (1/δ) arccosh(1 + δ̂²),
//!   δ̂² = δ²/(1 + cos 2π/k) (Thm 107 item 2), a → √2/√(1 + cos θ) as δ → 0 (Cor. 110). Checked:
//!   the growth exponent arccosh(x_N)/z_N of the recursion's top ring against Thm 107's closed
//!   form a, and minimality, max |∇_p area| over interior vertices relative to Σ_{T∋p} ½|opposite
//!   edge| (Lemma 105), against 0.
//! - 4.4: the discrete catenoid (12 meridians, 9 rings) with the essential stencil star(p) of
//!   Lemma 105 highlighted beside a discrete helicoid (Thm 112). Checked: ∇_p area(star p) = 0, the
//!   stencil's coplanarity, Lemma 105's next vertex (x, y) against Thm 107's cosh meridian, and the
//!   helicoid's minimality and distance from the smooth helicoid.
//! - 4.5: the helicoid's essential stencils star(p) (Lemma 111) and star(p') (a planar
//!   quadrilateral whose centre moves freely, Remark 146), and the helicoid with x₀ = 0. Checked:
//!   the stencils' area gradients, Lemma 111's outer radius against Thm 112's spacing, the planarity
//!   of star(p'), and the z-axis in the edge set at x₀ = 0.

use glam::{DMat3, DVec3};

use geom::operators::{max_relative_area_gradient, relative_area_gradient};
use geom::surfaces::{
    discrete_catenoid, discrete_catenoid_from_rings, discrete_helicoid, lemma111_outer_radius, DiscreteCatenoidParams,
    DiscreteHelicoid, DiscreteHelicoidParams,
};
use geom::Surface;

use super::common::{check, facing, mark_points, options, panel_size, render_mesh, PanelSize, BACKGROUND, SURFACE};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{
    compose, draw_scene, reflection, Camera, ColourMap, Image, Panel, Polyline, ScalarField, Scene, Values, View,
    Wireframe,
};

params! {
    /// Parameters of Fig. 4.1.
    pub struct CatenoidGrowth {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Meridians k of the coarser catenoid (the other has 16).
        growth_k: usize = 4,
        /// Ring spacing δ of the catenoids.
        growth_delta: f64 = 0.25,
        /// Rings above the waist.
        growth_rings: usize = 6,
    }
}

impl CatenoidGrowth {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("growth_k", self.growth_k, 3..=64)?;
        in_range("growth_rings", self.growth_rings, 2..=40)?;
        if !(self.growth_delta > 0.0 && self.growth_delta <= 1.0) {
            return Err(Rejection::new("growth_delta", "must lie in (0, 1]"));
        }
        Ok(())
    }
}

/// Meridians of the second catenoid of 4.1 (the first has `growth_k`).
const FINE_MERIDIANS: usize = 16;

/// The symmetric complete catenoid portion with k meridians, δ and `rings` rings above the waist,
/// grown by (4.17) from (1, 0), (1 + δ̂², δ) (Remark 108): the upper half as a surface.
fn grown_half(k: usize, delta: f64, rings: usize) -> Result<Surface, KindError> {
    let hat2 = delta * delta / (1.0 + (std::f64::consts::TAU / k as f64).cos());
    Ok(discrete_catenoid_from_rings(k, (1.0, 0.0), (1.0 + hat2, delta), rings + 1)?)
}

/// Figure 4.1.
pub(super) fn catenoid_growth(p: &CatenoidGrowth, out: &mut PointOutput) -> Result<Image, KindError> {
    let mirror = [DMat3::IDENTITY, reflection(DVec3::Z)];
    let mut meshes = Vec::new();
    let mut captions = Vec::new();
    for (panel, k) in [p.growth_k, FINE_MERIDIANS].into_iter().enumerate() {
        let half = grown_half(k, p.growth_delta, p.growth_rings)?;
        let theta = std::f64::consts::TAU / k as f64;
        let a = (1.0 + p.growth_delta * p.growth_delta / (1.0 + theta.cos())).acosh() / p.growth_delta;
        // Meridian vertex (x_j, 0, z_j) has index j·k (geom::surfaces::discrete_catenoid_from_rings).
        let top = half.positions[p.growth_rings * k];
        check(out, panel, "growth_exponent", top.x.acosh() / top.z, a, "Thm 107 item 2: a = arccosh(1 + δ̂²)/δ (r = 1)");
        check(
            out,
            panel,
            "limit_exponent",
            a,
            2f64.sqrt() / (1.0 + theta.cos()).sqrt(),
            "Cor. 110: δ → 0 limit (not equal at δ > 0)",
        );
        check(
            out,
            panel,
            "max_relative_area_gradient",
            max_relative_area_gradient(&half.mesh, &half.positions),
            0.0,
            "Lemma 105 / Thm 107: minimal",
        );
        meshes.push(render_mesh(&half).replicate(&mirror));
        captions.push(format!("k = {k}: a = {a:.3}"));
    }
    // One camera for both, so the sizes compare.
    let all: Vec<DVec3> = meshes.iter().flat_map(|m| m.positions.iter().copied()).collect();
    let camera = View::new(20.0, 8.0, "").camera(&all);
    let panels: Vec<Panel> = meshes
        .iter()
        .zip(captions)
        .map(|(m, caption)| {
            let scene = Scene { colour: SURFACE, ..Scene::new(m) }.wireframe(Wireframe::default());
            Panel { image: draw_scene(&scene, &camera, &options(p.size)), caption }
        })
        .collect();
    let title = format!("Fig. 4.1: catenoid growth, δ = {}", p.growth_delta);
    Ok(compose(&panels, 2, Some(&title), None, BACKGROUND))
}

// ── Figures 4.4 and 4.5 ──

/// Meridians k, rings and half-height of Figure 4.4's catenoid (Thm 107, waist r = 1).
const STENCIL_CATENOID: (usize, usize, f64) = (12, 9, 1.2);

/// Meridian and ring of the catenoid vertex p whose essential stencil 4.4 highlights (ring 5 is
/// above the waist ring 4, so the stencil is not symmetric in z).
const CATENOID_CENTRE: (usize, usize) = (1, 5);

/// The helicoids of 4.4 and 4.5: θ = π/8, δ = r = 0.3, lines i = 0..=12, j ∈ [−5, 5] (Thm 112;
/// |δ| > −ln cos θ = 0.079, so its quadrilaterals are convex).
fn stencil_helicoid(x0: f64) -> DiscreteHelicoidParams {
    DiscreteHelicoidParams { theta: std::f64::consts::PI / 8.0, delta: 0.3, r: 0.3, x0, levels: 12, columns: 5 }
}

/// Offset x₀ of 4.4's helicoid and of 4.5's stencils (4.5's right panel uses x₀ = 0).
const HELICOID_X0: f64 = 0.15;

/// Indices (i, j) of 4.5's Lemma 111 vertex p (i + j odd) and planar-quadrilateral centre p'.
const STAR_P: (i64, i64) = (5, 2);
const STAR_P_PRIME: (i64, i64) = (5, 3);

/// Where 4.5 moves p' inside its quadrilateral: 0.6 p' + 0.25 corner₁ + 0.15 corner₂ (convex).
fn moved_centre(x: &[DVec3]) -> DVec3 {
    0.6 * x[0] + 0.25 * x[1] + 0.15 * x[2]
}

const STENCIL: [f32; 3] = [0.8, 0.1, 0.1];
const MERIDIAN_PLANE: [f32; 3] = [0.15, 0.3, 0.8];
const RING_PLANE: [f32; 3] = [0.1, 0.55, 0.2];
const QUAD_EDGE: [f32; 3] = [0.15, 0.15, 0.2];

/// Figure 4.4.
pub(super) fn catenoid_and_helicoid(p: &PanelSize, out: &mut PointOutput) -> Result<Image, KindError> {
    let (k, rings, height) = STENCIL_CATENOID;
    let cat = discrete_catenoid(&DiscreteCatenoidParams::symmetric(k, rings, height, 1.0)?)?;
    let (i0, j0) = CATENOID_CENTRE;
    // Vertex (meridian i, ring j) has index j·k + i; Lemma 105's q₁, q₃ are the ring neighbours,
    // q₂, q₄ the meridian neighbours below and above.
    let at = |i: usize, j: usize| cat.positions[j * k + i % k];
    let star = [at(i0, j0), at(i0 + k - 1, j0), at(i0, j0 - 1), at(i0 + 1, j0), at(i0, j0 + 1)];
    let stencil = Surface::new(star.to_vec(), (0..4).map(|m| [0, 1 + m, 1 + (m + 1) % 4]).collect())?;
    let grad = relative_area_gradient(&stencil.mesh, &stencil.positions)[0];
    check(out, 0, "stencil_relative_area_gradient", grad, 0.0, "Lemma 105: ∇_p area(star p) = 0");
    let phi = i0 as f64 * std::f64::consts::TAU / k as f64;
    let meridian_normal = DVec3::new(-phi.sin(), phi.cos(), 0.0);
    let (d, e) = (star[0].truncate().length(), star[0].z);
    let coplanar = [
        (star[1].z - e).abs(),
        (star[3].z - e).abs(),
        star[2].dot(meridian_normal).abs(),
        star[4].dot(meridian_normal).abs(),
    ]
    .into_iter()
    .fold(0.0, f64::max)
        / d;
    check(
        out,
        0,
        "stencil_coplanarity",
        coplanar,
        0.0,
        "Lemma 105: p, q1, q3 horizontal; p, q2, q4 in the meridian plane",
    );
    let (a, b) = (star[2].truncate().length(), star[2].z);
    let c = (std::f64::consts::TAU / k as f64).cos();
    let x =
        (2.0 * (1.0 + c) * d.powi(3) + (a + 2.0 * d) * (e - b).powi(2)) / (2.0 * a * d * (1.0 + c) - (e - b).powi(2));
    check(
        out,
        0,
        "lemma105_x",
        x,
        star[4].truncate().length(),
        "Lemma 105's x(a, b, d, e, θ) vs Thm 107's cosh meridian",
    );
    check(out, 0, "lemma105_y", 2.0 * e - b, star[4].z, "Lemma 105's y = 2e − b vs Thm 107's ring spacing");
    // The four trapezoids around p, cut as the mesh cuts them (two faces each).
    let trapezoids = [(i0 + k - 1, j0 - 1), (i0, j0 - 1), (i0 + k - 1, j0), (i0, j0)];
    let mut highlight = vec![0.0; cat.mesh.face_count()];
    for (i, j) in trapezoids {
        let q = 2 * (j * k + i % k);
        highlight[q] = 0.55;
        highlight[q + 1] = 0.55;
    }
    let mesh = render_mesh(&cat);
    let field = ScalarField::new(Values::Face(highlight), ColourMap::Diverging, "").with_range(-1.0, 1.0);
    let curves = catenoid_stencil_curves(&star, phi, &cat.positions);
    let scene = Scene::new(&mesh).scalar(&field).wireframe(Wireframe::default()).curves(&curves);
    let camera = Camera::orbit(&mesh.positions, phi.to_degrees(), 15.0, 3.9, 30.0);
    let left =
        Panel { image: draw_scene(&scene, &camera, &options(p.size)), caption: "catenoid: star(p), Lemma 105".into() };

    let params = stencil_helicoid(HELICOID_X0);
    let helicoid = discrete_helicoid(&params)?;
    helicoid_checks(out, 1, &params, &helicoid);
    let right = Panel { image: draw_helicoid(p, &helicoid, &[]), caption: "helicoid, Thm 112".into() };
    let quad = |v: f64| ColourMap::Diverging.at(0.5 * (v + 1.0));
    let key = ScalarField::categories(
        "",
        &[
            ("star(p)", STENCIL),
            ("meridian plane", MERIDIAN_PLANE),
            ("ring plane", RING_PLANE),
            ("quads, even i", quad(0.3)),
            ("quads, odd i", quad(-0.3)),
        ],
    );
    Ok(compose(&[left, right], 2, Some("Fig. 4.4: essential stencils"), Some(&key), BACKGROUND))
}

/// Figure 4.4's overlay: the stencil's edges, the vertical meridian plane through p (from the
/// axis to past the widest ring) and the horizontal plane of p's ring (a circle around it).
fn catenoid_stencil_curves(star: &[DVec3; 5], phi: f64, all: &[DVec3]) -> Vec<Polyline> {
    let wide = 1.15 * all.iter().map(|x| x.truncate().length()).fold(0.0, f64::max);
    let (lo, hi) = all.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| (l.min(x.z), h.max(x.z)));
    let dir = DVec3::new(phi.cos(), phi.sin(), 0.0);
    let meridian = vec![lo * DVec3::Z, lo * DVec3::Z + wide * dir, hi * DVec3::Z + wide * dir, hi * DVec3::Z];
    let ring = (0..64)
        .map(|m| {
            let t = std::f64::consts::TAU * m as f64 / 64.0;
            DVec3::new(wide * t.cos(), wide * t.sin(), star[0].z)
        })
        .collect();
    let mut curves = vec![
        Polyline { closed: true, ..Polyline::new(meridian, MERIDIAN_PLANE) },
        Polyline { closed: true, ..Polyline::new(ring, RING_PLANE) },
        Polyline { closed: true, width: 2.5, ..Polyline::new(star[1..].to_vec(), STENCIL) },
    ];
    curves.extend(star[1..].iter().map(|q| Polyline { width: 2.5, ..Polyline::new(vec![star[0], *q], STENCIL) }));
    curves
}

/// Thm 112's data of a drawn helicoid: minimality and the smooth helicoid through the vertices.
fn helicoid_checks(out: &mut PointOutput, panel: usize, params: &DiscreteHelicoidParams, h: &DiscreteHelicoid) {
    let s = &h.surface;
    let g = max_relative_area_gradient(&s.mesh, &s.positions);
    check(out, panel, "max_relative_area_gradient", g, 0.0, "Thm 112: ∇_p area = 0 at every interior vertex");
    let c = params.pitch();
    let off = s
        .positions
        .iter()
        .map(|x| {
            let (sin, cos) = (x.z / c).sin_cos();
            let grad = DVec3::new(sin, -cos, (x.x * cos + x.y * sin) / c).length();
            (x.x * sin - x.y * cos).abs() / grad / (1.0 + x.truncate().length())
        })
        .fold(0.0, f64::max);
    check(out, panel, "smooth_helicoid_distance", off, 0.0, "Thm 112: p_ij on (s cos t, s sin t, (r/θ) t)");
}

/// A helicoid with its planar quadrilaterals in two alternating colours (by the line i of their
/// centre), their edges dark over a light wireframe of the four triangles each, and `extra` curves.
fn draw_helicoid(p: &PanelSize, h: &DiscreteHelicoid, extra: &[Polyline]) -> Image {
    let s = &h.surface;
    let corner = |v: usize| !DiscreteHelicoidParams::is_quad_centre(h.grid[v][0], h.grid[v][1]);
    let centre_line = |f: &[usize; 3]| match f.iter().find(|&&v| !corner(v)) {
        Some(&v) => h.grid[v][0],
        // A cut quadrilateral: its two opposite corners share i or j; the centre is their middle.
        None => {
            let pairs = [(f[0], f[1]), (f[1], f[2]), (f[2], f[0])];
            let (a, b) = pairs
                .into_iter()
                .find(|&(a, b)| h.grid[a][0] == h.grid[b][0] || h.grid[a][1] == h.grid[b][1])
                .unwrap_or((f[0], f[2]));
            (h.grid[a][0] + h.grid[b][0]) / 2
        }
    };
    let colours = s.mesh.faces().iter().map(|f| if centre_line(f) % 2 == 0 { 0.3 } else { -0.3 }).collect();
    let field = ScalarField::new(Values::Face(colours), ColourMap::Diverging, "").with_range(-1.0, 1.0);
    let mut curves: Vec<Polyline> = (0..s.mesh.edge_count())
        .map(|e| s.mesh.edge_vertices(e))
        .filter(|&[a, b]| corner(a) && corner(b))
        .map(|[a, b]| Polyline { width: 1.5, ..Polyline::new(vec![s.positions[a], s.positions[b]], QUAD_EDGE) })
        .collect();
    curves.extend_from_slice(extra);
    let mesh = render_mesh(s);
    let light = Wireframe { colour: [0.6, 0.6, 0.65], width: 0.7 };
    let scene = Scene::new(&mesh).scalar(&field).wireframe(light).curves(&curves);
    draw_scene(&scene, &Camera::orbit(&mesh.positions, -60.0, 20.0, 3.9, 30.0), &options(p.size))
}

/// Figure 4.5.
pub(super) fn helicoid_stencils(p: &PanelSize, out: &mut PointOutput) -> Result<Image, KindError> {
    let params = stencil_helicoid(HELICOID_X0);
    let (i, j) = STAR_P;
    let star = params.essential_star(i, j)?;
    let g = relative_area_gradient(&star.mesh, &star.positions)[0];
    check(out, 0, "star_p_relative_area_gradient", g, 0.0, "Lemma 111: ∇_p area(star p) = 0");
    let (b, u) = (params.radius(j - 1) / params.r, params.radius(j) / params.r);
    let t = lemma111_outer_radius(b, u, params.theta) * params.r;
    check(out, 0, "lemma111_outer_radius", t, params.radius(j + 1), "Lemma 111's t(b, u, θ) vs Thm 112's s_(j+1)");
    let mut panels = vec![Panel { image: draw_star(p, &star, None), caption: "star(p), Lemma 111".into() }];

    let (i, j) = STAR_P_PRIME;
    let quad = params.essential_star(i, j)?;
    let x = &quad.positions;
    let g = relative_area_gradient(&quad.mesh, x)[0];
    check(out, 1, "star_p_prime_relative_area_gradient", g, 0.0, "planar star: Σ J(edges) = 0 (eq. 4.3)");
    let n = (x[2] - x[1]).cross(x[3] - x[1]).normalize();
    let size = (x[3] - x[1]).length().max((x[4] - x[2]).length());
    let off = [x[0], x[4]].iter().map(|q| (*q - x[1]).dot(n).abs()).fold(0.0, f64::max) / size;
    check(out, 1, "star_p_prime_planarity", off, 0.0, "§4.8: star(p') is a planar quadrilateral");
    let mut moved = x.clone();
    moved[0] = moved_centre(x);
    let g = relative_area_gradient(&quad.mesh, &moved)[0];
    check(out, 1, "moved_p_prime_relative_area_gradient", g, 0.0, "Remark 146: p' moves freely inside star(p')");
    let whole = discrete_helicoid(&params)?;
    let s = &whole.surface;
    let mut all = s.positions.clone();
    for (v, &[a, c]) in whole.grid.iter().enumerate() {
        if DiscreteHelicoidParams::is_quad_centre(a, c) && !s.mesh.is_boundary_vertex(v) {
            all[v] = moved_centre(&params.essential_star(a, c)?.positions);
        }
    }
    let g = max_relative_area_gradient(&s.mesh, &all);
    check(out, 1, "moved_centres_max_relative_area_gradient", g, 0.0, "Remark 146 / Thm 112: every p' moved");
    panels.push(Panel { image: draw_star(p, &quad, Some(moved[0])), caption: "star(p'), p' moved to q".into() });

    let params = stencil_helicoid(0.0);
    let h = discrete_helicoid(&params)?;
    helicoid_checks(out, 2, &params, &h);
    let on_axis: Vec<usize> = (0..h.grid.len()).filter(|&v| h.grid[v][1] == 0).collect();
    let axis_edges = (0..h.surface.mesh.edge_count())
        .map(|e| h.surface.mesh.edge_vertices(e))
        .filter(|[a, b]| on_axis.contains(a) && on_axis.contains(b))
        .count();
    let inner = params.levels as f64 - 2.0;
    check(
        out,
        2,
        "z_axis_edges",
        axis_edges as f64,
        inner,
        "Thm 112: x0 = 0 puts the z-axis in the edge set (lines 1..levels−1)",
    );
    let axis = Polyline {
        width: 2.5,
        ..Polyline::new(vec![DVec3::ZERO, params.levels as f64 * params.r * DVec3::Z], STENCIL)
    };
    panels.push(Panel { image: draw_helicoid(p, &h, &[axis]), caption: "helicoid, x_0 = 0".into() });
    Ok(compose(&panels, 3, Some("Fig. 4.5: essential stencil of the discrete helicoid"), None, BACKGROUND))
}

/// A five-vertex star with its edges: star(p') seen along its normal with the star of the moved
/// centre `moved` over it (Remark 146), star(p) (no `moved`) obliquely.
fn draw_star(p: &PanelSize, star: &Surface, moved: Option<DVec3>) -> Image {
    let mesh = render_mesh(star);
    let x = &star.positions;
    let mut curves = Vec::new();
    if let Some(m) = moved {
        curves.extend(x[1..].iter().map(|q| Polyline::new(vec![m, *q], STENCIL)));
    }
    let scene =
        Scene { colour: SURFACE, ..Scene::new(&mesh) }.wireframe(Wireframe { width: 2.0, ..Wireframe::default() });
    let mut camera = facing(&mesh);
    // Star(p) is folded: look at it from 60° around the axis to see the fold; star(p') face on.
    if moved.is_none() {
        camera.eye = camera.target + DMat3::from_rotation_z(60f64.to_radians()) * (camera.eye - camera.target);
    }
    let opts = options(p.size);
    let mut img = draw_scene(&scene.curves(&curves), &camera, &opts);
    match moved {
        None => mark_points(&mut img, &camera, &opts, &[(x[0], "p")]),
        Some(m) => mark_points(&mut img, &camera, &opts, &[(x[0], "p′"), (m, "q")]),
    }
    img
}
