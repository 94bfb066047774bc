//! Spectra of the second variation (thesis §6.2–6.5): the discrete Jacobi operator S⁻¹Q
//! (Def. 157/159), its restriction to normal variations, eigenvector diagnostics and the smooth
//! reference spectra of the rectangle and the catenoid (Lemma 150).
//!
//! The certified index and lowest eigenvalues of §6.5 are asked of a [`JacobiPencil`] by a
//! [`SpectrumRequest`] ([`JacobiPencil::solve`]: index reuse, window fallback, a lower end below
//! the spectrum, certified or not); [`compute_spectrum`] is the dense / shift-invert path.

mod certified;
mod compute;
mod diagnostics;
mod jacobi_operator;
mod normal_assembly;
mod normal_operator;
mod planar_reference;
mod request;
mod richardson;
mod smooth_catenoid;
mod smooth_cylinder;
mod smooth_rectangle;
mod smooth_unduloid;
mod sturm_liouville;

pub use certified::{certified_index, CertifiedSpectrum, JacobiPencil};
pub use compute::{compute_spectrum, ComputedSpectrum, OperatorChoice, SolverChoice, AUTO_DENSE_LIMIT};
pub use diagnostics::{index_of, normal_fraction, NORMAL_THRESHOLD};
pub use jacobi_operator::JacobiOperator;
pub use normal_assembly::assemble_normal_operator;
pub use normal_operator::NormalJacobiOperator;
pub use planar_reference::{
    planar_jacobi_spectrum, planar_jacobi_spectrum_doubled, planar_jacobi_spectrum_mixed, planar_jacobi_spectrum_torus,
};
pub use request::{Eigenpairs, LowerEnd, SpectrumRequest, SpectrumSolution, WindowCounts, BELOW_SPECTRUM_TRIES};
pub use richardson::{extrapolated_root, richardson_extrapolation, Extrapolated, ExtrapolatedRoot};
pub use smooth_catenoid::{catenoid_eigenvalues, critical_catenoid_height, CatenoidMode};
pub use smooth_cylinder::{cylinder_eigenvalue_list, cylinder_eigenvalues, CylinderMode};
pub use smooth_rectangle::{rectangle_eigenvalues, rectangle_eigenvalues_numeric, RectangleMode};
pub use smooth_unduloid::{unduloid_eigenvalues, UnduloidMode};
pub use sturm_liouville::{chebyshev_eigenvalues, shooting_eigenvalues, SturmLiouville};
#[cfg(test)]
mod certified_tests;
#[cfg(test)]
mod costa_tests;
#[cfg(test)]
mod cylinder_tests;
#[cfg(test)]
mod enneper_tests;
#[cfg(test)]
mod noid_tests;
#[cfg(test)]
pub(crate) mod reference_studies;
#[cfg(test)]
mod request_tests;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod unduloid_tests;
