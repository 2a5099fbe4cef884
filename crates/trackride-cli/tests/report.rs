//! The HTML report of `trackride reproduce` and the `--plot` files: the report parsed (well-formed
//! enough, complete, self-contained) and rendered in headless Chromium (every table and figure laid
//! out with a size, no console messages); the plots are real images.
#![cfg(test)]
#![allow(missing_docs)]

mod common;

use common::{scratch, trackride};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The report, written once by `trackride reproduce` and shared by the tests of this file.
fn report_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = scratch("html");
        let out = trackride(&["reproduce", "--out", dir.to_str().unwrap()]);
        assert!(out.status.success(), "reproduce failed: {}", String::from_utf8_lossy(&out.stderr));
        dir
    })
}

fn count(haystack: &str, needle: &str) -> usize {
    haystack.matches(needle).count()
}

/// Every opening tag `<name` (followed by a space or `>`) has its closing tag, in order.
fn assert_balanced(html: &str, name: &str) {
    let open = format!("<{name}");
    let close = format!("</{name}>");
    let mut depth = 0i64;
    let mut rest = html;
    while let Some(i) = rest.find('<') {
        rest = &rest[i..];
        if rest.starts_with(&close) {
            depth -= 1;
            assert!(depth >= 0, "`{close}` without `{open}`");
        } else if rest.starts_with(&open) && rest[open.len()..].starts_with([' ', '>', '\n']) {
            depth += 1;
        }
        rest = &rest[1..];
    }
    assert_eq!(depth, 0, "unbalanced <{name}>");
}

/// The text between each `<name ...>` and its `</name>` (not nested).
fn elements<'a>(html: &'a str, name: &str) -> Vec<&'a str> {
    let (open, close) = (format!("<{name}"), format!("</{name}>"));
    let mut out = Vec::new();
    let mut rest = html;
    while let Some(i) = rest.find(&open) {
        let after = &rest[i..];
        let Some(j) = after.find(&close) else { break };
        out.push(&after[..j]);
        rest = &after[j + close.len()..];
    }
    out
}

/// The Chromium executable: `$CHROMIUM`, else the first of the usual names on `PATH`.
fn chromium() -> Option<PathBuf> {
    if let Some(path) = std::env::var_os("CHROMIUM") {
        return Some(PathBuf::from(path));
    }
    let path = std::env::var_os("PATH")?;
    let names = ["chromium", "chromium-browser", "google-chrome", "google-chrome-stable"];
    std::env::split_paths(&path).flat_map(|d| names.map(|n| d.join(n))).find(|p| p.is_file())
}

/// The browser to run, or `None` after printing a line that says the check is skipped.
///
/// The line goes straight to the process's stderr (the test harness captures only `eprintln!`),
/// so it shows in `cargo test` output. `TRACKRIDE_SKIP_BROWSER` skips even with a browser;
/// `TRACKRIDE_REQUIRE_BROWSER` (set by `.ci/run`) makes a missing browser a failure.
fn browser_or_visible_skip() -> Option<PathBuf> {
    use std::io::Write;
    let skip = |why: &str| {
        let line = format!("\nNOTE: headless-browser check of the report SKIPPED: {why}\n");
        let _ = std::io::stderr().write_all(line.as_bytes());
        None
    };
    if std::env::var_os("TRACKRIDE_SKIP_BROWSER").is_some() {
        return skip("TRACKRIDE_SKIP_BROWSER is set");
    }
    match chromium() {
        Some(browser) => Some(browser),
        None if std::env::var_os("TRACKRIDE_REQUIRE_BROWSER").is_some() => {
            panic!(
                "TRACKRIDE_REQUIRE_BROWSER is set but no Chromium was found (install Debian's `chromium` or set CHROMIUM=path)"
            )
        }
        None => skip("no Chromium found (install Debian's `chromium` or set CHROMIUM=path to run it)"),
    }
}

/// Loads `page` in headless Chromium and returns (the DOM after loading, the console messages).
/// A browser that has not finished within two minutes is killed and the test fails.
fn load_in_chromium(browser: &Path, page: &Path, profile: &Path) -> (String, Vec<String>) {
    let (dom, log) = (profile.join("dom.html"), profile.join("stderr.txt"));
    let mut child = Command::new(browser)
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--window-size=1280,900"])
        .args(["--enable-logging=stderr", "--v=0", "--dump-dom"])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!("file://{}", page.display()))
        .stdout(std::fs::File::create(&dom).unwrap())
        .stderr(std::fs::File::create(&log).unwrap())
        .spawn()
        .expect("run chromium");
    let start = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > std::time::Duration::from_secs(120) {
            let _ = child.kill();
            panic!("chromium did not finish loading {} within 120 s", page.display());
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    };
    let log = String::from_utf8_lossy(&std::fs::read(&log).unwrap()).into_owned();
    assert!(status.success(), "chromium failed: {log}");
    let console = log.lines().filter(|l| l.contains(":CONSOLE")).map(str::to_string).collect();
    (String::from_utf8_lossy(&std::fs::read(&dom).unwrap()).into_owned(), console)
}

