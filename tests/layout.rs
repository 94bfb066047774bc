//! The layout the README promises: the generic engine depends on no geometry and names no kind;
//! only the catalogue crate maps parameters to `geom`; the engine's public surface is the kinds'
//! API modules plus root re-exports, its modules depend on each other without circles, and the
//! renderer is a crate of its own that knows neither the engine nor `geom`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn manifest_deps(crate_dir: &str) -> toml::Table {
    let manifest: toml::Table =
        std::fs::read_to_string(root().join(crate_dir).join("Cargo.toml")).unwrap().parse().unwrap();
    manifest["dependencies"].as_table().unwrap().clone()
}

/// Source text with `//` comments (line, doc and inner doc) removed.
fn code_of(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines().map(|l| l.split("//").next().unwrap()).collect::<Vec<_>>().join("\n")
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
    let deps = manifest_deps("runner/engine");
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

/// The engine's lib.rs declares as `pub mod` only the modules the kinds are written against
/// (`polycmc_engine::kind::…`, `catalogue::…`, `choice`); everything else is a private module
/// whose API the root re-exports.
#[test]
fn engine_exposes_only_the_kinds_api_modules() {
    let lib = code_of(&root().join("runner/engine/src/lib.rs"));
    let public: Vec<&str> =
        lib.lines().filter_map(|l| l.trim().strip_prefix("pub mod ")).map(|m| m.trim_end_matches(';').trim()).collect();
    assert_eq!(public, ["catalogue", "choice", "kind", "variants"], "public modules of polycmc-engine");
    let private = lib.lines().filter(|l| l.trim().starts_with("mod ")).count();
    assert!(private >= 10, "private modules: {private}");
    assert!(!lib.contains("pub(crate) mod") && !lib.contains("pub(super) mod"));
}

/// The top-level engine module a source file belongs to (`exec/cache.rs` → `exec`); `None` for
/// lib.rs.
fn top_module(src: &Path, file: &Path) -> Option<String> {
    let rel = file.strip_prefix(src).unwrap();
    let first = rel.components().next()?.as_os_str().to_string_lossy().into_owned();
    (first != "lib.rs").then(|| first.trim_end_matches(".rs").to_string())
}

/// Every `crate::NAME` path in `code` (not `$crate::`, which is a macro's own crate), as NAME.
fn crate_paths(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let bytes = code.as_bytes();
    let mut from = 0;
    while let Some(k) = code[from..].find("crate::") {
        let at = from + k;
        from = at + "crate::".len();
        let before = at.checked_sub(1).map(|i| bytes[i]);
        if before.is_some_and(|b| b == b'$' || b == b'_' || b.is_ascii_alphanumeric()) {
            continue;
        }
        let rest = &code[from..];
        let name: String = rest.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
        if !name.is_empty() {
            out.insert(name);
        } else if let Some(group) = rest.strip_prefix('{') {
            // `crate::{a, b::c}`: the first segment of each entry.
            let inner = &group[..group.find('}').unwrap_or(group.len())];
            for entry in inner.split(',') {
                let n: String = entry.trim().chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
                if !n.is_empty() {
                    out.insert(n);
                }
            }
        }
    }
    out
}

/// The graph of `crate::` references between the engine's top-level modules.
fn engine_module_graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = root().join("runner/engine/src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let modules: BTreeSet<String> = files.iter().filter_map(|f| top_module(&src, f)).collect();
    let mut graph: BTreeMap<String, BTreeSet<String>> = modules.iter().map(|m| (m.clone(), BTreeSet::new())).collect();
    for f in &files {
        let Some(from) = top_module(&src, f) else { continue };
        for to in crate_paths(&code_of(f)) {
            if to != from && modules.contains(&to) {
                graph.get_mut(&from).unwrap().insert(to);
            }
        }
    }
    graph
}

/// A circle in `graph`, if there is one (depth-first search with an explicit path).
fn find_circle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        g: &BTreeMap<String, BTreeSet<String>>,
        n: &str,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(k) = path.iter().position(|p| p == n) {
            let mut c = path[k..].to_vec();
            c.push(n.to_string());
            return Some(c);
        }
        if done.contains(n) {
            return None;
        }
        path.push(n.to_string());
        for m in &g[n] {
            if let Some(c) = visit(g, m, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(n.to_string());
        None
    }
    let mut done = BTreeSet::new();
    graph.keys().find_map(|n| visit(graph, n, &mut Vec::new(), &mut done))
}

#[test]
fn circle_finder_finds_circles() {
    let g = |edges: &[(&str, &str)]| {
        let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for (a, b) in edges {
            g.entry(a.to_string()).or_default().insert(b.to_string());
            g.entry(b.to_string()).or_default();
        }
        g
    };
    assert_eq!(find_circle(&g(&[("a", "b"), ("b", "c"), ("a", "c")])), None);
    assert_eq!(find_circle(&g(&[("a", "b"), ("b", "c"), ("c", "a")])).unwrap(), ["a", "b", "c", "a"]);
    let paths = crate_paths("use crate::output::x;\n$crate::kind::y; polycmc_crate::z; crate::{error::E, sweep};");
    assert_eq!(paths.into_iter().collect::<Vec<_>>(), ["error", "output", "sweep"]);
}

/// No circle of `use crate::…` references between the engine's modules: each piece lives in the
/// module that owns it, below every module that uses it.
#[test]
fn engine_modules_have_no_circles() {
    let graph = engine_module_graph();
    assert!(graph.len() >= 12, "engine modules: {:?}", graph.keys());
    // The low modules use nothing above them.
    for low in ["error", "canonical", "input", "kind"] {
        assert!(graph[low].is_empty(), "`{low}` uses {:?}", graph[low]);
    }
    if let Some(c) = find_circle(&graph) {
        panic!("circle between engine modules: {}", c.join(" → "));
    }
}

/// The renderer is its own crate: it depends on neither the engine, nor the catalogue, nor geom,
/// and the kinds reach it directly.
#[test]
fn render_knows_neither_engine_nor_geometry() {
    let deps = manifest_deps("runner/render");
    for d in ["polycmc-engine", "polycmc-kinds", "geom"] {
        assert!(!deps.contains_key(d), "polycmc-render must not depend on {d}");
    }
    let mut files = Vec::new();
    rust_files(&root().join("runner/render/src"), &mut files);
    assert!(files.len() > 5, "render sources found: {}", files.len());
    for f in &files {
        let code = code_of(f);
        assert!(
            !code.contains("polycmc_engine") && !code.contains("geom::"),
            "{} names the engine or geom",
            f.display()
        );
    }
    let lib = std::fs::read_to_string(root().join("runner/render/src/lib.rs")).unwrap();
    assert!(lib.starts_with("//! # polycmc-render"), "the render crate states its purpose first");
    let workspace: toml::Table = std::fs::read_to_string(root().join("Cargo.toml")).unwrap().parse().unwrap();
    let members = workspace["workspace"]["members"].as_array().unwrap();
    assert!(members.iter().any(|m| m.as_str() == Some("runner/render")), "runner/render is a workspace member");
    let mut kinds = Vec::new();
    rust_files(&root().join("runner/kinds/src"), &mut kinds);
    for f in kinds {
        assert!(!code_of(&f).contains("polycmc_engine::render"), "{} reaches the renderer via the engine", f.display());
    }
}

/// docs/architecture.md names real places: every path it writes in backticks exists (paths with a
/// `<placeholder>` are checked up to the placeholder's folder), every engine module it lists as a
/// layer is one of lib.rs's modules and lib.rs has no module it leaves out, and the files it says
/// a solver-strategy change touches define what it says they define.
#[test]
fn architecture_doc_matches_the_code() {
    let doc = std::fs::read_to_string(root().join("docs/architecture.md")).unwrap();
    let quoted: Vec<&str> = doc.split('`').skip(1).step_by(2).collect();
    let mut checked = 0;
    for q in &quoted {
        let path = q.split_whitespace().next().unwrap_or("");
        let looks_like_path = path.contains('/') && !path.contains("::") && !path.starts_with("--");
        if !looks_like_path || path.starts_with("results/out") {
            continue;
        }
        let stem = path.split('<').next().unwrap();
        let stem = if path.contains('<') { stem.rsplit_once('/').map_or(stem, |(d, _)| d) } else { stem };
        assert!(root().join(stem).exists(), "docs/architecture.md names `{path}`, which does not exist");
        checked += 1;
    }
    assert!(checked >= 20, "only {checked} paths checked");

    let lib = code_of(&root().join("runner/engine/src/lib.rs"));
    let modules: BTreeSet<String> = lib
        .lines()
        .filter_map(|l| l.trim().strip_prefix("pub mod ").or_else(|| l.trim().strip_prefix("mod ")))
        .map(|m| m.trim_end_matches(';').to_string())
        .collect();
    let layers = doc.split("Its modules are").nth(1).unwrap().split("The crate root").next().unwrap();
    let named: BTreeSet<String> = layers
        .split('`')
        .skip(1)
        .step_by(2)
        .filter(|w| w.chars().all(|c| c.is_ascii_lowercase() || c == '_'))
        .map(String::from)
        .collect();
    assert_eq!(named, modules, "the engine's layers in docs/architecture.md and the modules of lib.rs");

    let krylov = code_of(&root().join("geom/src/linalg/krylov.rs"));
    assert!(krylov.contains("struct ThickRestart") && krylov.contains("enum RitzOrder"));
    let request = code_of(&root().join("geom/src/spectra/request.rs"));
    assert!(request.contains("pub struct SpectrumRequest") && request.contains("pub fn solve("));
    let gallery = code_of(&root().join("runner/kinds/src/gallery/mod.rs"));
    assert!(gallery.contains("variants!") && gallery.contains("trait GallerySurface"));
}
