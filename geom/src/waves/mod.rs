//! Geodesic flow (thesis §2.5): discrete distance circles of point waves and branched wave
//! textures with their animation.

mod distance_circles;
mod texture_atlas;

pub use distance_circles::{BranchVertex, DistanceCircles, FrontStats, Origin, Particle, PathPiece, WaveParams};
pub use texture_atlas::{build_wave_texture, AbstractTexel, BranchedTexture, ChartRect, TextureAtlas};

#[cfg(test)]
mod tests;
