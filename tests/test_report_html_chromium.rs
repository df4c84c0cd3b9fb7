//! `report.html` (issue 13 §4) opened in headless Chromium (Debian's `chromium`, which `.ci/run`
//! installs when missing; without `/usr/bin/chromium` this test fails saying so).
//!
//! A small study (the Ch. 4 post-tensioned wall, bare and with an inerter, on 6 shipped records,
//! every fragility method on PGA, a power-law hazard curve, two published values) is run; then:
//! * the page is self-contained: no `http(s)` source, link or stylesheet; one `<img>` per plot
//!   stem under `plots/` (reference: the folder listing) and every table of the report's list
//!   that the manifest names (reference: `manifest.json`) is on the page; the thesis comparison
//!   of `summary.md` ("Beside the published values", with the published medians) is rendered;
//! * `rockfrag report OUT` rewrites the same bytes (exact);
//! * Chromium (`--dump-dom` after a 10 s virtual-time budget): the page's own load check reports
//!   every image loaded (`naturalWidth > 0`, N/N) and no error events, and Chromium logs no
//!   console message at all (the page writes none; an uncaught exception would be one);
//! * sorting: a copy of the page (the shipped file is untouched) clicks the `median` header of
//!   the fragilities table twice; the column then reads in ascending and in descending numeric
//!   order — reference: the same cells sorted here with Rust's `f64::total_cmp` (exact order);
//! * the screenshot (`--screenshot`, 1280 × 2000) is a PNG of that size with real content (more
//!   than 50 distinct colours and more than 2 % non-white pixels; a blank or failed page has ~1).
mod common;
use common::*;
use std::path::Path;
use std::process::Command;

const CHROMIUM: &str = "/usr/bin/chromium";

const RECORDS: [&str; 6] = [
    "RSN1063_NORTHR_RRS228.AT2",
    "RSN1003_NORTHR_STN020.AT2",
    "NST-N.AT2",
    "RSN1106_KOBE_KJM000.AT2",
    "RSN1004_NORTHR_SPV270.AT2",
    "RSN1044_NORTHR_NWH090.AT2",
];

/// Headless Chromium on `url` with `extra` arguments and a fresh profile under `tmp`:
/// (stdout, stderr).
fn chromium(tmp: &Path, profile: &str, extra: &[&str], url: &str) -> (String, String) {
    let profile = tmp.join(profile);
    let o = Command::new(CHROMIUM)
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--enable-logging=stderr", "--v=0"])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(extra)
        .arg(url)
        .output()
        .expect("run chromium");
    let (out, err) = (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned());
    assert!(o.status.success(), "chromium failed ({:?}):\n{err}", o.status);
    (out, err)
}

/// The value of attribute `name` on the dumped `<body ...>` tag.
fn body_attribute(dom: &str, name: &str) -> Option<String> {
    let start = dom.find("<body")?;
    let tag = &dom[start..start + dom[start..].find('>')?];
    let key = format!("{name}=\"");
    let at = tag.find(&key)? + key.len();
    Some(tag[at..at + tag[at..].find('"')?].to_owned())
}

/// The text of every `<td>` in column `col` of the first `<table>` after `marker` in `html`.
fn column_cells(html: &str, marker: &str, col: usize) -> Vec<String> {
    let start = html.find(marker).unwrap_or_else(|| panic!("{marker} not in the page"));
    let body = &html[start..];
    let body = &body[body.find("<tbody>").expect("tbody")..body.find("</tbody>").expect("/tbody")];
    body.split("<tr>")
        .skip(1)
        .map(|row| {
            let cells: Vec<&str> = row.split("<td>").skip(1).map(|c| c.split("</td>").next().unwrap_or("")).collect();
            cells[col].to_owned()
        })
        .collect()
}

