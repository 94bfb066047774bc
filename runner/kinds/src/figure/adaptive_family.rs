//! Figure 8.1: a parameter-dependent boundary value problem whose members are refined adaptively
//! over one marked root triangulation, so that every pair stays interpolable (thesis ch. 8
//! introduction, Alg. 177, Condition 178, Thms 179–180).
//!
//! The family: on Ω = [0, 2]² (2 × 2 squares, each cut at a diagonal that is the refinement edge
//! of both its triangles) the Dirichlet problem Δu = 0, u = g_t on ∂Ω, with the boundary values
//! of the exact solution u_t(q) = A ln |q − p(t)|, whose pole p(t) = (0.2 + 1.6 t, −0.1) moves
//! along the lower edge just outside Ω. Member t is solved by the conforming P1 (cotangent)
//! discretization on the leaves of its own Rivara hierarchy, which is refined (Alg. 177) at every
//! leaf whose graph misses the smooth graph at its centroid by more than `deviation`
//! (|u_t(c) − mean of u_h at the corners|), then solved again, until no leaf is marked. The
//! geometry of a member is the graph (x, y, u_h). Members t = 0, ⅓, ⅔, 1 are drawn, and the
//! interpolation ½H(⅓) + ½H(⅔) of the middle two (Thm 180).
//!
//! Rows of the `data` table (panel = member, 4 = the interpolation):
//! - `deviation_margin`: max over leaves of the centroid deviation minus `deviation`, clipped at
//!   0 (0: every leaf meets the tolerance); `nodal_error`: max |u_h − u_t| at the vertices against
//!   the exact solution (the P1 solution's own error, of the order of the tolerance);
//! - `leaves`: the member's leaf triangles against 2V − V_b − 2, the face count of a triangulated
//!   disk with V vertices, V_b of them on the boundary (Euler, χ = 1; equal iff the leaves form a
//!   conforming disk); `hanging_vertices`: leaf edges holding a bisection vertex (0, conforming);
//! - `nodes_outside_union`: the member's nodes (as root and child path) that are not nodes of the
//!   interpolation of all members (0: each member is a sub-hierarchy of the union, Thm 179);
//!   `key_graph_offset`: at the member's weight the union's vertices lie on the member's
//!   piecewise-linear graph, located by descending its tree (0 to rounding, Thm 180);
//! - panel 4: `union_leaves` against (N + R)/2 for the N nodes of the two members' union over R
//!   roots, `hanging_vertices` (0).

use std::collections::BTreeSet;

use glam::DVec3;

use geom::hierarchy::{interpolate, NodeId, TriangleHierarchy};
use geom::hodge::harmonic_extension;
use geom::surfaces::{rectangle_grid, DiagonalPattern};

use super::common::{check, options, panel_size, render_mesh, BACKGROUND, SURFACE};
use super::view_dependent::topological_nodes;
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, draw_scene, Image, Panel, Scene, View, Wireframe};

params! {
    /// Parameters of Fig. 8.1.
    pub struct AdaptiveFamily {
        /// Panel width and height in pixels.
        size: u32 = 400,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Refinement tolerance of Fig. 8.1's members: the largest deviation of a leaf's graph
        /// from the smooth graph at its centroid.
        deviation: f64 = 0.002,
    }
}

impl AdaptiveFamily {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        // Below 1e-3 the members need ~10⁴ leaves each and the figure several seconds.
        in_range("deviation", self.deviation, 1e-3..=0.1)
    }
}

/// Amplitude A of u_t = A ln |q − p(t)|: the graph rises by ≈ 1.3 over Ω.
const AMPLITUDE: f64 = 0.4;
/// The members drawn.
const MEMBERS: [f64; 4] = [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0];
/// Solve–refine rounds before giving up (each round at least halves the marked leaves' size).
const MAX_ROUNDS: usize = 40;

/// The exact solution u_t at q (z ignored).
fn exact(t: f64, q: DVec3) -> f64 {
    let pole = DVec3::new(0.2 + 1.6 * t, -0.1, 0.0);
    AMPLITUDE * (q.truncate() - pole.truncate()).length().ln()
}

