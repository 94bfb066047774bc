//! Figures 2.14 and 2.16: the cube wave of `cube_wave` held to its exact sheets, found by
//! unfolding the cube's faces (thesis §2.5), with a row of the `data` table for every number a
//! picture shows:
//!
//! - 2.14: the wave of 2.11 at the corner (1, 1, 1) as fronts (source sheet blue, corner sheets
//!   crimson) and as texels coloured by stack height (viridis, colour bar 0 … 3). Checked against
//!   the exact sheets by unfolding (`cube_sheets`: the source's sheet straight across a top edge,
//!   around a corner via the neighbouring side face, and the corner's own sheet; derivation of the
//!   three layers from θ = 3π/2 there): every particle at its exact distance, the heights 1 and 3
//!   at two points, every texel off the region borders at the exact height, the height-3 texels
//!   filling the exact sectors, and the source sheets' area πT² (exp_p is an isometry on flat
//!   faces, Def. 50).
//! - 2.16: the cube wave branching at its corners (conjugate points of the polyhedral surface)
//!   with one base texel behind (1, 1, 1) marked, and that texel's stack of abstract texels drawn
//!   as labelled squares. Checked: three entries; each t̄ against the exact distance of its sheet
//!   at the texel centre m (`cube_sheets`), within δ/√2 since every hit lies in the texel and
//!   distances are 1-Lipschitz; the source sheets' ᾱ difference against the angle between the
//!   two unfolded images of m, the corner sheet's ᾱ against the direction of m in the cone at c.

use std::f64::consts::{PI, SQRT_2, TAU};

use glam::{DVec2, DVec3};

use geom::geodesics::{FaceCharts, SurfacePoint};
use geom::waves::BranchedTexture;
use geom::Surface;

use super::common::{check, locate, options, render_mesh, BACKGROUND, SHORTEST, STRAIGHTEST};
use super::cube_wave::{CubeWave, PointWave};
use polycmc_engine::kind::{KindError, PointOutput};
use polycmc_render::{
    compose, draw_scene, draw_text, render, rgba8, Camera, ColourMap, Image, Panel, Polyline, ScalarField, Scene,
    Values,
};

const SURFACE_GREY: [f32; 3] = [0.7, 0.72, 0.76];

/// A sheet of the cube wave of Figs. 2.11–2.16 (source p = (0, 0, 1), the top-face centre of the
/// cube of edge 2) over a point of the top or a side face.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Sheet {
    /// The source's sheet over the top face and straight across a top edge onto a side face.
    Direct,
    /// The source's sheet around the top corner on side σ = ±1 of a side face: it crossed the
    /// neighbouring side face first.
    Around(i8),
    /// The sheet the top corner on side σ emits when the wave reaches it at t = √2 (Fig. 2.13).
    Corner(i8),
}

