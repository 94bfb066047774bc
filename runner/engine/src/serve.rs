//! `polycmc serve DIR`: a read-only HTTP server (tiny_http) for a report tree, plus `/__progress`,
//! the done/total of every experiment under DIR whose run is writing `.progress.json`.
//!
//! Only files under DIR are served: the request path is percent-decoded once, then any `.` or
//! `..` segment, backslash, NUL or hidden (dot) name is refused, and the file's canonical path
//! (symlinks resolved) must lie under DIR's. A directory is served as its `index.html` or not at
//! all (no listings). Methods other than GET and HEAD are refused. Bad requests get a 4xx; the
//! server keeps running. SIGINT/SIGTERM stop it cleanly (exit status 0).

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use tiny_http::{Header, Method, Request, Response, Server};

use crate::error::{Error, Result};
use crate::exec::PROGRESS_FILE;
use crate::report::html::{esc, page};

/// What a request resolves to.
#[derive(Debug, PartialEq)]
pub enum Target {
    /// A file under the root, by canonical path.
    File(PathBuf),
    /// A directory requested without the trailing `/`: redirect there.
    Redirect(String),
    /// The progress page (`/__progress`) or its JSON (`/__progress.json`).
    Progress { json: bool },
}

/// A refused request: status and reason.
#[derive(Debug, PartialEq)]
pub struct Refusal(pub u16, pub &'static str);

static STOP: AtomicBool = AtomicBool::new(false);

extern "C" fn on_signal(_: libc::c_int) {
    STOP.store(true, Ordering::SeqCst);
}

/// Serves `root` on `addr` until SIGINT or SIGTERM; `ready` gets the bound address (port 0 picks
/// a free one).
pub fn serve(root: &Path, addr: SocketAddr, ready: impl FnOnce(SocketAddr)) -> Result<()> {
    let root = root.canonicalize().map_err(|e| Error::io(root, e))?;
    if !root.is_dir() {
        return Err(Error::io(&root, "is not a directory"));
    }
    let server = Server::http(addr).map_err(|e| Error::Other(format!("cannot listen on {addr}: {e}")))?;
    let bound = server.server_addr().to_ip().ok_or_else(|| Error::Other("not an IP listener".into()))?;
    // SAFETY: the handler only stores to an atomic, which is async-signal-safe.
    let handler: extern "C" fn(libc::c_int) = on_signal;
    unsafe {
        libc::signal(libc::SIGINT, handler as libc::sighandler_t);
        libc::signal(libc::SIGTERM, handler as libc::sighandler_t);
    }
    ready(bound);
    while !STOP.load(Ordering::SeqCst) {
        match server.recv_timeout(Duration::from_millis(200)) {
            Ok(Some(request)) => answer(&root, request),
            Ok(None) => {}
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(Error::Other(format!("serve: {e}"))),
        }
    }
    Ok(())
}

fn answer(root: &Path, request: Request) {
    let response = if !matches!(request.method(), Method::Get | Method::Head) {
        text(405, "read-only server: only GET and HEAD")
    } else {
        match resolve(root, request.url()) {
            Ok(Target::File(path)) => match std::fs::read(&path) {
                Ok(bytes) => Response::from_data(bytes).with_header(header("Content-Type", content_type(&path))),
                Err(_) => text(404, "not found"),
            },
            Ok(Target::Redirect(to)) => text(301, "moved").with_header(header("Location", &to)),
            Ok(Target::Progress { json: true }) => Response::from_data(progress(root).to_string().into_bytes())
                .with_header(header("Content-Type", "application/json")),
            Ok(Target::Progress { json: false }) => Response::from_data(progress_page(root).into_bytes())
                .with_header(header("Content-Type", "text/html; charset=utf-8")),
            Err(Refusal(code, why)) => text(code, why),
        }
    };
    // tiny_http omits the body of a HEAD response itself. A client that hung up is its own problem, not the server's.
    let _ = request.respond(response.with_header(header("X-Content-Type-Options", "nosniff")));
}

fn text(code: u16, body: &str) -> Response<std::io::Cursor<Vec<u8>>> {
    Response::from_data(format!("{code} {body}\n").into_bytes())
        .with_status_code(code)
        .with_header(header("Content-Type", "text/plain; charset=utf-8"))
}

fn header(name: &str, value: &str) -> Header {
    Header::from_bytes(name.as_bytes(), value.as_bytes()).expect("ASCII header")
}

/// The file (or redirect, or progress page) the request target `raw` names under `root`
/// (canonical).
pub fn resolve(root: &Path, raw: &str) -> std::result::Result<Target, Refusal> {
    let path = raw.split(['?', '#']).next().unwrap_or("");
    if !path.starts_with('/') {
        return Err(Refusal(400, "request target must be an absolute path"));
    }
    let decoded = percent_decode(path).ok_or(Refusal(400, "malformed percent-encoding"))?;
    match decoded.as_str() {
        "/__progress" => return Ok(Target::Progress { json: false }),
        "/__progress.json" => return Ok(Target::Progress { json: true }),
        _ => {}
    }
    let mut rel = PathBuf::new();
    let segments: Vec<&str> = decoded[1..].split('/').collect();
    for (k, s) in segments.iter().enumerate() {
        if s.is_empty() && k + 1 < segments.len() {
            return Err(Refusal(400, "empty path segment"));
        }
        if *s == "." || *s == ".." || s.contains(['\\', '\0']) {
            return Err(Refusal(400, "path leaves the served directory"));
        }
        if s.starts_with('.') {
            return Err(Refusal(404, "not found"));
        }
        rel.push(s);
    }
    let full = root.join(&rel).canonicalize().map_err(|_| Refusal(404, "not found"))?;
    if !full.starts_with(root) {
        return Err(Refusal(403, "outside the served directory"));
    }
    if full.is_dir() {
        if !path.ends_with('/') {
            return Ok(Target::Redirect(format!("{path}/")));
        }
        let index = full.join("index.html");
        return if index.is_file() { Ok(Target::File(index)) } else { Err(Refusal(404, "no index.html here")) };
    }
    Ok(Target::File(full))
}

/// `%XX` decoded; None for a malformed escape or a result that is not UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

fn content_type(p: &Path) -> &'static str {
    match p.extension().and_then(|e| e.to_str()).unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "css" => "text/css",
        "js" => "text/javascript",
        "json" => "application/json",
        "csv" | "txt" | "toml" | "obj" | "mtx" => "text/plain; charset=utf-8",
        "png" => "image/png",
        "svg" => "image/svg+xml",
        _ => "application/octet-stream",
    }
}

