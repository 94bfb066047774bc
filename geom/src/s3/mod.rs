//! The 3-sphere as the unit quaternions (thesis §5.2): quaternion algebra on `DVec4` (x, y, z = i, j, k
//! parts, w = real part), the exponential map of the Lie algebra Im ℍ ≅ ℝ³, great-circle arcs and
//! geodesic contours built from Lie-algebra directions and lengths (§5.5, Remark 115), and
//! contours whose conjugates are known in closed form (Cor. 139, Fig. 5.5), and the half-turns about
//! great circles that reflect a patch to a closed surface (Remark 126, Fig. 5.5).

mod contour;
mod great_circle;
mod known_contours;
mod quaternion;
mod reflection;

pub use contour::{close_octo_contour, octo_directions, Branch, SphericalContour, OCTO_ANGLES};
pub use great_circle::GreatCircleArc;
pub use known_contours::{clifford_quadrilateral, lawson_quadrilateral, octant_triangle};
pub(crate) use quaternion::{im, qconj, qmul};
pub use reflection::{
    great_circle_half_turn, great_circle_half_turn_quaternion, half_turn_group, reflect_patch_s3, HalfTurnGroup,
    ReflectedSurface,
};

#[cfg(test)]
mod reflection_tests;
#[cfg(test)]
mod tests;
