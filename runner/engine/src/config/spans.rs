//! Byte spans of every key in a TOML document, by dotted path, for error messages with
//! line/column. Paths look like `params.n`, `sweep.zip[0].k`, `plots[1].x`.

use std::collections::HashMap;

use toml::de::{DeTable, DeValue};

/// Spans of keys (start of the key) and values in one source text.
#[derive(Debug, Default, Clone)]
pub struct SpanIndex {
    keys: HashMap<String, usize>,
    text_lines: Vec<usize>,
}

impl SpanIndex {
    /// Indexes `text`; a text that does not parse yields an empty index (its parse error is
    /// reported elsewhere).
    pub fn new(text: &str) -> Self {
        let mut index = SpanIndex { keys: HashMap::new(), text_lines: line_starts(text) };
        if let Ok(doc) = DeTable::parse(text) {
            index.walk_table("", doc.get_ref());
        }
        index
    }

    fn walk_table(&mut self, prefix: &str, table: &DeTable<'_>) {
        for (k, v) in table.iter() {
            let path = if prefix.is_empty() { k.get_ref().to_string() } else { format!("{prefix}.{}", k.get_ref()) };
            self.keys.entry(path.clone()).or_insert(k.span().start);
            self.walk_value(&path, v.get_ref(), v.span().start);
        }
    }

    fn walk_value(&mut self, path: &str, value: &DeValue<'_>, start: usize) {
        match value {
            DeValue::Table(t) => self.walk_table(path, t),
            DeValue::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    let p = format!("{path}[{i}]");
                    self.keys.entry(p.clone()).or_insert(item.span().start);
                    self.walk_value(&p, item.get_ref(), item.span().start);
                }
            }
            _ => {
                let _ = start;
            }
        }
    }

    /// 1-based line and column of the key at `path`, if it is in the file.
    pub fn line_col(&self, path: &str) -> Option<(usize, usize)> {
        self.keys.get(path).map(|&b| self.offset_to_line_col(b))
    }

    /// 1-based line and column of a byte offset.
    pub fn offset_to_line_col(&self, offset: usize) -> (usize, usize) {
        let line = self.text_lines.partition_point(|&s| s <= offset).max(1);
        (line, offset - self.text_lines[line - 1] + 1)
    }
}

fn line_starts(text: &str) -> Vec<usize> {
    std::iter::once(0).chain(text.match_indices('\n').map(|(i, _)| i + 1)).collect()
}
