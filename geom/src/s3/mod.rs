//! The 3-sphere as the unit quaternions (thesis §5.2): quaternion algebra on `DVec4` (x, y, z = i, j, k
//! parts, w = real part), the exponential map of the Lie algebra Im ℍ ≅ ℝ³, great-circle arcs and
//! geodesic contours built from Lie-algebra directions and lengths (notes octo-contour.md §2).

mod contour;
mod great_circle;
mod quaternion;
mod test_contours;

pub use contour::{close_octo_contour, octo_directions, Branch, SphericalContour, OCTO_ANGLES};
pub use great_circle::GreatCircleArc;
pub use quaternion::{exp_imag, from_imag, im, qconj, qmul, ONE};
pub use test_contours::{clifford_quadrilateral, lawson_quadrilateral, octant_triangle};

#[cfg(test)]
mod tests;
