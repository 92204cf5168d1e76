//! Tables for publication: Markdown, LaTeX (booktabs) and CSV, with exact
//! fractions, decimals rounded to `N` places, or both side by side.
//!
//! A [`TableWriter`] writes its header when it begins and each row as it is
//! given, so a long listing streams.

use std::io::{self, Write};

use crate::number::to_decimal;

use super::report::Exact;

/// The text form of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum TableFormat {
    /// GitHub-flavoured Markdown.
    Markdown,
    /// A LaTeX `tabular` with booktabs rules.
    Latex,
    /// RFC 4180 CSV (the title is not written).
    Csv,
    /// An HTML `<table>` with the title as its caption.
    Html,
}

/// How numbers are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum NumberStyle {
    /// Exact: `p/q` or `p`.
    #[default]
    Exact,
    /// Rounded half away from zero to this many places.
    Decimal(usize),
    /// The exact value, then its decimal, in two columns.
    Both(usize),
}

/// A column: its name, and whether it holds numbers (then [`NumberStyle::Both`]
/// gives it a decimal twin).
#[derive(Debug, Clone, Copy)]
pub struct Column {
    /// The header.
    pub name: &'static str,
    /// Whether the column holds numbers (written in the table's
    /// [`NumberStyle`]).
    pub numeric: bool,
}

impl Column {
    /// A column of text.
    pub const fn text(name: &'static str) -> Column {
        Column {
            name,
            numeric: false,
        }
    }
    /// A column of numbers.
    pub const fn number(name: &'static str) -> Column {
        Column {
            name,
            numeric: true,
        }
    }
}

/// One cell.
#[derive(Debug, Clone)]
pub enum Cell {
    /// Text, escaped as the format needs.
    Text(String),
    /// A number, written in the table's [`NumberStyle`].
    Number(Exact),
    /// Points `(x, t)`, written in the style's first form.
    Points(Vec<(Exact, Exact)>),
    /// No value (`—`; empty in CSV).
    Missing,
}

impl Cell {
    /// A number, or [`Cell::Missing`] for `None`.
    pub fn opt(value: Option<&Exact>) -> Cell {
        value.map_or(Cell::Missing, |v| Cell::Number(v.clone()))
    }
}

/// Writes one table row by row.
pub struct TableWriter<'w> {
    out: &'w mut dyn Write,
    format: TableFormat,
    style: NumberStyle,
    numeric: Vec<bool>,
}

impl<'w> TableWriter<'w> {
    /// Writes the title (not in CSV) and the header.
    pub fn begin(
        out: &'w mut dyn Write,
        format: TableFormat,
        style: NumberStyle,
        title: &str,
        columns: &[Column],
    ) -> io::Result<Self> {
        let mut names: Vec<String> = Vec::new();
        for c in columns {
            names.push(c.name.to_string());
            if c.numeric && matches!(style, NumberStyle::Both(_)) {
                names.push(format!("{} ≈", c.name));
            }
        }
        let w = TableWriter {
            out,
            format,
            style,
            numeric: columns.iter().map(|c| c.numeric).collect(),
        };
        match format {
            TableFormat::Markdown => {
                writeln!(w.out, "**{}**\n", markdown_escape(title))?;
                let cells: Vec<String> = names.iter().map(|n| markdown_escape(n)).collect();
                writeln!(w.out, "| {} |", cells.join(" | "))?;
                let mut rule = Vec::new();
                for c in columns {
                    let r = if c.numeric { "---:" } else { "---" };
                    rule.push(r);
                    if c.numeric && matches!(style, NumberStyle::Both(_)) {
                        rule.push(r);
                    }
                }
                writeln!(w.out, "|{}|", rule.join("|"))?;
            }
            TableFormat::Latex => {
                let mut spec = String::new();
                for c in columns {
                    let s = if c.numeric { "r" } else { "l" };
                    spec.push_str(s);
                    if c.numeric && matches!(style, NumberStyle::Both(_)) {
                        spec.push_str(s);
                    }
                }
                writeln!(w.out, "% {}", title.replace('\n', " "))?;
                writeln!(w.out, "\\begin{{tabular}}{{{spec}}}\n\\toprule")?;
                let cells: Vec<String> = names.iter().map(|n| latex_escape(n)).collect();
                writeln!(w.out, "{} \\\\\n\\midrule", cells.join(" & "))?;
            }
            TableFormat::Csv => csv_record(w.out, &names)?,
            TableFormat::Html => {
                writeln!(w.out, "<table>\n<caption>{}</caption>", html_escape(title))?;
                let cells: Vec<String> = names
                    .iter()
                    .map(|n| format!("<th>{}</th>", html_escape(n)))
                    .collect();
                writeln!(w.out, "<thead><tr>{}</tr></thead>\n<tbody>", cells.concat())?;
            }
        }
        Ok(w)
    }

