//! Icospheres: the icosahedron with every face split into 4^level triangles, projected to the
//! sphere of radius R.

use std::collections::HashMap;

use glam::DVec3;

use super::icosahedron;
use crate::error::{require_positive, GeomError, Result};
use crate::mesh::Surface;

/// Icosphere of the given `radius` after `level` midpoint subdivisions (20·4^level faces).
pub fn icosphere(radius: f64, level: usize) -> Result<Surface> {
    require_positive("radius", radius)?;
    if level > 10 {
        return Err(GeomError::InvalidParameter {
            name: "level",
            value: level.to_string(),
            reason: "must be at most 10 (20·4^10 faces)".into(),
        });
    }
    let base = icosahedron()?;
    let mut positions = base.positions;
    let mut faces: Vec<[usize; 3]> = base.mesh.faces().to_vec();
    for _ in 0..level {
        let mut midpoint: HashMap<(usize, usize), usize> = HashMap::new();
        let mut mid = |a: usize, b: usize, positions: &mut Vec<DVec3>| {
            *midpoint.entry((a.min(b), a.max(b))).or_insert_with(|| {
                positions.push((positions[a] + positions[b]).normalize());
                positions.len() - 1
            })
        };
        let mut next = Vec::with_capacity(4 * faces.len());
        for [a, b, c] in faces {
            let ab = mid(a, b, &mut positions);
            let bc = mid(b, c, &mut positions);
            let ca = mid(c, a, &mut positions);
            next.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
        }
        faces = next;
    }
    Surface::new(positions.into_iter().map(|p| p * radius).collect(), faces)
}
