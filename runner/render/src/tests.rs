use glam::DVec3;

use super::text::TextMask;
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

fn flat(w: u32, h: u32) -> RenderOptions {
    RenderOptions { width: w, height: h, shading: Shading::Flat, supersample: 1, ..Default::default() }
}

fn square_mesh() -> Mesh {
    let (p, f) = quad();
    Mesh::new(p, f)
}

fn is(px: [u8; 4], c: [f32; 3]) -> bool {
    let e = rgba8(c);
    (0..3).all(|k| px[k].abs_diff(e[k]) <= 2)
}

/// A tangential arrow +x at the centre of a fronto-parallel square: tangent-coloured pixels lie
/// on the centre row right of the centre (up to the arrow length, 8 % of the diagonal 2√2 ≈ 0.226
/// world units ≈ 14.5 px at focal 64 px and distance 1), none left of it and none in the normal
/// colour.
#[test]
fn tangent_arrow_points_where_the_field_points() {
    let m = square_mesh();
    let a = Arrows::new(vec![DVec3::ZERO], vec![DVec3::X], vec![DVec3::Z], m.diameter());
    let cam = Camera { eye: DVec3::new(0.0, 0.0, 1.0), target: DVec3::ZERO, up: DVec3::Y, fov_deg: 90.0 };
    let img = draw_scene(&Scene::new(&m).arrows(&a), &cam, &flat(128, 128));
    let row = |x: u32| img.pixel(x, 64);
    assert!((66..76).all(|x| is(row(x), TANGENT_COLOUR)), "shaft right of the centre");
    assert!((40..62).all(|x| !is(row(x), TANGENT_COLOUR)), "nothing left of the centre");
    assert!(!is(row(84), TANGENT_COLOUR), "the arrow ends at 0.226·64 ≈ 14.5 px");
    assert_eq!(img.count_colour([217, 13, 64], 2), 0, "no normal part");
}

/// A normal arrow seen obliquely appears above the base point on screen in the normal colour only;
/// a mixed vector (1, 0, 1)/√2 shows both parts.
#[test]
fn normal_and_tangent_parts_are_distinguishable() {
    let m = square_mesh();
    let cam = Camera { eye: DVec3::new(0.0, -2.0, 2.0), target: DVec3::ZERO, up: DVec3::Z, fov_deg: 60.0 };
    let opts = flat(128, 128);
    let normal = Arrows::new(vec![DVec3::ZERO], vec![DVec3::Z], vec![DVec3::Z], m.diameter());
    let img = draw_scene(&Scene::new(&m).arrows(&normal), &cam, &opts);
    let n = rgba8(NORMAL_COLOUR);
    let t = rgba8(TANGENT_COLOUR);
    assert!(img.count_colour([n[0], n[1], n[2]], 2) > 10);
    assert_eq!(img.count_colour([t[0], t[1], t[2]], 2), 0);
    assert!((50..62).any(|y| is(img.pixel(64, y), NORMAL_COLOUR)), "normal arrow rises above the base on screen");
    assert!((66..80).all(|y| !is(img.pixel(64, y), NORMAL_COLOUR)), "not below it");
    assert!((normal.normal_fraction() - 1.0).abs() < 1e-15);
    let mixed = Arrows::new(vec![DVec3::ZERO], vec![DVec3::new(1.0, 0.0, 1.0)], vec![DVec3::Z], m.diameter());
    assert!((mixed.normal_fraction() - 0.5).abs() < 1e-15);
    let img = draw_scene(&Scene::new(&m).arrows(&mixed), &cam, &opts);
    assert!(img.count_colour([n[0], n[1], n[2]], 2) > 5 && img.count_colour([t[0], t[1], t[2]], 2) > 5);
}

/// A segment behind an opaque square is hidden; one on it is drawn.
#[test]
fn lines_are_depth_tested() {
    let m = square_mesh();
    let cam = Camera { eye: DVec3::new(0.0, 0.0, 2.0), target: DVec3::ZERO, up: DVec3::Y, fov_deg: 60.0 };
    let mut c = Canvas::new(&cam, &flat(64, 64));
    c.triangles(&m.positions, &m.faces, |_, _| [1.0, 1.0, 1.0]);
    c.segment(DVec3::new(-0.5, 0.2, -0.3), DVec3::new(0.5, 0.2, -0.3), [1.0, 0.0, 0.0], 3.0, 2e-3);
    c.segment(DVec3::new(-0.5, -0.2, 0.0), DVec3::new(0.5, -0.2, 0.0), [0.0, 0.0, 1.0], 3.0, 2e-3);
    let img = c.finish();
    assert_eq!(img.count_colour([255, 0, 0], 0), 0);
    assert!(img.count_colour([0, 0, 255], 0) > 20);
}

