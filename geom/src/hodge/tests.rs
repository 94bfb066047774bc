//! Ch. 7 identities checked to rounding: exact recovery of ∇f + J∇g on closed surfaces,
//! harmonic dimension 2g, div/rot of the harmonic part, Lemma 162/166/170, Thm 169, and
//! Poincaré–Hopf for the critical points of potentials.

use glam::DVec3;

use super::*;
use crate::geometry::IntrinsicGeometry;
use crate::mesh::Surface;
use crate::operators::cotan_stiffness_triplets;
use crate::surfaces::{self, DiagonalPattern};

fn lcg(seed: &mut u64) -> f64 {
    *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
}

fn random_function(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    (0..n).map(|_| lcg(&mut s)).collect()
}

fn random_field(s: &Surface, seed: u64) -> FaceField {
    let mut r = seed;
    let raw: Vec<DVec3> = (0..s.mesh.face_count()).map(|_| DVec3::new(lcg(&mut r), lcg(&mut r), lcg(&mut r))).collect();
    tangential_part(&s.mesh, &s.positions, &raw)
}

fn closed_surfaces() -> Vec<(&'static str, Surface, usize)> {
    vec![
        ("icosphere", surfaces::icosphere(1.0, 2).unwrap(), 0),
        ("torus", surfaces::torus(3.0, 1.0, 24, 12).unwrap(), 1),
        ("pretzel", surfaces::pretzel(1.0, 2, 4).unwrap(), 2),
    ]
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn mean_removed(s: &Surface, f: &[f64]) -> Vec<f64> {
    let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions).unwrap();
    let (mut int, mut area) = (0.0, 0.0);
    for t in 0..s.mesh.face_count() {
        for v in s.mesh.face(t) {
            int += g.face_areas[t] / 3.0 * f[v];
            area += g.face_areas[t] / 3.0;
        }
    }
    f.iter().map(|x| x - int / area).collect()
}

/// On a closed surface ∇f ⊥ J∇g in L², so ξ = ∇f + J∇g decomposes into exactly u = f, w = g
/// (up to their means) and a zero harmonic part — in both potential spaces (S_h ⊂ S*_h: the
/// Crouzeix–Raviart representative of g has the edge averages of g as midpoint values).
#[test]
fn exact_plus_coexact_fields_are_recovered_exactly() {
    for (name, s, _) in closed_surfaces() {
        let (m, pos) = (&s.mesh, &s.positions);
        let n = m.vertex_count();
        let (f, g) = (random_function(n, 1), random_function(n, 2));
        let gf = gradient(m, pos, &f);
        let jg = cogradient(m, pos, &g);
        let xi: Vec<DVec3> = gf.iter().zip(&jg).map(|(a, b)| *a + *b).collect();
        let (f0, g0) = (mean_removed(&s, &f), mean_removed(&s, &g));
        let g_mid: Vec<f64> =
            (0..m.edge_count()).map(|e| m.edge_vertices(e).iter().map(|&v| 0.5 * g0[v]).sum()).collect();
        for (space, w_ref) in [(CoexactSpace::NonConforming, &g_mid), (CoexactSpace::Conforming, &g0)] {
            let d = hodge_decomposition(m, pos, &xi, space).unwrap();
            let du: Vec<f64> = d.u.iter().zip(&f0).map(|(a, b)| a - b).collect();
            let dw: Vec<f64> = d.w.iter().zip(w_ref).map(|(a, b)| a - b).collect();
            // Sparse LU on O(10³) unknowns with condition ~h⁻²: 1e-9 relative to O(1) data.
            assert!(max_abs(&du) < 1e-9 && max_abs(&dw) < 1e-9, "{name} {space:?}: {} {}", max_abs(&du), max_abs(&dw));
            let h: f64 = face_inner_product(m, pos, &d.harmonic, &d.harmonic).sqrt();
            assert!(h < 1e-9, "{name} {space:?}: |harmonic| = {h}");
        }
    }
}

