//! Geodesic flow (thesis §2.5): discrete distance circles of point waves and branched wave
//! textures with their animation.

pub mod distance_circles;
pub mod texture_atlas;

pub use distance_circles::{BranchVertex, DistanceCircles, FrontStats, Origin, Particle, PathPiece, WaveParams};
pub use texture_atlas::{AbstractTexel, BranchedTexture, TextureAtlas};

#[cfg(test)]
mod tests;
