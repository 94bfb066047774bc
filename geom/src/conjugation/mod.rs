//! Discrete conjugation: the Euclidean id* of discrete minimal surfaces (Thm 103, non-conforming
//! at edge midpoints) and the conjugation of discrete harmonic maps into S³ to discrete CMC
//! surfaces in ℝ³ (Def. 135, Thm 137), with the O,C-TO period (§5.6) and the reflection group
//! that extends a fundamental patch to a cube cell.

mod catenoid_patch;
mod euclidean;
mod flux_mean_curvature;
mod mirror_tiles;
mod octo;
mod patch_mesh;
mod pentagon;
mod period;
mod plane_sides;
mod polygon_patch;
mod reflection;
mod root_bracket;
mod schwarz;
mod spherical;
mod tetragonal_p;

pub use catenoid_patch::half_catenoid;
pub use euclidean::{
    conjugate_conforming, conjugate_harmonic_map, conjugate_nonconforming, ConformingConjugate, NonConformingConjugate,
};
pub use flux_mean_curvature::{flux_mean_curvature, FluxMeanCurvature};
pub use mirror_tiles::{copy_patch, mirror_tiles, AffineIsometry};
pub use octo::{
    evaluate_octo, octo_patch_mesh, octo_period_per_step, solve_octo_root, OctoEvaluation, OctoFamily, OctoRoot,
    OctoSetup,
};
pub use patch_mesh::{conjugate_midpoint_mesh, conjugate_patch_mesh};
pub use pentagon::{pentagon_mesh, THESIS_PENTAGON_SIZES};
pub use period::{arc_planes, conjugate_corner_angles, octo_period, ArcPlane, OctoPeriod};
pub use plane_sides::{plane_sides, PlaneSides};
pub use polygon_patch::{
    quadrilateral_polygon_mesh, triangle_polygon_mesh, BoundaryLabel, ContourPatch, PlanarPolygonMesh,
};
pub use reflection::{reflect_patch, reflection_group};
pub(crate) use root_bracket::brent_root;
pub use root_bracket::BracketedRoot;
pub use schwarz::{
    schwarz_p, MirrorPlane, SchwarzP, SchwarzPOptions, SideVertices, SCHWARZ_D_CORNERS, SCHWARZ_P_UNIT_CELL_AREA,
};
pub use spherical::{conjugate_s3, SphericalConjugate};
pub use tetragonal_p::{box_member, box_pentagon, cube_member, BoxFamily, BoxMember};

#[cfg(test)]
mod lawson_tests;
#[cfg(test)]
mod schwarz_tests;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod tetragonal_p_tests;

/// The values reached by integrating along a spanning tree; an unreached element (vertex, edge or
/// face `what` i) means the mesh is not connected.
fn all_reached(values: Vec<Option<glam::DVec3>>, what: &'static str) -> crate::error::Result<Vec<glam::DVec3>> {
    values
        .into_iter()
        .enumerate()
        .map(|(i, v)| v.ok_or(crate::error::GeomError::NotConnected { element: what, index: i }))
        .collect()
}
