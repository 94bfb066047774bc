//! Full relaxation of the gallery's minimal surfaces (Enneper, trinoid, Costa portions).

use super::*;
use crate::spectra::reference_studies::env_list;
use crate::surfaces::{costa_portion, noid_portion, weierstrass_surface, ParameterDomain, WeierstrassData};

fn enneper(r: f64, rings: usize) -> crate::mesh::Surface {
    weierstrass_surface(WeierstrassData::Enneper, &ParameterDomain::disk(r, rings, 8).unwrap()).unwrap()
}

/// Steps, factorizations, displacement, scale, time and residual history of a relaxation.
fn relaxation_record(r: &RelaxedSurface, seconds: f64) -> String {
    format!(
        "{} steps, {} factorizations, disp {:.3e}, scale {:.3}, {seconds:.2}s\n  res {:?}",
        r.residuals.len() - 1,
        r.factorizations,
        r.max_displacement,
        r.scale,
        r.residuals.iter().map(|x| format!("{x:.2e}")).collect::<Vec<_>>()
    )
}

/// Study (run with --ignored --nocapture): residual histories of the relaxation.
#[test]
#[ignore]
fn study_relaxation() {
    let cases: Vec<(String, crate::mesh::Surface)> = vec![
        ("costa 0.05 m=2".into(), costa_portion(0.05, 2).unwrap().surface),
        ("enneper r=1.2 m=8".into(), enneper(1.2, 8)),
        ("costa 0.05 m=4".into(), costa_portion(0.05, 4).unwrap().surface),
        ("enneper r=1.2 m=16".into(), enneper(1.2, 16)),
        ("trinoid 0.3 m=8".into(), noid_portion(3, 0.3, 8).unwrap().surface),
    ];
    for (name, s) in cases {
        let t = std::time::Instant::now();
        match relax_to_critical_point(&s, 0.0, &RelaxationOptions::default()) {
            Ok(r) => eprintln!(
                "{name}: {}\n  mu {:?}",
                relaxation_record(&r, t.elapsed().as_secs_f64()),
                r.shifts.iter().map(|x| format!("{x:.1e}")).collect::<Vec<_>>()
            ),
            Err(e) => eprintln!("{name}: {e}"),
        }
    }
}

/// The relaxed trinoid portion ρ = 0.3 and the negative eigenvalues of its full (3n) and
/// normal-only operators, both certified windows [−40, −1e-9) of one pencil each, with the full
/// eigenvectors' normal fractions.
fn relaxed_trinoid(m: usize) -> (RelaxedSurface, Vec<f64>, Vec<f64>, Vec<f64>) {
    use crate::spectra::{JacobiPencil, OperatorChoice};
    let start = noid_portion(3, 0.3, m).unwrap().surface;
    let r = relax_to_critical_point(&start, 0.0, &RelaxationOptions::default()).unwrap();
    let window = |op| {
        let s = JacobiPencil::new(&r.surface, 0.0, op).unwrap().window(-40.0, -1e-9, &Default::default()).unwrap();
        assert!(s.certified, "{s:?}");
        s
    };
    let (full, normal) = (window(OperatorChoice::Full), window(OperatorChoice::Normal));
    (r, full.values, full.normal_fractions, normal.values)
}

