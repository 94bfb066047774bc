//! The complete embedded discrete minimal helicoids of Polthier–Rossman (thesis Thm 112), made of
//! planar quadrilaterals each triangulated by four coplanar triangles (§4.8, Figs. 4.4, 4.5).
//!
//! **Vertices** (Thm 112): for i, j ∈ ℤ, with L_i the horizontal line through (0, 0, ir) in the
//! direction (cos iθ, sin iθ, 0),
//!
//!   p_{i,j} = s_j (cos iθ, sin iθ, 0) + (0, 0, ir),  s_j = r sinh(x₀ + jδ) / sin θ,
//!
//! θ ∈ (0, π/2), r, δ ≠ 0 (the theorem allows any reals; r = 0 or δ = 0 collapses the surface).
//!
//! **Connectivity** (Fig. 4.4, derived here since the thesis gives it only as a picture): the
//! planar quadrilaterals are the stars of the vertices p' = p_{i,j} with i + j even, with corners
//! p_{i,j−1}, p_{i+1,j}, p_{i,j+1}, p_{i−1,j} (in this cyclic order) and the four triangles
//! (p', corner_k, corner_{k+1}). The vertices with i + j odd are the corners; each has the four
//! corner neighbours p_{i±1,j±1}. *Planarity*: the half-turn about L_i maps L_{i+1} to L_{i−1}
//! keeping s, so it swaps p_{i+1,j} and p_{i−1,j} and fixes L_i; hence their midpoint lies on L_i
//! and all five points lie in the plane spanned by L_i and p_{i+1,j} − p_{i−1,j}. The same
//! half-turn swaps the two edges at p_{i,j−1} and at p_{i,j+1}: two pairs of adjacent equal edges,
//! none horizontal or vertical (§4.8). As sinh is monotone, p' lies on L_i between p_{i,j∓1},
//! inside its quadrilateral. A screw motion (i, j) ↦ (i + 2, j) (rotation 2θ, lift 2r) maps the
//! surface to itself; (i, j) ↦ (i + 1, j) does not (it swaps centres and corners).
//!
//! **Minimality** (∇_p area = ½ Σ_{T ∋ p} J(opposite edge) = 0, eq. 4.3): at a centre p' the four
//! terms are one rotation J of the closed boundary polygon of a planar quadrilateral, so they sum
//! to 0 — and stay 0 when p' moves anywhere inside it (Remark 146; Fig. 4.5's star(p')). At a
//! corner p, in each of the four planar quadrilaterals around p the two triangles (p', a, p),
//! (p', p, b) contribute ½J(a − b), the term of the single triangle (a, p, b) of the diagonal
//! a–b; so ∇_p area is that of Lemma 111's star(p) = (p, q_k, q_{k+1}), q = p_{i+1,j−1},
//! p_{i−1,j−1}, p_{i−1,j+1}, p_{i+1,j+1}, which after the screw motion taking L_i to L_0 and
//! r = 1 is the lemma's configuration with b = s_{j−1}, u = s_j, t = s_{j+1}. Lemma 111 holds
//! there: with S = sinh, C = cosh, x = x₀ + jδ,
//! −S(x − δ)(1 + 2S(x)²) + 2S(x)C(x − δ)C(x) = −S(x − δ)C(2x) + S(2x)C(x − δ) = S(x + δ),
//! i.e. t = s_{j+1} (the proof of Thm 112; √(1 + S²) = C needs no sign condition).
//!
//! **Convexity** (a condition the thesis omits — derived here): the argument at the corners needs
//! each quadrilateral convex. Its corners p_{i,j±1} lie on L_i at s_{j±1} and p_{i±1,j} project to
//! L_i at s_j cos θ; it is convex iff s_j cos θ lies strictly between s_{j−1} and s_{j+1}. For a
//! dart (s_j cos θ outside) the triangle of the diagonal opposite the reflex corner A has the
//! opposite orientation, the quadrilateral's area is |BCD| − |BAD|, and the quadrilateral's
//! contribution at A is minus Lemma 111's: the surface is not minimal (measured relative residual
//! 0.96 at θ = 1.3, δ = 0.9) and the Remark 146 triangulation of Lemma 111 folds. With
//! x = x₀ + jδ, δ > 0: sinh(x − δ) − cos θ sinh x = (cosh δ − cos θ) sinh x − sinh δ cosh x < 0 for
//! all x iff cosh δ − cos θ < sinh δ, i.e. e^{−δ} < cos θ. So the complete surface of Thm 112 is
//! embedded and minimal iff |δ| > −ln cos θ (for all x₀); `validate` requires it.
//!
//! **Finite portions**: i ∈ [0, levels], j ∈ [−columns, columns]. Quadrilaterals whose four
//! corners are in range are drawn whole; those with three (the centre on the border, not at a
//! corner of the index rectangle) are cut along the diagonal opposite the missing corner and their
//! centre is dropped — by the argument above the opposite, interior corner keeps ∇area = 0. The
//! boundary is then straight along L_0 and L_levels and a helical polygon at j = ±columns.
//!
//! **Smooth limit**: every vertex lies exactly on the smooth helicoid
//! X(u, v) = c (sinh u cos v, sinh u sin v, v), c = r/θ (height ir = c·iθ, radius s_j), at
//! v = iθ, sinh u = (θ/sin θ) sinh(x₀ + jδ): the conformal grid (u, v) = (x₀ + jδ, iθ) moved along
//! its rulings by c |sinh u| (θ/sin θ − 1) = O(θ²), and the flat triangles are O(h²) from X.

