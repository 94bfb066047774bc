//! Discrete straightest geodesics (thesis Def. 34) as solutions of the discrete initial value
//! problem (Thm 36).
//!
//! Inside a face the geodesic is a straight chart segment. Across an edge the two faces are
//! unfolded into one plane ([`FaceCharts::unfold_direction`]), so the curve angles on both sides
//! agree. At an interior vertex with total angle θ the curve leaves along the angle coordinate
//! φ_out = φ_back + θ/2 (mod θ), where φ_back is the direction pointing back along the incoming
//! curve: then the left and right curve angles are θ_l = θ_r = θ/2, for spherical (θ < 2π),
//! Euclidean and hyperbolic (θ > 2π) vertices alike. The curve extends until its length is used
//! up or it reaches the boundary (an edge or a vertex of ∂M_h), where it stops with that reason.

use glam::{DVec2, DVec3};

use super::{Direction, FaceCharts, SurfacePoint, TangentVector};
use crate::error::{require_positive, GeomError, Result};
use crate::mesh::{FaceId, HalfedgeId, VertexId};

/// Relative edge parameter below which an edge hit is snapped to the edge's end vertex. A ray
/// that meets an edge within 1e-11 of its length from a vertex is treated as passing through the
/// vertex; this moves the curve by at most 1e-11 edge lengths.
pub const VERTEX_SNAP: f64 = 1e-11;

/// Why a trace ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StopReason {
    /// The requested length was reached.
    LengthReached,
    /// The curve reached the boundary edge of `halfedge` (Thm 36: it extends to the boundary).
    BoundaryEdge {
        /// The boundary half-edge hit.
        halfedge: HalfedgeId,
    },
    /// The curve reached a boundary vertex.
    BoundaryVertex {
        /// The vertex hit.
        vertex: VertexId,
    },
    /// The curve reached the vertex it was asked to stop at ([`TraceOptions::stop_at_vertex`]).
    TargetVertex {
        /// The vertex reached.
        vertex: VertexId,
    },
    /// [`TraceOptions::max_steps`] face steps were taken.
    StepLimit,
}

/// Something that happened along a trace (recorded only with [`TraceOptions::record`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TraceEvent {
    /// The curve crossed `halfedge` from its face into the twin's face at edge parameter `t`
    /// (from the tail) and arclength `s`.
    CrossEdge {
        /// Half-edge crossed (of the face left behind).
        halfedge: HalfedgeId,
        /// Edge parameter from the tail.
        t: f64,
        /// Arclength.
        s: f64,
    },
    /// The curve passed through an interior vertex: `back_angle` is the angle coordinate of the
    /// direction back along the incoming curve, `out_angle` = back_angle + θ/2 (mod θ).
    ThroughVertex {
        /// Vertex.
        vertex: VertexId,
        /// Angle coordinate pointing back along the incoming curve.
        back_angle: f64,
        /// Angle coordinate of the outgoing curve.
        out_angle: f64,
        /// Arclength.
        s: f64,
    },
    /// The curve stopped at a vertex (boundary or target); `back_angle` as above.
    ArriveVertex {
        /// Vertex.
        vertex: VertexId,
        /// Angle coordinate pointing back along the incoming curve.
        back_angle: f64,
        /// Arclength.
        s: f64,
    },
}

/// Options of [`trace`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceOptions {
    /// Record points, per-face segments and events (off for throughput).
    pub record: bool,
    /// Stop when the curve passes through this vertex.
    pub stop_at_vertex: Option<VertexId>,
    /// Maximum number of face steps.
    pub max_steps: usize,
}

impl Default for TraceOptions {
    fn default() -> Self {
        TraceOptions { record: true, stop_at_vertex: None, max_steps: 50_000_000 }
    }
}

/// One straight piece of a trace inside one face, with the rigid map of that face's chart into
/// the developed plane of the trace (the chart of the first face, extended by unfolding across
/// edges and by continuing straight through vertices).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Face.
    pub face: FaceId,
    /// Start in the face's chart.
    pub a: DVec2,
    /// End in the face's chart.
    pub b: DVec2,
    /// Arclength at `a`.
    pub s0: f64,
    /// Rotation (unit complex number) of the chart → developed-plane map.
    pub rot: DVec2,
    /// Translation of the chart → developed-plane map.
    pub shift: DVec2,
}