/// Trinoid ρ = 0.3 on 4 and 8 intervals: every vertex free, max|∇area| ≤ 1e-12 × scale (the
/// tolerance asked of a critical point), reached superlinearly (the last two steps reduce the
/// residual by ≥ 100× and the last by more than the one before: the pure-Newton regime μ = 0).
/// The full 3n operator has exactly the normal operator's three negative eigenvalues (certified
/// counts: the tangential block adds none, it is positive semidefinite at the critical point),
/// with normal fractions > 0.9. The normal-only operator is the restriction of the full pencil
/// to the subspace {φ_p N_p}, so by min-max λ_k(full) ≤ λ_k(normal) (strict here); the gap is
/// second order in the tangential part of the eigenvector, which is O(h²) on a fully critical
/// surface, so it shrinks like h⁴: ratio of the gaps at 4 and 8 intervals in [8, 20] (measured
/// 11.5, 12.9, 12.9 for λ₀, λ₁, λ₂ — gaps −0.294, −0.993 at 4, −0.0255, −0.0770 at 8, and
/// −0.00198, −0.00551 at 16: ratios 12.9, 14.0, order → 4).
#[test]
fn relaxed_trinoid_full_and_normal_spectra_agree_to_second_order() {
    let (r4, full4, frac4, normal4) = relaxed_trinoid(4);
    let (r8, full8, frac8, normal8) = relaxed_trinoid(8);
    for r in [&r4, &r8] {
        assert!(*r.residuals.last().unwrap() <= 1e-12 * r.scale, "{:?}", r.residuals);
        let n = r.residuals.len();
        let (a, b) = (r.residuals[n - 3] / r.residuals[n - 2], r.residuals[n - 2] / r.residuals[n - 1]);
        assert!(a >= 100.0 && b >= a, "not superlinear: {:?}", r.residuals);
    }
    assert_eq!((full4.len(), normal4.len(), full8.len(), normal8.len()), (3, 3, 3, 3), "{full4:?} {normal4:?}");
    assert!(frac4.iter().chain(&frac8).all(|&f| f > 0.9), "{frac4:?} {frac8:?}");
    for k in 0..3 {
        assert!(full4[k] < normal4[k] && full8[k] < normal8[k], "min-max: {full4:?} {normal4:?}");
        let ratio = (full4[k] - normal4[k]) / (full8[k] - normal8[k]);
        assert!((8.0..=20.0).contains(&ratio), "mode {k}: {ratio}: {full4:?} {normal4:?} {full8:?} {normal8:?}");
    }
}

/// Study (--ignored --nocapture): Costa ρ = 0.05 on 4 intervals with larger initial tangential
/// shifts (shorter tangential steps), 400 factorizations.
#[test]
#[ignore]
fn study_costa_small_tangential_steps() {
    let s = costa_portion(0.05, 4).unwrap().surface;
    for initial_shift in [1.0, 100.0] {
        let t = std::time::Instant::now();
        let options = RelaxationOptions { initial_shift, max_steps: 400, ..Default::default() };
        match relax_to_critical_point(&s, 0.0, &options) {
            Ok(r) => eprintln!(
                "μ₀ {initial_shift}: converged, {} steps {:.2}s",
                r.residuals.len() - 1,
                t.elapsed().as_secs_f64()
            ),
            Err(e) => eprintln!("μ₀ {initial_shift}: {e} ({:.2}s)", t.elapsed().as_secs_f64()),
        }
    }
}

/// Study (--ignored --nocapture): Costa ρ = COSTA_RHO on COSTA_M intervals from the uniform and
/// the metric-graded parameter meshes (COSTA_EXP): the full 3n pencil's certified index at the
/// normal-gauge point, then the relaxation's residual history.
#[test]
#[ignore]
fn study_costa_graded_relaxation() {
    use crate::spectra::{JacobiPencil, OperatorChoice};
    use crate::surfaces::{costa_portion_graded, EndGrading};
    let (rho, steps) = (env_list::<f64>("COSTA_RHO", "0.05")[0], env_list::<usize>("COSTA_STEPS", "200")[0]);
    for m in env_list::<usize>("COSTA_M", "2,4") {
        for exponent in env_list::<f64>("COSTA_EXP", "0,1") {
            let grading = if exponent == 0.0 { EndGrading::Uniform } else { EndGrading::Metric { exponent } };
            let s = costa_portion_graded(rho, m, grading).unwrap().surface;
            let gauge = match crate::minimal::normal_gauge_critical_point(&s, 0.0, &Default::default()) {
                Ok(g) => g,
                Err(e) => {
                    eprintln!("{grading:?} m={m}: normal-gauge Newton: {e}");
                    continue;
                }
            };
            let full = JacobiPencil::new(&gauge.surface, 0.0, OperatorChoice::Full).unwrap().index(1e-9).unwrap();
            let normal = JacobiPencil::new(&gauge.surface, 0.0, OperatorChoice::Normal).unwrap().index(1e-9).unwrap();
            eprintln!(
                "{grading:?} m={m}: normal-gauge tangential residual {:.3e}, full index {} (certified {}), normal {}",
                gauge.tangential_residual, full.below, full.certified, normal.below
            );
            let t = std::time::Instant::now();
            let options = RelaxationOptions { max_steps: steps, ..Default::default() };
            match relax_to_critical_point(&s, 0.0, &options) {
                Ok(r) => {
                    let full = JacobiPencil::new(&r.surface, 0.0, OperatorChoice::Full).unwrap().index(1e-9).unwrap();
                    eprintln!(
                        "  relaxed: {}, full index {} ({})",
                        relaxation_record(&r, t.elapsed().as_secs_f64()),
                        full.below,
                        full.certified
                    )
                }
                Err(e) => eprintln!("  {e} ({:.2}s)", t.elapsed().as_secs_f64()),
            }
        }
    }
}

