//! Branched texture maps of a point wave (thesis §2.5.3).
//!
//! [`TextureAtlas`]: an isometric atlas — every face's chart is rasterized with square base
//! texels of world size δ and the face rectangles are shelf-packed into one image; a texel
//! belongs to the face whose triangle contains its centre. Centres within ε·δ of an edge or a
//! vertex (ties: on regular meshes whole rows of centres lie exactly on edges) are not decided
//! by the sign of a rounded barycentric coordinate but by a rule every chart applies alike: an
//! interior edge's band belongs to the lower of its two face ids, a vertex's disk to the lowest
//! face of its star, a boundary edge's band to its face. The owned regions then partition the
//! surface (no point has two owners, also where two charts' lattices meet on an edge). Each face
//! keeps its own texel lattice, so the base-texel area Σ δ² is a lattice count per triangle, off
//! by O(1) texel per triangle. [`BranchedTexture`]: above each base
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
        let star_min = lowest_star_faces(s);
        for (f, r) in rects.iter().enumerate() {
            for j in 0..r.h {
                for i in 0..r.w {
                    let p = r.min + DVec2::new((i as f64 + 0.5) * delta, (j as f64 + 0.5) * delta);
                    if owns_point(s, &star_min, f, p, TIE_EPS * delta) {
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

/// Relative width ε of the tie band: a texel centre within ε·δ of a face's edge (or of two edges,
/// at a corner) is a tie, decided by [`owns_point`] without looking at the sign of rounding.
/// Chart coordinates of one surface point in two charts differ by rounding only (≲ 1e-15 ×
/// chart size, i.e. ≲ 1e-11·δ for faces up to 10⁴ texels across), far below ε·δ, and the bands
/// are a partition of the surface whatever ε is, so ε only has to exceed rounding.
pub(crate) const TIE_EPS: f64 = 1e-6;

/// The lowest face id of every vertex star (owner of the texel centres on that vertex).
fn lowest_star_faces(s: &FaceCharts) -> Vec<u32> {
    (0..s.mesh.vertex_count())
        .map(|v| s.mesh.outgoing(v).map(|h| s.mesh.he_face(h) as u32).min().unwrap_or(u32::MAX))
        .collect()
}

/// Whether face `f` owns chart point `p` (a texel centre): signed distances dₖ to the three edge
/// lines (positive inside); some dₖ < −eps: outside; all dₖ > eps: inside; exactly one dₖ in
/// [−eps, eps] (on an edge): the face with the lower id of the two sharing the edge, or `f` on a
/// boundary edge (the closed surface owns its boundary); two (on a vertex): the lowest face of
/// the vertex star. Every point of the surface is thereby owned by exactly one face, also where
/// two charts' texel centres meet on an edge or vertex.
fn owns_point(s: &FaceCharts, star_min: &[u32], f: FaceId, p: DVec2, eps: f64) -> bool {
    let c = s.chart(f);
    let b = s.barycentric(f, p);
    let area2 = (c[1] - c[0]).perp_dot(c[2] - c[0]);
    // bₖ belongs to corner k; its edge runs from corner k + 1 to corner k + 2 (half-edge 3f + k + 1).
    let d: [f64; 3] = std::array::from_fn(|k| b[k] * area2 / c[(k + 1) % 3].distance(c[(k + 2) % 3]));
    if d.iter().any(|&x| x < -eps) {
        return false;
    }
    let near: Vec<usize> = (0..3).filter(|&k| d[k] <= eps).collect();
    match near.as_slice() {
        [] => true,
        &[k] => match s.mesh.twin(3 * f + (k + 1) % 3) {
            None => true,
            Some(t) => f < s.mesh.he_face(t),
        },
        _ => {
            // On a corner: the one not opposite to the two nearest edges.
            let mut k = [0, 1, 2];
            k.sort_by(|&x, &y| d[x].total_cmp(&d[y]));
            let corner = 3 - k[0] - k[1];
            f as u32 == star_min[s.mesh.face(f)[corner]]
        }
    }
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