/// Appended to a copy of the page: after layout, writes one line per table, figure and SVG —
/// its tag, id and rendered width × height in CSS pixels — into a `<pre>` that `--dump-dom` shows.
/// It also logs one console line, so the test knows console messages are captured at all.
const LAYOUT_PROBE: &str = r#"<pre id="layout-probe"></pre><script>
console.log("trackride-console-check");
const lines = [];
for (const e of document.querySelectorAll("table, figure, svg")) {
  const r = e.getBoundingClientRect();
  const id = e.id || (e.closest("[id]") || {}).id || "";
  lines.push(e.tagName.toLowerCase() + " " + id + " " + Math.round(r.width) + "x" + Math.round(r.height));
}
document.getElementById("layout-probe").textContent = "BEGIN\n" + lines.join("\n") + "\nEND";
</script></body>"#;

#[test]
fn the_report_renders_in_headless_chromium_without_console_messages() {
    let Some(browser) = browser_or_visible_skip() else { return };
    let dir = report_dir();
    let profile = scratch("chromium-profile");
    let index = dir.join("index.html");
    let html = std::fs::read_to_string(&index).unwrap();

    // The page itself, as written: it loads and logs nothing.
    let (dom, console) = load_in_chromium(&browser, &index, &profile);
    assert!(console.is_empty(), "console messages: {console:#?}");
    for tag in ["<table", "<figure", "<svg"] {
        assert_eq!(count(&dom, tag), count(&html, tag), "Chromium's DOM and the file differ in `{tag}`");
    }

    // A copy with the layout probe: every table, figure and SVG is laid out with a real size.
    let probe_page = dir.join("layout-probe.html");
    assert_eq!(count(&html, "</body>"), 1);
    std::fs::write(&probe_page, html.replace("</body>", LAYOUT_PROBE)).unwrap();
    let (dom, console) = load_in_chromium(&browser, &probe_page, &profile);
    let _ = std::fs::remove_file(&probe_page);
    let (check, others): (Vec<String>, Vec<String>) =
        console.into_iter().partition(|l| l.contains("trackride-console-check"));
    assert_eq!(check.len(), 1, "this Chromium does not log console messages to stderr: the check above proves nothing");
    assert!(others.is_empty(), "console messages: {others:#?}");
    let begin = dom.find("BEGIN\n").expect("the probe ran") + "BEGIN\n".len();
    let end = dom[begin..].find("\nEND").expect("the probe finished") + begin;
    let laid_out: Vec<&str> = dom[begin..end].lines().collect();
    assert_eq!(laid_out.len(), count(&html, "<table") + count(&html, "<figure") + count(&html, "<svg"));
    for line in &laid_out {
        let size = line.rsplit(' ').next().unwrap();
        let (w, h) = size.split_once('x').unwrap();
        let (w, h): (u32, u32) = (w.parse().unwrap(), h.parse().unwrap());
        assert!(w >= 100 && h >= 20, "rendered too small or not at all: {line}");
        if line.starts_with("svg") {
            assert!(w >= 300 && h >= 200, "a figure rendered smaller than readable: {line}");
        }
    }
    let _ = std::fs::remove_dir_all(&profile);
}

fn png_size(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "IHDR first");
    let be = |k: usize| u32::from_be_bytes([bytes[k], bytes[k + 1], bytes[k + 2], bytes[k + 3]]);
    (be(16), be(20))
}

