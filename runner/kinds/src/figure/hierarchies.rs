//! Figures 8.6–8.8: interpolating differently refined hierarchies over one marked root
//! triangulation (thesis §8.3, Condition 178, Thms 179–180), drawn from geom's
//! [`TriangleHierarchy`] and [`interpolate`] over the square [0, 2]² (2 × 2 squares, each cut at a
//! diagonal that is the refinement edge of both its triangles), with the identities each
//! picture shows in the `data` table:
//!
//! - 8.6, the red-green drawback: two hierarchies refined by a 4-1 (red) split of one of the
//!   two triangles of a square and a green closure edge in the other, once each way round,
//!   overlaid: each green edge (a median) crosses the other's red midline at its midpoint, so
//!   their union is no triangulation without further vertices; the same refinements by Rivara
//!   bisection nest. Rows `crossings` (red-green: 2, one per triangle; Rivara: 0, Thm 179),
//!   `crossing_offset` (each red-green crossing against the midline's midpoint, 0),
//!   `union_leaves_in_neither` (union leaves that are leaves of neither key, 0: no additional
//!   depth) and `union_depth` (against the deeper key's depth).
//! - 8.7: H₁ and H₂ refined towards different points, both inside the uniform refinement of the
//!   roots to their common depth (a finite section of the infinite hierarchy), and H their
//!   union. Rows `h1_nodes_outside`, `h2_nodes_outside` (nodes, as root and child path, not in the
//!   uniform refinement: 0), `union_nodes_defect` (nodes of H against those of H₁ ∪ H₂: 0),
//!   `union_leaves` (against (N + R)/2 for N union nodes over R roots), `vertex_offset` (H's
//!   vertices against the uniform refinement's: 0).
//! - 8.8, the central step: a leaf T of H₂ (a warped, coarse realization) that H₁ (flat, fine)
//!   refines. Rows `level_map_offset` (H₁'s vertices below T against their barycentric
//!   coordinates in T by the level maps of eq. 8.1, on H₁'s T: 0), `central_step_offset` (the
//!   union at H₂'s weight puts them at the same coordinates in H₂'s T: 0), `key_offset` (at H₁'s
//!   weight the union is H₁: 0) and `coarse_vertex_offset` (at weights ½, ½ every vertex of H₂ is
//!   the mean of its two realizations: 0).

use std::collections::{BTreeMap, BTreeSet};

use glam::{DVec2, DVec3};

use geom::hierarchy::{interpolate, level_map, NodeId, TriangleHierarchy};
use geom::surfaces::{rectangle_grid, DiagonalPattern};

use super::common::{check, PanelSize, BACKGROUND};
use super::diagrams::{category_key, Diagram};
use polycmc_engine::kind::{KindError, PointOutput};
use polycmc_render::{compose, Image, Panel};

const REFINED: [f32; 3] = [0.92, 0.45, 0.4];
const CLOSURE: [f32; 3] = [0.45, 0.78, 0.45];
const PLAIN: [f32; 3] = [0.96, 0.96, 0.97];
const FIRST: [f32; 3] = [0.93, 0.55, 0.45];
const SECOND: [f32; 3] = [0.5, 0.65, 0.95];
const BOTH: [f32; 3] = [0.8, 0.7, 0.9];
const EDGE: [f32; 3] = [0.15, 0.15, 0.2];
const FAINT: [f32; 3] = [0.75, 0.76, 0.8];
const EDGES_1: [f32; 3] = [0.75, 0.1, 0.1];
const EDGES_2: [f32; 3] = [0.1, 0.25, 0.8];
const CROSSING: [f32; 3] = [0.05, 0.05, 0.05];

type Tri = [DVec3; 3];
/// A node's place in the infinite hierarchy: its root and the child indices from it (Thm 179).
type Place = (NodeId, Vec<usize>);

fn midpoint(a: DVec3, b: DVec3) -> DVec3 {
    0.5 * (a + b)
}

/// The 2 × 2 squares of side 1 over [0, 2]², each triangle marked at its square's diagonal.
fn roots() -> Result<TriangleHierarchy, KindError> {
    Ok(TriangleHierarchy::from_surface(&rectangle_grid(2.0, 2.0, 2, 2, DiagonalPattern::Alternating)?))
}

fn triangle(h: &TriangleHierarchy, n: NodeId) -> Tri {
    h.vertices(n).map(|v| h.positions[v])
}

