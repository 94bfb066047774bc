//! Figures 1.2 and 2.3: vertex angles on the genus-2 voxel pretzel (geom's `surfaces::pretzel`,
//! unsmoothed: a 5 × 3 × 1 slab of unit cubes with two holes, every face angle a multiple of
//! π/4), drawn from the computed mesh with the quantities labelled:
//!
//! - 1.2 (Defs. 17–18): every vertex coloured by the sign of its angle excess K = 2π − θ
//!   (spherical > 0, Euclidean = 0, hyperbolic < 0), and the stars of one vertex of each kind
//!   unfolded isometrically into the plane — face by face at their 3-D edge lengths and angles —
//!   each face labelled with its angle θ_i: the spherical star leaves a gap 2π − θ, the Euclidean
//!   one closes, the hyperbolic one covers a sector θ − 2π twice (drawn darker, on top).
//! - 2.3 (Def. 34): the straightest geodesic through each of the three vertices (geom's
//!   `straightest_geodesic`, aimed at the vertex over a face), on the surface and in the
//!   unfolded star, with its left and right curve angles θ_l, θ_r as bands and labels.
//!
//! `data` rows, 1.2: panel 0 `gauss_bonnet` (Σ K against 2πχ), `euler_characteristic` (against
//! 2 − 2g = −2), `spherical_vertices` (against the slab's 8 convex corners),
//! `hyperbolic_vertices` (against the 2 × 4 × 2 hole corners at top and bottom, θ = 5π/2 each),
//! `euclidean_max_excess` (max |K| at the others, against 0); panels 1–3 (spherical, Euclidean,
//! hyperbolic star) `theta` (the 3-D face-angle sum against 3π/2, 2π, 5π/2: three, four, five
//! right angles), `excess` (geom's K from edge lengths against 2π − θ exact),
//! `chart_angle_offset` (the unfolding's angle coordinates against geom's `FaceCharts` ones,
//! 0) and `unfolding_isometry` (max change of an outer edge length, 0). 2.3: per panel 0–2
//! `theta_l_minus_theta_r` (against 0, Def. 34), `theta_l` (measured from the traced 3-D points
//! against θ/2 exact) and `trace_angle_offset` (against the trace's own vertex event, 0).

use std::f64::consts::{PI, TAU};

use glam::DVec3;

use geom::geodesics::{straightest_geodesic, FaceCharts, TangentVector, TraceEvent};
use geom::mesh::VertexId;
use geom::surfaces::pretzel;
use geom::Surface;

use super::common::{check, locate, mark_points, nearest_vertex, options, panel_size, BACKGROUND, STRAIGHTEST};
use super::diagrams::{category_key, pi_fraction, Diagram};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Camera, Canvas, Image, Panel};

params! {
    /// Parameters of Figs. 1.2 and 2.3.
    pub struct VertexStars {
        /// Panel width and height in pixels.
        size: u32 = 620,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Squares per unit cube edge of the voxel pretzel (even: the face centres are vertices).
        subdivision: usize = 2,
    }
}

impl VertexStars {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("subdivision", self.subdivision, 2..=8)?;
        if !self.subdivision.is_multiple_of(2) {
            return Err(Rejection::new("subdivision", "must be even (the Euclidean vertex is a face centre)"));
        }
        Ok(())
    }
}

const SPHERICAL: [f32; 3] = [0.85, 0.25, 0.2];
const EUCLIDEAN: [f32; 3] = [0.3, 0.65, 0.35];
const HYPERBOLIC: [f32; 3] = [0.2, 0.4, 0.85];
const SURFACE: [f32; 3] = [0.85, 0.86, 0.88];
const EDGE: [f32; 3] = [0.25, 0.25, 0.3];
const LEFT: [f32; 3] = [0.95, 0.6, 0.1];
const RIGHT: [f32; 3] = [0.55, 0.3, 0.75];
/// |K| below this is Euclidean: every face angle is a multiple of π/4 up to rounding (~1e-15).
const FLAT: f64 = 1e-9;