/// The marked roots over Ω, in the plane.
fn roots() -> Result<TriangleHierarchy, KindError> {
    Ok(TriangleHierarchy::from_surface(&rectangle_grid(2.0, 2.0, 2, 2, DiagonalPattern::Alternating)?))
}

/// Member t: Rivara-refined until every leaf's graph meets `tol` at its centroid; its positions
/// are the graph (x, y, u_h).
fn member(t: f64, tol: f64) -> Result<TriangleHierarchy, KindError> {
    let mut h = roots()?;
    for _ in 0..MAX_ROUNDS {
        let s = h.leaf_surface()?;
        let u = harmonic_extension(&s.mesh, &s.positions, |q| exact(t, q))?;
        let marked: Vec<NodeId> = h.leaves().into_iter().filter(|&n| centroid_deviation(&h, n, &u, t) > tol).collect();
        if marked.is_empty() {
            for (q, z) in h.positions.iter_mut().zip(u) {
                q.z = z;
            }
            return Ok(h);
        }
        h.refine(&marked, &mut |a, b| 0.5 * (a + b))?;
    }
    Err(KindError(format!("member t = {t}: tolerance {tol} not met after {MAX_ROUNDS} refinements")))
}

/// |u_t(c) − mean of `u` at the corners| at the centroid c of leaf n.
fn centroid_deviation(h: &TriangleHierarchy, n: NodeId, u: &[f64], t: f64) -> f64 {
    let v = h.vertices(n);
    let c = v.iter().map(|&i| h.positions[i]).sum::<DVec3>() / 3.0;
    (exact(t, c) - v.iter().map(|&i| u[i]).sum::<f64>() / 3.0).abs()
}

/// Leaf edges of `h` holding a bisection vertex (a hanging vertex of the leaf triangulation).
pub(super) fn hanging_vertices(h: &TriangleHierarchy) -> usize {
    let hangs = |n: NodeId| {
        let [a, b, c] = h.vertices(n);
        [(a, b), (b, c), (c, a)].into_iter().filter(|&(x, y)| h.midpoint(x, y).is_some()).count()
    };
    h.leaves().into_iter().map(hangs).sum()
}

/// Barycentric coordinates of q in node n of `h`, in the xy-plane.
fn planar_barycentric(h: &TriangleHierarchy, n: NodeId, q: DVec3) -> [f64; 3] {
    let [a, b, c] = h.vertices(n).map(|v| h.positions[v].truncate());
    let q = q.truncate();
    let area = (b - a).perp_dot(c - a);
    let lb = (q - a).perp_dot(c - a) / area;
    let lc = (b - a).perp_dot(q - a) / area;
    [1.0 - lb - lc, lb, lc]
}

/// The height of the piecewise-linear graph of `h` over q's (x, y): the leaf holding q found by
/// descending the tree from the root holding it (children are exact halves in the plane).
fn graph_height(h: &TriangleHierarchy, q: DVec3) -> f64 {
    let inside = |n: NodeId| planar_barycentric(h, n, q).into_iter().fold(f64::INFINITY, f64::min);
    let best = |nodes: &mut dyn Iterator<Item = NodeId>| nodes.max_by(|&a, &b| inside(a).total_cmp(&inside(b)));
    let mut n = best(&mut (0..h.root_count())).expect("at least one root");
    while let Some(c) = h.children(n) {
        n = best(&mut c.into_iter()).expect("two children");
    }
    let b = planar_barycentric(h, n, q);
    h.vertices(n).iter().zip(b).map(|(&v, w)| w * h.positions[v].z).sum()
}

/// Disk face count 2V − V_b − 2 of the leaf triangulation (Euler, χ = 1).
fn disk_faces(h: &TriangleHierarchy) -> Result<usize, KindError> {
    let s = h.leaf_surface()?;
    let boundary = (0..s.mesh.vertex_count()).filter(|&v| s.mesh.is_boundary_vertex(v)).count();
    Ok((2 * s.mesh.vertex_count()).saturating_sub(boundary + 2))
}

