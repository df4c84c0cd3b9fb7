//! `report.html`: one self-contained page of a run — the study, the tables that matter (sortable),
//! every plot and `summary.md` (which holds the comparison with the thesis' published values and
//! the findings) — to open in any browser without a network.
//!
//! [`render_report`] is a pure function of a [`Report`]: the same report gives the same bytes (no
//! timestamps, inputs in the order given). Self-contained: plots are `<img>`s with `data:` URIs
//! (SVG as `image/svg+xml`, PNG as `image/png`, base64, RFC 4648 §4), the style and the script
//! are inline, nothing is fetched (no external fonts, scripts or styles). Every text is escaped.
//!
//! The inline script (i) sorts a table when a header is clicked (numbers numerically, then text,
//! empty cells last; a second click reverses), and (ii) on the page's `load` event records on
//! `<body>` `data-images-loaded="N/M"` (images with `complete && naturalWidth > 0` out of all) and
//! `data-errors="K"` (error events seen by the window, resource load failures included), so a
//! headless browser's DOM dump shows whether the page rendered completely. It writes nothing to
//! the console.
//!
//! [`markdown_to_html`] renders the small Markdown subset `summary.md` uses: ATX headings, pipe
//! tables (made sortable), `-`/`*` lists, paragraphs, `` `code` `` and `**bold**`.
use crate::table::{ColumnData, Table};
use crate::xml::escape;
use std::fmt::Write;

/// One column header of a [`ReportTable`].
#[derive(Debug, Clone, PartialEq)]
pub struct ReportColumn {
    /// Column name.
    pub name: String,
    /// Unit (empty for identifiers and text; `1` for dimensionless).
    pub unit: String,
    /// One-line description (the header's tooltip).
    pub description: String,
}

/// A table as shown in the report: cells already formatted, at most a capped number of rows.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportTable {
    /// Table name (the Parquet file stem).
    pub name: String,
    /// The file the full table is in (e.g. `fragilities.parquet`).
    pub file: String,
    /// Column headers.
    pub columns: Vec<ReportColumn>,
    /// The rows shown, each with one cell per column.
    pub rows: Vec<Vec<String>>,
    /// Rows of the full table (≥ `rows.len()`; more means the table was truncated, and the page
    /// says so).
    pub total_rows: usize,
}

impl ReportTable {
    /// The first `max_rows` rows of `table` (written to `file`), numbers with 6 significant digits
    /// ([`format_number`]), missing values as empty cells.
    pub fn from_table(table: &Table, file: &str, max_rows: usize) -> ReportTable {
        let total_rows = table.num_rows();
        let shown = total_rows.min(max_rows);
        let columns = table
            .columns
            .iter()
            .map(|c| ReportColumn { name: c.name.clone(), unit: c.unit.clone(), description: c.description.clone() })
            .collect();
        let rows = (0..shown).map(|i| table.columns.iter().map(|c| cell(&c.data, i)).collect()).collect();
        ReportTable { name: table.name.clone(), file: file.to_owned(), columns, rows, total_rows }
    }
}

/// The text of cell `i` of a column.
fn cell(data: &ColumnData, i: usize) -> String {
    match data {
        ColumnData::F64(v) => format_number(v[i]),
        ColumnData::OptF64(v) => v[i].map(format_number).unwrap_or_default(),
        ColumnData::OptI64(v) => v[i].map(|x| x.to_string()).unwrap_or_default(),
        ColumnData::U64(v) => v[i].to_string(),
        ColumnData::Str(v) => v[i].clone(),
        ColumnData::OptStr(v) => v[i].clone().unwrap_or_default(),
        ColumnData::Bool(v) => v[i].to_string(),
        ColumnData::OptBool(v) => v[i].map(|x| x.to_string()).unwrap_or_default(),
    }
}

/// `x` with 6 significant digits: fixed notation for 1e-4 ≤ |x| < 1e6 (trailing zeros dropped),
/// scientific otherwise (`1.23457e-7`); `NaN`, `inf`, `-inf` as such. Deterministic (Rust's
/// correctly rounded formatting).
pub fn format_number(x: f64) -> String {
    if x.is_nan() {
        return "NaN".to_owned();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".to_owned() } else { "-inf".to_owned() };
    }
    if x == 0.0 {
        return "0".to_owned();
    }
    let a = x.abs();
    if (1e-4..1e6).contains(&a) {
        // the decimal exponent after rounding to 6 significant digits
        let e: i32 = format!("{a:.5e}").rsplit('e').next().and_then(|s| s.parse().ok()).unwrap_or(0);
        if e < 6 {
            let decimals = (5 - e).max(0) as usize;
            let s = format!("{x:.decimals$}");
            return if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_owned() } else { s };
        }
    }
    let s = format!("{x:.5e}");
    match s.split_once('e') {
        Some((m, e)) => {
            let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
            format!("{m}e{e}")
        }
        None => s,
    }
}

