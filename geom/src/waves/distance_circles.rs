//! Discrete distance circles of a point wave (thesis §2.5.1–2.5.2): a polygon of particles, each
//! moving along a straightest geodesic from the source, advanced by steps Δt (eq. 2.19).
//!
//! Every particle remembers its origin (the source, or a branch vertex) and its initial angle
//! there, so that refinement is exact: a particle inserted between neighbours that separated by
//! more than `max_spacing` is re-traced from its origin at the intermediate initial angle.
//! Neighbours closer than `min_spacing` are coarsened. A pair of neighbours that cannot be
//! refined (initial angles closer than `min_angle`) but still separates straddles a vertex: the
//! two geodesics passed on different sides of it. If the vertex's curvature exceeds
//! `branch_curvature` the front branches there (§2.5.2, last paragraph): a new sheet of particles
//! starts at the vertex at the time the wave reached it, with directions filling the wedge
//! between the two limiting outgoing directions φ_back + π and φ_back + θ − π (of angle
//! K = 2π − θ, the region behind the vertex that both neighbouring sheets cover, Fig. 2.13).
//! Otherwise (polyhedral noise of a smooth approximation, or a hyperbolic vertex's shadow) the
//! link is marked broken.

use std::collections::HashMap;
use std::f64::consts::{PI, TAU};

use glam::{DVec2, DVec3};

use crate::error::{require_positive, GeomError, Result};
use crate::geodesics::{chart_to_ambient, trace, TraceOptions};
use crate::geodesics::{Direction, FaceCharts, GeodesicTrace, StopReason, SurfacePoint, TangentVector, TraceEvent};
use crate::mesh::{FaceId, VertexId};

/// Parameters of a point wave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveParams {
    /// Time step Δt between fronts.
    pub dt: f64,
    /// Number of steps.
    pub steps: usize,
    /// Initial number of particles (equally spaced normalized angles).
    pub initial_particles: usize,
    /// Refine a link whose chord exceeds this.
    pub max_spacing: f64,
    /// Coarsen a particle whose two links are both shorter than this.
    pub min_spacing: f64,
    /// Smallest initial-angle gap that is still refined.
    pub min_angle: f64,
    /// Vertex curvature K above which a straddled vertex branches the front.
    pub branch_curvature: f64,
    /// Upper bound on the number of particles.
    pub max_particles: usize,
    /// Two particles closer than this, far apart along the front, count as a self-hit.
    pub hit_distance: f64,
}

impl WaveParams {
    /// Checks every parameter, naming the offending one.
    pub fn validate(&self) -> Result<()> {
        require_positive("dt", self.dt)?;
        require_positive("max_spacing", self.max_spacing)?;
        require_positive("min_spacing", self.min_spacing)?;
        require_positive("min_angle", self.min_angle)?;
        require_positive("hit_distance", self.hit_distance)?;
        crate::error::require_at_least("initial_particles", self.initial_particles, 3)?;
        if !(self.min_spacing < 0.5 * self.max_spacing) {
            return Err(GeomError::InvalidParameter {
                name: "min_spacing",
                value: self.min_spacing.to_string(),
                reason: format!("must be < max_spacing / 2 = {}", 0.5 * self.max_spacing),
            });
        }
        if !self.branch_curvature.is_finite() {
            return Err(GeomError::InvalidParameter {
                name: "branch_curvature",
                value: self.branch_curvature.to_string(),
                reason: "must be finite".into(),
            });
        }
        Ok(())
    }
}

/// Where a sheet of particles starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Origin {
    /// Start point (the source, or a branch vertex).
    pub point: SurfacePoint,
    /// Time at which the wave leaves this origin.
    pub t0: f64,
    /// Total angle at the origin (2π at face points).
    pub theta: f64,
    /// For face-point origins: the face whose chart the angle is measured in.
    pub face: FaceId,
    /// Branch generation (0 for the source).
    pub level: u32,
}

impl Origin {
    /// Initial tangent vector with initial angle `param` (normalized angle α at the source,
    /// Euclidean angle coordinate φ at branch vertices).
    pub fn tangent(&self, s: &FaceCharts, param: f64, normalized: bool) -> TangentVector {
        match self.point {
            SurfacePoint::Vertex(v) => {
                let phi = if normalized { param * self.theta / TAU } else { param };
                TangentVector {
                    point: self.point,
                    direction: Direction::Vertex { angle: phi.rem_euclid(s.total_angle(v)) },
                }
            }
            _ => TangentVector {
                point: self.point,
                direction: Direction::Face { face: self.face, dir: DVec2::from_angle(param) },
            },
        }
    }
}

