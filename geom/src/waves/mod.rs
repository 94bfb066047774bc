//! Geodesic flow (thesis §2.5): distance circles and branched wave textures.
