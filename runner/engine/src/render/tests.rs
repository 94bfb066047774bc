use glam::DVec3;

use super::*;

fn quad() -> (Vec<DVec3>, Vec<[usize; 3]>) {
    let p = vec![
        DVec3::new(-1.0, -1.0, 0.0),
        DVec3::new(1.0, -1.0, 0.0),
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(-1.0, 1.0, 0.0),
    ];
    (p, vec![[0, 1, 2], [0, 2, 3]])
}

/// A unit-distance camera with a 90° field of view sees the square [−1, 1]² at distance 1 as
/// exactly the full image: every pixel covered, colours exact with flat shading.
#[test]
fn square_fills_the_view_exactly() {
    let (p, f) = quad();
    let cam = Camera { eye: DVec3::new(0.0, 0.0, 1.0), target: DVec3::ZERO, up: DVec3::Y, fov_deg: 90.0 };
    let opts = RenderOptions { width: 16, height: 16, shading: Shading::Flat, supersample: 1, ..Default::default() };
    let img = render(&p, &f, &cam, &opts, |_, _| [1.0, 0.0, 0.0]);
    assert!(img.chunks(4).all(|px| px == [255, 0, 0, 255]));
}

/// Perspective-correct barycentrics reproduce an affine function on the surface: colouring by
/// the x coordinate (via per-vertex colours) gives pixel values linear in the projected x for a
/// fronto-parallel square.
#[test]
fn vertex_colours_interpolate_linearly() {
    let (p, f) = quad();
    let cols: Vec<[f32; 3]> = p.iter().map(|q| [0.5 * (q.x as f32 + 1.0), 0.0, 0.0]).collect();
    let cam = Camera { eye: DVec3::new(0.0, 0.0, 1.0), target: DVec3::ZERO, up: DVec3::Y, fov_deg: 90.0 };
    let opts = RenderOptions { width: 32, height: 8, shading: Shading::Flat, supersample: 1, ..Default::default() };
    let img = render(&p, &f, &cam, &opts, vertex_colours(&f, &cols));
    // Horizontal fov is 90°·(aspect) in pixel terms: focal = 4 px, so x_world = (px − 16)/4 …
    // only the central 8 pixels see the square: pixel x centre (i + 0.5) ↦ x = (i + 0.5 − 16)/4.
    for i in 12..20 {
        let x = (i as f64 + 0.5 - 16.0) / 4.0;
        let expected = (0.5 * (x + 1.0) * 255.0).round() as i32;
        let got = img[4 * (4 * 32 + i)] as i32;
        assert!((got - expected).abs() <= 1, "pixel {i}: {got} vs {expected}");
    }
}

/// The z-buffer keeps the nearer of two overlapping triangles regardless of drawing order.
#[test]
fn z_buffer_keeps_the_nearest_face() {
    let mut p = quad().0;
    p.extend(quad().0.iter().map(|q| *q + DVec3::new(0.0, 0.0, 0.5)));
    let cam = Camera { eye: DVec3::new(0.0, 0.0, 3.0), target: DVec3::ZERO, up: DVec3::Y, fov_deg: 30.0 };
    let opts = RenderOptions { width: 8, height: 8, shading: Shading::Flat, supersample: 1, ..Default::default() };
    for faces in [vec![[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]], vec![[4, 5, 6], [4, 6, 7], [0, 1, 2], [0, 2, 3]]] {
        let img =
            render(
                &p,
                &faces,
                &cam,
                &opts,
                |f, _| if f_is_front(&faces, f) { [0.0, 1.0, 0.0] } else { [1.0, 0.0, 0.0] },
            );
        assert_eq!(&img[4 * (4 * 8 + 4)..4 * (4 * 8 + 4) + 4], &[0, 255, 0, 255]);
    }
}

fn f_is_front(faces: &[[usize; 3]], f: usize) -> bool {
    faces[f][0] >= 4
}