/// Every sheet over the cube point q (top or side face; `None` on the bottom face) with its exact
/// distance from p, by unfolding (the faces are flat, straightest geodesics are straight lines in
/// the unfolded faces, Lemma 37.1). On the side face with outward normal n, write s = ⟨q, Z × n⟩,
/// z = q_z ∈ [−1, 1]:
/// - Direct: unfolded across the top edge q ↦ (2 − z, s) from p, d = |(2 − z, s)|;
/// - Around(σ): unfolded across the top edge of the neighbour face σ(Z × n) and then across the
///   vertical edge, q ↦ (2 − σs, 2 − z); the straight line from p stays inside the top face and
///   the neighbour until it reaches the vertical edge iff z ≤ σs, d = |(2 − σs, 2 − z)|;
/// - Corner(σ): the corner c_σ = n + σ Z × n + Z has θ = 3π/2. A geodesic passing c on one side
///   leaves it at curve angle π (Def. 34) from the back direction, one on the other side at
///   θ − π: the two source-sheet continuations overlap in the wedge of angle 2π − θ = K = π/2
///   between these rays (its half on this face is z ≤ σs again, bisected by the vertical edge),
///   and the corner's own sheet fills the same wedge, d = √2 + |q − c|. Behind the corner the
///   height is 2 + 1 = 3, elsewhere 1.
///
/// Exact for T ≤ 2√2: then the Around sheets stay in their half-faces (2(2 − |s|)² ≤ T²) and the
/// bottom face (distance ≥ 3) is not reached. The wedge test z ≤ σs has a slack of 1e-6: the
/// wave's limiting geodesics run along the wedge lines to ~1e-9 (its `min_angle`).
fn cube_sheets(q: DVec3) -> Option<Vec<(Sheet, f64)>> {
    const ON: f64 = 1e-9;
    const WEDGE: f64 = 1e-6;
    if q.z > 1.0 - ON {
        return Some(vec![(Sheet::Direct, q.x.hypot(q.y))]);
    }
    if q.z < -1.0 + ON {
        return None;
    }
    let n = if q.x.abs() >= q.y.abs() { DVec3::X * q.x.signum() } else { DVec3::Y * q.y.signum() };
    let u = DVec3::Z.cross(n);
    let (s, z) = (q.dot(u), q.z);
    let mut sheets = vec![(Sheet::Direct, (2.0 - z).hypot(s))];
    for sigma in [1i8, -1] {
        let ss = f64::from(sigma) * s;
        if z <= ss + WEDGE {
            let c = n + f64::from(sigma) * u + DVec3::Z;
            sheets.push((Sheet::Around(sigma), (2.0 - ss).hypot(2.0 - z)));
            sheets.push((Sheet::Corner(sigma), SQRT_2 + q.distance(c)));
        }
    }
    Some(sheets)
}

/// The wave of `p` within the range where `cube_sheets` is exact (T ≤ 2√2).
fn exact_sheets_wave(p: &PointWave) -> Result<CubeWave, KindError> {
    if p.wave_t_max > 2.0 * SQRT_2 {
        let t = p.wave_t_max;
        return Err(KindError(format!("figures 2.14 and 2.16 need wave_t_max ≤ 2√2 (their exact sheets), not {t}")));
    }
    CubeWave::new(p)
}

/// Smallest distance of q from a boundary between regions of different exact height at time T
/// (the circles d = T of every sheet, the wedge lines z = ±s of side faces), or 0 within `near`
/// of a top corner.
fn height_boundary_distance(q: DVec3, t: f64, near: f64) -> f64 {
    let Some(sheets) = cube_sheets(q) else { return 0.0 };
    let corner = DVec3::new(q.x.signum(), q.y.signum(), 1.0);
    if q.distance(corner) <= near {
        return 0.0;
    }
    let circles = sheets.iter().map(|&(_, d)| (d - t).abs()).fold(f64::INFINITY, f64::min);
    if q.z > 1.0 - 1e-9 {
        return circles;
    }
    let s = if q.x.abs() >= q.y.abs() { q.y } else { q.x };
    circles.min((q.z - s.abs()).abs() / SQRT_2)
}

/// The exact stack height at q at time T: the sheets that reached q.
fn exact_height(q: DVec3, t: f64) -> Option<usize> {
    cube_sheets(q).map(|sh| sh.iter().filter(|&&(_, d)| d <= t).count())
}

/// Ambient centre of texel k (owned by a face).
fn texel_centre(s: &FaceCharts, tex: &BranchedTexture, k: usize) -> Option<DVec3> {
    let atlas = &tex.atlas;
    let f = atlas.owner[k];
    if f == u32::MAX {
        return None;
    }
    let r = &atlas.rects[f as usize];
    let (i, j) = ((k as u32 % atlas.width - r.x0) as f64, (k as u32 / atlas.width - r.y0) as f64);
    Some(s.ambient(f as usize, r.min + DVec2::new(i + 0.5, j + 0.5) * atlas.delta))
}

/// Texel containing the ambient point x (of a face of the cube).
fn texel_at(s: &FaceCharts, tex: &BranchedTexture, x: DVec3) -> Option<usize> {
    match locate(s, x)? {
        SurfacePoint::Face { face, bary } => Some(tex.atlas.texel(face, s.chart_point(face, bary))),
        _ => None,
    }
}