/// One particle of a front.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Particle {
    /// Index of its origin.
    pub origin: u32,
    /// Initial angle at the origin (unwrapped; normalized α for origin 0, φ for branch vertices).
    pub param: f64,
    /// Current face, chart point and unit direction.
    pub face: FaceId,
    /// Chart point.
    pub p: DVec2,
    /// Chart direction.
    pub d: DVec2,
    /// Ambient position.
    pub x: DVec3,
    /// Stopped at the boundary.
    pub stopped: bool,
    /// The link from this particle to the next one of the front (cyclically) is torn.
    pub link_broken: bool,
}

/// Statistics of one front.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontStats {
    /// Time t_j.
    pub t: f64,
    /// Number of particles.
    pub particles: usize,
    /// Σ of chords over unbroken links.
    pub length: f64,
    /// Branch events so far.
    pub branch_events: usize,
    /// Broken links (torn at sub-threshold or hyperbolic vertices, or at the boundary).
    pub broken_links: usize,
    /// Smallest signed front stretch J/J_flat over regular links (≤ 0 after a conjugate point).
    pub min_stretch: f64,
}

/// A computed point wave: origins, the current front, and statistics of all fronts.
#[derive(Debug, Clone)]
pub struct DistanceCircles {
    /// Parameters.
    pub params: WaveParams,
    /// Origins: 0 is the source, then branch vertices in order of creation.
    pub origins: Vec<Origin>,
    /// Current front, cyclically ordered.
    pub front: Vec<Particle>,
    /// Current time.
    pub t: f64,
    /// Stats per front (index 0: t = 0).
    pub stats: Vec<FrontStats>,
    /// First time two distant parts of the front met (the injectivity radius, §2.5.1).
    pub first_self_hit: Option<f64>,
    /// Where that happened.
    pub first_self_hit_point: Option<DVec3>,
    /// First time the signed front stretch of a regular link crossed zero (a conjugate point).
    pub first_conjugate: Option<f64>,
    /// Branch vertices in order of creation.
    pub branches: Vec<BranchVertex>,
}

/// A vertex of positive curvature where the front branched: a new sheet of geodesics starts there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BranchVertex {
    /// The vertex.
    pub vertex: VertexId,
    /// Branch time (distance from the source along the parent sheet).
    pub time: f64,
    /// Index of the origin of the new sheet.
    pub origin: u32,
    /// Back angle (direction towards the parent sheet's origin) at the vertex.
    pub back: f64,
}

/// A straight piece of a particle's path during one step, for texture sampling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPiece {
    /// Origin of the particle.
    pub origin: u32,
    /// Initial angle.
    pub param: f64,
    /// Face.
    pub face: FaceId,
    /// Start and end in the face's chart.
    pub a: DVec2,
    /// End.
    pub b: DVec2,
    /// Wave time at `a`.
    pub t_a: f64,
}

impl DistanceCircles {
    /// Starts a point wave at `source` (a vertex or a face point; not on the boundary).
    pub fn new(s: &FaceCharts, source: SurfacePoint, params: WaveParams) -> Result<DistanceCircles> {
        params.validate()?;
        source.validate(s)?;
        if let SurfacePoint::Vertex(v) = source {
            if s.is_boundary_vertex(v) {
                return Err(GeomError::InvalidParameter {
                    name: "source",
                    value: format!("vertex {v}"),
                    reason: "the source must not be a boundary vertex".into(),
                });
            }
        }
        let (face, _) = source.in_some_face(s);
        let origin = Origin { point: source, t0: 0.0, theta: source.total_angle(s), face, level: 0 };
        let mut w = DistanceCircles {
            params,
            origins: vec![origin],
            front: Vec::new(),
            t: 0.0,
            stats: Vec::new(),
            first_self_hit: None,
            first_self_hit_point: None,
            first_conjugate: None,
            branches: Vec::new(),
        };
        let n = params.initial_particles;
        for i in 0..n {
            let p = w.retrace(s, 0, TAU * i as f64 / n as f64, 0.0)?;
            w.front.push(p);
        }
        let st = w.front_stats(s);
        w.stats.push(st);
        Ok(w)
    }

