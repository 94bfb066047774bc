//! [`JacobiPencil::solve`] against exact references: the 1D P1 pencil with known discrete
//! eigenvalues (shifted so that it has an index), and the dense eigenvalues of the thesis' 14 × 11
//! catenoid (§6.5) for the certified counts.

use super::*;
use crate::error::GeomError;
use crate::linalg::SymmetricPencil;
use crate::surfaces::{discrete_catenoid, DiscreteCatenoidParams};

/// Stiffness − c·mass of P1 elements on [0, π] with `n` interior nodes (h = π/(n+1)) as a
/// normal-only pencil, and its exact eigenvalues (6/h²)(1 − cos jh)/(2 + cos jh) − c, ascending.
fn shifted_p1(n: usize, c: f64) -> (JacobiPencil, Vec<f64>) {
    let h = std::f64::consts::PI / (n + 1) as f64;
    let (mut q, mut s) = (Vec::new(), Vec::new());
    for i in 0..n {
        q.push((i, i, 2.0 / h - c * 4.0 * h / 6.0));
        s.push((i, i, 4.0 * h / 6.0));
        if i + 1 < n {
            let (qo, so) = (-1.0 / h - c * h / 6.0, h / 6.0);
            q.extend([(i, i + 1, qo), (i + 1, i, qo)]);
            s.extend([(i, i + 1, so), (i + 1, i, so)]);
        }
    }
    let exact = (1..=n).map(|j| 6.0 / (h * h) * (1.0 - (j as f64 * h).cos()) / (2.0 + (j as f64 * h).cos()) - c);
    let pencil = SymmetricPencil::from_triplets(n, &q, &s).unwrap();
    let jacobi = JacobiPencil { pencil, operator: OperatorChoice::Normal, interior_vertices: n, normals: Vec::new() };
    (jacobi, exact.collect())
}

/// Relative agreement 1e-9 with the exact value (the Krylov tolerance 1e-11 on ν = 1/(λ − lo)
/// and the rounding of Q − cS, whose entries cancel to |λ| ≪ 2/h, leave ≈ 1e-11 relative).
fn assert_close(got: &[f64], exact: &[f64]) {
    assert_eq!(got.len(), exact.len(), "{got:?} vs {exact:?}");
    for (a, b) in got.iter().zip(exact) {
        assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0), "{a} vs exact {b}");
    }
}

/// c = 30: λ_j ≈ j² − 30, so exactly 5 negative eigenvalues (j ≤ 5; j = 6 gives ≈ +6). Index
/// alone, the lowest 3 above −40 with the index (the window [−40, −ε) holds all 5: index reuse),
/// the lowest 7 (the window below −ε holds only 5: the fallback), a window, a lower end found
/// below the spectrum, and the uncertified search all give the exact eigenvalues.
#[test]
fn request_matches_exact_p1_eigenvalues() {
    let (pencil, exact) = shifted_p1(300, 30.0);
    let index = pencil.solve(&SpectrumRequest::index(1e-3)).unwrap();
    assert_eq!(index.index.unwrap().below, 5);
    assert!(index.index.unwrap().certified && index.values.is_empty() && index.window.is_none());

    let reuse = pencil.solve(&SpectrumRequest::lowest(LowerEnd::At(-40.0), 3).with_index(1e-3)).unwrap();
    assert_close(&reuse.values, &exact[..5]);
    let w = reuse.window.unwrap();
    assert!(w.certified && w.lower.below == 0 && w.upper.below == 5 && w.upper.shift == -1e-3);

    let fallback = pencil.solve(&SpectrumRequest::lowest(LowerEnd::At(-40.0), 7).with_index(1e-3)).unwrap();
    assert_close(&fallback.values, &exact[..7]);
    assert_eq!(fallback.index.unwrap().below, 5);
    assert!(fallback.window.unwrap().certified && fallback.window.unwrap().upper.shift > exact[6]);

    let window = pencil.solve(&SpectrumRequest::window(0.0, 100.0)).unwrap();
    let inside: Vec<f64> = exact.iter().copied().filter(|&v| (0.0..100.0).contains(&v)).collect();
    assert_close(&window.values, &inside);
    assert_eq!(window.offset(), 5);

    let below = pencil.solve(&SpectrumRequest::lowest(LowerEnd::BelowSpectrum, 4)).unwrap();
    assert_close(&below.values, &exact[..4]);
    assert_eq!(below.window.unwrap().lower.shift, -64.0, "−1, −4, −16 have eigenvalues below, −64 none");

    let rough = pencil.solve(&SpectrumRequest::lowest(LowerEnd::At(-40.0), 4).uncertified()).unwrap();
    assert_close(&rough.values, &exact[..4]);
    assert!(rough.window.is_none());
}

