//! Triangle rasterization with perspective-correct barycentrics and a z-buffer.
//!
//! Camera frame: forward f = (target − eye)/|·|, right r = f × up / |·|, up' = r × f. A point p has
//! camera coordinates (x, y, z) = (⟨p − eye, r⟩, ⟨p − eye, up'⟩, ⟨p − eye, f⟩) and pixel
//! coordinates (W/2 + F x/z, H/2 − F y/z) with focal length F = (H/2)/tan(fov/2). Triangles with a
//! vertex behind the near plane are skipped. Barycentrics are interpolated as bᵢ/zᵢ and
//! renormalized (perspective correct); the nearest fragment (smallest z) wins, ties by face order.
//!
//! Line segments (wireframes, arrow glyphs) are drawn into the same supersampled buffers after the
//! triangles: a sample at distance ≤ w/2 from the projected segment takes the line colour if the
//! segment's depth there (1/z interpolated linearly in screen space, exact for a straight segment)
//! is at most `(1 + bias)` times the surface depth, so lines on the surface are not hidden by it
//! while lines behind it are.

use glam::DVec3;

use super::image::{quantize, Image};

/// Image size (the smaller side, pixels) at which line widths are in output pixels; larger
/// images widen lines in proportion.
pub const LINE_REFERENCE: f64 = 320.0;

/// A pinhole camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Eye position.
    pub eye: DVec3,
    /// Point looked at.
    pub target: DVec3,
    /// Up direction (need not be orthogonal to the view direction).
    pub up: DVec3,
    /// Vertical field of view in degrees.
    pub fov_deg: f64,
}

impl Camera {
    /// Looks at the centre of the bounding box of `positions` from the direction given by azimuth
    /// and elevation (degrees; z is up) at `distance` times the bounding radius.
    pub fn orbit(positions: &[DVec3], azimuth_deg: f64, elevation_deg: f64, distance: f64, fov_deg: f64) -> Camera {
        let lo = positions.iter().fold(DVec3::splat(f64::INFINITY), |a, &b| a.min(b));
        let hi = positions.iter().fold(DVec3::splat(f64::NEG_INFINITY), |a, &b| a.max(b));
        let centre = 0.5 * (lo + hi);
        let radius = 0.5 * (hi - lo).length();
        let (az, el) = (azimuth_deg.to_radians(), elevation_deg.to_radians());
        let eye = centre + distance * radius * DVec3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
        // Looking straight down, z cannot be "up": use +y then.
        let up = if el.cos().abs() < 1e-6 { DVec3::Y } else { DVec3::Z };
        Camera { eye, target: centre, up, fov_deg }
    }
}

/// How fragments are lit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shading {
    /// Colours as given.
    Flat,
    /// Two-sided Lambert with a key light from the camera side, upper right, and a fill light
    /// from the lower left: ambient + (1 − ambient)(0.8|⟨n, l_key⟩| + 0.2|⟨n, l_fill⟩|), with
    /// n interpolated from per-corner normals (the area-weighted normals of the faces around
    /// the vertex within 30° of the face's, so curved surfaces shade smoothly and creases such
    /// as cube edges stay sharp), and a dark outline one pixel wide where the surface meets the
    /// background or a surface farther than 5 % of its depth behind it.
    Lambert {
        /// Ambient fraction.
        ambient: f32,
    },
}

/// Image size, background, shading, supersampling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderOptions {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Background RGBA.
    pub background: [u8; 4],
    /// Shading.
    pub shading: Shading,
    /// Samples per pixel along each axis (1 = none).
    pub supersample: u32,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width: 512,
            height: 512,
            background: [255, 255, 255, 255],
            shading: Shading::Lambert { ambient: 0.35 },
            supersample: 2,
        }
    }
}

/// Renders the triangles `faces` over `positions`, colouring fragment (face, barycentrics) by
/// `colour` (RGB in [0, 1]); returns RGBA8 rows top to bottom.
pub fn render(
    positions: &[DVec3],
    faces: &[[usize; 3]],
    camera: &Camera,
    opts: &RenderOptions,
    colour: impl Fn(usize, [f64; 3]) -> [f32; 3],
) -> Vec<u8> {
    let mut c = Canvas::new(camera, opts);
    c.triangles(positions, faces, colour);
    c.finish().rgba
}