#[test]
fn report_html_renders_in_headless_chromium() {
    assert!(
        Path::new(CHROMIUM).is_file(),
        "chromium is not installed ({CHROMIUM} missing): `apt-get install -y chromium` (Debian's package; .ci/run installs it when missing)"
    );
    let t0 = std::time::Instant::now();
    let tmp = tempfile::tempdir().unwrap();
    let records = tmp.path().join("r");
    copy_plain(&records, &RECORDS);
    let mut csv = String::from("im,mafe\n");
    for i in 0..=200 {
        let im = 1e-4 * (1e6f64).powf(i as f64 / 200.0);
        csv.push_str(&format!("{im:e},{:e}\n", 1e-4 * im.powf(-2.5)));
    }
    std::fs::write(tmp.path().join("hazard.csv"), csv).unwrap();
    let extra = "[[structures]]\nname = \"pt_wall\"\n\
        model = { type = \"post_tensioned_wall\", alpha_deg = 10.0, half_diagonal_m = 9.0, m_ratio = 5.0, ea_over_w_tan2_alpha = 1.5, p0_over_w = 5.0, restitution = 0.85 }\n\
        configurations = [{ name = \"bare\" }, { name = \"single_s1\", inerter = \"single\", sigma = 1.0 }]\n\
        limit_states = [{ edp = \"peak_rotation_rad\", capacity = 0.0075, im = [\"pga_g\"] }]\n\n\
        [fragility_methods]\nstructures = [\"pt_wall\"]\n\
        [fragility_methods.ladders]\npga_g = { first = 0.05, step = 0.1, increment = 0.05, stripes = 5, cap = 2.0 }\n\n\
        [hazard]\nfile = \"hazard.csv\"\nim = \"pga_g\"\n\n\
        [[thesis]]\nstructure = \"pt_wall\"\nconfiguration = \"bare\"\nlimit_state = \"peak_rotation_rad>=0.0075\"\nim = \"pga_g\"\nmethod = \"cloud_to_ida\"\nmedian = 0.123\nsource = \"a published value <for the test>\"\n\n\
        [[thesis]]\nstructure = \"pt_wall\"\nconfiguration = \"single_s1\"\nlimit_state = \"peak_rotation_rad>=0.0075\"\nim = \"pga_g\"\nmethod = \"mle\"\nmedian = 0.456\nsource = \"another published value\"\n";
    let study = study(tmp.path(), &records, extra);
    let out = tmp.path().join("out");
    let o = rockfrag(&["run", "--study", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{:?}", text(&o));
    let t_run = t0.elapsed();
    let report = out.join("report.html");
    let html = std::fs::read_to_string(&report).expect("run writes report.html");

    // ---- self-contained, complete
    for bad in ["src=\"http", "href=\"http", "url(http", "<link", "src=\"//", "@import"] {
        assert!(!html.contains(bad), "the page fetches something: {bad}");
    }
    let mut stems: Vec<String> = std::fs::read_dir(out.join("plots"))
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with('.') && (n.ends_with(".svg") || n.ends_with(".png")))
        .map(|n| n[..n.len() - 4].to_owned())
        .collect();
    stems.sort();
    stems.dedup();
    assert!(stems.len() >= 5, "cloud, fragility, IDA and comparison plots: {stems:?}");
    assert_eq!(html.matches("<img ").count(), stems.len(), "one image per plot");
    assert_eq!(html.matches("src=\"data:image/").count(), stems.len());
    for s in &stems {
        assert!(html.contains(&format!("<code>plots/{s}.")), "plot {s} missing");
    }
    let manifest: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("manifest.json")).unwrap()).unwrap();
    let listed: Vec<&str> = manifest["tables"].as_array().unwrap().iter().map(|t| t["file"].as_str().unwrap()).collect();
    for name in ["fragilities", "fragility_comparison", "demand_models", "hazard_results", "ida_capacities", "msa_stripes", "records"] {
        assert!(listed.contains(&format!("{name}.parquet").as_str()), "{name} is in the manifest");
        assert!(html.contains(&format!("<h2>Table <code>{name}</code></h2>")), "table {name} on the page");
    }
    assert!(html.contains("Beside the published values"), "thesis comparison rendered");
    assert!(html.contains("<td>0.123</td>") && html.contains("<td>0.456</td>"), "published medians in the comparison table");
    assert!(html.contains("a published value &lt;for the test&gt;"), "text escaped");
    assert!(html.contains("Findings on this run"));

    // ---- `rockfrag report` rewrites the same bytes
    std::fs::remove_file(&report).unwrap();
    let o = rockfrag(&["report", out.to_str().unwrap()]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert_eq!(std::fs::read_to_string(&report).unwrap(), html, "rockfrag report = the run's report");

    // ---- Chromium: images loaded, no errors, no console output
    let url = format!("file://{}", report.display());
    let (dom, log) = chromium(tmp.path(), "profile-dom", &["--virtual-time-budget=10000", "--dump-dom"], &url);
    assert_eq!(body_attribute(&dom, "data-images-loaded"), Some(format!("{0}/{0}", stems.len())), "every image loaded");
    assert_eq!(body_attribute(&dom, "data-errors").as_deref(), Some("0"), "no error events");
    let console: Vec<&str> = log.lines().filter(|l| l.contains(":CONSOLE") || l.contains("Uncaught")).collect();
    assert!(console.is_empty(), "console messages:\n{}", console.join("\n"));

    // ---- sorting, on a copy of the page that clicks the fragilities' `median` header twice
    let marker = "<h2>Table <code>fragilities</code></h2>";
    assert!(column_cells(&html, marker, 0).len() >= 4, "fragility rows");
    let col = {
        let start = html.find(marker).unwrap();
        let head = &html[start..start + html[start..].find("</tr></thead>").unwrap()];
        head.split("<th ").skip(1).position(|th| th.contains(">median<")).expect("median column")
    };
    let probe = format!(
        "<script>window.addEventListener('load',function(){{var th=document.querySelector('#table-fragilities thead').rows[0].cells[{col}];\
        var read=function(){{return Array.prototype.map.call(document.querySelector('#table-fragilities tbody').rows,function(r){{return r.cells[{col}].textContent;}}).join('|');}};\
        th.click();document.body.setAttribute('data-asc',read());th.click();document.body.setAttribute('data-desc',read());}});</script>\n</body>"
    );
    let copy = tmp.path().join("sort_probe.html");
    let end = html.rfind("</body>").expect("</body>");
    std::fs::write(&copy, format!("{}{probe}{}", &html[..end], &html[end + "</body>".len()..])).unwrap();
    let (dom, _) = chromium(tmp.path(), "profile-sort", &["--virtual-time-budget=10000", "--dump-dom"], &format!("file://{}", copy.display()));
    // reference order: numbers by f64::total_cmp, then non-numeric text (NaN), then empty cells
    let cells = column_cells(&html, marker, col);
    let number = |c: &String| c.parse::<f64>().ok().filter(|x| !x.is_nan());
    let mut numbers: Vec<String> = cells.iter().filter(|c| number(c).is_some()).cloned().collect();
    let texts: Vec<String> = cells.iter().filter(|c| number(c).is_none() && !c.is_empty()).cloned().collect();
    let empties = cells.iter().filter(|c| c.is_empty()).count();
    assert!(texts.iter().all(|c| c == "NaN"), "median cells are numbers: {texts:?}");
    numbers.sort_by(|a, b| number(a).unwrap().total_cmp(&number(b).unwrap()));
    let mut asc = numbers.clone();
    asc.extend(texts.iter().cloned());
    asc.extend(std::iter::repeat(String::new()).take(empties));
    assert_eq!(body_attribute(&dom, "data-asc").map(|s| s.split('|').map(str::to_owned).collect::<Vec<_>>()), Some(asc), "ascending numeric order");
    let got_desc: Vec<String> = body_attribute(&dom, "data-desc").unwrap().split('|').map(str::to_owned).collect();
    let got_numbers: Vec<f64> = got_desc.iter().filter_map(number).collect();
    let mut want: Vec<f64> = numbers.iter().filter_map(number).collect();
    want.reverse();
    assert_eq!(got_numbers, want, "descending numeric order");

    // ---- screenshot
    let shot = tmp.path().join("report.png");
    let shot_arg = format!("--screenshot={}", shot.display());
    chromium(tmp.path(), "profile-shot", &[shot_arg.as_str(), "--window-size=1280,2000", "--hide-scrollbars"], &url);
    let bytes = std::fs::read(&shot).expect("screenshot written");
    if let Ok(dir) = std::env::var("ROCKFRAG_REPORT_SCREENSHOT") {
        // for a human look at the page (not used by the checks)
        let _ = std::fs::write(Path::new(&dir).join("report.png"), &bytes);
    }
    let decoder = png::Decoder::new(std::io::Cursor::new(&bytes));
    let mut reader = decoder.read_info().expect("screenshot is a PNG");
    let mut buf = vec![0; reader.output_buffer_size().expect("buffer size")];
    let info = reader.next_frame(&mut buf).expect("PNG frame");
    assert_eq!((info.width, info.height), (1280, 2000), "window size");
    let channels = info.color_type.samples();
    let px: Vec<&[u8]> = buf[..info.buffer_size()].chunks(channels).collect();
    let distinct: std::collections::BTreeSet<[u8; 3]> = px.iter().map(|p| [p[0], p[1], p[2]]).collect();
    let non_white = px.iter().filter(|p| p[0] < 250 || p[1] < 250 || p[2] < 250).count() as f64 / px.len() as f64;
    assert!(distinct.len() > 50 && non_white > 0.02, "screenshot looks blank: {} colours, {:.3} non-white", distinct.len(), non_white);
    eprintln!("run {:.1} s, whole test {:.1} s, report {} bytes, {} plots", t_run.as_secs_f64(), t0.elapsed().as_secs_f64(), html.len(), stems.len());
}
