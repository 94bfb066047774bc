//! Explicit surfaces: each generator takes typed parameters, validates them and returns a
//! [`Surface`](crate::mesh::Surface) (connectivity + positions in ℝ³).

mod alternating_cylinder;
mod coons_patch;
mod costa;
mod costa_portion;
mod discrete_catenoid;
mod discrete_helicoid;
mod elliptic;
mod grid;
mod noid;
mod parameter_domain;
mod platonic;
mod revolution;
mod sphere;
mod torus_domain;
mod trapezoid_delaunay;
mod unduloid;
mod voxel;
mod weierstrass;
mod weierstrass_p;

pub use alternating_cylinder::AlternatingCylinder;
pub use costa_portion::{costa_portion, costa_portion_graded, CostaPortion, CostaSymmetry, EndGrading};
pub use discrete_catenoid::{
    discrete_catenoid, discrete_catenoid_from_rings, unit_catenoid_spacing, DiscreteCatenoidParams,
};
pub use discrete_helicoid::{discrete_helicoid, lemma111_outer_radius, DiscreteHelicoid, DiscreteHelicoidParams};
pub use grid::{rectangle_grid, DiagonalPattern};
pub use noid::{noid_portion, NoidPortion};
pub use parameter_domain::ParameterDomain;
pub use platonic::{icosahedron, octahedron, tetrahedron};
pub use revolution::{catenoid_annulus, cylinder, disk, torus};
pub use sphere::icosphere;
pub use torus_domain::TorusDomain;
pub use trapezoid_delaunay::TrapezoidDelaunay;
pub use unduloid::Unduloid;
pub use voxel::{cube, pretzel, voxel_surface};
pub use weierstrass::{weierstrass_surface, WeierstrassData};
pub use weierstrass_p::{square_lattice_g2, weierstrass_p, weierstrass_zeta};
