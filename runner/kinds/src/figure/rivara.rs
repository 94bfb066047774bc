//! Figures 8.2–8.5: Rivara bisection (thesis §8.2, Alg. 177) drawn as flat diagrams of a
//! [`TriangleHierarchy`] — each leaf's refinement edge (opposite its first vertex) in red, marked
//! triangles red, closure triangles blue — with the identities each picture shows in the `data`
//! table: the new vertex at the midpoint of the refinement edge, the children's halved areas and
//! inherited refinement edges (8.2), two steps giving the 4-1 split's vertices (8.3), a
//! conforming refined disk whose angles stay above half the smallest initial angle (8.4), and the
//! level maps of eq. 8.1 (8.5).

use glam::DVec3;

use geom::hierarchy::{level_map, NodeId, TriangleHierarchy};
use geom::{surfaces, Surface};

use super::common::{check, options, render_mesh, PanelSize, BACKGROUND};
use polycmc_engine::kind::{KindError, PointOutput};
use polycmc_render::{
    compose, draw_scene, draw_text, Canvas, ColourMap, Image, Panel, Polyline, RenderOptions, ScalarField, Scene,
    Shading, Values, View, Wireframe,
};

const REFINEMENT_EDGE: [f32; 3] = [0.85, 0.1, 0.1];
const MARKED: f64 = 0.55;
const CLOSURE: f64 = -0.45;

/// The leaf triangulation of `h` seen from above, faces coloured by `shade` (0 white, > 0 red,
/// < 0 blue), each leaf's refinement edge (opposite its first vertex) in red, inset towards
/// the leaf's centroid so that the two triangles at an edge show their own marks.
fn hierarchy_panel(p: &PanelSize, h: &TriangleHierarchy, shade: &[f64], caption: String) -> Result<Panel, KindError> {
    let s = h.leaf_surface()?;
    let mesh = render_mesh(&s);
    let leaves = h.leaves();
    let curves: Vec<Polyline> = leaves
        .iter()
        .map(|&n| {
            let [i, j, k] = h.vertices(n).map(|v| h.positions[v]);
            let c = (i + j + k) / 3.0;
            let inset = |q: DVec3| q + 0.12 * (c - q);
            Polyline { width: 2.5, ..Polyline::new(vec![inset(j), inset(k)], REFINEMENT_EDGE) }
        })
        .collect();
    let field = ScalarField::new(Values::Face(shade.to_vec()), ColourMap::Diverging, "").with_range(-1.0, 1.0);
    let scene =
        Scene::new(&mesh).scalar(&field).wireframe(Wireframe { colour: [0.1, 0.1, 0.15], width: 1.0 }).curves(&curves);
    let view = View { distance: 3.4, ..View::new(-90.0, 90.0, "") };
    Ok(Panel { image: draw_scene(&scene, &view.camera(&mesh.positions), &flat_options(p.size)), caption })
}

fn flat_options(size: u32) -> RenderOptions {
    RenderOptions { shading: Shading::Flat, ..options(size) }
}

/// The triangle of Figs. 8.2/8.3/8.5: first vertex i at the top, refinement edge (j, k) below.
fn single_triangle() -> TriangleHierarchy {
    let positions = vec![DVec3::new(0.45, 0.85, 0.0), DVec3::new(0.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)];
    TriangleHierarchy::from_marked_roots(positions, &[[0, 1, 2]])
}

fn midpoint(a: DVec3, b: DVec3) -> DVec3 {
    0.5 * (a + b)
}

fn triangle_area(h: &TriangleHierarchy, n: NodeId) -> f64 {
    let [a, b, c] = h.vertices(n).map(|v| h.positions[v]);
    0.5 * (b - a).cross(c - a).length()
}