/// Wireframe: the square's diagonal (x = y) is drawn in the line colour, a point away from every
/// edge keeps the surface colour.
#[test]
fn wireframe_draws_the_edges() {
    let m = square_mesh();
    let cam = Camera { eye: DVec3::new(0.0, 0.0, 1.0), target: DVec3::ZERO, up: DVec3::Y, fov_deg: 90.0 };
    let w = Wireframe { colour: [0.0, 0.0, 1.0], width: 2.0 };
    let img = draw_scene(&Scene::new(&m).wireframe(w), &cam, &flat(64, 64));
    assert!(is(img.pixel(40, 23), [0.0, 0.0, 1.0]), "on the diagonal");
    assert!(is(img.pixel(45, 32), Scene::new(&m).colour), "off the edges");
}

/// A polyline around the square's centre at half its size, from the top-left corner clockwise: at
/// focal 32 px and distance 1 its bottom side y = −0.5 is pixel row 48 and its closing segment
/// (the left side x = −0.5) column 16; the centre keeps the surface colour.
#[test]
fn polylines_are_drawn_closed_over_the_surface() {
    let m = square_mesh();
    let cam = Camera { eye: DVec3::new(0.0, 0.0, 1.0), target: DVec3::ZERO, up: DVec3::Y, fov_deg: 90.0 };
    let square = [(-0.5, 0.5), (0.5, 0.5), (0.5, -0.5), (-0.5, -0.5)];
    let mut curve = Polyline::new(square.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect(), [1.0, 0.0, 0.0]);
    let open = draw_scene(&Scene::new(&m).curves(std::slice::from_ref(&curve)), &cam, &flat(64, 64));
    assert!(is(open.pixel(32, 48), [1.0, 0.0, 0.0]), "bottom side");
    assert!(!is(open.pixel(16, 32), [1.0, 0.0, 0.0]), "open: no closing segment");
    curve.closed = true;
    let closed = draw_scene(&Scene::new(&m).curves(std::slice::from_ref(&curve)), &cam, &flat(64, 64));
    assert!(is(closed.pixel(16, 32), [1.0, 0.0, 0.0]), "closed: left side");
    assert!(is(closed.pixel(32, 32), Scene::new(&m).colour), "centre untouched");
}

#[test]
fn range_labels_are_compact() {
    assert_eq!(range_label(3.5), "3.5");
    assert_eq!(range_label(-1.25), "-1.25");
    assert_eq!(range_label(0.0), "0");
    assert_eq!(range_label(1234.5678), "1235");
    assert_eq!(range_label(0.012345), "0.01235");
    assert_eq!(range_label(1.2345e-5), "1.234e-5");
    assert_eq!(range_label(-2.5e7), "-2.5e7");
}

