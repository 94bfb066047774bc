//! The report's mesh viewers in a real browser. A Costa portion (gallery kind) writes `modes.ply`
//! (six eigenvectors φ_k and their variations φ_k·N) and `surface.obj`/`.ply`; the point folder
//! also gets a truncated PLY, a garbage OBJ and a 320 000-face grid. `polycmc report` must embed
//! every mesh with the file's vertex and face counts (read here independently from the headers),
//! report the two corrupt files as errors in the page, and show the grid decimated with a link.
//! Headless Chromium (SwiftShader WebGL) then loads the page with `?selftest`: no console message,
//! every good viewer drew non-background pixels with the file's counts, switching the colouring
//! scalar and moving the mode animation change the pixels; each viewer's canvas is written as a
//! PNG screenshot, and the whole page once. Without Chromium the browser part says SKIPPED (and
//! fails if POLYCMC_REQUIRE_BROWSER is set).

mod common;

use std::collections::BTreeMap;
use std::io::Write;
use std::path::PathBuf;

use common::{chromium, polycmc, run_chromium, OutputText, Sandbox};

/// Software WebGL for the viewers.
const SWIFTSHADER: &[&str] = &["--use-angle=swiftshader", "--enable-unsafe-swiftshader"];

const COSTA: &str = r#"
name = "viewer_costa"
kind = "gallery"
description = "Costa portion for the viewer test"

[params]
surface = "costa"
operator = "normal"
modes = 6
sigma = -5.0
reference_rings = 8
cutoff = 0.05
resolution = 8
export_modes = true
export_mesh = true
"#;

/// (vertices, faces) from a PLY header, independent of the engine's reader.
fn ply_counts(bytes: &[u8]) -> (usize, usize) {
    let end = bytes.windows(11).position(|w| w == b"end_header\n").unwrap();
    let header = std::str::from_utf8(&bytes[..end]).unwrap();
    let count = |el: &str| {
        header.lines().find_map(|l| l.strip_prefix(&format!("element {el} "))).unwrap().trim().parse().unwrap()
    };
    (count("vertex"), count("face"))
}

/// (vertices, faces) of an OBJ by its `v` and `f` lines.
fn obj_counts(text: &str) -> (usize, usize) {
    let n = |p: &str| text.lines().filter(|l| l.starts_with(p)).count();
    (n("v "), n("f "))
}

/// An n×n grid of the unit square with a bump, 2n² triangles, as OBJ text.
fn grid_obj(n: usize) -> String {
    let mut s = String::new();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (i as f64 / n as f64, j as f64 / n as f64);
            s.push_str(&format!("v {x} {y} {}\n", 0.2 * (6.0 * x).sin() * (4.0 * y).cos()));
        }
    }
    let v = |i: usize, j: usize| j * (n + 1) + i + 1;
    for j in 0..n {
        for i in 0..n {
            s.push_str(&format!(
                "f {} {} {}\nf {} {} {}\n",
                v(i, j),
                v(i + 1, j),
                v(i + 1, j + 1),
                v(i, j),
                v(i + 1, j + 1),
                v(i, j + 1)
            ));
        }
    }
    s
}

/// The attributes of every `<div class="viewer" …>` opening tag of `html`, in page order.
fn viewer_tags(html: &str) -> Vec<BTreeMap<String, String>> {
    html.split("<div class=\"viewer\"")
        .skip(1)
        .map(|rest| {
            let tag = &rest[..rest.find('>').unwrap()];
            let mut attrs = BTreeMap::new();
            for part in tag.split("\" ") {
                if let Some((k, v)) = part.trim().split_once("=\"") {
                    attrs.insert(k.to_string(), v.trim_end_matches('"').to_string());
                }
            }
            attrs
        })
        .collect()
}

fn decode_base64(s: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        _ => 63,
    };
    let b: Vec<u8> = s.bytes().filter(|&c| c != b'=').map(value).collect();
    b.chunks(4)
        .flat_map(|c| {
            let n = c.iter().enumerate().fold(0u32, |n, (i, &x)| n | (x as u32) << (18 - 6 * i));
            let bytes = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
            bytes[..c.len() - 1].to_vec()
        })
        .collect()
}

