//! The points of a loaded experiment, held compactly: the sweep's axes and fixed parameters, and
//! per point only what load computed and a run needs without the parameters (its id and the
//! kind's estimate, 24 bytes). A point's canonical parameters and swept values are rebuilt from
//! its sweep index when it is run, written or recorded, and dropped after, so a sweep of 10⁶
//! points holds tens of megabytes, not gigabytes.
//!
//! Rebuilding repeats what load did for that index (expansion, the kind's canonicalization), both
//! pure functions of the sweep and the index, so the rebuilt point is the one load validated.

use crate::catalogue::DynKind;
use crate::kind::Estimate;
use crate::sweep::{self, SweepSpec};

use super::load::ResolvedPoint;

/// What is kept of one validated point.
#[derive(Debug, Clone, Copy)]
pub(super) struct Compact {
    /// The id's 8 bytes (its 16 hex digits, big-endian).
    id: u64,
    /// The estimate's memory (bytes), including the declared input files.
    bytes: f64,
    /// The estimate's work (operations).
    work: f64,
}

/// The validated points of one experiment, in sweep order.
pub struct Points {
    kind: &'static dyn DynKind,
    spec: SweepSpec,
    fixed: toml::Table,
    /// The kind's parameter names (which derived values are parameters).
    params: Vec<&'static str>,
    /// Swept and derived keys, in column order (the same at every point).
    columns: Vec<String>,
    compact: Vec<Compact>,
}

impl Compact {
    /// What is kept of a point with id `id` (16 hex digits) and estimate `estimate`.
    pub(super) fn new(id: &str, estimate: &Estimate) -> Compact {
        let id = u64::from_str_radix(id, 16).expect("a point id is 16 hex digits");
        Compact { id, bytes: estimate.bytes, work: estimate.work }
    }
}

impl Points {
    /// The points `compact` (in sweep order) of the sweep `spec` over the fixed parameters
    /// `fixed` of `kind`.
    pub(super) fn new(
        kind: &'static dyn DynKind,
        spec: SweepSpec,
        fixed: toml::Table,
        compact: Vec<Compact>,
    ) -> Points {
        let params = kind_params(kind);
        let mut columns: Vec<String> = spec.axes.iter().flat_map(|a| a.keys.iter().cloned()).collect();
        columns.extend(spec.derived.iter().map(|(k, _)| k.clone()));
        Points { kind, spec, fixed, params, columns, compact }
    }

    fn is_param(&self, key: &str) -> bool {
        self.params.contains(&key)
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.compact.len()
    }

    /// Whether there are none (never, once loaded).
    pub fn is_empty(&self) -> bool {
        self.compact.is_empty()
    }

    /// The swept and derived keys, in column order: the keys of every point's `varying`.
    pub fn columns(&self) -> &[String] {
        &self.columns
    }

    /// The id of point `index` (16 hex digits).
    pub fn id(&self, index: usize) -> Option<String> {
        self.compact.get(index).map(|c| format!("{:016x}", c.id))
    }

    /// The estimated peak memory of point `index` (bytes).
    pub fn bytes(&self, index: usize) -> Option<f64> {
        self.compact.get(index).map(|c| c.bytes)
    }

    /// Point `index`, rebuilt.
    pub fn get(&self, index: usize) -> Option<ResolvedPoint> {
        let c = *self.compact.get(index)?;
        let is_param = |k: &str| self.is_param(k);
        let p = sweep::point_at(&self.spec, &self.fixed, &is_param, index).expect("the point expanded at load");
        let (canonical, estimate) = self.kind.canonicalize_estimated(&p.params).expect("the point validated at load");
        let estimate = Estimate { bytes: c.bytes, work: c.work, drivers: estimate.drivers };
        Some(ResolvedPoint { index, id: format!("{:016x}", c.id), canonical, varying: p.varying, estimate })
    }

    /// Every point in sweep order, each rebuilt when the iterator reaches it.
    pub fn iter(&self) -> impl Iterator<Item = ResolvedPoint> + '_ {
        (0..self.len()).filter_map(|i| self.get(i))
    }
}

/// The parameter names of `kind` (a derived value of one of these names is a parameter).
pub(super) fn kind_params(kind: &dyn DynKind) -> Vec<&'static str> {
    kind.params().iter().map(|p| p.name).collect()
}

impl std::fmt::Debug for Points {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Points({} of kind {})", self.len(), self.kind.name())
    }
}