fn depth(h: &TriangleHierarchy, n: NodeId) -> usize {
    h.path(n).1.len()
}

/// Refines `h` (Alg. 177) until every leaf within twice its diameter of `q` has depth `levels`.
fn refine_towards(h: &mut TriangleHierarchy, q: DVec3, levels: usize) -> Result<(), KindError> {
    loop {
        let marked: Vec<NodeId> = h
            .leaves()
            .into_iter()
            .filter(|&n| {
                let t = triangle(h, n);
                let c = (t[0] + t[1] + t[2]) / 3.0;
                depth(h, n) < levels && c.distance(q) < 2.0 * t[0].distance(t[1]).max(t[1].distance(t[2]))
            })
            .collect();
        if marked.is_empty() {
            return Ok(());
        }
        h.refine(&marked, &mut midpoint)?;
    }
}

fn places(h: &TriangleHierarchy, nodes: impl Iterator<Item = NodeId>) -> BTreeMap<Place, NodeId> {
    nodes.map(|n| (h.path(n), n)).collect()
}

/// The leaves of `h` filled by `fill` (by place) and outlined.
fn leaf_diagram(
    h: &TriangleHierarchy,
    fill: &dyn Fn(&Place) -> [f32; 3],
    backdrop: Option<&TriangleHierarchy>,
) -> Diagram {
    let mut d = Diagram::default();
    for n in h.leaves() {
        d.triangles.push((triangle(h, n), fill(&h.path(n))));
    }
    if let Some(b) = backdrop {
        for n in b.leaves() {
            d.outline(triangle(b, n).map(|q| q + DVec3::Z * 1e-3), FAINT, 0.6);
        }
    }
    for n in h.leaves() {
        d.outline(triangle(h, n).map(|q| q + DVec3::Z * 2e-3), EDGE, 1.2);
    }
    d
}

/// Whether segments a–b and c–d cross at a point interior to both (2-D, z ignored), and where.
fn crossing(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Option<DVec3> {
    let (a2, b2, c2, d2) = (a.truncate(), b.truncate(), c.truncate(), d.truncate());
    let orient = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    let scale = (b2 - a2).length() * (d2 - c2).length();
    let eps = 1e-12 * scale;
    let (o1, o2) = (orient(a2, b2, c2), orient(a2, b2, d2));
    let (o3, o4) = (orient(c2, d2, a2), orient(c2, d2, b2));
    // Touching at an end (a shared vertex, a vertex on the other edge) is no crossing.
    let strict = [o1, o2, o3, o4].iter().all(|o| o.abs() > eps);
    (strict && (o1 > 0.0) != (o2 > 0.0) && (o3 > 0.0) != (o4 > 0.0)).then(|| a + o3 / (o3 - o4) * (b - a))
}

fn edges(tris: &[Tri]) -> Vec<(DVec3, DVec3)> {
    tris.iter().flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])]).collect()
}

/// Interior crossings of the edges of two triangulations (each crossing once).
fn crossings(a: &[Tri], b: &[Tri]) -> Vec<DVec3> {
    let mut found: Vec<DVec3> = Vec::new();
    for (p, q) in edges(a) {
        for (r, s) in edges(b) {
            if let Some(x) = crossing(p, q, r, s) {
                if found.iter().all(|y| y.distance(x) > 1e-9) {
                    found.push(x);
                }
            }
        }
    }
    found
}

/// Red-green refinement of the square's lower-right triangle `red` = (a, b, c) (4-1 split) with
/// the green closure of its neighbour across the diagonal (b, c): the neighbour's median from
/// the diagonal's midpoint. Returns (triangles, red?) of the refined pair.
fn red_green(red: Tri, green: Tri) -> Vec<(Tri, bool)> {
    let [a, b, c] = red;
    let (mab, mbc, mca) = (midpoint(a, b), midpoint(b, c), midpoint(c, a));
    let mut out = vec![([a, mab, mca], true), ([mab, b, mbc], true), ([mca, mbc, c], true), ([mab, mbc, mca], true)];
    // The green neighbour shares (b, c); its third vertex is the one not on that edge.
    let far = green.into_iter().find(|q| q.distance(b) > 1e-12 && q.distance(c) > 1e-12).unwrap_or(green[0]);
    out.push(([far, b, mbc], false));
    out.push(([far, mbc, c], false));
    out
}