#[test]
fn mesh_viewers_draw_every_mesh_and_report_corrupt_ones() {
    let sb = Sandbox::new("viewer");
    let exp = sb.write("exp/costa.toml", COSTA);
    let out = sb.path("out");
    let run = polycmc(&["run", exp.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(run.status.success(), "{}", run.stderr_text());
    let dir = out.join("viewer_costa");
    let folder = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.is_dir() && !p.file_name().unwrap().to_string_lossy().starts_with('.'))
        .unwrap();
    let modes = std::fs::read(folder.join("modes.ply")).unwrap();
    std::fs::write(folder.join("broken.ply"), &modes[..modes.len() * 2 / 3]).unwrap();
    std::fs::write(folder.join("junk.obj"), "v 0 0 0\nv 1 0 0\nf 1 2 7\n").unwrap();
    std::fs::write(folder.join("grid.obj"), grid_obj(400)).unwrap();
    let report = polycmc(&["report", exp.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(report.status.success(), "{}", report.stderr_text());
    let page = dir.join("index.html");
    let html = std::fs::read_to_string(&page).unwrap();

    // File level: one viewer per mesh artefact (surface.obj + surface.ply are one), in file-name order.
    let tags = viewer_tags(&html);
    let names: Vec<&str> =
        html.split("<div class=\"viewer-title\">").skip(1).map(|s| s.split(' ').next().unwrap()).collect();
    let stem = folder.file_name().unwrap().to_string_lossy().into_owned();
    let expected: Vec<String> = ["broken.ply", "grid.obj", "junk.obj", "modes.ply", "surface.ply"]
        .iter()
        .map(|f| format!("{stem}/{f}"))
        .collect();
    assert_eq!(names, expected);
    assert_eq!(
        tags.iter().map(|t| t["data-state"].as_str()).collect::<Vec<_>>(),
        ["error", "pending", "error", "pending", "pending"]
    );
    for bad in ["broken.ply", "junk.obj"] {
        assert!(html.contains(&format!("cannot show {stem}/{bad}: ")), "{bad}'s error is shown");
    }
    let (mv, mf) = ply_counts(&modes);
    let (sv, sf) = obj_counts(&std::fs::read_to_string(folder.join("surface.obj")).unwrap());
    assert_eq!(ply_counts(&std::fs::read(folder.join("surface.ply")).unwrap()), (sv, sf));
    let (gv, gf) = obj_counts(&grid_obj(400));
    assert_eq!((gv, gf), (401 * 401, 320_000));
    for (k, (v, f)) in [(1, (gv, gf)), (3, (mv, mf)), (4, (sv, sf))] {
        assert_eq!(tags[k]["data-file-vertices"], v.to_string(), "{}", names[k]);
        assert_eq!(tags[k]["data-file-faces"], f.to_string(), "{}", names[k]);
    }
    assert!(html.contains("shown decimated to") && html.contains(&format!("href=\"{stem}/grid.obj\"")));
    // The rest of the page is intact after the corrupt meshes.
    for needle in ["<h2>Tables</h2>", "<h2>Provenance</h2>", "spectrum.csv"] {
        assert!(html.contains(needle), "page lacks {needle}");
    }
    let size = html.len();
    let _ = writeln!(std::io::stderr(), "viewer page: {size} bytes");

    let Some(exe) = chromium() else {
        assert!(
            std::env::var_os("POLYCMC_REQUIRE_BROWSER").is_none(),
            "POLYCMC_REQUIRE_BROWSER is set but no chromium at /usr/bin/chromium (or $POLYCMC_CHROMIUM)"
        );
        let _ = writeln!(
            std::io::stderr(),
            "SKIPPED: browser checks of the mesh viewers (no /usr/bin/chromium; .ci/install-chromium installs it)"
        );
        return;
    };
    let url = format!("file://{}?selftest", page.display()).replace(' ', "%20");
    let (dom, log) = run_chromium(
        &exe,
        SWIFTSHADER,
        &sb.path("profile"),
        &["--virtual-time-budget=30000".into(), "--window-size=1280,1000".into(), "--dump-dom".into(), url],
    );
    // SwiftShader's own performance notes ("GL Driver Message (OpenGL, Performance, …): GPU stall
    // due to ReadPixels", for every frame copied out of WebGL) are the software GL's, not the
    // page's; every other console message fails the test.
    let console: Vec<&str> = log
        .lines()
        .filter(|l| l.contains(":CONSOLE") && !l.contains("GL Driver Message (OpenGL, Performance"))
        .collect();
    assert!(console.is_empty(), "console messages {console:?}");
    assert!(dom.contains("data-viewers-checked=\"3\""), "the self-test ran over the 3 readable meshes");
    let drawn = viewer_tags(&dom);
    assert_eq!(drawn.len(), 5);
    let shots = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    for (k, t) in drawn.iter().enumerate() {
        let name = names[k];
        if tags[k]["data-state"] == "error" {
            assert_eq!(t["data-state"], "error", "{name}");
            continue;
        }
        assert_eq!(t["data-state"], "drawn", "{name}: {t:?}");
        let nonbg: usize = t["data-pixels-nonbg"].parse().unwrap();
        // The camera frames the bounding sphere: a surface covers a good part of 640×480.
        assert!(nonbg > 640 * 480 / 20, "{name}: only {nonbg} non-background pixels");
        if k == 1 {
            let f: usize = t["data-faces"].parse().unwrap();
            assert!(f <= 200_000 && f > 20_000, "{name}: decimated to {f} faces");
        } else {
            assert_eq!(t["data-vertices"], tags[k]["data-file-vertices"], "{name}");
            assert_eq!(t["data-faces"], tags[k]["data-file-faces"], "{name}");
        }
        let png = decode_base64(t["data-screenshot"].strip_prefix("data:image/png;base64,").unwrap());
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let file = shots.join(format!("viewer-{k}.png"));
        std::fs::write(&file, &png).unwrap();
        let _ = writeln!(std::io::stderr(), "viewer screenshot: {} ({name}, {nonbg} pixels drawn)", file.display());
    }
    // modes.ply: six scalars φ_k, six vectors φ_k·N.
    assert_eq!(drawn[3]["data-scalar-switch"], "changed", "colouring by φ_1 instead of φ_0 changes the picture");
    assert_eq!(drawn[3]["data-animation"], "changed", "x ± t·φ N at two phases differ");
    let png = decode_base64(drawn[3]["data-screenshot-animated"].strip_prefix("data:image/png;base64,").unwrap());
    std::fs::write(shots.join("viewer-3-animated.png"), png).unwrap();

    let shot = shots.join("viewer-page.png");
    let _ = std::fs::remove_file(&shot);
    run_chromium(
        &exe,
        SWIFTSHADER,
        &sb.path("profile-shot"),
        &[
            "--virtual-time-budget=20000".into(),
            "--window-size=1280,2600".into(),
            "--hide-scrollbars".into(),
            format!("--screenshot={}", shot.display()),
            format!("file://{}#viewer-3", page.display()),
        ],
    );
    assert!(std::fs::read(&shot).is_ok_and(|b| b.starts_with(b"\x89PNG")), "page screenshot written");
    let _ = writeln!(std::io::stderr(), "page screenshot: {}", shot.display());
}
