//! Explicit surfaces: each generator takes typed parameters, validates them and returns a
//! [`Surface`] (connectivity + positions in ℝ³).

use glam::DVec3;

use crate::error::Result;
use crate::mesh::SurfaceMesh;

mod catenoid_patch;
mod discrete_catenoid;
mod grid;
mod parameter_domain;
pub mod pentagon;
mod platonic;
pub mod polygon_patch;
mod revolution;
mod sphere;
mod voxel;
mod weierstrass;

pub use catenoid_patch::half_catenoid;
pub use discrete_catenoid::{
    discrete_catenoid, discrete_catenoid_from_rings, unit_catenoid_spacing, DiscreteCatenoidParams,
};
pub use grid::{rectangle_grid, DiagonalPattern};
pub use parameter_domain::ParameterDomain;
pub use pentagon::{pentagon_mesh, THESIS_PENTAGON_SIZES};
pub use platonic::{icosahedron, octahedron, tetrahedron};
pub use polygon_patch::{
    quadrilateral_polygon_mesh, triangle_polygon_mesh, BoundaryLabel, ContourPatch, PlanarPolygonMesh,
};
pub use revolution::{catenoid_annulus, cylinder, disk, torus};
pub use sphere::icosphere;
pub use voxel::{cube, pretzel, voxel_surface};
pub use weierstrass::{weierstrass_surface, WeierstrassData};

/// A triangle mesh immersed in ℝ³.
#[derive(Debug, Clone)]
pub struct Surface {
    /// Connectivity.
    pub mesh: SurfaceMesh,
    /// One position per vertex.
    pub positions: Vec<DVec3>,
}

impl Surface {
    /// Validates connectivity and pairs it with positions.
    pub fn new(positions: Vec<DVec3>, faces: Vec<[usize; 3]>) -> Result<Self> {
        let mesh = SurfaceMesh::new(positions.len(), faces)?;
        Ok(Surface { mesh, positions })
    }
}