use std::f64::consts::FRAC_PI_2;

use glam::DVec3;

use crate::error::{require_at_least, GeomError, Result};
use crate::mesh::Surface;

/// Parameters of Thm 112's helicoid and of the finite portion i ∈ [0, levels], j ∈ [±columns].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscreteHelicoidParams {
    /// Angle θ ∈ (0, π/2) between consecutive horizontal lines of edges.
    pub theta: f64,
    /// Horizontal spacing δ ≠ 0 of the vertices (in the argument of sinh).
    pub delta: f64,
    /// Homothety factor r ≠ 0: the vertical distance between consecutive horizontal lines.
    pub r: f64,
    /// Offset x₀ of the vertices from the axis (x₀ = 0: the z-axis is in the edge set).
    pub x0: f64,
    /// Horizontal lines i = 0, …, levels of the portion (≥ 2).
    pub levels: usize,
    /// Vertices j = −columns, …, columns on each line (≥ 1).
    pub columns: usize,
}

/// A portion of Thm 112's helicoid with the indices (i, j) of its vertices.
#[derive(Debug, Clone)]
pub struct DiscreteHelicoid {
    /// The triangulated surface (vertex v is p_{grid\[v\]}).
    pub surface: Surface,
    /// The index (i, j) of each vertex.
    pub grid: Vec<[i64; 2]>,
}

