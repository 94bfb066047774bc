//! `harmonic_conjugate`: discrete harmonic functions in S_h and their conjugates in S*_h on the
//! unit disk (thesis §3.4: Def. 67, Prop. 69/70, Thm 71, Cor. 72; figure "Re z² and its
//! conjugate").

use glam::DVec3;

use geom::hodge::{conjugate_harmonic, dirichlet_energy, harmonic_extension, FunctionSpace};
use geom::surfaces;

use polycmc_engine::kind::in_range;
use polycmc_engine::kind::{ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc};
use polycmc_engine::params;

params! {
    /// Parameters of the `harmonic_conjugate` kind.
    pub struct HarmonicConjugateParams {
        /// Power k of the holomorphic function z^k whose real part gives the boundary values.
        power: u32 = 2,
        /// Sectors of the disk mesh (rings = sectors / 3).
        sectors: usize = 48,
    }
}

/// The harmonic_conjugate kind.
pub struct HarmonicConjugate;

impl ExperimentKind for HarmonicConjugate {
    type Params = HarmonicConjugateParams;
    const NAME: &'static str = "harmonic_conjugate";
    const DOC: &'static str =
        "Discrete harmonic u ∈ S_h with boundary values Re z^k on the unit disk and its conjugate \
        u* ∈ S*_h (thesis §3.4): closedness residual, equal Dirichlet energies (Cor. 72), u** = −u (Thm 71.3), and the \
        errors against Re z^k at vertices and Im z^k at edge midpoints under refinement";
    fn tables() -> Vec<TableDoc> {
        vec![TableDoc::new(
            "conjugate",
            &[
                ("vertices", "", "vertices of the disk mesh"),
                ("h", "length", "longest edge"),
                ("energy", "", "Dirichlet energy of the discrete harmonic u"),
                ("energy_error", "", "|energy − kπ/2| (smooth energy of Re z^k on the unit disk)"),
                ("energy_conjugate", "", "Dirichlet energy of the conjugate u* (Prop. 69: equal)"),
                ("energy_defect", "", "|energy_conjugate − energy| / energy"),
                ("closedness_residual", "", "closedness residual of the conjugate differential / energy"),
                ("error_u", "", "max over vertices of |u − Re z^k|"),
                ("error_conjugate", "", "max over edge midpoints of |u* − Im z^k|"),
                ("double_conjugate_defect", "", "max |u** + u| (Cor. 72: zero to rounding)"),
            ],
        )]
    }

    fn validate(p: &HarmonicConjugateParams) -> Result<(), Rejection> {
        in_range("power", p.power, 1..=8)?;
        in_range("sectors", p.sectors, 6..=2000)
    }

    fn run(p: &HarmonicConjugateParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let s = surfaces::disk(1.0, p.sectors, (p.sectors / 3).max(2))?;
        let (m, pos) = (&s.mesh, &s.positions);
        let k = p.power as i32;
        let zk = |q: DVec3| {
            let (r, t) = (q.x.hypot(q.y), q.y.atan2(q.x));
            (r.powi(k) * (k as f64 * t).cos(), r.powi(k) * (k as f64 * t).sin())
        };
        let u = harmonic_extension(m, pos, |q| zk(q).0)?;
        let star = conjugate_harmonic(m, pos, &u, FunctionSpace::Conforming)?;
        let back = conjugate_harmonic(m, pos, &star.values, FunctionSpace::NonConforming)?;
        let energy = dirichlet_energy(m, pos, &u, FunctionSpace::Conforming)?;
        let mid = |e: usize| {
            let [a, b] = m.edge_vertices(e);
            0.5 * (pos[a] + pos[b])
        };
        // Im z^k has mean zero over the disk for k ≥ 1, as u* (normalized) does.
        let err_u = (0..m.vertex_count()).map(|v| (u[v] - zk(pos[v]).0).abs()).fold(0.0, f64::max);
        let err_star = (0..m.edge_count()).map(|e| (star.values[e] - zk(mid(e)).1).abs()).fold(0.0, f64::max);
        let mean_u = mean(&u, &back.values);
        let err_back = back.values.iter().zip(&u).map(|(b, a)| (b + a - mean_u).abs()).fold(0.0, f64::max);
        let h =
            (0..m.edge_count()).map(|e| m.edge_vertices(e)).map(|[a, b]| pos[a].distance(pos[b])).fold(0.0, f64::max);
        let mut out = PointOutput::default();
        out.push(
            "conjugate",
            Row::new()
                .count("vertices", m.vertex_count())
                .float("h", h)
                .float("energy", energy)
                // ½∫_disk |∇ Re z^k|² = ½∫ k² r^{2k−2} = kπ/2.
                .float("energy_error", (energy - k as f64 * std::f64::consts::FRAC_PI_2).abs())
                .float("energy_conjugate", star.energy)
                .float("energy_defect", (star.energy - energy).abs() / energy)
                .float("closedness_residual", star.residual / energy)
                .float("error_u", err_u)
                .float("error_conjugate", err_star)
                .float("double_conjugate_defect", err_back),
        );
        Ok(out)
    }

    /// The disk of `sectors` sectors and sectors/3 rings and its sparse Dirichlet solve.
    fn estimate(p: &HarmonicConjugateParams) -> polycmc_engine::kind::Estimate {
        let v = p.sectors as f64 * (p.sectors as f64 / 3.0).max(2.0);
        let bytes = crate::estimates::mesh(2.0 * v).max(crate::estimates::sparse_eigen(v));
        polycmc_engine::kind::Estimate::new(bytes, crate::estimates::sparse_eigen_work(v), &["sectors"])
    }
}

/// The constant c with u** = −u + c: the mean of u + u** (u** has mean zero, u need not).
fn mean(u: &[f64], back: &[f64]) -> f64 {
    u.iter().zip(back).map(|(a, b)| a + b).sum::<f64>() / u.len() as f64
}