fn graph_panel(size: u32, h: &TriangleHierarchy, caption: String) -> Result<Panel, KindError> {
    let mesh = render_mesh(&h.leaf_surface()?);
    let scene =
        Scene { colour: SURFACE, ..Scene::new(&mesh) }.wireframe(Wireframe { colour: [0.2, 0.2, 0.3], width: 0.6 });
    let view = View::new(-60.0, 40.0, "");
    Ok(Panel { image: draw_scene(&scene, &view.camera(&mesh.positions), &options(size)), caption })
}

/// Figure 8.1: members t = 0, ⅓, ⅔, 1 of the family, each adaptively refined, and the
/// interpolation of the middle two.
pub(super) fn boundary_value_family(p: &AdaptiveFamily, out: &mut PointOutput) -> Result<Image, KindError> {
    let members: Vec<TriangleHierarchy> = MEMBERS.iter().map(|&t| member(t, p.deviation)).collect::<Result<_, _>>()?;
    let refs: Vec<&TriangleHierarchy> = members.iter().collect();
    let all = interpolate(&refs, &vec![1.0 / members.len() as f64; members.len()])?;
    let union_nodes = topological_nodes(&all);
    let mut panels = Vec::new();
    for (i, (h, &t)) in members.iter().zip(&MEMBERS).enumerate() {
        let s = h.leaf_surface()?;
        let worst =
            h.leaves().into_iter().map(|n| centroid_deviation(h, n, &nodal(&s.positions), t)).fold(0.0, f64::max);
        let src = "Alg. 177: refined until every leaf meets the tolerance (0 = all do)";
        check(out, i, "deviation_margin", (worst - p.deviation).max(0.0), 0.0, src);
        let nodal_error = s.positions.iter().map(|&q| (q.z - exact(t, q)).abs()).fold(0.0, f64::max);
        check(out, i, "nodal_error", nodal_error, 0.0, "the exact solution A ln|q − p(t)| at the vertices");
        let leaves = h.leaves().len();
        check(out, i, "leaves", leaves as f64, disk_faces(h)? as f64, "Euler: 2V − V_b − 2 faces of a disk");
        check(out, i, "hanging_vertices", hanging_vertices(h) as f64, 0.0, "Alg. 177: a conforming closure");
        let outside = topological_nodes(h).difference(&union_nodes).count();
        check(out, i, "nodes_outside_union", outside as f64, 0.0, "Thm 179: every member lies in the union");
        let mut w = vec![0.0; members.len()];
        w[i] = 1.0;
        let at_key = interpolate(&refs, &w)?;
        let offset = at_key.positions.iter().map(|&q| (q.z - graph_height(h, q)).abs()).fold(0.0, f64::max);
        check(out, i, "key_graph_offset", offset, 0.0, "Thm 180: at a member's weight the union is its graph");
        panels.push(graph_panel(p.size, h, format!("t = {}: {leaves} triangles", fraction(t)))?);
    }
    let pair = [&members[1], &members[2]];
    let middle = interpolate(&pair, &[0.5, 0.5])?;
    let union: BTreeSet<_> = pair.iter().flat_map(|h| topological_nodes(h)).collect();
    let expected = (union.len() + middle.root_count()) / 2;
    let src = "Thm 180: the union of the two members' trees";
    check(out, 4, "union_leaves", middle.leaves().len() as f64, expected as f64, src);
    check(out, 4, "hanging_vertices", hanging_vertices(&middle) as f64, 0.0, "Thm 180: H(b) satisfies (B)");
    let caption = format!("(H(1/3) + H(2/3))/2: {} triangles", middle.leaves().len());
    panels.push(graph_panel(p.size, &middle, caption)?);
    let title = "Fig. 8.1: a parameter-dependent boundary value problem, each member adaptively refined";
    Ok(compose(&panels, panels.len(), Some(title), None, BACKGROUND))
}

/// The heights of `positions` (a member's solution values).
fn nodal(positions: &[DVec3]) -> Vec<f64> {
    positions.iter().map(|q| q.z).collect()
}

/// t as printed in a caption: 0, 1/3, 2/3, 1.
fn fraction(t: f64) -> String {
    let thirds = (3.0 * t).round();
    match thirds as i64 {
        0 => "0".into(),
        3 => "1".into(),
        k => format!("{k}/3"),
    }
}