/// The colour bar runs from the map's top colour (upper range end) to its bottom colour; its
/// labels are the range ends and the nice values between them (step 1 for a span of 4.75 on a
/// 253-pixel bar: room for 6; −1 is left out, its label would touch the lower end's), each drawn
/// as text (dark pixels) beside a tick mark at the row where the gradient has that value's colour.
#[test]
fn colour_bar_shows_the_range() {
    let f = ScalarField::new(Values::Vertex(vec![-1.25, 0.0, 3.5]), ColourMap::Viridis, "u");
    assert_eq!(f.range, (-1.25, 3.5));
    let b = colour_bar(&f, 300, [255, 255, 255, 255]);
    let (x0, y0, x1, y1) = b.bar;
    assert!(is(b.image.pixel(x0 + 2, y0), viridis(1.0)) && is(b.image.pixel(x0 + 2, y1 - 1), viridis(0.0)));
    let texts: Vec<&str> = b.labels.iter().map(|l| l.0.as_str()).collect();
    assert_eq!(texts, ["u", "3.5", "3", "2", "1", "0", "-1.25"]);
    for (s, x, y) in &b.labels[1..] {
        let m = text_mask(s, 14);
        let dark = (0..m.height)
            .flat_map(|dy| (0..m.width).map(move |dx| (dx, dy)))
            .filter(|&(dx, dy)| b.image.pixel((*x + dx as i64) as u32, (*y + dy as i64) as u32)[0] < 128)
            .count();
        // Coverage > 155 of ink 20 over white gives at most 255 − 155·235/255 ≈ 112 < 128.
        let ink = m.coverage.iter().filter(|&&c| c > 155).count();
        // ("1" at 14 px has only 5 fully covered pixels.)
        assert!(ink >= 5 && dark >= ink, "label {s}: {dark} dark pixels, mask has {ink}");
        // The tick mark's row (the label's middle) has the value's colour in the gradient: the
        // row is rounded, so compare with the colours of the two neighbouring values' rows too.
        let v: f64 = s.parse().unwrap();
        let tick = (*y + 8) as u32;
        assert!(b.image.pixel(x1 + 1, tick)[0] < 64, "label {s}: tick mark at row {tick}");
        let t = |row: u32| 1.0 - (row - y0) as f64 / (y1 - 1 - y0) as f64;
        let want = (v + 1.25) / 4.75;
        assert!((t(tick) - want).abs() <= 0.5 / (y1 - 1 - y0) as f64 + 1e-12, "label {s}: row {tick}");
        assert!(is(b.image.pixel(x0 + 2, tick), viridis(t(tick))), "label {s}");
    }
    assert_eq!(nice_ticks(-1.25, 3.5, 6), [-1.0, 0.0, 1.0, 2.0, 3.0]);
    assert_eq!(nice_ticks(0.0, 1.0, 4), [0.25, 0.5, 0.75]);
    assert_eq!(nice_ticks(-2e-5, 3e-5, 5), [-1e-5, 0.0, 1e-5, 2e-5]);
    assert!(nice_ticks(1.0, 1.0, 5).is_empty() && nice_ticks(0.0, f64::NAN, 5).is_empty());
    let d = ScalarField::new(Values::Face(vec![-0.5, 2.0]), ColourMap::Diverging, "φ");
    assert_eq!(d.range, (-2.0, 2.0), "diverging maps are symmetric about 0");
}

/// Same input, same bytes; a transparent background stays transparent outside the surface.
#[test]
fn figures_are_deterministic_and_can_be_transparent() {
    let m = square_mesh();
    let s = ScalarField::new(Values::Vertex(vec![0.0, 1.0, 2.0, 3.0]), ColourMap::Viridis, "x");
    let a = Arrows::at_vertices(&m, &[DVec3::X, DVec3::Y, DVec3::Z, DVec3::ONE]);
    let opts = RenderOptions { width: 96, height: 96, background: [0, 0, 0, 0], ..Default::default() };
    let views = [View::new(30.0, 40.0, "front"), View::new(120.0, 20.0, "side")];
    let scene = Scene::new(&m).scalar(&s).arrows(&a).wireframe(Wireframe::default());
    let one = multi_view(&scene, &views, &opts, Some("title"));
    let two = multi_view(&scene, &views, &opts, Some("title"));
    assert_eq!(one, two);
    // Panels cropped to the square's pixels with a 96/25-pixel margin, each cell as wide as the
    // widest panel or its lettered caption.
    let cw = views
        .iter()
        .enumerate()
        .map(|(k, v)| {
            let panel = draw_scene(&scene, &v.camera(&m.positions), &opts).crop_to_content([0, 0, 0, 0], 3);
            panel.width.max(text_mask(&format!("({}) {}", ["a", "b"][k], v.caption), 16).width + 8)
        })
        .max()
        .unwrap();
    assert_eq!(one.width, 8 + 2 * (cw + 8) + BAR_WIDTH + 8);
    assert_eq!(one.pixel(0, 0)[3], 0, "transparent corner");
    let img = Image::new(10, 8, [255; 4]);
    let mut dot = img.clone();
    dot.fill_rect(4, 3, 2, 1, [0, 0, 0, 255]);
    assert_eq!(dot.crop_to_content([255; 4], 1), dot.crop(3, 2, 4, 3));
    assert_eq!(img.crop_to_content([255; 4], 1), Image::new(1, 1, [255; 4]), "nothing to crop to");
    let panel = draw_scene(&scene, &views[0].camera(&m.positions), &opts);
    assert_eq!(panel.pixel(48, 48)[3], 255, "opaque surface");
}