#[test]
fn reproduce_writes_a_self_contained_html_report() {
    let dir = report_dir();
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();

    assert!(html.starts_with("<!DOCTYPE html>"));
    for tag in ["html", "head", "body", "section", "table", "thead", "tbody", "tr", "svg", "figure", "ul"] {
        assert_balanced(&html, tag);
    }

    // Self-contained: no network, no scripts, no external files.
    for forbidden in ["http://", "https://", "src=", "<script", "<link", "@import", "url("] {
        assert!(!html.contains(forbidden), "index.html contains `{forbidden}`");
    }

    // Summary at the top with the counts and the computation time.
    let summary = elements(&html, "section").into_iter().next().expect("a first section");
    assert!(summary.contains("id=\"summary\""));
    for word in ["within tolerance", "known deviations", "outside", "Computed in"] {
        assert!(summary.contains(word), "summary lacks `{word}`");
    }

    // Every table's section is there (the CSV files name them), each with a non-empty table.
    let mut ids: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok()?.file_name().to_str()?.strip_suffix(".csv").map(str::to_string))
        .collect();
    ids.sort();
    assert!(ids.len() >= 12, "expected the reproduced tables, got {ids:?}");
    for id in ["tables_5_2_to_5_5", "absorbed_power_vs_speed", "ride_limited_speed"] {
        assert!(ids.iter().any(|i| i == id), "no {id}.csv");
    }
    let sections = elements(&html, "section");
    for id in ids.iter().map(String::as_str).chain(["terrain_spectra"]) {
        let section = sections
            .iter()
            .find(|s| s.starts_with(&format!("<section id=\"{id}\"")))
            .unwrap_or_else(|| panic!("no section `{id}`"));
        assert!(section.contains("<h2>"), "section `{id}` has no heading");
        if id != "terrain_spectra" {
            let table = elements(section, "table");
            assert_eq!(table.len(), 1, "section `{id}` should hold one table");
            assert!(count(table[0], "<th>") >= 2, "table `{id}` has no header");
            assert!(count(table[0], "<td") >= 2, "table `{id}` is empty");
        }
    }

    // Absorbed power against speed: 4 models x 3 presets x 4 terrains x 8 speeds; the
    // ride-limited speed: 4 x 3 x 4 cases, then the roughness curve of Model IV on pasture.
    let rows = |id: &str| {
        let section = sections.iter().find(|s| s.starts_with(&format!("<section id=\"{id}\""))).unwrap();
        count(elements(section, "tbody")[0], "<tr>")
    };
    assert_eq!(rows("absorbed_power_vs_speed"), 384);
    assert!(rows("ride_limited_speed") > 48, "no roughness curve");
    let csv = std::fs::read_to_string(dir.join("absorbed_power_vs_speed.csv")).unwrap();
    assert!(csv.starts_with("model,vehicle,terrain,speed_kmh,vertical_w,horizontal_w,total_w\n"), "{csv}");
    assert!(csv.contains("\nIV,m113a1half,mvee-random,40.0,"), "last case missing");
    // The transients carry the driver's ISO 2631-1 VDV and crest factor; the VDV is positive.
    let csv = std::fs::read_to_string(dir.join("transients.csv")).unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",driver_vertical_vdv_m_s1_75,driver_vertical_wk_crest_factor"));
    for line in csv.lines().skip(1) {
        let vdv: f64 = line.split(',').rev().nth(1).unwrap().parse().unwrap();
        assert!(vdv > 0.0, "{line}");
    }
    let csv = std::fs::read_to_string(dir.join("ride_limited_speed.csv")).unwrap();
    assert!(csv.starts_with("model,vehicle,terrain,roughness_scale,rms_elevation_cm,ride_limited_speed_kmh,"), "{csv}");

    // Status cells are colour-coded.
    assert!(html.contains("<td class=\"ok\">within</td>"));
    assert!(html.contains("<td class=\"known\">known deviation</td>"));
    // Every published number is reproduced within the tests' tolerance or a listed deviation.
    assert!(!html.contains("<td class=\"bad\">OUTSIDE</td>"), "a published number outside tolerance and unlisted");

    // Figures: each SVG draws lines and has axis text; each has a caption.
    let svgs = elements(&html, "svg");
    assert!(svgs.len() >= 24, "expected at least 24 figures, got {}", svgs.len());
    for svg in &svgs {
        assert!(svg.contains("<polyline") || svg.contains("<path"), "an SVG without lines");
        assert!(count(svg, "<text") >= 5, "an SVG without axis text");
    }
    // Each figure in its section, as a file, and in report.md with its caption.
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    let mut expected: Vec<(String, &str)> = vec![
        ("terrain_spectra_thesis".into(), "terrain_spectra"),
        ("transmissibility_m113a1".into(), "table_4_17"),
        ("linearization_check_m113a1".into(), "fig_4_18_linearization_check"),
        ("transient_semicircle".into(), "transients"),
        ("ride_limited_speed_vs_roughness".into(), "ride_limited_speed"),
    ];
    for model in ["i", "ii", "iii", "iv"] {
        expected.push((format!("absorbed_power_bars_model_{model}"), "tables_5_2_to_5_5"));
        for vehicle in ["m113a1", "m113a2", "m113a1half"] {
            expected.push((format!("absorbed_power_vs_speed_{vehicle}_model_{model}"), "absorbed_power_vs_speed"));
        }
    }
    for (needle, section_id) in &expected {
        let section = sections.iter().find(|s| s.starts_with(&format!("<section id=\"{section_id}\""))).unwrap();
        assert!(section.contains(&format!("<figure id=\"{needle}\"")), "no figure `{needle}` in `{section_id}`");
        let file = dir.join("figures").join(format!("{needle}.svg"));
        let svg = std::fs::read_to_string(&file).unwrap_or_else(|_| panic!("{} missing", file.display()));
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        if needle.contains("_bars_") {
            // 3 presets x (thesis, trackride) x 4 terrains, and the legend.
            assert!(count(&svg, "<rect") >= 24 + 6, "bar chart `{needle}` without bars");
        }
        let line = report.lines().find(|l| l.contains(&format!("(figures/{needle}.svg)")));
        let line = line.unwrap_or_else(|| panic!("report.md lacks figure `{needle}`"));
        assert!(line.starts_with("**Figure ") && line.len() > 80, "figure `{needle}` without caption: {line}");
    }
    assert_eq!(count(&html, "<figcaption>"), svgs.len(), "a figure without caption");
    assert_eq!(count(&report, "](figures/"), svgs.len(), "report.md and index.html differ in figures");
}

