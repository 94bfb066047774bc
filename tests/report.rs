//! The HTML report in a real browser: `polycmc run --report` on an aggregate file, then headless
//! Chromium loads every page and checks that the page logs no console message, that every image
//! decodes (naturalWidth > 0) and that every link resolves; a screenshot is written. Without
//! Chromium the browser part says SKIPPED (and fails if POLYCMC_REQUIRE_BROWSER is set); the
//! file-level checks (every href/src exists on disk, content present) always run.

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};

use common::{chromium, polycmc, project_root, run_chromium, OutputText, Sandbox};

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
            &["--allow-file-access-from-files"],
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
        &["--allow-file-access-from-files"],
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

/// Text content of an HTML fragment: tags removed, the entities the report (and a browser's
/// serialization) writes decoded.
fn text(html: &str) -> String {
    let mut out = String::new();
    let mut in_tag = false;
    for c in html.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            c if !in_tag => out.push(c),
            _ => {}
        }
    }
    out.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"").replace("&#39;", "'").replace("&amp;", "&")
}

/// The body rows of the first table after `heading` (or of the first table if `heading` is
/// empty), each as the inner HTML of its cells.
fn table_rows(html: &str, heading: &str) -> Vec<Vec<String>> {
    let from = html.find(heading).unwrap_or_else(|| panic!("no {heading} in the page"));
    let table = &html[from..];
    let table = &table[table.find("<table").unwrap()..];
    let table = &table[..table.find("</table>").unwrap()];
    let body = &table[table.find("</thead>").unwrap()..];
    body.split("<tr>")
        .skip(1)
        .map(|row| {
            let row = &row[..row.find("</tr>").unwrap()];
            row.split("<td")
                .skip(1)
                .map(|cell| {
                    let inner = &cell[cell.find('>').unwrap() + 1..];
                    inner[..inner.find("</td>").unwrap()].to_string()
                })
                .collect()
        })
        .collect()
}

/// A page as the browser shows it (its DOM after the script ran), or as written when there is no
/// browser.
fn shown(exe: Option<&Path>, profile: &Path, page: &Path) -> String {
    match exe {
        Some(exe) => {
            run_chromium(
                exe,
                &["--allow-file-access-from-files"],
                profile,
                &["--virtual-time-budget=5000".into(), "--dump-dom".into(), url_of(page)],
            )
            .0
        }
        None => std::fs::read_to_string(page).unwrap(),
    }
}

/// `name` and `description` of every experiment file an aggregate includes (recursively), in
/// order.
fn included(aggregate: &Path) -> Vec<(String, String)> {
    let t: toml::Table = std::fs::read_to_string(aggregate).unwrap().parse().unwrap();
    let Some(files) = t.get("include") else {
        return vec![(t["name"].as_str().unwrap().to_string(), t["description"].as_str().unwrap().to_string())];
    };
    let dir = aggregate.parent().unwrap();
    files.as_array().unwrap().iter().flat_map(|f| included(&dir.join(f.as_str().unwrap()))).collect()
}