/// A title wider than its panels widens the image and is drawn whole: every column of its text
/// mask lands inside the image with the margin kept (centred over narrower panels, it would be
/// cut off at both sides, e.g. CI's Fig. 2.1).
#[test]
fn a_long_title_widens_the_figure() {
    let panel = Panel { image: Image::new(60, 40, [255, 255, 255, 255]), caption: String::new() };
    let title = "Figure 2.1: distance circles, Dijkstra vs geodesic flow";
    let img = compose(std::slice::from_ref(&panel), 1, Some(title), None, [255, 255, 255, 255]);
    let mask = text_mask(title, 20);
    assert_eq!(img.width, mask.width + 16);
    let dark_columns: Vec<u32> =
        (0..img.width).filter(|&x| (0..mask.height + 8).any(|y| img.pixel(x, y)[0] < 128)).collect();
    let (first, last) = (dark_columns[0], *dark_columns.last().unwrap());
    assert!(first >= 8 && last < img.width - 8 && last - first + 1 >= mask.width * 9 / 10, "{first}..{last}");
    // Long captions widen their cells: two 60-pixel panels with 300-pixel captions stay apart.
    let wide = |c: &str| Panel { image: Image::new(60, 40, [255, 255, 255, 255]), caption: c.to_string() };
    let captions = ["behind the corner (1, 1, 1): the wave", "blue 1, orange 2, red 3 layers"];
    let img = compose(&[wide(captions[0]), wide(captions[1])], 2, None, None, [255, 255, 255, 255]);
    let lettered = [format!("(a) {}", captions[0]), format!("(b) {}", captions[1])];
    let widest = lettered.iter().map(|c| text_mask(c, 16).width).max().unwrap();
    assert_eq!(img.width, 8 + 2 * (widest + 8 + 8));
    let middle = 8 + widest + 8 + 4; // the gap between the two cells
    assert!((0..img.height).all(|y| img.pixel(middle, y)[0] > 200), "captions touch at x = {middle}");
}

/// Three reflections in the planes x = y, y = z and x = 0 generate the 48-element symmetry group
/// of the cube; the coordinate reflections generate 8 elements. Copies of the triangle
/// (e₁, e₂, e₃) under those 8 form the octahedron, every face oriented outward.
#[test]
fn symmetry_groups_and_copies() {
    let cube = generate_group(
        &[reflection(DVec3::new(1.0, -1.0, 0.0)), reflection(DVec3::new(0.0, 1.0, -1.0)), reflection(DVec3::X)],
        100,
    )
    .unwrap();
    assert_eq!(cube.len(), 48);
    let octants = generate_group(&[reflection(DVec3::X), reflection(DVec3::Y), reflection(DVec3::Z)], 100).unwrap();
    assert_eq!(octants.len(), 8);
    let t = Mesh::new(vec![DVec3::X, DVec3::Y, DVec3::Z], vec![[0, 1, 2]]);
    let oct = t.replicate(&octants);
    assert_eq!(oct.faces.len(), 8);
    for (n, c) in oct.face_normals().iter().zip(oct.centroids()) {
        assert!((n.dot(c.normalize()) - 1.0).abs() < 1e-12, "outward unit normal {n}");
    }
    let v = replicate_vectors(&[DVec3::new(1.0, 2.0, 3.0)], &octants);
    assert!(v.iter().zip(&octants).all(|(v, g)| *v == *g * DVec3::new(1.0, 2.0, 3.0)));
    assert!(matches!(generate_group(&[glam::DMat3::from_rotation_z(1.0)], 50), Err(SymmetryError::TooLarge(50))));
    assert!(matches!(
        generate_group(&[glam::DMat3::from_diagonal(DVec3::splat(2.0))], 50),
        Err(SymmetryError::NotOrthogonal(0))
    ));
}

