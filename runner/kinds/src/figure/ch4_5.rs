//! Figures of chapters 4–5 with the numbers each shows (`data` table):
//!
//! - 4.1: two complete discrete minimal catenoids (Thm 107) with the same ring spacing δ and
//!   waist r = 1 but different dihedral symmetry k, grown ring by ring from the waist by the
//!   recursion (4.17) of Lemma 105 (start (1, 0), (1 + δ̂², δ), Remark 108) and reflected in the
//!   waist plane. Their growth x(z) = cosh(a z) differs with k: a = (1/δ) arccosh(1 + δ̂²),
//!   δ̂² = δ²/(1 + cos 2π/k) (Thm 107 item 2), a → √2/√(1 + cos θ) as δ → 0 (Cor. 110). Checked:
//!   the growth exponent arccosh(x_N)/z_N of the recursion's top ring against Thm 107's closed
//!   form a, and minimality, max |∇_p area| over interior vertices relative to Σ_{T∋p} ½|opposite
//!   edge| (Lemma 105), against 0.
//! - 5.8: the two isometric fundamental patches of the conjugate surface construction at the
//!   period-free point of the 105-triangle O,C-TO patch (l1, branch +, Alg. 144 root in τ): left
//!   the five-arc contour Γ ⊂ S³ (red) and the discrete minimal patch M_{n+1} spanning it,
//!   stereographically projected from the antipode −c of the patch's normalised vertex mean c,
//!   σ(x) = (⟨x, b_k⟩)_k / (1 + ⟨x, c⟩) with (b_1, b_2, b_3) an orthonormal basis of c^⊥ (so c
//!   goes to the origin); right the conjugate CMC patch M*_{n+1} ⊂ ℝ³ (Thm 137) as its dual cells
//!   with its planar boundary arcs. Checked: Γ closes (contour residual against 0), the boundary
//!   vertices of M_{n+1} lie on Γ (distance from the nearest arc's great-circle 2-plane against
//!   0), σ maps each great-circle arc to a circle arc (max relative deviation of the projected arc
//!   samples from the circle through its two ends and midpoint, and from that circle's plane,
//!   against 0 — stereographic projection maps circles of S³ to circles), Thm 141 (1) (conjugate
//!   corner angles against the contour's), Thm 141 (3) (plane spread against 0) and the period at
//!   the root against 0.
//! - 5.9: the key frames τ = 0, 0.5, 1 of table 1 (l1 = 0.3, branch +, t = 0.05 + 0.25 τ, 10
//!   harmonic-map steps; the thesis uses 291 triangles) as cube cells inside the cube of the outer
//!   symmetry planes (the 48 images of arc 4's plane, half-size a about O*): the handle tops (arc
//!   2's planes) fall short of the cube faces at τ = 0 (period < 0) and overshoot them at τ = 0.5
//!   and 1. Checked: the plane spread against 0 (Thm 141 (3)) and, at 31 triangles, the periods
//!   against the `octo_period` kind's table-1 baseline.
//! - 5.10: the discrete CMC O,C-TO patches with 7, 31 and 105 triangles at their period-free
//!   point (Alg. 144, Brent root in τ) and the cube cell of the 105-triangle patch (48 copies under
//!   the reflections in the planes of arcs 1, 3, 5). The patch is the conjugate of Thm 137 drawn as
//!   its dual cells (Remark 138; the lines are the edges of the dual graph, X*(T_L)–X*(T_R), and
//!   the rim). Checked: the period at the root against 0, the plane spread against 0 (Thm 141
//!   (3)), t* of the 31-triangle patch against the `octo_period` kind's root baseline, and the
//!   issue-13 diagnosis below.
//! - 5.11: the period-free CMC O,C-TO family along the contour size l1 for both branches (l1 =
//!   0.3, 0.1, 0.03 on branch −, then 0.03, 0.1, 0.3 on branch +; `keyframe_triangles`
//!   triangles, `octo_steps` steps, Brent root in τ) as 48-copy cube cells rescaled to cube
//!   half-size a = 1, so the conjugate's H = 1 becomes the dimensionless mean curvature H·a, signed
//!   by the branch (the minimal O,C-TO, H = 0, would sit between the two middle panels). Checked:
//!   the period at the root and the plane spread against 0; at l1 = 0.03 (nearly minimal) t*
//!   and a/l1 against Schoen's minimal O,C-TO (t ≈ 0.208, a ≈ 1.634 l1, K. Brakke's octoadj data,
//!   as in experiments/octo_period/family.toml); at 31 triangles and 5 steps t* and H·a against
//!   the `octo_period` kind's ci_octo_period_root baseline.
//!
//! **Saw-tooth and spikes (issue 13).** The conjugate of a harmonic map into S³ has one point
//! X*(T) per triangle and X*(m_e) per boundary edge (Thm 137); its boundary points lie in the arc
//! planes (Thm 141 (3), spread ≤ 1e-15 here). The cell centres of Remark 138 are a drawing device.
//! The first writer closed boundary cells by their centre projected onto the arc plane, so the rim
//! ran X*(m), centre, X*(m), centre, … — part of the saw-tooth — and at the five corners it put the centre
//! at the projection of the whole cell's mean onto the line of the two planes, up to 0.54 rim
//! segments off the rim and partly outside (measured at 291 triangles, τ = 0.5): after the 48
//! reflections, spikes at the rims of the handle openings (arcs 2 and 4, which are not mirrors of
//! the cube cell). Those were the writer, not the geometry. The writer now closes boundary cells
//! through X*(m_e) and one corner point per corner (`geom::conjugation::octo_patch_mesh`); checked
//! here: no rim vertex is a centre, every rim vertex lies in its plane(s), and the reflected cube
//! cell is closed along every mirror plane (its only open edges are the 48 copies of the rims on
//! arcs 2 and 4).
//!
//! What stays rough is the geometry: an edge opposite an obtuse domain angle has a negative cot
//! weight (Def. 135), so its dual edge is reversed — on the rim X*(m_e) lies behind X*(T), a tooth
//! of the discrete conjugate itself; inside, the dual cell folds. `rim_edges_reversed` and
//! `interior_edges_reversed` count the reversed dual edges read back from the conjugate points
//! ([`geom::conjugation::SphericalConjugate::realised_weights`]) against the obtuse angles of
//! M_{n+1} (±1 where an angle near 90° differs on the last domain M_n).

use glam::{DMat3, DVec3, DVec4};

