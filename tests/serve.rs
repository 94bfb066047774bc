//! `polycmc serve DIR` over real sockets: it binds to 127.0.0.1 by default, serves a report page
//! and a mesh byte for byte, redirects a directory to its `/`, shows a run's progress, and refuses
//! with a 4xx — and keeps serving — every way out of DIR: `..`, `%2e%2e` in either case, an
//! encoded slash, a symlink to a file or directory outside, hidden files, a directory without
//! index.html (no listings), writing methods, a malformed request. SIGTERM stops it with status 0.

mod common;

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Command, Stdio};

use common::{polycmc, project_root, OutputText, Sandbox, BIN};

/// Sends `request` verbatim (no client-side normalisation of the path) and returns the status
/// code, the headers and the body.
fn send(addr: &str, request: &str) -> (u16, String, Vec<u8>) {
    let mut s = TcpStream::connect(addr).unwrap();
    s.write_all(request.as_bytes()).unwrap();
    let mut raw = Vec::new();
    s.read_to_end(&mut raw).unwrap();
    let split = raw.windows(4).position(|w| w == b"\r\n\r\n").unwrap_or(raw.len());
    let head = String::from_utf8_lossy(&raw[..split]).into_owned();
    let code = head.split(' ').nth(1).and_then(|c| c.parse().ok()).unwrap_or(0);
    (code, head, raw.get(split + 4..).unwrap_or_default().to_vec())
}

fn get(addr: &str, target: &str) -> (u16, String, Vec<u8>) {
    send(addr, &format!("GET {target} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n"))
}

#[test]
fn serve_answers_inside_dir_only_and_stops_cleanly() {
    let sb = Sandbox::new("serve");
    let out = sb.path("out");
    // A real run (and its report) as the served tree.
    let file = project_root().join("experiments/ci/hierarchy.toml");
    let run = polycmc(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--report", "-q"]);
    assert!(run.status.success(), "{}", run.stderr_text());
    let mesh = b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    std::fs::write(out.join("ci_hierarchy/m.ply"), mesh).unwrap();
    std::fs::write(sb.path("secret.txt"), "secret").unwrap();
    std::os::unix::fs::symlink(sb.path("secret.txt"), out.join("link.txt")).unwrap();
    std::os::unix::fs::symlink(sb.path(""), out.join("up")).unwrap();
    std::fs::create_dir_all(out.join("empty")).unwrap();

    let mut child = Command::new(BIN)
        .args(["serve", out.to_str().unwrap(), "--port", "0"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    let mut line = String::new();
    stdout.read_line(&mut line).unwrap();
    let addr =
        line.split("http://").nth(1).and_then(|s| s.split('/').next()).unwrap_or_else(|| panic!("{line}")).to_string();
    assert!(addr.starts_with("127.0.0.1:"), "loopback by default: {line}");

    let index = std::fs::read(out.join("ci_hierarchy/index.html")).unwrap();
    let (code, head, body) = get(&addr, "/ci_hierarchy/index.html");
    assert_eq!((code, body.as_slice()), (200, index.as_slice()));
    assert!(head.contains("text/html"), "{head}");
    assert_eq!(get(&addr, "/ci_hierarchy/").2, index, "a directory is its index.html");
    let (code, head, _) = get(&addr, "/ci_hierarchy?x=1");
    assert!(code == 301 && head.contains("Location: /ci_hierarchy/"), "{head}");
    assert_eq!(get(&addr, "/ci_hierarchy/m.ply").2, mesh.to_vec(), "a mesh byte for byte");
    assert_eq!(get(&addr, "/ci%5Fhierarchy/m%2Eply").0, 200, "encoded ordinary characters");
    let (code, head, _) = send(&addr, "HEAD /ci_hierarchy/m.ply HTTP/1.1\r\nConnection: close\r\n\r\n");
    assert_eq!(code, 200, "{head}");

    // The run's progress: the finished state of every experiment with a .progress.json.
    let (code, _, body) = get(&addr, "/__progress.json");
    let progress: serde_json::Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(code, 200);
    let points = std::fs::read_to_string(out.join("ci_hierarchy/points.csv")).unwrap().lines().count() - 1;
    assert_eq!(progress[0]["experiment"], "ci_hierarchy");
    assert_eq!(
        (progress[0]["done"].as_u64(), progress[0]["total"].as_u64()),
        (Some(points as u64), Some(points as u64))
    );
    assert_eq!(progress[0]["finished"], true);
    let page = String::from_utf8(get(&addr, "/__progress").2).unwrap();
    assert!(page.contains(&format!("<td>{points}/{points}</td>")), "{page}");

    for (target, why) in [
        ("/../secret.txt", "dot-dot"),
        ("/ci_hierarchy/../../secret.txt", "dot-dot below a directory"),
        ("/%2e%2e/secret.txt", "encoded dot-dot"),
        ("/%2E%2E%2Fsecret.txt", "encoded dot-dot and slash"),
        ("/ci_hierarchy/%2e%2e/%2e%2e/secret.txt", "encoded, nested"),
        ("/..%5csecret.txt", "backslash"),
        ("/link.txt", "symlink to a file outside"),
        ("/up/secret.txt", "symlink to a directory outside"),
        ("/ci_hierarchy/.cache/", "hidden directory"),
        ("/ci_hierarchy/.progress.json", "hidden file"),
        ("/", "no listing of DIR"),
        ("/empty/", "no listing of a directory without index.html"),
        ("/nope.html", "missing"),
        ("/%zz", "malformed escape"),
        ("/%ff", "not UTF-8"),
        ("/a%00b", "NUL"),
        ("*", "not a path"),
    ] {
        let (code, _, body) = get(&addr, target);
        assert!((400..500).contains(&code), "{target} ({why}): {code}");
        assert!(!String::from_utf8_lossy(&body).contains("secret"), "{target}");
    }
    for method in ["POST", "PUT", "DELETE", "PATCH"] {
        let (code, _, _) = send(
            &addr,
            &format!("{method} /ci_hierarchy/m.ply HTTP/1.1\r\nContent-Length: 1\r\nConnection: close\r\n\r\nx"),
        );
        assert_eq!(code, 405, "{method}");
    }
    assert_eq!(std::fs::read(out.join("ci_hierarchy/m.ply")).unwrap(), mesh.to_vec(), "nothing written");
    let (code, _, _) = send(&addr, "GARBAGE\r\n\r\n");
    assert!(code == 0 || (400..500).contains(&code), "malformed request line: {code}");
    assert_eq!(get(&addr, "/ci_hierarchy/index.html").0, 200, "still serving after the bad requests");

    let kill = Command::new("kill").args(["-TERM", &child.id().to_string()]).status().unwrap();
    assert!(kill.success());
    let status = child.wait().unwrap();
    let mut rest = String::new();
    stdout.read_to_string(&mut rest).unwrap();
    assert!(status.success(), "exit {status:?}");
    assert_eq!(rest.trim(), "stopped");
}