/// A Crouzeix–Raviart surface from edge-midpoint images: the midpoints of a triangle give back its
/// corners exactly; two triangles sharing a midpoint (one twisted about it) touch only there.
#[test]
fn non_conforming_triangles_meet_at_midpoints() {
    let v = [DVec3::new(0.0, 0.0, 0.0), DVec3::new(2.0, 0.0, 0.0), DVec3::new(0.0, 2.0, 0.0)];
    let mid = |a: DVec3, b: DVec3| 0.5 * (a + b);
    let m0 = [mid(v[1], v[2]), mid(v[2], v[0]), mid(v[0], v[1])];
    let cr = Mesh::crouzeix_raviart(&[m0]);
    assert_eq!(cr.positions, v.to_vec());
    let twist = glam::DMat3::from_rotation_x(0.7);
    let shared = m0[0];
    let m1 = [
        shared,
        shared + twist * (DVec3::new(2.0, 2.0, 0.0) - shared),
        shared + twist * (DVec3::new(1.0, 2.0, 0.0) - shared),
    ];
    let cr = Mesh::crouzeix_raviart(&[m0, m1]);
    assert_eq!(cr.positions.len(), 6);
    let on_edge = |t: usize| {
        let p = &cr.positions[3 * t..3 * t + 3];
        (0..3).any(|i| (mid(p[(i + 1) % 3], p[(i + 2) % 3]) - shared).length() < 1e-12)
    };
    assert!(on_edge(0) && on_edge(1));
}

/// Area (px²) and vertical extent (top, bottom in px, y down from the baseline) of the outline
/// of `c` at `size` px, from the font's curves flattened into 32 chords each (shoelace formula):
/// an independent measure of what the glyph's ink must be.
fn outline_measure(c: char, size: f32) -> (f64, f64, f64) {
    use ab_glyph::{Font, OutlineCurve, PxScale, ScaleFont};
    let f = crate::text::font();
    let scaled = f.as_scaled(PxScale::from(size));
    let (sx, sy) = (scaled.h_scale_factor() as f64, scaled.v_scale_factor() as f64);
    let outline = f.outline(f.glyph_id(c)).expect("glyph has an outline");
    let (mut area, mut top, mut bottom) = (0.0, f64::INFINITY, f64::NEG_INFINITY);
    for curve in &outline.curves {
        let at = |t: f64| -> (f64, f64) {
            let lerp = |a: ab_glyph::Point, b: ab_glyph::Point, t: f64| {
                (a.x as f64 + t * (b.x - a.x) as f64, a.y as f64 + t * (b.y - a.y) as f64)
            };
            let p = match *curve {
                OutlineCurve::Line(a, b) => lerp(a, b, t),
                OutlineCurve::Quad(a, b, c) => {
                    let (u, v) = (lerp(a, b, t), lerp(b, c, t));
                    (u.0 + t * (v.0 - u.0), u.1 + t * (v.1 - u.1))
                }
                OutlineCurve::Cubic(a, b, c, d) => {
                    let (u, v, w) = (lerp(a, b, t), lerp(b, c, t), lerp(c, d, t));
                    let (p, q) = (
                        (u.0 + t * (v.0 - u.0), u.1 + t * (v.1 - u.1)),
                        (v.0 + t * (w.0 - v.0), v.1 + t * (w.1 - v.1)),
                    );
                    (p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1))
                }
            };
            (p.0 * sx, -p.1 * sy)
        };
        for k in 0..32 {
            let (a, b) = (at(k as f64 / 32.0), at((k + 1) as f64 / 32.0));
            area += 0.5 * (a.0 * b.1 - b.0 * a.1);
            (top, bottom) = (top.min(a.1), bottom.max(a.1));
        }
    }
    (area.abs(), top, bottom)
}

/// Rows and total coverage (px²) of a mask's ink: (first row, last row + 1, Σ coverage / 255).
fn ink(m: &TextMask) -> (u32, u32, f64) {
    let row_has = |y: u32| (0..m.width).any(|x| m.coverage[(y * m.width + x) as usize] > 0);
    let rows: Vec<u32> = (0..m.height).filter(|&y| row_has(y)).collect();
    let sum = m.coverage.iter().map(|&c| c as f64 / 255.0).sum();
    (rows[0], rows[rows.len() - 1] + 1, sum)
}

/// The mask's outermost rows and columns are empty: nothing was cut at its edges.
fn margins_empty(m: &TextMask) -> bool {
    let at = |x: u32, y: u32| m.coverage[(y * m.width + x) as usize];
    (0..m.width).all(|x| at(x, 0) == 0 && at(x, m.height - 1) == 0)
        && (0..m.height).all(|y| at(0, y) == 0 && at(m.width - 1, y) == 0)
}

