//! Extrapolated planar references of the Costa and trinoid portions (§6.5) on graded meshes.

use super::*;
use crate::surfaces::{costa_portion_graded, noid_portion, EndGrading, WeierstrassData};

fn costa_planar(rho: f64, m: usize, grading: EndGrading, count: usize) -> Vec<f64> {
    let p = costa_portion_graded(rho, m, grading).unwrap();
    planar_jacobi_spectrum_torus(WeierstrassData::Costa, &p.domain, count).unwrap()
}

fn trinoid_planar(rho: f64, m: usize, count: usize) -> Vec<f64> {
    let p = noid_portion(3, rho, m).unwrap();
    planar_jacobi_spectrum_doubled(WeierstrassData::JorgeMeeks { ends: 3 }, &p.lower, &p.mirror, count).unwrap()
}

fn extrapolate(levels: &[Vec<f64>]) -> Vec<Extrapolated> {
    (0..levels[0].len())
        .map(|k| richardson_extrapolation(&levels.iter().map(|l| l[k]).collect::<Vec<_>>()).unwrap())
        .collect()
}

/// Study (--ignored --nocapture): Costa planar reference, uniform vs graded, levels 4..32.
#[test]
#[ignore]
fn study_costa_graded() {
    for grading in [EndGrading::Uniform, EndGrading::Conformal] {
        for rho in [0.05, 0.15] {
            let mut levels = Vec::new();
            for m in [4, 8, 16, 32] {
                let t = std::time::Instant::now();
                levels.push(costa_planar(rho, m, grading, 7));
                eprintln!("{grading:?} ρ={rho} m={m}: {:?} {:.2}s", levels.last().unwrap(), t.elapsed().as_secs_f64());
            }
            for e in extrapolate(&levels) {
                eprintln!("  {:.6} ± {:.1e} (order {:.2})", e.value, e.error_estimate, e.observed_order);
            }
            for e in extrapolate(&levels[1..]) {
                eprintln!("  3-level {:.6} ± {:.1e} (order {:.2})", e.value, e.error_estimate, e.observed_order);
            }
        }
    }
}

/// Study: trinoid planar reference levels 8..64.
#[test]
#[ignore]
fn study_trinoid_levels() {
    for rho in [0.3] {
        let mut levels = Vec::new();
        for m in [8, 16, 32, 64] {
            let t = std::time::Instant::now();
            levels.push(trinoid_planar(rho, m, 5));
            eprintln!("ρ={rho} m={m}: {:?} {:.2}s", levels.last().unwrap(), t.elapsed().as_secs_f64());
        }
        for e in extrapolate(&levels) {
            eprintln!("  {:.6} ± {:.1e} (order {:.2})", e.value, e.error_estimate, e.observed_order);
        }
    }
}