/// Figure 8.6.
pub(super) fn red_green_drawback(p: &PanelSize, out: &mut PointOutput) -> Result<Image, KindError> {
    // One square of the root grid, its two triangles sharing the diagonal (their refinement edge).
    let square = TriangleHierarchy::from_marked_roots(
        vec![DVec3::ZERO, DVec3::new(2.0, 0.0, 0.0), DVec3::new(2.0, 2.0, 0.0), DVec3::new(0.0, 2.0, 0.0)],
        &[[1, 2, 0], [3, 0, 2]],
    );
    let (lower, upper) = (triangle(&square, 0), triangle(&square, 1));
    // Red-green: H₁ splits the lower triangle 4-1 and closes the upper one green; H₂ the reverse.
    let rg1 = red_green(lower, upper);
    let rg2 = red_green(upper, lower);
    let tris = |v: &[(Tri, bool)]| v.iter().map(|t| t.0).collect::<Vec<_>>();
    let rg_cross = crossings(&tris(&rg1), &tris(&rg2));
    check(out, 2, "crossings", rg_cross.len() as f64, 2.0, "each green median meets the other's red midline");
    // The median from the far corner to the diagonal's midpoint halves the midline parallel to it.
    let midlines: Vec<DVec3> = [lower, upper].iter().map(|t| 0.25 * (2.0 * t[0] + t[1] + t[2])).collect();
    let offset = rg_cross
        .iter()
        .map(|x| midlines.iter().map(|m| m.distance(*x)).fold(f64::INFINITY, f64::min))
        .fold(0.0, f64::max);
    check(out, 2, "crossing_offset", offset, 0.0, "the crossings are the midlines' midpoints");
    // Rivara: the same triangles bisected twice (their 4-1 vertices, Fig. 8.3) with the closure.
    let rivara = |first: NodeId| -> Result<TriangleHierarchy, KindError> {
        let mut h = square.clone();
        h.refine(&[first], &mut midpoint)?;
        let kids = h.children(first).ok_or_else(|| KindError("the root was not bisected".into()))?;
        h.refine(&kids, &mut midpoint)?;
        Ok(h)
    };
    let (h1, h2) = (rivara(0)?, rivara(1)?);
    let leaves = |h: &TriangleHierarchy| h.leaves().into_iter().map(|n| triangle(h, n)).collect::<Vec<_>>();
    let riv_cross = crossings(&leaves(&h1), &leaves(&h2));
    check(out, 5, "crossings", riv_cross.len() as f64, 0.0, "Thm 179: both lie in one infinite hierarchy");
    let union = interpolate(&[&h1, &h2], &[0.5, 0.5])?;
    let key_leaves: BTreeSet<Place> =
        [&h1, &h2].iter().flat_map(|h| h.leaves().into_iter().map(|n| h.path(n))).collect();
    let neither = union.leaves().into_iter().filter(|&n| !key_leaves.contains(&union.path(n))).count();
    check(out, 5, "union_leaves_in_neither", neither as f64, 0.0, "Thm 180: no additional depth");
    let max_depth = |h: &TriangleHierarchy| h.leaves().into_iter().map(|n| depth(h, n)).max().unwrap_or(0) as f64;
    check(out, 5, "union_depth", max_depth(&union), max_depth(&h1).max(max_depth(&h2)), "the deeper key's depth");

    let rg_panel = |v: &[(Tri, bool)], caption: &str| {
        let mut d = Diagram::default();
        for &(t, red) in v {
            d.triangles.push((t, if red { REFINED } else { CLOSURE }));
            d.outline(t.map(|q| q + DVec3::Z * 1e-3), EDGE, 1.2);
        }
        Panel { image: d.top_view(p.size, &[]), caption: caption.into() }
    };
    let mut overlay = Diagram::default();
    overlay.triangles.push((lower, PLAIN));
    overlay.triangles.push((upper, PLAIN));
    for (edges_of, colour, lift) in [(&rg1, EDGES_1, 1e-3), (&rg2, EDGES_2, 2e-3)] {
        for &(t, _) in edges_of.iter() {
            overlay.outline(t.map(|q| q + DVec3::Z * lift), colour, 1.6);
        }
    }
    overlay.dots.extend(rg_cross.iter().map(|&x| (x + DVec3::Z * 3e-3, CROSSING)));
    let riv_panel = |h: &TriangleHierarchy, caption: &str| {
        let d = leaf_diagram(
            h,
            &|place| {
                if place.1.len() >= 2 {
                    REFINED
                } else if place.1.is_empty() {
                    PLAIN
                } else {
                    CLOSURE
                }
            },
            None,
        );
        Panel { image: d.top_view(p.size, &[]), caption: caption.into() }
    };
    let (l1, l2): (BTreeSet<Place>, BTreeSet<Place>) =
        (h1.leaves().into_iter().map(|n| h1.path(n)).collect(), h2.leaves().into_iter().map(|n| h2.path(n)).collect());
    let union_d = leaf_diagram(&union, &|place| origin(&l1, &l2, place), None);
    let panels = vec![
        rg_panel(&rg1, "red-green H_1"),
        rg_panel(&rg2, "red-green H_2"),
        Panel {
            image: overlay.top_view(p.size, &[]),
            caption: format!("H_1, H_2 overlaid: {} crossings", rg_cross.len()),
        },
        category_key(
            &[
                (REFINED, "refined element"),
                (CLOSURE, "closure (green) element"),
                (EDGES_1, "edges of H_1"),
                (EDGES_2, "edges of H_2"),
                (CROSSING, "crossing: new vertex needed"),
                (FIRST, "union leaf from H_1"),
                (SECOND, "union leaf from H_2"),
            ],
            p.size,
        ),
        riv_panel(&h1, "Rivara H_1"),
        riv_panel(&h2, "Rivara H_2"),
        Panel { image: union_d.top_view(p.size, &[]), caption: format!("H_1 ∪ H_2: {} crossings", riv_cross.len()) },
    ];
    let title = "Figure 8.6: red-green refinements overlap; Rivara hierarchies nest";
    Ok(compose(&panels, 4, Some(title), None, BACKGROUND))
}

