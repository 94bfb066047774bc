//! Branched texture maps of a point wave (thesis §2.5.3).
//!
//! [`TextureAtlas`]: an isometric atlas — every face's chart is rasterized with square base
//! texels of world size δ and the face rectangles are shelf-packed into one image; a texel
//! belongs to the face whose triangle contains its centre. Where two charts' lattices meet on a
//! shared edge (a texel centre of both charts at one surface point, within ε·δ), the lower face
//! id owns it, so such a point never has zero or two owners by rounding. A centre on an edge of
//! its own chart that no other chart samples (on the cube: 9 per grid square, no two charts
//! share any centre) is no ownership conflict but a lattice-count choice, left to the sign of
//! the barycentric coordinate: open triangles give 22 texels per grid square of 25 δ², closed
//! 31, the barycentric sign 24, and giving each edge's ties wholesale to its lower face 24.75 on
//! average but +8 % in a 2 × 2-square window at a corner. No binary rule makes the count exact:
//! each face keeps its own texel lattice, so the base-texel area Σ δ² is a lattice count per
//! triangle, off by O(1) texel per triangle (exact areas would need coverage weights). [`BranchedTexture`]: above each base
//! texel a stack of abstract texels (ᾱ, t̄), one per wave sheet that covered it. The wave paths
//! are sampled several times per texel (spacing δ/4 along every particle path, particles at most
//! δ/2 apart) and each hit (origin, α, t) joins the abstract texel of the same origin (front
//! level number, §2.5.3) whose averages satisfy the (α, t) criterion
//!   ((J·(α − ᾱ))² + (t − t̄)²)^{1/2} ≤ 2δ,   J = ∂σ/∂α ≈ t − t₀ (flat estimate),
//! otherwise it opens a new abstract texel. Animation frames evaluate
//!   w(T, τ) = Σ_{sheets} cos(2π (t̄ − τ)/λ)
//! over the stacks without recomputing the flow.
//!
//! Merge radius. The thesis (§2.5.3) joins a hit q to an abstract texel if
//! dist_M(m_T, q) ≈ ((σ_α (α − ᾱ))² + (t − t̄)²)^{1/2} ≤ δ/√2, i.e. it compares the hit with the
//! texel MIDPOINT m_T: every point of a δ × δ texel lies within δ/√2 (half the diagonal) of m_T.
//! Here the reference is the running average (ᾱ, t̄) of the earlier hits of the same sheet, not
//! m_T: two hits of one sheet in one texel can each lie up to δ/√2 from m_T on opposite sides, so
//! their (α, t) distance reaches δ√2, and the average drifts with the hits; moreover J = t − t₀ is
//! the flat estimate of |∂σ/∂α|, exact only where the sheet is unbent. The threshold 2δ (> δ√2)
//! keeps all hits of one sheet in one texel together; distinct sheets over one texel come from
//! different origins or differ in t or in J·α by far more than 2δ except within a few δ of a
//! branch point (tested in `cube_stack_heights_match_unfolding`).

use std::f64::consts::{PI, TAU};

use glam::DVec2;

use super::distance_circles::{DistanceCircles, PathPiece};
use crate::error::{require_positive, GeomError, Result};
use crate::geodesics::FaceCharts;
use crate::mesh::FaceId;

/// Placement of one face's chart in the atlas.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartRect {
    /// Left column.
    pub x0: u32,
    /// Top row.
    pub y0: u32,
    /// Width in texels.
    pub w: u32,
    /// Height in texels.
    pub h: u32,
    /// Chart coordinates of the rectangle's lower-left corner.
    pub min: DVec2,
}

/// An isometric texture atlas of base texels of world size δ.
#[derive(Debug, Clone)]
pub struct TextureAtlas {
    /// Texel size δ (world units).
    pub delta: f64,
    /// Atlas width in texels.
    pub width: u32,
    /// Atlas height in texels.
    pub height: u32,
    /// Chart placement per face.
    pub rects: Vec<ChartRect>,
    /// Owning face of every texel (`u32::MAX` for padding), row-major.
    pub owner: Vec<u32>,
}

