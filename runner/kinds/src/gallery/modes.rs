//! Eigenvector export of the `gallery` kind (`export_modes` of every surface; figures 6.7–6.9:
//! the area-reducing variations): the lowest normal eigenvectors φ_k of the normal-only pencil Q_N φ = λ S_N φ (geom's
//! `NormalJacobiOperator`, the operator the gallery tables use), S-normalized and signed like
//! `spectrum_export`, written as a field mesh with scalars `phi_k` and the variation vector
//! fields `phi_k·N` (zero at the fixed boundary).

use glam::DVec3;

use geom::linalg::LanczosOptions;
use geom::spectra::NormalJacobiOperator;
use geom::Surface;

use crate::spectrum_export::normalized;
use polycmc_engine::kind::{Artefact, KindError};

/// The field mesh `modes` of the `modes` eigenpairs of the normal pencil nearest `sigma` (below
/// the spectrum: the lowest), for a surface with Def. 113's constant `h`.
pub(super) fn normal_mode_mesh(surface: &Surface, h: f64, modes: usize, sigma: f64) -> Result<Artefact, KindError> {
    let operator = NormalJacobiOperator::new(surface, h)?;
    let pairs = operator.spectrum_near(sigma, modes.min(operator.dim()), &LanczosOptions::default())?;
    let nv = surface.positions.len();
    let (mut scalars, mut vectors) = (Vec::new(), Vec::new());
    for (k, x) in pairs.vectors.into_iter().enumerate() {
        let x = normalized(&operator.s, x);
        let mut phi = vec![0.0; nv];
        let mut field = vec![[0.0; 3]; nv];
        for ((&v, n), &value) in operator.interior.vertices.iter().zip(&operator.normals).zip(&x) {
            phi[v] = value;
            field[v] = (value * *n).to_array();
        }
        scalars.push((format!("phi_{k}"), phi));
        vectors.push((format!("mode_{k}"), field));
    }
    Ok(Artefact::FieldMesh {
        name: "modes".into(),
        positions: surface.positions.iter().map(DVec3::to_array).collect(),
        faces: surface.mesh.faces().to_vec(),
        scalars,
        vectors,
    })
}
