//! Ambient points: the same intrinsic layer serves meshes in ℝ², ℝ³ and ℝ⁴ (S³ ⊂ ℝ⁴ in ch. 5).

use glam::{DVec2, DVec3, DVec4};

/// A point of a Euclidean ambient space ℝⁿ.
pub trait AmbientPoint: Copy + Send + Sync {
    /// Euclidean distance |p − q|.
    fn distance(self, other: Self) -> f64;
    /// Whether every coordinate is finite.
    fn is_finite(self) -> bool;
}

macro_rules! impl_ambient {
    ($($t:ty),*) => {$(
        impl AmbientPoint for $t {
            fn distance(self, other: Self) -> f64 { (self - other).length() }
            fn is_finite(self) -> bool { <$t>::is_finite(self) }
        }
    )*};
}
impl_ambient!(DVec2, DVec3, DVec4);
