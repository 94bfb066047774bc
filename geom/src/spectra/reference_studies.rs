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

/// The comma-separated values of the environment variable `name` (a study's setting), or of
/// `default` when it is unset.
pub(crate) fn env_list<T: std::str::FromStr>(name: &str, default: &str) -> Vec<T> {
    std::env::var(name).unwrap_or(default.into()).split(',').filter_map(|x| x.trim().parse().ok()).collect()
}

/// Study (--ignored --nocapture): Costa planar reference, uniform vs metric-graded, over the
/// levels COSTA_M at the cut-offs COSTA_RHO with the grading exponents COSTA_EXP (0: uniform).
#[test]
#[ignore]
fn study_costa_graded() {
    for exponent in env_list::<f64>("COSTA_EXP", "0,1") {
        let grading = if exponent == 0.0 { EndGrading::Uniform } else { EndGrading::Metric { exponent } };
        for rho in env_list::<f64>("COSTA_RHO", "0.05,0.15") {
            let mut levels = Vec::new();
            for m in env_list::<usize>("COSTA_M", "4,8,16,32") {
                let t = std::time::Instant::now();
                levels.push(costa_planar(rho, m, grading, 7));
                eprintln!("{grading:?} ρ={rho} m={m}: {:?} {:.2}s", levels.last().unwrap(), t.elapsed().as_secs_f64());
            }
            // Self-convergence order of μ_k over each run of three consecutive levels.
            for k in 0..7 {
                let orders: Vec<String> = levels
                    .windows(3)
                    .map(|w| format!("{:.3}", ((w[0][k] - w[1][k]) / (w[1][k] - w[2][k])).abs().log2()))
                    .collect();
                eprintln!("  μ{k} orders: {}", orders.join(" "));
            }
            for start in 0..levels.len().saturating_sub(2) {
                let e = extrapolate(&levels[start..]);
                for (k, e) in e.iter().enumerate() {
                    eprintln!(
                        "  from level {start}: μ{k} {:.8} ± {:.1e} (order {:.3})",
                        e.value, e.error_estimate, e.observed_order
                    );
                }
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