    /// The particle of origin `o` with initial angle `param` at time `t` (exact: traced from the
    /// origin).
    pub fn retrace(&self, s: &FaceCharts, o: u32, param: f64, t: f64) -> Result<Particle> {
        let origin = &self.origins[o as usize];
        let start = origin.tangent(s, param, o == 0);
        let opts = TraceOptions { record: false, ..TraceOptions::default() };
        let tr = trace(s, &start, (t - origin.t0).max(0.0), &opts)?;
        Ok(particle_from_trace(s, o, param, &tr))
    }

    /// Advances the front by Δt; every straight piece of every particle path is passed to `sink`
    /// (for texture sampling). Then refines, branches, coarsens and updates the statistics.
    pub fn step(&mut self, s: &FaceCharts, mut sink: impl FnMut(&PathPiece)) -> Result<()> {
        let dt = self.params.dt;
        let opts = TraceOptions { record: true, ..TraceOptions::default() };
        let t_old = self.t;
        for i in 0..self.front.len() {
            let q = self.front[i];
            if q.stopped {
                continue;
            }
            let start = TangentVector {
                point: SurfacePoint::from_chart(s, q.face, q.p),
                direction: Direction::Face { face: q.face, dir: q.d },
            };
            let tr = trace(s, &start, dt, &opts)?;
            for seg in &tr.segments {
                sink(&PathPiece {
                    origin: q.origin,
                    param: q.param,
                    face: seg.face,
                    a: seg.a,
                    b: seg.b,
                    t_a: t_old + seg.s0,
                });
            }
            self.front[i] = Particle { link_broken: q.link_broken, ..particle_from_trace(s, q.origin, q.param, &tr) };
        }
        self.t += dt;
        let before = self.front.clone();
        self.refine(s)?;
        // Pieces of the particles inserted by refinement: their last Δt of path.
        self.sample_new_particles(s, &before, &mut sink)?;
        self.coarsen();
        self.detect_self_hit();
        let st = self.front_stats(s);
        if self.first_conjugate.is_none() {
            if let Some(prev) = self.stats.last() {
                if prev.min_stretch > 0.0 && st.min_stretch <= 0.0 {
                    let f = prev.min_stretch / (prev.min_stretch - st.min_stretch);
                    self.first_conjugate = Some(prev.t + f * (st.t - prev.t));
                }
            }
        }
        self.stats.push(st);
        Ok(())
    }

    fn sample_new_particles(
        &self,
        s: &FaceCharts,
        before: &[Particle],
        sink: &mut impl FnMut(&PathPiece),
    ) -> Result<()> {
        let mut old: Vec<(u32, u64)> = before.iter().map(|p| (p.origin, p.param.to_bits())).collect();
        old.sort_unstable();
        let opts = TraceOptions { record: true, ..TraceOptions::default() };
        for q in &self.front {
            if old.binary_search(&(q.origin, q.param.to_bits())).is_ok() {
                continue;
            }
            let origin = &self.origins[q.origin as usize];
            let t_from = (self.t - self.params.dt).max(origin.t0);
            let start = origin.tangent(s, q.param, q.origin == 0);
            let tr = trace(s, &start, self.t - origin.t0, &opts)?;
            for seg in &tr.segments {
                let ta = origin.t0 + seg.s0;
                let len = seg.a.distance(seg.b);
                if ta + len <= t_from {
                    continue;
                }
                let (a, t_a) = if ta < t_from {
                    let f = (t_from - ta) / len;
                    (seg.a.lerp(seg.b, f), t_from)
                } else {
                    (seg.a, ta)
                };
                sink(&PathPiece { origin: q.origin, param: q.param, face: seg.face, a, b: seg.b, t_a });
            }
        }
        Ok(())
    }

    /// Inserts exact midpoints until every unbroken link is at most `max_spacing` long; handles
    /// unrefinable links by branching or breaking.
    fn refine(&mut self, s: &FaceCharts) -> Result<()> {
        let mut i = 0;
        while i < self.front.len() {
            let n = self.front.len();
            let j = (i + 1) % n;
            let (a, b) = (self.front[i], self.front[j]);
            if self.front[i].link_broken || a.x.distance(b.x) <= self.params.max_spacing || a.stopped && b.stopped {
                i += 1;
                continue;
            }
            if a.origin != b.origin {
                let inserted = self.try_branch(s, i)?;
                if inserted == 0 {
                    self.front[i].link_broken = true;
                }
                i += 1;
                continue;
            }
            let gap = self.param_gap(a.origin, a.param, b.param);
            if gap.abs() > self.params.min_angle && self.front.len() < self.params.max_particles {
                let mid = self.retrace(s, a.origin, a.param + 0.5 * gap, self.t)?;
                self.front.insert(i + 1, mid);
                continue; // re-check link i
            }
            if gap.abs() <= self.params.min_angle {
                let inserted = self.try_branch(s, i)?;
                if inserted > 0 {
                    continue; // re-check the new links
                }
            }
            self.front[i].link_broken = true;
            i += 1;
        }
        Ok(())
    }

