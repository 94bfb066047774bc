//! The layout the README promises: the generic engine depends on no geometry and names no kind;
//! only the catalogue crate maps parameters to `geom`.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn engine_depends_on_no_geometry() {
    let manifest: toml::Table =
        std::fs::read_to_string(root().join("runner/engine/Cargo.toml")).unwrap().parse().unwrap();
    let deps = manifest["dependencies"].as_table().unwrap();
    assert!(!deps.contains_key("geom"), "the engine must not depend on geom");
    assert!(!deps.contains_key("polycmc-kinds"), "the engine must not depend on the catalogue");
    let mut files = Vec::new();
    rust_files(&root().join("runner/engine/src"), &mut files);
    assert!(files.len() > 10, "engine sources found: {}", files.len());
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        assert!(!text.contains("geom::"), "{} names geom", f.display());
    }
}

#[test]
fn only_the_catalogue_maps_parameters_to_geom() {
    let manifest: toml::Table =
        std::fs::read_to_string(root().join("runner/kinds/Cargo.toml")).unwrap().parse().unwrap();
    assert!(manifest["dependencies"].as_table().unwrap().contains_key("geom"));
    let bin: toml::Table = std::fs::read_to_string(root().join("runner/Cargo.toml")).unwrap().parse().unwrap();
    assert!(
        !bin["dependencies"].as_table().unwrap().contains_key("geom"),
        "the binary reaches geom only via the catalogue"
    );
}