    /// Writes one row (one cell per column given to [`begin`](Self::begin)).
    pub fn row(&mut self, cells: &[Cell]) -> io::Result<()> {
        debug_assert_eq!(cells.len(), self.numeric.len(), "one cell per column");
        let mut texts: Vec<String> = Vec::with_capacity(cells.len() * 2);
        for (cell, numeric) in cells.iter().zip(&self.numeric) {
            let both = matches!(self.style, NumberStyle::Both(_)) && *numeric;
            match (cell, self.style) {
                (Cell::Number(e), NumberStyle::Both(n)) => {
                    texts.push(self.exact(e));
                    texts.push(self.decimal(e, n));
                }
                (Cell::Number(e), NumberStyle::Decimal(n)) => texts.push(self.decimal(e, n)),
                (Cell::Number(e), NumberStyle::Exact) => texts.push(self.exact(e)),
                (other, _) => {
                    texts.push(self.plain(other));
                    if both {
                        texts.push(self.plain(&Cell::Missing));
                    }
                }
            }
        }
        match self.format {
            TableFormat::Markdown => writeln!(self.out, "| {} |", texts.join(" | ")),
            TableFormat::Latex => writeln!(self.out, "{} \\\\", texts.join(" & ")),
            TableFormat::Csv => csv_record(self.out, &texts),
            TableFormat::Html => {
                let cells: Vec<String> = texts.iter().map(|t| format!("<td>{t}</td>")).collect();
                writeln!(self.out, "<tr>{}</tr>", cells.concat())
            }
        }
    }

    /// A rule between groups of rows (LaTeX `\midrule`; nothing elsewhere).
    pub fn rule(&mut self) -> io::Result<()> {
        match self.format {
            TableFormat::Latex => writeln!(self.out, "\\midrule"),
            _ => Ok(()),
        }
    }

    /// Closes the table.
    pub fn end(self) -> io::Result<()> {
        match self.format {
            TableFormat::Markdown => writeln!(self.out),
            TableFormat::Latex => writeln!(self.out, "\\bottomrule\n\\end{{tabular}}\n"),
            TableFormat::Csv => Ok(()),
            TableFormat::Html => writeln!(self.out, "</tbody>\n</table>"),
        }
    }

    fn exact(&self, e: &Exact) -> String {
        match self.format {
            TableFormat::Latex => latex_number(e.text()),
            TableFormat::Html => html_escape(e.text()),
            _ => e.text().to_string(),
        }
    }

    fn decimal(&self, e: &Exact, places: usize) -> String {
        let d = to_decimal(&e.value, places);
        match self.format {
            TableFormat::Latex => format!("${d}$"),
            _ => d,
        }
    }

    fn plain(&self, cell: &Cell) -> String {
        match (cell, self.format) {
            (Cell::Missing, TableFormat::Csv) => String::new(),
            (Cell::Missing, TableFormat::Latex) => "---".to_string(),
            (Cell::Missing, TableFormat::Markdown | TableFormat::Html) => "—".to_string(),
            (Cell::Text(t), TableFormat::Html) => html_escape(t),
            (Cell::Text(t), TableFormat::Markdown) => markdown_escape(t),
            (Cell::Text(t), TableFormat::Latex) => latex_escape(t),
            (Cell::Text(t), TableFormat::Csv) => t.clone(),
            (Cell::Points(points), _) => {
                let num = |e: &Exact| match self.style {
                    NumberStyle::Decimal(n) => to_decimal(&e.value, n),
                    _ => e.text().to_string(),
                };
                let list: Vec<String> = points
                    .iter()
                    .map(|(x, t)| format!("({}, {})", num(x), num(t)))
                    .collect();
                let text = list.join(" ");
                match self.format {
                    TableFormat::Latex => format!("${text}$"),
                    TableFormat::Html => html_escape(&text),
                    _ => text,
                }
            }
            (Cell::Number(e), _) => self.exact(e),
        }
    }
}

