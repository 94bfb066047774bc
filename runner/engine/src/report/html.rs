//! HTML building blocks of the report: escaping, the page skeleton (inline CSS and a few lines
//! of plain JavaScript for table pages — no framework, no network), and tables.

use crate::output::table::Table;

/// Rows per table page.
pub const PAGE_ROWS: usize = 50;

/// Escapes text for HTML element content and attribute values.
pub fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            _ => o.push(c),
        }
    }
    o
}

/// Percent-encodes a relative path for `href`/`src` (keeps `/`, unreserved characters and `=`).
pub fn url(path: &str) -> String {
    let mut o = String::new();
    for b in path.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/=+".contains(&b) {
            o.push(b as char);
        } else {
            o.push_str(&format!("%{b:02X}"));
        }
    }
    o
}

const STYLE: &str = "body{font-family:DejaVu Sans,Verdana,sans-serif;margin:2em;max-width:1200px;color:#222}\
h1{font-size:1.6em}h2{font-size:1.25em;margin-top:2em;border-bottom:1px solid #ccc}\
table{border-collapse:collapse;margin:.5em 0;font-size:.85em}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right;white-space:nowrap}.wrap{overflow-x:auto}\
th{background:#eee}td.l,th.l{text-align:left;white-space:normal}.ok{color:#070}.na{color:#666;font-style:italic}.fail{color:#b00;font-weight:bold}\
figure{display:inline-block;margin:.5em;vertical-align:top}figure img{max-width:560px;border:1px solid #ddd}\
figcaption{font-size:.85em;max-width:560px}.pager button{margin:0 .3em}code{background:#f4f4f4}";

const SCRIPT: &str = "document.querySelectorAll('table.paged').forEach(function(t){\
var pages=t.querySelectorAll('tbody');if(pages.length<2)return;var cur=0;\
var nav=document.createElement('div');nav.className='pager';\
var label=document.createElement('span');\
function show(k){cur=Math.max(0,Math.min(pages.length-1,k));\
pages.forEach(function(p,i){p.hidden=i!==cur;});label.textContent='page '+(cur+1)+' of '+pages.length;}\
[['first',function(){show(0);}],['previous',function(){show(cur-1);}],['next',function(){show(cur+1);}],\
['last',function(){show(pages.length-1);}]].forEach(function(b){var e=document.createElement('button');\
e.textContent=b[0];e.onclick=b[1];nav.appendChild(e);});nav.appendChild(label);t.parentNode.parentNode.insertBefore(nav,t.parentNode);show(0);});";

/// A complete page with `title` and `body`.
pub fn page(title: &str, body: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title>\
<link rel=\"icon\" href=\"data:,\"><style>{STYLE}</style></head>\n<body>\n{body}\n<script>{SCRIPT}</script>\n</body></html>\n",
        esc(title)
    )
}

/// A table whose cells are already HTML, split into pages of [`PAGE_ROWS`] rows (one `<tbody>`
/// each; the script shows one at a time, without script all are shown).
pub fn html_table(columns: &[String], rows: &[Vec<String>]) -> String {
    let mut s = String::from("<div class=\"wrap\"><table class=\"paged\"><thead><tr>");
    for c in columns {
        s.push_str(&format!("<th>{}</th>", esc(c)));
    }
    s.push_str("</tr></thead>");
    for chunk in rows.chunks(PAGE_ROWS) {
        s.push_str("<tbody>");
        for r in chunk {
            s.push_str("<tr>");
            for cell in r {
                let class =
                    if crate::output::table::parse_number(strip_tags(cell)).is_some() { "" } else { " class=\"l\"" };
                s.push_str(&format!("<td{class}>{cell}</td>"));
            }
            s.push_str("</tr>");
        }
        s.push_str("</tbody>");
    }
    s.push_str("</table></div>\n");
    s
}

fn strip_tags(s: &str) -> &str {
    if s.starts_with('<') {
        ""
    } else {
        s
    }
}

/// A result table as escaped HTML.
pub fn data_table(t: &Table) -> String {
    let rows: Vec<Vec<String>> = t.rows.iter().map(|r| r.iter().map(|c| esc(c)).collect()).collect();
    html_table(&t.columns, &rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_are_paged_and_escaped() {
        let t = Table {
            name: "t".into(),
            columns: vec!["a<b".into()],
            rows: (0..2 * PAGE_ROWS + 1).map(|i| vec![format!("{i}&")]).collect(),
        };
        let h = data_table(&t);
        assert_eq!(h.matches("<tbody>").count(), 3, "{} rows in pages of {PAGE_ROWS}", t.rows.len());
        assert!(h.contains("<th>a&lt;b</th>") && h.contains(">100&amp;</td>"));
        assert_eq!(url("003-n=1/a b#.png"), "003-n=1/a%20b%23.png");
    }
}