/// Largest |t − d| over the particles of one sheet type of a front at time t, d the exact
/// distance of the nearest-matching sheet of that type (`cube_sheets`); 0 if none.
fn front_distance_error(front: &[geom::waves::Particle], t: f64, corner: bool) -> f64 {
    let mut worst = 0.0f64;
    for q in front.iter().filter(|q| (q.origin > 0) == corner) {
        let Some(sheets) = cube_sheets(q.x) else { continue };
        let of_type = |sh: &Sheet| matches!(sh, Sheet::Corner(_)) == corner;
        let err =
            sheets.iter().filter(|(sh, _)| of_type(sh)).map(|&(_, d)| (d - t).abs()).fold(f64::INFINITY, f64::min);
        worst = worst.max(err);
    }
    worst
}

/// A front as polylines split at torn links and where it passes from the source's sheet (blue)
/// to a corner's sheet (crimson).
fn sheet_polylines(front: &[geom::waves::Particle]) -> Vec<Polyline> {
    let n = front.len();
    let mut out = Vec::new();
    let mut piece: Vec<DVec3> = Vec::new();
    let mut corner = false;
    let mut flush = |piece: &mut Vec<DVec3>, corner: bool| {
        if piece.len() > 1 {
            let colour = if corner { STRAIGHTEST } else { SHORTEST };
            out.push(Polyline { width: 1.0, ..Polyline::new(std::mem::take(piece), colour) });
        }
        piece.clear();
    };
    for k in 0..=n {
        let q = &front[k % n];
        let prev = &front[(k + n - 1) % n];
        let joined = k > 0 && !prev.link_broken && (prev.origin > 0) == (q.origin > 0);
        if !joined {
            flush(&mut piece, corner);
            corner = q.origin > 0;
        }
        piece.push(q.x);
    }
    flush(&mut piece, corner);
    out
}

/// The fronts of a fresh cube wave every `every` steps as polylines, with the largest deviation
/// of a source-sheet and of a corner-sheet particle from its exact distance over all steps.
fn cube_fronts(p: &PointWave, every: usize) -> Result<(Vec<Polyline>, f64, f64), KindError> {
    let (_, s, mut wave) = CubeWave::start(p)?;
    let (mut curves, mut source_err, mut corner_err) = (Vec::new(), 0.0f64, 0.0f64);
    for j in 1..=wave.params.steps {
        wave.step(&s, |_| {})?;
        source_err = source_err.max(front_distance_error(&wave.front, wave.t, false));
        corner_err = corner_err.max(front_distance_error(&wave.front, wave.t, true));
        if j % every == 0 {
            curves.extend(sheet_polylines(&wave.front));
        }
    }
    Ok((curves, source_err, corner_err))
}

/// The cube's points near the corner (1, 1, 1) (the framing of the corner zooms).
fn near_corner(surface: &Surface, radius: f64) -> Vec<DVec3> {
    surface.positions.iter().copied().filter(|x| x.distance(DVec3::ONE) < radius).collect()
}

/// Number of base texels of each stack height.
fn heights_histogram(heights: &[u32], owner: &[u32]) -> Vec<usize> {
    let mut counts = Vec::new();
    for (&h, _) in heights.iter().zip(owner).filter(|&(_, &o)| o != u32::MAX) {
        if counts.len() <= h as usize {
            counts.resize(h as usize + 1, 0);
        }
        counts[h as usize] += 1;
    }
    counts
}

/// The stack height of every texel as a viridis colour over [0, max height] and that key.
fn height_key(tex: &BranchedTexture) -> (Vec<u32>, ScalarField) {
    let heights = tex.stack_heights();
    let top = heights.iter().copied().max().unwrap_or(0).max(3);
    let key = ScalarField::new(Values::Face(Vec::new()), ColourMap::Viridis, "stack height")
        .with_range(0.0, top.into())
        .discrete();
    (heights, key)
}

