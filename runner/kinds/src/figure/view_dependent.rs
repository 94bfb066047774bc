//! Figures 8.9, 8.10 and 8.12: view-dependent key hierarchies (thesis §8.4) and their
//! interpolation (Thm 180, eq. 8.5), with the identities each picture shows in the `data` table:
//! the interpolated hierarchy is the union of the key trees and equals a key at that key's
//! weight (8.9, 8.12), every leaf facing the camera meets the tolerance (8.10), and the
//! interpolation is continuous across the parameter domain's interior edges (8.12).

use glam::DVec3;

use geom::hierarchy::{interpolate, NodeId, TriangleHierarchy};

use super::common::{check, options, panel_size, render_mesh, BACKGROUND, SURFACE};
use crate::hierarchy::{area, deviation, key_hierarchy, Shape};
use polycmc_engine::kind::{KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, draw_scene, Image, Panel, Polyline, Scene, View, Wireframe};

params! {
    /// Parameters of Figs. 8.9, 8.10 and 8.12.
    pub struct ViewDependent {
        /// Panel width and height in pixels.
        size: u32 = 620,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Refinement tolerance of the view-dependent hierarchies (8.12 refines its keys to twice it).
        tolerance: f64 = 0.01,
    }
}

impl ViewDependent {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        if !(self.tolerance >= 1e-4 && self.tolerance < 1.0) {
            return Err(Rejection::new("tolerance", "must be in [1e-4, 1)"));
        }
        Ok(())
    }
}

pub(super) const CAMERA_MARK: [f32; 3] = [0.1, 0.45, 0.85];

/// The leaves of `h` from `view`, with a line from `camera` (if any) towards the centre, framed
/// to hold the shape and the points `frame`.
pub(super) fn leaf_panel(
    size: u32,
    h: &TriangleHierarchy,
    view: &View,
    camera: Option<DVec3>,
    frame: &[DVec3],
    caption: String,
) -> Result<Panel, KindError> {
    let mesh = render_mesh(&h.leaf_surface()?);
    let curves: Vec<Polyline> = camera
        .into_iter()
        .map(|c| Polyline { width: 3.0, ..Polyline::new(vec![2.4 * c, 1.15 * c], CAMERA_MARK) })
        .collect();
    let scene = Scene { colour: SURFACE, ..Scene::new(&mesh) }
        .wireframe(Wireframe { colour: [0.2, 0.2, 0.3], width: 0.6 })
        .curves(&curves);
    let framed: Vec<DVec3> = mesh.positions.iter().chain(frame).copied().collect();
    Ok(Panel { image: draw_scene(&scene, &view.camera(&framed), &options(size)), caption })
}

/// (root, path) of every node of `h`: its place in the infinite Rivara hierarchy (Thm 179).
pub(super) fn topological_nodes(h: &TriangleHierarchy) -> std::collections::BTreeSet<(NodeId, Vec<usize>)> {
    (0..h.node_count()).map(|n| h.path(n)).collect()
}

