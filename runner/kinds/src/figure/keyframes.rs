//! Figure 8.11: interpolation between view-dependent keyframe representations H(t₁), H(t₂) of an
//! animated scene (thesis §8.4, View-Dependent Rendering; Thm 180).
//!
//! The scene: the "star" of Fig. 8.12 (r = 1 + 0.625 (x⁴ + y⁴ + z⁴ − 3/5) over the unit
//! sphere) and a camera flying on the circle C(t) = 2.4 (cos θ, sin θ, 0.3)/|·|, θ = 12° t. The
//! view-dependence computation: the icosahedron projected onto the star is Rivara-refined
//! (Alg. 177) at every leaf facing the camera (a corner p with (C − p)·p > 0) whose screen-space
//! error exceeds `pixels`; the screen-space error of a leaf is its centroid's distance from the
//! star, divided by the centroid's distance from the camera and times the focal length
//! f = 500 / tan 20° of a 1000-pixel screen with a 40° field of view (the size in pixels of the
//! deviation seen from C). Keys are computed at t₁ = 0 and t₂ = 1 only; the frame at t = ½ is
//! H(t) = ½H(t₁) + ½H(t₂) on the union of their trees (Thm 180), rendered without a
//! view-dependence computation of its own.
//!
//! Rows of the `data` table (panel 0 = H(t₁), 1 = H(t), 2 = H(t₂), 3 = the reference):
//! - `union_leaves`: H(t)'s leaves against (N + R)/2 for the N nodes of the union of the key trees
//!   over R roots (Thm 180);
//! - `leaves`: each hierarchy's leaves against 2V − 4, the face count of a triangulated sphere
//!   (Euler, χ = 2; equal iff its leaves form a closed conforming triangulation), and
//!   `hanging_vertices` (0);
//! - panel 1, against the reference — a view-dependent refinement computed at t directly:
//!   `screen_error`, the largest screen-space error seen from C(t) of the leaves facing C(t) (the
//!   reference's is at most `pixels` by construction); `share_over_tolerance`, the share of those
//!   leaves erring by more than `pixels` (the reference's: 0); `leaves_ratio`, H(t)'s leaves over
//!   the reference's (reference 1). Where only one key is fine, a union vertex is the mean of a
//!   point on the star and a point on the other key's coarse chord: the "minor error term" of
//!   §8.4, which grows with the camera's flight between keys.

use std::collections::BTreeSet;

use glam::DVec3;

use geom::hierarchy::{interpolate, NodeId, TriangleHierarchy};

use super::adaptive_family::hanging_vertices;
use super::common::{check, panel_size, BACKGROUND};
use super::diagrams::category_key;
use super::view_dependent::{leaf_panel, topological_nodes, CAMERA_MARK};
use crate::hierarchy::{deviation, refined_shape, Shape};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Image, View};

params! {
    /// Parameters of Fig. 8.11.
    pub struct Keyframes {
        /// Panel width and height in pixels.
        size: u32 = 620,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Screen-space tolerance of the view-dependent keys, in pixels of a 1000-pixel screen.
        pixels: f64 = 2.0,
    }
}

impl Keyframes {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        // Below half a pixel the keys need ~10⁵ leaves and the figure many seconds.
        in_range("pixels", self.pixels, 0.5..=100.0)
    }
}

const SHAPE: Shape = Shape::Star;
/// Distance of the camera from the star's centre.
const CAMERA_DISTANCE: f64 = 2.4;
/// Angle of the camera's flight from t = 0 to t = 1, degrees.
const FLIGHT_DEGREES: f64 = 12.0;

/// Focal length in pixels of a 1000-pixel screen with a 40° field of view.
fn focal_pixels() -> f64 {
    500.0 / 20f64.to_radians().tan()
}

/// Unit direction of the camera at time t.
fn camera_direction(t: f64) -> DVec3 {
    let a = (FLIGHT_DEGREES * t).to_radians();
    DVec3::new(a.cos(), a.sin(), 0.3).normalize()
}

/// Whether leaf n faces the camera at `eye` at one of its corners.
fn facing(h: &TriangleHierarchy, n: NodeId, eye: DVec3) -> bool {
    h.vertices(n).iter().any(|&v| (eye - h.positions[v]).dot(h.positions[v]) > 0.0)
}

/// Screen-space error of leaf n seen from `eye`, in pixels.
fn screen_error(h: &TriangleHierarchy, n: NodeId, eye: DVec3) -> f64 {
    let c = h.vertices(n).iter().map(|&v| h.positions[v]).sum::<DVec3>() / 3.0;
    focal_pixels() * deviation(h, n, SHAPE) / c.distance(eye)
}

