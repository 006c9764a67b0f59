//! One self-contained HTML page: a title, sections of paragraphs, tables and inline SVG figures,
//! with its style sheet inline (no scripts, no external files), for `out/report.html`.
//!
//! All text is escaped; only the figures' SVG (made by [`crate::figures`], whose text plotters
//! escapes) is inserted as markup.
//!
//! ```
//! use ringstiff::report_html::{Block, HtmlReport, Section, Table};
//!
//! let report = HtmlReport {
//!     title: "Dodge (1965) & the complete ring".into(),
//!     intro: vec![Block::Paragraph("Load-point deflection at 400 rpm.".into())],
//!     sections: vec![Section {
//!         heading: "Table 1".into(),
//!         blocks: vec![Block::Table(Table {
//!             caption: Some("deflection per lb [in]".into()),
//!             header: vec!["route".into(), "a0 (z(0) - z_p) [in]".into()],
//!             rows: vec![vec!["Eq. 15".into(), "-0.0207".into()]],
//!         })],
//!     }],
//! };
//! let html = report.to_html();
//! assert!(html.contains("<title>Dodge (1965) &amp; the complete ring</title>"));
//! assert!(html.contains("<td class=\"num\">-0.0207</td>"));
//! ```

use std::fmt::Write as _;
use std::path::Path;

/// The page.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct HtmlReport {
    /// The page's title and top heading.
    pub title: String,
    /// Blocks before the first section.
    pub intro: Vec<Block>,
    /// The sections, listed in a table of contents.
    pub sections: Vec<Section>,
}

/// A section with a heading.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Section {
    /// The heading.
    pub heading: String,
    /// Its contents, in order.
    pub blocks: Vec<Block>,
}

/// A piece of a section.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Block {
    /// A paragraph of text.
    Paragraph(String),
    /// A bulleted list.
    List(Vec<String>),
    /// Text kept as written, in a monospace font (command lines, program output).
    Preformatted(String),
    /// A table.
    Table(Table),
    /// An SVG figure with its caption.
    Figure {
        /// The SVG document (from [`crate::figures`]).
        svg: String,
        /// The caption.
        caption: String,
    },
}

/// A table of text cells; cells that read as numbers are right-aligned.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    /// Caption above the table.
    pub caption: Option<String>,
    /// Column headings (units included).
    pub header: Vec<String>,
    /// The rows; a short row is padded with empty cells.
    pub rows: Vec<Vec<String>>,
}

/// Escapes `&`, `<`, `>`, `"` and `'` for HTML text and attribute values.
///
/// ```
/// assert_eq!(ringstiff::report_html::escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
/// ```
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

const STYLE: &str = "\
body{font-family:system-ui,-apple-system,'Segoe UI',sans-serif;max-width:1000px;margin:2em auto;\
padding:0 1em;color:#222;line-height:1.45}\
h1{font-size:1.7em;margin-bottom:.3em}h2{border-bottom:1px solid #ddd;padding-bottom:.2em;margin-top:2em}\
nav ol{columns:2;padding-left:1.2em}\
table{border-collapse:collapse;margin:1em 0;font-size:.92em}\
caption{text-align:left;font-weight:600;padding-bottom:.3em}\
th,td{border:1px solid #ccc;padding:.25em .6em}th{background:#f3f3f3;text-align:left}\
td.num{text-align:right;font-variant-numeric:tabular-nums;font-family:ui-monospace,monospace}\
pre{background:#f6f6f6;padding:.7em;overflow-x:auto;font-size:.88em}\
figure{margin:1.2em 0}figure svg{width:100%;height:auto;border:1px solid #eee}\
figcaption{font-size:.9em;color:#555;margin-top:.3em}";

impl HtmlReport {
    /// The page as one HTML document.
    pub fn to_html(&self) -> String {
        let mut h = String::new();
        let title = escape(&self.title);
        let _ = write!(
            h,
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
             <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
             <title>{title}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<h1>{title}</h1>\n"
        );
        for b in &self.intro {
            block(&mut h, b);
        }
        if self.sections.len() > 1 {
            h.push_str("<nav><ol>\n");
            for (i, s) in self.sections.iter().enumerate() {
                let _ = writeln!(
                    h,
                    "<li><a href=\"#section-{}\">{}</a></li>",
                    i + 1,
                    escape(&s.heading)
                );
            }
            h.push_str("</ol></nav>\n");
        }
        for (i, s) in self.sections.iter().enumerate() {
            let _ = writeln!(
                h,
                "<section id=\"section-{}\">\n<h2>{}</h2>",
                i + 1,
                escape(&s.heading)
            );
            for b in &s.blocks {
                block(&mut h, b);
            }
            h.push_str("</section>\n");
        }
        h.push_str("</body>\n</html>\n");
        h
    }

    /// Writes the page to `path`.
    ///
    /// # Errors
    /// The I/O error.
    pub fn write(&self, path: &Path) -> std::io::Result<()> {
        std::fs::write(path, self.to_html())
    }
}

fn block(h: &mut String, b: &Block) {
    match b {
        Block::Paragraph(t) => {
            let _ = writeln!(h, "<p>{}</p>", escape(t));
        }
        Block::List(items) => {
            h.push_str("<ul>\n");
            for i in items {
                let _ = writeln!(h, "<li>{}</li>", escape(i));
            }
            h.push_str("</ul>\n");
        }
        Block::Preformatted(t) => {
            let _ = writeln!(h, "<pre>{}</pre>", escape(t));
        }
        Block::Table(t) => table(h, t),
        Block::Figure { svg, caption } => {
            // Drop an XML prolog, which is not allowed inside HTML.
            let svg = match svg.trim_start().strip_prefix("<?xml") {
                Some(rest) => rest.split_once("?>").map_or("", |(_, s)| s),
                None => svg.as_str(),
            };
            let _ = writeln!(
                h,
                "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>",
                svg.trim(),
                escape(caption)
            );
        }
    }
}

fn table(h: &mut String, t: &Table) {
    h.push_str("<table>\n");
    if let Some(c) = &t.caption {
        let _ = writeln!(h, "<caption>{}</caption>", escape(c));
    }
    if !t.header.is_empty() {
        h.push_str("<thead><tr>");
        for c in &t.header {
            let _ = write!(h, "<th>{}</th>", escape(c));
        }
        h.push_str("</tr></thead>\n");
    }
    h.push_str("<tbody>\n");
    let width = t
        .rows
        .iter()
        .map(Vec::len)
        .chain([t.header.len()])
        .max()
        .unwrap_or(0);
    for row in &t.rows {
        h.push_str("<tr>");
        for i in 0..width {
            let cell = row.get(i).map_or("", String::as_str);
            if looks_numeric(cell) {
                let _ = write!(h, "<td class=\"num\">{}</td>", escape(cell));
            } else {
                let _ = write!(h, "<td>{}</td>", escape(cell));
            }
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</tbody>\n</table>\n");
}

/// A cell that parses as a number (spaces and a trailing `%` allowed).
fn looks_numeric(cell: &str) -> bool {
    let c = cell.trim().trim_end_matches('%');
    !c.is_empty() && c.parse::<f64>().is_ok()
}
