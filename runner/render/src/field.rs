//! Fields drawn on a surface: scalars through a colour map with a known range, and vectors as
//! arrow glyphs whose tangential and normal parts are drawn separately in two colours.
//!
//! A vector X at a point with unit normal N splits as X = X_T + X_N with X_N = ⟨X, N⟩N (normal
//! part) and X_T = X − X_N (tangential part). Each part longer than 1 % of the longest arrow is
//! drawn as a shaft from the base point plus a two-barbed head, so a purely normal field (a Jacobi
//! field φN, Figure 6.5) shows only the normal colour and a tangent field (Figure 6.6, ch. 7) only
//! the tangent colour.

use glam::DVec3;

use super::colormap::{diverging, viridis};
use super::mesh::Mesh;

/// A colour map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColourMap {
    /// Sequential (default range: min..max of the data).
    Viridis,
    /// Blue–white–red (default range: symmetric about 0, −max|v|..max|v|).
    Diverging,
}

impl ColourMap {
    /// Colour at t ∈ [0, 1].
    pub fn at(self, t: f64) -> [f32; 3] {
        match self {
            ColourMap::Viridis => viridis(t),
            ColourMap::Diverging => diverging(t),
        }
    }
}

/// Where scalar values live.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// One value per vertex (linearly interpolated).
    Vertex(Vec<f64>),
    /// One value per face (constant).
    Face(Vec<f64>),
}

/// A scalar field with its colour map, range and name (for the colour bar).
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarField {
    /// The values.
    pub values: Values,
    /// Colour map.
    pub map: ColourMap,
    /// Values mapped to the ends of the colour map (clamped outside).
    pub range: (f64, f64),
    /// Name shown above the colour bar.
    pub label: String,
    /// Integer data: the key shows one swatch per integer of the range instead of a gradient.
    pub discrete: bool,
    /// Named categories: when not empty, the key shows one swatch per entry, in its colour,
    /// with its name (top to bottom as listed) instead of the map's range.
    pub categories: Vec<(String, [f32; 3])>,
}

impl ScalarField {
    /// A field with the map's default range over the finite values.
    pub fn new(values: Values, map: ColourMap, label: &str) -> ScalarField {
        let v = match &values {
            Values::Vertex(v) | Values::Face(v) => v,
        };
        let finite = v.iter().copied().filter(|x| x.is_finite());
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
        let range = match (lo <= hi, map) {
            (false, _) => (0.0, 1.0),
            (true, ColourMap::Viridis) => (lo, hi),
            (true, ColourMap::Diverging) => {
                let m = lo.abs().max(hi.abs());
                (-m, m)
            }
        };
        ScalarField { values, map, range, label: label.to_string(), discrete: false, categories: Vec::new() }
    }

    /// The key of categorical colours (no values): `label` above one swatch per (name, colour).
    pub fn categories(label: &str, entries: &[(&str, [f32; 3])]) -> ScalarField {
        let categories = entries.iter().map(|&(n, c)| (n.to_string(), c)).collect();
        ScalarField {
            discrete: true,
            categories,
            ..ScalarField::new(Values::Vertex(Vec::new()), ColourMap::Viridis, label)
        }
    }

    /// The same field keyed as integer data (one swatch per integer of the range).
    pub fn discrete(mut self) -> ScalarField {
        self.discrete = true;
        self
    }

    /// The same field with an explicit range.
    pub fn with_range(mut self, lo: f64, hi: f64) -> ScalarField {
        self.range = (lo, hi);
        self
    }

    /// Position of `v` in the range, in [0, 1] (½ for an empty range).
    pub fn t(&self, v: f64) -> f64 {
        let (lo, hi) = self.range;
        if hi > lo {
            ((v - lo) / (hi - lo)).clamp(0.0, 1.0)
        } else {
            0.5
        }
    }