/// Thm 176 as stated (w ∈ S_h): the remainder of any field is divergence- and rotation-free at
/// every vertex, but its space is much larger than 2g (see the module documentation).
#[test]
fn conforming_remainder_is_div_and_rot_free_at_vertices() {
    let (_, s, _) = closed_surfaces().remove(1);
    let d = hodge_decomposition(&s.mesh, &s.positions, &random_field(&s, 5), CoexactSpace::Conforming).unwrap();
    let div = divergence(&s.mesh, &s.positions, &d.harmonic);
    let rot = rotation(&s.mesh, &s.positions, &d.harmonic);
    assert!(max_abs(&div) < 1e-10 && max_abs(&rot) < 1e-10, "div {} rot {}", max_abs(&div), max_abs(&rot));
    let h = face_inner_product(&s.mesh, &s.positions, &d.harmonic, &d.harmonic);
    assert!(h > 1e-3, "a random field has a large conforming remainder: {h}");
}

/// The harmonic fields of a closed surface of genus g form a space of dimension 2g (Fig. 7.1).
#[test]
fn harmonic_space_has_dimension_two_g() {
    for (name, s, genus) in closed_surfaces() {
        let k = 2 * genus + 3;
        let hs: Vec<FaceField> = (0..k)
            .map(|i| {
                hodge_decomposition(
                    &s.mesh,
                    &s.positions,
                    &random_field(&s, 10 + i as u64),
                    CoexactSpace::NonConforming,
                )
                .unwrap()
                .harmonic
            })
            .collect();
        let gram = nalgebra::DMatrix::from_fn(k, k, |i, j| face_inner_product(&s.mesh, &s.positions, &hs[i], &hs[j]));
        let ev = gram.symmetric_eigenvalues();
        let top = ev.iter().cloned().fold(0.0, f64::max).max(1.0);
        let rank = ev.iter().filter(|&&e| e > 1e-9 * top).count();
        assert_eq!(rank, 2 * genus, "{name}: eigenvalues {ev:?}");
        // The harmonic part is divergence- and rotation-free at every vertex.
        let v = &hs[0];
        let div = divergence(&s.mesh, &s.positions, v);
        let rot = rotation(&s.mesh, &s.positions, v);
        assert!(max_abs(&div) < 1e-10 && max_abs(&rot) < 1e-10, "{name}: div {} rot {}", max_abs(&div), max_abs(&rot));
    }
}