impl DiscreteHelicoidParams {
    /// Checks θ ∈ (0, π/2), finite r, δ ≠ 0, finite x₀, levels ≥ 2, columns ≥ 1 and that every
    /// vertex of the portion is finite.
    pub fn validate(&self) -> Result<()> {
        let invalid = |name: &'static str, value: f64, reason: &str| {
            Err(GeomError::InvalidParameter { name, value: value.to_string(), reason: reason.into() })
        };
        if !(self.theta > 0.0 && self.theta < FRAC_PI_2) {
            return invalid("theta", self.theta, "Thm 112 requires θ ∈ (0, π/2)");
        }
        if !(self.delta.is_finite() && self.delta != 0.0) {
            return invalid(
                "delta",
                self.delta,
                "must be finite and ≠ 0 (δ = 0 puts all vertices of a line at one point)",
            );
        }
        if !(self.r.is_finite() && self.r != 0.0) {
            return invalid("r", self.r, "must be finite and ≠ 0 (r = 0 collapses the helicoid to a point)");
        }
        if !self.x0.is_finite() {
            return invalid("x0", self.x0, "must be finite");
        }
        if (-self.delta.abs()).exp() >= self.theta.cos() {
            return invalid(
                "delta",
                self.delta,
                &format!(
                    "the quadrilaterals of the complete helicoid are convex only for |δ| > −ln cos θ = {} (module doc: a dart \
                     reverses Lemma 111's term and the surface is not minimal)",
                    -self.theta.cos().ln()
                ),
            );
        }
        require_at_least("levels", self.levels, 2)?;
        require_at_least("columns", self.columns, 1)?;
        let far = self.radius(self.columns as i64).abs().max(self.radius(-(self.columns as i64)).abs());
        if !far.is_finite() {
            return invalid(
                "delta",
                self.delta,
                "the outermost vertices overflow (sinh(x₀ ± columns·δ) is not finite)",
            );
        }
        Ok(())
    }

    /// s_j = r sinh(x₀ + jδ) / sin θ, the signed distance of p_{i,j} from the axis.
    pub fn radius(&self, j: i64) -> f64 {
        self.r * (self.x0 + j as f64 * self.delta).sinh() / self.theta.sin()
    }

    /// The vertex p_{i,j} = s_j (cos iθ, sin iθ, 0) + (0, 0, ir) of Thm 112.
    pub fn vertex(&self, i: i64, j: i64) -> DVec3 {
        let (sin, cos) = (i as f64 * self.theta).sin_cos();
        let s = self.radius(j);
        DVec3::new(s * cos, s * sin, i as f64 * self.r)
    }

    /// Pitch c = r/θ of the smooth helicoid (s cos t, s sin t, c t) through every vertex.
    pub fn pitch(&self) -> f64 {
        self.r / self.theta
    }

    /// Whether p_{i,j} is the centre p' of a planar quadrilateral star (i + j even) rather than a
    /// corner with Lemma 111's star.
    pub fn is_quad_centre(i: i64, j: i64) -> bool {
        (i + j).rem_euclid(2) == 0
    }

    /// The essential stencil of p_{i,j} (Fig. 4.5) as a 5-vertex surface, centre first: for a
    /// centre p', the planar quadrilateral star(p') with its four triangles; for a corner p,
    /// Lemma 111's star(p) = (p, q_k, q_{k+1}), q = p_{i+1,j−1}, p_{i−1,j−1}, p_{i−1,j+1}, p_{i+1,j+1}
    /// (the four planar quadrilaterals around p cut by their diagonals opposite p, Remark 146).
    pub fn essential_star(&self, i: i64, j: i64) -> Result<Surface> {
        self.validate()?;
        let ring = if Self::is_quad_centre(i, j) {
            quad_corners(i, j)
        } else {
            [[i + 1, j - 1], [i - 1, j - 1], [i - 1, j + 1], [i + 1, j + 1]]
        };
        let mut positions = vec![self.vertex(i, j)];
        positions.extend(ring.iter().map(|&[a, b]| self.vertex(a, b)));
        Surface::new(positions, (0..4).map(|k| [0, 1 + k, 1 + (k + 1) % 4]).collect())
    }
}

/// Lemma 111's outer vertex: t = −b(1 + 2u² sin²θ) + 2u √(1 + b² sin²θ) √(1 + u² sin²θ), for
/// which the star of p = (u, 0, 0) with q₁ = (b cos θ, b sin θ, 1), q₂ = (b cos θ, −b sin θ, −1),
/// q₃ = (t cos θ, −t sin θ, −1), q₄ = (t cos θ, t sin θ, 1) is minimal. By the symmetry b ↔ t of
/// the lemma the same function gives b from (t, u).
pub fn lemma111_outer_radius(b: f64, u: f64, theta: f64) -> f64 {
    let s2 = theta.sin().powi(2);
    -b * (1.0 + 2.0 * u * u * s2) + 2.0 * u * (1.0 + b * b * s2).sqrt() * (1.0 + u * u * s2).sqrt()
}

/// Corners of the quadrilateral centred at p_{i,j}, in cyclic order.
fn quad_corners(i: i64, j: i64) -> [[i64; 2]; 4] {
    [[i, j - 1], [i + 1, j], [i, j + 1], [i - 1, j]]
}