/// The fields of one CSV line (quoted fields may hold commas).
fn csv_fields(line: &str) -> Vec<String> {
    let (mut fields, mut field, mut quoted) = (Vec::new(), String::new(), false);
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(std::mem::take(&mut field)),
            _ => field.push(c),
        }
    }
    fields.push(field);
    fields
}

/// The report keeps the readings apart and says which it uses: Tables 5.2–5.5 (compared with
/// the published values) the harmonic reading, the results without published values the
/// statistical one, the default of the commands, so that the report's ride-limited speeds and
/// windows, and its absorbed power against speed, are what `ride-limit` and `ride` print; each
/// ride-quality section names its reading and gives counts, not "mostly".
#[test]
fn ride_quality_sections_name_their_reading_and_match_the_commands() {
    let dir = report_dir();
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    let sections = elements(&html, "section");
    let section = |id: &str| *sections.iter().find(|s| s.starts_with(&format!("<section id=\"{id}\""))).unwrap();
    for (id, reading) in [
        ("tables_5_2_to_5_5", "harmonic reading"),
        ("absorbed_power_vs_speed", "statistical reading"),
        ("ride_limited_speed", "statistical reading"),
    ] {
        let s = section(id);
        let heading = elements(s, "h2")[0];
        assert!(heading.contains(reading), "section `{id}` does not name its reading in its heading: {heading}");
        assert!(s.contains(&format!("Reading: the {reading}")), "section `{id}` has no note on its reading");
    }
    let studies: Vec<&&str> = sections.iter().filter(|s| s.starts_with("<section id=\"study_ride_")).collect();
    assert!(!studies.is_empty());
    for s in studies {
        assert!(s.contains(" reading (") || s.contains("statistical (Gaussian"), "a ride study without its reading");
    }
    assert!(section("ride_limited_speed").contains("Of the 48 cases at roughness scale 1: "), "no counts");
    assert!(section("tables_5_2_to_5_5").contains(" of 192 entries; "), "no counts");

    // The ride-limited speed, its windows and the note, as `trackride ride-limit` prints them.
    let csv = std::fs::read_to_string(dir.join("ride_limited_speed.csv")).unwrap();
    let header = csv_fields(csv.lines().next().unwrap());
    let col = |name: &str| header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"));
    let rows: Vec<Vec<String>> = csv.lines().skip(1).map(csv_fields).collect();
    for (model, vehicle, terrain) in
        [("IV", "m113a1", "pasture"), ("I", "m113a2", "belgian-pave"), ("IV", "m113a2", "mvee-random")]
    {
        let row = rows
            .iter()
            .find(|r| r[0] == model && r[1] == vehicle && r[2] == terrain && r[col("roughness_scale")] == "1.00")
            .unwrap_or_else(|| panic!("no row {model} {vehicle} {terrain}"));
        let out = common::ok(&[
            "ride-limit",
            "--vehicle",
            vehicle,
            "--model",
            model,
            "--terrain",
            terrain,
            "--format",
            "csv",
        ]);
        let out = common::without_run(&out);
        let cli = csv_fields(out.lines().nth(1).unwrap());
        let case = format!("{vehicle} Model {model} {terrain}");
        assert_eq!(row[col("ride_limited_speed_kmh")], cli[2], "{case}: ride-limited speed, report vs ride-limit");
        assert_eq!(row[col("windows_above_limit_kmh")], cli[3], "{case}: windows");
        assert_eq!(row[col("result")], cli[4], "{case}: note");
    }
    // Absorbed power against speed, as `trackride ride` prints its 0.1-10 Hz total.
    let csv = std::fs::read_to_string(dir.join("absorbed_power_vs_speed.csv")).unwrap();
    let report: Vec<String> = csv
        .lines()
        .filter(|l| l.starts_with("IV,m113a1,pasture,"))
        .map(|l| l.rsplit(',').next().unwrap().to_string())
        .collect();
    let args = ["ride", "--vehicle", "m113a1", "--model", "IV", "--terrain", "pasture", "--speeds", "5:40:5"];
    let out = common::without_run(&common::ok(&[&args[..], &["--format", "csv"]].concat()));
    let header = csv_fields(out.lines().next().unwrap());
    let k = header.iter().position(|h| h == "total_10hz_w").unwrap();
    let cli: Vec<String> = out.lines().skip(1).map(|l| csv_fields(l)[k].clone()).collect();
    assert_eq!(report, cli, "absorbed power against speed, report vs ride (total_10hz_w)");
}

