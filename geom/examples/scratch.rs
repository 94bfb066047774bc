use geom::conjugation::*;
use geom::harmonic::*;
use geom::surfaces::*;
fn main() {
    let s = catenoid_annulus(1.0, 0.8, 16, 6).unwrap();
    let cons: Vec<EuclideanConstraint> = (0..s.mesh.vertex_count())
        .map(|v| if s.mesh.is_boundary_vertex(v) { EuclideanConstraint::Fixed } else { EuclideanConstraint::Free })
        .collect();
    for steps in [10, 50, 200, 800] {
        let pp = pinkall_polthier_euclidean(&s.mesh, &cons, &s.positions, steps, HarmonicOptions::default()).unwrap();
        let w = domain_weights(&s.mesh, &pp.image).unwrap();
        let g = euclidean_gradient(&s.mesh, &w, &pp.image);
        let r = (0..s.mesh.vertex_count())
            .filter(|&v| !s.mesh.is_boundary_vertex(v))
            .map(|v| g[v].length())
            .fold(0.0, f64::max);
        let c = conjugate_conforming(&s.mesh, &pp.image).unwrap();
        println!(
            "steps {steps}: residual of id {r:e}, area {}, mismatch {:e}",
            pp.log.last().unwrap().image_area,
            c.integration_mismatch
        );
    }
}