/// Study (--ignored --nocapture): normal-gauge Newton alternated with tangential area
/// minimization — steepest descent on the area along the mass-scaled tangential gradient
/// (step ×1.5 after a success, backtracked by ×¼ until the area decreases after the normal-gauge re-solve
/// and no face normal turns by more than 90°) — on Costa ρ = COSTA_RHO, COSTA_M intervals.
#[test]
#[ignore]
fn study_costa_tangential_descent() {
    use super::full_newton::{displaced, full_gradient, max_norm};
    use crate::geometry::{face_normals, vertex_normals_angle_weighted};
    let (rho, iterations) = (env_list::<f64>("COSTA_RHO", "0.05")[0], env_list::<usize>("COSTA_STEPS", "300")[0]);
    let gauge = NewtonOptions::default();
    for m in env_list::<usize>("COSTA_M", "2,4") {
        let start = costa_portion(rho, m).unwrap().surface;
        let interior = super::newton::checked_free_vertices(&start, 0.0, &gauge).unwrap();
        let mut s = normal_gauge_critical_point(&start, 0.0, &gauge).unwrap().surface;
        let area = |s: &crate::mesh::Surface| crate::operators::area(&s.mesh, &s.positions);
        let mut step = 1e-3;
        let mut history = Vec::new();
        let t = std::time::Instant::now();
        for it in 0..iterations {
            let g = full_gradient(&s, &interior, 0.0);
            let normals = vertex_normals_angle_weighted(&s.mesh, &s.positions);
            // Tangential part of G, divided by the lumped vertex area.
            let mut mass = vec![0.0; interior.len()];
            for f in s.mesh.faces() {
                let [a, b, c] = f.map(|v| s.positions[v]);
                for &v in f {
                    if let Some(k) = interior.index[v] {
                        mass[k] += (b - a).cross(c - a).length() / 6.0;
                    }
                }
            }
            let mut d = vec![0.0; g.len()];
            for (k, &v) in interior.vertices.iter().enumerate() {
                let n = normals[v];
                let gk = glam::DVec3::new(g[3 * k], g[3 * k + 1], g[3 * k + 2]);
                let tangential = (gk - n * gk.dot(n)) / mass[k];
                for c in 0..3 {
                    d[3 * k + c] = -tangential[c];
                }
            }
            if it % 25 == 0 || it + 1 == iterations {
                history.push(format!("{it}: max|G| {:.3e} area {:.6} step {:.1e}", max_norm(&g), area(&s), step));
            }
            let before = face_normals(&s.mesh, &s.positions);
            let a0 = area(&s);
            let mut accepted = false;
            for _ in 0..30 {
                let delta: Vec<f64> = d.iter().map(|x| step * x).collect();
                let trial = displaced(&s, &interior, &delta);
                let valid =
                    face_normals(&trial.mesh, &trial.positions).iter().zip(&before).all(|(a, b)| a.dot(*b) > 0.0);
                if valid {
                    if let Ok(c) = normal_gauge_critical_point(&trial, 0.0, &gauge) {
                        if area(&c.surface) < a0 {
                            s = c.surface;
                            accepted = true;
                            step *= 1.5;
                            break;
                        }
                    }
                }
                step *= 0.25;
            }
            if !accepted {
                history.push(format!("{it}: no descent step (step {step:.1e})"));
                break;
            }
        }
        let g = full_gradient(&s, &interior, 0.0);
        eprintln!(
            "costa ρ={rho} m={m}: final max|G| {:.3e} ({:.1}s)\n  {}",
            max_norm(&g),
            t.elapsed().as_secs_f64(),
            history.join("\n  ")
        );
    }
}