/// Requests that cannot be answered are typed errors, never a panic.
#[test]
fn bad_requests_are_typed_errors() {
    let (pencil, _) = shifted_p1(50, 30.0);
    let name = |r: SpectrumRequest| match pencil.solve(&r) {
        Err(GeomError::InvalidParameter { name, .. }) => name,
        other => panic!("{other:?}"),
    };
    assert_eq!(name(SpectrumRequest::lowest(LowerEnd::At(0.0), 0)), "count");
    assert_eq!(name(SpectrumRequest::lowest(LowerEnd::At(f64::NAN), 2)), "lo");
    assert_eq!(name(SpectrumRequest::window(1.0, 1.0)), "window");
    assert_eq!(name(SpectrumRequest::window(0.0, 1.0).uncertified()), "certify");
    assert_eq!(name(SpectrumRequest::index(-1.0)), "epsilon");
    assert_eq!(name(SpectrumRequest { index_epsilon: None, ..SpectrumRequest::index(1.0) }), "eigenpairs");
}

/// On the thesis' 14 × 11 catenoid (§6.5; 378 unknowns of the full operator, 126 of the normal
/// one) the certified index and window counts of a request equal the counts of the dense
/// eigenvalues (Def. 159's spectrum), and the window's values are the dense ones (1e-9 relative).
#[test]
fn certified_counts_match_dense_eigenvalues() {
    let surface = discrete_catenoid(&DiscreteCatenoidParams::symmetric(14, 11, 1.91, 1.0).unwrap()).unwrap();
    for operator in [OperatorChoice::Full, OperatorChoice::Normal] {
        let pencil = JacobiPencil::new(&surface, 0.0, operator).unwrap();
        let dense = match operator {
            OperatorChoice::Full => JacobiOperator::new(&surface, 0.0).unwrap().dense_spectrum().unwrap(),
            OperatorChoice::Normal => NormalJacobiOperator::new(&surface, 0.0).unwrap().dense_spectrum().unwrap(),
        };
        let count = |x: f64| dense.values.iter().filter(|&&v| v < x).count();
        let eps = 1e-3;
        // Full: λ₀ from the window [−1, −ε) of the index (reuse); normal: 6 pairs (fallback).
        let wanted = if operator == OperatorChoice::Full { 1 } else { 6 };
        let got = pencil.solve(&SpectrumRequest::lowest(LowerEnd::At(-1.0), wanted).with_index(eps)).unwrap();
        let (index, w) = (got.index.unwrap(), got.window.unwrap());
        assert!(index.certified && w.certified, "{operator:?}: {index:?} {w:?}");
        assert_eq!(index.below, count(-eps), "{operator:?}: index");
        assert_eq!(w.lower.below, count(w.lower.shift), "{operator:?}: below the window");
        assert_eq!(w.upper.below, count(w.upper.shift), "{operator:?}: below the window's end");
        assert_eq!(got.values.len(), w.upper.below - w.lower.below);
        let expected: Vec<f64> =
            dense.values.iter().copied().filter(|&v| v >= w.lower.shift && v < w.upper.shift).collect();
        assert_close(&got.values, &expected);
    }
}

/// The full operator's natural requests on a 56 × 41 catenoid (height 1.91 > Y*, 6 384 unknowns;
/// §6.5): the window [−1, −ε) from the index's count holds exactly the index's eigenvalue λ₀, within
/// the O(h²) discretization error 2·10⁻⁴ of the smooth catenoid's λ₀ (Lemma 150; at 28 × 21 the
/// error is 5·10⁻⁴, at 112 × 81 3·10⁻⁵); the lowest 5 above −1 reach into the tangential cluster
/// [−ε, ε) (16 eigenvalues here) and are refused by the count at +ε — an `InvalidParameter` naming
/// `count`, never the search's `NotConverged` after its restarts.
#[test]
fn full_operator_natural_requests_are_certifiable_or_refused() {
    let surface = discrete_catenoid(&DiscreteCatenoidParams::symmetric(56, 41, 1.91, 1.0).unwrap()).unwrap();
    let pencil = JacobiPencil::new(&surface, 0.0, OperatorChoice::Full).unwrap();
    let eps = 1e-3;
    let smooth =
        catenoid_eigenvalues(-1.91, 1.91, 1, 2).unwrap().iter().map(|m| m.lambda).fold(f64::INFINITY, f64::min);
    let got = pencil.solve(&SpectrumRequest::window(-1.0, -eps).with_index(eps)).unwrap();
    let (index, w) = (got.index.unwrap(), got.window.unwrap());
    assert!(w.certified && index.certified && index.below == 1 && got.values.len() == 1, "{got:?}");
    assert_eq!(w.upper, index, "the window's upper count is the index's");
    assert!((got.values[0] - smooth).abs() < 2e-4, "λ₀ {} vs smooth {smooth}", got.values[0]);
    assert_eq!(got.vectors.len(), 1);
    match pencil.solve(&SpectrumRequest::lowest(LowerEnd::At(-1.0), 5).with_index(eps)) {
        Err(GeomError::InvalidParameter { name: "count", reason, .. }) => {
            assert!(reason.contains("count ≤ 1"), "{reason}")
        }
        other => panic!("{other:?}"),
    }
}
