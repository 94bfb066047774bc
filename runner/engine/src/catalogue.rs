//! The catalogue seen from the engine: an object-safe view of every [`ExperimentKind`], and the
//! list of them the binary hands to the engine. The engine never names a kind; the catalogue crate
//! (`polycmc-kinds`) builds the [`Catalogue`] and `polycmc`'s `main` passes it in.

use std::marker::PhantomData;

use crate::kind::{
    Estimate, ExperimentKind, KindError, ParamDoc, Params, PointContext, PointOutput, Rejection, TableDoc,
};

/// Every kind the binary knows, in the order `polycmc list` shows them.
pub struct Catalogue {
    kinds: Vec<&'static dyn DynKind>,
    source_hash: Option<&'static str>,
    glossaries: Vec<Glossary>,
}

/// A table of named values several kinds share (e.g. the named surfaces), listed after the kinds.
pub struct Glossary {
    /// Heading, e.g. "named surfaces (`surface` of topology, hodge, …)".
    pub title: &'static str,
    /// (TOML spelling, doc) pairs.
    pub entries: Vec<(&'static str, &'static str)>,
}

impl Catalogue {
    /// A catalogue of the given kinds (see [`entry`]).
    pub fn new(kinds: Vec<&'static dyn DynKind>) -> Self {
        Catalogue { kinds, source_hash: None, glossaries: Vec::new() }
    }
    /// The hash of the source that computes the kinds' results (hashed at build time by the
    /// binary's build script): the code version of every cache key. Without it the engine falls
    /// back to the hash of the running executable, so any rebuild recomputes.
    pub fn with_source_hash(mut self, hash: &'static str) -> Self {
        self.source_hash = Some(hash);
        self
    }
    /// The source hash given by [`Catalogue::with_source_hash`].
    pub fn source_hash(&self) -> Option<&'static str> {
        self.source_hash
    }
    /// Adds a shared table of named values for `polycmc list`.
    pub fn with_glossary(mut self, title: &'static str, names: &[&'static str], docs: &[&'static str]) -> Self {
        let entries = names.iter().copied().zip(docs.iter().map(|d| d.trim())).collect();
        self.glossaries.push(Glossary { title, entries });
        self
    }
    /// The shared tables, in registration order.
    pub fn glossaries(&self) -> &[Glossary] {
        &self.glossaries
    }
    /// Looks a kind up by its `kind = "…"` name.
    pub fn find(&self, name: &str) -> Option<&'static dyn DynKind> {
        self.kinds.iter().copied().find(|k| k.name() == name)
    }
    /// All kinds, in registration order.
    pub fn iter(&self) -> impl Iterator<Item = &'static dyn DynKind> + '_ {
        self.kinds.iter().copied()
    }
}

/// The catalogue entry of kind `K`.
pub fn entry<K: ExperimentKind>() -> &'static dyn DynKind {
    &Adapter::<K>(PhantomData)
}

/// Object-safe view of an [`ExperimentKind`], working on TOML tables.
pub trait DynKind: Send + Sync {
    /// `kind = "…"` name.
    fn name(&self) -> &'static str;
    /// Description.
    fn doc(&self) -> &'static str;
    /// Output version (part of the cache key).
    fn version(&self) -> u32;
    /// Hidden from `polycmc list` (see [`ExperimentKind::HIDDEN`]).
    fn hidden(&self) -> bool;
    /// Parameter documentation.
    fn params(&self) -> Vec<ParamDoc>;
    /// The tables the kind writes; empty if undeclared (see [`ExperimentKind::tables`]).
    fn tables(&self) -> Vec<TableDoc>;
    /// Parses and validates a point's parameters and returns them canonicalized (defaults filled
    /// in, typed values re-serialized) — the form that is hashed and recorded.
    fn canonicalize(&self, table: &toml::Table) -> Result<toml::Table, Rejection> {
        self.canonicalize_estimated(table).map(|(t, _)| t)
    }
    /// [`DynKind::canonicalize`] and the point's [`ExperimentKind::estimate`], from one parse.
    fn canonicalize_estimated(&self, table: &toml::Table) -> Result<(toml::Table, Estimate), Rejection>;
    /// Input files of a point (see [`ExperimentKind::input_files`]).
    fn input_files(&self, canonical: &toml::Table) -> Vec<String>;
    /// The point's estimate given the contents of its input files (see
    /// [`ExperimentKind::estimate_with_inputs`]).
    fn estimate_with_inputs(&self, canonical: &toml::Table, inputs: &[&[u8]]) -> Option<Estimate>;
    /// Runs a point from canonical parameters.
    fn run(&self, canonical: &toml::Table, ctx: &PointContext) -> Result<PointOutput, KindError>;
}

struct Adapter<K>(PhantomData<K>);

impl<K: ExperimentKind> Adapter<K> {
    fn parse(table: &toml::Table) -> Result<K::Params, Rejection> {
        let params: K::Params = toml::Value::Table(table.clone()).try_into().map_err(|e: toml::de::Error| {
            let message = e.message().trim().to_string();
            let named = ["unknown field", "missing field"].iter().any(|m| message.starts_with(m));
            let key = if named { backticked(&message) } else { K::Params::key_of_type_error(table) };
            Rejection { key, reason: message }
        })?;
        K::validate(&params)?;
        Ok(params)
    }
}

fn backticked(message: &str) -> Option<String> {
    let start = message.find('`')? + 1;
    let len = message[start..].find('`')?;
    Some(message[start..start + len].to_string())
}

impl<K: ExperimentKind> DynKind for Adapter<K> {
    fn name(&self) -> &'static str {
        K::NAME
    }
    fn doc(&self) -> &'static str {
        K::DOC
    }
    fn version(&self) -> u32 {
        K::VERSION
    }
    fn hidden(&self) -> bool {
        K::HIDDEN
    }
    fn params(&self) -> Vec<ParamDoc> {
        K::Params::docs()
    }
    fn tables(&self) -> Vec<TableDoc> {
        K::tables()
    }
    fn canonicalize_estimated(&self, table: &toml::Table) -> Result<(toml::Table, Estimate), Rejection> {
        let params = Self::parse(table)?;
        match toml::Value::try_from(&params) {
            Ok(toml::Value::Table(t)) => Ok((t, K::estimate(&params))),
            Ok(_) | Err(_) => Err(Rejection { key: None, reason: "parameters do not serialize to a table".into() }),
        }
    }
    fn input_files(&self, canonical: &toml::Table) -> Vec<String> {
        Self::parse(canonical).map(|p| K::input_files(&p)).unwrap_or_default()
    }
    fn estimate_with_inputs(&self, canonical: &toml::Table, inputs: &[&[u8]]) -> Option<Estimate> {
        Self::parse(canonical).ok().map(|p| K::estimate_with_inputs(&p, inputs))
    }
    fn run(&self, canonical: &toml::Table, ctx: &PointContext) -> Result<PointOutput, KindError> {
        let params = Self::parse(canonical).map_err(|e| KindError(e.reason))?;
        K::run(&params, ctx)
    }
}
