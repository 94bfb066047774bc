//! Typed errors of the geometry library. Every fallible `geom` function returns [`GeomError`];
//! none of them panics on bad input.

use thiserror::Error;

/// Errors raised by mesh construction, validation, surface generators and solvers.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GeomError {
    /// A caller-supplied typed parameter is outside its admissible range.
    #[error("invalid parameter `{name}` = {value}: {reason}")]
    InvalidParameter { name: &'static str, value: String, reason: String },

    /// A face refers to a vertex index that does not exist.
    #[error("face {face} refers to vertex {vertex}, but the mesh has only {vertex_count} vertices")]
    VertexOutOfRange { face: usize, vertex: usize, vertex_count: usize },

    /// A face repeats a vertex (zero-area combinatorial triangle).
    #[error("face {face} is degenerate: it repeats vertex {vertex}")]
    DegenerateFace { face: usize, vertex: usize },

    /// A face has a different number of corners than the operation needs.
    #[error("face {face} has {corners} corners; only triangles are supported here")]
    NotTriangle { face: usize, corners: usize },

    /// More than two faces share an edge.
    #[error("non-manifold edge ({a}, {b}): it belongs to {faces} faces")]
    NonManifoldEdge { a: usize, b: usize, faces: usize },

    /// Two faces traverse a shared edge in the same direction.
    #[error("inconsistent orientation at edge ({a}, {b}): faces {f0} and {f1} both traverse it from {a} to {b}")]
    InconsistentOrientation { a: usize, b: usize, f0: usize, f1: usize },

    /// The faces around a vertex do not form a single disk or half-disk (e.g. a bow tie).
    #[error("non-manifold vertex {vertex}: its {faces} incident faces do not form one fan")]
    NonManifoldVertex { vertex: usize, faces: usize },

    /// A vertex belongs to no face.
    #[error("vertex {vertex} belongs to no face")]
    UnreferencedVertex { vertex: usize },

    /// A coordinate or computed quantity is NaN or infinite.
    #[error("non-finite value in {what} at index {index}")]
    NonFinite { what: &'static str, index: usize },

    /// A triangle has (numerically) zero area where a metric is needed.
    #[error("face {face} has zero area (edge lengths {lengths:?})")]
    ZeroAreaFace { face: usize, lengths: [f64; 3] },

    /// Edge lengths violate the triangle inequality.
    #[error("face {face} violates the triangle inequality (edge lengths {lengths:?})")]
    TriangleInequality { face: usize, lengths: [f64; 3] },

    /// A mesh file could not be parsed.
    #[error("mesh parse error: {0}")]
    Parse(String),

    /// An iterative method stopped before reaching its tolerance.
    #[error("{method} did not converge: {detail}")]
    NotConverged { method: &'static str, detail: String },

    /// A spanning-tree integration did not reach every element: the mesh has several components.
    #[error("the mesh is not connected: {element} {index} is not reached from the root")]
    NotConnected { element: &'static str, index: usize },

    /// A computed configuration degenerates (an internal failure of a construction, not an
    /// out-of-range input value), e.g. symmetry planes that do not meet.
    #[error("degenerate {what}: {reason}")]
    Degenerate { what: &'static str, reason: String },

    /// A root search was started on an interval whose end values have the same sign.
    #[error("no sign change on [{a}, {b}]: f(a) = {fa:e}, f(b) = {fb:e}")]
    NoSignChange { a: f64, b: f64, fa: f64, fb: f64 },

    /// A linear-algebra operation failed (e.g. a matrix that should be positive definite is not).
    #[error("linear algebra: {0}")]
    LinearAlgebra(String),
}

/// Result alias of the geometry library.
pub type Result<T> = std::result::Result<T, GeomError>;

/// Checks that `value` is finite and `> 0`, naming the parameter in the error.
pub(crate) fn require_positive(name: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(GeomError::InvalidParameter {
            name,
            value: value.to_string(),
            reason: "must be a finite number > 0".into(),
        })
    }
}

/// Checks that an integer parameter is at least `min`.
pub(crate) fn require_at_least(name: &'static str, value: usize, min: usize) -> Result<()> {
    if value >= min {
        Ok(())
    } else {
        Err(GeomError::InvalidParameter { name, value: value.to_string(), reason: format!("must be at least {min}") })
    }
}
