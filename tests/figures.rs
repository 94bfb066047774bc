//! The data files for other tools, read back by independent parsers written here from the format
//! specifications (PLY: Turk's 1994 format description; NumPy: the `.npy` format NEP 1;
//! MatrixMarket: the NIST coordinate format), plus NumPy itself when python3 has it.

use polycmc_engine::kind::Artefact;
use polycmc_engine::write_artefact as write;

mod common;
use common::Sandbox;

/// Says SKIPPED on stderr directly (past the test harness' capture).
fn skipped(what: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "SKIPPED: {what}");
}

/// A minimal PLY reader: ASCII header, binary little-endian body, `double` vertex properties and
/// `list uchar int` faces.
fn read_ply(bytes: &[u8]) -> (Vec<String>, Vec<Vec<f64>>, Vec<Vec<i32>>) {
    let end = bytes.windows(11).position(|w| w == b"end_header\n").expect("end_header") + 11;
    let header = std::str::from_utf8(&bytes[..end]).unwrap();
    let mut lines = header.lines();
    assert_eq!(lines.next(), Some("ply"));
    assert_eq!(lines.next(), Some("format binary_little_endian 1.0"));
    let (mut nv, mut nf, mut props, mut element) = (0usize, 0usize, Vec::new(), "");
    for l in lines {
        let w: Vec<&str> = l.split_whitespace().collect();
        match w.as_slice() {
            ["element", "vertex", n] => (nv, element) = (n.parse().unwrap(), "vertex"),
            ["element", "face", n] => (nf, element) = (n.parse().unwrap(), "face"),
            ["property", "double", name] if element == "vertex" => props.push(name.to_string()),
            ["property", "list", "uchar", "int", "vertex_indices"] => assert_eq!(element, "face"),
            ["comment", ..] | ["end_header"] => {}
            other => panic!("unexpected header line {other:?}"),
        }
    }
    let mut at = end;
    let f64_at = |at: &mut usize| {
        let v = f64::from_le_bytes(bytes[*at..*at + 8].try_into().unwrap());
        *at += 8;
        v
    };
    let verts: Vec<Vec<f64>> = (0..nv).map(|_| (0..props.len()).map(|_| f64_at(&mut at)).collect()).collect();
    let mut faces = Vec::new();
    for _ in 0..nf {
        let k = bytes[at] as usize;
        at += 1;
        faces.push((0..k).map(|i| i32::from_le_bytes(bytes[at + 4 * i..at + 4 * i + 4].try_into().unwrap())).collect());
        at += 4 * k;
    }
    assert_eq!(at, bytes.len(), "no trailing bytes");
    (props, verts, faces)
}

#[test]
fn ply_with_fields_reads_back() {
    let sb = Sandbox::new("ply-fields");
    let a = Artefact::FieldMesh {
        name: "mode".into(),
        positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.1]],
        faces: vec![[0, 1, 2]],
        scalars: vec![("u".into(), vec![0.5, -1.0, 1e-300])],
        vectors: vec![("phi".into(), vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 0.1]])],
    };
    assert_eq!(write(&sb.path("out"), &a).unwrap(), ["mode.ply"]);
    let (props, verts, faces) = read_ply(&std::fs::read(sb.path("out/mode.ply")).unwrap());
    assert_eq!(props, ["x", "y", "z", "u", "phi_x", "phi_y", "phi_z"]);
    assert_eq!(verts[2], [0.0, 1.0, 0.1, 1e-300, 7.0, 8.0, 0.1]);
    assert_eq!(verts[1][3], -1.0);
    assert_eq!(faces, [vec![0, 1, 2]]);
    // A field of the wrong length is an error naming it, not a corrupt file.
    let bad = Artefact::FieldMesh {
        name: "bad".into(),
        positions: vec![[0.0; 3]],
        faces: vec![],
        scalars: vec![("u".into(), vec![1.0, 2.0])],
        vectors: vec![],
    };
    let e = write(&sb.path("out"), &bad).unwrap_err().to_string();
    assert!(e.contains("field `u` has 2 values for 1 vertices"), "{e}");
}

/// `.npy`: magic, version 1.0, header dict with shape, data 64-byte aligned, little-endian f64.
fn read_npy(bytes: &[u8]) -> (String, Vec<f64>) {
    assert_eq!(&bytes[..8], b"\x93NUMPY\x01\x00");
    let hl = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    assert_eq!((10 + hl) % 64, 0, "data aligned to 64 bytes");
    let header = std::str::from_utf8(&bytes[10..10 + hl]).unwrap();
    assert!(header.ends_with('\n') && header.contains("'descr': '<f8'") && header.contains("'fortran_order': False"));
    let shape = header.split("'shape': ").nth(1).unwrap().split(')').next().unwrap().to_string() + ")";
    let data = bytes[10 + hl..].chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect();
    (shape, data)
}