/// Supersampled colour, depth and coverage buffers seen through one camera.
pub struct Canvas {
    eye: DVec3,
    frame: [DVec3; 3],
    focal: f64,
    near: f64,
    light: DVec3,
    fill: DVec3,
    w: usize,
    h: usize,
    opts: RenderOptions,
    rgb: Vec<[f32; 3]>,
    depth: Vec<f64>,
    covered: Vec<bool>,
}

impl Canvas {
    /// An empty canvas (background colour, infinite depth).
    pub fn new(camera: &Camera, opts: &RenderOptions) -> Canvas {
        let ss = opts.supersample.max(1);
        let (w, h) = ((opts.width * ss) as usize, (opts.height * ss) as usize);
        let f = (camera.target - camera.eye).normalize_or_zero();
        let r = f.cross(camera.up).normalize_or_zero();
        let u = r.cross(f);
        let bg = [0, 1, 2].map(|c| opts.background[c] as f32 / 255.0);
        Canvas {
            eye: camera.eye,
            frame: [r, u, f],
            focal: 0.5 * h as f64 / (0.5 * camera.fov_deg.to_radians()).tan(),
            near: 1e-6 * (camera.target - camera.eye).length().max(1e-12),
            light: (-f + 0.4 * u + 0.25 * r).normalize(),
            fill: (-f - 0.5 * u - 0.6 * r).normalize(),
            w,
            h,
            opts: *opts,
            rgb: vec![bg; w * h],
            depth: vec![f64::INFINITY; w * h],
            covered: vec![false; w * h],
        }
    }

    /// Supersampled pixel coordinates and depth of `p`; `None` behind the near plane.
    pub fn project(&self, p: DVec3) -> Option<(f64, f64, f64)> {
        let d = p - self.eye;
        let [r, u, f] = self.frame;
        let z = d.dot(f);
        let q = (0.5 * self.w as f64 + self.focal * d.dot(r) / z, 0.5 * self.h as f64 - self.focal * d.dot(u) / z, z);
        (z > self.near && q.0.is_finite() && q.1.is_finite()).then_some(q)
    }

    /// Output pixel coordinates of `p` (supersampling undone).
    pub fn pixel_of(&self, p: DVec3) -> Option<(f64, f64)> {
        let ss = self.opts.supersample.max(1) as f64;
        self.project(p).map(|q| (q.0 / ss, q.1 / ss))
    }

    /// Unit vector from the camera towards `p`.
    pub fn view_dir(&self, p: DVec3) -> DVec3 {
        (p - self.eye).normalize_or_zero()
    }

    /// Rasterizes triangles with the z-buffer; see [`render`].
    pub fn triangles(
        &mut self,
        positions: &[DVec3],
        faces: &[[usize; 3]],
        colour: impl Fn(usize, [f64; 3]) -> [f32; 3],
    ) {
        let corners = match self.opts.shading {
            Shading::Flat => Vec::new(),
            Shading::Lambert { .. } => corner_normals(positions, faces),
        };
        for (fi, tri) in faces.iter().enumerate() {
            let pts = tri.map(|v| positions[v]);
            let [Some(a), Some(b), Some(c)] = pts.map(|p| self.project(p)) else { continue };
            let pr = [a, b, c];
            let lit = |bary: [f64; 3]| match self.opts.shading {
                Shading::Flat => 1.0f32,
                Shading::Lambert { ambient } => {
                    let [n0, n1, n2] = corners[fi];
                    let n = (bary[0] * n0 + bary[1] * n1 + bary[2] * n2).normalize_or_zero();
                    let key = 0.8 * n.dot(self.light).abs() + 0.2 * n.dot(self.fill).abs();
                    ambient + (1.0 - ambient) * key as f32
                }
            };
            let area = edge(pr[0], pr[1], pr[2].0, pr[2].1);
            if area.abs() < 1e-12 {
                continue;
            }
            let Some((xs, ys)) = self.bbox(pr.iter().map(|p| (p.0, p.1)), 0.0) else { continue };
            for y in ys.clone() {
                for x in xs.clone() {
                    let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
                    let b0 = edge(pr[1], pr[2], px, py) / area;
                    let b1 = edge(pr[2], pr[0], px, py) / area;
                    let b2 = 1.0 - b0 - b1;
                    if b0 < 0.0 || b1 < 0.0 || b2 < 0.0 {
                        continue;
                    }
                    // Perspective-correct barycentrics and depth.
                    let q = [b0 / pr[0].2, b1 / pr[1].2, b2 / pr[2].2];
                    let s = q[0] + q[1] + q[2];
                    let z = 1.0 / s;
                    let k = y * self.w + x;
                    if z < self.depth[k] {
                        self.depth[k] = z;
                        let bary = [q[0] / s, q[1] / s, q[2] / s];
                        let (c, l) = (colour(fi, bary), lit(bary));
                        self.rgb[k] = c.map(|v| v * l);
                        self.covered[k] = true;
                    }
                }
            }
        }
    }

