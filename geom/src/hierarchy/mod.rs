//! Triangle hierarchies refined by Rivara bisection, and interpolation between differently refined
//! hierarchies (thesis ch. 8: Alg. 177, §8.2 level maps, Condition 178, Thm 179, Thm 180).
//!
//! The combinatorics (which triangle is a child of which, which vertex is the topological midpoint
//! of which edge) is kept apart from the geometry (the global vertex array): a vertex inserted by a
//! bisection belongs topologically to the midpoint of its parent edge wherever a later numerical
//! process moves it.

mod interpolate;
mod rivara;

pub use interpolate::{bernstein_weights, interpolate};
pub use rivara::{level_map, NodeId, TriangleHierarchy};

#[cfg(test)]
mod tests;