/// Figure 2.14: the wave at the corner (1, 1, 1) as fronts (left) and the stack height of every
/// texel with its integer colour key (right).
pub(super) fn corner_stacks(p: &PointWave, out: &mut PointOutput) -> Result<Image, KindError> {
    let cw = exact_sheets_wave(p)?;
    let t = p.wave_t_max;
    let (fronts, source_err, corner_err) = cube_fronts(p, 2)?;
    check(
        out,
        0,
        "source_front_distance_error",
        source_err,
        0.0,
        "unfolded distance |(2 − z, s)| or |(2 − |s|, 2 − z)|",
    );
    check(out, 0, "corner_front_distance_error", corner_err, 0.0, "√2 + |x − c|: the corner's circle of radius t − √2");
    let (heights, key) = height_key(&cw.tex);
    let atlas = &cw.tex.atlas;
    let height_at = |x: DVec3| texel_at(&cw.s, &cw.tex, x).map_or(f64::NAN, |k| f64::from(heights[k]));
    // Points inside triangles (the mesh lines are at multiples of 1/4).
    let off = DVec3::new(1.0, 0.06, 0.43);
    let behind = DVec3::new(1.0, 0.93, 1.0 - 0.5 * (t - SQRT_2));
    check(out, 1, "stack_height_off_shadow", height_at(off), 1.0, "one sheet outside the corners' wedges");
    check(
        out,
        1,
        "stack_height_behind_corner",
        height_at(behind),
        3.0,
        "θ = 3π/2: the continuations on both sides overlap in the wedge K = π/2 (2), plus the corner's sheet (1)",
    );
    let (mut compared, mut mismatched, mut sector, mut three_in_sector) = (0usize, 0usize, 0usize, 0usize);
    let (mut sources, mut sum) = (0usize, 0usize);
    // Near a corner the two continuations' images are √2ρ apart (ρ the distance from the corner):
    // within ~2.4δ their (α, t) fall inside the merge radius 2δ of the texel criterion and they
    // share one abstract texel; such texels are left out of the comparison.
    let near = 3.0 * atlas.delta;
    for (k, stack) in cw.tex.stacks.iter().enumerate() {
        let Some(x) = texel_centre(&cw.s, &cw.tex, k) else { continue };
        sources += stack.iter().filter(|a| a.origin == 0).count();
        sum += stack.len();
        let Some(h) = exact_height(x, t) else { continue };
        if h == 3 {
            sector += 1;
            three_in_sector += usize::from(stack.len() == 3);
        }
        // A texel whose square (half diagonal δ/√2) lies inside one region of constant height.
        if height_boundary_distance(x, t, near) > atlas.delta / SQRT_2 {
            compared += 1;
            mismatched += usize::from(stack.len() != h);
        }
    }
    let what = format!("exact heights by unfolding at the {compared} texels farther than δ/√2 from region borders");
    check(out, 1, "height_mismatches", mismatched as f64, 0.0, &what);
    check(
        out,
        1,
        "three_sheet_fraction_of_sector",
        three_in_sector as f64 / sector as f64,
        1.0,
        "texels of height 3 among the texels centred in the exact sectors (√2 + |x − c| ≤ T)",
    );
    // Texel counts as areas: the share of all base texels times the cube's area 24 (the atlas'
    // texels cover each triangle only up to its lattice error, 4 % short in total).
    let base = atlas.base_texel_count() as f64;
    check(
        out,
        1,
        "source_sheet_area",
        24.0 * sources as f64 / base,
        PI * t * t,
        "exp_p maps the disk of radius T isometrically onto the source's sheets: πT²",
    );
    let by_height: usize = heights_histogram(&heights, &atlas.owner).iter().enumerate().map(|(h, n)| h * n).sum();
    check(out, 1, "heights_identity", sum as f64, by_height as f64, "Σ_texels height = Σ_h h·#(texels of height h)");
    let opts = options(p.size);
    let camera = Camera::orbit(&near_corner(&cw.surface, 1.2), 45.0, 25.0, 4.0, 40.0);
    let mesh = render_mesh(&cw.surface);
    let left = draw_scene(&Scene::new(&mesh).curves(&fronts), &camera, &opts);
    let rgba = render(&cw.surface.positions, cw.surface.mesh.faces(), &camera, &opts, |f, b| {
        key.map.at(key.t(f64::from(heights[atlas.texel(f, cw.s.chart_point(f, b))])))
    });
    let panels = [
        Panel { image: left, caption: "fronts".into() },
        Panel { image: Image { width: opts.width, height: opts.height, rgba }, caption: "stack heights".into() },
    ];
    Ok(compose(&panels, 2, Some("Figure 2.14: layers at a vertex"), Some(&key), BACKGROUND))
}