    /// Draws the segment a–b, `width` output pixels wide (at a 320-pixel image; see [`LINE_REFERENCE`]), in `colour`, depth-tested with
    /// relative tolerance `bias` against what is drawn (see the module doc).
    pub fn segment(&mut self, a: DVec3, b: DVec3, colour: [f32; 3], width: f64, bias: f64) {
        let (Some(pa), Some(pb)) = (self.project(a), self.project(b)) else { return };
        // Widths are given for a 320-pixel image and grow with larger ones, so a figure keeps
        // its look at any resolution.
        let grow = (self.opts.width.min(self.opts.height) as f64 / LINE_REFERENCE).max(1.0);
        let hw = 0.5 * width * grow * self.opts.supersample.max(1) as f64;
        let Some((xs, ys)) = self.bbox([(pa.0, pa.1), (pb.0, pb.1)].into_iter(), hw + 1.0) else { return };
        let (dx, dy) = (pb.0 - pa.0, pb.1 - pa.1);
        let len2 = dx * dx + dy * dy;
        for y in ys {
            for x in xs.clone() {
                let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
                let t = if len2 > 0.0 { (((px - pa.0) * dx + (py - pa.1) * dy) / len2).clamp(0.0, 1.0) } else { 0.0 };
                let (cx, cy) = (pa.0 + t * dx - px, pa.1 + t * dy - py);
                if cx * cx + cy * cy > hw * hw {
                    continue;
                }
                let z = 1.0 / ((1.0 - t) / pa.2 + t / pb.2);
                let k = y * self.w + x;
                if z <= self.depth[k] * (1.0 + bias) {
                    self.rgb[k] = colour;
                    self.covered[k] = true;
                }
            }
        }
    }