/// The portion i ∈ [0, levels], j ∈ [−columns, columns] of Thm 112's helicoid (see the module doc
/// for the connectivity and the cut quadrilaterals at the border). Vertices are numbered in the
/// order (i, j) ascending, unused ones (centres of cut quadrilaterals, corners of the index
/// rectangle) left out.
pub fn discrete_helicoid(params: &DiscreteHelicoidParams) -> Result<DiscreteHelicoid> {
    params.validate()?;
    helicoid_portion(params)
}

/// The construction of [`discrete_helicoid`] without the parameter checks.
fn helicoid_portion(params: &DiscreteHelicoidParams) -> Result<DiscreteHelicoid> {
    let (levels, columns) = (params.levels as i64, params.columns as i64);
    let width = 2 * columns + 1;
    let inside = |[i, j]: [i64; 2]| (0..=levels).contains(&i) && (-columns..=columns).contains(&j);
    let slot = |[i, j]: [i64; 2]| (i * width + j + columns) as usize;
    let mut triangles: Vec<[usize; 3]> = Vec::new();
    for i in 0..=levels {
        for j in -columns..=columns {
            if !DiscreteHelicoidParams::is_quad_centre(i, j) {
                continue;
            }
            let corners = quad_corners(i, j);
            let kept: Vec<usize> = corners.iter().filter(|&&c| inside(c)).map(|&c| slot(c)).collect();
            match kept.len() {
                4 => triangles.extend((0..4).map(|k| [slot([i, j]), kept[k], kept[(k + 1) % 4]])),
                3 => {
                    // Keep the cyclic order: start after the missing corner.
                    let missing = corners.iter().position(|&c| !inside(c)).unwrap_or(0);
                    let c = |k: usize| slot(corners[(missing + k) % 4]);
                    triangles.push([c(1), c(2), c(3)]);
                }
                _ => {}
            }
        }
    }
    let mut index = vec![usize::MAX; ((levels + 1) * width) as usize];
    for t in &triangles {
        for &v in t {
            index[v] = 0;
        }
    }
    let mut positions = Vec::new();
    let mut grid = Vec::new();
    for (v, id) in index.iter_mut().enumerate() {
        if *id == 0 {
            *id = positions.len();
            let (i, j) = (v as i64 / width, v as i64 % width - columns);
            positions.push(params.vertex(i, j));
            grid.push([i, j]);
        }
    }
    let faces = triangles.iter().map(|t| t.map(|v| index[v])).collect();
    Ok(DiscreteHelicoid { surface: Surface::new(positions, faces)?, grid })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::operators::{max_relative_area_gradient, relative_area_gradient};

    fn params(theta: f64, delta: f64, r: f64, x0: f64, levels: usize, columns: usize) -> DiscreteHelicoidParams {
        DiscreteHelicoidParams { theta, delta, r, x0, levels, columns }
    }

    /// A range of (θ, δ, r, x₀) incl. x₀ = 0, negative δ and r, coarse and fine.
    fn cases() -> Vec<DiscreteHelicoidParams> {
        vec![
            params(std::f64::consts::PI / 8.0, 0.3, 1.0, 0.0, 8, 6),
            params(0.2, 0.25, 0.5, 0.17, 9, 7),
            params(1.3, 1.5, 2.0, -0.4, 4, 3),
            params(0.05, 0.04, 0.1, 0.3, 12, 20),
            params(0.7, -0.35, -1.5, 0.6, 5, 4),
        ]
    }

    /// Thm 112: |∇_p area| ≤ 1e-12 × Σ_{T∋p} ½|opposite edge| at every interior vertex — an identity
    /// (planar quadrilaterals, Lemma 111), so rounding only (measured ≤ ~1e-15).
    #[test]
    fn discrete_helicoids_are_minimal() {
        for p in cases() {
            let h = discrete_helicoid(&p).unwrap();
            let s = &h.surface;
            let rel = max_relative_area_gradient(&s.mesh, &s.positions);
            assert!(rel < 1e-12, "{p:?}: {rel}");
            // A disk: one boundary loop, χ = V − E + F = 1.
            assert_eq!(s.mesh.boundary_component_count(), 1);
            assert_eq!(s.mesh.euler_characteristic(), 1, "{p:?}");
            let interior = (0..s.mesh.vertex_count()).filter(|&v| !s.mesh.is_boundary_vertex(v)).count();
            assert!(interior >= (p.levels - 1) * (2 * p.columns - 1) - 2, "{p:?}: {interior} interior vertices");
        }
    }

    /// Every star(p') of a centre is planar: the distance of the quadrilateral's fourth corner and of
    /// p' from the plane of three corners, relative to the quadrilateral's size, is rounding
    /// (≤ 1e-13; the half-turn argument of the module doc is exact).
    #[test]
    fn quad_stars_are_planar() {
        for p in cases() {
            for i in 1..p.levels as i64 {
                for j in 1 - p.columns as i64..p.columns as i64 {
                    let star = p.essential_star(i, j).unwrap();
                    let x = &star.positions;
                    let n = (x[2] - x[1]).cross(x[3] - x[1]).normalize();
                    let size = (x[3] - x[1]).length().max((x[4] - x[2]).length());
                    let off = [x[0], x[4]].iter().map(|q| (*q - x[1]).dot(n).abs()).fold(0.0, f64::max) / size;
                    if DiscreteHelicoidParams::is_quad_centre(i, j) {
                        assert!(off < 1e-13, "{p:?} ({i}, {j}): {off}");
                    } else {
                        // Lemma 111's stars are not planar (a sanity check of the test itself).
                        assert!(off > 1e-3, "{p:?} ({i}, {j}): {off}");
                    }
                }
            }
        }
    }

    /// Lemma 111 on its own coordinates: for b < u the closed-form t makes ∇_p area of the
    /// four-triangle star vanish (rounding, ≤ 1e-13 relative), and the b-form inverts it; and
    /// Thm 112's s_j satisfy the recursion t(s_{j−1}, s_j) = s_{j+1} (1e-14 relative to the size
    /// of the two cancelling terms of the formula; 2e-12 relative to t where they are 100× t).
    #[test]
    fn lemma_111_stencil_is_minimal() {
        for &(b, u, theta) in &[(0.2, 0.9, 0.4), (-1.5, 0.3, 1.2), (0.0, 2.0, 0.05), (-3.0, -1.0, 0.8)] {
            let t = lemma111_outer_radius(b, u, theta);
            assert!(t > u, "({b}, {u}, {theta}): t = {t}");
            let (c, s) = (theta.cos(), theta.sin());
            let positions = vec![
                DVec3::new(u, 0.0, 0.0),
                DVec3::new(b * c, b * s, 1.0),
                DVec3::new(b * c, -b * s, -1.0),
                DVec3::new(t * c, -t * s, -1.0),
                DVec3::new(t * c, t * s, 1.0),
            ];
            let star = Surface::new(positions, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]).unwrap();
            let rel = relative_area_gradient(&star.mesh, &star.positions)[0];
            assert!(rel < 1e-13, "({b}, {u}, {theta}): {rel}");
            assert!((lemma111_outer_radius(t, u, theta) - b).abs() < 1e-12 * t.abs().max(1.0));
        }
        for p in cases() {
            for j in -(p.columns as i64) + 1..p.columns as i64 {
                let (b, u, t) = (p.radius(j - 1) / p.r, p.radius(j) / p.r, p.radius(j + 1) / p.r);
                let got = lemma111_outer_radius(b, u, p.theta);
                // The two terms of the formula cancel: rounding is relative to their size.
                let terms = b.abs() * (1.0 + 2.0 * (u * p.theta.sin()).powi(2)) + t.abs();
                assert!((got - t).abs() < 1e-14 * terms, "{p:?} j = {j}: {got} vs {t}");
            }
        }
    }

    /// Remark 146 / Fig. 4.5: moving every centre p' to a point inside its planar quadrilateral
    /// (a convex combination of p' and two corners) keeps the whole surface minimal (1e-12, as
    /// above); lifting one p' off its plane by 1 % of the edge length does not (a check that the
    /// test can fail: the residual is then of the order of the lift, ≥ 1e-3).
    #[test]
    fn centres_move_freely_inside_their_quadrilaterals() {
        for p in cases() {
            let h = discrete_helicoid(&p).unwrap();
            let mut x = h.surface.positions.clone();
            let at = |i: i64, j: i64| p.vertex(i, j);
            for (v, &[i, j]) in h.grid.iter().enumerate() {
                if DiscreteHelicoidParams::is_quad_centre(i, j) && !h.surface.mesh.is_boundary_vertex(v) {
                    x[v] = 0.6 * x[v] + 0.25 * at(i + 1, j) + 0.15 * at(i, j + 1);
                }
            }
            let rel = max_relative_area_gradient(&h.surface.mesh, &x);
            assert!(rel < 1e-12, "{p:?}: moved centres give {rel}");
            let v = (0..x.len())
                .find(|&v| {
                    let [i, j] = h.grid[v];
                    DiscreteHelicoidParams::is_quad_centre(i, j) && !h.surface.mesh.is_boundary_vertex(v)
                })
                .unwrap();
            let [i, j] = h.grid[v];
            let (a, b) = (at(i + 1, j) - at(i - 1, j), at(i, j + 1) - at(i, j - 1));
            x[v] += 0.01 * a.length().min(b.length()) * a.cross(b).normalize();
            let lifted = relative_area_gradient(&h.surface.mesh, &x)[v];
            assert!(lifted > 1e-3, "{p:?}: lifted centre gives {lifted}");
        }
    }

    /// The smooth limit: every vertex lies on the helicoid x sin(z/c) = y cos(z/c), c = r/θ (rounding,
    /// 1e-13 relative to the radius), and on refining h = θ = δ (conformal squares) with c = 1 over
    /// the fixed region u ∈ [−1, 1], v ∈ [0, 1] the triangle centroids approach it at order 2
    /// (distance ≈ |F|/|∇F| with F = x sin(z/c) − y cos(z/c); observed orders within 0.15 of 2) and
    /// the vertices the conformal grid c(sinh u cos v, sinh u sin v, v) at exactly
    /// c |sinh u| (θ/sin θ − 1) (1e-12), also order 2.
    #[test]
    fn vertices_lie_on_the_smooth_helicoid_and_triangles_converge() {
        let distance = |x: DVec3, c: f64| {
            let (s, co) = (x.z / c).sin_cos();
            let f = x.x * s - x.y * co;
            let grad = DVec3::new(s, -co, (x.x * co + x.y * s) / c);
            f.abs() / grad.length()
        };
        for p in cases() {
            let h = discrete_helicoid(&p).unwrap();
            for x in &h.surface.positions {
                let d = distance(*x, p.pitch());
                assert!(d < 1e-13 * (1.0 + x.truncate().length()), "{p:?}: {d}");
            }
        }
        let mut errors = Vec::new();
        for n in [8usize, 16, 32] {
            let h = 1.0 / n as f64;
            let p = params(h, h, h, 0.0, n, n);
            let s = discrete_helicoid(&p).unwrap().surface;
            let centroid = s
                .mesh
                .faces()
                .iter()
                .map(|f| distance((s.positions[f[0]] + s.positions[f[1]] + s.positions[f[2]]) / 3.0, p.pitch()))
                .fold(0.0, f64::max);
            let mut sample: f64 = 0.0;
            for (j, i) in [(n as i64, n as i64), (-(n as i64), 3)] {
                let (u, v) = (j as f64 * h, i as f64 * h);
                let smooth = DVec3::new(u.sinh() * v.cos(), u.sinh() * v.sin(), v);
                let d = (p.vertex(i, j) - smooth).length();
                let expected = u.sinh().abs() * (h / h.sin() - 1.0);
                assert!((d - expected).abs() < 1e-12, "n = {n}: {d} vs {expected}");
                sample = sample.max(d);
            }
            errors.push((centroid, sample));
        }
        for w in errors.windows(2) {
            let centroid_order = (w[0].0 / w[1].0).log2();
            let sample_order = (w[0].1 / w[1].1).log2();
            assert!((centroid_order - 2.0).abs() < 0.15, "centroid order {centroid_order}: {errors:?}");
            assert!((sample_order - 2.0).abs() < 0.15, "vertex order {sample_order}: {errors:?}");
        }
    }

    /// With x₀ = 0 the z-axis carries edges: p_{i,0} = (0, 0, ir) and the centres (i, 0), i even,
    /// join their axis neighbours (Thm 112's remark).
    #[test]
    fn zero_offset_puts_the_axis_in_the_edge_set() {
        let p = params(0.4, 0.3, 1.0, 0.0, 6, 3);
        let h = discrete_helicoid(&p).unwrap();
        let on_axis: Vec<usize> = (0..h.grid.len()).filter(|&v| h.grid[v][1] == 0).collect();
        for &v in &on_axis {
            assert_eq!(h.surface.positions[v].truncate(), glam::DVec2::ZERO);
        }
        let edges = (0..h.surface.mesh.edge_count())
            .map(|e| h.surface.mesh.edge_vertices(e))
            .filter(|[a, b]| on_axis.contains(a) && on_axis.contains(b))
            .count();
        // Unit segments of the axis between heights 1 and levels − 1 (the ends sit in cut quads).
        assert_eq!(edges, p.levels - 2);
    }

    /// The convexity condition of the module doc: at θ = 1.3 the bound is −ln cos θ = 1.319; δ = 0.9
    /// builds darts and the surface is far from minimal (relative residual ≈ 0.96), δ = 1.5 is
    /// minimal (tested above); `validate` rejects the first, naming δ.
    #[test]
    fn darts_are_not_minimal_and_are_rejected() {
        let dart = params(1.3, 0.9, 2.0, -0.4, 4, 3);
        let h = helicoid_portion(&dart).unwrap();
        let rel = max_relative_area_gradient(&h.surface.mesh, &h.surface.positions);
        assert!(rel > 0.5, "darts: {rel}");
        let err = discrete_helicoid(&dart).unwrap_err();
        assert!(matches!(err, GeomError::InvalidParameter { name: "delta", .. }) && err.to_string().contains("convex"));
        assert!((-(1.3f64).cos().ln() - 1.319).abs() < 1e-3);
    }

    /// Invalid parameters are typed errors naming the parameter.
    #[test]
    fn invalid_parameters_are_rejected() {
        let ok = params(0.4, 0.3, 1.0, 0.0, 4, 3);
        let name = |p: DiscreteHelicoidParams| match discrete_helicoid(&p) {
            Err(GeomError::InvalidParameter { name, .. }) => name,
            other => panic!("{p:?}: {other:?}"),
        };
        assert_eq!(name(DiscreteHelicoidParams { theta: 0.0, ..ok }), "theta");
        assert_eq!(name(DiscreteHelicoidParams { theta: FRAC_PI_2, ..ok }), "theta");
        assert_eq!(name(DiscreteHelicoidParams { theta: f64::NAN, ..ok }), "theta");
        assert_eq!(name(DiscreteHelicoidParams { delta: 0.0, ..ok }), "delta");
        assert_eq!(name(DiscreteHelicoidParams { delta: 400.0, ..ok }), "delta");
        assert_eq!(name(DiscreteHelicoidParams { r: 0.0, ..ok }), "r");
        assert_eq!(name(DiscreteHelicoidParams { x0: f64::INFINITY, ..ok }), "x0");
        assert_eq!(name(DiscreteHelicoidParams { levels: 1, ..ok }), "levels");
        assert_eq!(name(DiscreteHelicoidParams { columns: 0, ..ok }), "columns");
        assert!(ok.essential_star(1, 0).is_ok());
        assert!(DiscreteHelicoidParams { r: 0.0, ..ok }.essential_star(1, 0).is_err());
    }
}