use geom::conjugation::{
    octo_patch_mesh, reflect_patch, reflection_group, solve_octo_root, OctoEvaluation, OctoFamily, OctoSetup,
};
use geom::harmonic::domain_weights;
use geom::operators::{max_relative_area_gradient, relative_area_gradient};
use geom::s3::Branch;
use geom::surfaces::{
    discrete_catenoid, discrete_catenoid_from_rings, discrete_helicoid, lemma111_outer_radius, DiscreteCatenoidParams,
    DiscreteHelicoid, DiscreteHelicoidParams,
};
use geom::Surface;

use super::{check, options, render_mesh, Figure, FigureParams, BACKGROUND, SURFACE};
use polycmc_engine::kind::{KindError, PointOutput, Rejection};
use polycmc_render::{
    compose, draw_scene, reflection, Camera, ColourMap, Image, Mesh, Panel, Polyline, ScalarField, Scene, Values, View,
    Wireframe,
};

/// Draws figure 4.1, 4.4, 4.5, 5.8, 5.9, 5.10 or 5.11.
pub(super) fn draw(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    match p.figure {
        Figure::Fig4_1 => catenoid_growth(p, out),
        Figure::Fig4_4 => catenoid_and_helicoid(p, out),
        Figure::Fig4_5 => helicoid_stencils(p, out),
        Figure::Fig5_8 => octo_contour_and_patch(p, out),
        Figure::Fig5_9 => octo_keyframes(p, out),
        Figure::Fig5_11 => octo_family(p, out),
        Figure::Fig5_5 => lawson::lawson_surface(p, out),
        _ => octo_patches(p, out),
    }
}

/// Checks the chapter 4–5 parameters.
pub(super) fn validate(p: &FigureParams) -> Result<(), Rejection> {
    polycmc_engine::kind::in_range("growth_k", p.growth_k, 3..=64)?;
    polycmc_engine::kind::in_range("growth_rings", p.growth_rings, 2..=40)?;
    polycmc_engine::kind::in_range("octo_steps", p.octo_steps, 1..=50)?;
    polycmc_engine::kind::in_range("keyframe_triangles", p.keyframe_triangles, 7..=1000)?;
    if !(p.growth_delta > 0.0 && p.growth_delta <= 1.0) {
        return Err(Rejection::new("growth_delta", "must lie in (0, 1]"));
    }
    if !(p.octo_l1 > 0.0 && p.octo_l1 < 1.0) {
        return Err(Rejection::new("octo_l1", "must lie in (0, 1)"));
    }
    lawson::validate(p)
}

// ── Figure 4.1 ──

/// Meridians of the second catenoid of 4.1 (the first has `growth_k`).
const FINE_MERIDIANS: usize = 16;

/// The symmetric complete catenoid portion with k meridians, δ and `rings` rings above the waist,
/// grown by (4.17) from (1, 0), (1 + δ̂², δ) (Remark 108): the upper half as a surface.
fn grown_half(k: usize, delta: f64, rings: usize) -> Result<Surface, KindError> {
    let hat2 = delta * delta / (1.0 + (std::f64::consts::TAU / k as f64).cos());
    Ok(discrete_catenoid_from_rings(k, (1.0, 0.0), (1.0 + hat2, delta), rings + 1)?)
}

