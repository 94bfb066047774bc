//! `octo_period`: the period problem of the CMC companion of Schoen's O,C-TO (thesis §5.6,
//! Alg. 144, tables 1 and 2, Figs. 5.9–5.11; contour derived in the module doc of
//! `geom::s3::contour`, conjugation and period in `geom::conjugation`). Every evaluation checks Thm 141 (planar conjugate arcs, conjugate
//! corner angles = contour angles) and fails the point if either is violated.

use geom::conjugation::{
    octo_patch_mesh, octo_period_per_step, reflect_patch, reflection_group, solve_octo_root, OctoEvaluation,
    OctoFamily, OctoSetup,
};
use geom::s3::Branch;

use polycmc_engine::kind::{
    in_range, require, Artefact, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc,
};
use polycmc_engine::{choice, params};

choice! {
    /// What an `octo_period` point computes.
    pub enum Mode {
        /// One evaluation at τ (table 1).
        Period = "period",
        /// The period after each of 1..=steps harmonic-map steps (table 2).
        Steps = "steps",
        /// Brent root of the period in τ (Fig. 5.11).
        Root = "root",
    }
}

choice! {
    /// Side of the CMC family (geom's [`Branch`]).
    pub enum Side {
        /// σ = +1.
        Plus = "plus",
        /// σ = −1.
        Minus = "minus",
    }
}

impl From<Side> for Branch {
    fn from(s: Side) -> Self {
        match s {
            Side::Plus => Branch::Plus,
            Side::Minus => Branch::Minus,
        }
    }
}

params! {
    /// Parameters of the `octo_period` kind.
    pub struct OctoPeriodParams {
        /// What to compute: "period" (one evaluation at τ; table 1), "steps" (the period after each
        /// of 1..=steps harmonic-map steps; table 2) or "root" (Brent root of the period in τ; Fig. 5.11
        /// when swept over l1 and branch).
        mode: Mode = Mode::Period,
        /// Length l1 of arc 1 of the spherical contour (the size of the patch in S³).
        l1: f64 = 0.3,
        /// Side of the CMC family: "plus" or "minus" (Lie directions ±d_k, Fig. 5.11; see `geom::s3::contour`).
        branch: Side = Side::Plus,
        /// Triangles of the pentagon mesh (thesis: 7, 31, 105, 291).
        triangles: usize = 105,
        /// Harmonic-map steps of the Pinkall–Polthier iteration in S³.
        steps: usize = 10,
        /// Family parameter ("time") τ ∈ [0, 1] for mode = "period": t = t0 + τ (t1 − t0).
        tau: f64 = 0.0,
        /// Handle ratio t = l2/l1 at τ = 0.
        t0: f64 = 0.05,
        /// Handle ratio t at τ = 1.
        t1: f64 = 0.3,
        /// Root tolerance in τ (mode = "root").
        tolerance: f64 = 1e-10,
        /// Also return the conjugate patch and its 48-fold reflection to a cube cell as meshes.
        artefacts: bool = false,
    }
}

/// The O,C-TO period kind.
pub struct OctoPeriod;

impl ExperimentKind for OctoPeriod {
    type Params = OctoPeriodParams;
    const NAME: &'static str = "octo_period";
    const DOC: &'static str = "Period of the discrete CMC O,C-TO patch by conjugating discrete harmonic maps in S³ \
        (thesis §5.6, Alg. 144, tables 1–2, Fig. 5.11): period and normalised period per τ and mesh size, the \
        period per harmonic-map step, and the Brent root τ* / t* with the cube half-size a = H·a (H = 1)";
    fn tables() -> Vec<TableDoc> {
        vec![
            TableDoc::new(
                "period",
                &[
                    ("t", "", "family parameter"),
                    ("tau", "", "normalized family parameter τ"),
                    ("l3", "length", "edge length l₃ of the contour"),
                    ("l4", "length", "edge length l₄"),
                    ("l5", "length", "edge length l₅"),
                    ("closing_residual", "length", "closing residual of the contour"),
                    ("period", "length", "period of the conjugate surface (Alg. 144)"),
                    ("half_size", "length", "half size a of the cell"),
                    ("normalized_period", "", "period / a"),
                    ("a_over_l1", "", "a / l₁"),
                    ("max_plane_spread", "length", "max distance of the boundary from its symmetry planes"),
                    ("max_angle_error", "rad", "max error of the contour angles"),
                    ("closedness", "", "closedness of the conjugate differential"),
                    ("max_balancing_residual", "", "max balancing residual of the discrete minimal surface"),
                    ("area_s3", "length²", "area of the minimal patch in S³"),
                    ("conformal_energy", "", "conformal energy"),
                ],
            ),
            TableDoc::new(
                "steps",
                &[
                    ("step", "", "harmonic-map step"),
                    ("t", "", "family parameter"),
                    ("domain_area", "length²", "area of the domain"),
                    ("dirichlet_energy", "", "Dirichlet energy"),
                    ("image_area", "length²", "area of the image"),
                    ("conformal_energy", "", "Dirichlet energy − image area"),
                    ("max_balancing_residual", "", "max balancing residual"),
                    ("period", "length", "period after this step"),
                    ("half_size", "length", "half size a"),
                    ("normalized_period", "", "period / a"),
                    ("max_plane_spread", "length", "max distance from the symmetry planes"),
                ],
            ),
            TableDoc::new(
                "root",
                &[
                    ("tau_star", "", "period-free τ* (Brent)"),
                    ("t_star", "", "family parameter at τ*"),
                    ("period_at_root", "length", "period at τ* (zero to the tolerance)"),
                    ("half_size", "length", "half size a"),
                    ("signed_h_a", "length", "a with the sign of the branch (mean curvature side)"),
                    ("a_over_l1", "", "a / l₁"),
                    ("evaluations", "", "period evaluations of the root solve"),
                    ("max_plane_spread", "length", "max distance from the symmetry planes"),
                    ("max_angle_error", "rad", "max error of the contour angles"),
                ],
            ),
        ]
    }

