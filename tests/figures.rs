//! The data files for other tools, read back by independent parsers written here from the format
//! specifications (PLY: Turk's 1994 format description; NumPy: the `.npy` format NEP 1;
//! MatrixMarket: the NIST coordinate format), plus NumPy itself when python3 has it.

use polycmc_engine::kind::Artefact;
use polycmc_engine::output::artefacts::write;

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
