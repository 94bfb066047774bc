//! Vertex clustering (Rossignac & Borrel 1993) for meshes too large to draw in a page: vertices
//! snap to a uniform grid over the bounding box, each occupied cell becomes one vertex at the
//! mean position (and mean fields) of its vertices, faces with two corners in one cell vanish and
//! repeated faces are kept once. Coarser grids are tried until the face count fits.

use std::collections::HashMap;

use super::mesh::ViewMesh;

/// `m` itself if it has at most `max_faces` faces, else its clustering on the finest grid (cells
/// per box edge, shrinking by 0.8) that gives at most `max_faces`.
pub fn decimate(m: &ViewMesh, max_faces: usize) -> Option<ViewMesh> {
    if m.faces.len() <= max_faces {
        return None;
    }
    // A surface's faces grow like 2·cells² on a grid of cells³: start there.
    let mut cells = ((max_faces as f64 / 2.0).sqrt().ceil() as u32).max(2);
    loop {
        let c = cluster(m, cells);
        if c.faces.len() <= max_faces || cells <= 2 {
            return Some(c);
        }
        cells = ((cells as f64 * 0.8) as u32).max(2);
    }
}

/// The clustering of `m` on a grid of `cells` per bounding-box edge.
pub fn cluster(m: &ViewMesh, cells: u32) -> ViewMesh {
    let (mut lo, mut hi) = ([f32::MAX; 3], [f32::MIN; 3]);
    for p in &m.positions {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let size = (0..3).map(|k| hi[k] - lo[k]).fold(0.0f32, f32::max).max(f32::MIN_POSITIVE);
    let cell_of = |p: &[f32; 3]| -> [u32; 3] {
        std::array::from_fn(|k| (((p[k] - lo[k]) / size * cells as f32) as u32).min(cells - 1))
    };
    let mut index: HashMap<[u32; 3], u32> = HashMap::new();
    let mut members: Vec<Vec<u32>> = Vec::new();
    let map: Vec<u32> = m
        .positions
        .iter()
        .enumerate()
        .map(|(v, p)| {
            let next = members.len() as u32;
            let c = *index.entry(cell_of(p)).or_insert(next);
            if c == next {
                members.push(Vec::new());
            }
            members[c as usize].push(v as u32);
            c
        })
        .collect();
    let mean3 = |field: &[[f32; 3]]| -> Vec<[f32; 3]> {
        members
            .iter()
            .map(|vs| {
                let mut s = [0.0f64; 3];
                for &v in vs {
                    (0..3).for_each(|k| s[k] += field[v as usize][k] as f64);
                }
                s.map(|x| (x / vs.len() as f64) as f32)
            })
            .collect()
    };
    let mean1 = |field: &[f32]| -> Vec<f32> {
        members
            .iter()
            .map(|vs| (vs.iter().map(|&v| field[v as usize] as f64).sum::<f64>() / vs.len() as f64) as f32)
            .collect()
    };
    let mut seen = std::collections::HashSet::new();
    let faces = m
        .faces
        .iter()
        .map(|f| f.map(|v| map[v as usize]))
        .filter(|f| f[0] != f[1] && f[1] != f[2] && f[2] != f[0])
        .filter(|f| {
            let mut key = *f;
            key.sort_unstable();
            seen.insert(key)
        })
        .collect();
    ViewMesh {
        positions: mean3(&m.positions),
        faces,
        scalars: m.scalars.iter().map(|(n, v)| (n.clone(), mean1(v))).collect(),
        vectors: m.vectors.iter().map(|(n, v)| (n.clone(), mean3(v))).collect(),
    }
}

/// The boundary edges of a triangle mesh: the edges that lie on exactly one face.
pub fn boundary_edges(faces: &[[u32; 3]]) -> Vec<[u32; 2]> {
    let mut count: HashMap<[u32; 2], u32> = HashMap::new();
    for f in faces {
        for k in 0..3 {
            let (a, b) = (f[k], f[(k + 1) % 3]);
            *count.entry([a.min(b), a.max(b)]).or_insert(0) += 1;
        }
    }
    let mut edges: Vec<[u32; 2]> = count.into_iter().filter(|&(_, n)| n == 1).map(|(e, _)| e).collect();
    edges.sort_unstable();
    edges
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The unit square [0,1]² as an n×n grid of 2n² triangles, with φ = x.
    fn grid(n: u32) -> ViewMesh {
        let mut positions = Vec::new();
        for j in 0..=n {
            for i in 0..=n {
                positions.push([i as f32 / n as f32, j as f32 / n as f32, 0.0]);
            }
        }
        let v = |i: u32, j: u32| j * (n + 1) + i;
        let mut faces = Vec::new();
        for j in 0..n {
            for i in 0..n {
                faces.push([v(i, j), v(i + 1, j), v(i + 1, j + 1)]);
                faces.push([v(i, j), v(i + 1, j + 1), v(i, j + 1)]);
            }
        }
        let phi = positions.iter().map(|p| p[0]).collect();
        ViewMesh { positions, faces, scalars: vec![("phi".into(), phi)], vectors: vec![] }
    }

    #[test]
    fn boundary_of_a_square_grid_is_its_perimeter() {
        // 4n edges on the perimeter of an n×n grid.
        assert_eq!(boundary_edges(&grid(7).faces).len(), 28);
    }

    #[test]
    fn clustering_fits_the_budget_and_keeps_a_linear_field() {
        let m = grid(200);
        assert!(decimate(&m, m.faces.len()).is_none());
        let d = decimate(&m, 5_000).unwrap();
        assert!(d.faces.len() <= 5_000 && d.faces.len() > 1_000, "{} faces", d.faces.len());
        // The mean of φ = x over a cell is the mean of x: the field stays equal to the coordinate.
        for (p, phi) in d.positions.iter().zip(&d.scalars[0].1) {
            assert!((p[0] - phi).abs() < 1e-6);
        }
        // The square stays a square: its corners survive as the extreme cluster means.
        let max_x = d.positions.iter().map(|p| p[0]).fold(0.0f32, f32::max);
        assert!(max_x > 0.98, "{max_x}");
    }
}
