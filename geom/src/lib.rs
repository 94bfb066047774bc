//! # geom — discrete differential geometry after K. Polthier, *Polyhedral Surfaces of Constant
//! Mean Curvature*
//!
//! Layers, bottom to top (a module uses only the ones above it in this list):
//! - [`linalg`]: sparse matrices from triplets, sparse Cholesky/LU, dense and shift-invert
//!   Lanczos generalized eigenproblems (faer, sequential).
//! - [`mesh`]: connectivity only (half-edges, validation, boundary loops, Euler characteristic),
//!   and [`Surface`], a validated mesh with positions in ℝ³.
//! - [`geometry`]: intrinsic quantities from edge lengths (angles, cotans, areas, Gauss
//!   curvature) and embedded ones from positions (normals).
//! - [`io`]: OBJ parsing from memory.
//! - [`surfaces`]: explicit families from the thesis and test surfaces, with validated parameters.
//! - [`operators`]: area and volume with their gradients, cotan mean curvature, and the sparse
//!   operators of the second variation (ch. 6).
//! - [`s3`]: quaternions, great-circle arcs and geodesic contours in S³ (§5.2, §5.5).
//! - [`harmonic`]: discrete harmonic maps into ℝ³ and S³ and the Pinkall–Polthier iteration
//!   (§3.2, §5.3).
//! - [`conjugation`]: the discrete conjugation to minimal and CMC surfaces (Thm 103, Thm 137),
//!   the contour patches it runs on, and the O,C-TO period problem (§5.6).
//! - [`spectra`]: spectra of the discrete Jacobi operator and their smooth references (ch. 6).
//! - [`geodesics`]: straightest geodesics, geodesic curvature and parallel translation (ch. 2).
//! - [`waves`]: discrete distance circles and wave textures (§2.5).
//! - [`hodge`]: Hodge–Helmholtz decomposition of face vector fields and conjugate harmonic
//!   functions (ch. 7, §3.4).
//! - [`hierarchy`]: Rivara-refined triangle hierarchies and their interpolation (ch. 8).
//!
//! The library does no file I/O, no printing and no CLI; every fallible function returns
//! [`GeomError`] (module `error`).
//!
//! Public-surface policy: each module re-exports its API at its root (`pub use`) and keeps its
//! submodules private (`mod x;`), so every item has one path, `geom::<module>::<Item>`; helpers
//! shared inside the crate are `pub(crate)`. The crate root additionally re-exports the four
//! types used everywhere ([`GeomError`], [`Result`], [`SurfaceMesh`], [`Surface`]).

pub mod conjugation;
mod error;
pub mod geodesics;
pub mod geometry;
pub mod harmonic;
pub mod hierarchy;
pub mod hodge;
pub mod io;
pub mod linalg;
pub mod mesh;
pub mod minimal;
pub mod operators;
pub mod random;
pub mod s3;
pub mod spectra;
pub mod surfaces;
mod symmetry;
pub mod waves;

pub use error::{GeomError, Result};
pub use mesh::Surface;
pub use mesh::SurfaceMesh;