/// One CSV record, quoted by the csv crate, written at once.
fn csv_record(out: &mut dyn Write, fields: &[String]) -> io::Result<()> {
    let mut csv = csv::Writer::from_writer(Vec::new());
    csv.write_record(fields)?;
    let bytes = csv.into_inner().map_err(|e| e.into_error())?;
    out.write_all(&bytes)
}

/// Text as HTML character data or attribute value.
pub fn html_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(ch),
        }
    }
    out
}

/// `|` would end a Markdown cell.
fn markdown_escape(text: &str) -> String {
    text.replace('|', "\\|")
}

/// LaTeX's special characters in running text, and the few non-ASCII
/// symbols the headers use in math mode (one `$…$` per run, so that two
/// never touch as `$$`).
fn latex_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut math = String::new();
    for ch in text.chars() {
        let symbol = match ch {
            '≈' => Some("\\approx "),
            'ε' => Some("\\varepsilon "),
            'φ' => Some("\\varphi "),
            '|' => Some("|"),
            _ => None,
        };
        if let Some(symbol) = symbol {
            math.push_str(symbol);
            continue;
        }
        if !math.is_empty() {
            out.push('$');
            out.push_str(math.trim_end());
            out.push('$');
            math.clear();
        }
        match ch {
            '\\' => out.push_str("\\textbackslash{}"),
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(ch);
            }
            '~' => out.push_str("\\textasciitilde{}"),
            '^' => out.push_str("\\textasciicircum{}"),
            _ => out.push(ch),
        }
    }
    if !math.is_empty() {
        out.push('$');
        out.push_str(math.trim_end());
        out.push('$');
    }
    out
}

