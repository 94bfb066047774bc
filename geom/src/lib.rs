//! # geom — discrete differential geometry after K. Polthier, *Polyhedral Surfaces of Constant
//! Mean Curvature*
//!
//! Layers, bottom to top:
//! - [`mesh`]: connectivity only (half-edges, validation, boundary loops, Euler characteristic).
//! - [`geometry`]: intrinsic quantities from edge lengths (angles, cotans, areas, Gauss curvature)
//!   and embedded ones from positions (normals).
//! - [`surfaces`]: explicit families from the thesis and test surfaces, with validated parameters.
//! - [`io`]: OBJ parsing from memory.
//!
//! The library does no file I/O, no printing and no CLI; every fallible function returns
//! [`GeomError`].

pub mod conjugation;
pub mod error;
pub mod geodesics;
pub mod geometry;
pub mod harmonic;
pub mod hierarchy;
pub mod hodge;
pub mod io;
pub mod linalg;
pub mod mesh;
pub mod operators;
pub mod s3;
pub mod spectra;
pub mod surfaces;
pub mod waves;

pub use error::{GeomError, Result};
pub use mesh::Surface;
pub use mesh::SurfaceMesh;