/// Figure 2.16: the cube wave branching at the corner (1, 1, 1), a conjugate point (left: fronts,
/// the base texel marked), and that base texel's stack of abstract texels (α, t) (right).
pub(super) fn texel_stack(p: &PointWave, out: &mut PointOutput) -> Result<Image, KindError> {
    let cw = exact_sheets_wave(p)?;
    let delta = cw.tex.atlas.delta;
    // Behind the corner c = (1, 1, 1) on the face x = 1, inside a triangle, 0.25 from the wedge
    // line and 0.72 from c: covered by all three sheets.
    let q = DVec3::new(1.0, 0.7, 0.35);
    let missing = || KindError(format!("no base texel at {q}"));
    let k = texel_at(&cw.s, &cw.tex, q).ok_or_else(missing)?;
    let m = texel_centre(&cw.s, &cw.tex, k).ok_or_else(missing)?;
    let stack = cw.tex.stacks[k].clone();
    check(out, 1, "stack_entries", stack.len() as f64, 3.0, "behind the corner: two source continuations + its sheet");
    let sheets = cube_sheets(m).unwrap_or_default();
    let exact = |want: fn(&Sheet) -> bool| sheets.iter().find(|(sh, _)| want(sh)).map_or(f64::NAN, |&(_, d)| d);
    let (direct, around, corner) =
        (exact(|sh| *sh == Sheet::Direct), exact(|sh| *sh == Sheet::Around(1)), exact(|sh| *sh == Sheet::Corner(1)));
    // Each hit of the texel lies in its square, within δ/√2 of its centre m; distances are
    // 1-Lipschitz, so every mean t̄ is within δ/√2 of the exact distance at m.
    let nearest = |d: f64, corner_sheet: bool| {
        let of_sheet = stack.iter().filter(|a| (a.origin > 0) == corner_sheet);
        of_sheet.min_by(|a, b| (a.t - d).abs().total_cmp(&(b.t - d).abs())).copied()
    };
    let (e_direct, e_around, e_corner) = (nearest(direct, false), nearest(around, false), nearest(corner, true));
    let t_of = |e: Option<geom::waves::AbstractTexel>| e.map_or(f64::NAN, |a| a.t);
    check(
        out,
        1,
        "t_direct",
        t_of(e_direct),
        direct,
        "|(2 − z, s)| at the texel centre (straight across the top edge)",
    );
    check(out, 1, "t_around", t_of(e_around), around, "|(2 − s, 2 − z)| at the texel centre (via the face y = 1)");
    check(out, 1, "t_corner", t_of(e_corner), corner, "√2 + |m − c| (the corner's sheet)");
    // α of the source's sheets: the initial directions at p, i.e. the directions of the unfolded
    // images (2 − z)X + sY and (2 − s)X + (2 − z)Y of m in the top face (counter-clockwise from Z).
    let (dx, ax) = (DVec2::new(2.0 - m.z, m.y), DVec2::new(2.0 - m.y, 2.0 - m.z));
    let turn = |a: f64| (a + PI).rem_euclid(TAU) - PI;
    let alpha_of = |e: Option<geom::waves::AbstractTexel>| e.map_or(f64::NAN, |a| a.alpha);
    check(
        out,
        1,
        "alpha_around_minus_direct",
        turn(alpha_of(e_around) - alpha_of(e_direct)),
        dx.angle_to(ax),
        "angle between the two unfolded images of the texel centre seen from p",
    );
    // α of the corner's sheet: the angle coordinate at c. From the back direction (towards p,
    // bisecting the top face's corner) the faces x = 1 and y = 1 follow counter-clockwise, seen
    // from outside, over [π/4, 3π/4] and [3π/4, 5π/4]: m at angle β from the vertical edge −Z
    // in the face x = 1 lies at 3π/4 − β.
    let c = DVec3::ONE;
    let beta = (-DVec3::Z).angle_between(m - c);
    let from_back = e_corner
        .and_then(|e| cw.wave.branches.iter().find(|b| b.origin == e.origin).map(|b| (e, b)))
        .map_or(f64::NAN, |(e, b)| (e.alpha - b.back).rem_euclid(cw.s.total_angle(b.vertex)));
    check(out, 1, "alpha_corner_from_back", from_back, 0.75 * PI - beta, "3π/4 − β in the cone of angle 3π/2 at c");
    let (mut curves, source_err, corner_err) = cube_fronts(p, 2)?;
    let what = "every drawn particle at its sheet's exact distance (as fig. 2.14)";
    check(out, 0, "front_distance_error", source_err.max(corner_err), 0.0, what);
    let r = 1.5 * delta;
    let marker = [DVec3::new(0.0, -r, -r), DVec3::new(0.0, r, -r), DVec3::new(0.0, r, r), DVec3::new(0.0, -r, r)];
    curves.push(Polyline { width: 2.5, closed: true, ..Polyline::new(marker.map(|d| m + d).to_vec(), [0.0; 3]) });
    let mesh = render_mesh(&cw.surface);
    let camera = Camera::orbit(&cw.surface.positions, 35.0, 30.0, 3.2, 40.0);
    let left = draw_scene(&Scene::new(&mesh).curves(&curves), &camera, &options(p.size));
    let panels = [
        Panel { image: left, caption: "branching at a corner".into() },
        Panel { image: stack_picture(p.size, &stack), caption: "one texel's stack".into() },
    ];
    let key = ScalarField::categories(
        "sheets",
        &[
            ("of the source", SHORTEST),
            ("of the corner", STRAIGHTEST),
            ("base texel", SURFACE_GREY),
            ("texel of (b)", [0.0; 3]),
        ],
    );
    Ok(compose(&panels, 2, Some("Figure 2.16: a stack of texels"), Some(&key), BACKGROUND))
}

