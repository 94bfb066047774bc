//! A triangle mesh immersed in ℝ³: validated connectivity paired with one position per vertex.

use glam::DVec3;

use super::SurfaceMesh;
use crate::error::Result;

/// A triangle mesh immersed in ℝ³.
#[derive(Debug, Clone)]
pub struct Surface {
    /// Connectivity.
    pub mesh: SurfaceMesh,
    /// One position per vertex.
    pub positions: Vec<DVec3>,
}

impl Surface {
    /// Validates connectivity and pairs it with positions.
    pub fn new(positions: Vec<DVec3>, faces: Vec<[usize; 3]>) -> Result<Self> {
        let mesh = SurfaceMesh::new(positions.len(), faces)?;
        Ok(Surface { mesh, positions })
    }
}
