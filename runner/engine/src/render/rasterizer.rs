//! Triangle rasterization with perspective-correct barycentrics and a z-buffer.
//!
//! Camera frame: forward f = (target − eye)/|·|, right r = f × up / |·|, up' = r × f. A point p has
//! camera coordinates (x, y, z) = (⟨p − eye, r⟩, ⟨p − eye, up'⟩, ⟨p − eye, f⟩) and pixel
//! coordinates (W/2 + F x/z, H/2 − F y/z) with focal length F = (H/2)/tan(fov/2). Triangles with a
//! vertex behind the near plane are skipped. Barycentrics are interpolated as bᵢ/zᵢ and
//! renormalized (perspective correct); the nearest fragment (smallest z) wins, ties by face order.

use glam::DVec3;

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
    /// Two-sided Lambert with a light from the camera side: ambient + (1 − ambient)|⟨n, l⟩|.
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
    let ss = opts.supersample.max(1);
    let (w, h) = ((opts.width * ss) as usize, (opts.height * ss) as usize);
    let f = (camera.target - camera.eye).normalize_or_zero();
    let r = f.cross(camera.up).normalize_or_zero();
    let u = r.cross(f);
    let focal = 0.5 * h as f64 / (0.5 * camera.fov_deg.to_radians()).tan();
    let light = (-f + 0.4 * u + 0.25 * r).normalize();
    let near = 1e-6 * (camera.target - camera.eye).length().max(1e-12);
    let project = |p: DVec3| {
        let d = p - camera.eye;
        let z = d.dot(f);
        (0.5 * w as f64 + focal * d.dot(r) / z, 0.5 * h as f64 - focal * d.dot(u) / z, z)
    };
    let mut depth = vec![f64::INFINITY; w * h];
    let mut rgb =
        vec![
            [opts.background[0] as f32 / 255.0, opts.background[1] as f32 / 255.0, opts.background[2] as f32 / 255.0];
            w * h
        ];
    let mut covered = vec![false; w * h];
    for (fi, tri) in faces.iter().enumerate() {
        let pts = tri.map(|v| positions[v]);
        let pr = pts.map(project);
        if pr.iter().any(|p| !(p.2 > near) || !p.0.is_finite() || !p.1.is_finite()) {
            continue;
        }
        let n = (pts[1] - pts[0]).cross(pts[2] - pts[0]).normalize_or_zero();
        let lit = match opts.shading {
            Shading::Flat => 1.0f32,
            Shading::Lambert { ambient } => ambient + (1.0 - ambient) * n.dot(light).abs() as f32,
        };
        let area = edge(pr[0], pr[1], pr[2].0, pr[2].1);
        if area.abs() < 1e-12 {
            continue;
        }
        let xmin = pr.iter().map(|p| p.0).fold(f64::INFINITY, f64::min).floor().max(0.0) as usize;
        let xmax = (pr.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max).ceil() as i64).min(w as i64 - 1);
        let ymin = pr.iter().map(|p| p.1).fold(f64::INFINITY, f64::min).floor().max(0.0) as usize;
        let ymax = (pr.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max).ceil() as i64).min(h as i64 - 1);
        if xmax < 0 || ymax < 0 {
            continue;
        }
        for y in ymin..=ymax as usize {
            for x in xmin..=xmax as usize {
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
                let k = y * w + x;
                if z < depth[k] {
                    depth[k] = z;
                    let c = colour(fi, [q[0] / s, q[1] / s, q[2] / s]);
                    rgb[k] = c.map(|v| v * lit);
                    covered[k] = true;
                }
            }
        }
    }
    downsample(&rgb, &covered, w, opts, ss)
}

fn edge(a: (f64, f64, f64), b: (f64, f64, f64), x: f64, y: f64) -> f64 {
    (b.0 - a.0) * (y - a.1) - (b.1 - a.1) * (x - a.0)
}

fn downsample(rgb: &[[f32; 3]], covered: &[bool], w: usize, opts: &RenderOptions, ss: u32) -> Vec<u8> {
    let (ow, oh) = (opts.width as usize, opts.height as usize);
    let ss = ss as usize;
    let mut out = Vec::with_capacity(4 * ow * oh);
    for y in 0..oh {
        for x in 0..ow {
            let mut acc = [0.0f32; 3];
            let mut cov = 0usize;
            for dy in 0..ss {
                for dx in 0..ss {
                    let k = (y * ss + dy) * w + x * ss + dx;
                    for c in 0..3 {
                        acc[c] += rgb[k][c];
                    }
                    cov += covered[k] as usize;
                }
            }
            let n = (ss * ss) as f32;
            for c in acc {
                out.push((c / n * 255.0).round().clamp(0.0, 255.0) as u8);
            }
            out.push(if cov == 0 { opts.background[3] } else { 255 });
        }
    }
    out
}