/// Every glyph is drawn whole: for each letter of "Fig. λ ∇ Ĥ gÅ" (capitals, accents above the
/// cap height, the dot of i, descenders) the ink's top and bottom rows are the outline's extent
/// (to the pixel the extent falls in, ±1 for antialiased fringes that round to 0) and its
/// coverage is the outline's area within 1 % (ab_glyph accumulates exact area coverage; the
/// 8-bit rounding and the 32-chord flattening are far below that). The whole string's ink is the
/// sum of its glyphs' areas, with empty margins.
#[test]
fn glyphs_are_drawn_whole() {
    let size = 48;
    let text = "Fig. λ ∇ Ĥ gÅ";
    let mut total = 0.0;
    for c in text.chars().filter(|c| !c.is_whitespace()) {
        let m = text_mask(&c.to_string(), size);
        let (first, last, covered) = ink(&m);
        let (area, top, bottom) = outline_measure(c, size as f32);
        let (t, b) = (first as f64 - m.baseline as f64, last as f64 - m.baseline as f64);
        assert!(margins_empty(&m), "{c}: ink on the mask's edge");
        assert!((t - top.floor()).abs() <= 1.0, "{c}: ink starts at row {t}, outline top {top:.2}");
        assert!((b - bottom.ceil()).abs() <= 1.0, "{c}: ink ends at row {b}, outline bottom {bottom:.2}");
        assert!((covered - area).abs() <= 0.01 * area, "{c}: ink {covered:.1} px², outline {area:.1} px²");
        total += area;
    }
    let m = text_mask(text, size);
    let (_, _, covered) = ink(&m);
    assert!(margins_empty(&m));
    assert!((covered - total).abs() <= 0.01 * total, "string ink {covered:.1} px², glyphs {total:.1} px²");
}

/// Scripts: `_{…}`/`_x` and `^{…}`/`^x` set 70 % glyphs (area 0.49 of the full-size ink)
/// below / above the baseline; `\lambda` is λ; escapes give the characters themselves.
#[test]
fn markup_sets_scripts_and_symbols() {
    let size = 40;
    assert_eq!(text_mask("\\lambda_{392}", size), text_mask("λ_{392}", size));
    assert_eq!(text_mask("x_0", size), text_mask("x_{0}", size));
    let area = |s: &str| ink(&text_mask(s, size)).2;
    let escaped = area("a") + area("_") + area("b");
    assert!((area("a\\_b") - escaped).abs() <= 0.01 * escaped, "an escaped _ is an underscore");
    let script = area("x_0") - area("x");
    assert!((script - 0.49 * area("0")).abs() <= 0.02 * area("0"), "subscript ink {script:.1}");
    let script = area("h^2") - area("h");
    assert!((script - 0.49 * area("2")).abs() <= 0.02 * area("2"), "superscript ink {script:.1}");
    // The subscript's bottom lies 0.18 size below the baseline (the 0's overshoot aside); the
    // superscript's top lies above the h's ascender.
    let m = text_mask("x_0", size);
    let below = ink(&m).1 as f64 - m.baseline as f64;
    assert!((below - 0.18 * size as f64).abs() <= 2.0, "subscript bottom {below} px below the baseline");
    let (h, h2) = (text_mask("h", size), text_mask("h^2", size));
    let top = |m: &TextMask| m.baseline as f64 - ink(m).0 as f64;
    assert!(top(&h2) > top(&h) + 2.0, "superscript top {} vs h {}", top(&h2), top(&h));
}

/// Integer data get a discrete key: one swatch per integer of the range, from the top, each in
/// the colour map's colour of that integer, labelled with it.
#[test]
fn discrete_key_has_one_swatch_per_integer() {
    let f = ScalarField::new(Values::Face(Vec::new()), ColourMap::Viridis, "layers").with_range(0.0, 3.0).discrete();
    let b = colour_bar(&f, 300, [255, 255, 255, 255]);
    let texts: Vec<&str> = b.labels.iter().map(|l| l.0.as_str()).collect();
    assert_eq!(texts, ["layers", "3", "2", "1", "0"]);
    let (x0, y0, _, y1) = b.bar;
    let step = (y1 - y0) / 4;
    for (i, v) in [3.0, 2.0, 1.0, 0.0].into_iter().enumerate() {
        let y = y0 + i as u32 * step + step / 4;
        assert!(is(b.image.pixel(x0 + 2, y), viridis(v / 3.0)), "swatch of {v} at row {y}");
    }
}