/// The view-dependent key at time t: refined where it faces C(t) and errs by more than `pixels`.
fn key(t: f64, pixels: f64) -> Result<TriangleHierarchy, KindError> {
    let eye = CAMERA_DISTANCE * camera_direction(t);
    refined_shape(SHAPE, |h, n| facing(h, n, eye) && screen_error(h, n, eye) > pixels)
}

/// Screen-space errors seen from C(t) of the leaves of `h` facing C(t).
fn screen_errors(h: &TriangleHierarchy, t: f64) -> Vec<f64> {
    let eye = CAMERA_DISTANCE * camera_direction(t);
    h.leaves().into_iter().filter(|&n| facing(h, n, eye)).map(|n| screen_error(h, n, eye)).collect()
}

fn largest(errors: &[f64]) -> f64 {
    errors.iter().copied().fold(0.0, f64::max)
}

/// Share of `errors` above `pixels`.
fn share_over(errors: &[f64], pixels: f64) -> f64 {
    errors.iter().filter(|&&e| e > pixels).count() as f64 / errors.len().max(1) as f64
}

/// Figure 8.11: keys H(t₁), H(t₂), the interpolated frame H(t) and the reference computed at t.
pub(super) fn keyframe_interpolation(p: &Keyframes, out: &mut PointOutput) -> Result<Image, KindError> {
    let (t1, t, t2) = (0.0, 0.5, 1.0);
    let keys = [key(t1, p.pixels)?, key(t2, p.pixels)?];
    let refs: Vec<&TriangleHierarchy> = keys.iter().collect();
    let frame = interpolate(&refs, &[1.0 - t, t])?;
    let direct = key(t, p.pixels)?;
    let union: BTreeSet<_> = keys.iter().flat_map(topological_nodes).collect();
    let expected = (union.len() + frame.root_count()) / 2;
    check(out, 1, "union_leaves", frame.leaves().len() as f64, expected as f64, "Thm 180: the union of the key trees");
    for (panel, h) in [(0, &keys[0]), (1, &frame), (2, &keys[1]), (3, &direct)] {
        let s = h.leaf_surface()?;
        let sphere_faces = (2 * s.mesh.vertex_count()).saturating_sub(4);
        check(out, panel, "leaves", h.leaves().len() as f64, sphere_faces as f64, "Euler: 2V − 4 faces of a sphere");
        check(out, panel, "hanging_vertices", hanging_vertices(h) as f64, 0.0, "Thm 180: H(t) satisfies (B)");
    }
    let src = "§8.4: the reference, refined for C(t) directly";
    let (interpolated, reference) = (screen_errors(&frame, t), screen_errors(&direct, t));
    check(out, 1, "screen_error", largest(&interpolated), largest(&reference), src);
    let over = share_over(&interpolated, p.pixels);
    check(out, 1, "share_over_tolerance", over, share_over(&reference, p.pixels), src);
    let ratio = frame.leaves().len() as f64 / direct.leaves().len() as f64;
    check(out, 1, "leaves_ratio", ratio, 1.0, "§8.4: leaves of the reference computed at t");
    let view = View { distance: 3.0, ..View::new(-80.0, 30.0, "") };
    let cameras = [t1, t, t2].map(|s| CAMERA_DISTANCE * camera_direction(s));
    let caption = |name: &str, h: &TriangleHierarchy| format!("{name}: {} triangles", h.leaves().len());
    let panels = vec![
        leaf_panel(p.size, &keys[0], &view, Some(camera_direction(t1)), &cameras, caption("H(t_1)", &keys[0]))?,
        leaf_panel(p.size, &frame, &view, Some(camera_direction(t)), &cameras, caption("H(t) interpolated", &frame))?,
        leaf_panel(p.size, &keys[1], &view, Some(camera_direction(t2)), &cameras, caption("H(t_2)", &keys[1]))?,
        leaf_panel(
            p.size,
            &direct,
            &view,
            Some(camera_direction(t)),
            &cameras,
            caption("t computed directly", &direct),
        )?,
        category_key(&[(CAMERA_MARK, "camera at t_1, t, t_2")], p.size),
    ];
    let title = "Fig. 8.11: view-dependent keyframes H(t_1), H(t_2) and the interpolated H(t)";
    Ok(compose(&panels, 3, Some(title), None, BACKGROUND))
}
