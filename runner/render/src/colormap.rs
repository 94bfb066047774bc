//! Colour maps for figures: viridis (sequential), a blue–white–red diverging map and a
//! categorical palette (for integer data such as stack heights).

/// Viridis, piecewise linear through 9 samples of the matplotlib map; t is clamped to [0, 1].
pub fn viridis(t: f64) -> [f32; 3] {
    const C: [[f32; 3]; 9] = [
        [0.267, 0.005, 0.329],
        [0.283, 0.141, 0.458],
        [0.254, 0.265, 0.530],
        [0.207, 0.372, 0.553],
        [0.164, 0.471, 0.558],
        [0.128, 0.567, 0.551],
        [0.135, 0.659, 0.518],
        [0.478, 0.821, 0.317],
        [0.993, 0.906, 0.144],
    ];
    lerp_table(&C, t)
}

/// Blue (t = 0) – white (t = ½) – red (t = 1).
pub fn diverging(t: f64) -> [f32; 3] {
    const C: [[f32; 3]; 5] =
        [[0.23, 0.30, 0.75], [0.55, 0.69, 0.99], [0.97, 0.97, 0.97], [0.96, 0.60, 0.48], [0.71, 0.02, 0.15]];
    lerp_table(&C, t)
}

/// A categorical colour for a small integer (0 is light grey).
pub fn categorical(k: u32) -> [f32; 3] {
    const C: [[f32; 3]; 8] = [
        [0.85, 0.85, 0.85],
        [0.35, 0.60, 0.85],
        [0.95, 0.65, 0.20],
        [0.85, 0.25, 0.25],
        [0.45, 0.75, 0.35],
        [0.60, 0.40, 0.75],
        [0.55, 0.35, 0.25],
        [0.95, 0.55, 0.75],
    ];
    C[(k as usize).min(C.len() - 1)]
}

fn lerp_table<const N: usize>(c: &[[f32; 3]; N], t: f64) -> [f32; 3] {
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let x = t * (N - 1) as f64;
    let i = (x.floor() as usize).min(N - 2);
    let f = (x - i as f64) as f32;
    [0, 1, 2].map(|k| c[i][k] + f * (c[i + 1][k] - c[i][k]))
}
