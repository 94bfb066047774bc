//! Brent's bracketing root finder (inverse quadratic interpolation safeguarded by bisection), for
//! the period root of §5.6 (Alg. 144 step (5)).

use crate::error::{GeomError, Result};

/// A root of f in [a, b] and how many evaluations it took.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BracketedRoot {
    /// The root estimate x with |x − x_true| ≤ tolerance (bracket width).
    pub x: f64,
    /// f(x).
    pub value: f64,
    /// Evaluations of f including the two at the bracket ends.
    pub evaluations: usize,
}

/// Brent's method on [a, b] with f(a)·f(b) ≤ 0, stopping when the bracket is narrower than
/// `tolerance` or f vanishes. Errors from f are passed through; a bracket without sign change is
/// an error naming both values.
pub(crate) fn brent_root(
    mut f: impl FnMut(f64) -> Result<f64>,
    a: f64,
    b: f64,
    tolerance: f64,
    max_evaluations: usize,
) -> Result<BracketedRoot> {
    let (mut a, mut b) = (a, b);
    let mut fa = f(a)?;
    let mut fb = f(b)?;
    let mut evaluations = 2;
    if fa == 0.0 {
        return Ok(BracketedRoot { x: a, value: fa, evaluations });
    }
    if fb == 0.0 {
        return Ok(BracketedRoot { x: b, value: fb, evaluations });
    }
    if fa.signum() == fb.signum() {
        return Err(GeomError::NoSignChange { a, b, fa, fb });
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    while evaluations < max_evaluations {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tolerance;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return Ok(BracketedRoot { x: b, value: fb, evaluations });
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            if 2.0 * p < (3.0 * xm * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b)?;
        evaluations += 1;
    }
    Err(GeomError::NotConverged {
        method: "Brent root",
        detail: format!("bracket [{b}, {c}] still wider than {tolerance:e} after {max_evaluations} evaluations"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// cos x = x has the root 0.7390851332151607 (Dottie number); Brent gets it to 1e-12.
    #[test]
    fn brent_finds_the_dottie_number() {
        let r = brent_root(|x| Ok(x.cos() - x), 0.0, 1.0, 1e-12, 100).unwrap();
        assert!((r.x - 0.739_085_133_215_160_6).abs() < 1e-12);
        assert!(r.evaluations < 15, "{}", r.evaluations);
        assert!(brent_root(|x| Ok(x * x + 1.0), -1.0, 1.0, 1e-12, 100).is_err());
    }
}