    /// Colour of face f at barycentric b.
    pub fn colour(&self, mesh: &Mesh, f: usize, b: [f64; 3]) -> [f32; 3] {
        match &self.values {
            Values::Face(v) => self.map.at(self.t(v[f])),
            Values::Vertex(v) => {
                let [i, j, k] = mesh.faces[f];
                let c = [v[i], v[j], v[k]].map(|x| self.map.at(self.t(x)));
                [0, 1, 2].map(|ch| b[0] as f32 * c[0][ch] + b[1] as f32 * c[1][ch] + b[2] as f32 * c[2][ch])
            }
        }
    }
}

/// Arrow glyphs: vectors at base points with the surface normal there.
#[derive(Debug, Clone, PartialEq)]
pub struct Arrows {
    /// Base points.
    pub base: Vec<DVec3>,
    /// Vectors (in field units).
    pub vector: Vec<DVec3>,
    /// Unit surface normals at the base points.
    pub normal: Vec<DVec3>,
    /// World length per field unit.
    pub scale: f64,
    /// Colour of the tangential parts.
    pub tangent_colour: [f32; 3],
    /// Colour of the normal parts.
    pub normal_colour: [f32; 3],
    /// Shaft width in output pixels.
    pub width: f64,
}

/// Default arrow colours: near-black tangential, crimson normal.
pub const TANGENT_COLOUR: [f32; 3] = [0.05, 0.05, 0.05];
/// See [`TANGENT_COLOUR`].
pub const NORMAL_COLOUR: [f32; 3] = [0.85, 0.05, 0.25];

impl Arrows {
    /// Arrows at base points with normals; scaled so the longest is 8 % of `diameter`.
    pub fn new(base: Vec<DVec3>, vector: Vec<DVec3>, normal: Vec<DVec3>, diameter: f64) -> Arrows {
        let mut a = Arrows {
            base,
            vector,
            normal,
            scale: 1.0,
            tangent_colour: TANGENT_COLOUR,
            normal_colour: NORMAL_COLOUR,
            width: 1.5,
        };
        a.fit(0.08 * diameter);
        a
    }

    /// One arrow per vertex (area-weighted vertex normals).
    pub fn at_vertices(mesh: &Mesh, vectors: &[DVec3]) -> Arrows {
        Arrows::new(mesh.positions.clone(), vectors.to_vec(), mesh.vertex_normals(), mesh.diameter())
    }

    /// One arrow per face, at its centroid (face normals).
    pub fn at_faces(mesh: &Mesh, vectors: &[DVec3]) -> Arrows {
        Arrows::new(mesh.centroids(), vectors.to_vec(), mesh.face_normals(), mesh.diameter())
    }

    /// Scales so the longest arrow has world length `length`.
    pub fn fit(&mut self, length: f64) {
        let m = self.vector.iter().map(|v| v.length()).filter(|l| l.is_finite()).fold(0.0, f64::max);
        self.scale = if m > 0.0 { length / m } else { 1.0 };
    }

    /// Keeps every `k`-th arrow (k ≥ 1).
    pub fn every(mut self, k: usize) -> Arrows {
        let k = k.max(1);
        let keep = |v: &Vec<DVec3>| v.iter().step_by(k).copied().collect::<Vec<_>>();
        self.base = keep(&self.base);
        self.vector = keep(&self.vector);
        self.normal = keep(&self.normal);
        self
    }

    /// (tangential, normal) parts of arrow i.
    pub fn parts(&self, i: usize) -> (DVec3, DVec3) {
        let n = self.normal[i];
        let x = self.vector[i];
        let xn = x.dot(n) * n;
        (x - xn, xn)
    }

    /// Σ|X_N|² / Σ|X|² over all arrows: 1 for a normal field, 0 for a tangent one.
    pub fn normal_fraction(&self) -> f64 {
        let (mut n2, mut all) = (0.0, 0.0);
        for i in 0..self.vector.len() {
            n2 += self.parts(i).1.length_squared();
            all += self.vector[i].length_squared();
        }
        if all > 0.0 {
            n2 / all
        } else {
            0.0
        }
    }
}