/// Lemma 166: div_h ∇u = Δ_h u = −(L u) with the cotan stiffness L; Lemma 162 and 170 relate the
/// vertex and edge operators; Thm 169: Σ_p div_h v(p) is the flux through the boundary.
#[test]
fn discrete_differential_identities() {
    let s = surfaces::rectangle_grid(2.0, 1.0, 6, 4, DiagonalPattern::Alternating).unwrap();
    let mut s2 = s.clone();
    for (i, p) in s2.positions.iter_mut().enumerate() {
        p.z = 0.3 * (p.x * p.y + 0.1 * i as f64).sin();
    }
    for s in [s, s2] {
        let (m, pos) = (&s.mesh, &s.positions);
        let u = random_function(m.vertex_count(), 7);
        let g = IntrinsicGeometry::from_positions(m, pos).unwrap();
        let mut lu = vec![0.0; m.vertex_count()];
        for (i, j, w) in cotan_stiffness_triplets(m, &g) {
            lu[i] += w * u[j];
        }
        let div = divergence(m, pos, &gradient(m, pos, &u));
        for p in (0..m.vertex_count()).filter(|&p| !m.is_boundary_vertex(p)) {
            assert!((div[p] + lu[p]).abs() < 1e-12, "Lemma 166 at {p}: {} vs {}", div[p], -lu[p]);
        }
        let v = random_field(&s, 3);
        let (div, rot) = (divergence(m, pos, &v), rotation(m, pos, &v));
        let (div_e, rot_e) = (divergence_at_edges(m, pos, &v), rotation_at_edges(m, pos, &v));
        for p in 0..m.vertex_count() {
            let around = |x: &[f64]| {
                m.outgoing(p).map(|h| x[m.he_edge(h)]).sum::<f64>()
                    + if m.is_boundary_vertex(p) { x[m.he_edge(m.prev(m.outgoing(p).last().unwrap()))] } else { 0.0 }
            };
            // Lemmas 162 and 170 are identities at interior vertices; at a boundary vertex
            // Def. 161/165 add the flux through the two boundary edges, which no edge star sees.
            if !m.is_boundary_vertex(p) {
                assert!((2.0 * div[p] - around(&div_e)).abs() < 1e-12, "Lemma 170 at {p}");
                assert!((2.0 * rot[p] - around(&rot_e)).abs() < 1e-12, "Lemma 162 at {p}");
            }
        }
        let flux: f64 = m
            .boundary_loops()
            .iter()
            .flat_map(|lp| (0..lp.len()).map(move |i| (lp[i], lp[(i + 1) % lp.len()])))
            .map(|(a, b)| {
                let h = (0..m.halfedge_count()).find(|&h| m.tail(h) == a && m.head(h) == b).unwrap();
                let n = crate::geometry::face_area_vector(m, pos, m.he_face(h)).normalize();
                -v[m.he_face(h)].dot(n.cross(pos[b] - pos[a]))
            })
            .sum();
        let total: f64 = div.iter().sum();
        assert!((total - flux).abs() < 1e-12, "Thm 169: {total} vs {flux}");
    }
}

/// Poincaré–Hopf: the indices of the critical points of any (generic) PL function on a closed
/// surface sum to χ = 2 − 2g.
#[test]
fn critical_point_indices_sum_to_euler_characteristic() {
    for (name, s, genus) in closed_surfaces() {
        for seed in 0..3 {
            let f = random_function(s.mesh.vertex_count(), 100 + seed);
            let total: i32 = critical_points(&s.mesh, &f).iter().map(|c| c.index).sum();
            assert_eq!(total, 2 - 2 * genus as i32, "{name}");
        }
    }
    // The height function of the icosphere has exactly two critical points: the poles.
    let s = surfaces::icosphere(1.0, 2).unwrap();
    let z: Vec<f64> = s.positions.iter().map(|p| p.z + 1e-3 * p.x).collect();
    let c = critical_points(&s.mesh, &z);
    assert_eq!(c.len(), 2);
}

/// §3.4 on the unit disk: u harmonic in S_h with boundary values Re z², its conjugate in S*_h has
/// zero closedness residual (Prop. 69), the same Dirichlet energy (Cor. 72), approximates Im z²
/// at the edge midpoints, and conjugating back gives −u (Thm 71.3).
#[test]
fn conjugate_harmonic_pairs_on_the_disk() {
    let s = surfaces::disk(1.0, 48, 16).unwrap();
    let (m, pos) = (&s.mesh, &s.positions);
    let u = harmonic_extension(m, pos, |p| p.x * p.x - p.y * p.y).unwrap();
    let star = conjugate_harmonic(m, pos, &u, FunctionSpace::Conforming).unwrap();
    let eu = dirichlet_energy(m, pos, &u, FunctionSpace::Conforming).unwrap();
    assert!(star.residual < 1e-20 * eu.max(1.0) + 1e-22, "closedness residual {}", star.residual);
    assert!((star.energy - eu).abs() < 1e-12 * eu, "Cor. 72: {} vs {eu}", star.energy);
    let exact: Vec<f64> = (0..m.edge_count())
        .map(|e| {
            let [a, b] = m.edge_vertices(e);
            let c = 0.5 * (pos[a] + pos[b]);
            2.0 * c.x * c.y
        })
        .collect();
    let err = star.values.iter().zip(&exact).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(err < 2e-2, "Im z² at midpoints: {err}");
    let back = conjugate_harmonic(m, pos, &star.values, FunctionSpace::NonConforming).unwrap();
    let u0 = mean_removed(&s, &u);
    let diff = back.values.iter().zip(&u0).map(|(a, b)| (a + b).abs()).fold(0.0, f64::max);
    assert!(back.residual < 1e-20 + 1e-12 * eu && diff < 1e-9, "u** = −u: {diff}");
    // A non-harmonic u has a closedness defect.
    let v: Vec<f64> = pos.iter().map(|p| p.x * p.x).collect();
    assert!(conjugate_harmonic(m, pos, &v, FunctionSpace::Conforming).unwrap().residual > 1e-3);
}