/// A plot image to embed.
#[derive(Debug, Clone, PartialEq)]
pub enum PlotImage {
    /// SVG text (embedded as an `image/svg+xml` data URI).
    Svg(String),
    /// PNG bytes (embedded as an `image/png` data URI).
    Png(Vec<u8>),
}

/// One plot of the report.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportPlot {
    /// The plot's file (e.g. `plots/cloud_pt_wall_peak_rotation_rad_pga_g.svg`), shown as caption.
    pub file: String,
    /// The plot's title (alt text and caption).
    pub title: String,
    /// The image.
    pub image: PlotImage,
}

/// A titled group of plots (e.g. "Cloud plots").
#[derive(Debug, Clone, PartialEq)]
pub struct PlotGroup {
    /// Heading of the group.
    pub title: String,
    /// Plots in display order.
    pub plots: Vec<ReportPlot>,
}

/// Everything the page shows, in display order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Report {
    /// Page title and first heading.
    pub title: String,
    /// The study in a few facts (label, value), e.g. the study name, its SHA-256, the code
    /// version, the number of inputs.
    pub study: Vec<(String, String)>,
    /// Longer study text shown collapsed under the facts (e.g. the resolved parameters as JSON);
    /// `None` for none.
    pub study_details: Option<String>,
    /// `summary.md` (Markdown), rendered by [`markdown_to_html`]; `None` when the run has none.
    pub summary_markdown: Option<String>,
    /// Tables in display order.
    pub tables: Vec<ReportTable>,
    /// Plot groups in display order.
    pub plots: Vec<PlotGroup>,
}

/// Base64 (RFC 4648 §4, with padding) of `bytes`.
pub fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [chunk[0], chunk.get(1).copied().unwrap_or(0), chunk.get(2).copied().unwrap_or(0)];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(char::from(ALPHABET[((n >> (18 - 6 * k)) & 63) as usize]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// An HTML id from a name: ASCII alphanumerics, `-` and `_` kept, anything else `-`.
fn anchor(prefix: &str, name: &str) -> String {
    let s: String = name.chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' || c == '-' { c } else { '-' }).collect();
    format!("{prefix}-{s}")
}

const STYLE: &str = "body{font-family:'DejaVu Sans','Bitstream Vera Sans',Verdana,sans-serif;margin:0 auto;max-width:1400px;padding:0 1.5em 3em;color:#1a1a1a;line-height:1.4}\
h1{border-bottom:2px solid #335;padding-bottom:.2em}h2{border-bottom:1px solid #99a;margin-top:2em}\
nav ul{columns:3;list-style:none;padding:0}nav a{text-decoration:none}\
dl.facts{display:grid;grid-template-columns:max-content auto;gap:.2em 1em}dl.facts dt{font-weight:bold}dl.facts dd{margin:0;font-family:monospace;word-break:break-all}\
.scroll{overflow-x:auto;max-width:100%}\
table{border-collapse:collapse;font-size:.85em;margin:.5em 0}th,td{border:1px solid #ccd;padding:.15em .45em;text-align:left;white-space:nowrap}\
thead th{background:#e8eaf2;position:sticky;top:0}tbody tr:nth-child(even){background:#f6f7fa}\
table.sortable thead th{cursor:pointer;user-select:none}\
table.sortable thead th[aria-sort=ascending]::after{content:' \\25B2'}table.sortable thead th[aria-sort=descending]::after{content:' \\25BC'}\
th .unit{font-weight:normal;color:#556}\
p.note{color:#633;font-style:italic}\
.plots{display:grid;grid-template-columns:repeat(auto-fill,minmax(600px,1fr));gap:1em}\
figure{margin:0;border:1px solid #dde;padding:.4em;background:#fff}figure img{width:100%;height:auto;display:block}\
figcaption{font-size:.8em;color:#445;word-break:break-all}code{background:#eef;padding:0 .2em}\
pre{background:#f4f4f8;padding:.6em;overflow:auto;max-height:30em;font-size:.8em}";

/// Records error events (before anything else runs; capture phase sees resource failures too).
const HEAD_SCRIPT: &str = "window.rockfragErrors=0;window.addEventListener('error',function(){window.rockfragErrors+=1;},true);";

/// The table sorter and the load check (see the module documentation).
const BODY_SCRIPT: &str = r#"(function(){
function key(td){var t=td?td.textContent.trim():'';if(t===''){return [2,0,''];}
if(/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t)||t==='inf'||t==='-inf'||t==='NaN'){var x=t==='inf'?Infinity:t==='-inf'?-Infinity:t==='NaN'?NaN:parseFloat(t);if(!isNaN(x)){return [0,x,''];}}
return [1,0,t];}
function cmp(a,b){if(a[0]!==b[0]){return a[0]-b[0];}if(a[0]===0){return a[1]<b[1]?-1:a[1]>b[1]?1:0;}return a[2]<b[2]?-1:a[2]>b[2]?1:0;}
function sortBy(th){var table=th.closest('table');var body=table.tBodies[0];if(!body){return;}
var col=Array.prototype.indexOf.call(th.parentNode.children,th);var dir=th.getAttribute('aria-sort')==='ascending'?-1:1;
var hs=th.parentNode.children;for(var i=0;i<hs.length;i++){hs[i].removeAttribute('aria-sort');}
th.setAttribute('aria-sort',dir===1?'ascending':'descending');
var rows=Array.prototype.slice.call(body.rows).map(function(r,i){return {r:r,i:i,k:key(r.cells[col])};});
rows.sort(function(a,b){var c=cmp(a.k,b.k);if(a.k[0]===2||b.k[0]===2){return c!==0?c:a.i-b.i;}return c!==0?dir*c:a.i-b.i;});
rows.forEach(function(x){body.appendChild(x.r);});}
var ths=document.querySelectorAll('table.sortable thead th');
for(var i=0;i<ths.length;i++){ths[i].tabIndex=0;ths[i].addEventListener('click',function(){sortBy(this);});
ths[i].addEventListener('keydown',function(e){if(e.key==='Enter'||e.key===' '){e.preventDefault();sortBy(this);}});}
window.addEventListener('load',function(){var im=document.images,n=0;for(var j=0;j<im.length;j++){if(im[j].complete&&im[j].naturalWidth>0){n+=1;}}
document.body.setAttribute('data-images-loaded',n+'/'+im.length);document.body.setAttribute('data-errors',String(window.rockfragErrors));});
})();"#;

