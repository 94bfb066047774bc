//! The catalogue of experiment kinds: the only code that maps TOML parameters to `geom`. One file
//! per kind (typed `params!` struct → geom calls → rows and artefacts); [`catalogue`] is the one
//! place a new kind is registered.

use polycmc_engine::catalogue::{entry, Catalogue};

pub mod catenoid_spectrum;
pub mod conjugation;
pub mod estimates;
pub mod figure;
pub mod gallery;
pub mod geodesics;
pub mod harmonic_conjugate;
pub mod hierarchy;
pub mod hodge;
pub mod mesh_input;
pub mod mesh_spectrum;
pub mod named_meshes;
pub mod octo_period;
pub mod schwarz_p;
pub mod sleep;
pub mod spectrum_export;
pub mod spectrum_options;
pub mod square_spectrum;
pub mod topology;
pub mod wave_textures;

/// Every registered kind, in the order `polycmc list` shows them.
pub fn catalogue() -> Catalogue {
    Catalogue::new(vec![
        entry::<topology::Topology>(),                    // ch. 1
        entry::<geodesics::Geodesics>(),                  // ch. 2.2–2.4
        entry::<wave_textures::WaveTextures>(),           // ch. 2.5
        entry::<harmonic_conjugate::HarmonicConjugate>(), // ch. 3
        entry::<conjugation::Conjugation>(),              // ch. 4–5
        entry::<octo_period::OctoPeriod>(),               // ch. 5.6
        entry::<schwarz_p::SchwarzPKind>(),               // ch. 4.6, Alg. 104
        entry::<square_spectrum::SquareSpectrum>(),       // ch. 6.5
        entry::<catenoid_spectrum::CatenoidSpectrum>(),   // ch. 6.5
        entry::<gallery::Gallery>(),                      // ch. 5.1, 6.5
        entry::<mesh_spectrum::MeshSpectrum>(),           // ch. 6.5, any OBJ mesh
        entry::<hodge::Hodge>(),                          // ch. 7
        entry::<hierarchy::Hierarchy>(),                  // ch. 8
        entry::<figure::FigureKind>(),                    // thesis figures 2.1–8.12
        entry::<sleep::Sleep>(),                          // runner tests
    ])
    .with_glossary(
        "named surfaces (`surface` of topology, geodesics, wave_textures, hodge; n = `resolution`)",
        named_meshes::NamedSurface::NAMES,
        named_meshes::NamedSurface::DOCS,
    )
}