/// The colour of a union leaf by the keys it is a leaf of.
fn origin(l1: &BTreeSet<Place>, l2: &BTreeSet<Place>, place: &Place) -> [f32; 3] {
    match (l1.contains(place), l2.contains(place)) {
        (true, true) => BOTH,
        (true, false) => FIRST,
        (false, true) => SECOND,
        (false, false) => PLAIN,
    }
}

/// Figure 8.7.
pub(super) fn two_in_one(p: &PanelSize, out: &mut PointOutput) -> Result<Image, KindError> {
    let levels = 7;
    let mut h1 = roots()?;
    refine_towards(&mut h1, DVec3::new(0.45, 0.6, 0.0), levels)?;
    let mut h2 = roots()?;
    refine_towards(&mut h2, DVec3::new(1.5, 1.35, 0.0), levels)?;
    let mut uniform = roots()?;
    for _ in 0..levels {
        uniform.refine_uniformly(&mut midpoint)?;
    }
    let all = places(&uniform, 0..uniform.node_count());
    let outside = |h: &TriangleHierarchy| (0..h.node_count()).filter(|&n| !all.contains_key(&h.path(n))).count() as f64;
    check(out, 1, "h1_nodes_outside", outside(&h1), 0.0, "Thm 179: a subcomplex of the infinite hierarchy");
    check(out, 2, "h2_nodes_outside", outside(&h2), 0.0, "Thm 179: a subcomplex of the infinite hierarchy");
    let union = interpolate(&[&h1, &h2], &[0.5, 0.5])?;
    let keys: BTreeSet<Place> = [&h1, &h2].iter().flat_map(|h| (0..h.node_count()).map(|n| h.path(n))).collect();
    let nodes: BTreeSet<Place> = (0..union.node_count()).map(|n| union.path(n)).collect();
    let defect = keys.symmetric_difference(&nodes).count() as f64;
    check(out, 3, "union_nodes_defect", defect, 0.0, "Thm 180: H is the union of H_1 and H_2");
    let expected = (nodes.len() + union.root_count()) / 2;
    check(out, 3, "union_leaves", union.leaves().len() as f64, expected as f64, "a forest of N nodes over R roots");
    let offset = union
        .positions
        .iter()
        .map(|q| uniform.positions.iter().map(|r| r.distance(*q)).fold(f64::INFINITY, f64::min))
        .fold(0.0, f64::max);
    check(out, 3, "vertex_offset", offset, 0.0, "H's vertices are vertices of the uniform refinement");
    let (l1, l2): (BTreeSet<Place>, BTreeSet<Place>) =
        (h1.leaves().into_iter().map(|n| h1.path(n)).collect(), h2.leaves().into_iter().map(|n| h2.path(n)).collect());
    let panels = vec![
        Panel {
            image: leaf_diagram(&uniform, &|_| PLAIN, None).top_view(p.size, &[]),
            caption: format!("the infinite hierarchy to level {levels}"),
        },
        Panel {
            image: leaf_diagram(&h1, &|_| FIRST, Some(&uniform)).top_view(p.size, &[]),
            caption: format!("H_1: {} triangles", h1.leaves().len()),
        },
        Panel {
            image: leaf_diagram(&h2, &|_| SECOND, Some(&uniform)).top_view(p.size, &[]),
            caption: format!("H_2: {} triangles", h2.leaves().len()),
        },
        Panel {
            image: leaf_diagram(&union, &|place| origin(&l1, &l2, place), Some(&uniform)).top_view(p.size, &[]),
            caption: format!("H = H_1 ∪ H_2: {} triangles", union.leaves().len()),
        },
        category_key(
            &[(FIRST, "leaf of H_1"), (SECOND, "leaf of H_2"), (BOTH, "leaf of both"), (FAINT, "infinite hierarchy")],
            p.size,
        ),
    ];
    let title = "Figure 8.7: two hierarchies inside one infinite hierarchy; H is their union";
    Ok(compose(&panels, 3, Some(title), None, BACKGROUND))
}