/// Figure 4.1.
fn catenoid_growth(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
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
            Panel { image: draw_scene(&scene, &camera, &options(p)), caption }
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
fn catenoid_and_helicoid(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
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
        Panel { image: draw_scene(&scene, &camera, &options(p)), caption: "catenoid: star(p), Lemma 105".into() };

    let params = stencil_helicoid(HELICOID_X0);
    let helicoid = discrete_helicoid(&params)?;
    helicoid_checks(out, 1, &params, &helicoid);
    let right = Panel { image: draw_helicoid(p, &helicoid, &[]), caption: "helicoid, Thm 112".into() };
    Ok(compose(&[left, right], 2, Some("Fig. 4.4: essential stencils"), None, BACKGROUND))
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
fn draw_helicoid(p: &FigureParams, h: &DiscreteHelicoid, extra: &[Polyline]) -> Image {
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
    draw_scene(&scene, &Camera::orbit(&mesh.positions, -60.0, 20.0, 3.9, 30.0), &options(p))
}

/// Figure 4.5.
fn helicoid_stencils(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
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
    panels.push(Panel { image: draw_star(p, &quad, Some(moved[0])), caption: "star(p'), p' moved".into() });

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
    panels.push(Panel { image: draw_helicoid(p, &h, &[axis]), caption: "helicoid, x0 = 0".into() });
    Ok(compose(&panels, 3, Some("Fig. 4.5: essential stencil of the discrete helicoid"), None, BACKGROUND))
}

/// A five-vertex star with its edges: star(p') seen along its normal with the star of the moved
/// centre `moved` over it (Remark 146), star(p) (no `moved`) obliquely.
fn draw_star(p: &FigureParams, star: &Surface, moved: Option<DVec3>) -> Image {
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
    draw_scene(&scene.curves(&curves), &camera, &options(p))
}

// ── Figure 5.10 ──

/// Triangles per fundamental patch of Figure 5.10.
const OCTO_TRIANGLES: [usize; 3] = [7, 31, 105];

/// t* of the 31-triangle patch at l1 = 0.3, branch +, 5 steps, t ∈ [0.05, 0.35] from the
/// `octo_period` kind (results/baselines/ci_octo_period_root/root.csv, point 1).
const OCTO_PERIOD_T_STAR_31: f64 = 0.10906144894837178;

/// Brent tolerance in τ of the period root (the `octo_period` root experiments' value).
const ROOT_TOLERANCE: f64 = 1e-10;

/// Distance of rim points from the planes that should hold them (Thm 141 (3)); 1e-9 is
/// `OctoSetup::plane_tolerance`.
const ON_PLANE: f64 = 1e-9;

/// Figure 5.10.
fn octo_patches(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let family = OctoFamily { t0: p.octo_t0, t1: p.octo_t1 };
    let mut panels = Vec::new();
    let mut cell = None;
    for (panel, &triangles) in OCTO_TRIANGLES.iter().enumerate() {
        let setup = OctoSetup::new(p.octo_l1, Branch::Plus, triangles, p.octo_steps)?;
        let root = solve_octo_root(&setup, family, ROOT_TOLERANCE)?;
        let e = &root.evaluation;
        check(out, panel, "period_at_root", e.period.period, 0.0, "Alg. 144 (5): Brent root of the period in τ");
        check(out, panel, "max_plane_spread", e.period.max_plane_spread, 0.0, "Thm 141 (3): planar symmetry arcs");
        reversal_checks(out, panel, e)?;
        if triangles == 31 && p.octo_steps == 5 && p.octo_l1 == 0.3 && family == (OctoFamily { t0: 0.05, t1: 0.35 }) {
            check(out, panel, "t_star", e.t, OCTO_PERIOD_T_STAR_31, "octo_period kind: ci_octo_period_root baseline");
        }
        let (pos, faces) = octo_patch_mesh(e);
        let planes: Vec<(DVec3, f64)> = e.planes.iter().map(|q| (q.normal, q.height)).collect();
        let nf = e.conjugate.face_points.len();
        let nb = e.conjugate.boundary_points.iter().flatten().count();
        let rim = open_edges(&faces);
        let centres_on_rim = rim.iter().flatten().filter(|&&v| v >= nf + nb + planes.len()).count();
        check(out, panel, "rim_centre_vertices", centres_on_rim as f64, 0.0, "Remark 138 centres are not on the rim");
        let off = rim.iter().flatten().map(|&v| plane_distance(pos[v], &planes, v >= nf + nb)).fold(0.0, f64::max);
        check(out, panel, "rim_plane_distance", off, 0.0, "Thm 141 (3): X*(m_e) in the arc planes");
        let mesh = Mesh::new(pos.clone(), faces.clone());
        let lines = dual_graph(e, &pos, &rim);
        let scene = Scene { colour: SURFACE, ..Scene::new(&mesh) }.curves(&lines);
        panels.push(Panel {
            image: draw_scene(&scene, &facing(&mesh), &options(p)),
            caption: format!("{triangles} triangles"),
        });
        if panel + 1 == OCTO_TRIANGLES.len() {
            let normals = [e.planes[0].normal, e.planes[2].normal, e.planes[4].normal];
            let group = reflection_group(&normals, 48)?;
            let free = rim_edges_on(&rim, &pos, &planes, &[1, 3]);
            let (cell_p, cell_f) = reflect_patch(&pos, &faces, e.period.centre, &group);
            let open = open_edges(&weld(&cell_p, &cell_f, pos.len(), &rim));
            check(
                out,
                panel,
                "cube_cell_open_edges",
                open.len() as f64,
                (group.len() * free) as f64,
                "48 copies closed along the mirrors of arcs 1/3/5: open only on arcs 2 and 4",
            );
            cell = Some(Mesh::new(cell_p, cell_f));
        }
    }
    let cell = cell.ok_or_else(|| KindError("no patch".into()))?;
    let scene = Scene { colour: SURFACE, ..Scene::new(&cell) };
    let camera = Camera::orbit(&cell.positions, -35.0, 25.0, 3.9, 30.0);
    panels.push(Panel { image: draw_scene(&scene, &camera, &options(p)), caption: "48 × 105".into() });
    let title = "Fig. 5.10: O,C-TO patches and cube cell";
    Ok(compose(&panels, 4, Some(title), None, BACKGROUND))
}

// ── Figure 5.8 ──

/// Samples per contour arc of Figure 5.8.
const ARC_SAMPLES: usize = 48;

/// Stereographic projection S³ \ {−c} → ℝ³ from the antipode of the unit vector c (c ↦ 0).
struct Stereographic {
    c: DVec4,
    basis: [DVec4; 3],
}

impl Stereographic {
    /// The projection from −c; the basis of c^⊥ is Gram–Schmidt on the unit vectors other than
    /// the one most aligned with c.
    fn new(c: DVec4) -> Stereographic {
        let units = [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W];
        let drop = (0..4).max_by(|&i, &j| c[i].abs().total_cmp(&c[j].abs())).unwrap_or(3);
        let mut basis: Vec<DVec4> = Vec::new();
        for e in units.iter().enumerate().filter(|(i, _)| *i != drop).map(|(_, e)| *e) {
            let v = basis.iter().fold(e - e.dot(c) * c, |v, b| v - v.dot(*b) * *b);
            basis.push(v.normalize());
        }
        Stereographic { c, basis: [basis[0], basis[1], basis[2]] }
    }
    fn project(&self, x: DVec4) -> DVec3 {
        let s = 1.0 + x.dot(self.c);
        DVec3::new(x.dot(self.basis[0]), x.dot(self.basis[1]), x.dot(self.basis[2])) / s
    }
}

/// max over samples of the relative distance from the circle through the first, middle and last
/// sample, and of the distance from its plane (relative to its radius).
fn circle_deviation(pts: &[DVec3]) -> f64 {
    let (a, b, c) = (pts[0], pts[pts.len() / 2], pts[pts.len() - 1]);
    let (u, v) = (b - a, c - a);
    let n = u.cross(v);
    // Circumcentre of a, b, c.
    let centre = a + (u.length_squared() * v.cross(n) + v.length_squared() * n.cross(u)) / (2.0 * n.length_squared());
    let r = (a - centre).length();
    let n = n.normalize();
    pts.iter().map(|p| (((*p - centre).length() - r).abs() / r).max((*p - centre).dot(n).abs() / r)).fold(0.0, f64::max)
}

/// Figure 5.8.
fn octo_contour_and_patch(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    const CONTOUR: [f32; 3] = [0.75, 0.1, 0.1];
    let family = OctoFamily { t0: p.octo_t0, t1: p.octo_t1 };
    let triangles = OCTO_TRIANGLES[OCTO_TRIANGLES.len() - 1];
    let setup = OctoSetup::new(p.octo_l1, Branch::Plus, triangles, p.octo_steps)?;
    let e = solve_octo_root(&setup, family, ROOT_TOLERANCE)?.evaluation;
    let arcs = &e.contour.arcs;
    check(out, 0, "contour_closing_residual", e.contour.closing_residual(), 0.0, "Alg. 144 (1): Γ closes");
    let mesh = &e.patch.mesh;
    let on_contour = (0..e.image.len())
        .filter(|&v| mesh.is_boundary_vertex(v))
        .map(|v| arcs.iter().map(|a| a.distance_from_circle_plane(e.image[v])).fold(f64::INFINITY, f64::min))
        .fold(0.0, f64::max);
    check(out, 0, "boundary_on_contour", on_contour, 0.0, "Thm 141: the vertices of ∂M lie on Γ");
    let c = e.image.iter().fold(DVec4::ZERO, |acc, x| acc + *x).normalize();
    let sigma = Stereographic::new(c);
    let curves: Vec<Vec<DVec3>> = arcs
        .iter()
        .map(|a| (0..=ARC_SAMPLES).map(|i| sigma.project(a.point(a.length * i as f64 / ARC_SAMPLES as f64))).collect())
        .collect();
    let circle = curves.iter().map(|c| circle_deviation(c)).fold(0.0, f64::max);
    check(out, 0, "projected_arc_circle_deviation", circle, 0.0, "stereographic projection maps circles to circles");
    check(out, 1, "max_angle_error", e.max_angle_error(), 0.0, "Thm 141 (1): conjugate corner angles = contour's");
    check(out, 1, "max_plane_spread", e.period.max_plane_spread, 0.0, "Thm 141 (3): planar symmetry arcs");
    check(out, 1, "period_at_root", e.period.period, 0.0, "Alg. 144 (5): Brent root of the period in τ");
    let sphere = Mesh::new(e.image.iter().map(|x| sigma.project(*x)).collect(), mesh.faces().to_vec());
    let lines: Vec<Polyline> =
        curves.into_iter().map(|pts| Polyline { width: 2.5, ..Polyline::new(pts, CONTOUR) }).collect();
    let scene = Scene { colour: SURFACE, ..Scene::new(&sphere) }.curves(&lines).wireframe(Wireframe::default());
    let left =
        Panel { image: draw_scene(&scene, &facing(&sphere), &options(p)), caption: "Γ ⊂ S³, projected".into() };
    let (pos, faces) = octo_patch_mesh(&e);
    let patch = Mesh::new(pos.clone(), faces.clone());
    let graph = dual_graph(&e, &pos, &open_edges(&faces));
    let scene = Scene { colour: SURFACE, ..Scene::new(&patch) }.curves(&graph);
    let right = Panel {
        image: draw_scene(&scene, &facing(&patch), &options(p)),
        caption: format!("M* ⊂ R³, t* = {:.4}", e.t),
    };
    let title = format!("Fig. 5.8: O,C-TO contour and CMC patch, {triangles} triangles");
    Ok(compose(&[left, right], 2, Some(&title), None, BACKGROUND))
}

// ── Figure 5.11 ──

/// (branch, l1) of the panels of Figure 5.11: from the branch − end through the minimal surface
/// (between the middle two) to the branch + end.
const FAMILY: [(Branch, f64); 6] = [
    (Branch::Minus, 0.3),
    (Branch::Minus, 0.1),
    (Branch::Minus, 0.03),
    (Branch::Plus, 0.03),
    (Branch::Plus, 0.1),
    (Branch::Plus, 0.3),
];

/// (branch, l1, t*, H·a) of the `octo_period` kind at 31 triangles, 5 steps, t ∈ [0.05, 0.35]
/// (results/baselines/ci_octo_period_root/root.csv, points 0–3).
const FAMILY_ROOTS_31: [(Branch, f64, f64, f64); 4] = [
    (Branch::Plus, 0.03, 0.2047281242069831, 0.05008122579311325),
    (Branch::Plus, 0.3, 0.10906144894837178, 0.46694571415444813),
    (Branch::Minus, 0.03, 0.22127702044522868, -0.05068872920278802),
    (Branch::Minus, 0.3, 0.2518814140291571, -0.5166585344140017),
];

/// Schoen's minimal O,C-TO: t = l2/l1 ≈ 0.208 and cube half-size a ≈ 1.634 l1 (K. Brakke's
/// octoadj data, as in experiments/octo_period/family.toml).
const MINIMAL_T: f64 = 0.208;
const MINIMAL_A_OVER_L1: f64 = 1.634;

/// Figure 5.11.
fn octo_family(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let family = OctoFamily { t0: p.octo_t0, t1: p.octo_t1 };
    let baseline = p.keyframe_triangles == 31 && p.octo_steps == 5 && family == (OctoFamily { t0: 0.05, t1: 0.35 });
    let mut cells = Vec::new();
    for (panel, &(branch, l1)) in FAMILY.iter().enumerate() {
        let setup = OctoSetup::new(l1, branch, p.keyframe_triangles, p.octo_steps)?;
        let e = solve_octo_root(&setup, family, ROOT_TOLERANCE)?.evaluation;
        let (a, h_a) = (e.period.half_size, branch.sign() * e.period.half_size);
        check(out, panel, "period_at_root", e.period.period, 0.0, "Alg. 144 (5): Brent root of the period in τ");
        check(out, panel, "max_plane_spread", e.period.max_plane_spread, 0.0, "Thm 141 (3): planar symmetry arcs");
        if l1 == 0.03 {
            check(out, panel, "t_star_minimal", e.t, MINIMAL_T, "minimal O,C-TO t ≈ 0.208 (Brakke's octoadj)");
            check(out, panel, "a_over_l1_minimal", a / l1, MINIMAL_A_OVER_L1, "minimal O,C-TO a ≈ 1.634 l1 (octoadj)");
        }
        if let Some(&(_, _, t, h)) = FAMILY_ROOTS_31.iter().find(|r| baseline && r.0 == branch && r.1 == l1) {
            let source = "octo_period kind: ci_octo_period_root baseline";
            check(out, panel, "t_star", e.t, t, source);
            check(out, panel, "signed_h_a", h_a, h, source);
        }
        let (pos, faces) = octo_patch_mesh(&e);
        let normals = [e.planes[0].normal, e.planes[2].normal, e.planes[4].normal];
        let group = reflection_group(&normals, 48)?;
        let (cell_p, cell_f) = reflect_patch(&pos, &faces, e.period.centre, &group);
        let unit: Vec<DVec3> = cell_p.iter().map(|x| (*x - e.period.centre) / a).collect();
        let cube = cube_edges(DVec3::ZERO, 1.0, e.planes[3].normal, &group);
        cells.push((Mesh::new(unit, cell_f), cube, format!("l1 = {l1}: H·a = {h_a:+.3}")));
    }
    // One camera for all: every cell is rescaled to the unit cube, so the handles compare.
    let all: Vec<DVec3> = cells.iter().flat_map(|(m, _, _)| m.positions.iter().copied()).collect();
    let camera = Camera::orbit(&all, -35.0, 25.0, 3.9, 30.0);
    let panels: Vec<Panel> = cells
        .iter()
        .map(|(m, cube, caption)| {
            let scene = Scene { colour: SURFACE, ..Scene::new(m) }.curves(cube);
            Panel { image: draw_scene(&scene, &camera, &options(p)), caption: caption.clone() }
        })
        .collect();
    let title = format!("Fig. 5.11: CMC O,C-TO family, {} triangles", p.keyframe_triangles);
    Ok(compose(&panels, 3, Some(&title), None, BACKGROUND))
}

/// Periods of table 1 at 31 triangles (τ = 0, 0.5, 1; l1 = 0.3, branch +, t ∈ [0.05, 0.3], 10
/// steps) from the `octo_period` kind (results/baselines/ci_octo_period/period.csv, points 3–5).
const TABLE1_PERIODS_31: [f64; 3] = [-0.07101212304478388, 0.07136386961799457, 0.19308021834110967];

/// Figure 5.9.
fn octo_keyframes(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let family = OctoFamily { t0: 0.05, t1: 0.3 };
    let setup = OctoSetup::new(0.3, Branch::Plus, p.keyframe_triangles, 10)?;
    let mut panels = Vec::new();
    for (panel, tau) in [0.0, 0.5, 1.0].into_iter().enumerate() {
        let e = family.evaluate(&setup, tau)?;
        check(out, panel, "max_plane_spread", e.period.max_plane_spread, 0.0, "Thm 141 (3): planar symmetry arcs");
        reversal_checks(out, panel, &e)?;
        if p.keyframe_triangles == 31 {
            check(
                out,
                panel,
                "period",
                e.period.period,
                TABLE1_PERIODS_31[panel],
                "octo_period kind: ci_octo_period baseline",
            );
        }
        let (pos, faces) = octo_patch_mesh(&e);
        let normals = [e.planes[0].normal, e.planes[2].normal, e.planes[4].normal];
        let group = reflection_group(&normals, 48)?;
        let (cell_p, cell_f) = reflect_patch(&pos, &faces, e.period.centre, &group);
        let cell = Mesh::new(cell_p, cell_f);
        let cube = cube_edges(e.period.centre, e.period.half_size, e.planes[3].normal, &group);
        let scene = Scene { colour: SURFACE, ..Scene::new(&cell) }.curves(&cube);
        let mut all = cell.positions.clone();
        all.extend(cube.iter().flat_map(|l| l.points.iter().copied()));
        let camera = Camera::orbit(&all, -35.0, 25.0, 3.9, 30.0);
        panels.push(Panel {
            image: draw_scene(&scene, &camera, &options(p)),
            caption: format!("τ = {tau}: {:+.4}", e.period.period),
        });
    }
    let title = format!("Fig. 5.9: period problem, {} triangles", p.keyframe_triangles);
    Ok(compose(&panels, 3, Some(&title), None, BACKGROUND))
}

/// The 12 edges of the cube with centre `c`, half-size `a` and face normals the images g·n of
/// `n` (the outer plane's normal) under `group`.
fn cube_edges(c: DVec3, a: f64, n: DVec3, group: &[DMat3]) -> Vec<Polyline> {
    let mut axes: Vec<DVec3> = Vec::new();
    for g in group {
        let d = *g * n;
        if !axes.iter().any(|u| u.cross(d).length() < 1e-9) {
            axes.push(d);
        }
    }
    let mut lines = Vec::new();
    for i in 0..axes.len().min(3) {
        let (u, v, w) = (axes[i], axes[(i + 1) % 3], axes[(i + 2) % 3]);
        for (s, t) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
            let mid = c + a * (s * v + t * w);
            lines.push(Polyline::new(vec![mid - a * u, mid + a * u], [0.75, 0.1, 0.1]));
        }
    }
    lines
}

/// A camera looking at the mesh along its area-weighted mean normal (the patch seen face on).
fn facing(mesh: &Mesh) -> Camera {
    let n = mesh.face_normals().iter().zip(&mesh.faces).fold(DVec3::ZERO, |acc, (n, f)| {
        let p = &mesh.positions;
        acc + *n * 0.5 * (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]).length()
    });
    let n = n.normalize_or(DVec3::Z);
    let elevation = n.z.clamp(-1.0, 1.0).asin().to_degrees().clamp(-80.0, 80.0);
    Camera::orbit(&mesh.positions, n.y.atan2(n.x).to_degrees(), elevation, 3.9, 30.0)
}

