//! The 3-sphere as the unit quaternions (thesis §5.2): quaternion algebra on `DVec4` (x, y, z = i, j, k
//! parts, w = real part), the exponential map of the Lie algebra Im ℍ ≅ ℝ³, great-circle arcs and
//! geodesic contours built from Lie-algebra directions and lengths (§5.5, Remark 115), and
//! contours whose conjugates are known in closed form (Cor. 139, Fig. 5.5).

mod contour;
mod great_circle;
mod known_contours;
mod quaternion;

pub use contour::{close_octo_contour, octo_directions, Branch, SphericalContour, OCTO_ANGLES};
pub use great_circle::GreatCircleArc;
pub use known_contours::{clifford_quadrilateral, lawson_quadrilateral, octant_triangle};
pub(crate) use quaternion::{im, qconj, qmul};

#[cfg(test)]
mod tests;