/// The page of `report` (HTML5, UTF-8). Deterministic.
pub fn render_report(report: &Report) -> String {
    let mut h = String::new();
    let title = escape(&report.title);
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{title}</title>\n<style>{STYLE}</style>\n<script>{HEAD_SCRIPT}</script>\n</head>\n<body>\n<h1>{title}</h1>\n"
    );
    // contents
    h.push_str("<nav><ul>\n<li><a href=\"#study\">Study</a></li>\n");
    if report.summary_markdown.is_some() {
        h.push_str("<li><a href=\"#summary\">Summary, thesis comparison and findings</a></li>\n");
    }
    for t in &report.tables {
        let _ = writeln!(h, "<li><a href=\"#{}\">Table {}</a></li>", anchor("table", &t.name), escape(&t.name));
    }
    for g in &report.plots {
        let _ = writeln!(h, "<li><a href=\"#{}\">{} ({})</a></li>", anchor("plots", &g.title), escape(&g.title), g.plots.len());
    }
    h.push_str("</ul></nav>\n");

    // study
    h.push_str("<section id=\"study\">\n<h2>Study</h2>\n<dl class=\"facts\">\n");
    for (k, v) in &report.study {
        let _ = writeln!(h, "<dt>{}</dt><dd>{}</dd>", escape(k), escape(v));
    }
    h.push_str("</dl>\n");
    if let Some(d) = &report.study_details {
        let _ = writeln!(h, "<details><summary>Resolved parameters</summary>\n<pre>{}</pre>\n</details>", escape(d));
    }
    h.push_str("</section>\n");

    if let Some(md) = &report.summary_markdown {
        let _ = writeln!(h, "<section id=\"summary\">\n<h2>Summary (<code>summary.md</code>)</h2>\n<div class=\"markdown\">\n{}</div>\n</section>", markdown_to_html(md, 3));
    }

    for t in &report.tables {
        render_table(&mut h, t);
    }

    for g in &report.plots {
        let _ = writeln!(h, "<section id=\"{}\">\n<h2>{}</h2>\n<div class=\"plots\">", anchor("plots", &g.title), escape(&g.title));
        for p in &g.plots {
            let (mime, data) = match &p.image {
                PlotImage::Svg(s) => ("image/svg+xml", base64(s.as_bytes())),
                PlotImage::Png(b) => ("image/png", base64(b)),
            };
            let _ = writeln!(
                h,
                "<figure><img alt=\"{0}\" src=\"data:{mime};base64,{data}\"><figcaption>{0}<br><code>{1}</code></figcaption></figure>",
                escape(&p.title),
                escape(&p.file)
            );
        }
        h.push_str("</div>\n</section>\n");
    }
    let _ = write!(h, "<script>{BODY_SCRIPT}</script>\n</body>\n</html>\n");
    h
}

