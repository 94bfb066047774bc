//! `polycmc`: the experiment engine run over the catalogue of thesis experiment kinds. Exit status:
//! 0 success; 1 bad input (file, key, argument) or I/O error; 2 some sweep points failed; 3 a check
//! against baselines or an `[[expect]]` reference failed. The cache's code version is the hash of
//! the result-determining source, computed by `build.rs` (see `source_hash.rs`).

fn main() -> std::process::ExitCode {
    polycmc_engine::main(&polycmc_kinds::catalogue().with_source_hash(env!("POLYCMC_SOURCE_HASH")))
}
