//! Admissible variations of image vertices (Def. 55 in ℝ³, Def. 124 in S³): each vertex moves in
//! a linear (S³) or affine (ℝ³) subspace, and the solver works in an orthonormal basis of the
//! tangent space of that constraint set.

use glam::{DVec3, DVec4};

/// Constraint of one image vertex in S³: it stays on S³ ∩ W for a linear subspace W of ℝ⁴.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum S3Constraint {
    /// Interior vertex: anywhere on S³ (W = ℝ⁴).
    Free,
    /// Corner or Dirichlet vertex.
    Fixed,
    /// Slides on the great circle S³ ∩ span(a, b), a ⊥ b unit (Def. 124 (1)).
    GreatCircle([DVec4; 2]),
    /// Slides on the great sphere S³ ∩ n^⊥, n unit (Def. 124 (2)).
    GreatSphere(DVec4),
}

impl S3Constraint {
    /// Projection of x onto W.
    pub fn project_to_subspace(&self, x: DVec4) -> DVec4 {
        match *self {
            S3Constraint::Free | S3Constraint::Fixed => x,
            S3Constraint::GreatCircle([a, b]) => x.dot(a) * a + x.dot(b) * b,
            S3Constraint::GreatSphere(n) => x - x.dot(n) * n,
        }
    }

    /// Orthonormal basis of T_x S³ ∩ W (x ∈ S³ ∩ W); the count is the number of degrees of freedom.
    pub fn tangent_basis(&self, x: DVec4) -> ([DVec4; 3], usize) {
        let spanning: Vec<DVec4> = match *self {
            S3Constraint::Fixed => return ([DVec4::ZERO; 3], 0),
            S3Constraint::Free => vec![DVec4::X, DVec4::Y, DVec4::Z, DVec4::W],
            S3Constraint::GreatCircle([a, b]) => vec![a, b],
            S3Constraint::GreatSphere(n) => {
                [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W].iter().map(|&e| e - e.dot(n) * n).collect()
            }
        };
        let dim = match *self {
            S3Constraint::Free => 3,
            S3Constraint::GreatSphere(_) => 2,
            _ => 1,
        };
        let mut basis = [DVec4::ZERO; 3];
        let mut found = 0;
        let mut candidates: Vec<DVec4> = spanning.iter().map(|&e| e - e.dot(x) * x).collect();
        while found < dim {
            // Gram–Schmidt with pivoting: take the longest remaining candidate.
            let (i, best) = candidates
                .iter()
                .enumerate()
                .map(|(i, c)| (i, c.length()))
                .fold((0, -1.0), |acc, (i, l)| if l > acc.1 { (i, l) } else { acc });
            let u = candidates[i] / best;
            basis[found] = u;
            found += 1;
            candidates.remove(i);
            for c in candidates.iter_mut() {
                *c -= c.dot(u) * u;
            }
        }
        (basis, dim)
    }
}

/// Constraint of one image vertex in ℝ³: it stays on x₀ + W for a linear subspace W.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EuclideanConstraint {
    /// Anywhere in ℝ³.
    Free,
    /// Dirichlet vertex.
    Fixed,
    /// Slides along the straight line through its initial position with unit direction d.
    Line(DVec3),
    /// Slides in the plane through its initial position with unit normal n.
    Plane(DVec3),
}

impl EuclideanConstraint {
    /// Orthonormal basis of W and its dimension.
    pub fn basis(&self) -> ([DVec3; 3], usize) {
        match *self {
            EuclideanConstraint::Free => ([DVec3::X, DVec3::Y, DVec3::Z], 3),
            EuclideanConstraint::Fixed => ([DVec3::ZERO; 3], 0),
            EuclideanConstraint::Line(d) => ([d, DVec3::ZERO, DVec3::ZERO], 1),
            EuclideanConstraint::Plane(n) => {
                let (a, b) = n.any_orthonormal_pair();
                ([a, b, DVec3::ZERO], 2)
            }
        }
    }
}
