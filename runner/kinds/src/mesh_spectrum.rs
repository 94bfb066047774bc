//! `mesh_spectrum`: the index and lowest eigenvalues of the Jacobi operator of a surface the user
//! brings as an OBJ or PLY file (thesis Def. 157/159, §6.5). The boundary vertices are fixed (the
//! permissible variations of Def. 90 vanish there); H is given or fitted (Def. 113, least squares
//! over the interior vertices). The mesh must be a triangulated 2-manifold, which
//! [`geom::io::parse_obj`] checks, with at least one interior vertex.
//!
//! The spectrum is only meaningful at a critical point, so the minimality residual
//! max_p |∇_p area − H ∇_p vol| is reported with a warning flag above 1e-8 × scale (scale = the
//! bounding-box diameter). The index is certified by Sylvester's law of inertia (one LBLᵀ of
//! Q + εS), the lowest eigenvalues by spectrum slicing with residual error bounds.

use std::time::Instant;

use geom::minimal::CmcFit;
use geom::spectra::{JacobiPencil, LowerEnd, OperatorChoice, SpectrumRequest};

use crate::spectrum_options::Operator;
use polycmc_engine::kind::{
    in_range, require, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc,
};
use polycmc_engine::{choice, params};

/// Residuals above this share of the scale flag the mesh as not critical.
pub const RESIDUAL_WARNING: f64 = 1e-8;

choice! {
    /// Where H comes from.
    pub enum CurvatureSource {
        /// `mean_curvature` as given (0 for a minimal surface).
        Given = "given",
        /// The least-squares fit of Def. 113 (geom's `CmcFit`).
        Fit = "fit",
    }
}

params! {
    /// Parameters of the `mesh_spectrum` kind.
    pub struct MeshSpectrumParams {
        /// Path of the OBJ or PLY file (relative to the experiment file).
        mesh: String = String::new(),
        /// given (use `mean_curvature`) or fit (Def. 113 least squares).
        curvature: CurvatureSource = CurvatureSource::Given,
        /// H in Def. 113's normalization ∇area = H ∇vol (κ₁ + κ₂; 0 for minimal surfaces).
        mean_curvature: f64 = 0.0,
        /// Operator: normal (n × n normal variations) or full (3n × 3n, the thesis' S⁻¹Q).
        operator: Operator = Operator::Normal,
        /// Number of lowest eigenvalues reported (at least; a cluster at the end is completed).
        modes: usize = 8,
        /// The index counts eigenvalues below −epsilon.
        epsilon: f64 = 1e-9,
    }
}

/// The bring-your-own-surface spectrum kind.
pub struct MeshSpectrum;

impl ExperimentKind for MeshSpectrum {
    type Params = MeshSpectrumParams;
    const NAME: &'static str = "mesh_spectrum";
    const DOC: &'static str = "Certified index and lowest eigenvalues (with normal fractions) of the Jacobi \
        operator of an OBJ or PLY mesh with fixed boundary, H given or fitted (Def. 113), and its minimality \
        residual |∇area − H∇vol| (thesis Def. 157/159, §6.5)";

    fn tables() -> Vec<TableDoc> {
        vec![
            TableDoc::new(
                "spectrum",
                &[
                    ("mode", "", "rank from the lowest eigenvalue, from 0"),
                    ("lambda", "", "eigenvalue of the Jacobi operator"),
                    ("error_bound", "", "bound on |λ − nearest eigenvalue| from the recomputed Ritz residual"),
                    ("normal_fraction", "", "normal share of the eigenvector"),
                ],
            ),
            TableDoc::new(
                "summary",
                &[
                    ("seconds", "s", "wall time of the point (moved to timings.csv)"),
                    ("vertices", "", "vertices of the mesh"),
                    ("faces", "", "triangles of the mesh"),
                    ("boundary_vertices", "", "fixed boundary vertices"),
                    ("interior_vertices", "", "interior vertices"),
                    ("dim", "", "dimension of the operator"),
                    ("mean_curvature", "", "H used (Def. 113: ∇area = H ∇vol)"),
                    ("fitted_mean_curvature", "", "least-squares H of the mesh"),
                    ("fit_residual", "", "max |∇area − H_fit ∇vol|"),
                    ("residual", "", "max |∇area − H ∇vol| over interior vertices"),
                    ("scale", "length", "mean edge length"),
                    ("residual_over_scale", "", "residual / scale"),
                    ("residual_warning", "", "residual_over_scale above 1e-8: not a discrete CMC surface"),
                    ("index", "", "eigenvalues below −ε (certified by inertia where index_certified)"),
                    ("index_certified", "", "whether the index count is certified"),
                    ("spectrum_certified", "", "whether the listed eigenvalues are certified complete"),
                ],
            ),
        ]
    }

