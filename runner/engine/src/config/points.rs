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

#[cfg(test)]
mod tests {
    use crate::catalogue::{entry, Catalogue};
    use crate::kind::{ExperimentKind, KindError, PointContext, PointOutput};

    crate::params! {
        /// Parameters of the test kind.
        pub struct ToyParams {
            /// A count.
            n: u32 = 1,
            /// A length.
            h: f64 = 0.5,
            /// A name.
            label: String = "a".to_string(),
            /// Set by one point set.
            m: u32 = 0,
            /// Set by the other point set.
            k: i64 = 0,
            /// A derived parameter.
            d: f64 = 0.0,
        }
    }

    struct Toy;

    impl ExperimentKind for Toy {
        type Params = ToyParams;
        const NAME: &'static str = "toy";
        const DOC: &'static str = "test kind";
        fn run(_p: &ToyParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
            Ok(PointOutput::default())
        }
    }

    const TOY: &str = r#"name = "toy"
kind = "toy"
[sweep]
h = { linspace = [0.0, 1.0, 4] }
[[sweep.zip]]
n = [1, 2, 3]
label = ["x", "y", "z"]
[[sweep.points]]
m = 7
[[sweep.points]]
k = -3
[derived]
d = "2*n + h"
q = "n*h"
"#;

    /// A sweep of every axis form (a generator, a zip group, point sets that omit a key) with a
    /// derived parameter and a derived column: each point rebuilt from its index has the index,
    /// id, canonical parameters and swept values of the full expansion (the sweep expanded in one
    /// pass, each point canonicalized by the kind and hashed), and the derived values their
    /// formulas.
    #[test]
    fn rebuilt_points_are_those_of_the_full_expansion() {
        let dir = std::env::temp_dir().join(format!("polycmc-points-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("toy.toml");
        std::fs::write(&file, TOY).unwrap();
        let cat = Catalogue::new(vec![entry::<Toy>()]);
        let exps = crate::config::load(&cat, &file, &[]).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        let (exp, kind) = (&exps[0], cat.find("toy").unwrap());
        let spec = crate::sweep::parse(&exp.raw.sweep, &exp.raw.derived).unwrap();
        let is_param = |k: &str| k != "q";
        let full: Vec<_> =
            crate::sweep::points(&spec, &exp.raw.params, &is_param).unwrap().map(Result::unwrap).collect();
        assert_eq!((exp.points.len(), full.len()), (4 * 3 * 2, 4 * 3 * 2));
        let mut ids = std::collections::HashSet::new();
        for (rebuilt, p) in exp.points.iter().zip(&full) {
            let canonical = kind.canonicalize(&p.params).unwrap();
            assert_eq!(rebuilt.index, p.index);
            assert_eq!(rebuilt.canonical, canonical, "point {}", p.index);
            assert_eq!(rebuilt.id, super::super::load::point_id("toy", &canonical), "point {}", p.index);
            assert_eq!(exp.points.id(p.index).as_deref(), Some(rebuilt.id.as_str()));
            assert_eq!(rebuilt.varying, p.varying, "point {}", p.index);
            let keys: Vec<&String> = rebuilt.varying.iter().map(|(k, _)| k).collect();
            assert_eq!(keys, exp.points.columns().iter().collect::<Vec<_>>());
            assert!(ids.insert(rebuilt.id.clone()), "ids are distinct");
            let c = |k: &str| rebuilt.canonical[k].clone();
            let (n, h) = (c("n").as_integer().unwrap() as f64, c("h").as_float().unwrap());
            assert_eq!(c("d").as_float(), Some(2.0 * n + h));
            let q = rebuilt.varying.iter().find(|(k, _)| k == "q").unwrap().1.clone();
            assert_eq!(crate::sweep::numeric(&q), Some(n * h));
            assert!(c("m").as_integer() == Some(7) || c("k").as_integer() == Some(-3));
        }
        assert!(exp.points.get(exp.points.len()).is_none());
    }
}