/// The dual edges the conjugate reverses (realised weight w_e < 0, read back from its points) on
/// the rim and inside, against the edges whose cot weight is negative on M_{n+1} (the image of
/// the last harmonic map; its domain M_n is within the iteration's last step of it).
fn reversal_checks(out: &mut PointOutput, panel: usize, e: &OctoEvaluation) -> Result<(), KindError> {
    let mesh = &e.patch.mesh;
    let realised = e.conjugate.realised_weights(mesh, &e.image);
    let cot = domain_weights(mesh, &e.image)?;
    let negative = |w: &[f64], rim: bool| {
        (0..mesh.edge_count()).filter(|&k| mesh.is_boundary_edge(k) == rim && w[k] < 0.0).count()
    };
    let source = "Def. 135: w = cot sum < 0 at obtuse angles of M_{n+1}";
    check(out, panel, "rim_edges_reversed", negative(&realised, true) as f64, negative(&cot, true) as f64, source);
    check(
        out,
        panel,
        "interior_edges_reversed",
        negative(&realised, false) as f64,
        negative(&cot, false) as f64,
        source,
    );
    Ok(())
}

/// Edges used by one face, as (smaller, larger) index pairs, sorted.
fn open_edges(faces: &[[usize; 3]]) -> Vec<[usize; 2]> {
    let mut e: Vec<[usize; 2]> =
        faces.iter().flat_map(|&[a, b, c]| [[a, b], [b, c], [c, a]]).map(|[i, j]| [i.min(j), i.max(j)]).collect();
    e.sort_unstable();
    let mut open = Vec::new();
    let mut i = 0;
    while i < e.len() {
        let j = (i..e.len()).find(|&j| e[j] != e[i]).unwrap_or(e.len());
        if j - i == 1 {
            open.push(e[i]);
        }
        i = j;
    }
    open
}