fn render_table(h: &mut String, t: &ReportTable) {
    let _ = writeln!(h, "<section id=\"{}\">\n<h2>Table <code>{}</code></h2>", anchor("table", &t.name), escape(&t.name));
    if t.rows.len() < t.total_rows {
        let _ = writeln!(h, "<p class=\"note\">The first {} of {} rows; the full table is <code>{}</code>.</p>", t.rows.len(), t.total_rows, escape(&t.file));
    } else {
        let _ = writeln!(h, "<p>{} row{} (<code>{}</code>). Click a header to sort.</p>", t.total_rows, if t.total_rows == 1 { "" } else { "s" }, escape(&t.file));
    }
    h.push_str("<div class=\"scroll\"><table class=\"sortable\">\n<thead><tr>");
    for c in &t.columns {
        let unit = if c.unit.is_empty() { String::new() } else { format!("<br><span class=\"unit\">[{}]</span>", escape(&c.unit)) };
        let _ = write!(h, "<th title=\"{}\">{}{unit}</th>", escape(&c.description), escape(&c.name));
    }
    h.push_str("</tr></thead>\n<tbody>\n");
    for r in &t.rows {
        h.push_str("<tr>");
        for c in r {
            let _ = write!(h, "<td>{}</td>", escape(c));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</tbody></table></div>\n</section>\n");
}

/// Inline Markdown of one (already unescaped) line: `` `code` `` and `**bold**`; all text escaped.
fn inline(text: &str) -> String {
    let mut out = String::new();
    for (i, part) in text.split('`').enumerate() {
        if i % 2 == 1 {
            let _ = write!(out, "<code>{}</code>", escape(part));
            continue;
        }
        for (j, seg) in part.split("**").enumerate() {
            if j % 2 == 1 {
                let _ = write!(out, "<strong>{}</strong>", escape(seg));
            } else {
                out.push_str(&escape(seg));
            }
        }
    }
    out
}

/// The cells of a pipe-table line.
fn cells(line: &str) -> Vec<&str> {
    let t = line.trim();
    let t = t.strip_prefix('|').unwrap_or(t);
    let t = t.strip_suffix('|').unwrap_or(t);
    t.split('|').map(str::trim).collect()
}

/// Whether `line` is a table delimiter row (`|---|:--:|`).
fn is_delimiter(line: &str) -> bool {
    line.trim_start().starts_with('|') && cells(line).iter().all(|c| !c.is_empty() && c.chars().all(|ch| ch == '-' || ch == ':'))
}

/// HTML of the Markdown subset described in the module documentation. Headings are shifted so
/// that `#` becomes `<h{top}>` (at most `<h6>`); tables become sortable tables.
pub fn markdown_to_html(md: &str, top: usize) -> String {
    let lines: Vec<&str> = md.lines().collect();
    let mut h = String::new();
    let mut para: Vec<&str> = Vec::new();
    let flush = |h: &mut String, para: &mut Vec<&str>| {
        if !para.is_empty() {
            let _ = writeln!(h, "<p>{}</p>", para.iter().map(|l| inline(l.trim())).collect::<Vec<_>>().join("\n"));
            para.clear();
        }
    };
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        let t = line.trim();
        if t.is_empty() {
            flush(&mut h, &mut para);
            i += 1;
        } else if let Some(level) = t.find(|c| c != '#').filter(|&n| (1..=6).contains(&n) && t[n..].starts_with(' ')) {
            flush(&mut h, &mut para);
            let n = (level + top - 1).min(6);
            let _ = writeln!(h, "<h{n}>{}</h{n}>", inline(t[level..].trim()));
            i += 1;
        } else if t.starts_with('|') && lines.get(i + 1).is_some_and(|l| is_delimiter(l)) {
            flush(&mut h, &mut para);
            h.push_str("<div class=\"scroll\"><table class=\"sortable\">\n<thead><tr>");
            for c in cells(t) {
                let _ = write!(h, "<th>{}</th>", inline(c));
            }
            h.push_str("</tr></thead>\n<tbody>\n");
            i += 2;
            while i < lines.len() && lines[i].trim().starts_with('|') {
                h.push_str("<tr>");
                for c in cells(lines[i]) {
                    let _ = write!(h, "<td>{}</td>", inline(c));
                }
                h.push_str("</tr>\n");
                i += 1;
            }
            h.push_str("</tbody></table></div>\n");
        } else if t.starts_with("- ") || t.starts_with("* ") {
            flush(&mut h, &mut para);
            h.push_str("<ul>\n");
            while i < lines.len() && (lines[i].trim().starts_with("- ") || lines[i].trim().starts_with("* ")) {
                let _ = writeln!(h, "<li>{}</li>", inline(lines[i].trim()[2..].trim()));
                i += 1;
            }
            h.push_str("</ul>\n");
        } else {
            para.push(line);
            i += 1;
        }
    }
    flush(&mut h, &mut para);
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_rfc4648_test_vectors() {
        // RFC 4648 §10 test vectors (exact)
        for (i, o) in [("", ""), ("f", "Zg=="), ("fo", "Zm8="), ("foo", "Zm9v"), ("foob", "Zm9vYg=="), ("fooba", "Zm9vYmE="), ("foobar", "Zm9vYmFy")] {
            assert_eq!(base64(i.as_bytes()), o);
        }
    }

    #[test]
    fn numbers_have_six_significant_digits() {
        // reference: the decimal expansions written out by hand
        assert_eq!(format_number(0.1 + 0.2), "0.3");
        assert_eq!(format_number(123456.7), "123457");
        assert_eq!(format_number(999999.7), "1e6");
        assert_eq!(format_number(1.0), "1");
        assert_eq!(format_number(-0.00012345678), "-0.000123457");
        assert_eq!(format_number(1.5e-7), "1.5e-7");
        assert_eq!(format_number(2.5e9), "2.5e9");
        assert_eq!(format_number(f64::NAN), "NaN");
        assert_eq!(format_number(0.0), "0");
    }

    #[test]
    fn markdown_subset_is_rendered_and_escaped() {
        let md = "# T `a<b>`\n\nSome *text* & more\nnext line\n\n| x | y |\n|---|---|\n| 1 | <b> |\n\n- one **two**\n- three\n";
        let h = markdown_to_html(md, 2);
        assert!(h.contains("<h2>T <code>a&lt;b&gt;</code></h2>"), "{h}");
        assert!(h.contains("<p>Some *text* &amp; more\nnext line</p>"), "{h}");
        assert!(h.contains("<table class=\"sortable\">\n<thead><tr><th>x</th><th>y</th></tr></thead>\n<tbody>\n<tr><td>1</td><td>&lt;b&gt;</td></tr>"), "{h}");
        assert!(h.contains("<ul>\n<li>one <strong>two</strong></li>\n<li>three</li>\n</ul>"), "{h}");
    }

    #[test]
    fn report_is_deterministic_self_contained_and_notes_truncation() {
        let t = Table::new("fragilities").with(crate::Column::new("median", "g", "median <θ>", ColumnData::F64(vec![0.5, 0.25, 1.0])));
        let r = Report {
            title: "rockfrag report: <x>".into(),
            study: vec![("study".into(), "a & b".into())],
            study_details: Some("{\"k\": 1}".into()),
            summary_markdown: Some("# s\n".into()),
            tables: vec![ReportTable::from_table(&t, "fragilities.parquet", 2)],
            plots: vec![PlotGroup { title: "Cloud plots".into(), plots: vec![ReportPlot { file: "plots/a.svg".into(), title: "A".into(), image: PlotImage::Svg("<svg/>".into()) }] }],
        };
        let a = render_report(&r);
        assert_eq!(a, render_report(&r));
        assert!(a.contains("<title>rockfrag report: &lt;x&gt;</title>"));
        assert!(a.contains("The first 2 of 3 rows; the full table is <code>fragilities.parquet</code>."));
        assert!(a.contains("<td>0.5</td></tr>\n<tr><td>0.25</td>") && !a.contains("<td>1</td>"));
        assert!(a.contains(&format!("src=\"data:image/svg+xml;base64,{}\"", base64(b"<svg/>"))));
        assert!(!a.contains("http://") && !a.contains("https://"), "nothing fetched");
    }
}
