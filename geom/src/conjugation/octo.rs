//! The O,C-TO period problem (thesis §5.6, Alg. 144): contour (Remark 115; derived in the `s3::contour` module doc) → Pinkall–Polthier
//! iteration in S³ (§5.3) → conjugation of the last harmonic map (Thm 137) → arc planes and period
//! (Thm 141; derived in the `period` module doc), with the checks of Thm 141 on every evaluation, and the root of the period along
//! a one-parameter family t(τ) = t0 + τ(t1 − t0) of contours at fixed l1 ([`OctoFamily`]).

use glam::DVec3;

use super::patch_mesh::conjugate_midpoint_mesh;
use super::period::{arc_planes, conjugate_corner_angles, octo_period, ArcPlane, OctoPeriod};
use super::root_bracket::brent_root;
use super::spherical::{conjugate_s3, SphericalConjugate};
use super::{pentagon_mesh, ContourPatch, PlanarPolygonMesh};
use crate::error::{GeomError, Result};
use crate::harmonic::{pinkall_polthier_s3, HarmonicOptions, StepLog};
use crate::s3::{close_octo_contour, Branch, SphericalContour};

/// Fixed data of an O,C-TO computation.
#[derive(Debug, Clone)]
pub struct OctoSetup {
    /// Length of arc 1 (the contour size).
    pub l1: f64,
    /// Side of the family.
    pub branch: Branch,
    /// The planar pentagon mesh (its combinatorics are the same for every contour).
    pub mesh: PlanarPolygonMesh,
    /// Harmonic-map steps of the Pinkall–Polthier iteration.
    pub steps: usize,
    /// Solver tolerance.
    pub options: HarmonicOptions,
    /// Largest allowed plane spread (Thm 141 (3)) before an evaluation is rejected.
    pub plane_tolerance: f64,
}

impl OctoSetup {
    /// A setup with a `triangles`-triangle pentagon mesh built for the Euclidean reference polygon
    /// at t = 0.2 (sides 1, 0.2, √2, 0.8, √2).
    pub fn new(l1: f64, branch: Branch, triangles: usize, steps: usize) -> Result<Self> {
        crate::error::require_positive("l1", l1)?;
        crate::error::require_at_least("steps", steps, 1)?;
        let r = 2f64.sqrt();
        let mesh = pentagon_mesh(triangles, [1.0, 0.2, r, 0.8, r])?;
        // 1e-9: four orders above the gradient tolerance times the weight scale; Thm 141 makes
        // the spread vanish with the balancing residual.
        Ok(OctoSetup { l1, branch, mesh, steps, options: HarmonicOptions::default(), plane_tolerance: 1e-9 })
    }
}

/// One evaluation of the period at handle ratio t.
#[derive(Debug, Clone)]
pub struct OctoEvaluation {
    /// t = l2/l1.
    pub t: f64,
    /// The closed contour.
    pub contour: SphericalContour,
    /// The mesh placed on it (M_0).
    pub patch: ContourPatch,
    /// Pinkall–Polthier log.
    pub log: Vec<StepLog>,
    /// Domain of the last harmonic map (M_n), whose cot weights the conjugate uses.
    pub domain: Vec<glam::DVec4>,
    /// Image of the last harmonic map (M_{n+1}).
    pub image: Vec<glam::DVec4>,
    /// Conjugate of the last harmonic map.
    pub conjugate: SphericalConjugate,
    /// The five arc planes.
    pub planes: Vec<ArcPlane>,
    /// Period quantities.
    pub period: OctoPeriod,
    /// Contour corner angles (Remark 115).
    pub contour_angles: Vec<f64>,
    /// Conjugate corner angles (Thm 141 (1)).
    pub conjugate_angles: Vec<f64>,
}

impl OctoEvaluation {
    /// max over corners of |conjugate angle − contour angle|.
    pub fn max_angle_error(&self) -> f64 {
        self.contour_angles.iter().zip(&self.conjugate_angles).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)
    }
}

/// Conjugates F: domain → image on the patch and checks Thm 141.
fn conjugate_and_check(
    setup: &OctoSetup,
    patch: &ContourPatch,
    weights: &[f64],
    image: &[glam::DVec4],
) -> Result<(SphericalConjugate, Vec<ArcPlane>, OctoPeriod, Vec<f64>)> {
    patch.check_boundary_order(image)?;
    let conjugate = conjugate_s3(&patch.mesh, weights, image)?;
    let planes = arc_planes(patch, &conjugate)?;
    let period = octo_period(&planes)?;
    if !(period.max_plane_spread <= setup.plane_tolerance) {
        return Err(GeomError::NotConverged {
            method: "Thm 141 plane check",
            detail: format!(
                "conjugate boundary leaves its plane by {:e} > {:e}",
                period.max_plane_spread, setup.plane_tolerance
            ),
        });
    }
    let angles = conjugate_corner_angles(patch, &conjugate, &planes)?;
    Ok((conjugate, planes, period, angles))
}

