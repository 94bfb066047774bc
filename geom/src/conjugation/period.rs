//! Symmetry planes of a conjugate patch (Thm 141 (3)) and the O,C-TO period (thesis §5.6).
//!
//! Boundary arc k of the contour has Lie direction v_k; its conjugate boundary points lie in a
//! plane ⟨X, v_k⟩ = h_k. For the O,C-TO pentagon the planes of arcs 1, 3, 5 meet in the cube
//! centre O*; δ2 = h2 − ⟨O*, v2⟩ is the height of the handle top, δ4 = h4 − ⟨O*, v4⟩ that of the
//! outer plane (v2 = v4); period := sign(δ4)(δ2 − δ4), cube half-size a := |δ4|. The period is
//! invariant under X* ↦ −X* (global sign of the conjugation) and under translations. Its sign is
//! the thesis' (§5.6): negative when the top of the handle is below the outer symmetry plane, zero
//! when it lies in it. Since H = 1, a is the dimensionless mean curvature H·a.

use glam::{DMat3, DVec3};

use super::spherical::SphericalConjugate;
use super::{BoundaryLabel, ContourPatch};
use crate::error::{GeomError, Result};

/// The fitted symmetry plane of the conjugate of one contour arc.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArcPlane {
    /// Arc index k (0-based).
    pub arc: usize,
    /// Unit normal v_k (the arc's Lie direction).
    pub normal: DVec3,
    /// Mean of ⟨X*, v_k⟩ over the arc's conjugate boundary points.
    pub height: f64,
    /// max |⟨X*, v_k⟩ − height|: zero up to the harmonic-map tolerance by Thm 141.
    pub spread: f64,
    /// Number of conjugate boundary points on the arc.
    pub points: usize,
}

/// The plane of every arc of `patch`'s contour from the conjugate boundary points.
pub fn arc_planes(patch: &ContourPatch, conjugate: &SphericalConjugate) -> Result<Vec<ArcPlane>> {
    let n = patch.contour.arcs.len();
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); n];
    for (e, p) in conjugate.boundary_points.iter().enumerate() {
        if let Some(p) = p {
            let [a, b] = patch.mesh.edge_vertices(e);
            let k = patch.boundary_edge_arc(a, b).ok_or(GeomError::Degenerate {
                what: "patch",
                reason: format!("edge {e} = ({a}, {b}): boundary edge does not lie on one contour arc"),
            })?;
            values[k].push(p.dot(patch.contour.arcs[k].direction));
        }
    }
    (0..n)
        .map(|k| {
            let v = &values[k];
            if v.is_empty() {
                return Err(GeomError::Degenerate {
                    what: "patch",
                    reason: format!("arc {}: no boundary edge on this arc", k + 1),
                });
            }
            let height = v.iter().sum::<f64>() / v.len() as f64;
            let spread = v.iter().map(|x| (x - height).abs()).fold(0.0, f64::max);
            Ok(ArcPlane { arc: k, normal: patch.contour.arcs[k].direction, height, spread, points: v.len() })
        })
        .collect()
}

/// The O,C-TO period quantities (module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OctoPeriod {
    /// Cube centre O*: ⟨O*, v_k⟩ = h_k for k = 1, 3, 5.
    pub centre: DVec3,
    /// Handle-top height δ2.
    pub delta2: f64,
    /// Outer-plane height δ4.
    pub delta4: f64,
    /// sign(δ4)(δ2 − δ4); negative when the handle top is below the outer plane.
    pub period: f64,
    /// Cube half-size a = |δ4| (= H·a since H = 1).
    pub half_size: f64,
    /// period / a.
    pub normalized_period: f64,
    /// Largest plane spread over the five arcs (Thm 141 check).
    pub max_plane_spread: f64,
}

/// Period of a conjugate O,C-TO patch from its five arc planes.
pub fn octo_period(planes: &[ArcPlane]) -> Result<OctoPeriod> {
    if planes.len() != 5 {
        return Err(GeomError::InvalidParameter {
            name: "planes",
            value: planes.len().to_string(),
            reason: "the O,C-TO pentagon has five arcs".into(),
        });
    }
    let m = DMat3::from_cols(planes[0].normal, planes[2].normal, planes[4].normal).transpose();
    let det = m.determinant();
    if !(det.abs() > 1e-12) {
        return Err(GeomError::Degenerate {
            what: "symmetry planes",
            reason: format!("det = {det}: the planes of arcs 1, 3, 5 do not meet in one point"),
        });
    }
    let centre = m.inverse() * DVec3::new(planes[0].height, planes[2].height, planes[4].height);
    let delta2 = planes[1].height - centre.dot(planes[1].normal);
    let delta4 = planes[3].height - centre.dot(planes[3].normal);
    let period = delta4.signum() * (delta2 - delta4);
    let half_size = delta4.abs();
    let max_plane_spread = planes.iter().map(|p| p.spread).fold(0.0, f64::max);
    Ok(OctoPeriod {
        centre,
        delta2,
        delta4,
        period,
        half_size,
        normalized_period: period / half_size,
        max_plane_spread,
    })
}

/// Conjugate corner angles (Thm 141 (1)). At the corner between arcs k−1 and k the conjugate
/// boundary points adjacent to the corner, m_{k−1} (last of arc k−1) and m_k (first of arc k), are
/// joined to the point X_C of the line L = plane_{k−1} ∩ plane_k nearest to their mean; the angle
/// between the two chords projected onto L^⊥ is the angle between the planes' traces on the
/// surface, which equals the contour angle α or π − α depending on which wedge the patch occupies.
pub fn conjugate_corner_angles(
    patch: &ContourPatch,
    conjugate: &SphericalConjugate,
    planes: &[ArcPlane],
) -> Result<Vec<f64>> {
    let n = patch.contour.arcs.len();
    let mesh = &patch.mesh;
    (0..n)
        .map(|k| {
            let corner = patch
                .labels
                .iter()
                .position(|l| *l == BoundaryLabel::Corner(k))
                .ok_or(GeomError::Degenerate { what: "patch", reason: format!("corner {k}: missing corner vertex") })?;
            let out_edge = mesh.he_edge(mesh.vertex_halfedge(corner)); // boundary edge leaving the corner: arc k
            let last = mesh.outgoing(corner).last().unwrap_or(mesh.vertex_halfedge(corner));
            let in_edge = mesh.he_edge(mesh.prev(last)); // boundary edge arriving: arc k−1
            let (mk, mk1) = match (conjugate.boundary_points[out_edge], conjugate.boundary_points[in_edge]) {
                (Some(a), Some(b)) => (a, b),
                _ => {
                    return Err(GeomError::Degenerate {
                        what: "patch",
                        reason: format!("corner {k}: corner edges are not boundary edges"),
                    })
                }
            };
            let (pa, pb) = (&planes[(k + n - 1) % n], &planes[k]);
            let line = pa.normal.cross(pb.normal);
            let l = line.length();
            if !(l > 1e-12) {
                return Err(GeomError::Degenerate {
                    what: "symmetry planes",
                    reason: format!("corner {k}: adjacent symmetry planes are parallel"),
                });
            }
            let line = line / l;
            let perp = |x: DVec3| x - x.dot(line) * line;
            let a = perp(mk1);
            let b = perp(mk);
            // X_C's component ⊥ L is fixed by the two plane equations; along L it drops out.
            let m = glam::DMat3::from_cols(pa.normal, pb.normal, line).transpose();
            let xc = perp(m.inverse() * DVec3::new(pa.height, pb.height, 0.0));
            Ok((a - xc).angle_between(b - xc))
        })
        .collect()
}