/// Distance of x from its nearest plane, or (corner point) from its second nearest.
fn plane_distance(x: DVec3, planes: &[(DVec3, f64)], corner: bool) -> f64 {
    let mut d: Vec<f64> = planes.iter().map(|(n, h)| (x.dot(*n) - h).abs()).collect();
    d.sort_by(f64::total_cmp);
    d[usize::from(corner)]
}

/// Number of rim edges with both ends in one of the planes `which`.
fn rim_edges_on(rim: &[[usize; 2]], pos: &[DVec3], planes: &[(DVec3, f64)], which: &[usize]) -> usize {
    let on = |v: usize, k: usize| (pos[v].dot(planes[k].0) - planes[k].1).abs() < ON_PLANE;
    rim.iter().filter(|&&[a, b]| which.iter().any(|&k| on(a, k) && on(b, k))).count()
}

/// The faces of the reflected cell with coincident rim vertices (closer than 1e-9 ·
/// diameter) identified, copies of `per_copy` patch vertices each.
fn weld(pos: &[DVec3], faces: &[[usize; 3]], per_copy: usize, rim: &[[usize; 2]]) -> Vec<[usize; 3]> {
    let mut rim_vertices: Vec<usize> = rim.iter().flatten().copied().collect();
    rim_vertices.sort_unstable();
    rim_vertices.dedup();
    let (lo, hi) = pos
        .iter()
        .fold((DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)), |(l, h), &q| (l.min(q), h.max(q)));
    let tol = ON_PLANE * (hi - lo).length();
    let copies = pos.len() / per_copy;
    let candidates: Vec<usize> =
        (0..copies).flat_map(|c| rim_vertices.iter().map(move |&v| c * per_copy + v)).collect();
    let mut rep: Vec<usize> = (0..pos.len()).collect();
    for (i, &a) in candidates.iter().enumerate() {
        if let Some(&b) = candidates[..i].iter().find(|&&b| rep[b] == b && (pos[a] - pos[b]).length() < tol) {
            rep[a] = b;
        }
    }
    faces.iter().map(|f| f.map(|v| rep[v])).collect()
}