/// Figure 8.2.
pub(super) fn rivara_children(p: &PanelSize, out: &mut PointOutput) -> Result<Image, KindError> {
    let mut h = single_triangle();
    let mut panels = vec![hierarchy_panel(p, &h, &[0.0], "refinement edge".into())?];
    h.refine(&[0], &mut midpoint)?;
    let [c0, c1] = h.children(0).ok_or_else(|| KindError("the root was not bisected".into()))?;
    let [i, j, k] = h.vertices(0);
    let l = h.midpoint(j, k).ok_or_else(|| KindError("no vertex on the refinement edge".into()))?;
    check(
        out,
        1,
        "new_vertex_offset",
        h.positions[l].distance(midpoint(h.positions[j], h.positions[k])),
        0.0,
        "Alg. 177: the new vertex is the refinement edge's midpoint",
    );
    let half = "bisection halves the parent (flat, midpoint placement)";
    check(out, 1, "child0_area_ratio", triangle_area(&h, c0) / triangle_area(&h, 0), 0.5, half);
    check(out, 1, "child1_area_ratio", triangle_area(&h, c1) / triangle_area(&h, 0), 0.5, half);
    // Fig. 8.5: children {l, k, i} and {l, i, j}, so their refinement edges (opposite l) are the
    // parent's two other edges (k, i) and (i, j).
    let inherited = h.vertices(c0) == [l, k, i] && h.vertices(c1) == [l, i, j];
    check(out, 1, "children_inherit_edges", f64::from(u8::from(inherited)), 1.0, "§8.2: children {l, k, i}, {l, i, j}");
    panels.push(hierarchy_panel(p, &h, &[0.0; 2], "children".into())?);
    h.refine_uniformly(&mut midpoint)?;
    panels.push(hierarchy_panel(p, &h, &vec![0.0; h.leaves().len()], "next level".into())?);
    Ok(compose(&panels, 3, Some("Fig. 8.2: bisection at the refinement edge"), None, BACKGROUND))
}

/// Figure 8.3.
pub(super) fn rivara_twice(p: &PanelSize, out: &mut PointOutput) -> Result<Image, KindError> {
    let mut h = single_triangle();
    let corners: Vec<DVec3> = h.positions.clone();
    let mut panels = vec![hierarchy_panel(p, &h, &[0.0], "level 0".into())?];
    for level in 1..=2 {
        h.refine_uniformly(&mut midpoint)?;
        panels.push(hierarchy_panel(p, &h, &vec![0.0; h.leaves().len()], format!("Rivara × {level}"))?);
    }
    // The 4-1 split of the same triangle: corners and the three edge midpoints.
    let mids = [midpoint(corners[1], corners[2]), midpoint(corners[2], corners[0]), midpoint(corners[0], corners[1])];
    let split_positions: Vec<DVec3> = corners.iter().chain(&mids).copied().collect();
    let split = Surface::new(split_positions.clone(), vec![[0, 5, 4], [5, 1, 3], [4, 3, 2], [3, 4, 5]])?;
    let four = TriangleHierarchy::from_marked_roots(split.positions.clone(), split.mesh.faces());
    panels.push(hierarchy_panel(p, &four, &[0.0; 4], "4-1 split".into())?);
    check(
        out,
        2,
        "vertices_after_two_steps",
        h.positions.len() as f64,
        split_positions.len() as f64,
        "Fig. 8.3: two Rivara steps insert the vertices of a 4-1 split",
    );
    let offset = h
        .positions
        .iter()
        .map(|q| split_positions.iter().map(|r| q.distance(*r)).fold(f64::INFINITY, f64::min))
        .fold(0.0, f64::max);
    check(out, 2, "vertex_set_offset", offset, 0.0, "Fig. 8.3: the same vertices as the 4-1 split");
    check(out, 2, "conforming", f64::from(u8::from(h.is_conforming())), 1.0, "Alg. 177 ends conforming");
    Ok(compose(&panels, 4, Some("Fig. 8.3: two Rivara steps and the 4-1 split"), None, BACKGROUND))
}

/// Smallest corner angle (radians) of the leaves of `h`.
fn min_angle(h: &TriangleHierarchy) -> f64 {
    h.leaves()
        .iter()
        .flat_map(|&n| {
            let q = h.vertices(n).map(|v| h.positions[v]);
            (0..3).map(move |i| (q[(i + 1) % 3] - q[i]).angle_between(q[(i + 2) % 3] - q[i]))
        })
        .fold(f64::INFINITY, f64::min)
}