/// A smooth warp of the square: H₂'s geometric realization differs from H₁'s.
fn warp(q: DVec3) -> DVec3 {
    let (x, y) = (q.x, q.y);
    DVec3::new(x + 0.12 * (std::f64::consts::PI * y / 2.0).sin() * x * (2.0 - x), y + 0.1 * x * (2.0 - y) * y, 0.0)
}

/// Barycentric coordinates in node `t` of corner `corner` of its descendant `n` (level maps of
/// eq. 8.1 along the path from t to n).
fn in_ancestor(h: &TriangleHierarchy, t: NodeId, n: NodeId, corner: usize) -> [f64; 3] {
    let below = h.path(n).1[h.path(t).1.len()..].to_vec();
    let mut e = [0.0; 3];
    e[corner] = 1.0;
    below.iter().rev().fold(e, |acc, &w| level_map(w, acc))
}

fn descendants(h: &TriangleHierarchy, t: NodeId) -> Vec<NodeId> {
    let mut out = Vec::new();
    let mut stack = vec![t];
    while let Some(n) = stack.pop() {
        out.push(n);
        if let Some(c) = h.children(n) {
            stack.extend(c);
        }
    }
    out
}

fn combine(t: Tri, b: [f64; 3]) -> DVec3 {
    b[0] * t[0] + b[1] * t[1] + b[2] * t[2]
}

