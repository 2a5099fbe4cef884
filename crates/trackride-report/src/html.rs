//! The self-contained HTML report of `trackride reproduce`: one file with inline CSS and inline
//! SVG figures, no scripts and no external resources, readable offline in any browser.

use crate::output::TextTable;
use crate::plot::Chart;

/// A figure of the report: a chart, its file stem under `figures/` and a one-sentence caption.
pub struct Figure {
    /// File stem and HTML id, e.g. `transmissibility_m113a1`.
    pub id: String,
    /// What the figure shows, one sentence.
    pub caption: String,
    /// The chart.
    pub chart: Chart,
}

/// One section of the report: heading, notes, an optional table and figures (as SVG text).
pub struct Block<'a> {
    /// HTML id (the CSV file stem for a table).
    pub id: &'a str,
    /// Heading.
    pub title: &'a str,
    /// One line of verdict counts under the heading (may be empty).
    pub counts: String,
    /// Bullet notes.
    pub notes: &'a [String],
    /// The table, if any.
    pub table: Option<&'a TextTable>,
    /// (figure number, figure, its SVG document).
    pub figures: Vec<(usize, &'a Figure, &'a str)>,
}

/// Escapes text for HTML element content and attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// CSS class of a verdict cell (`status` and `verdict` columns), by its text.
fn verdict_class(cell: &str) -> Option<&'static str> {
    match cell {
        "within" | "holds" => Some("ok"),
        "known deviation" | "mostly holds" => Some("known"),
        "OUTSIDE" | "does not hold" => Some("bad"),
        _ => None,
    }
}

/// A table with a header row; cells of the `status` and `verdict` columns are colour-coded.
pub fn table(t: &TextTable) -> String {
    let verdict_columns: Vec<bool> = t.header.iter().map(|h| h == "status" || h == "verdict").collect();
    let mut out = String::from("<div class=\"scroll\"><table>\n<thead><tr>");
    for h in &t.header {
        out.push_str(&format!("<th>{}</th>", escape(&h.replace('_', " "))));
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for row in &t.rows {
        out.push_str("<tr>");
        for (cell, verdict) in row.iter().zip(&verdict_columns) {
            let numeric = cell.parse::<f64>().is_ok();
            match (verdict, verdict_class(cell)) {
                (true, Some(class)) => out.push_str(&format!("<td class=\"{class}\">{}</td>", escape(cell))),
                _ if numeric => out.push_str(&format!("<td class=\"num\">{}</td>", escape(cell))),
                _ => out.push_str(&format!("<td>{}</td>", escape(cell))),
            }
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody>\n</table></div>\n");
    out
}

/// An SVG document made fit for inlining: no XML namespace attribute (HTML does not need it),
/// scaled to the page width.
pub fn inline_svg(svg: &str, label: &str) -> String {
    let body = svg.replacen(" xmlns=\"http://www.w3.org/2000/svg\"", "", 1);
    body.replacen("<svg ", &format!("<svg class=\"chart\" role=\"img\" aria-label=\"{}\" ", escape(label)), 1)
}

/// A figure with its number and caption.
pub fn figure(number: usize, figure: &Figure, svg: &str) -> String {
    format!(
        "<figure id=\"{id}\">\n{svg}\n<figcaption><b>Figure {number}.</b> {caption} \
         <span class=\"file\">(figures/{id}.svg)</span></figcaption>\n</figure>\n",
        id = escape(&figure.id),
        svg = inline_svg(svg, &figure.chart.title),
        caption = escape(&figure.caption),
    )
}

/// One section.
pub fn section(block: &Block) -> String {
    let mut out = format!("<section id=\"{}\">\n<h2>{}</h2>\n", escape(block.id), escape(block.title));
    if !block.counts.is_empty() {
        out.push_str(&format!("<p class=\"counts\">{}</p>\n", block.counts));
    }
    if !block.notes.is_empty() {
        out.push_str("<ul class=\"notes\">\n");
        for n in block.notes {
            out.push_str(&format!("<li>{}</li>\n", escape(n)));
        }
        out.push_str("</ul>\n");
    }
    if let Some(t) = block.table {
        out.push_str(&table(t));
    }
    for (number, f, svg) in &block.figures {
        out.push_str(&figure(*number, f, svg));
    }
    out.push_str("</section>\n");
    out
}

const STYLE: &str = "\
body{font-family:'DejaVu Sans',Verdana,Helvetica,Arial,sans-serif;margin:0 auto;max-width:1100px;padding:1em 2em;color:#222;line-height:1.4}
h1{font-size:1.6em;margin-bottom:.2em}h2{font-size:1.25em;margin-top:2em;border-bottom:1px solid #ccc;padding-bottom:.2em}
.scroll{overflow-x:auto}table{border-collapse:collapse;font-size:.82em;margin:.6em 0}
th,td{border:1px solid #ddd;padding:.2em .5em;text-align:left;white-space:nowrap}th{background:#f2f2f2;position:sticky;top:0}
td.num{text-align:right;font-variant-numeric:tabular-nums}tbody tr:nth-child(even){background:#fafafa}
td.ok{background:#d4edda;color:#155724}td.known{background:#fff3cd;color:#856404}td.bad{background:#f8d7da;color:#721c24;font-weight:bold}
.badge{display:inline-block;padding:.1em .5em;border-radius:.3em;margin-right:.3em}
.badge.ok{background:#d4edda;color:#155724}.badge.known{background:#fff3cd;color:#856404}.badge.bad{background:#f8d7da;color:#721c24}
ul.notes{font-size:.9em;color:#444}figure{margin:1.2em 0}svg.chart{max-width:100%;height:auto;border:1px solid #eee}
figcaption{font-size:.9em;color:#333;max-width:800px}.file{color:#888}.counts{margin:.3em 0}
nav ol{columns:2;font-size:.9em}
";

/// The whole document: title, summary (HTML), contents and the sections.
pub fn document(title: &str, summary: &str, blocks: &[Block]) -> String {
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{t}</title>\n\
         <style>\n{STYLE}</style>\n</head>\n<body>\n<h1>{t}</h1>\n",
        t = escape(title)
    );
    out.push_str("<section id=\"summary\">\n<h2>Summary</h2>\n");
    out.push_str(summary);
    out.push_str("<nav><ol>\n");
    for b in blocks {
        out.push_str(&format!("<li><a href=\"#{}\">{}</a></li>\n", escape(b.id), escape(b.title)));
    }
    out.push_str("</ol></nav>\n</section>\n");
    for b in blocks {
        out.push_str(&section(b));
    }
    out.push_str("</body>\n</html>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup() {
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }

    #[test]
    fn status_cells_are_coloured() {
        let mut t = TextTable::new(&["x", "status"]);
        t.push(vec!["1.5".into(), "OUTSIDE".into()]);
        t.push(vec!["a".into(), "within".into()]);
        let html = table(&t);
        assert!(html.contains("<td class=\"bad\">OUTSIDE</td>"));
        assert!(html.contains("<td class=\"ok\">within</td>"));
        assert!(html.contains("<td class=\"num\">1.5</td>"));
    }

    #[test]
    fn inlined_svg_has_no_namespace_url() {
        let s = inline_svg("<svg width=\"800\" height=\"500\" xmlns=\"http://www.w3.org/2000/svg\">\n</svg>", "t");
        assert!(!s.contains("http://"));
        assert!(s.starts_with("<svg class=\"chart\""));
    }
}