impl Segment {
    /// Maps a chart point of this segment's face into the developed plane.
    pub fn develop(&self, p: DVec2) -> DVec2 {
        self.rot.rotate(p) + self.shift
    }
}

/// A traced straightest geodesic.
#[derive(Debug, Clone, PartialEq)]
pub struct GeodesicTrace {
    /// Start, every edge crossing and vertex, end (if recorded).
    pub points: Vec<SurfacePoint>,
    /// Straight pieces per face (if recorded); `segments[i]` joins `points[i]` and `points[i+1]`.
    pub segments: Vec<Segment>,
    /// Crossings and vertex passages (if recorded).
    pub events: Vec<TraceEvent>,
    /// Final point and direction (the straightest continuation at a vertex end).
    pub end: TangentVector,
    /// Face of the last piece and the end point and unit direction in its chart.
    pub end_chart: (FaceId, DVec2, DVec2),
    /// Arclength travelled.
    pub length: f64,
    /// Number of vertices passed through.
    pub vertices_passed: usize,
    /// Why the trace ended.
    pub stop: StopReason,
}

impl GeodesicTrace {
    /// The recorded points in ℝ³.
    pub fn ambient_points(&self, s: &FaceCharts) -> Vec<DVec3> {
        self.points.iter().map(|p| p.ambient(s)).collect()
    }
    /// End point in ℝ³.
    pub fn end_ambient(&self, s: &FaceCharts) -> DVec3 {
        self.end.point.ambient(s)
    }
    /// Distinct consecutive faces visited (if recorded).
    pub fn faces(&self) -> Vec<FaceId> {
        let mut f: Vec<FaceId> = self.segments.iter().map(|s| s.face).collect();
        f.dedup();
        f
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Loc {
    Interior,
    Edge(usize),
    Corner(usize),
}

struct State {
    face: FaceId,
    p: DVec2,
    d: DVec2,
    loc: Loc,
}

/// Traces the straightest geodesic γ with γ(0) = start point, γ'(0) = start direction (normalized)
/// for arclength `length` (Thm 36), recording points, segments and events.
pub fn straightest_geodesic(s: &FaceCharts, start: &TangentVector, length: f64) -> Result<GeodesicTrace> {
    trace(s, start, length, &TraceOptions::default())
}

/// [`straightest_geodesic`] with options.
pub fn trace(s: &FaceCharts, start: &TangentVector, length: f64, opts: &TraceOptions) -> Result<GeodesicTrace> {
    if !(length.is_finite() && length >= 0.0) {
        return Err(GeomError::InvalidParameter {
            name: "length",
            value: length.to_string(),
            reason: "must be a finite number ≥ 0".into(),
        });
    }
    start.validate(s)?;
    let mut out = GeodesicTrace {
        points: Vec::new(),
        segments: Vec::new(),
        events: Vec::new(),
        end: *start,
        end_chart: (0, DVec2::ZERO, DVec2::X),
        length: 0.0,
        vertices_passed: 0,
        stop: StopReason::LengthReached,
    };
    if opts.record {
        out.points.push(start.point);
    }
    let mut st = match initial_state(s, start) {
        Ok(st) => st,
        Err(stop) => {
            out.stop = stop;
            return Ok(out);
        }
    };
    let (mut rot, mut shift) = (DVec2::X, DVec2::ZERO);
    let mut travelled = 0.0;
    for _ in 0..opts.max_steps {
        let remaining = length - travelled;
        let (k, t_exit, u) = exit_edge(s, &st);
        if t_exit >= remaining {
            let end = st.p + remaining * st.d;
            if opts.record {
                out.segments.push(Segment { face: st.face, a: st.p, b: end, s0: travelled, rot, shift });
                out.points.push(SurfacePoint::from_chart(s, st.face, end));
            }
            finish_in_face(s, &mut out, st.face, end, st.d, length);
            return Ok(out);
        }
        let chart = s.chart(st.face);
        let hit = chart[k].lerp(chart[(k + 1) % 3], u);
        if opts.record {
            out.segments.push(Segment { face: st.face, a: st.p, b: hit, s0: travelled, rot, shift });
        }
        travelled += t_exit;
        let corner = if u < VERTEX_SNAP {
            Some(k)
        } else if u > 1.0 - VERTEX_SNAP {
            Some((k + 1) % 3)
        } else {
            None
        };
        let next = match corner {
            Some(c) => through_vertex(s, &st, c, travelled, opts, &mut out),
            None => across_edge(s, &st, k, u, hit, travelled, opts, &mut out),
        };
        match next {
            Ok(n) => {
                if opts.record {
                    // Chart → plane map of the new face: the new point/direction must land on the
                    // old ones (unfolding across an edge, straight continuation through a vertex).
                    let old_p = rot.rotate(corner.map_or(hit, |c| chart[c])) + shift;
                    let old_d = rot.rotate(st.d);
                    rot = old_d.rotate(DVec2::new(n.d.x, -n.d.y));
                    shift = old_p - rot.rotate(n.p);
                }
                st = n;
            }
            Err(stop) => {
                out.stop = stop;
                out.length = travelled;
                return Ok(out);
            }
        }
    }
    out.stop = StopReason::StepLimit;
    out.length = travelled;
    out.end_chart = (st.face, st.p, st.d);
    out.end = TangentVector {
        point: SurfacePoint::from_chart(s, st.face, st.p),
        direction: Direction::Face { face: st.face, dir: st.d },
    };
    Ok(out)
}

fn finish_in_face(s: &FaceCharts, out: &mut GeodesicTrace, face: FaceId, p: DVec2, d: DVec2, length: f64) {
    out.length = length;
    out.stop = StopReason::LengthReached;
    out.end_chart = (face, p, d);
    out.end =
        TangentVector { point: SurfacePoint::from_chart(s, face, p), direction: Direction::Face { face, dir: d } };
}

/// Converts a tangent vector into a chart state; a start on a boundary edge pointing outwards
/// stops at once.
fn initial_state(s: &FaceCharts, start: &TangentVector) -> std::result::Result<State, StopReason> {
    match (start.point, start.direction) {
        (SurfacePoint::Vertex(v), Direction::Vertex { angle }) => {
            let (h, psi) = s.sector(v, angle);
            let (face, c) = (s.mesh.he_face(h), s.mesh.he_corner(h));
            Ok(State { face, p: s.chart(face)[c], d: s.direction_in_sector(h, psi), loc: Loc::Corner(c) })
        }
        (SurfacePoint::Edge { halfedge, t }, Direction::Face { face, dir }) => {
            let (h, t) = if s.mesh.he_face(halfedge) == face {
                (halfedge, t)
            } else {
                (s.mesh.twin(halfedge).unwrap(), 1.0 - t)
            };
            let (i, chart) = (s.mesh.he_corner(h), s.chart(face));
            let p = chart[i].lerp(chart[(i + 1) % 3], t);
            let d = dir.normalize();
            let e = chart[(i + 1) % 3] - chart[i];
            if e.perp_dot(d) >= 0.0 {
                return Ok(State { face, p, d, loc: Loc::Edge(i) });
            }
            // Pointing out of `face`: continue in the neighbour (unfolded), or stop on the boundary.
            let twin = s.mesh.twin(h).ok_or(StopReason::BoundaryEdge { halfedge: h })?;
            let (g, j) = (s.mesh.he_face(twin), s.mesh.he_corner(twin));
            let cg = s.chart(g);
            Ok(State {
                face: g,
                p: cg[j].lerp(cg[(j + 1) % 3], 1.0 - t),
                d: s.unfold_direction(h, twin, d),
                loc: Loc::Edge(j),
            })
        }
        (SurfacePoint::Face { face, bary }, Direction::Face { dir, .. }) => {
            Ok(State { face, p: s.chart_point(face, bary), d: dir.normalize(), loc: Loc::Interior })
        }
        _ => unreachable!("validated"),
    }
}

/// The edge (local index k) through which the ray leaves the face, the ray parameter and the
/// edge parameter u of the exit point. Solves p + t d = a + u (b − a) with 2D cross products.
#[inline]
fn exit_edge(s: &FaceCharts, st: &State) -> (usize, f64, f64) {
    let chart = s.chart(st.face);
    let mut best = (usize::MAX, f64::INFINITY, 0.0);
    let mut fallback = (0usize, f64::NEG_INFINITY);
    for k in 0..3 {
        let excluded = match st.loc {
            Loc::Interior => false,
            Loc::Edge(i) => k == i,
            Loc::Corner(c) => k == c || k == (c + 2) % 3,
        };
        if excluded {
            continue;
        }
        let a = chart[k];
        let e = chart[(k + 1) % 3] - a;
        let den = st.d.perp_dot(e);
        if den > fallback.1 {
            fallback = (k, den);
        }
        if den <= 0.0 {
            continue;
        }
        let t = (a - st.p).perp_dot(e) / den;
        if t < best.1 {
            let u = (st.p - a).perp_dot(st.d) / -den;
            best = (k, t, u);
        }
    }
    if best.0 == usize::MAX {
        // Only possible for a direction numerically parallel to the remaining edges: leave
        // through the most outward-facing one at once.
        let k = fallback.0;
        let a = chart[k];
        let e = chart[(k + 1) % 3] - a;
        let u = ((st.p - a).dot(e) / e.length_squared()).clamp(0.0, 1.0);
        return (k, 0.0, u);
    }
    (best.0, best.1.max(0.0), best.2.clamp(0.0, 1.0))
}

#[allow(clippy::too_many_arguments)]
fn across_edge(
    s: &FaceCharts,
    st: &State,
    k: usize,
    u: f64,
    hit: DVec2,
    travelled: f64,
    opts: &TraceOptions,
    out: &mut GeodesicTrace,
) -> std::result::Result<State, StopReason> {
    let h = s.mesh.face_halfedge(st.face, k);
    let Some(twin) = s.mesh.twin(h) else {
        out.end_chart = (st.face, hit, st.d);
        out.end = TangentVector {
            point: SurfacePoint::Edge { halfedge: h, t: u },
            direction: Direction::Face { face: st.face, dir: st.d },
        };
        if opts.record {
            out.points.push(out.end.point);
        }
        return Err(StopReason::BoundaryEdge { halfedge: h });
    };
    if opts.record {
        out.events.push(TraceEvent::CrossEdge { halfedge: h, t: u, s: travelled });
        out.points.push(SurfacePoint::Edge { halfedge: h, t: u });
    }
    let (g, j) = (s.mesh.he_face(twin), s.mesh.he_corner(twin));
    let cg = s.chart(g);
    Ok(State {
        face: g,
        p: cg[j].lerp(cg[(j + 1) % 3], 1.0 - u),
        d: s.unfold_direction(h, twin, st.d),
        loc: Loc::Edge(j),
    })
}

/// Passes through the vertex at corner `c` of the current face with θ_l = θ_r = θ/2 (Def. 34).
fn through_vertex(
    s: &FaceCharts,
    st: &State,
    c: usize,
    travelled: f64,
    opts: &TraceOptions,
    out: &mut GeodesicTrace,
) -> std::result::Result<State, StopReason> {
    let v = s.mesh.face(st.face)[c];
    let h = s.mesh.face_halfedge(st.face, c);
    let back = s.angle_of_direction(h, -st.d);
    let theta = s.total_angle(v);
    if opts.record {
        out.points.push(SurfacePoint::Vertex(v));
    }
    let stop = if s.is_boundary_vertex(v) {
        Some(StopReason::BoundaryVertex { vertex: v })
    } else if opts.stop_at_vertex == Some(v) {
        Some(StopReason::TargetVertex { vertex: v })
    } else {
        None
    };
    if let Some(stop) = stop {
        if opts.record {
            out.events.push(TraceEvent::ArriveVertex { vertex: v, back_angle: back, s: travelled });
        }
        out.end_chart = (st.face, s.chart(st.face)[c], st.d);
        let cont = if s.is_boundary_vertex(v) { back } else { (back + 0.5 * theta).rem_euclid(theta) };
        out.end = TangentVector { point: SurfacePoint::Vertex(v), direction: Direction::Vertex { angle: cont } };
        return Err(stop);
    }
    let out_angle = (back + 0.5 * theta).rem_euclid(theta);
    out.vertices_passed += 1;
    if opts.record {
        out.events.push(TraceEvent::ThroughVertex { vertex: v, back_angle: back, out_angle, s: travelled });
    }
    let (h2, psi) = s.sector(v, out_angle);
    let (g, c2) = (s.mesh.he_face(h2), s.mesh.he_corner(h2));
    Ok(State { face: g, p: s.chart(g)[c2], d: s.direction_in_sector(h2, psi), loc: Loc::Corner(c2) })
}

/// The straightest geodesic segment from the base point of `initial` to `to`, found by shooting
/// with unfolding: trace a little beyond the expected length, develop the target into the plane
/// of the traced face strip (first face of the strip containing it), aim at it, repeat until the
/// aim no longer changes. If the target is not on the strip, the direction is corrected by the
/// ambient angle between the closest point of the trace and the target. Returns the initial
/// tangent vector and the trace; for a vertex target the trace stops exactly at the vertex.
pub fn straightest_segment_between(
    s: &FaceCharts,
    initial: &TangentVector,
    to: SurfacePoint,
    initial_length: f64,
) -> Result<(TangentVector, GeodesicTrace)> {
    require_positive("initial_length", initial_length)?;
    let target_vertex = match to {
        SurfacePoint::Vertex(v) => Some(v),
        _ => None,
    };
    let opts = TraceOptions { record: true, stop_at_vertex: target_vertex, ..TraceOptions::default() };
    let mut start = *initial;
    let mut length = initial_length;
    let q = to.ambient(s);
    for _it in 0..80 {
        let tr = trace(s, &start, 1.25 * length, &opts)?;
        if tr.segments.is_empty() {
            break;
        }
        let (_, p0, d0) = first_chart_direction(s, &start);
        let (turn, new_length) = match develop_target(s, &tr, to) {
            Some(target) => {
                let aim = target - p0;
                (d0.perp_dot(aim).atan2(d0.dot(aim)), aim.length())
            }
            None => ambient_correction(s, &tr, q),
        };
        start = rotate_tangent(s, &start, turn);
        let converged = turn.abs() < 1e-14 && (new_length - length).abs() < 1e-14 * (1.0 + length);
        length = new_length;
        if converged {
            let overshoot = if target_vertex.is_some() { 1.0 + 1e-6 } else { 1.0 };
            let fin = trace(s, &start, length * overshoot, &opts)?;
            let ok = match target_vertex {
                Some(v) => fin.stop == StopReason::TargetVertex { vertex: v },
                None => fin.end.point.ambient(s).distance(q) < 1e-9 * (1.0 + length),
            };
            if ok {
                return Ok((start, fin));
            }
        }
    }
    Err(GeomError::NotConverged {
        method: "straightest_segment_between",
        detail: "no convergence in 80 shots (the target may lie in the shadow of a hyperbolic vertex, where no \
                 straightest geodesic reaches it, Lemma 37.4)"
            .into(),
    })
}

/// Direction correction when the target is off the traced strip: the signed angle, seen from the
/// start, of the target relative to the closest point of the trace (ambient geometry), and a
/// length estimate.
fn ambient_correction(s: &FaceCharts, tr: &GeodesicTrace, q: DVec3) -> (f64, f64) {
    let mut best = (f64::INFINITY, 0usize, 0.0f64);
    for (i, seg) in tr.segments.iter().enumerate() {
        let (a, b) = (s.ambient(seg.face, seg.a), s.ambient(seg.face, seg.b));
        let ab = b - a;
        let t = if ab.length_squared() > 0.0 { ((q - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0) } else { 0.0 };
        let dist = (a + t * ab).distance(q);
        if dist < best.0 {
            best = (dist, i, t);
        }
    }
    let seg = &tr.segments[best.1];
    let (a, b) = (s.ambient(seg.face, seg.a), s.ambient(seg.face, seg.b));
    let closest = a.lerp(b, best.2);
    let arclength = seg.s0 + best.2 * seg.a.distance(seg.b);
    let dir = (b - a).normalize_or_zero();
    let [x, y, z] = s.mesh.face(seg.face).map(|v| s.positions[v]);
    let n = (y - x).cross(z - x).normalize_or_zero();
    let lateral = (q - closest).dot(n.cross(dir));
    let ahead = (q - closest).dot(dir);
    let reach = (arclength + ahead).max(1e-3 * (arclength + 1e-300));
    (lateral.atan2(reach), reach.hypot(lateral))
}

/// The initial chart (face, point, unit direction) of a tangent vector.
fn first_chart_direction(s: &FaceCharts, t: &TangentVector) -> (FaceId, DVec2, DVec2) {
    match initial_state(s, t) {
        Ok(st) => (st.face, st.p, st.d),
        Err(_) => (0, DVec2::ZERO, DVec2::X),
    }
}

/// Rotates a tangent vector by `angle` (counter-clockwise; at a vertex in the angle coordinate).
pub(crate) fn rotate_tangent(s: &FaceCharts, t: &TangentVector, angle: f64) -> TangentVector {
    let direction = match (t.point, t.direction) {
        (SurfacePoint::Vertex(v), Direction::Vertex { angle: a }) => {
            Direction::Vertex { angle: (a + angle).rem_euclid(s.total_angle(v)) }
        }
        (_, Direction::Face { face, dir }) => Direction::Face { face, dir: DVec2::from_angle(angle).rotate(dir) },
        (_, d) => d,
    };
    TangentVector { point: t.point, direction }
}

/// The target in the developed plane of the trace: from the first segment whose face contains it.
fn develop_target(s: &FaceCharts, tr: &GeodesicTrace, to: SurfacePoint) -> Option<DVec2> {
    for seg in tr.segments.iter() {
        let chart_point = match to {
            SurfacePoint::Vertex(v) => {
                let c = s.mesh.face(seg.face).iter().position(|&w| w == v)?;
                Some(s.chart(seg.face)[c])
            }
            SurfacePoint::Face { face, bary } if face == seg.face => Some(s.chart_point(face, bary)),
            SurfacePoint::Edge { halfedge, t } => {
                let h = if s.mesh.he_face(halfedge) == seg.face {
                    Some((halfedge, t))
                } else {
                    s.mesh.twin(halfedge).filter(|&tw| s.mesh.he_face(tw) == seg.face).map(|tw| (tw, 1.0 - t))
                };
                h.map(|(h, t)| {
                    let c = s.chart(seg.face);
                    c[s.mesh.he_corner(h)].lerp(c[(s.mesh.he_corner(h) + 1) % 3], t)
                })
            }
            _ => None,
        };
        if let Some(p) = chart_point {
            return Some(seg.develop(p));
        }
    }
    None
}

impl TangentVector {
    /// The polyhedral tangent vector at `point` closest to the ambient direction `dir`: projected
    /// into the plane of the face containing the point; at a vertex the incident face whose
    /// corner sector contains the projected direction (or the best aligned one).
    pub fn from_ambient(s: &FaceCharts, point: SurfacePoint, dir: DVec3) -> TangentVector {
        match point {
            SurfacePoint::Vertex(v) => {
                let mut best = (f64::NEG_INFINITY, 0.0);
                for h in s.fan(v) {
                    let d = ambient_to_chart(s, s.mesh.he_face(h), dir);
                    let e = s.halfedge_direction(h);
                    let psi = e.perp_dot(d).atan2(e.dot(d));
                    let a = s.geometry.tail_angle(h);
                    // Score: inside the sector beats outside; then alignment with the face plane.
                    let inside = (0.0..=a).contains(&psi);
                    let score = d.length() + if inside { 10.0 } else { 0.0 };
                    if score > best.0 {
                        best = (score, s.halfedge_angle(h) + psi.clamp(0.0, a));
                    }
                }
                TangentVector { point, direction: Direction::Vertex { angle: best.1 } }
            }
            _ => {
                let (face, _) = point.in_some_face(s);
                let d = ambient_to_chart(s, face, dir);
                let d = if d.length_squared() > 0.0 { d.normalize() } else { DVec2::X };
                TangentVector { point, direction: Direction::Face { face, dir: d } }
            }
        }
    }
}

/// Orthonormal frame (e_x along the first edge, e_y) of face `f` in ℝ³ and the direction of the
/// first edge in the face's chart.
fn face_frames(s: &FaceCharts, f: FaceId) -> (DVec3, DVec3, DVec2) {
    let [a, b, c] = s.mesh.face(f).map(|i| s.positions[i]);
    let ex = (b - a).normalize();
    let ey = (b - a).cross(c - a).cross(ex).normalize();
    let chart = s.chart(f);
    (ex, ey, (chart[1] - chart[0]).normalize())
}

/// Components of an ambient vector in the chart of face `f` (orthogonal projection onto the face
/// plane, then the isometry of the plane onto the chart).
pub(crate) fn ambient_to_chart(s: &FaceCharts, f: FaceId, v: DVec3) -> DVec2 {
    let (ex, ey, cx) = face_frames(s, f);
    let local = DVec2::new(v.dot(ex), v.dot(ey));
    cx.rotate(local)
}

/// The ambient vector of a chart vector of face `f` (inverse of `ambient_to_chart` on the plane).
pub fn chart_to_ambient(s: &FaceCharts, f: FaceId, d: DVec2) -> DVec3 {
    let (ex, ey, cx) = face_frames(s, f);
    let local = DVec2::new(cx.x, -cx.y).rotate(d);
    local.x * ex + local.y * ey
}
