//! Parameter-grid surfaces: disk, open cylinder, catenoid annulus and torus.

use std::f64::consts::TAU;

use glam::DVec3;

use crate::error::{require_at_least, require_positive, GeomError, Result};
use crate::mesh::Surface;

/// Triangulated (u, v) grid with `nu` columns around a closed u-loop and `nv` rows; `wrap_v`
/// closes the v direction too (torus). Vertex (i, j) has index `j·nu + i`. Each quad
/// (i,j),(i+1,j),(i+1,j+1),(i,j+1) is split along its (i,j)–(i+1,j+1) diagonal, keeping the
/// orientation of p_u × p_v.
pub(crate) fn periodic_grid(nu: usize, nv: usize, wrap_v: bool, point: impl Fn(f64, f64) -> DVec3) -> Result<Surface> {
    let rows = if wrap_v { nv } else { nv + 1 };
    let positions = (0..rows)
        .flat_map(|j| (0..nu).map(move |i| (i, j)))
        .map(|(i, j)| point(i as f64 / nu as f64, j as f64 / nv as f64))
        .collect();
    let id = |i: usize, j: usize| (j % rows) * nu + i % nu;
    let mut faces = Vec::with_capacity(2 * nu * nv);
    for j in 0..nv {
        for i in 0..nu {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            faces.extend([[a, b, c], [a, c, d]]);
        }
    }
    Surface::new(positions, faces)
}

/// Open cylinder of radius `r` and height `h` around the z-axis, `sectors` around and `rings` rows
/// of quads; outward normals. Two boundary circles.
pub fn cylinder(r: f64, h: f64, sectors: usize, rings: usize) -> Result<Surface> {
    require_positive("radius", r)?;
    require_positive("height", h)?;
    require_at_least("sectors", sectors, 3)?;
    require_at_least("rings", rings, 1)?;
    periodic_grid(sectors, rings, false, |u, v| DVec3::new(r * (TAU * u).cos(), r * (TAU * u).sin(), h * v))
}

/// Catenoid annulus x = c·cosh(z/c), z ∈ [−y_max, y_max], sampled on a parameter grid (the smooth
/// catenoid, not the discrete minimal one of Thm 107).
pub fn catenoid_annulus(c: f64, y_max: f64, sectors: usize, rings: usize) -> Result<Surface> {
    require_positive("waist", c)?;
    require_positive("height", y_max)?;
    require_at_least("sectors", sectors, 3)?;
    require_at_least("rings", rings, 1)?;
    periodic_grid(sectors, rings, false, |u, v| {
        let z = y_max * (2.0 * v - 1.0);
        let x = c * (z / c).cosh();
        DVec3::new(x * (TAU * u).cos(), x * (TAU * u).sin(), z)
    })
}

/// Torus with centre-line radius `big_r` and tube radius `small_r` (`small_r < big_r`), `nu`
/// segments around the axis and `nv` around the tube; outward normals.
pub fn torus(big_r: f64, small_r: f64, nu: usize, nv: usize) -> Result<Surface> {
    require_positive("major_radius", big_r)?;
    require_positive("minor_radius", small_r)?;
    if small_r >= big_r {
        return Err(GeomError::InvalidParameter {
            name: "minor_radius",
            value: small_r.to_string(),
            reason: format!("must be smaller than major_radius = {big_r} (else the torus self-intersects)"),
        });
    }
    require_at_least("nu", nu, 3)?;
    require_at_least("nv", nv, 3)?;
    periodic_grid(nu, nv, true, |u, v| {
        let (su, cu) = (TAU * u).sin_cos();
        let (sv, cv) = (TAU * v).sin_cos();
        DVec3::new((big_r + small_r * cv) * cu, (big_r + small_r * cv) * su, small_r * sv)
    })
}

/// Flat disk of radius `r` in the z = 0 plane: a centre vertex, `rings` concentric rings of
/// `sectors` vertices each; counter-clockwise seen from +z.
pub fn disk(r: f64, sectors: usize, rings: usize) -> Result<Surface> {
    require_positive("radius", r)?;
    require_at_least("sectors", sectors, 3)?;
    require_at_least("rings", rings, 1)?;
    let mut positions = vec![DVec3::ZERO];
    for j in 1..=rings {
        let rho = r * j as f64 / rings as f64;
        positions.extend((0..sectors).map(|i| {
            let (s, c) = (TAU * i as f64 / sectors as f64).sin_cos();
            DVec3::new(rho * c, rho * s, 0.0)
        }));
    }
    let id = |i: usize, j: usize| 1 + (j - 1) * sectors + i % sectors;
    let mut faces = Vec::new();
    for i in 0..sectors {
        faces.push([0, id(i, 1), id(i + 1, 1)]);
    }
    for j in 1..rings {
        for i in 0..sectors {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            faces.extend([[a, c, b], [a, d, c]]);
        }
    }
    Surface::new(positions, faces)
}