    fn validate(p: &OctoPeriodParams) -> Result<(), Rejection> {
        require(p.l1.is_finite() && p.l1 > 0.0 && p.l1 < 1.0, "l1", "must lie in (0, 1)")?;
        require(p.triangles >= 7, "triangles", "a pentagon needs at least 7 triangles")?;
        require(p.steps > 0, "steps", "at least one harmonic-map step")?;
        in_range("tau", p.tau, 0.0..=1.0)?;
        for (k, v) in [("t0", p.t0), ("t1", p.t1)] {
            require(v > 0.0 && v < 1.0, k, "the handle ratio must lie in (0, 1)")?;
        }
        require(p.tolerance > 0.0 && p.tolerance < 0.1, "tolerance", "must lie in (0, 0.1)")
    }

    /// `steps` harmonic-map steps on the patch of `triangles` triangles per period evaluation; a
    /// root solve takes ~10 evaluations (Brent to the tolerance, 7–8 measured).
    fn estimate(p: &OctoPeriodParams) -> polycmc_engine::kind::Estimate {
        let (bytes, work) = crate::estimates::harmonic_steps(p.triangles as f64, p.steps as f64);
        polycmc_engine::kind::Estimate::new(bytes, 10.0 * work, &["triangles", "steps"])
    }

    fn run(p: &OctoPeriodParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let branch = Branch::from(p.branch);
        let setup = OctoSetup::new(p.l1, branch, p.triangles, p.steps)?;
        let family = OctoFamily { t0: p.t0, t1: p.t1 };
        let mut out = PointOutput::default();
        match p.mode {
            Mode::Period => {
                let e = family.evaluate(&setup, p.tau)?;
                out.push("period", period_row(p, p.tau, &e));
                if p.artefacts {
                    mesh_artefacts(&mut out, &e)?;
                }
            }
            Mode::Steps => {
                for (log, per) in octo_period_per_step(&setup, family.t(p.tau))? {
                    out.push(
                        "steps",
                        Row::new()
                            .count("step", log.step)
                            .float("t", family.t(p.tau))
                            .float("domain_area", log.domain_area)
                            .float("dirichlet_energy", log.dirichlet_energy)
                            .float("image_area", log.image_area)
                            .float("conformal_energy", log.conformal_energy)
                            .float("max_balancing_residual", log.max_balancing_residual)
                            .float("period", per.period)
                            .float("half_size", per.half_size)
                            .float("normalized_period", per.normalized_period)
                            .float("max_plane_spread", per.max_plane_spread),
                    );
                }
            }
            Mode::Root => {
                let root = solve_octo_root(&setup, family, p.tolerance)?;
                let e = &root.evaluation;
                let a = e.period.half_size;
                out.push(
                    "root",
                    Row::new()
                        .float("tau_star", root.tau)
                        .float("t_star", e.t)
                        .float("period_at_root", e.period.period)
                        .float("half_size", a)
                        .float("signed_h_a", branch.sign() * a)
                        .float("a_over_l1", a / p.l1)
                        .count("evaluations", root.evaluations)
                        .float("max_plane_spread", e.period.max_plane_spread)
                        .float("max_angle_error", e.max_angle_error()),
                );
                if p.artefacts {
                    mesh_artefacts(&mut out, e)?;
                }
            }
        }
        Ok(out)
    }
}