#[test]
fn npy_reads_back_here_and_in_numpy() {
    let sb = Sandbox::new("npy");
    let data: Vec<f64> = (0..6).map(|i| i as f64 * 0.1 - 0.25).collect();
    let a = Artefact::Array { name: "eigenvectors".into(), shape: vec![2, 3], data: data.clone() };
    write(&sb.path("out"), &a).unwrap();
    let path = sb.path("out/eigenvectors.npy");
    let (shape, back) = read_npy(&std::fs::read(&path).unwrap());
    assert_eq!(shape, "(2, 3)");
    assert_eq!(back, data);
    let one = Artefact::Array { name: "v".into(), shape: vec![3], data: vec![1.0, 2.0, 3.0] };
    write(&sb.path("out"), &one).unwrap();
    assert_eq!(read_npy(&std::fs::read(sb.path("out/v.npy")).unwrap()).0, "(3,)");
    let bad = Artefact::Array { name: "w".into(), shape: vec![2, 2], data: vec![1.0] };
    assert!(write(&sb.path("out"), &bad).is_err());
    let script = format!(
        "import numpy as np; a = np.load({:?}); assert a.shape == (2, 3) and a.dtype == np.float64; \
         assert (a.ravel() == np.array({:?})).all(); print('numpy ok')",
        path.display().to_string(),
        data
    );
    match std::process::Command::new("python3").args(["-c", &script]).output() {
        Ok(o) if o.status.success() => assert!(String::from_utf8_lossy(&o.stdout).contains("numpy ok")),
        Ok(o) if String::from_utf8_lossy(&o.stderr).contains("No module named 'numpy'") => {
            skipped("numpy cross-check (python3 has no numpy); the Rust reader above checked the file")
        }
        Ok(o) => panic!("numpy rejected the file: {}", String::from_utf8_lossy(&o.stderr)),
        Err(_) => skipped("numpy cross-check (no python3)"),
    }
}

#[test]
fn matrix_market_reads_back() {
    let sb = Sandbox::new("mtx");
    let entries = vec![(0, 0, 2.0), (1, 0, -1.0), (1, 1, 2.0), (2, 1, -1.0), (2, 2, 0.1)];
    let a = Artefact::Sparse { name: "Q".into(), rows: 3, cols: 3, entries: entries.clone(), symmetric: true };
    write(&sb.path("out"), &a).unwrap();
    let text = std::fs::read_to_string(sb.path("out/Q.mtx")).unwrap();
    let mut lines = text.lines().filter(|l| !l.starts_with('%') || l.starts_with("%%"));
    assert_eq!(lines.next(), Some("%%MatrixMarket matrix coordinate real symmetric"));
    assert_eq!(lines.next(), Some("3 3 5"));
    let back: Vec<(usize, usize, f64)> = lines
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            (w[0].parse::<usize>().unwrap() - 1, w[1].parse::<usize>().unwrap() - 1, w[2].parse().unwrap())
        })
        .collect();
    assert_eq!(back, entries);
    let upper = Artefact::Sparse { name: "U".into(), rows: 2, cols: 2, entries: vec![(0, 1, 1.0)], symmetric: true };
    assert!(write(&sb.path("out"), &upper).unwrap_err().to_string().contains("above the diagonal"));
}

/// Reads a MatrixMarket `coordinate real symmetric` file into a dense matrix (both triangles).
fn read_mtx_dense(text: &str) -> Vec<Vec<f64>> {
    let mut lines = text.lines().filter(|l| !l.starts_with('%'));
    let size: Vec<usize> = lines.next().unwrap().split_whitespace().map(|w| w.parse().unwrap()).collect();
    let mut m = vec![vec![0.0; size[1]]; size[0]];
    for l in lines {
        let w: Vec<&str> = l.split_whitespace().collect();
        let (i, j, v): (usize, usize, f64) = (w[0].parse().unwrap(), w[1].parse().unwrap(), w[2].parse().unwrap());
        m[i - 1][j - 1] = v;
        m[j - 1][i - 1] = v;
    }
    m
}

fn mat_vec(m: &[Vec<f64>], x: &[f64]) -> Vec<f64> {
    m.iter().map(|r| r.iter().zip(x).map(|(a, b)| a * b).sum()).collect()
}

/// The single point folder of experiment `name` under `out`.
fn point_dir(out: &std::path::Path, name: &str) -> std::path::PathBuf {
    let dirs: Vec<_> = std::fs::read_dir(out.join(name))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir() && !p.file_name().unwrap().to_string_lossy().starts_with('.'))
        .collect();
    assert_eq!(dirs.len(), 1, "{dirs:?}");
    dirs[0].clone()
}

