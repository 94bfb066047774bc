//! The flat rectangle [0, x0] × [0, y0] with an n × m grid (thesis §6.5, the square example).

use glam::DVec3;

use crate::error::{require_at_least, require_positive, Result};
use crate::mesh::Surface;

/// How each grid square is cut into triangles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DiagonalPattern {
    /// Every square cut by the diagonal from lower left to upper right (the thesis' choice).
    LowerLeftUpperRight,
    /// Diagonals alternate direction in a checkerboard pattern.
    Alternating,
    /// Four triangles around an added centre vertex per square.
    UnionJack,
}

/// Rectangle grid with `n` squares along x and `m` along y, vertex (i, j) at (i x0/n, j y0/m, 0)
/// with index `j (n+1) + i`; union-jack centre vertices follow, square (i, j) at
/// `(n+1)(m+1) + j n + i`. Triangles are counter-clockwise seen from +z.
pub fn rectangle_grid(x0: f64, y0: f64, n: usize, m: usize, pattern: DiagonalPattern) -> Result<Surface> {
    require_positive("x0", x0)?;
    require_positive("y0", y0)?;
    require_at_least("n", n, 1)?;
    require_at_least("m", m, 1)?;
    let id = |i: usize, j: usize| j * (n + 1) + i;
    let mut positions: Vec<DVec3> = (0..=m)
        .flat_map(|j| (0..=n).map(move |i| DVec3::new(x0 * i as f64 / n as f64, y0 * j as f64 / m as f64, 0.0)))
        .collect();
    let mut faces = Vec::with_capacity(4 * n * m);
    for j in 0..m {
        for i in 0..n {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            let ll_ur = match pattern {
                DiagonalPattern::LowerLeftUpperRight => true,
                DiagonalPattern::Alternating => (i + j) % 2 == 0,
                DiagonalPattern::UnionJack => {
                    let centre = positions.len();
                    positions.push(0.25 * (positions[a] + positions[b] + positions[c] + positions[d]));
                    faces.extend([[a, b, centre], [b, c, centre], [c, d, centre], [d, a, centre]]);
                    continue;
                }
            };
            if ll_ur {
                faces.extend([[a, b, c], [a, c, d]]);
            } else {
                faces.extend([[a, b, d], [b, c, d]]);
            }
        }
    }
    Surface::new(positions, faces)
}