impl TextureAtlas {
    /// Packs all face charts with texel size `delta` into rows of `width` texels.
    pub fn new(s: &FaceCharts, delta: f64, width: u32) -> Result<TextureAtlas> {
        require_positive("delta", delta)?;
        let mut rects = Vec::with_capacity(s.mesh.face_count());
        let (mut x, mut y, mut row_h) = (0u32, 0u32, 0u32);
        for f in 0..s.mesh.face_count() {
            let c = s.chart(f);
            let min = c[0].min(c[1]).min(c[2]);
            let max = c[0].max(c[1]).max(c[2]);
            let w = ((max.x - min.x) / delta).ceil() as u32 + 1;
            let h = ((max.y - min.y) / delta).ceil() as u32 + 1;
            if w > width {
                return Err(GeomError::InvalidParameter {
                    name: "delta",
                    value: delta.to_string(),
                    reason: format!("a face needs {w} texels but the atlas is {width} wide"),
                });
            }
            if x + w > width {
                x = 0;
                y += row_h;
                row_h = 0;
            }
            rects.push(ChartRect { x0: x, y0: y, w, h, min });
            x += w;
            row_h = row_h.max(h);
        }
        let height = y + row_h;
        if (width as u64) * (height as u64) > 1 << 28 {
            return Err(GeomError::InvalidParameter {
                name: "delta",
                value: delta.to_string(),
                reason: format!("atlas of {width}×{height} texels is too large"),
            });
        }
        let mut owner = vec![u32::MAX; (width * height) as usize];
        for (f, r) in rects.iter().enumerate() {
            for j in 0..r.h {
                for i in 0..r.w {
                    let p = r.min + DVec2::new((i as f64 + 0.5) * delta, (j as f64 + 0.5) * delta);
                    if owns_point(s, &rects, f, p, delta) {
                        owner[((r.y0 + j) * width + r.x0 + i) as usize] = f as u32;
                    }
                }
            }
        }
        Ok(TextureAtlas { delta, width, height, rects, owner })
    }

    /// Texel index of chart point `p` of face `f` (clamped to the face's rectangle).
    #[inline]
    pub fn texel(&self, f: FaceId, p: DVec2) -> usize {
        let r = &self.rects[f];
        let q = (p - r.min) / self.delta;
        let i = (q.x.floor().max(0.0) as u32).min(r.w - 1);
        let j = (q.y.floor().max(0.0) as u32).min(r.h - 1);
        ((r.y0 + j) * self.width + r.x0 + i) as usize
    }

    /// Number of base texels (texels owned by a face).
    pub fn base_texel_count(&self) -> usize {
        self.owner.iter().filter(|&&o| o != u32::MAX).count()
    }
}

/// Relative tolerance ε of a tie: a texel centre within ε·δ of an edge line, and a lattice
/// offset within ε texel of the neighbour's lattice. Chart coordinates of one surface point in two
/// charts differ by rounding only (≲ 1e-15 × chart size, i.e. ≲ 1e-11·δ for faces up to 10⁴
/// texels across), far below ε·δ; distinct lattice points are δ apart, far above it.
const TIE_EPS: f64 = 1e-6;

/// Whether face `f` owns chart point `p` (a texel centre): with eps = ε·δ and dₖ the signed
/// distances to the three edge lines (positive inside), a centre within eps of exactly one
/// interior edge that the neighbour's chart samples too belongs to the lower of the two face ids;
/// every other centre to `f` iff its barycentric coordinates are ≥ 0 (for a tie only one chart
/// samples, this sign is a lattice-count choice, not an ownership conflict; see the module doc).
fn owns_point(s: &FaceCharts, rects: &[ChartRect], f: FaceId, p: DVec2, delta: f64) -> bool {
    let eps = TIE_EPS * delta;
    let c = s.chart(f);
    let b = s.barycentric(f, p);
    let area2 = (c[1] - c[0]).perp_dot(c[2] - c[0]);
    // bₖ belongs to corner k; its edge runs from corner k + 1 to corner k + 2 (half-edge 3f + k + 1).
    let d: [f64; 3] = std::array::from_fn(|k| b[k] * area2 / c[(k + 1) % 3].distance(c[(k + 2) % 3]));
    let near: Vec<usize> = (0..3).filter(|&k| d[k].abs() <= eps).collect();
    if let &[k] = near.as_slice() {
        if let Some(t) = s.mesh.twin(3 * f + (k + 1) % 3) {
            let others_inside = (0..3).all(|i| i == k || d[i] > eps);
            if others_inside && twin_samples(s, rects, f, k, t, p, delta) {
                return f < s.mesh.he_face(t);
            }
        }
    }
    b.iter().all(|&x| x >= 0.0)
}

/// Whether the chart of face(t) has a texel centre at the point `p` of face `f`'s edge opposite
/// to corner `k` (t is that edge's twin half-edge): `p` is carried over by its edge parameter μ.
fn twin_samples(s: &FaceCharts, rects: &[ChartRect], f: FaceId, k: usize, t: usize, p: DVec2, delta: f64) -> bool {
    let c = s.chart(f);
    let (a, b) = (c[(k + 1) % 3], c[(k + 2) % 3]);
    let mu = (p - a).dot(b - a) / (b - a).length_squared();
    let (g, ct) = (s.mesh.he_face(t), s.chart(s.mesh.he_face(t)));
    // The twin runs from f's corner k + 2 (its tail) to f's corner k + 1 (its head).
    let (ta, tb) = (ct[(t % 3 + 1) % 3], ct[t % 3]);
    let u = (ta + mu * (tb - ta) - rects[g].min) / delta - DVec2::splat(0.5);
    (u - u.round()).abs().max_element() <= TIE_EPS
}