/// The TOML block after `marker` in docs/experiment-files.md (so the documented example is what
/// this test runs).
fn documented_toml(marker: &str) -> String {
    let doc = std::fs::read_to_string(common::project_root().join("docs/experiment-files.md")).unwrap();
    let after = doc.split(marker).nth(1).unwrap_or_else(|| panic!("docs/experiment-files.md has {marker}"));
    after.split("```toml\n").nth(1).unwrap().split("```").next().unwrap().to_string()
}

/// `export = ["mesh", "eigenvectors", "matrices"]` of both spectrum kinds, checked from the files
/// alone: Q x = λ S x (relative residual ≤ 1e-9: dense generalized eigensolver, rounding ~1e-13
/// times the condition of S), xᵢᵀ S xⱼ = δᵢⱼ (1e-10), Q and S symmetric positive (S) by
/// construction of the reader, and the PLY's phi_k equal to the eigenvector's normal (z, for the
/// flat square) component at each interior vertex.
#[test]
fn spectrum_exports_satisfy_the_eigenproblem() {
    use common::{polycmc, OutputText};
    let sb = Sandbox::new("spectrum-export");
    let square = documented_toml("<!-- example: spectrum export -->");
    let catenoid = "name = \"export_catenoid\"\nkind = \"catenoid_spectrum\"\n[params]\nmeridians = 6\nrings = 5\n\
                    modes = 3\nexport = [\"eigenvectors\", \"matrices\"]\n";
    for (name, toml) in [("export_square", square.as_str()), ("export_catenoid", catenoid)] {
        let file = sb.write(&format!("{name}.toml"), toml);
        let out = sb.path("out");
        let run = polycmc(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
        assert!(run.status.success(), "{}", run.stderr_text());
        let dir = point_dir(&out, name);
        let q = read_mtx_dense(&std::fs::read_to_string(dir.join("Q.mtx")).unwrap());
        let s = read_mtx_dense(&std::fs::read_to_string(dir.join("S.mtx")).unwrap());
        let (shape, x) = read_npy(&std::fs::read(dir.join("eigenvectors.npy")).unwrap());
        let (_, lambda) = read_npy(&std::fs::read(dir.join("eigenvalues.npy")).unwrap());
        let dim = q.len();
        assert_eq!(shape, format!("({}, {dim})", lambda.len()));
        assert_eq!(lambda.len(), 3);
        let vecs: Vec<&[f64]> = x.chunks(dim).collect();
        for (i, xi) in vecs.iter().enumerate() {
            let (qx, sx) = (mat_vec(&q, xi), mat_vec(&s, xi));
            let r: f64 = qx.iter().zip(&sx).map(|(a, b)| (a - lambda[i] * b).powi(2)).sum::<f64>().sqrt();
            let scale: f64 = sx.iter().map(|b| b * b).sum::<f64>().sqrt() * lambda[i].abs().max(1.0);
            assert!(r / scale < 1e-9, "{name} mode {i}: residual {}", r / scale);
            for (j, xj) in vecs.iter().enumerate() {
                let g: f64 = xj.iter().zip(&sx).map(|(a, b)| a * b).sum();
                assert!((g - if i == j { 1.0 } else { 0.0 }).abs() < 1e-10, "{name} S-inner ({i},{j}) = {g}");
            }
        }
        if name == "export_square" {
            // Smooth limit λ₀ → 2 = 1² + 1² (§6.2) at order h²: the thesis' n = 15 value 2.022 is 1.1 %
            // off, so n = 6 is about (15/6)² · 1.1 % ≈ 6.9 % off; bound 7.5 %.
            assert!((lambda[0] - 2.0).abs() < 0.15, "λ0 = {}", lambda[0]);
            let (props, verts, faces) = read_ply(&std::fs::read(dir.join("mesh.ply")).unwrap());
            assert_eq!(faces.len(), 2 * 36);
            let phi = props.iter().position(|p| p == "phi_0").unwrap();
            let (_, interior) = read_npy(&std::fs::read(dir.join("interior_vertices.npy")).unwrap());
            for (k, &v) in interior.iter().enumerate() {
                assert_eq!(verts[v as usize][phi], vecs[0][3 * k + 2], "normal of the flat square is e_z");
            }
            ply_reads_back_as_a_user_mesh(&sb, &dir.join("mesh.ply"), &lambda);
        }
    }
}

/// The exported binary PLY (with its per-vertex fields) as a user's mesh: `topology` finds the
/// square's disk (χ = 1, one boundary component) and `mesh_spectrum` (normal operator, H = 0
/// given, boundary fixed) the exported eigenvalues again. On a flat surface the full operator's
/// normal block is the normal operator exactly, so they agree to the solvers' accuracy (1e-9).
fn ply_reads_back_as_a_user_mesh(sb: &Sandbox, ply: &std::path::Path, lambda: &[f64]) {
    use common::{polycmc, OutputText};
    let path = ply.to_str().unwrap();
    let toml = format!(
        "name = \"user_ply\"\nkind = \"mesh_spectrum\"\n[params]\nmesh = \"{path}\"\ncurvature = \"given\"\n\
         operator = \"normal\"\nmodes = 3\n"
    );
    let topo =
        format!("name = \"user_ply_topology\"\nkind = \"topology\"\n[params]\nsurface = \"obj\"\npath = \"{path}\"\n");
    let out = sb.path("out");
    for (name, text) in [("user_ply", toml), ("user_ply_topology", topo)] {
        let file = sb.write(&format!("{name}.toml"), &text);
        let run = polycmc(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
        assert!(run.status.success(), "{name}: {}", run.stderr_text());
    }
    let spectrum = std::fs::read_to_string(out.join("user_ply/spectrum.csv")).unwrap();
    let read: Vec<f64> = csv_column(&spectrum, "lambda").iter().map(|v| v.parse().unwrap()).collect();
    assert_eq!(read.len(), 3);
    for (a, b) in read.iter().zip(lambda) {
        assert!((a - b).abs() < 1e-9 * b.abs().max(1.0), "PLY input λ = {a}, exported λ = {b}");
    }
    let topology = std::fs::read_to_string(out.join("user_ply_topology/topology.csv")).unwrap();
    assert_eq!(csv_column(&topology, "chi"), ["1"]);
    assert_eq!(csv_column(&topology, "boundary_components"), ["1"]);
}

/// The cells of column `name` of a CSV table (no quoted commas in these tables).
fn csv_column(csv: &str, name: &str) -> Vec<String> {
    let mut lines = csv.lines();
    let at = lines.next().unwrap().split(',').position(|c| c == name).unwrap_or_else(|| panic!("column {name}"));
    lines.map(|l| l.split(',').nth(at).unwrap().to_string()).collect()
}

/// `experiments/ci/figures.toml`: the images named after the thesis exist, and the data of each
/// panel is the thesis' — Fig. 6.4's six eigenvalues to the printed 3 decimals (5e-4), purely
/// normal (1 − 1e-9) and ≥ 0.99 inside the smooth eigenspace of m² + n²; Fig. 6.5's arrows with
/// normal fraction ≥ 0.99 (the computed eigenvector, not a projection) and cosine ≥ 0.99 with the smooth Jacobi field.
#[test]
fn thesis_figures_show_the_thesis_data() {
    use common::{polycmc, OutputText};
    let sb = Sandbox::new("figures-ci");
    let file = common::project_root().join("experiments/ci/figures.toml");
    let out = sb.path("out");
    let run = polycmc(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(run.status.success(), "{}", run.stderr_text());
    let dir = out.join("ci_figures");
    for fig in ["6.4", "6.5", "6.6"] {
        // The point folder `NNN-figure=6.4` (its index depends on the figures before it).
        let folder = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .find(|p| p.file_name().unwrap().to_string_lossy().ends_with(&format!("-figure={fig}")))
            .unwrap();
        let bytes = std::fs::read(folder.join(format!("fig-{fig}.png"))).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
    }
    let csv = std::fs::read_to_string(dir.join("panels.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |row: &[&str], name: &str| row[header.iter().position(|h| *h == name).unwrap()].parse::<f64>().unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let thesis = [2.022, 5.094, 5.148, 8.347, 10.434, 10.445];
    let square: Vec<&Vec<&str>> = rows.iter().filter(|r| r[1] == "6.4").collect();
    assert_eq!(square.len(), 6);
    for (r, t) in square.iter().zip(thesis) {
        assert!((col(r, "lambda") - t).abs() < 5e-4, "{r:?}");
        assert!(col(r, "normal_fraction") > 1.0 - 1e-9 && col(r, "overlap") >= 0.99, "{r:?}");
    }
    let cat = rows.iter().find(|r| r[1] == "6.5").unwrap();
    assert!(col(cat, "arrows_normal_fraction") >= 0.99 && col(cat, "overlap") >= 0.99, "{cat:?}");
    let tangential: Vec<&Vec<&str>> = rows.iter().filter(|r| r.last() == Some(&"tangential")).collect();
    assert!(tangential.len() == 3 && tangential.iter().all(|r| col(r, "arrows_normal_fraction") < 0.01));
}