/// Period of the O,C-TO patch at handle ratio t.
pub fn evaluate_octo(setup: &OctoSetup, t: f64) -> Result<OctoEvaluation> {
    let contour = close_octo_contour(setup.l1, t, setup.branch)?;
    let patch = ContourPatch::place(&setup.mesh, &contour)?;
    let pp = pinkall_polthier_s3(&patch.mesh, &patch.constraints, &patch.positions, setup.steps, setup.options)?;
    let (conjugate, planes, period, conjugate_angles) = conjugate_and_check(setup, &patch, &pp.weights, &pp.image)?;
    let contour_angles = contour.corner_angles();
    let out = OctoEvaluation {
        t,
        contour,
        patch,
        log: pp.log,
        domain: pp.domain,
        image: pp.image,
        conjugate,
        planes,
        period,
        contour_angles,
        conjugate_angles,
    };
    // 1e-8 rad: the angle is fixed by the plane normals once the points are planar (Thm 141).
    if !(out.max_angle_error() < 1e-8) {
        return Err(GeomError::NotConverged {
            method: "Thm 141 corner-angle check",
            detail: format!(
                "conjugate corner angles {:?} differ from the contour's {:?}",
                out.conjugate_angles, out.contour_angles
            ),
        });
    }
    Ok(out)
}

/// The period after each harmonic-map step 1..=setup.steps (thesis table 2): the conjugate of
/// every intermediate map F_i: M_i → M_{i+1}.
pub fn octo_period_per_step(setup: &OctoSetup, t: f64) -> Result<Vec<(StepLog, OctoPeriod)>> {
    let contour = close_octo_contour(setup.l1, t, setup.branch)?;
    let patch = ContourPatch::place(&setup.mesh, &contour)?;
    let mut current = patch.positions.clone();
    let mut out = Vec::with_capacity(setup.steps);
    for step in 1..=setup.steps {
        let pp = pinkall_polthier_s3(&patch.mesh, &patch.constraints, &current, 1, setup.options)?;
        let (_, _, period, _) = conjugate_and_check(setup, &patch, &pp.weights, &pp.image)?;
        let mut log = pp.log[0];
        log.step = step;
        out.push((log, period));
        current = pp.image;
    }
    Ok(out)
}

/// The one-parameter family of contours at fixed l1 (thesis §5.6, Alg. 144): handle ratio
/// t(τ) = t0 + τ(t1 − t0), τ ∈ [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OctoFamily {
    /// Handle ratio t at τ = 0.
    pub t0: f64,
    /// Handle ratio t at τ = 1.
    pub t1: f64,
}

impl OctoFamily {
    /// The handle ratio t(τ).
    pub fn t(&self, tau: f64) -> f64 {
        self.t0 + tau * (self.t1 - self.t0)
    }

    /// Period of the contour at τ.
    pub fn evaluate(&self, setup: &OctoSetup, tau: f64) -> Result<OctoEvaluation> {
        evaluate_octo(setup, self.t(tau))
    }
}

/// The period root τ* of a family, with the evaluation at τ* (t* = `evaluation.t`, the period and
/// the cube half-size a = H·a in `evaluation.period`).
#[derive(Debug, Clone)]
pub struct OctoRoot {
    /// τ* with the bracket narrower than the tolerance.
    pub tau: f64,
    /// The evaluation at τ* (one of the evaluations of the search, not repeated).
    pub evaluation: OctoEvaluation,
    /// Period evaluations of the search.
    pub evaluations: usize,
}

/// Brent's method in τ to `tolerance` (e.g. 1e-10). Brent's method returns a point it evaluated,
/// so the evaluation at τ* is kept from the search (every evaluation is kept until the search
/// ends: at most 100 patches).
pub fn solve_octo_root(setup: &OctoSetup, family: OctoFamily, tolerance: f64) -> Result<OctoRoot> {
    let mut seen: Vec<(f64, OctoEvaluation)> = Vec::new();
    let root = brent_root(
        |tau| {
            let e = family.evaluate(setup, tau)?;
            let period = e.period.period;
            seen.push((tau, e));
            Ok(period)
        },
        0.0,
        1.0,
        tolerance,
        100,
    )?;
    let evaluation = match seen.into_iter().rev().find(|(tau, _)| *tau == root.x) {
        Some((_, e)) => e,
        None => family.evaluate(setup, root.x)?,
    };
    Ok(OctoRoot { tau: root.x, evaluation, evaluations: root.evaluations })
}

/// The conjugate patch as a triangle mesh drawn through its edge points X*(m_e) (Def. 135
/// closed off at every edge midpoint; medial triangles and vertex polygons with centres, Remark
/// 138 — [`super::SphericalConjugate::midpoint_surface`]). Its rim is the polygon of the conjugate
/// boundary points X*(m_e), which lie in the arc planes (Thm 141 (3)), and at each of the five
/// corners the point of the line of the two arc planes nearest to the midpoint of the corner
/// cell's two boundary points m_in, m_out.
///
/// Why not the dual cells through the face points X*(T) ([`super::conjugate_patch_mesh`]): an
/// edge opposite an obtuse angle of the domain has a negative cot weight, and its dual edge
/// X*(T_L) − X*(T_R) = w Im(P⁻¹Q) is reversed — at a rim edge X*(T) lies beyond the arc plane, a
/// tooth, and inside the cell folds (the pentagon meshes of the thesis' sizes have such angles
/// after the harmonic-map steps). X*(T) is the conjugate's circumcentre-like point, the edge
/// points its midpoint-like points; the surface through the edge points stays on the inner side
/// of every arc plane where the dual cells cross it.
///
/// Why not the cell mean projected onto the planes at the corners: the projection of the whole
/// cell's mean onto the line of the two planes lands up to half a rim segment off the rim, partly
/// outside the patch — after the 48 reflections, spikes at the rims of the handle openings (arcs
/// 2 and 4, not mirrors of the cube cell).
pub fn octo_patch_mesh(eval: &OctoEvaluation) -> Result<(Vec<DVec3>, Vec<[usize; 3]>)> {
    conjugate_midpoint_mesh(&eval.patch, &eval.conjugate, &eval.domain, &eval.image, &eval.planes)
}