/// One layer of the wave above a base texel: averages of the hits of one sheet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AbstractTexel {
    /// Origin (front level) of the sheet.
    pub origin: u32,
    /// Mean initial angle ᾱ.
    pub alpha: f64,
    /// Mean time t̄.
    pub t: f64,
    /// Number of hits averaged.
    pub hits: u32,
}

/// A branched texture map: an atlas and a stack of abstract texels per base texel.
#[derive(Debug, Clone)]
pub struct BranchedTexture {
    /// The atlas.
    pub atlas: TextureAtlas,
    /// Stacks, row-major like the atlas.
    pub stacks: Vec<Vec<AbstractTexel>>,
    /// Sample spacing along paths.
    pub sample_spacing: f64,
}

impl BranchedTexture {
    /// An empty branched texture over `atlas`, sampling paths every δ/4.
    pub fn new(atlas: TextureAtlas) -> BranchedTexture {
        let n = atlas.owner.len();
        let sample_spacing = 0.25 * atlas.delta;
        BranchedTexture { atlas, stacks: vec![Vec::new(); n], sample_spacing }
    }

    /// Adds the hits of one path piece (samples every δ/4, at offsets from the wave time so
    /// that consecutive pieces sample seamlessly).
    pub fn add_piece(&mut self, wave: &DistanceCircles, piece: &PathPiece) {
        let len = piece.a.distance(piece.b);
        if len == 0.0 {
            return;
        }
        let h = self.sample_spacing;
        let first = (piece.t_a / h).ceil() * h;
        let mut t = first;
        let dir = (piece.b - piece.a) / len;
        let origin = &wave.origins[piece.origin as usize];
        while t < piece.t_a + len {
            let p = piece.a + (t - piece.t_a) * dir;
            let k = self.atlas.texel(piece.face, p);
            let j = (t - origin.t0).max(self.atlas.delta);
            self.hit(k, piece.origin, piece.param, t, j, piece.origin == 0);
            t += h;
        }
    }

    fn hit(&mut self, k: usize, origin: u32, alpha: f64, t: f64, j: f64, cyclic: bool) {
        let delta = self.atlas.delta;
        let stack = &mut self.stacks[k];
        for a in stack.iter_mut() {
            if a.origin != origin {
                continue;
            }
            let mut da = alpha - a.alpha;
            if cyclic {
                da = (da + PI).rem_euclid(TAU) - PI;
            }
            let dt = t - a.t;
            if ((j * da).powi(2) + dt * dt).sqrt() <= 2.0 * delta {
                let n = a.hits as f64;
                a.alpha += da / (n + 1.0);
                a.t = (a.t * n + t) / (n + 1.0);
                a.hits += 1;
                return;
            }
        }
        stack.push(AbstractTexel { origin, alpha, t, hits: 1 });
    }

    /// Stack height per texel (0 on padding).
    pub fn stack_heights(&self) -> Vec<u32> {
        self.stacks.iter().map(|s| s.len() as u32).collect()
    }

    /// Σ over base texels of δ² per stack height: `areas[h]` is the area covered by exactly h
    /// sheets.
    pub fn area_by_height(&self) -> Vec<f64> {
        let mut areas = Vec::new();
        let d2 = self.atlas.delta * self.atlas.delta;
        for (k, s) in self.stacks.iter().enumerate() {
            if self.atlas.owner[k] == u32::MAX {
                continue;
            }
            let h = s.len();
            if areas.len() <= h {
                areas.resize(h + 1, 0.0);
            }
            areas[h] += d2;
        }
        areas
    }

    /// Animation frame at phase τ: w = Σ_sheets cos(2π (t̄ − τ)/λ) per texel (0 on padding).
    pub fn wave_frame(&self, tau: f64, wavelength: f64) -> Vec<f32> {
        self.stacks
            .iter()
            .map(|s| s.iter().map(|a| (TAU * (a.t - tau) / wavelength).cos()).sum::<f64>() as f32)
            .collect()
    }
}

/// Computes the point wave and its branched texture in one pass.
pub fn build_wave_texture(s: &FaceCharts, wave: &mut DistanceCircles, atlas: TextureAtlas) -> Result<BranchedTexture> {
    let mut tex = BranchedTexture::new(atlas);
    let mut pieces: Vec<PathPiece> = Vec::new();
    for _ in 0..wave.params.steps {
        pieces.clear();
        wave.step(s, |p| pieces.push(*p))?;
        for p in &pieces {
            tex.add_piece(wave, p);
        }
    }
    Ok(tex)
}
