//! Hashes the source that computes results ([`source_hash::RESULT_SOURCES`]) into
//! `POLYCMC_SOURCE_HASH`, the code version of every cache key: a rebuild of the same source hits
//! the cache, any change of it misses.

#[path = "source_hash.rs"]
mod source_hash;

fn main() {
    let manifest = std::path::PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let root = manifest.parent().expect("runner/ lies in the workspace root");
    let hash = source_hash::hash_sources(root, source_hash::RESULT_SOURCES).expect("result sources readable");
    println!("cargo:rustc-env=POLYCMC_SOURCE_HASH={hash}");
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=source_hash.rs");
    for e in source_hash::RESULT_SOURCES {
        println!("cargo:rerun-if-changed={}", root.join(e).display());
    }
}