/// §7.5.1 with zero boundary values: ξ = ∇f + J∇g + ∇h with f, g zero on the boundary and h
/// discrete harmonic is recovered exactly (u = f, w = g, v = ∇h — ∇h is L²-orthogonal to ∇φ_p
/// and J∇φ_p of every interior hat function), and for a random field the three parts are
/// mutually L²-orthogonal with div_h v = rot_h v = 0 at interior vertices, to rounding.
#[test]
fn zero_boundary_decomposition_recovers_its_parts_and_is_orthogonal() {
    let s = surfaces::rectangle_grid(2.0, 1.5, 12, 9, DiagonalPattern::Alternating).unwrap();
    let (m, pos) = (&s.mesh, &s.positions);
    let n = m.vertex_count();
    let interior = |f: Vec<f64>| -> Vec<f64> {
        f.iter().enumerate().map(|(v, &x)| if m.is_boundary_vertex(v) { 0.0 } else { x }).collect()
    };
    let (f, g) = (interior(random_function(n, 3)), interior(random_function(n, 4)));
    let h = harmonic_extension(m, pos, |q| (3.0 * q.x).sin() + q.y * q.y).unwrap();
    let (gf, jg, gh) = (gradient(m, pos, &f), cogradient(m, pos, &g), gradient(m, pos, &h));
    let xi: Vec<DVec3> = (0..m.face_count()).map(|t| gf[t] + jg[t] + gh[t]).collect();
    let d = hodge_decomposition_zero_boundary(m, pos, &xi).unwrap();
    let diff = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    // Sparse LU on ~10² unknowns with O(1) data: rounding ~1e-13; bound 1e-10.
    assert!(diff(&d.u, &f) < 1e-10 && diff(&d.w, &g) < 1e-10, "{} {}", diff(&d.u, &f), diff(&d.w, &g));
    let dv = (0..m.face_count()).map(|t| (d.harmonic[t] - gh[t]).length()).fold(0.0, f64::max);
    assert!(dv < 1e-10, "harmonic part off by {dv}");
    let xi = random_field(&s, 9);
    let d = hodge_decomposition_zero_boundary(m, pos, &xi).unwrap();
    let ip = |a: &[DVec3], b: &[DVec3]| face_inner_product(m, pos, a, b);
    let total = ip(&xi, &xi);
    for (a, b) in [(&d.exact, &d.coexact), (&d.exact, &d.harmonic), (&d.coexact, &d.harmonic)] {
        assert!(ip(a, b).abs() / total < 1e-12, "{}", ip(a, b) / total);
    }
    let interior_max =
        |v: Vec<f64>| (0..n).filter(|&p| !m.is_boundary_vertex(p)).map(|p| v[p].abs()).fold(0.0, f64::max);
    assert!(interior_max(divergence(m, pos, &d.harmonic)) < 1e-12);
    assert!(interior_max(rotation(m, pos, &d.harmonic)) < 1e-12);
    assert!((0..n).filter(|&p| m.is_boundary_vertex(p)).all(|p| d.u[p] == 0.0 && d.w[p] == 0.0));
}