    /// Signed parameter difference b − a (the source's α is cyclic: the last link wraps by 2π).
    fn param_gap(&self, o: u32, a: f64, b: f64) -> f64 {
        let d = b - a;
        if o == 0 {
            let r = d.rem_euclid(TAU);
            if r > PI {
                r - TAU
            } else {
                r
            }
        } else {
            d
        }
    }

    /// Branches the front at the vertex straddled by link i, if its curvature is above the
    /// threshold. Returns the number of particles inserted (0: no branch). The new particles
    /// start at the vertex at the time the wave reached it and span the directions between the
    /// limits of the two neighbours: a wedge edge φ_back + π or φ_back + θ − π for a geodesic
    /// passing beside the vertex, the bisector φ_back + θ/2 for one passing through it. A
    /// geodesic through the vertex continues as the branch sheet's bisector particle, so that the
    /// two half-wedges on its sides form one sheet.
    fn try_branch(&mut self, s: &FaceCharts, i: usize) -> Result<usize> {
        let j = (i + 1) % self.front.len();
        let (a, b) = (self.front[i], self.front[j]);
        let opts = TraceOptions { record: true, ..TraceOptions::default() };
        let trace_of = |w: &Self, q: &Particle| -> Result<GeodesicTrace> {
            let origin = w.origins[q.origin as usize];
            trace(s, &origin.tangent(s, q.param, q.origin == 0), w.t - origin.t0, &opts)
        };
        let ta = trace_of(self, &a)?;
        let tb = trace_of(self, &b)?;
        let tol = 1e-6 * (1.0 + self.t);
        let thr = self.params.branch_curvature;
        // The branch vertex: straddled by a same-origin pair, or the vertex of a branch sheet
        // whose bisector particle neighbours a geodesic straddling that vertex.
        let found = if a.origin == b.origin {
            straddled_vertex(s, &ta, thr, tol)
                .or_else(|| straddled_vertex(s, &tb, thr, tol))
                .map(|(v, t, back)| (v, t + self.origins[a.origin as usize].t0, back))
        } else {
            let bisector_of = |q: &Particle| self.branch_index_of_bisector(q);
            match (bisector_of(&a), bisector_of(&b)) {
                (Some(k), _) | (_, Some(k)) => {
                    Some((self.branches[k].vertex, self.branches[k].time, self.branches[k].back))
                }
                _ => None,
            }
        };
        let Some((v, t_v, back)) = found else { return Ok(0) };
        let theta = s.total_angle(v);
        let k = match self.branches.iter().position(|b| b.vertex == v) {
            Some(k) => k,
            None => {
                let parent = self.origins[a.origin.min(b.origin) as usize].level;
                let new_origin = Origin { point: SurfacePoint::Vertex(v), t0: t_v, theta, face: 0, level: parent + 1 };
                self.origins.push(new_origin);
                self.branches.push(BranchVertex {
                    vertex: v,
                    time: t_v,
                    origin: (self.origins.len() - 1) as u32,
                    back,
                });
                self.branches.len() - 1
            }
        };
        let o = self.branches[k].origin;
        let back = self.branches[k].back;
        let t0 = self.origins[o as usize].t0;
        let (e0, e1, mid) = (back + PI, back + theta - PI, back + 0.5 * theta);
        let x0 = self.retrace(s, o, e0, self.t)?.x;
        let x1 = self.retrace(s, o, e1, self.t)?.x;
        let limit = |q: &Particle, tr: &GeodesicTrace| {
            if q.origin == o {
                return q.param;
            }
            let through =
                tr.events.iter().any(|e| matches!(*e, TraceEvent::ThroughVertex { vertex, .. } if vertex == v));
            if through {
                mid
            } else if x0.distance(q.x) <= x1.distance(q.x) {
                e0
            } else {
                e1
            }
        };
        let (from, to) = (limit(&a, &ta), limit(&b, &tb));
        if from == to {
            return Ok(0);
        }
        // A geodesic through v becomes the sheet's bisector particle (same point, same geodesic
        // beyond v).
        for (idx, q, lim) in [(i, a, from), (j, b, to)] {
            if q.origin != o && lim == mid {
                self.front[idx] = Particle { link_broken: q.link_broken, ..self.retrace(s, o, mid, self.t)? };
            }
        }
        let arc = (to - from).abs() * (self.t - t0);
        let count = ((arc / self.params.max_spacing).ceil() as usize).clamp(2, 256);
        // Wedge edges get a particle of the new sheet (it coincides with the neighbour passing
        // beside v, so the link between the two sheets stays short); bisector ends already have one.
        let first = if from == e0 || from == e1 { 0 } else { 1 };
        let last = if to == e0 || to == e1 { count } else { count - 1 };
        let mut fresh = Vec::with_capacity(count + 1);
        for m in first..=last {
            let f = m as f64 / count as f64;
            fresh.push(self.retrace(s, o, from + f * (to - from), self.t)?);
        }
        let at = i + 1;
        let inserted = fresh.len();
        for (m, p) in fresh.into_iter().enumerate() {
            self.front.insert(at + m, p);
        }
        Ok(inserted)
    }