/// The edges of the dual graph (X*(T_L)–X*(T_R) across interior edges, X*(T)–X*(m_e) at boundary
/// edges) and the rim, as polylines.
fn dual_graph(e: &OctoEvaluation, pos: &[DVec3], rim: &[[usize; 2]]) -> Vec<Polyline> {
    const INK: [f32; 3] = [0.15, 0.15, 0.2];
    let (mesh, c) = (&e.patch.mesh, &e.conjugate);
    let mut lines: Vec<Polyline> = (0..mesh.halfedge_count())
        .filter_map(|h| {
            let a = c.face_points[mesh.he_face(h)];
            match mesh.twin(h) {
                Some(t) if h < t => Some(vec![a, c.face_points[mesh.he_face(t)]]),
                None => c.boundary_points[mesh.he_edge(h)].map(|m| vec![a, m]),
                _ => None,
            }
        })
        .map(|pts| Polyline { width: 1.0, ..Polyline::new(pts, INK) })
        .collect();
    lines.extend(rim.iter().map(|&[a, b]| Polyline { width: 1.5, ..Polyline::new(vec![pos[a], pos[b]], INK) }));
    lines
}

// ── Figure 5.5 ──

/// Figure 5.5: Lawson's ξ₂,₂ in S³ and its CMC conjugate (own module so its imports stay local).
///
/// The discrete Plateau solution M_{n+1} on the quadrilateral P1 = 1 → Q1 = j → P2 = e^{iπ/3} →
/// Q2 = j·e^{iπ/3} (`lawson_grid`² squares, `lawson_steps` Pinkall–Polthier steps in S³, §5.3) is
/// reflected by the half-turns about its four great-circle arcs (Remark 126; R_C(x) = (P v P̄)·x·v̄,
/// derived in `geom::s3`'s reflection module) to the closed surface, the copies welded at their
/// common boundary vertices, and stereographically projected from j·e^{iπ/6}; the red curves are
/// the images of the four arcs, the symmetry great circles of the caption. Right: the conjugate
/// (Thm 137) as its dual cells (Remark 138) copied by the reflections in its arc planes (Def.
/// 140): arcs 1, 2 = 4 and 3 lie in vertical planes at 60° around an equilateral triangle, which
/// generate the hexagonal grid; 24 copies (the hexagon of side 2), rims in black.
///
/// Checked (`data`, panel 0 = ξ₂,₂, panel 1 = CMC): the number of quadrilaterals (group order)
/// against 2(m+1)(k+1) = 18 — the caption's count, which the derivation confirms; χ of the welded
/// mesh against 2 − 2mk = −6, i.e. genus 4 (Lawson: ξ_{m,k} has genus mk; not −2 / genus 2); the
/// closed mesh's area against 18 × the piece's (identity of isometric copies); the balancing
/// residual (5.7) of the reflected harmonic map at every vertex, former boundary and corner
/// vertices included (Remark 126: along an arc the normal parts cancel between the two copies, at a
/// corner the 3-fold rotation sums them to zero); the corner angle sums against π/3 (60°, the
/// caption) with their observed order from grid/2 (chords: O(h²)); 36 symmetry arcs on 9 great
/// circles; circles stay circles under σ. Right: plane spread (Thm 141 (3)), the 120° normals and
/// the coplanarity of arcs 2 and 4, the conjugate corner angles (Thm 141 (1)), H = 1 (Lemma 117)
/// from the flux formula ∮ν = 2H∫N (`geom::conjugation::flux_mean_curvature`, boundary data
/// only) with its observed order, the rim lengths against π/2 (Remark 142), and the 24 tiles.
mod lawson {
    use std::f64::consts::PI;

    use glam::DMat4;

    use geom::conjugation::{
        arc_planes, conjugate_corner_angles, conjugate_patch_mesh, conjugate_s3, copy_patch, flux_mean_curvature,
        mirror_tiles, quadrilateral_polygon_mesh, ArcPlane, BoundaryLabel, ContourPatch, SphericalConjugate,
    };
    use geom::geometry::IntrinsicGeometry;
    use geom::harmonic::{balancing_residuals_s3, pinkall_polthier_s3, HarmonicOptions};
    use geom::s3::{half_turn_group, lawson_quadrilateral, reflect_patch_s3, HalfTurnGroup, SphericalContour};

    use super::*;

    /// Lawson's ξ_{m,k} with m = k = 2: angles π/3 at every corner (geom::s3 reflection module doc).
    const LAWSON_MK: (usize, usize) = (2, 2);

    /// Samples per symmetry arc drawn in Figure 5.5.
    const LAWSON_ARC_SAMPLES: usize = 24;

    /// Weld tolerance in ℝ⁴ for the reflected copies of the ξ₂,₂ patch: boundary vertices of
    /// neighbouring copies coincide to rounding (they lie on the fixed great circle), distinct ones
    /// are ≥ one edge (≥ 0.05 here) apart.
    const LAWSON_WELD: f64 = 1e-10;

    /// The discrete Plateau solution on the Lawson quadrilateral (Pinkall–Polthier in S³) and its
    /// conjugate (Thm 137) with the arc planes (Thm 141 (3)).
    struct LawsonPiece {
        patch: ContourPatch,
        domain: Vec<DVec4>,
        image: Vec<DVec4>,
        conjugate: SphericalConjugate,
        planes: Vec<ArcPlane>,
    }

    fn lawson_piece(grid: usize, steps: usize) -> Result<LawsonPiece, KindError> {
        let patch = ContourPatch::place(&quadrilateral_polygon_mesh(grid)?, &lawson_quadrilateral()?)?;
        let pp =
            pinkall_polthier_s3(&patch.mesh, &patch.constraints, &patch.positions, steps, HarmonicOptions::default())?;
        let conjugate = conjugate_s3(&patch.mesh, &pp.weights, &pp.image)?;
        let planes = arc_planes(&patch, &conjugate)?;
        Ok(LawsonPiece { patch, domain: pp.domain, image: pp.image, conjugate, planes })
    }