/// The pretzel, its charts, and one spherical, Euclidean and hyperbolic vertex with the unit
/// direction (in the top face) from which a curve approaches it.
struct Pretzel {
    surface: Surface,
    s: FaceCharts,
    /// (vertex, approach direction, exact θ, name) of the spherical, Euclidean, hyperbolic vertex.
    picks: [(VertexId, DVec3, f64, &'static str); 3],
    h: f64,
}

impl Pretzel {
    fn new(p: &VertexStars) -> Result<Pretzel, KindError> {
        let surface = pretzel(1.0, p.subdivision, 0)?;
        let s = FaceCharts::new(&surface)?;
        // Voxel coordinates shifted as in `pretzel`: the slab is [0, 5] × [0, 3] × [0, 1] − (2.5, 1.5, 0.5).
        let at = |x: f64, y: f64| nearest_vertex(&surface, DVec3::new(x - 2.5, y - 1.5, 0.5));
        let dir = |deg: f64| DVec3::new(deg.to_radians().cos(), deg.to_radians().sin(), 0.0);
        // Approach angles inside the top face's sector at each vertex, off the mesh's diagonals.
        let picks = [
            (at(0.0, 0.0), dir(30.0), 1.5 * PI, "p_s"),
            (at(0.5, 0.5), dir(20.0), TAU, "p_e"),
            (at(1.0, 1.0), dir(200.0), 2.5 * PI, "p_h"),
        ];
        Ok(Pretzel { surface, s, picks, h: 1.0 / p.subdivision as f64 })
    }

    fn position(&self, v: VertexId) -> DVec3 {
        self.surface.positions[v]
    }
}

/// The star of v unfolded: per face around v (counter-clockwise) the outer vertices w, u, the
/// angle coordinate of w and the face angle at v, all from the 3-D positions.
struct Star {
    v: VertexId,
    faces: Vec<(VertexId, VertexId, f64, f64)>,
    theta: f64,
}

impl Star {
    fn new(z: &Pretzel, v: VertexId) -> Star {
        let (s, p) = (&z.s, &z.surface.positions);
        let mut phi = 0.0;
        let mut faces = Vec::new();
        for h in s.fan(v) {
            let (w, u) = (s.mesh.head(h), s.mesh.head(s.mesh.next(h)));
            let a = (p[w] - p[v]).angle_between(p[u] - p[v]);
            faces.push((w, u, phi, a));
            phi += a;
        }
        Star { v, faces, theta: phi }
    }

    /// Plane point at distance r and angle coordinate φ from the unfolded vertex (at the origin).
    fn plane(r: f64, phi: f64, lift: f64) -> DVec3 {
        DVec3::new(r * phi.cos(), r * phi.sin(), lift)
    }

    /// The unfolded faces [0, w′, u′] with their angle ranges.
    fn unfolded(&self, z: &Pretzel) -> Vec<([DVec3; 3], f64, f64)> {
        let p = &z.surface.positions;
        let len = |a: VertexId| p[a].distance(p[self.v]);
        self.faces
            .iter()
            .map(|&(w, u, phi, a)| {
                ([DVec3::ZERO, Star::plane(len(w), phi, 0.0), Star::plane(len(u), phi + a, 0.0)], phi, a)
            })
            .collect()
    }

    /// Angle coordinate of a point q of the star (in one of its faces), from the 3-D positions.
    fn angle_of(&self, z: &Pretzel, q: DVec3) -> Option<f64> {
        let p = &z.surface.positions;
        let c = p[self.v];
        self.faces.iter().find_map(|&(w, u, phi, a)| {
            let (ew, eu, d) = (p[w] - c, p[u] - c, q - c);
            let n = ew.cross(eu).normalize();
            let planar = d.dot(n).abs() <= 1e-9 * z.h;
            let inside = ew.cross(d).dot(n) >= -1e-9 * z.h && d.cross(eu).dot(n) >= -1e-9 * z.h;
            (planar && inside).then(|| phi + ew.angle_between(d).min(a))
        })
    }
}

/// The colour of an angle excess's class.
fn class_colour(k: f64) -> [f32; 3] {
    if k > FLAT {
        SPHERICAL
    } else if k < -FLAT {
        HYPERBOLIC
    } else {
        EUCLIDEAN
    }
}

fn tint(c: [f32; 3], t: f32) -> [f32; 3] {
    c.map(|x| x + (1.0 - x) * t)
}

/// The pretzel with every vertex's neighbourhood coloured by its class and `marks` named.
fn pretzel_panel(z: &Pretzel, size: u32, curves: &[Vec<DVec3>], caption: String) -> Panel {
    let (pos, faces) = (&z.surface.positions, z.surface.mesh.faces());
    let camera = Camera::orbit(pos, -62.0, 38.0, 3.9, 30.0);
    let opts = options(size);
    let mut c = Canvas::new(&camera, &opts);
    let excess: Vec<f64> = (0..pos.len()).map(|v| z.s.angle_excess(v)).collect();
    let radius = 0.2 * z.h;
    c.triangles(pos, faces, |f, b| {
        let t = faces[f];
        let q = b[0] * pos[t[0]] + b[1] * pos[t[1]] + b[2] * pos[t[2]];
        let k = (0..3).min_by(|&i, &j| q.distance(pos[t[i]]).total_cmp(&q.distance(pos[t[j]]))).unwrap_or(0);
        if q.distance(pos[t[k]]) < radius {
            class_colour(excess[t[k]])
        } else {
            SURFACE
        }
    });
    for f in faces {
        for k in 0..3 {
            c.segment(pos[f[k]], pos[f[(k + 1) % 3]], EDGE, 0.5, 2e-3);
        }
    }
    for curve in curves {
        for w in curve.windows(2) {
            c.segment(w[0], w[1], STRAIGHTEST, 3.5, 2e-3);
        }
    }
    let mut image = c.finish();
    let marks: Vec<(DVec3, &str)> = z.picks.iter().map(|&(v, _, _, name)| (z.position(v), name)).collect();
    mark_points(&mut image, &camera, &opts, &marks);
    Panel { image, caption }
}

/// The unfolded star, faces beyond one turn drawn darker on top (the multiple covering); with
/// `labelled`, each face's angle written in it (those of the second turn farther out) and the
/// gap of a spherical star marked.
fn star_diagram(z: &Pretzel, star: &Star, colour: [f32; 3], labelled: bool) -> Diagram {
    let mut d = Diagram::default();
    let unfolded = star.unfolded(z);
    let r = unfolded.iter().flat_map(|(t, _, _)| [t[1].length(), t[2].length()]).fold(0.0, f64::max);
    for (k, (t, phi, a)) in unfolded.iter().enumerate() {
        let twice = phi + a > TAU + FLAT;
        let lift = if twice { 0.01 * r } else { 0.0 };
        let t = t.map(|q| q + DVec3::new(0.0, 0.0, lift));
        let fill = if twice { tint(colour, 0.15) } else { tint(colour, if k % 2 == 0 { 0.6 } else { 0.72 }) };
        d.triangles.push((t, fill));
        d.outline(t, EDGE, 1.0);
        if labelled {
            let at = if twice { 0.68 } else { 0.4 } * t[1].length().min(t[2].length());
            d.labels.push((Star::plane(at, phi + 0.5 * a, 2.0 * lift), pi_fraction(*a)));
        }
    }
    if labelled && star.theta < TAU - FLAT {
        // The gap 2π − θ between the first and the last unfolded edge.
        d.band(DVec3::ZERO, (0.58 * r, 0.62 * r), (star.theta, TAU), [0.3, 0.3, 0.3]);
        let gap = format!("2\\pi − \\theta = {}", pi_fraction(TAU - star.theta));
        d.labels.push((Star::plane(0.5 * r, 0.5 * (star.theta + TAU), 0.0), gap));
    }
    d.dots.push((DVec3::new(0.0, 0.0, 0.02 * r), [0.05, 0.05, 0.05]));
    d
}

/// Figure 1.2.
pub(super) fn vertex_classes(p: &VertexStars, out: &mut PointOutput) -> Result<Image, KindError> {
    let z = Pretzel::new(p)?;
    let n = z.surface.positions.len();
    let excess: Vec<f64> = (0..n).map(|v| z.s.angle_excess(v)).collect();
    let chi = z.surface.mesh.euler_characteristic() as f64;
    check(out, 0, "gauss_bonnet", excess.iter().sum(), TAU * chi, "polyhedral Gauss–Bonnet: Σ K = 2πχ");
    check(out, 0, "euler_characteristic", chi, -2.0, "genus 2: χ = 2 − 2g");
    let count = |f: &dyn Fn(f64) -> bool| excess.iter().filter(|&&k| f(k)).count() as f64;
    check(out, 0, "spherical_vertices", count(&|k| k > FLAT), 8.0, "the slab's 8 convex corners (θ = 3π/2)");
    check(out, 0, "hyperbolic_vertices", count(&|k| k < -FLAT), 16.0, "4 corners per hole, top and bottom (θ = 5π/2)");
    let flat = excess.iter().filter(|k| k.abs() <= FLAT).fold(0.0, |m: f64, k| m.max(k.abs()));
    check(out, 0, "euclidean_max_excess", flat, 0.0, "four right angles or two straight ones");
    let mut panels = vec![pretzel_panel(&z, p.size, &[], "vertices by angle excess K = 2\\pi − \\theta".into())];
    let kinds = ["spherical", "Euclidean", "hyperbolic"];
    for (k, &(v, _, exact, _)) in z.picks.iter().enumerate() {
        let star = Star::new(&z, v);
        check(out, k + 1, "theta", star.theta, exact, "three, four, five right angles of the cubes");
        check(out, k + 1, "excess", z.s.angle_excess(v), TAU - exact, "Def. 19: K = 2π − θ");
        let charts = star.faces.iter().zip(z.s.fan(v)).map(|(f, h)| (f.2 - z.s.halfedge_angle(h)).abs());
        check(out, k + 1, "chart_angle_offset", charts.fold(0.0, f64::max), 0.0, "geom's face charts (edge lengths)");
        let pos = &z.surface.positions;
        let iso = star
            .unfolded(&z)
            .iter()
            .zip(&star.faces)
            .map(|(t, &(w, u, _, _))| (t.0[1].distance(t.0[2]) - pos[w].distance(pos[u])).abs())
            .fold(0.0, f64::max);
        check(out, k + 1, "unfolding_isometry", iso, 0.0, "the unfolding keeps the edge lengths");
        let colour = class_colour(TAU - exact);
        let d = star_diagram(&z, &star, colour, true);
        let caption =
            format!("{}: \\theta = {}, K = {}", kinds[k], pi_fraction(star.theta), pi_fraction(z.s.angle_excess(v)));
        panels.push(Panel { image: d.top_view(p.size, &[]), caption });
    }
    panels.push(category_key(
        &[
            (SPHERICAL, "spherical: K > 0"),
            (EUCLIDEAN, "Euclidean: K = 0"),
            (HYPERBOLIC, "hyperbolic: K < 0"),
            (tint(HYPERBOLIC, 0.15), "covered twice"),
            ([0.3, 0.3, 0.3], "gap 2\\pi − \\theta"),
        ],
        p.size,
    ));
    let title =
        "Figure 1.2: vertices by angle excess 2\\pi − \\theta, and their stars unfolded (face angles \\theta_i)";
    Ok(compose(&panels, 3, Some(title), None, BACKGROUND))
}

/// The band of angle coordinates [a, a + len] of a star of total angle θ (coordinates taken mod
/// θ, so a band across the coordinate origin continues at 0: it never covers a spherical gap).
fn star_band(d: &mut Diagram, theta: f64, lift: f64, radii: (f64, f64), (a, len): (f64, f64), colour: [f32; 3]) {
    let centre = DVec3::new(0.0, 0.0, lift);
    let a = a.rem_euclid(theta);
    if a + len <= theta {
        d.band(centre, radii, (a, a + len), colour);
    } else {
        d.band(centre, radii, (a, theta), colour);
        d.band(centre, radii, (0.0, a + len - theta), colour);
    }
}

/// Figure 2.3.
pub(super) fn curve_angles(p: &VertexStars, out: &mut PointOutput) -> Result<Image, KindError> {
    let z = Pretzel::new(p)?;
    // The curve starts 0.6 cube edges before the vertex, in the top face, and runs as far on.
    let reach = 0.6;
    let mut panels = Vec::new();
    let mut curves = Vec::new();
    for (k, &(v, u, exact, name)) in z.picks.iter().enumerate() {
        let x = z.position(v) + reach * u;
        let point = locate(&z.s, x).ok_or_else(|| KindError(format!("no face contains the start point {x}")))?;
        let start = TangentVector::from_ambient(&z.s, point, -u);
        let tr = straightest_geodesic(&z.s, &start, 2.0 * reach)?;
        let pts = tr.ambient_points(&z.s);
        let star = Star::new(&z, v);
        // The points next to the vertex: where the curve crosses the link of its star.
        let at = pts.iter().position(|q| q.distance(z.position(v)) < 1e-9 * z.h);
        let at = at.filter(|&i| i > 0 && i + 1 < pts.len());
        let at = at.ok_or_else(|| KindError(format!("the curve aimed at {name} missed it")))?;
        let (first, last) = (pts[at - 1], pts[at + 1]);
        let (back, outgoing) = match (star.angle_of(&z, first), star.angle_of(&z, last)) {
            (Some(b), Some(o)) => (b, o),
            _ => return Err(KindError(format!("the curve through {name} leaves the vertex star"))),
        };
        // Walking along the curve, the left side is counter-clockwise from the outgoing
        // direction to the incoming one (the surface is oriented outward).
        let left = (back - outgoing).rem_euclid(star.theta);
        let right = star.theta - left;
        let event = tr.events.iter().find_map(|e| match *e {
            TraceEvent::ThroughVertex { vertex, back_angle, out_angle, .. } if vertex == v => {
                Some((back_angle - out_angle).rem_euclid(z.s.total_angle(v)))
            }
            _ => None,
        });
        let event = event.ok_or_else(|| KindError(format!("the curve aimed at {name} missed it")))?;
        check(out, k, "theta_l_minus_theta_r", left - right, 0.0, "Def. 34: straightest means θ_l = θ_r");
        check(out, k, "theta_l", left, 0.5 * exact, "θ_l = θ/2 with θ three, four, five right angles");
        check(out, k, "trace_angle_offset", (left - event).abs(), 0.0, "the trace's own vertex event");
        curves.push(pts);
        let mut d = star_diagram(&z, &star, tint(class_colour(TAU - exact), 0.5), false);
        let r = star.unfolded(&z).iter().flat_map(|(t, _, _)| [t[1].length(), t[2].length()]).fold(0.0, f64::max);
        let lift = 0.03 * r;
        star_band(&mut d, star.theta, lift, (0.3 * r, 0.4 * r), (outgoing, left), LEFT);
        star_band(&mut d, star.theta, lift, (0.5 * r, 0.6 * r), (back, right), RIGHT);
        for phi in [back, outgoing] {
            d.lines.push((DVec3::new(0.0, 0.0, 2.0 * lift), Star::plane(r, phi, 2.0 * lift), STRAIGHTEST, 3.0));
        }
        let label_l = format!("\\theta_l = {}", pi_fraction(left));
        let label_r = format!("\\theta_r = {}", pi_fraction(right));
        // Each label at the middle of its band (angle coordinates mod θ, as the bands).
        let middle = |a: f64, len: f64| (a + 0.5 * len).rem_euclid(star.theta);
        d.labels.push((Star::plane(1.15 * r, middle(outgoing, left), 3.0 * lift), label_l));
        d.labels.push((Star::plane(1.15 * r, middle(back, right), 3.0 * lift), label_r));
        let frame = [Star::plane(1.35 * r, 0.0, 0.0), Star::plane(1.35 * r, PI, 0.0)];
        let frame = [frame[0], frame[1], DVec3::new(0.0, 1.35 * r, 0.0), DVec3::new(0.0, -1.35 * r, 0.0)];
        let caption = format!("{name}: \\theta = {} = \\theta_l + \\theta_r", pi_fraction(star.theta));
        panels.push(Panel { image: d.top_view(p.size, &frame), caption });
    }
    panels.insert(0, pretzel_panel(&z, p.size, &curves, "straightest geodesics through p_s, p_e, p_h".into()));
    panels.push(category_key(
        &[(STRAIGHTEST, "straightest geodesic"), (LEFT, "left angle \\theta_l"), (RIGHT, "right angle \\theta_r")],
        p.size,
    ));
    let title = "Figure 2.3: left and right curve angles \\theta_l, \\theta_r with \\theta_l + \\theta_r = \\theta";
    Ok(compose(&panels, 3, Some(title), None, BACKGROUND))
}