    fn validate(p: &MeshSpectrumParams) -> Result<(), Rejection> {
        require(!p.mesh.is_empty(), "mesh", "needs the path of an OBJ or PLY file")?;
        crate::mesh_input::MeshFormat::of(&p.mesh).map_err(|why| Rejection::new("mesh", why))?;
        require(p.mean_curvature.is_finite(), "mean_curvature", "must be finite")?;
        require(p.epsilon >= 0.0 && p.epsilon.is_finite(), "epsilon", "must be finite and ≥ 0")?;
        in_range("modes", p.modes, 1..=200)
    }

    fn input_files(p: &MeshSpectrumParams) -> Vec<String> {
        vec![p.mesh.clone()]
    }

    /// The mesh's vertex count (read from the file without parsing it) drives the
    /// factorizations and the Krylov iteration (see [`crate::estimates::mesh_spectrum`]).
    fn estimate_with_inputs(p: &MeshSpectrumParams, inputs: &[&[u8]]) -> polycmc_engine::kind::Estimate {
        let (Ok(format), Some(bytes)) = (crate::mesh_input::MeshFormat::of(&p.mesh), inputs.first()) else {
            return polycmc_engine::kind::Estimate::small();
        };
        let Some(vertices) = crate::mesh_input::vertex_count_hint(format, bytes) else {
            return polycmc_engine::kind::Estimate::small();
        };
        let full = p.operator == Operator::Full;
        let (memory, work) = crate::estimates::mesh_spectrum(vertices as f64, bytes.len() as f64, full, p.modes as f64);
        polycmc_engine::kind::Estimate::new(memory, work, &["mesh", "operator", "modes"])
    }

    fn run(p: &MeshSpectrumParams, ctx: &PointContext) -> Result<PointOutput, KindError> {
        let start = Instant::now();
        let surface = crate::mesh_input::read_surface(ctx, &p.mesh)?;
        let fit = CmcFit::of(&surface)?;
        let h = match p.curvature {
            CurvatureSource::Given => p.mean_curvature,
            CurvatureSource::Fit => fit.mean_curvature,
        };
        let residual = CmcFit::residual_for(&surface, h);
        let pencil = JacobiPencil::new(&surface, h, OperatorChoice::from(p.operator))?;
        // The index apart from the lowest pairs, which are searched from a lower end below the
        // spectrum (found by counting), not from the window below the index.
        let index = pencil.index(p.epsilon)?;
        let spectrum = pencil.solve(&SpectrumRequest::lowest(LowerEnd::BelowSpectrum, p.modes))?;
        let spectrum_certified = spectrum.window.is_some_and(|w| w.certified);
        let seconds = start.elapsed().as_secs_f64();
        let m = &surface.mesh;
        let boundary = (0..m.vertex_count()).filter(|&v| m.is_boundary_vertex(v)).count();
        let mut out = PointOutput::default();
        for (k, ((&lambda, &bound), &fraction)) in
            spectrum.values.iter().zip(&spectrum.error_bounds).zip(&spectrum.normal_fractions).enumerate().take(p.modes)
        {
            out.push(
                "spectrum",
                Row::new()
                    .count("mode", k)
                    .float("lambda", lambda)
                    .float("error_bound", bound)
                    .float("normal_fraction", fraction),
            );
        }
        let summary = Row::new()
            .count("vertices", m.vertex_count())
            .count("faces", m.face_count())
            .count("boundary_vertices", boundary)
            .count("interior_vertices", pencil.interior_vertices)
            .count("dim", pencil.pencil.dim())
            .float("mean_curvature", h)
            .float("fitted_mean_curvature", fit.mean_curvature)
            .float("fit_residual", fit.max_residual)
            .float("residual", residual)
            .float("scale", fit.scale)
            .float("residual_over_scale", residual / fit.scale)
            .bool("residual_warning", residual > RESIDUAL_WARNING * fit.scale)
            .count("index", index.below)
            .bool("index_certified", index.certified)
            .bool("spectrum_certified", spectrum_certified)
            .float("seconds", seconds);
        out.push("summary", summary);
        Ok(out)
    }
}