    /// The branch whose bisector particle `q` is.
    fn branch_index_of_bisector(&self, q: &Particle) -> Option<usize> {
        let k = self.branches.iter().position(|b| b.origin == q.origin)?;
        let theta = self.origins[q.origin as usize].theta;
        let mid = self.branches[k].back + 0.5 * theta;
        (q.param == mid).then_some(k)
    }

    /// Removes particles whose two neighbours (same origin, unbroken links) are both closer than
    /// `min_spacing`.
    fn coarsen(&mut self) {
        let mut i = 1;
        while i + 1 < self.front.len() {
            let (a, b, c) = (self.front[i - 1], self.front[i], self.front[i + 1]);
            let same = a.origin == b.origin && b.origin == c.origin;
            if same
                && !self.front[i - 1].link_broken
                && !self.front[i].link_broken
                && a.x.distance(b.x) < self.params.min_spacing
                && b.x.distance(c.x) < self.params.min_spacing
            {
                self.front.remove(i);
                continue;
            }
            i += 1;
        }
    }

    /// Records the first time two particles that are far apart along the front (more than a
    /// tenth of its length and 20 hit distances) come closer than `hit_distance`; the meeting time
    /// is extrapolated by half the remaining gap (the two parts approach each other head-on at
    /// relative speed 2).
    fn detect_self_hit(&mut self) {
        if self.first_self_hit.is_some() || self.front.len() < 4 {
            return;
        }
        let h = self.params.hit_distance;
        let n = self.front.len();
        let mut cum = vec![0.0; n + 1];
        for i in 0..n {
            let step =
                if self.front[i].link_broken { 0.0 } else { self.front[i].x.distance(self.front[(i + 1) % n].x) };
            cum[i + 1] = cum[i] + step;
        }
        let total = cum[n];
        let min_sep = (0.1 * total).max(20.0 * h);
        let key = |x: DVec3| ((x.x / h).floor() as i64, (x.y / h).floor() as i64, (x.z / h).floor() as i64);
        let mut grid: HashMap<(i64, i64, i64), Vec<usize>> = HashMap::new();
        for (i, q) in self.front.iter().enumerate() {
            grid.entry(key(q.x)).or_default().push(i);
        }
        let mut best: Option<(f64, usize)> = None;
        for (i, q) in self.front.iter().enumerate() {
            let (cx, cy, cz) = key(q.x);
            for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        let Some(list) = grid.get(&(cx + dx, cy + dy, cz + dz)) else { continue };
                        for &j in list {
                            if j <= i {
                                continue;
                            }
                            let dist = q.x.distance(self.front[j].x);
                            let along = (cum[j] - cum[i]).abs();
                            let sep = along.min(total - along);
                            if dist < h && sep > min_sep && best.is_none_or(|(d, _)| dist < d) {
                                best = Some((dist, i));
                            }
                        }
                    }
                }
            }
        }
        if let Some((dist, i)) = best {
            self.first_self_hit = Some(self.t + 0.5 * dist);
            self.first_self_hit_point = Some(self.front[i].x);
        }
    }

    fn front_stats(&self, s: &FaceCharts) -> FrontStats {
        let n = self.front.len();
        let mut length = 0.0;
        let mut broken = 0;
        let mut gaps = Vec::new();
        for i in 0..n {
            if self.front[i].link_broken {
                broken += 1;
                continue;
            }
            length += self.front[i].x.distance(self.front[(i + 1) % n].x);
            let (a, b) = (self.front[i], self.front[(i + 1) % n]);
            if a.origin == b.origin {
                gaps.push(self.param_gap(a.origin, a.param, b.param).abs());
            }
        }
        // Signed stretch over spans of initial angle ≥ 2π/32 (wide enough to average out the
        // local crossing of geodesics straddling a vertex of sub-threshold curvature): the chord
        // projected on the front's tangent (left of the propagation direction) per unit of initial
        // angle, relative to the flat value. Negative after a conjugate point (a fold).
        let _ = &gaps;
        const SPAN: f64 = TAU / 32.0;
        let mut min_stretch = f64::INFINITY;
        let mut i = 0;
        while i < n && n >= 8 {
            let a = self.front[i];
            let origin = &self.origins[a.origin as usize];
            let flat = (self.t - origin.t0) * if a.origin == 0 { origin.theta / TAU } else { 1.0 };
            let (mut k, mut gap, mut ok) = (i, 0.0f64, true);
            while gap.abs() < SPAN {
                let next = (k + 1) % n;
                let b = self.front[next];
                if self.front[k].link_broken || b.origin != a.origin || b.stopped || next == i {
                    ok = false;
                    break;
                }
                gap += self.param_gap(a.origin, self.front[k].param, b.param);
                k = next;
            }
            if ok && flat > 0.0 && !a.stopped {
                let b = self.front[k];
                let mid = self.front[(i + (k + n - i) % n / 2) % n];
                let [x, y, z] = s.mesh.face(mid.face).map(|v| s.positions[v]);
                let nrm = (y - x).cross(z - x).normalize_or_zero();
                let tangent = nrm.cross(chart_to_ambient(s, mid.face, mid.d));
                min_stretch = min_stretch.min((b.x - a.x).dot(tangent) / gap / flat);
            }
            i += 1;
        }
        FrontStats {
            t: self.t,
            particles: n,
            length,
            branch_events: self.branches.len(),
            broken_links: broken,
            min_stretch: if min_stretch.is_finite() { min_stretch } else { 1.0 },
        }
    }

    /// Runs all steps, passing every path piece to `sink`.
    pub fn run(&mut self, s: &FaceCharts, mut sink: impl FnMut(&PathPiece)) -> Result<()> {
        for _ in 0..self.params.steps {
            self.step(s, &mut sink)?;
        }
        Ok(())
    }
}

