//! The named meshes of the catalogue: generated test grids (squares, disks, tori, cubes, the
//! pretzel, …) shared by every kind that takes a named `surface = "…"` (topology, geodesics,
//! wave_textures, hodge; not the `gallery`, whose surfaces are its own). A name means one grid
//! everywhere; `resolution` = n is the one size parameter, and [`NamedSurface::size`] states the
//! vertex and face counts as functions of n (shown by `polycmc list`).

use glam::DVec3;

use geom::surfaces::{self, DiagonalPattern};
use geom::Surface;

use polycmc_engine::choice;
use polycmc_engine::kind::{KindError, Rejection};

choice! {
    /// A generated surface; v and f are its vertex and face counts at resolution n.
    pub enum NamedSurface {
        /// [0, 4]², n × n squares, alternating diagonals; v = (n+1)², f = 2n².
        Square = "square",
        /// [0, 1]², n × n squares cut lower left to upper right; v = (n+1)², f = 2n².
        UnitSquare = "unit_square",
        /// [−1, 1]², n × n squares, alternating diagonals; v = (n+1)², f = 2n².
        CentredSquare = "centred_square",
        /// Unit disk, s = max(n, 3) sectors, r = ⌈n/2⌉ rings; v = 1 + s·r, f = s·(2r − 1).
        Disk = "disk",
        /// Open cylinder r = 1, height 2, s = max(n, 3) sectors, n rings; v = s·(n+1), f = 2s·n.
        Cylinder = "cylinder",
        /// Catenoid annulus (waist 1, height ±1.2), s = max(n, 3) sectors, n rings; v = s·(n+1), f = 2s·n.
        Catenoid = "catenoid",
        /// Unit icosphere, subdivision level n ≤ 8; v = 10·4ⁿ + 2, f = 20·4ⁿ.
        Icosphere = "icosphere",
        /// Unit icosphere, n segments per icosahedron edge rounded down to a power of two (level
        /// L = ⌊log₂ n⌋); v = 10·4ᴸ + 2, f = 20·4ᴸ.
        IcosphereSegments = "icosphere_segments",
        /// Torus R = 3, r = 1, 3n axial × n tube segments (n ≥ 3); v = 3n², f = 6n².
        Torus = "torus",
        /// Torus R = 3, r = 1, a = 2·max(n, 2) axial × t = max(n, 3) tube segments; v = a·t, f = 2a·t.
        Torus2to1 = "torus_2to1",
        /// Torus R = 3, r = 1, n axial × t = max(⌊n/2⌋, 3) tube segments (n ≥ 3); v = n·t, f = 2n·t.
        TorusAxial = "torus_axial",
        /// Cube of edge 2 centred at 0, n squares per edge; v = 6n² + 2, f = 12n².
        Cube = "cube",
        /// Cube of edge 1 centred at 0, n squares per edge; v = 6n² + 2, f = 12n².
        UnitCube = "unit_cube",
        /// Voxel genus-2 pretzel (exact corners), n squares per unit edge; v = 50n² − 2, f = 100n².
        Pretzel = "pretzel",
        /// The pretzel after 3 smoothing steps; v = 50n² − 2, f = 100n².
        PretzelSmooth = "pretzel_smooth",
        /// The pretzel after 2n smoothing steps; v = 50n² − 2, f = 100n².
        PretzelSmooth2n = "pretzel_smooth_2n",
    }
}

impl NamedSurface {
    /// Rejects a `resolution` out of range for this surface.
    pub fn check(self, n: usize) -> Result<(), Rejection> {
        use NamedSurface::*;
        let (min, max) = match self {
            Icosphere => (0, 8),
            IcosphereSegments => (1, 256),
            Torus | TorusAxial => (3, 4096),
            _ => (1, 4096),
        };
        if (min..=max).contains(&n) {
            Ok(())
        } else {
            Err(Rejection::new("resolution", format!("must be in {min}..={max} for {self}")))
        }
    }