/// The `.progress.json` of `root` and of each directory directly under it, as a JSON array.
pub fn progress(root: &Path) -> serde_json::Value {
    let mut dirs = vec![root.to_path_buf()];
    if let Ok(rd) = std::fs::read_dir(root) {
        let mut sub: Vec<PathBuf> = rd.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.is_dir()).collect();
        sub.sort();
        dirs.extend(sub);
    }
    let states = dirs
        .iter()
        .filter_map(|d| std::fs::read_to_string(d.join(PROGRESS_FILE)).ok())
        .filter_map(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .collect();
    serde_json::Value::Array(states)
}

fn progress_page(root: &Path) -> String {
    let mut rows = String::new();
    let states = progress(root);
    for s in states.as_array().into_iter().flatten() {
        let (done, total) = (s["done"].as_u64().unwrap_or(0), s["total"].as_u64().unwrap_or(0));
        let state = if s["finished"] == true { "finished" } else { "running" };
        rows.push_str(&format!(
            "<tr><td class=\"l\">{}</td><td>{done}/{total}</td><td>{}</td><td class=\"l\">{state}</td>\
<td class=\"l\"><progress max=\"{total}\" value=\"{done}\"></progress></td></tr>",
            esc(s["experiment"].as_str().unwrap_or("?")),
            s["failed"].as_u64().unwrap_or(0)
        ));
    }
    let body = if rows.is_empty() {
        "<p>No run under this directory has reported progress.</p>".to_string()
    } else {
        format!(
            "<table><thead><tr><th class=\"l\">experiment</th><th>done/total</th><th>failed</th><th class=\"l\">state</th>\
<th></th></tr></thead><tbody>{rows}</tbody></table>"
        )
    };
    page(
        "progress",
        &format!("<h1>Progress</h1><p>Reloads every 2 s.</p>{body}<script>setTimeout(function(){{location.reload();}},2000);</script>"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn traversal_and_hidden_names_are_refused() {
        let dir = std::env::temp_dir().join(format!("polycmc-serve-unit-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("e/.cache")).unwrap();
        std::fs::write(dir.join("e/index.html"), "x").unwrap();
        let root = dir.canonicalize().unwrap();
        assert_eq!(resolve(&root, "/e/"), Ok(Target::File(root.join("e/index.html"))));
        assert_eq!(resolve(&root, "/e?x=1"), Ok(Target::Redirect("/e/".into())));
        for bad in ["/../etc/passwd", "/e/%2e%2e/%2E%2E/etc", "/e/..%2fx", "/%5c..", "/%00", "/%zz", "x"] {
            assert_eq!(resolve(&root, bad).map_err(|r| r.0 / 100), Err(4), "{bad}");
        }
        assert_eq!(resolve(&root, "/e/.cache/"), Err(Refusal(404, "not found")));
        assert_eq!(resolve(&root, "/"), Err(Refusal(404, "no index.html here")));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