/// Figure 8.8.
pub(super) fn central_step(p: &PanelSize, out: &mut PointOutput) -> Result<Image, KindError> {
    let target = DVec3::new(0.75, 0.8, 0.0);
    let mut h1 = roots()?;
    refine_towards(&mut h1, target, 6)?;
    let mut h2 = roots()?;
    h2.refine_uniformly(&mut midpoint)?;
    for q in &mut h2.positions {
        *q = warp(*q);
    }
    // T: the leaf of H₂ whose flat counterpart contains the target, refined in H₁.
    let in1 = places(&h1, 0..h1.node_count());
    let t2 = h2
        .leaves()
        .into_iter()
        .find(|&n| {
            in1.get(&h2.path(n)).is_some_and(|&m| {
                h1.children(m).is_some() && {
                    let t = triangle(&h1, m);
                    let c = (t[0] + t[1] + t[2]) / 3.0;
                    c.distance(target) < 0.5
                }
            })
        })
        .ok_or_else(|| KindError("no leaf of H_2 is refined in H_1 near the target".into()))?;
    let t1 = in1[&h2.path(t2)];
    let below = descendants(&h1, t1);
    let level_offset = below
        .iter()
        .flat_map(|&n| (0..3).map(move |k| (n, k)))
        .map(|(n, k)| combine(triangle(&h1, t1), in_ancestor(&h1, t1, n, k)).distance(h1.positions[h1.vertices(n)[k]]))
        .fold(0.0, f64::max);
    check(out, 0, "level_map_offset", level_offset, 0.0, "eq. 8.1 on H_1's flat T (midpoint placement)");
    let at_h2 = interpolate(&[&h1, &h2], &[0.0, 1.0])?;
    let at_h1 = interpolate(&[&h1, &h2], &[1.0, 0.0])?;
    let half = interpolate(&[&h1, &h2], &[0.5, 0.5])?;
    let tu = node_at(&at_h2, &h2.path(t2))?;
    let step_offset = descendants(&at_h2, tu)
        .iter()
        .flat_map(|&n| (0..3).map(move |k| (n, k)))
        .map(|(n, k)| {
            combine(triangle(&h2, t2), in_ancestor(&at_h2, tu, n, k)).distance(at_h2.positions[at_h2.vertices(n)[k]])
        })
        .fold(0.0, f64::max);
    check(out, 2, "central_step_offset", step_offset, 0.0, "Thm 180's proof: b_2 in H_2's T gives v_2");
    // The union shares node numbering across weights; at H₁'s weight its nodes are H₁'s.
    let key_offset = (0..at_h1.node_count())
        .filter_map(|n| in1.get(&at_h1.path(n)).map(|&m| (n, m)))
        .flat_map(|(n, m)| (0..3).map(move |k| (n, m, k)))
        .map(|(n, m, k)| at_h1.positions[at_h1.vertices(n)[k]].distance(h1.positions[h1.vertices(m)[k]]))
        .fold(0.0, f64::max);
    check(out, 1, "key_offset", key_offset, 0.0, "Thm 180: at weights (1, 0) H is H_1");
    let in2 = places(&h2, 0..h2.node_count());
    let coarse = (0..half.node_count())
        .filter_map(|n| Some((n, *in2.get(&half.path(n))?, *in1.get(&half.path(n))?)))
        .flat_map(|(n, m2, m1)| (0..3).map(move |k| (n, m2, m1, k)))
        .map(|(n, m2, m1, k)| {
            let mean = 0.5 * (h1.positions[h1.vertices(m1)[k]] + h2.positions[h2.vertices(m2)[k]]);
            half.positions[half.vertices(n)[k]].distance(mean)
        })
        .fold(0.0, f64::max);
    check(out, 3, "coarse_vertex_offset", coarse, 0.0, "eq. 8.3 at common vertices: ½ v_1 + ½ v_2");

    // Pictures: T outlined thick in each; its subtree coloured.
    let subtree_fill = |h: &TriangleHierarchy, t: NodeId, colour: [f32; 3]| {
        let under: BTreeSet<NodeId> = descendants(h, t).into_iter().collect();
        move |n: NodeId| if under.contains(&n) { colour } else { PLAIN }
    };
    let draw = |h: &TriangleHierarchy, t: NodeId, colour: [f32; 3], caption: String| {
        let fill = subtree_fill(h, t, colour);
        let mut d = Diagram::default();
        for n in h.leaves() {
            d.triangles.push((triangle(h, n), fill(n)));
            d.outline(triangle(h, n).map(|q| q + DVec3::Z * 1e-3), EDGE, 1.0);
        }
        d.outline(triangle(h, t).map(|q| q + DVec3::Z * 2e-3), [0.0, 0.0, 0.0], 3.5);
        let c = triangle(h, t);
        d.labels.push(((c[0] + c[1] + c[2]) / 3.0 + DVec3::new(0.0, 0.0, 3e-3), "T".into()));
        Panel { image: d.top_view(p.size, &[]), caption }
    };
    let panels = vec![
        draw(&h1, t1, FIRST, format!("H_1: T refined, {} leaves below T", leaves_below(&h1, t1))),
        draw(&h2, t2, SECOND, "H_2: T a leaf (other geometry)".into()),
        draw(&at_h2, tu, BOTH, "H_1's subtree of T by level maps in H_2's T".into()),
        draw(&half, node_at(&half, &h2.path(t2))?, BOTH, "H(½) = ½ H_1 + ½ H_2".into()),
        category_key(&[(FIRST, "below T in H_1"), (SECOND, "T in H_2"), (BOTH, "the union below T")], p.size),
    ];
    let title = "Figure 8.8: the central interpolation step: H_1's refinement of T placed in H_2's T";
    Ok(compose(&panels, 3, Some(title), None, BACKGROUND))
}

fn leaves_below(h: &TriangleHierarchy, t: NodeId) -> usize {
    descendants(h, t).into_iter().filter(|&n| h.children(n).is_none()).count()
}

fn node_at(h: &TriangleHierarchy, place: &Place) -> Result<NodeId, KindError> {
    (0..h.node_count()).find(|&n| &h.path(n) == place).ok_or_else(|| KindError("T is missing from the union".into()))
}