fn particle_from_trace(s: &FaceCharts, origin: u32, param: f64, tr: &GeodesicTrace) -> Particle {
    let (face, p, d) = tr.end_chart;
    let stopped = !matches!(tr.stop, StopReason::LengthReached);
    let x = if stopped { tr.end.point.ambient(s) } else { s.ambient(face, p) };
    Particle { origin, param, face, p, d, x, stopped, link_broken: false }
}

/// The vertex of curvature K > `threshold` that the trace passes closest to, within `tol` (or
/// through): its index, the arclength at the closest approach and the back angle there.
fn straddled_vertex(s: &FaceCharts, tr: &GeodesicTrace, threshold: f64, tol: f64) -> Option<(VertexId, f64, f64)> {
    let mut best: Option<(f64, VertexId, f64, f64)> = None;
    for seg in &tr.segments {
        let len = seg.a.distance(seg.b);
        if len == 0.0 {
            continue;
        }
        let dir = (seg.b - seg.a) / len;
        for (c, &w) in s.mesh.face(seg.face).iter().enumerate() {
            if !(s.angle_excess(w) > threshold) || s.is_boundary_vertex(w) {
                continue;
            }
            let corner = s.chart(seg.face)[c];
            let along = (corner - seg.a).dot(dir);
            if along < -tol || along > len + tol {
                continue;
            }
            let dist = dir.perp_dot(corner - seg.a).abs();
            // Only the piece approaching the vertex: seen from the corner, −dir must point into
            // this face (the piece leaving the vertex has −dir pointing into the previous face).
            let h = s.mesh.face_halfedge(seg.face, c);
            let e = s.halfedge_direction(h);
            let psi = e.perp_dot(-dir).atan2(e.dot(-dir));
            let inside = psi > -1e-6 && psi < s.geometry.tail_angle(h) + 1e-6;
            if inside && dist <= tol && best.is_none_or(|b| dist < b.0) {
                let back = s.angle_of_direction(h, -dir);
                best = Some((dist, w, seg.s0 + along, back));
            }
        }
    }
    best.map(|(_, w, t, back)| (w, t, back))
}
