//! Where a drawn conjugate patch leaves the half-spaces of its symmetry planes. A CMC patch bounded
//! by planar symmetry arcs (Def. 140) meets each plane along its arc and lies on one side of it
//! (the O,C-TO patch lies in the orthoscheme of arcs 1, 3, 5 and inside the cube faces of arcs 2,
//! 4), so a drawing that crosses a plane next to its rim folds back over the rim (a tooth), and one
//! that crosses a mirror plane overlaps its reflected copy.

use glam::DVec3;

use super::period::ArcPlane;

/// How a drawn patch (triangles over points) sits against its arc planes.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneSides {
    /// Rim vertices (on the open edges of the drawing) with a neighbouring vertex beyond a plane
    /// that holds the rim vertex: the rim folds back over that plane there.
    pub rim_folds: usize,
    /// Rim vertices lying in at least one arc plane.
    pub rim_points: usize,
    /// Per arc plane, the largest distance of a vertex of the drawing beyond it (0 if none is).
    pub beyond: Vec<f64>,
}

/// The plane sides of the patch `positions`/`faces` bounded by `planes`. The inner side of each
/// plane is the side of the vertex mean; a vertex is in a plane when closer than `on_plane`, and
/// beyond it when farther than `on_plane` on the outer side. (At a period-free O,C-TO point the
/// planes of arcs 2 and 4 coincide, so a rim point may lie in two planes away from a corner.)
pub fn plane_sides(positions: &[DVec3], faces: &[[usize; 3]], planes: &[ArcPlane], on_plane: f64) -> PlaneSides {
    let mean = positions.iter().fold(DVec3::ZERO, |a, &b| a + b) / positions.len().max(1) as f64;
    let outward: Vec<f64> = planes.iter().map(|p| -(mean.dot(p.normal) - p.height).signum()).collect();
    let beyond_of = |x: DVec3, k: usize| outward[k] * (x.dot(planes[k].normal) - planes[k].height);
    let mut edges = std::collections::BTreeMap::new();
    let mut neighbours = vec![Vec::new(); positions.len()];
    for f in faces {
        for i in 0..3 {
            let (a, b) = (f[i], f[(i + 1) % 3]);
            *edges.entry((a.min(b), a.max(b))).or_insert(0usize) += 1;
            neighbours[a].push(b);
            neighbours[b].push(a);
        }
    }
    let mut rim: Vec<usize> = edges.iter().filter(|(_, &c)| c == 1).flat_map(|(&(a, b), _)| [a, b]).collect();
    rim.sort_unstable();
    rim.dedup();
    let (mut rim_folds, mut rim_points) = (0, 0);
    for &v in &rim {
        let held: Vec<usize> = (0..planes.len()).filter(|&k| beyond_of(positions[v], k).abs() < on_plane).collect();
        if !held.is_empty() {
            rim_points += 1;
            if neighbours[v].iter().any(|&u| held.iter().any(|&k| beyond_of(positions[u], k) > on_plane)) {
                rim_folds += 1;
            }
        }
    }
    let beyond = (0..planes.len()).map(|k| positions.iter().map(|&x| beyond_of(x, k)).fold(0.0, f64::max)).collect();
    PlaneSides { rim_folds, rim_points, beyond }
}
