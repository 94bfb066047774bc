//! The HTML report in a real browser: `polycmc run --report` on an aggregate file, then headless
//! Chromium loads every page and checks that the page logs no console message, that every image
//! decodes (naturalWidth > 0) and that every link resolves; a screenshot is written. Without
//! Chromium the browser part says SKIPPED (and fails if POLYCMC_REQUIRE_BROWSER is set); the
//! file-level checks (every href/src exists on disk, content present) always run.

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use common::{polycmc, project_root, OutputText, Sandbox};

/// Every `href="…"` and `src="…"` value of a page (the report writes only double-quoted ones).
fn references(html: &str) -> Vec<String> {
    let mut out = Vec::new();
    for attr in ["href=\"", "src=\""] {
        for part in html.split(attr).skip(1) {
            out.push(part.split('"').next().unwrap().to_string());
        }
    }
    out
}

fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() + 1 {
            out.push(u8::from_str_radix(&s[i + 1..i + 3], 16).unwrap());
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).unwrap()
}

/// The report pages reachable from `index` (itself, experiment pages, point listings), each with
/// every local reference checked to exist; no reference leaves the output tree or the machine.
fn crawl(index: &Path) -> Vec<PathBuf> {
    let mut pages = vec![index.canonicalize().unwrap()];
    let mut k = 0;
    while k < pages.len() {
        let page = pages[k].clone();
        k += 1;
        let html = std::fs::read_to_string(&page).unwrap();
        for r in references(&html) {
            assert!(!r.contains("://") && !r.starts_with("//"), "{}: external reference {r}", page.display());
            if r.starts_with("data:") {
                continue;
            }
            let target = page.parent().unwrap().join(percent_decode(&r));
            assert!(target.is_file(), "{}: {r} does not resolve", page.display());
            let target = target.canonicalize().unwrap();
            if r.ends_with(".html") && !pages.contains(&target) {
                pages.push(target);
            }
        }
    }
    pages
}

const DEMO: &str = r#"
[[plots]]
name = "deviation"
table = "adaptive"
x = "triangles"
y = "max_deviation"
x_log = true
y_log = true

[[expect]]
table = "adaptive"
column = "chi"
value = 3
reason = "deliberately wrong: the report must show this as FAIL"
"#;

fn harness(page: &Path) -> String {
    format!(
        r#"<!DOCTYPE html><html><body><pre id="result">pending</pre>
<iframe id="f" src="{}" width="1200" height="900"></iframe>
<script>
document.getElementById('f').onload = function () {{
  var out = {{images: [], links: [], errors: []}};
  try {{
    var d = this.contentDocument;
    d.querySelectorAll('img').forEach(function (im) {{
      im.loading = 'eager';
      out.images.push([im.getAttribute('src'), im.complete && im.naturalWidth > 0]);
    }});
    d.querySelectorAll('a[href]').forEach(function (a) {{
      var ok;
      try {{ var x = new XMLHttpRequest(); x.open('GET', a.href, false); x.send(); ok = x.responseText.length > 0; }}
      catch (e) {{ ok = false; }}
      out.links.push([a.getAttribute('href'), ok]);
    }});
  }} catch (e) {{ out.errors.push(String(e)); }}
  document.getElementById('result').textContent = 'RESULT' + JSON.stringify(out) + 'END';
}};
</script></body></html>"#,
        url_of(page)
    )
}

fn url_of(p: &Path) -> String {
    format!("file://{}", p.display()).replace(' ', "%20")
}

fn chromium() -> Option<PathBuf> {
    let p =
        std::env::var_os("POLYCMC_CHROMIUM").map(PathBuf::from).unwrap_or_else(|| PathBuf::from("/usr/bin/chromium"));
    p.is_file().then_some(p)
}

fn run_chromium(exe: &Path, profile: &Path, args: &[String]) -> (String, String) {
    let out = Command::new(exe)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--allow-file-access-from-files",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .output()
        .expect("chromium starts");
    assert!(out.status.success(), "chromium failed: {}", out.stderr_text());
    (out.stdout_text(), out.stderr_text())
}

