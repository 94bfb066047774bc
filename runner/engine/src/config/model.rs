//! The experiment file model, as parsed (strict: unknown keys are errors).

use serde::{Deserialize, Serialize};

/// The top-level keys of an experiment file. Exactly one of `include` (aggregate file) or
/// `kind` (single experiment) must be present.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RawFile {
    /// Experiment name: the output directory `results/out/<name>/` and baseline directory.
    pub name: Option<String>,
    /// Experiment kind (see `polycmc list`).
    pub kind: Option<String>,
    /// What the experiment reproduces.
    pub description: Option<String>,
    /// Other experiment files to run, relative to this file (aggregate files only).
    pub include: Option<Vec<String>>,
    /// Fixed parameters of every point.
    #[serde(default)]
    pub params: toml::Table,
    /// Sweep axes (see [`crate::sweep`]).
    #[serde(default)]
    pub sweep: toml::Table,
    /// Per-point derived values: name = "expression".
    #[serde(default)]
    pub derived: toml::Table,
    /// Plots drawn from the tables.
    #[serde(default)]
    pub plots: Vec<PlotSpec>,
    /// Baseline comparison settings.
    #[serde(default)]
    pub checks: ChecksSpec,
    /// Reference values every run must reproduce.
    #[serde(default)]
    pub expect: Vec<ExpectSpec>,
}

/// Plot style.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum PlotStyle {
    /// Points joined by lines, per series in row order sorted by x.
    #[default]
    Line,
    /// Markers only.
    Scatter,
}

/// A plot declared in an experiment file.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PlotSpec {
    /// File stem of the PNG and SVG.
    pub name: String,
    /// Source table.
    pub table: String,
    /// Column on the x axis.
    pub x: String,
    /// Column on the y axis.
    pub y: String,
    /// One series per distinct value of this column, or per distinct combination of these
    /// columns (`series = ["surface", "source_on"]`).
    pub series: Option<Columns>,
    /// Logarithmic x axis.
    #[serde(default)]
    pub x_log: bool,
    /// Logarithmic y axis.
    #[serde(default)]
    pub y_log: bool,
    /// Line or scatter.
    #[serde(default)]
    pub style: PlotStyle,
    /// Show the least-squares slope of log y against log x per series in the legend.
    #[serde(default)]
    pub fit_slope: bool,
    /// Axis label (defaults to the column name).
    pub x_label: Option<String>,
    /// Axis label (defaults to the column name).
    pub y_label: Option<String>,
    /// Title (defaults to "y vs x", with the `where` filter).
    pub title: Option<String>,
    /// Fixed x range `[min, max]` (defaults to the data, padded).
    pub x_range: Option<[f64; 2]>,
    /// Fixed y range `[min, max]` (defaults to the data, padded).
    pub y_range: Option<[f64; 2]>,
    /// Reference lines: `{ y = 0.0 }`, `{ x = 1.0 }`, `{ column = "smooth" }` (that column
    /// against x, per series), `{ slope = 2.0 }` (a slope triangle, log–log plots).
    #[serde(default)]
    pub reference: Vec<ReferenceSpec>,
    /// Exact-match row filter.
    #[serde(default, rename = "where")]
    pub filter: toml::Table,
    /// Colour scatter points by this numeric column (viridis-like ramp).
    pub color: Option<String>,
}

impl PlotSpec {
    /// The series columns (empty: one series).
    pub fn series_columns(&self) -> Vec<&str> {
        match &self.series {
            None => Vec::new(),
            Some(Columns::One(c)) => vec![c.as_str()],
            Some(Columns::Many(cs)) => cs.iter().map(String::as_str).collect(),
        }
    }
    /// Whether `series` was written as a list.
    pub fn series_is_list(&self) -> bool {
        matches!(self.series, Some(Columns::Many(_)))
    }
}

/// One column name or a list of them.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(untagged)]
pub enum Columns {
    /// `series = "surface"`.
    One(String),
    /// `series = ["surface", "source_on"]`.
    Many(Vec<String>),
}

/// A reference line of a plot: exactly one of `y`, `x`, `column`, `slope`.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ReferenceSpec {
    /// Horizontal line at this y.
    pub y: Option<f64>,
    /// Vertical line at this x.
    pub x: Option<f64>,
    /// This column against the plot's x, drawn as a thin black line per series (e.g. the smooth
    /// limit).
    pub column: Option<String>,
    /// Slope triangle of this log–log slope (e.g. 2 for O(h²)).
    pub slope: Option<f64>,
    /// Legend text (defaults to `y = …`, the column name, or `slope …`).
    pub label: Option<String>,
}

impl ReferenceSpec {
    /// How many of `y`, `x`, `column`, `slope` are given (must be 1).
    pub fn kinds_given(&self) -> usize {
        [self.y.is_some(), self.x.is_some(), self.column.is_some(), self.slope.is_some()].iter().filter(|b| **b).count()
    }
}

/// Absolute and relative tolerance: |a − b| ≤ abs + rel·|b|.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Tolerance {
    /// Absolute part.
    #[serde(default)]
    pub abs: f64,
    /// Relative part.
    #[serde(default)]
    pub rel: f64,
}

impl Tolerance {
    /// Whether `value` matches `reference` within the tolerance (NaN matches only NaN).
    pub fn accepts(&self, value: f64, reference: f64) -> bool {
        if value.is_nan() || reference.is_nan() {
            return value.is_nan() && reference.is_nan();
        }
        if value == reference {
            return true;
        }
        (value - reference).abs() <= self.abs + self.rel * reference.abs()
    }
}

/// Default float tolerance for baseline checks: values recomputed by the same code on another
/// machine or thread count may differ in the last bits of iterative solvers.
pub const DEFAULT_TOLERANCE: Tolerance = Tolerance { abs: 1e-12, rel: 1e-9 };

/// `[checks]`: how `polycmc check` compares tables with baselines.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ChecksSpec {
    /// Tolerance for float columns not listed in `columns`.
    #[serde(default = "default_tolerance")]
    pub default: Tolerance,
    /// Per-column tolerances.
    #[serde(default)]
    pub columns: std::collections::BTreeMap<String, Tolerance>,
    /// Columns never compared (timings, iteration counts of nondeterministic solvers).
    #[serde(default)]
    pub ignore: Vec<String>,
    /// Tables to compare (all tables if empty).
    #[serde(default)]
    pub tables: Vec<String>,
}

fn default_tolerance() -> Tolerance {
    DEFAULT_TOLERANCE
}

impl Default for ChecksSpec {
    fn default() -> Self {
        ChecksSpec { default: DEFAULT_TOLERANCE, columns: Default::default(), ignore: Vec::new(), tables: Vec::new() }
    }
}

/// `[[expect]]`: an independent reference value a table cell must reproduce.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ExpectSpec {
    /// Table.
    pub table: String,
    /// Exact-match row filter; must select at least one row.
    #[serde(default, rename = "where")]
    pub filter: toml::Table,
    /// Column compared.
    pub column: String,
    /// Reference value (number, string or bool).
    pub value: toml::Value,
    /// Absolute tolerance (numbers).
    #[serde(default)]
    pub abs: f64,
    /// Relative tolerance (numbers).
    #[serde(default)]
    pub rel: f64,
    /// Where the reference comes from.
    pub reason: Option<String>,
}