#[test]
fn plot_writes_png_of_800_by_500_and_svg() {
    let dir = scratch("plot");
    let png = dir.join("modes.png");
    let out = trackride(&["modes", "--vehicle", "m113a1", "--model", "IV", "--plot", png.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("undamped_hz"), "table output unchanged");
    assert_eq!(png_size(&png), (800, 500));

    let svg = dir.join("frf.svg");
    let out = trackride(&["frf", "--vehicle", "m113a2", "--model", "II", "--plot", svg.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("<polyline") && text.contains("frequency (Hz)"));

    let ride = dir.join("ride.png");
    let out = trackride(&[
        "ride",
        "--vehicle",
        "m113a1",
        "--model",
        "II",
        "--terrain",
        "pasture",
        "--speeds",
        "10,20",
        "--plot",
        ride.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(png_size(&ride), (800, 500));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn terrain_ride_limit_and_monte_carlo_plots() {
    let dir = scratch("plot-limit");
    let png = dir.join("pave.png");
    let out = trackride(&["terrain", "show", "belgian-pave", "--plot", png.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("psd_m3"), "table output unchanged");
    assert_eq!(png_size(&png), (800, 500));

    let limit = |scales: &str, file: &str| {
        let path = dir.join(file);
        let base = ["ride-limit", "--vehicle", "m113a1", "--model", "II", "--terrain", "pasture"];
        let mut args = base.to_vec();
        args.extend(["--roughness-scales", scales, "--plot", path.to_str().unwrap()]);
        let out = trackride(&args);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        std::fs::read_to_string(&path).unwrap()
    };
    // One roughness: power against speed, the limit and the crossing marked.
    let svg = limit("1", "one.svg");
    for text in ["speed (km/h)", "total absorbed power (W)", "limit 6 W", "ride-limited"] {
        assert!(svg.contains(text), "one-roughness plot lacks `{text}`");
    }
    assert!(svg.contains("<circle"), "no crossing marker");
    // Several: the ride-limited speed against rms elevation.
    let svg = limit("0.25,0.5,1", "curve.svg");
    assert!(svg.contains("rms elevation") && svg.contains("ride-limited speed (km/h)") && svg.contains("<polyline"));
    // No crossing at any roughness: the table is printed, the plot refused with a reason.
    let empty = dir.join("empty.svg");
    let base = ["ride-limit", "--vehicle", "m113a1", "--model", "II", "--terrain", "pasture", "--speeds", "5:20:5"];
    let out = trackride(&[&base[..], &["--roughness-scales", "0.01,0.02", "--plot", empty.to_str().unwrap()]].concat());
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stdout).contains("6 W not reached up to 20 km/h"));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no roughness scale has a ride-limited speed"));
    assert!(!empty.exists());

    // The Monte Carlo check: four density curves (time and frequency domain, two axes).
    let path = dir.join("mc.svg");
    let args = ["monte-carlo", "--vehicle", "m113a1", "--model", "II", "--terrain", "pasture", "--length", "200"];
    let out = trackride(&[&args[..], &["--plot", path.to_str().unwrap()]].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(svg.contains("absorbed power density (W/Hz)") && svg.contains("fore-aft, statistical"));
    assert!(count(&svg, "<polyline") >= 4, "expected the four density curves");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plot_refuses_an_unknown_extension_before_computing() {
    let out = trackride(&["modes", "--vehicle", "m113a1", "--model", "I", "--plot", "modes.pdf"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains(".png or .svg"));
}