    /// Pixel ranges of the bounding box of `pts` grown by `pad`, clipped to the canvas.
    fn bbox(
        &self,
        pts: impl Iterator<Item = (f64, f64)> + Clone,
        pad: f64,
    ) -> Option<(std::ops::RangeInclusive<usize>, std::ops::RangeInclusive<usize>)> {
        let lo = |v: f64| (v - pad).floor().max(0.0) as usize;
        let xmin = lo(pts.clone().map(|p| p.0).fold(f64::INFINITY, f64::min));
        let ymin = lo(pts.clone().map(|p| p.1).fold(f64::INFINITY, f64::min));
        let xmax =
            ((pts.clone().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max) + pad).ceil() as i64).min(self.w as i64 - 1);
        let ymax = ((pts.map(|p| p.1).fold(f64::NEG_INFINITY, f64::max) + pad).ceil() as i64).min(self.h as i64 - 1);
        (xmax >= 0 && ymax >= 0 && xmin <= xmax as usize && ymin <= ymax as usize)
            .then_some((xmin..=xmax as usize, ymin..=ymax as usize))
    }

    /// Averages the k × k samples of each pixel. A pixel's alpha is the background alpha where no
    /// sample is covered, otherwise the covered fraction composited over it.
    pub fn finish(mut self) -> Image {
        let (ow, oh) = (self.opts.width as usize, self.opts.height as usize);
        let ss = self.opts.supersample.max(1) as usize;
        if matches!(self.opts.shading, Shading::Lambert { .. }) {
            self.outline(ss);
        }
        let n = (ss * ss) as f32;
        let bg_a = self.opts.background[3] as f32;
        let mut out = Vec::with_capacity(4 * ow * oh);
        for y in 0..oh {
            for x in 0..ow {
                // A pixel no sample of which is covered is the background (what the average
                // below gives it).
                if (0..ss).all(|dy| !self.covered[(y * ss + dy) * self.w + x * ss..][..ss].contains(&true)) {
                    out.extend_from_slice(&self.opts.background);
                    continue;
                }
                // Covered samples weigh 1, background samples the background's opacity (so a
                // transparent background does not tint the edges).
                let (mut acc, mut weight, mut cov) = ([0.0f32; 3], 0.0f32, 0usize);
                for dy in 0..ss {
                    for dx in 0..ss {
                        let k = (y * ss + dy) * self.w + x * ss + dx;
                        let wgt = if self.covered[k] { 1.0 } else { bg_a / 255.0 };
                        for c in 0..3 {
                            acc[c] += wgt * self.rgb[k][c];
                        }
                        weight += wgt;
                        cov += self.covered[k] as usize;
                    }
                }
                for c in 0..3 {
                    let v = if weight > 0.0 { acc[c] / weight } else { self.opts.background[c] as f32 / 255.0 };
                    out.push(quantize(v * 255.0));
                }
                let frac = cov as f32 / n;
                out.push(quantize(bg_a + (255.0 - bg_a) * frac));
            }
        }
        Image { width: self.opts.width, height: self.opts.height, rgba: out }
    }
}

impl Canvas {
    /// Darkens the surface samples within `reach` samples (one output pixel) of the background
    /// or of a surface more than 5 % farther away: the silhouette and occluding contours.
    fn outline(&mut self, reach: usize) {
        const INK: [f32; 3] = [0.12, 0.12, 0.14];
        let (w, h) = (self.w, self.h);
        let d = &self.depth;
        let far = |k: usize, j: usize| !d[j].is_finite() || d[j] > 1.05 * d[k];
        let mut edge = vec![false; w * h];
        for y in 0..h {
            for x in 0..w {
                let k = y * w + x;
                if !d[k].is_finite() {
                    continue;
                }
                edge[k] = (x >= reach && far(k, k - reach))
                    || (x + reach < w && far(k, k + reach))
                    || (y >= reach && far(k, k - reach * w))
                    || (y + reach < h && far(k, k + reach * w));
            }
        }
        for (k, e) in edge.iter().enumerate() {
            if *e {
                self.rgb[k] = INK;
            }
        }
    }
}

/// Per-corner shading normals of each face: the sum of the area-weighted normals of the faces
/// at the corner's vertex that lie within 30° of the face's own (oriented to agree with it).
fn corner_normals(positions: &[DVec3], faces: &[[usize; 3]]) -> Vec<[DVec3; 3]> {
    // cos 30°: dihedral angles above 30° are creases.
    const CREASE_COS: f64 = 0.866;
    let raw: Vec<DVec3> =
        faces.iter().map(|t| (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]])).collect();
    let mut around: Vec<Vec<usize>> = vec![Vec::new(); positions.len()];
    for (f, t) in faces.iter().enumerate() {
        for &v in t {
            around[v].push(f);
        }
    }
    faces
        .iter()
        .enumerate()
        .map(|(f, t)| {
            let nf = raw[f].normalize_or_zero();
            t.map(|v| {
                let sum = around[v].iter().fold(DVec3::ZERO, |acc, &g| {
                    let c = raw[g].normalize_or_zero().dot(nf);
                    if c.abs() >= CREASE_COS {
                        acc + raw[g] * c.signum()
                    } else {
                        acc
                    }
                });
                sum.normalize_or(nf)
            })
        })
        .collect()
}

fn edge(a: (f64, f64, f64), b: (f64, f64, f64), x: f64, y: f64) -> f64 {
    (b.0 - a.0) * (y - a.1) - (b.1 - a.1) * (x - a.0)
}
