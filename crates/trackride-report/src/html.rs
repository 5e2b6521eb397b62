//! A small HTML writer for one self-contained page: escaped text, tables, figures with inline
//! SVG, and the page's own style sheet (no scripts, fonts or images from anywhere else; the
//! page prints on A4 or letter with every figure kept on one page).

use std::fmt::Write;

/// `&`, `<`, `>`, `"` and `'` as character references: text and attribute values.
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

/// The style sheet: readable on a screen, printable, charts as wide as the text.
const STYLE: &str = "
body { font-family: 'DejaVu Sans', Helvetica, Arial, sans-serif; color: #111; margin: 2em auto; max-width: 62em; padding: 0 1em; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; border-bottom: 1px solid #999; margin-top: 1.8em; }
h3 { font-size: 1.05em; margin-top: 1.3em; }
div.table { overflow-x: auto; }
table { border-collapse: collapse; margin: 0.6em 0 1em; font-size: 0.92em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.55em; text-align: left; vertical-align: top; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
th { background: #eee; }
figure { margin: 1.2em 0; page-break-inside: avoid; break-inside: avoid; }
figure svg { width: 100%; height: auto; display: block; }
figcaption { font-size: 0.9em; color: #333; margin-top: 0.3em; }
.warning { border: 2px solid #b30000; background: #fff2f2; padding: 0.5em 1em; margin: 1em 0; }
.note { color: #444; font-size: 0.92em; }
.pass { color: #006400; }
.fail { color: #b30000; font-weight: bold; }
nav ol { columns: 2; font-size: 0.92em; }
@media print {
  body { margin: 0; max-width: none; font-size: 10pt; }
  div.table { overflow: visible; }
  table { font-size: 8pt; }
  nav { display: none; }
  h2 { page-break-after: avoid; break-after: avoid; }
  a { color: inherit; text-decoration: none; }
}
";

/// One page being written.
pub struct Page {
    body: String,
    toc: Vec<(String, String)>,
}

/// A cell of a table: text, or a number (right-aligned).
pub enum Cell {
    Text(String),
    Num(String),
    /// Pre-escaped HTML (a verdict with its class).
    Html(String),
}

impl Cell {
    pub fn text(s: impl Into<String>) -> Cell {
        Cell::Text(s.into())
    }
    pub fn num(s: impl Into<String>) -> Cell {
        Cell::Num(s.into())
    }
}

impl Page {
    pub fn new() -> Page {
        Page {
            body: String::new(),
            toc: Vec::new(),
        }
    }

    /// A section heading, listed in the page's contents.
    pub fn section(&mut self, id: &str, title: &str) {
        self.toc.push((id.to_string(), title.to_string()));
        let _ = writeln!(
            self.body,
            "<h2 id=\"{}\">{}</h2>",
            escape(id),
            escape(title)
        );
    }

    /// A paragraph of plain text.
    pub fn paragraph(&mut self, text: &str) {
        let _ = writeln!(self.body, "<p>{}</p>", escape(text));
    }

    /// A paragraph in the smaller note style.
    pub fn note(&mut self, text: &str) {
        let _ = writeln!(self.body, "<p class=\"note\">{}</p>", escape(text));
    }

    /// A boxed warning.
    pub fn warning(&mut self, text: &str) {
        let _ = writeln!(
            self.body,
            "<div class=\"warning\"><strong>Warning:</strong> {}</div>",
            escape(text)
        );
    }

    /// A table with a header row; `id` lets a reader (and a test) find it.
    pub fn table(&mut self, id: &str, header: &[&str], rows: &[Vec<Cell>]) {
        let _ = writeln!(
            self.body,
            "<div class=\"table\"><table id=\"{}\">",
            escape(id)
        );
        if header.iter().any(|h| !h.is_empty()) {
            self.body.push_str("<thead><tr>");
            for h in header {
                let _ = write!(self.body, "<th>{}</th>", escape(h));
            }
            self.body.push_str("</tr></thead>\n");
        }
        self.body.push_str("<tbody>\n");
        for row in rows {
            self.body.push_str("<tr>");
            for cell in row {
                match cell {
                    Cell::Text(t) => {
                        let _ = write!(self.body, "<td>{}</td>", escape(t));
                    }
                    Cell::Num(t) => {
                        let _ = write!(self.body, "<td class=\"num\">{}</td>", escape(t));
                    }
                    Cell::Html(h) => {
                        let _ = write!(self.body, "<td>{h}</td>");
                    }
                }
            }
            self.body.push_str("</tr>\n");
        }
        self.body.push_str("</tbody></table></div>\n");
    }

    /// A figure: the chart's inline SVG (from trackride-plot, so its text is escaped there)
    /// and a caption.
    pub fn figure(&mut self, id: &str, svg: &str, caption: &str) {
        let _ = writeln!(
            self.body,
            "<figure id=\"{}\" class=\"chart\">\n{}\n<figcaption>{}</figcaption></figure>",
            escape(id),
            strip_xml_declaration(svg),
            escape(caption)
        );
    }

    /// The whole document.
    pub fn finish(self, title: &str, subtitle: &str) -> String {
        let mut out = String::with_capacity(self.body.len() + 4096);
        out.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
        out.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
        let _ = writeln!(out, "<title>{}</title>", escape(title));
        let _ = writeln!(out, "<style>{STYLE}</style>\n</head>\n<body>");
        let _ = writeln!(out, "<h1>{}</h1>", escape(title));
        let _ = writeln!(out, "<p class=\"note\">{}</p>", escape(subtitle));
        if !self.toc.is_empty() {
            out.push_str("<nav><ol>\n");
            for (id, t) in &self.toc {
                let _ = writeln!(
                    out,
                    "<li><a href=\"#{}\">{}</a></li>",
                    escape(id),
                    escape(t)
                );
            }
            out.push_str("</ol></nav>\n");
        }
        out.push_str(&self.body);
        out.push_str("</body>\n</html>\n");
        out
    }
}

impl Default for Page {
    fn default() -> Self {
        Page::new()
    }
}

/// An SVG document without its `<?xml …?>` declaration, which has no place inside HTML.
fn strip_xml_declaration(svg: &str) -> &str {
    match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => svg,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_escaped_everywhere() {
        assert_eq!(
            escape("a<b & \"c\" 'd'"),
            "a&lt;b &amp; &quot;c&quot; &#39;d&#39;"
        );
        let mut p = Page::new();
        p.section("s<1>", "Loads & <travel>");
        p.table("t", &["a<b"], &[vec![Cell::text("x&y"), Cell::num("1<2")]]);
        let html = p.finish("T & T", "sub");
        assert!(html.contains("<h2 id=\"s&lt;1&gt;\">Loads &amp; &lt;travel&gt;</h2>"));
        assert!(html.contains("<th>a&lt;b</th>"));
        assert!(html.contains("<td>x&amp;y</td><td class=\"num\">1&lt;2</td>"));
        assert!(html.contains("<title>T &amp; T</title>"));
        assert!(html.starts_with("<!DOCTYPE html>"));
    }

    #[test]
    fn a_figure_drops_the_xml_declaration() {
        let mut p = Page::new();
        p.figure(
            "f",
            "<?xml version=\"1.0\"?>\n<svg viewBox=\"0 0 1 1\"></svg>",
            "cap",
        );
        let html = p.finish("t", "s");
        assert!(!html.contains("<?xml"));
        assert!(html.contains("<figure id=\"f\" class=\"chart\">\n<svg viewBox"));
    }
}