/// `quantize` is `round().clamp(0, 255)` (half away from zero) on every value the compositor
/// feeds it: each k/4096 step of [−1, 257) and the halves and their float neighbours.
#[test]
fn quantize_rounds_as_the_library_does() {
    let reference = |v: f32| v.round().clamp(0.0, 255.0) as u8;
    let mut values: Vec<f32> = (-4096..257 * 4096).map(|k| k as f32 / 4096.0).collect();
    for i in 0..256 {
        let half = i as f32 + 0.5;
        values.extend([half, f32::from_bits(half.to_bits() - 1), f32::from_bits(half.to_bits() + 1)]);
    }
    values.extend([f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -0.0]);
    for v in values {
        assert_eq!(super::image::quantize(v), reference(v), "{v:e}");
    }
}

/// Cropping finds the bounding box of the non-background pixels in one pass, margin included
/// and clipped at the image's sides; a blank image crops to one pixel.
#[test]
fn crop_to_content_keeps_the_object_and_its_margin() {
    let bg = [255, 255, 255, 255];
    let mut img = Image::new(50, 40, bg);
    img.fill_rect(10, 5, 7, 3, [0, 0, 0, 255]);
    img.fill_rect(30, 20, 1, 1, [0, 0, 0, 255]);
    let c = img.crop_to_content(bg, 2);
    assert_eq!((c.width, c.height), (31 - 10 + 4, 21 - 5 + 4));
    assert_eq!(c.pixel(2, 2), [0, 0, 0, 255]);
    let c = img.crop_to_content(bg, 12);
    assert_eq!((c.width, c.height), (43, 33), "clipped at the left and top");
    assert_eq!(Image::new(5, 5, bg).crop_to_content(bg, 3), Image::new(1, 1, bg));
    // Drawing a half-transparent, an opaque and a transparent pixel: blended, copied, skipped.
    let mut dst = Image::new(3, 1, [0, 0, 255, 255]);
    let src = Image { width: 3, height: 1, rgba: vec![255, 0, 0, 128, 0, 255, 0, 255, 9, 9, 9, 0] };
    dst.draw(&src, 0, 0);
    let mut want = Image::new(1, 1, [0, 0, 255, 255]);
    want.blend(0, 0, [255, 0, 0, 255], 128.0 / 255.0);
    assert_eq!(dst.pixel(0, 0), want.pixel(0, 0));
    assert_eq!((dst.pixel(1, 0), dst.pixel(2, 0)), ([0, 255, 0, 255], [0, 0, 255, 255]));
}

/// `text_boxes` reports the title, the lettered captions and the colour bar's labels of a
/// composed figure where their ink is: each box has inked pixels on its border rows and columns,
/// the boxes are disjoint and inside the image.
#[test]
fn composed_texts_are_reported_where_they_are_drawn() {
    let bg = [255, 255, 255, 255];
    let panel = |c: &str| Panel { image: Image::new(200, 150, [200, 210, 220, 255]), caption: c.into() };
    let field = ScalarField::new(Values::Vertex(vec![0.0, 1.0]), ColourMap::Viridis, "u");
    let (img, boxes) =
        text_boxes(|| compose(&[panel("left λ_1"), panel("right")], 2, Some("Fig. 1: two"), Some(&field), bg));
    let texts: Vec<&str> = boxes.iter().map(|b| b.text.as_str()).collect();
    assert_eq!(&texts[..3], ["Fig. 1: two", "(a) left λ_1", "(b) right"]);
    assert!(texts.contains(&"u") && texts.contains(&"0") && texts.contains(&"1"), "{texts:?}");
    for (i, b) in boxes.iter().enumerate() {
        assert!(b.inside(img.width, img.height), "{b:?}");
        assert!(boxes[i + 1..].iter().all(|c| !b.overlaps(c)), "{b:?} overlaps");
        let dark = |x: i64, y: i64| img.pixel(x as u32, y as u32) != bg;
        let (x1, y1) = (b.x + b.width as i64 - 1, b.y + b.height as i64 - 1);
        assert!((b.x..=x1).any(|x| dark(x, b.y)) && (b.x..=x1).any(|x| dark(x, y1)), "{b:?} rows");
        assert!((b.y..=y1).any(|y| dark(b.x, y)) && (b.y..=y1).any(|y| dark(x1, y)), "{b:?} columns");
    }
    // Outside `text_boxes` nothing is recorded.
    assert_eq!(text_boxes(|| ()).1, Vec::new());
}