/// Figure 8.4: a 4 × 3 grid, two triangles marked, one step of Alg. 177.
pub(super) fn rivara_step(p: &PanelSize, out: &mut PointOutput) -> Result<Image, KindError> {
    let grid = surfaces::rectangle_grid(4.0, 3.0, 4, 3, surfaces::DiagonalPattern::Alternating)?;
    let mut h = TriangleHierarchy::from_surface(&grid);
    let marked: Vec<NodeId> = vec![9, 14];
    let before: Vec<f64> = (0..h.root_count()).map(|n| if marked.contains(&n) { MARKED } else { 0.0 }).collect();
    let angle0 = min_angle(&h);
    let mut panels = vec![hierarchy_panel(p, &h, &before, "marked".into())?];
    h.refine(&marked, &mut midpoint)?;
    let shade: Vec<f64> = h
        .leaves()
        .iter()
        .map(|&n| {
            let (root, steps) = h.path(n);
            match (marked.contains(&root), steps.is_empty()) {
                (_, true) => 0.0,
                (true, false) => MARKED,
                (false, false) => CLOSURE,
            }
        })
        .collect();
    panels.push(hierarchy_panel(p, &h, &shade, "after one step".into())?);
    let s = h.leaf_surface()?;
    check(out, 1, "conforming", f64::from(u8::from(h.is_conforming())), 1.0, "Alg. 177: the result is conforming");
    check(out, 1, "euler_characteristic", s.mesh.euler_characteristic() as f64, 1.0, "a refined disk stays a disk");
    let used: std::collections::BTreeSet<usize> = h.leaves().iter().flat_map(|&n| h.vertices(n)).collect();
    check(out, 1, "all_vertices_used", used.len() as f64, h.positions.len() as f64, "no hanging vertex");
    let margin = (0.5 - min_angle(&h) / angle0).max(0.0);
    check(out, 1, "angle_bound_margin", margin, 0.0, "§8.1: angles stay ≥ half the smallest initial angle (0 = holds)");
    let shade = |v: f64| ColourMap::Diverging.at(0.5 * (v + 1.0));
    let key = ScalarField::categories(
        "",
        &[
            ("marked", shade(MARKED)),
            ("closure", shade(CLOSURE)),
            ("unrefined", shade(0.0)),
            ("refinement edge", REFINEMENT_EDGE),
        ],
    );
    Ok(compose(&panels, 2, Some("Fig. 8.4: one Rivara step"), Some(&key), BACKGROUND))
}

/// Figure 8.5: the children {l, k, i}, {l, i, j} of {i, j, k} with their vertex numbers 1, 2, 3;
/// the refinement edge is opposite vertex 1.
pub(super) fn rivara_numbering(p: &PanelSize, out: &mut PointOutput) -> Result<Image, KindError> {
    let mut h = single_triangle();
    let mut panels = Vec::new();
    for step in 0..2 {
        if step == 1 {
            h.refine(&[0], &mut midpoint)?;
        }
        let leaves = h.leaves();
        let mut panel =
            hierarchy_panel(p, &h, &vec![0.0; leaves.len()], ["{i, j, k}", "{l, k, i}, {l, i, j}"][step].into())?;
        label_corners(p, &h, &leaves, &mut panel.image)?;
        panels.push(panel);
    }
    // Eq. 8.1: the level maps send each child's corners to their barycentric coordinates in the
    // parent; the points they give coincide with the child's vertices (flat, midpoint placement).
    let parent = h.vertices(0).map(|v| h.positions[v]);
    let children = h.children(0).ok_or_else(|| KindError("the root was not bisected".into()))?;
    let mut offset: f64 = 0.0;
    for (which, &c) in children.iter().enumerate() {
        for (corner, &v) in h.vertices(c).iter().enumerate() {
            let mut e = [0.0; 3];
            e[corner] = 1.0;
            let b = level_map(which, e);
            let q = b[0] * parent[0] + b[1] * parent[1] + b[2] * parent[2];
            offset = offset.max(q.distance(h.positions[v]));
        }
    }
    check(out, 1, "level_map_offset", offset, 0.0, "eq. 8.1 level maps (children in the order of Fig. 8.5)");
    Ok(compose(&panels, 2, Some("Fig. 8.5: refinement edge opposite 1"), None, BACKGROUND))
}

/// Writes 1, 2, 3 inside each leaf near its first, second and third vertex.
fn label_corners(p: &PanelSize, h: &TriangleHierarchy, leaves: &[NodeId], img: &mut Image) -> Result<(), KindError> {
    let s = h.leaf_surface()?;
    let view = View { distance: 3.4, ..View::new(-90.0, 90.0, "") };
    let canvas = Canvas::new(&view.camera(&s.positions), &flat_options(p.size));
    for &n in leaves {
        let q = h.vertices(n).map(|v| h.positions[v]);
        let c = (q[0] + q[1] + q[2]) / 3.0;
        for (k, &corner) in q.iter().enumerate() {
            if let Some((x, y)) = canvas.pixel_of(corner + 0.3 * (c - corner)) {
                let size = (p.size / 14).max(9);
                draw_text(
                    img,
                    x as i64 - size as i64 / 4,
                    y as i64 - size as i64 / 2,
                    &(k + 1).to_string(),
                    size,
                    [20, 20, 120, 255],
                );
            }
        }
    }
    Ok(())
}
