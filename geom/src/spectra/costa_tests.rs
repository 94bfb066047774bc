//! Costa portions (§6.5, Fig. 6.9): the planar reference on the torus domain and the discrete
//! surfaces found by normal-gauge Newton.

use super::*;
use crate::minimal::{normal_gauge_critical_point, NewtonOptions};
use crate::surfaces::{costa_portion, WeierstrassData};

fn planar(rho: f64, m: usize, count: usize) -> Vec<f64> {
    let p = costa_portion(rho, m).unwrap();
    planar_jacobi_spectrum_torus(WeierstrassData::Costa, &p.domain, count).unwrap()
}

#[test]
#[ignore]
fn explore() {
    for rho in [0.2, 0.15, 0.1, 0.05] {
        for m in [4, 8] {
            eprintln!("rho {rho} m {m}: {:?}", planar(rho, m, 8));
        }
    }
    for m in [2, 4] {
        let p = costa_portion(0.1, m).unwrap();
        let c = normal_gauge_critical_point(&p.surface, 0.0, &NewtonOptions::default()).unwrap();
        eprintln!("newton {:?} scale {} tang {}", c.residuals, c.scale, c.tangential_residual);
        let solver = SolverChoice::Sparse { sigma: -30.0, count: 8 };
        let values = compute_spectrum(&c.surface, 0.0, OperatorChoice::Normal, solver).unwrap().values;
        eprintln!("discrete m {m}: {values:?}");
    }
}