fn period_row(p: &OctoPeriodParams, tau: f64, e: &OctoEvaluation) -> Row {
    let l = e.contour.lengths();
    let last = e.log.last().copied();
    Row::new()
        .float("t", e.t)
        .float("tau", tau)
        .float("l3", l[2])
        .float("l4", l[3])
        .float("l5", l[4])
        .float("closing_residual", e.contour.closing_residual())
        .float("period", e.period.period)
        .float("half_size", e.period.half_size)
        .float("normalized_period", e.period.normalized_period)
        .float("a_over_l1", e.period.half_size / p.l1)
        .float("max_plane_spread", e.period.max_plane_spread)
        .float("max_angle_error", e.max_angle_error())
        .float("closedness", e.conjugate.closedness.iter().cloned().fold(0.0, f64::max))
        .float("max_balancing_residual", last.map_or(f64::NAN, |l| l.max_balancing_residual))
        .float("area_s3", last.map_or(f64::NAN, |l| l.image_area))
        .float("conformal_energy", last.map_or(f64::NAN, |l| l.conformal_energy))
}

/// The conjugate patch (drawn through its edge points) and its 48 copies under the reflections in the
/// planes of arcs 1, 3, 5 about the cube centre O*.
fn mesh_artefacts(out: &mut PointOutput, e: &OctoEvaluation) -> Result<(), KindError> {
    let (pos, faces) = octo_patch_mesh(e)?;
    let normals = [e.planes[0].normal, e.planes[2].normal, e.planes[4].normal];
    let group = reflection_group(&normals, 48)?;
    let (cell_p, cell_f) = reflect_patch(&pos, &faces, e.period.centre, &group);
    out.artefact(Artefact::Mesh {
        name: "conjugate_patch".into(),
        positions: pos.iter().map(|p| p.to_array()).collect(),
        faces,
    });
    out.artefact(Artefact::Mesh {
        name: "cube_cell_48".into(),
        positions: cell_p.iter().map(|p| p.to_array()).collect(),
        faces: cell_f,
    });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(l1: f64, t0: f64, mode: Mode) -> OctoPeriodParams {
        OctoPeriodParams {
            mode,
            l1,
            branch: Side::Plus,
            triangles: 7,
            steps: 3,
            tau: 0.0,
            t0,
            t1: 0.3,
            tolerance: 1e-10,
            artefacts: true,
        }
    }

    fn ctx() -> PointContext {
        PointContext { point_id: "test".into(), ..Default::default() }
    }

    /// A contour that cannot close on the chosen branch (l4 < 0 at l1 = 0.6, t = 0.3) fails the
    /// point with an error naming l1 and the reason, instead of returning a period.
    #[test]
    fn non_closing_contour_is_a_clear_point_error() {
        let p = params(0.6, 0.3, Mode::Period);
        assert!(OctoPeriod::validate(&p).is_ok());
        let err = OctoPeriod::run(&p, &ctx()).unwrap_err().0;
        assert!(err.contains("l1") && err.contains("arc length outside"), "{err}");
        assert_eq!(OctoPeriod::validate(&params(-0.1, 0.3, Mode::Period)).unwrap_err().key.as_deref(), Some("l1"));
        assert_eq!(OctoPeriod::validate(&params(0.3, 1.3, Mode::Period)).unwrap_err().key.as_deref(), Some("t0"));
    }

    /// A period point returns one row whose Thm 141 diagnostics vanish and the 48-copy cube cell.
    #[test]
    fn period_point_checks_thm_141_and_returns_the_cube_cell() {
        let out = OctoPeriod::run(&params(0.3, 0.05, Mode::Period), &ctx()).unwrap();
        let (_, rows) = &out.tables[0];
        let get = |k: &str| match rows[0].0.iter().find(|(c, _)| c == k) {
            Some((_, polycmc_engine::kind::Value::Float(v))) => *v,
            _ => f64::NAN,
        };
        assert!(get("max_plane_spread") < 1e-12 && get("max_angle_error") < 1e-12);
        assert!(get("closing_residual") < 1e-14);
        match (&out.artefacts[0], &out.artefacts[1]) {
            (Artefact::Mesh { faces: a, .. }, Artefact::Mesh { faces: b, .. }) => assert_eq!(48 * a.len(), b.len()),
            _ => panic!("expected two meshes"),
        }
    }
}