    /// max over the four corners of |angle sum of M_{n+1} at the corner (ℝ⁴ triangle angles,
    /// Def. 119) − π/3|.
    fn lawson_corner_angle_error(piece: &LawsonPiece) -> Result<f64, KindError> {
        let sums =
            IntrinsicGeometry::from_positions(&piece.patch.mesh, &piece.image)?.vertex_angle_sums(&piece.patch.mesh);
        Ok((0..piece.image.len())
            .filter(|&v| matches!(piece.patch.labels[v], BoundaryLabel::Corner(_)))
            .map(|v| (sums[v] - std::f64::consts::FRAC_PI_3).abs())
            .fold(0.0, f64::max))
    }

    /// The distinct images g(arc) of the contour arcs (by midpoint) and the number of distinct great
    /// circles they lie on (by the projector onto their 2-plane).
    fn lawson_symmetry_arcs(contour: &SphericalContour, group: &HalfTurnGroup) -> (Vec<Vec<DVec4>>, usize) {
        let mut arcs: Vec<Vec<DVec4>> = Vec::new();
        let mut circles: Vec<DMat4> = Vec::new();
        for g in &group.elements {
            for arc in &contour.arcs {
                let pts: Vec<DVec4> = (0..=LAWSON_ARC_SAMPLES)
                    .map(|i| *g * arc.point(arc.length * i as f64 / LAWSON_ARC_SAMPLES as f64))
                    .collect();
                let mid = pts[LAWSON_ARC_SAMPLES / 2];
                if arcs.iter().any(|a| (a[LAWSON_ARC_SAMPLES / 2] - mid).length() < 1e-9) {
                    continue;
                }
                let (a, b) = (pts[0], (mid - mid.dot(pts[0]) * pts[0]).normalize());
                let outer = |e: DVec4| DMat4::from_cols(e * e.x, e * e.y, e * e.z, e * e.w);
                let projector = outer(a) + outer(b);
                if !circles.iter().any(|c| c.abs_diff_eq(projector, 1e-9)) {
                    circles.push(projector);
                }
                arcs.push(pts);
            }
        }
        (arcs, circles.len())
    }

    /// The vertical line (as a point) where the mirrors ⟨x, a.normal⟩ = a.height and b meet, in the
    /// plane through the origin normal to `axis`.
    fn mirror_meet(a: &ArcPlane, b: &ArcPlane, axis: DVec3) -> DVec3 {
        DMat3::from_cols(a.normal, b.normal, axis).transpose().inverse() * DVec3::new(a.height, b.height, 0.0)
    }

