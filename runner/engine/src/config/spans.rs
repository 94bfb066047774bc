//! Byte spans of every key in a TOML document, by dotted path, for error messages with
//! line/column. Paths look like `params.n`, `sweep.zip[0].k`, `plots[1].x`.

use std::collections::HashMap;

use toml::de::{DeTable, DeValue};

/// Spans of keys (start of the key to the end of its value) in one source text.
#[derive(Debug, Default, Clone)]
pub struct SpanIndex {
    keys: HashMap<String, (usize, usize)>,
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
            self.keys.entry(path.clone()).or_insert((k.span().start, v.span().end.max(k.span().end)));
            self.walk_value(&path, v.get_ref());
        }
    }

    fn walk_value(&mut self, path: &str, value: &DeValue<'_>) {
        match value {
            DeValue::Table(t) => self.walk_table(path, t),
            DeValue::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    let p = format!("{path}[{i}]");
                    self.keys.entry(p.clone()).or_insert((item.span().start, item.span().end));
                    self.walk_value(&p, item.get_ref());
                }
            }
            _ => {}
        }
    }

    /// 1-based line and column of the key at `path`, if it is in the file.
    pub fn line_col(&self, path: &str) -> Option<(usize, usize)> {
        self.keys.get(path).map(|&(b, _)| self.offset_to_line_col(b))
    }

    /// The position of `path`, or else of its nearest ancestor written in the file (a key the
    /// file omits, like a missing required parameter, is reported at its table), or else of
    /// `fallback` (e.g. `kind`), or else the start of the file.
    pub fn locate(&self, path: &str, fallback: &str) -> Option<(usize, usize)> {
        let mut p = path;
        loop {
            if let Some(lc) = self.line_col(p) {
                return Some(lc);
            }
            match p.rfind(['.', '[']) {
                Some(i) => p = &p[..i],
                None => return self.line_col(fallback).or(Some((1, 1))),
            }
        }
    }

    /// The innermost key whose span (key to end of value) contains byte `offset`.
    pub fn path_at(&self, offset: usize) -> Option<&str> {
        self.keys
            .iter()
            .filter(|(_, &(s, e))| s <= offset && offset < e.max(s + 1))
            .min_by_key(|(p, &(s, e))| (e - s, std::cmp::Reverse(p.len())))
            .map(|(p, _)| p.as_str())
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_positions_and_innermost_key() {
        let text = "name = \"a\"\n[params]\nn = 3\n[[sweep.zip]]\nk = [1, 2]\n[[plots]]\nx = 7\n";
        let s = SpanIndex::new(text);
        assert_eq!(s.line_col("params.n"), Some((3, 1)));
        assert_eq!(s.line_col("sweep.zip[0].k"), Some((5, 1)));
        assert_eq!(s.locate("params.missing", "name"), Some((2, 2)));
        assert_eq!(s.locate("nothing.here", "name"), Some((1, 1)));
        assert_eq!(s.path_at(text.find('7').unwrap()), Some("plots[0].x"));
        assert_eq!(s.path_at(text.find("2]").unwrap()), Some("sweep.zip[0].k[1]"));
    }
}