    /// (vertices, faces) at resolution `n` (the formulas of the variant docs).
    pub fn size(self, n: usize) -> (usize, usize) {
        use NamedSurface::*;
        let (s, ico) = (n.max(3), |l: u32| (10 * 4usize.pow(l) + 2, 20 * 4usize.pow(l)));
        match self {
            Square | UnitSquare | CentredSquare => ((n + 1).pow(2), 2 * n * n),
            Disk => (1 + s * n.div_ceil(2), s * (2 * n.div_ceil(2) - 1)),
            Cylinder | Catenoid => (s * (n + 1), 2 * s * n),
            Icosphere => ico(n as u32),
            IcosphereSegments => ico(n.ilog2()),
            Torus => (3 * n * n, 6 * n * n),
            Torus2to1 => (2 * n.max(2) * s, 4 * n.max(2) * s),
            TorusAxial => (n * (n / 2).max(3), 2 * n * (n / 2).max(3)),
            Cube | UnitCube => (6 * n * n + 2, 12 * n * n),
            Pretzel | PretzelSmooth | PretzelSmooth2n => (50 * n * n - 2, 100 * n * n),
        }
    }

    /// Builds the surface at resolution `n`.
    pub fn build(self, n: usize) -> Result<Surface, KindError> {
        use NamedSurface::*;
        let s = match self {
            Square => surfaces::rectangle_grid(4.0, 4.0, n, n, DiagonalPattern::Alternating)?,
            UnitSquare => surfaces::rectangle_grid(1.0, 1.0, n, n, DiagonalPattern::LowerLeftUpperRight)?,
            CentredSquare => {
                let mut s = surfaces::rectangle_grid(2.0, 2.0, n, n, DiagonalPattern::Alternating)?;
                for q in &mut s.positions {
                    *q -= DVec3::new(1.0, 1.0, 0.0);
                }
                s
            }
            Disk => surfaces::disk(1.0, n.max(3), n.div_ceil(2))?,
            Cylinder => surfaces::cylinder(1.0, 2.0, n.max(3), n)?,
            Catenoid => surfaces::catenoid_annulus(1.0, 1.2, n.max(3), n)?,
            Icosphere => surfaces::icosphere(1.0, n)?,
            IcosphereSegments => surfaces::icosphere(1.0, n.ilog2() as usize)?,
            Torus => surfaces::torus(3.0, 1.0, 3 * n, n)?,
            Torus2to1 => surfaces::torus(3.0, 1.0, 2 * n.max(2), n.max(3))?,
            TorusAxial => surfaces::torus(3.0, 1.0, n, (n / 2).max(3))?,
            Cube => surfaces::cube(2.0, n)?,
            UnitCube => surfaces::cube(1.0, n)?,
            Pretzel => surfaces::pretzel(1.0, n, 0)?,
            PretzelSmooth => surfaces::pretzel(1.0, n, 3)?,
            PretzelSmooth2n => surfaces::pretzel(1.0, n, 2 * n)?,
        };
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The built meshes have the documented sizes (counted by hand from each generator's grid:
    /// squares × 2 triangles; closed surfaces then satisfy v = f/2 + χ).
    #[test]
    fn built_sizes_match_the_documented_formulas() {
        for &s in NamedSurface::ALL {
            for n in [3, 4, 5] {
                if s.check(n).is_err() {
                    continue;
                }
                let m = s.build(n).unwrap().mesh;
                assert_eq!((m.vertex_count(), m.face_count()), s.size(n), "{s} at n = {n}");
            }
        }
    }

    /// Out-of-range resolutions are rejected, never built.
    #[test]
    fn out_of_range_resolutions_are_rejected() {
        assert!(NamedSurface::Torus.check(2).is_err());
        assert!(NamedSurface::Icosphere.check(9).is_err());
        assert!(NamedSurface::Square.check(0).is_err());
        assert!(NamedSurface::Icosphere.check(0).is_ok());
    }
}