#[test]
fn report_pages_load_in_a_browser() {
    let sb = Sandbox::new("report");
    let root = project_root();
    let hierarchy = std::fs::read_to_string(root.join("experiments/ci/hierarchy.toml")).unwrap();
    sb.write("exp/demo.toml", &(hierarchy.replace("name = \"ci_hierarchy\"", "name = \"report_demo\"") + DEMO));
    let waves = root.join("experiments/ci/wave_textures.toml");
    let agg = sb.write("exp/all.toml", &format!("include = [\"demo.toml\", {:?}]\n", waves.display().to_string()));
    let out = sb.path("out");
    let run = polycmc(&["run", agg.to_str().unwrap(), "--out", out.to_str().unwrap(), "--report", "-q"]);
    assert_eq!(run.status.code(), Some(3), "the deliberately wrong expectation fails: {}", run.stderr_text());
    let index = out.join("all/index.html");
    assert!(run.stdout_text().contains(&format!("report: {}", index.display())), "{}", run.stdout_text());

    let pages = crawl(&index);
    let demo = std::fs::read_to_string(out.join("report_demo/index.html")).unwrap();
    for needle in
        ["deviation.png", "adaptive.csv", "FAIL", "deliberately wrong", "No baseline", "git_commit", "mode=adaptive"]
    {
        assert!(demo.contains(needle), "report_demo page lacks {needle}");
    }
    let waves_page = std::fs::read_to_string(out.join("ci_wave_textures/index.html")).unwrap();
    assert!(waves_page.contains("match the baseline"), "the committed CI baseline matches");
    assert!(waves_page.contains(".png\" alt="), "point images are shown");
    // The index, two experiment pages, a listing per wave point with artefacts (3; the hierarchy
    // points write none).
    assert_eq!(pages.len(), 1 + 2 + 3, "pages reached: {pages:?}");

    let Some(exe) = chromium() else {
        assert!(
            std::env::var_os("POLYCMC_REQUIRE_BROWSER").is_none(),
            "POLYCMC_REQUIRE_BROWSER is set but no chromium at /usr/bin/chromium (or $POLYCMC_CHROMIUM)"
        );
        // Straight to stderr, past the test harness' capture, so the skip is visible.
        let _ = writeln!(
            std::io::stderr(),
            "SKIPPED: browser checks of the report (no /usr/bin/chromium; .ci/install-chromium installs it)"
        );
        return;
    };
    for (k, page) in pages.iter().enumerate() {
        let h = sb.write(&format!("harness/{k}.html"), &harness(page));
        let (dom, log) = run_chromium(
            &exe,
            &sb.path(&format!("profile-{k}")),
            &["--virtual-time-budget=15000".into(), "--dump-dom".into(), url_of(&h)],
        );
        let console: Vec<&str> = log.lines().filter(|l| l.contains(":CONSOLE")).collect();
        assert!(console.is_empty(), "{}: console messages {console:?}", page.display());
        let json = dom
            .split("RESULT")
            .nth(1)
            .and_then(|s| s.split("END").next())
            .unwrap_or_else(|| panic!("{}: no result in {dom}", page.display()));
        let v: serde_json::Value = serde_json::from_str(&json.replace("&quot;", "\"").replace("&amp;", "&")).unwrap();
        assert_eq!(v["errors"].as_array().unwrap().len(), 0, "{}: {}", page.display(), v["errors"]);
        for im in v["images"].as_array().unwrap() {
            assert_eq!(im[1], true, "{}: image {} did not load", page.display(), im[0]);
        }
        for a in v["links"].as_array().unwrap() {
            assert_eq!(a[1], true, "{}: link {} does not resolve", page.display(), a[0]);
        }
        if k == 0 {
            assert!(!v["links"].as_array().unwrap().is_empty());
        }
    }
    let shot = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("report-screenshot.png");
    let _ = std::fs::remove_file(&shot);
    run_chromium(
        &exe,
        &sb.path("profile-shot"),
        &[
            "--window-size=1280,2400".into(),
            "--hide-scrollbars".into(),
            format!("--screenshot={}", shot.display()),
            url_of(&out.join("report_demo/index.html")),
        ],
    );
    let png = std::fs::read(&shot).expect("screenshot written");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 1280, "screenshot width");
    let _ = writeln!(std::io::stderr(), "report screenshot: {}", shot.display());
}