/// `-3/4` as `$-\tfrac{3}{4}$`, `5` as `$5$`.
fn latex_number(text: &str) -> String {
    match text.split_once('/') {
        Some((p, q)) => {
            let (sign, p) = match p.strip_prefix('-') {
                Some(p) => ("-", p),
                None => ("", p),
            };
            format!("${sign}\\tfrac{{{p}}}{{{q}}}$")
        }
        None => format!("${text}$"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::parse_exact;

    fn e(text: &str) -> Exact {
        Exact::input(parse_exact(text).unwrap())
    }

    fn render(format: TableFormat, style: NumberStyle) -> String {
        let mut out = Vec::new();
        let columns = [Column::text("domain"), Column::number("f")];
        let mut w = TableWriter::begin(&mut out, format, style, "T_1", &columns).unwrap();
        w.row(&[Cell::Text("I0|a".into()), Cell::Number(e("-3/8"))])
            .unwrap();
        w.row(&[Cell::Text("I1, b".into()), Cell::Missing]).unwrap();
        w.end().unwrap();
        String::from_utf8(out).unwrap()
    }

    #[test]
    fn markdown_with_exact_and_decimal_columns() {
        assert_eq!(
            render(TableFormat::Markdown, NumberStyle::Both(2)),
            "**T_1**\n\n| domain | f | f ≈ |\n|---|---:|---:|\n\
             | I0\\|a | -3/8 | -0.38 |\n| I1, b | — | — |\n\n"
        );
    }

    #[test]
    fn latex_booktabs_with_fractions() {
        assert_eq!(
            render(TableFormat::Latex, NumberStyle::Exact),
            "% T_1\n\\begin{tabular}{lr}\n\\toprule\ndomain & f \\\\\n\\midrule\n\
             I0$|$a & $-\\tfrac{3}{8}$ \\\\\nI1, b & --- \\\\\n\\bottomrule\n\\end{tabular}\n\n"
        );
    }

    #[test]
    fn latex_headers_put_each_run_of_symbols_in_one_math_group() {
        assert_eq!(
            latex_escape("max |ε| ≈"),
            "max $|\\varepsilon |$ $\\approx$"
        );
        assert_eq!(latex_escape("a_b & 5%"), "a\\_b \\& 5\\%");
    }

    #[test]
    fn html_table_escapes_its_text() {
        assert_eq!(
            render(TableFormat::Html, NumberStyle::Exact),
            "<table>\n<caption>T_1</caption>\n<thead><tr><th>domain</th><th>f</th></tr></thead>\n\
             <tbody>\n<tr><td>I0|a</td><td>-3/8</td></tr>\n<tr><td>I1, b</td><td>—</td></tr>\n\
             </tbody>\n</table>\n"
        );
    }

    #[test]
    fn csv_quotes_what_needs_quoting_and_rounds_decimals() {
        assert_eq!(
            render(TableFormat::Csv, NumberStyle::Decimal(3)),
            "domain,f\nI0|a,-0.375\n\"I1, b\",\n"
        );
    }

    /// LaTeX with decimals: numbers and points in math mode, and a rule
    /// between groups of rows. By hand: -3/8 to two places is -0.38 (half
    /// away from zero), 5 is 5.00, the point (1/2, 1/3) is (0.50, 0.33).
    #[test]
    fn latex_decimals_points_and_rules_between_groups() {
        let mut out = Vec::new();
        let columns = [Column::number("f"), Column::text("vertices")];
        let mut w = TableWriter::begin(
            &mut out,
            TableFormat::Latex,
            NumberStyle::Decimal(2),
            "T",
            &columns,
        )
        .unwrap();
        w.row(&[
            Cell::Number(e("-3/8")),
            Cell::Points(vec![(e("1/2"), e("1/3"))]),
        ])
        .unwrap();
        w.rule().unwrap();
        w.row(&[Cell::Number(e("5")), Cell::Missing]).unwrap();
        w.end().unwrap();
        assert_eq!(
            String::from_utf8(out).unwrap(),
            "% T\n\\begin{tabular}{rl}\n\\toprule\nf & vertices \\\\\n\\midrule\n\
             $-0.38$ & $(0.50, 0.33)$ \\\\\n\\midrule\n$5.00$ & --- \\\\\n\
             \\bottomrule\n\\end{tabular}\n\n"
        );
    }

    /// A rule is LaTeX's alone: Markdown gets no line for it.
    #[test]
    fn rules_write_nothing_outside_latex() {
        let mut out = Vec::new();
        let columns = [Column::number("f")];
        let mut w = TableWriter::begin(
            &mut out,
            TableFormat::Markdown,
            NumberStyle::Exact,
            "T",
            &columns,
        )
        .unwrap();
        w.row(&[Cell::Number(e("1/2"))]).unwrap();
        w.rule().unwrap();
        w.row(&[Cell::Number(e("2"))]).unwrap();
        w.end().unwrap();
        assert_eq!(
            String::from_utf8(out).unwrap(),
            "**T**\n\n| f |\n|---:|\n| 1/2 |\n| 2 |\n\n"
        );
    }

    /// Every character HTML reserves in text and attribute values, by hand.
    #[test]
    fn html_escape_replaces_each_reserved_character() {
        assert_eq!(
            html_escape(r#"a & b <c> "d" 'e'"#),
            "a &amp; b &lt;c&gt; &quot;d&quot; 'e'"
        );
    }

    /// The domain table's Greek headers in LaTeX, by hand.
    #[test]
    fn latex_escape_sets_phi_and_epsilon_in_math_mode() {
        assert_eq!(
            latex_escape("f, φ and ε"),
            "f, $\\varphi$ and $\\varepsilon$"
        );
    }

    /// LaTeX's text-mode specials that need a command, by hand.
    #[test]
    fn latex_escape_spells_backslash_tilde_and_caret() {
        assert_eq!(
            latex_escape(r"a\b~c^d"),
            "a\\textbackslash{}b\\textasciitilde{}c\\textasciicircum{}d"
        );
    }
}
