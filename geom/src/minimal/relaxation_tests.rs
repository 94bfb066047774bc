//! Full relaxation of the gallery's minimal surfaces (Enneper, trinoid, Costa portions).

use super::*;
use crate::surfaces::{costa_portion, noid_portion, weierstrass_surface, ParameterDomain, WeierstrassData};

fn enneper(r: f64, rings: usize) -> crate::mesh::Surface {
    weierstrass_surface(WeierstrassData::Enneper, &ParameterDomain::disk(r, rings, 8).unwrap()).unwrap()
}

/// Study (run with --ignored --nocapture): residual histories of the relaxation.
#[test]
#[ignore]
fn study_relaxation() {
    let cases: Vec<(String, crate::mesh::Surface)> = vec![
        ("enneper r=1.2 m=8".into(), enneper(1.2, 8)),
        ("enneper r=1.2 m=16".into(), enneper(1.2, 16)),
        ("trinoid 0.3 m=6".into(), noid_portion(3, 0.3, 6).unwrap().surface),
        ("trinoid 0.3 m=8".into(), noid_portion(3, 0.3, 8).unwrap().surface),
        ("costa 0.05 m=2".into(), costa_portion(0.05, 2).unwrap().surface),
        ("costa 0.05 m=4".into(), costa_portion(0.05, 4).unwrap().surface),
        ("costa 0.05 m=8".into(), costa_portion(0.05, 8).unwrap().surface),
    ];
    for (name, s) in cases {
        let t = std::time::Instant::now();
        match relax_to_critical_point(&s, 0.0, &RelaxationOptions::default()) {
            Ok(r) => eprintln!(
                "{name}: {} steps, {} factorizations, disp {:.3e}, scale {:.3}, {:.2}s\n  res {:?}\n  mu {:?}",
                r.residuals.len() - 1,
                r.factorizations,
                r.max_displacement,
                r.scale,
                t.elapsed().as_secs_f64(),
                r.residuals.iter().map(|x| format!("{x:.2e}")).collect::<Vec<_>>(),
                r.shifts.iter().map(|x| format!("{x:.1e}")).collect::<Vec<_>>()
            ),
            Err(e) => eprintln!("{name}: {e}"),
        }
    }
}