/// Figure 8.9: two keyframes of the unit sphere refined where they face their cameras, and the
/// interpolation at the midpoint time (Thm 180 with weights ½, ½).
pub(super) fn sphere_keyframes(p: &ViewDependent, out: &mut PointOutput) -> Result<Image, KindError> {
    let cameras = [DVec3::new(1.0, -0.6, 0.3).normalize(), DVec3::new(-0.6, 1.0, 0.3).normalize()];
    let keys: Vec<TriangleHierarchy> =
        cameras.iter().map(|&c| key_hierarchy(Shape::Sphere, Some(c), p.tolerance)).collect::<Result<_, _>>()?;
    let refs: Vec<&TriangleHierarchy> = keys.iter().collect();
    let middle = interpolate(&refs, &[0.5, 0.5])?;
    // Thm 180: the interpolated hierarchy is the union of the keys' trees; a forest with N nodes
    // over R roots has (N + R)/2 leaves.
    let union: std::collections::BTreeSet<_> = keys.iter().flat_map(topological_nodes).collect();
    let expected = (union.len() + middle.root_count()) / 2;
    check(out, 1, "union_leaves", middle.leaves().len() as f64, expected as f64, "Thm 180: the union of the key trees");
    check(
        out,
        1,
        "conforming",
        f64::from(u8::from(middle.is_conforming())),
        1.0,
        "Thm 179: keys refined by Rivara stay compatible",
    );
    for (i, key) in keys.iter().enumerate() {
        let mut w = [0.0; 2];
        w[i] = 1.0;
        let end = area(&interpolate(&refs, &w)?)?;
        let defect = (end - area(key)?).abs() / area(key)?;
        check(
            out,
            if i == 0 { 0 } else { 2 },
            &format!("key{i}_area_defect"),
            defect,
            0.0,
            "Thm 180: at a key's weight the union has the key's shape",
        );
    }
    let view = View { distance: 3.0, ..View::new(-10.0, 20.0, "") };
    let frame = cameras.map(|c| 2.4 * c);
    let panels = vec![
        leaf_panel(
            p.size,
            &keys[0],
            &view,
            Some(cameras[0]),
            &frame,
            format!("t_1: {} triangles", keys[0].leaves().len()),
        )?,
        leaf_panel(p.size, &middle, &view, None, &frame, format!("t: {} triangles", middle.leaves().len()))?,
        leaf_panel(
            p.size,
            &keys[1],
            &view,
            Some(cameras[1]),
            &frame,
            format!("t_2: {} triangles", keys[1].leaves().len()),
        )?,
    ];
    // Lengths in radii of the unit sphere; the blue line runs from each key's camera.
    let title = format!(
        "Fig. 8.9: keyframes of the unit sphere (deviation ≤ {} radii where facing the camera, blue), \
         interpolated at t = (t_1 + t_2)/2",
        p.tolerance
    );
    Ok(compose(&panels, 3, Some(&title), None, BACKGROUND))
}

/// Figure 8.10: an ellipsoid refined only where it faces the camera, seen from behind (coarse)
/// and from the camera (fine).
pub(super) fn front_and_back(p: &ViewDependent, out: &mut PointOutput) -> Result<Image, KindError> {
    let camera = DVec3::X;
    let h = key_hierarchy(Shape::Ellipsoid, Some(camera), p.tolerance)?;
    let facing = |n: NodeId| h.vertices(n).iter().any(|&v| h.positions[v].normalize().dot(camera) > 0.0);
    let leaves = h.leaves();
    let front = leaves.iter().filter(|&&n| facing(n)).map(|&n| deviation(&h, n, Shape::Ellipsoid)).fold(0.0, f64::max);
    check(
        out,
        1,
        "front_deviation_margin",
        (front - p.tolerance).max(0.0),
        0.0,
        "§8.4: leaves facing the camera meet the tolerance (0 = all do)",
    );
    let back = leaves.iter().filter(|&&n| !facing(n)).map(|&n| deviation(&h, n, Shape::Ellipsoid)).fold(0.0, f64::max);
    let ico = key_hierarchy(Shape::Ellipsoid, None, 1.0 - 1e-9)?;
    let coarse = ico.leaves().iter().map(|&n| deviation(&ico, n, Shape::Ellipsoid)).fold(0.0, f64::max);
    check(out, 0, "back_deviation", back, coarse, "the back keeps (at most) the root icosahedron's deviation");
    let panels = vec![
        leaf_panel(p.size, &h, &View::new(180.0, 15.0, ""), None, &[], "back: coarse".into())?,
        leaf_panel(p.size, &h, &View::new(0.0, 15.0, ""), None, &[], "from the camera".into())?,
    ];
    Ok(compose(&panels, 2, Some("Fig. 8.10: view-dependent hierarchy"), None, BACKGROUND))
}