/// The stack of abstract texels over one base texel as squares stacked over the (grey) base
/// texel, bottom to top in the order the wave reached them, each labelled with its (ᾱ, t̄);
/// the source's sheets blue, a corner's sheet crimson.
fn stack_picture(size: u32, stack: &[geom::waves::AbstractTexel]) -> Image {
    let mut img = Image::new(size, size, BACKGROUND);
    let a = size / 6;
    // Labels at the size of the figure's captions (2.6 % of the panel).
    let (x0, label) = (size as i64 / 16, (size * 3 / 100).max(9));
    let text_x = x0 + a as i64 + 2 * stack.len() as i64 + 8;
    let step = a as i64 * 5 / 4;
    let base_y = size as i64 - step - size as i64 / 16;
    let ink = [20, 20, 20, 255];
    img.fill_rect(x0, base_y, a, a, rgba8(SURFACE_GREY));
    draw_text(&mut img, text_x, base_y + a as i64 / 4, "base texel", label, ink);
    for (i, e) in stack.iter().enumerate() {
        let y = base_y - (i as i64 + 1) * step;
        let colour = if e.origin > 0 { STRAIGHTEST } else { SHORTEST };
        img.fill_rect(x0 + (i as i64 + 1) * 2, y, a, a, rgba8(colour));
        let text = format!("({:.3}, {:.3})", e.alpha, e.t);
        draw_text(&mut img, text_x, y + a as i64 / 4, &text, label, ink);
    }
    draw_text(&mut img, x0, size as i64 / 24, "(α, t) per layer", label, ink);
    img
}