/// What the report says, read as a user reads it — in the browser's DOM — against counts this
/// test takes from the run's CSV files itself: every CI experiment of experiments/ci/all.toml
/// (all its expectations hold) and a copy of ci_topology with one expectation made to fail.
#[test]
fn report_says_what_the_run_files_say() {
    let exe = chromium();
    if exe.is_none() {
        assert!(
            std::env::var_os("POLYCMC_REQUIRE_BROWSER").is_none(),
            "POLYCMC_REQUIRE_BROWSER is set but no chromium"
        );
        let _ = writeln!(std::io::stderr(), "SKIPPED: browser rendering of the report (the pages are read as written)");
    }
    let sb = Sandbox::new("report-says");
    let root = project_root();
    let ci = root.join("experiments/ci/all.toml");
    let topology = std::fs::read_to_string(root.join("experiments/ci/topology.toml")).unwrap();
    // The second expectation (χ of the pretzel = −2) made to fail; its reason stays.
    let red =
        topology.replace("name = \"ci_topology\"", "name = \"red_topology\"").replace("value = -2\n", "value = -3\n");
    assert_eq!(red.matches("value = -3\n").count(), 1);
    sb.write("exp/red_topology.toml", &red);
    let agg = sb.write("exp/all.toml", &format!("include = [{:?}, \"red_topology.toml\"]\n", ci.display().to_string()));
    let out = sb.path("out");
    let start = std::time::Instant::now();
    let run = polycmc(&["run", agg.to_str().unwrap(), "--out", out.to_str().unwrap(), "--report", "-q"]);
    assert_eq!(run.status.code(), Some(3), "only the failing expectation fails: {}", run.stderr_text());
    let _ = writeln!(std::io::stderr(), "CI experiments run and reported in {:.1} s", start.elapsed().as_secs_f64());

    let mut experiments = included(&ci);
    assert!(experiments.len() >= 20, "CI experiments: {}", experiments.len());
    let (_, red_description) = included(&agg).pop().unwrap();
    experiments.push(("red_topology".into(), red_description));

    // The index: one row per experiment, every number equal to the CSVs' counts.
    let index = shown(exe.as_deref(), &sb.path("profile-index"), &out.join("all/index.html"));
    let rows = table_rows(&index, "");
    assert_eq!(rows.len(), experiments.len(), "one index row per experiment");
    for ((name, description), row) in experiments.iter().zip(&rows) {
        let dir = out.join(name);
        let points = common::csv_records(&dir.join("points.csv"));
        let failed = points.iter().filter(|p| p["status"] == "failed").count();
        let expectations = common::csv_records(&dir.join("expectations.csv"));
        let hold = expectations.iter().filter(|e| e["ok"] == "true").count();
        assert_eq!(text(&row[0]), *name);
        assert_eq!(text(&row[2]), points.len().to_string(), "{name}: points");
        let says = format!("{} points, {failed} failed; {hold}/{} expectations hold", points.len(), expectations.len());
        assert_eq!(text(&row[3]), says, "{name}: status");
        let red = name == "red_topology";
        let class = if red { "class=\"fail\"" } else { "class=\"ok\"" };
        assert!(row[3].contains(class), "{name}: status shown with {class}: {}", row[3]);
        assert_eq!(text(&row[4]), *description, "{name}: the description is the file's");
        if !red {
            assert!(failed == 0 && hold == expectations.len(), "{name}: {says}");
            // Each CI page says all its expectations hold and shows no FAIL.
            let page = std::fs::read_to_string(dir.join("index.html")).unwrap();
            if !expectations.is_empty() {
                let n = expectations.len();
                assert!(page.contains(&format!("<p class=\"ok\">{n}/{n} expectations hold</p>")), "{name}");
            }
            assert!(!page.contains("FAIL"), "{name}: a FAIL on a page whose expectations all hold");
        }
    }

    // A page whose expectations all hold, as rendered.
    let csv = common::csv_records(&out.join("ci_topology/expectations.csv"));
    let n = csv.len();
    let page = shown(exe.as_deref(), &sb.path("profile-ok"), &out.join("ci_topology/index.html"));
    assert!(
        page.contains(&format!("<p class=\"ok\">{n}/{n} expectations hold</p>")),
        "ci_topology: {n}/{n} hold, ok style"
    );
    assert!(!page.contains("FAIL"));
    let shown_rows = table_rows(&page, "<h2>Expectations</h2>");
    assert_eq!(shown_rows.len(), n);
    assert!(shown_rows.iter().all(|r| text(&r[2]) == "pass" && r[2].contains("class=\"ok\"")));

    // The copy: exactly the failing expectation's rows are FAIL, each with its detail and reason.
    let csv = common::csv_records(&out.join("red_topology/expectations.csv"));
    let failing: Vec<_> = csv.iter().filter(|e| e["ok"] == "false").collect();
    assert!(!failing.is_empty() && failing.iter().all(|e| e["expect"] == "1"), "only expectation 1 fails");
    assert!(csv.iter().filter(|e| e["expect"] == "1").all(|e| e["ok"] == "false"));
    let page = shown(exe.as_deref(), &sb.path("profile-red"), &out.join("red_topology/index.html"));
    let hold = csv.len() - failing.len();
    assert!(page.contains(&format!("<p class=\"fail\">{hold}/{} expectations hold</p>", csv.len())));
    let shown_rows = table_rows(&page, "<h2>Expectations</h2>");
    assert_eq!(shown_rows.len(), csv.len(), "one line per expectation and row");
    for (r, e) in shown_rows.iter().zip(&csv) {
        let fail = e["ok"] == "false";
        assert_eq!(text(&r[0]), e["expect"]);
        assert_eq!(text(&r[1]), e["point"]);
        assert_eq!(text(&r[2]), if fail { "FAIL" } else { "pass" });
        assert!(r[2].contains(if fail { "class=\"fail\"" } else { "class=\"ok\"" }));
        assert_eq!(text(&r[3]), e["detail"]);
        if fail {
            assert!(e["detail"].contains("vs reference -3"), "{}", e["detail"]);
            assert_eq!(text(&r[4]), "genus-2 surface: χ = 2 − 2g = −2");
        } else {
            assert_eq!(text(&r[4]), "Thm 20 / Thm 42: exact up to rounding");
        }
    }
    assert_eq!(page.matches(">FAIL<").count(), failing.len());
}