/// Figure 8.12: keys at the corners (ellipsoid, cushion = superellipsoid, star, bone) and the
/// centre (sphere) of the parameter square, split into the four triangles (corner, next corner,
/// centre); each key refined uniformly to `tolerance` (different combinatorics). The 3 × 3
/// panels show H(b) = b₁H₁ + b₂H₂ + b₃H₃ (eq. 8.5) at the corners, edge midpoints and centre.
pub(super) fn two_parameter_family(p: &ViewDependent, out: &mut PointOutput) -> Result<Image, KindError> {
    let shapes = [Shape::Ellipsoid, Shape::Superellipsoid, Shape::Star, Shape::Bone, Shape::Sphere];
    let keys: Vec<TriangleHierarchy> =
        shapes.iter().map(|&s| key_hierarchy(s, None, 2.0 * p.tolerance)).collect::<Result<_, _>>()?;
    // Corners of the square, counter-clockwise from (0, 0); key 4 at (½, ½).
    let corners = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    // H at a domain point given as weights on the three keys of domain triangle t.
    let at = |t: usize, b: [f64; 3]| -> Result<TriangleHierarchy, KindError> {
        let refs = [&keys[t], &keys[(t + 1) % 4], &keys[4]];
        Ok(interpolate(&refs, &b)?)
    };
    let view = View { distance: 3.0, ..View::new(-50.0, 25.0, "") };
    let mut panels = Vec::new();
    let mut worst_key: f64 = 0.0;
    let mut worst_union: f64 = 0.0;
    for j in (0..3).rev() {
        for i in 0..3 {
            let (x, y) = (i as f64 / 2.0, j as f64 / 2.0);
            // The domain triangle holding (x, y) and its barycentric coordinates there.
            let t = (0..4)
                .find(|&t| barycentric(corners[t], corners[(t + 1) % 4], [x, y]).iter().all(|&b| b >= -1e-12))
                .unwrap_or(0);
            let b = barycentric(corners[t], corners[(t + 1) % 4], [x, y]);
            let h = at(t, b)?;
            let union: std::collections::BTreeSet<_> =
                [&keys[t], &keys[(t + 1) % 4], &keys[4]].iter().flat_map(|k| topological_nodes(k)).collect();
            worst_union =
                worst_union.max((h.leaves().len() as f64 - ((union.len() + h.root_count()) / 2) as f64).abs());
            if let Some(k) = b.iter().position(|&w| w == 1.0) {
                let key = [t, (t + 1) % 4, 4][k];
                worst_key = worst_key.max((area(&h)? - area(&keys[key])?).abs() / area(&keys[key])?);
            }
            panels.push(leaf_panel(
                p.size,
                &h,
                &view,
                None,
                &[],
                format!("({x}, {y}): {} triangles", h.leaves().len()),
            )?);
        }
    }
    check(out, 0, "key_area_defect", worst_key, 0.0, "eq. 8.5: at a domain vertex H(b) is that vertex's key");
    check(out, 0, "union_leaves_defect", worst_union, 0.0, "Thm 180: H(b) lives on the union of its three keys' trees");
    // Continuity across the interior domain edge from corner 1 to the centre: the same point
    // from both adjacent triangles gives the same surface (areas agree), although the two unions
    // differ in combinatorics.
    let left = at(0, [0.0, 0.5, 0.5])?;
    let right = at(1, [0.5, 0.0, 0.5])?;
    let jump = (area(&left)? - area(&right)?).abs() / area(&left)?;
    check(out, 1, "edge_area_jump", jump, 0.0, "Thm 180 / Fig. 8.12: continuous across domain edges");
    let conforming = f64::from(u8::from(left.is_conforming() && right.is_conforming()));
    check(out, 1, "conforming", conforming, 1.0, "Thm 179: keys with the same marked roots stay compatible");
    Ok(compose(&panels, 3, Some("Fig. 8.12: a two-parameter family of hierarchies"), None, BACKGROUND))
}

/// Barycentric coordinates of `q` in the domain triangle (a, b, centre (½, ½)).
fn barycentric(a: [f64; 2], b: [f64; 2], q: [f64; 2]) -> [f64; 3] {
    let c = [0.5, 0.5];
    let det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    let lb = ((q[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (q[1] - a[1])) / det;
    let lc = ((b[0] - a[0]) * (q[1] - a[1]) - (q[0] - a[0]) * (b[1] - a[1])) / det;
    [1.0 - lb - lc, lb, lc]
}
