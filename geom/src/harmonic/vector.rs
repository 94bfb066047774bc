//! The little vector algebra the harmonic-map code needs, for ℝ³ and ℝ⁴ (S³ ⊂ ℝ⁴).

use std::ops::{Add, AddAssign, Mul, Sub};

use glam::{DVec3, DVec4};

/// A Euclidean vector of ℝ³ or ℝ⁴.
pub trait Vector:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<f64, Output = Self> + AddAssign + Send + Sync + 'static
{
    /// The zero vector.
    const ZERO: Self;
    /// Euclidean inner product.
    fn dot(self, other: Self) -> f64;
    /// |v|².
    fn norm_squared(self) -> f64 {
        self.dot(self)
    }
}

impl Vector for DVec3 {
    const ZERO: Self = DVec3::ZERO;
    fn dot(self, other: Self) -> f64 {
        DVec3::dot(self, other)
    }
}

impl Vector for DVec4 {
    const ZERO: Self = DVec4::ZERO;
    fn dot(self, other: Self) -> f64 {
        DVec4::dot(self, other)
    }
}