    /// Figure 5.5.
    pub(super) fn lawson_surface(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
        const LINES: [f32; 3] = [0.75, 0.1, 0.1];
        const INK: [f32; 3] = [0.15, 0.15, 0.2];
        let (m, k) = LAWSON_MK;
        let contour = lawson_quadrilateral()?;
        let fine = lawson_piece(p.lawson_grid, p.lawson_steps)?;
        let coarse = lawson_piece(p.lawson_grid / 2, p.lawson_steps)?;

        // Panel 0: ξ₂,₂ in S³ from 18 half-turn copies (Remark 126).
        let group = half_turn_group(&contour.arcs, 100)?;
        let lawson = "Lawson's ξ_{m,k}: 2(m+1)(k+1) quadrilaterals (geom::s3 reflection doc); caption: 18";
        check(out, 0, "fundamental_pieces", group.elements.len() as f64, (2 * (m + 1) * (k + 1)) as f64, lawson);
        let closed = reflect_patch_s3(&fine.patch.mesh, &fine.image, &group, LAWSON_WELD)?;
        check(out, 0, "weld_gap", closed.weld_gap, 0.0, "the copies' boundary vertices lie on the fixed great circles");
        check(out, 0, "open_edges", closed.mesh.boundary_loops().len() as f64, 0.0, "ξ₂,₂ is closed");
        let chi = closed.mesh.euler_characteristic() as f64;
        check(out, 0, "euler_characteristic", chi, 2.0 - 2.0 * (m * k) as f64, "χ = 2 − 2mk: genus mk = 4 (Lawson)");
        let area_closed = IntrinsicGeometry::from_positions(&closed.mesh, &closed.positions)?.total_area();
        let area_piece = IntrinsicGeometry::from_positions(&fine.patch.mesh, &fine.image)?.total_area();
        let copies = group.elements.len() as f64;
        check(
            out,
            0,
            "area",
            area_closed,
            copies * area_piece,
            "18 × the fundamental piece (isometric copies, eq. 5.3)",
        );
        let domain = closed.carry(&group, &fine.domain);
        let weights = domain_weights(&closed.mesh, &domain)?;
        let balance = balancing_residuals_s3(&closed.mesh, &weights, &closed.positions);
        let balance = balance.iter().map(|r| r.length()).fold(0.0, f64::max);
        check(
            out,
            0,
            "closed_balancing_residual",
            balance,
            0.0,
            "Remark 126: (5.7) holds at the welded boundary vertices",
        );
        let (e_fine, e_coarse) = (lawson_corner_angle_error(&fine)?, lawson_corner_angle_error(&coarse)?);
        check(out, 0, "corner_angle_error", e_fine, 0.0, "caption: 60° angles (angle sum of M_{n+1} at the corners)");
        check(
            out,
            0,
            "corner_angle_order",
            (e_coarse / e_fine).log2(),
            2.0,
            "chords of the arcs: O(h²) (grid n/2 → n)",
        );
        let (arcs, circles) = lawson_symmetry_arcs(&contour, &group);
        check(out, 0, "symmetry_arcs", arcs.len() as f64, 36.0, "every P–Q pair: 6 × 6 arcs of length π/2");
        check(out, 0, "symmetry_great_circles", circles as f64, 9.0, "36 arcs, 4 per great circle (P, Q, −P, −Q)");
        // Projection from the point of C2 = {z₁ = 0} midway between two Q's, j·e^{iπ/6}: C2 becomes a
        // line (the y axis) and C1 the unit circle around it. This pole is at distance π/6 from
        // ξ₂,₂, the largest distance any point of S³ has (a 40 000-point search found no farther
        // one): the surface fills S³ evenly, so every projection shows an outer shell.
        let pole = DVec4::new(0.0, (PI / 6.0).cos(), -(PI / 6.0).sin(), 0.0);
        let sigma = Stereographic::new(-pole);
        let lines: Vec<Vec<DVec3>> = arcs.iter().map(|a| a.iter().map(|x| sigma.project(*x)).collect()).collect();
        let circle = lines.iter().map(|c| circle_deviation(c)).fold(0.0, f64::max);
        check(
            out,
            0,
            "projected_arc_circle_deviation",
            circle,
            0.0,
            "stereographic projection maps circles to circles",
        );
        let surface =
            Mesh::new(closed.positions.iter().map(|x| sigma.project(*x)).collect(), closed.mesh.faces().to_vec());
        let curves: Vec<Polyline> =
            lines.into_iter().map(|pts| Polyline { width: 1.5, ..Polyline::new(pts, LINES) }).collect();
        let scene = Scene { colour: SURFACE, ..Scene::new(&surface) }.curves(&curves);
        // Oblique view of the 3-fold axis (the image of C2 is the y axis): two tunnels in front.
        let camera = Camera::orbit(&surface.positions, 30.0, 45.0, 3.6, 30.0);
        let left = Panel {
            image: draw_scene(&scene, &camera, &options(p)),
            caption: format!("ξ₂,₂: {} pieces", group.elements.len()),
        };

        // Panel 1: the conjugate CMC patch (Thm 137) reflected on the hexagonal grid.
        let pl = &fine.planes;
        check(
            out,
            1,
            "max_plane_spread",
            pl.iter().map(|q| q.spread).fold(0.0, f64::max),
            0.0,
            "Thm 141 (3): planar symmetry arcs",
        );
        let hexagonal = [(0, 1), (1, 2), (2, 0)]
            .iter()
            .map(|&(i, j)| (pl[i].normal.angle_between(pl[j].normal) - 2.0 * PI / 3.0).abs())
            .fold(0.0, f64::max);
        check(
            out,
            1,
            "mirror_normal_angle_error",
            hexagonal,
            0.0,
            "Remark 115: mirrors of arcs 1, 2, 3 at 60° (normals at 120°)",
        );
        let coplanar = (pl[1].normal - pl[3].normal).length() + (pl[1].height - pl[3].height).abs();
        check(
            out,
            1,
            "arcs_2_4_coplanar",
            coplanar,
            0.0,
            "arcs 2 and 4 have one Lie direction and mirror the same plane",
        );
        let angles = conjugate_corner_angles(&fine.patch, &fine.conjugate, pl)?;
        let angle_error =
            angles.iter().map(|a| (a - PI / 3.0).abs().min((a - 2.0 * PI / 3.0).abs())).fold(0.0, f64::max);
        check(
            out,
            1,
            "conjugate_corner_angle_error",
            angle_error,
            0.0,
            "Thm 141 (1): the conjugate keeps the 60° angles",
        );
        let (h_fine, h_coarse) = (
            flux_mean_curvature(&fine.patch, &fine.conjugate, pl)?,
            flux_mean_curvature(&coarse.patch, &coarse.conjugate, &coarse.planes)?,
        );
        check(out, 1, "flux_mean_curvature", h_fine.mean_curvature, 1.0, "Lemma 117: H = 1 (flux ∮ν = 2H∫N)");
        let order = ((h_coarse.mean_curvature - 1.0).abs() / (h_fine.mean_curvature - 1.0).abs()).log2();
        check(out, 1, "flux_mean_curvature_order", order, 2.0, "observed order of H − 1 (grid n/2 → n)");
        let lengths = h_fine.arc_lengths.iter().map(|l| (l - PI / 2.0).abs()).fold(0.0, f64::max);
        check(
            out,
            1,
            "arc_length_error",
            lengths,
            0.0,
            "Remark 142: conjugate arcs as long as the contour's (π/2) in the limit",
        );
        let axis = pl[0].normal.cross(pl[1].normal).normalize();
        let corners =
            [mirror_meet(&pl[0], &pl[1], axis), mirror_meet(&pl[1], &pl[2], axis), mirror_meet(&pl[2], &pl[0], axis)];
        let side = (corners[1] - corners[0]).length();
        let centroid = (corners[0] + corners[1] + corners[2]) / 3.0;
        let mirrors: Vec<(DVec3, f64)> = pl[..3].iter().map(|q| (q.normal, q.height)).collect();
        let tiles = mirror_tiles(&mirrors, centroid, corners[0], 1.6 * side, 200)?;
        check(
            out,
            1,
            "hexagon_tiles",
            tiles.len() as f64,
            24.0,
            "triangles of the hexagon of side 2 in the 60° mirror grid: 6·2²",
        );
        let (pos, faces) = conjugate_patch_mesh(&fine.patch, &fine.conjugate, pl);
        let rim = open_edges(&faces);
        let (cell_p, cell_f) = copy_patch(&pos, &faces, &tiles);
        // Frame with the mirror axis up and the hexagon's centre at the origin.
        let (e1, e3) = (pl[1].normal, axis);
        let e2 = e3.cross(e1);
        let frame = |x: DVec3| {
            let d = x - corners[0];
            DVec3::new(d.dot(e1), d.dot(e2), d.dot(e3))
        };
        let hexagon = Mesh::new(cell_p.iter().map(|&x| frame(x)).collect(), cell_f);
        let pos = &pos;
        let rims: Vec<Polyline> = tiles
            .iter()
            .flat_map(|g| rim.iter().map(move |&[a, b]| vec![frame(g.apply(pos[a])), frame(g.apply(pos[b]))]))
            .map(|pts| Polyline { width: 1.2, ..Polyline::new(pts, INK) })
            .collect();
        let scene = Scene { colour: SURFACE, ..Scene::new(&hexagon) }.curves(&rims);
        let camera = Camera::orbit(&hexagon.positions, -60.0, 35.0, 3.6, 30.0);
        let right = Panel {
            image: draw_scene(&scene, &camera, &options(p)),
            caption: format!("CMC: H = {:.4}", h_fine.mean_curvature),
        };
        let title = "Fig. 5.5: Lawson ξ₂,₂";
        Ok(compose(&[left, right], 2, Some(title), None, BACKGROUND))
    }

    /// Checks the parameters of Figure 5.5.
    pub(super) fn validate(p: &FigureParams) -> Result<(), Rejection> {
        polycmc_engine::kind::in_range("lawson_grid", p.lawson_grid, 4..=48)?;
        if !p.lawson_grid.is_multiple_of(2) {
            return Err(Rejection::new("lawson_grid", "must be even (the order is measured against grid/2)"));
        }
        polycmc_engine::kind::in_range("lawson_steps", p.lawson_steps, 1..=50)?;
        Ok(())
    }
}
