//! Sweep rows as records: one fixed list of columns per template (every
//! exact value beside its decimal), written as CSV or as JSON lines with
//! the same keys in the same order, and read back (for resuming and
//! merging) by the point index and parameter values.

use num_rational::BigRational;

use crate::number::{Number, parse_exact, to_decimal};

use super::row::SweepRow;
use super::template::Template;

/// Digits after the point of the decimal columns.
pub const DECIMALS: usize = 9;

/// One cell of a record.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// Text (exact numbers, decimals, words).
    Text(String),
    /// A count.
    Count(u64),
    /// No value (an invalid point's measures, a time that never came).
    Empty,
}

/// The columns of every row of `template`'s sweep, in order.
///
/// `index`, each parameter and its decimal, `status`, `message`,
/// `solved_until`, `certified_at`, `T_I`, `T_II`, `max_eps_I`,
/// `max_eps_II` (each with its decimal), the totals `collisions`,
/// `repeated_collisions`, `separations`, the same per constraint
/// (`collisions.contact`, …), the strain maxima per segment
/// (`eps_I.rod1`, … with decimals) and `events`.
pub fn columns(template: &Template) -> Vec<String> {
    let mut cols = vec!["index".to_string()];
    for p in &template.parameters {
        exact_pair(&mut cols, &p.name);
    }
    cols.extend(["status", "message"].map(String::from));
    for name in [
        "solved_until",
        "certified_at",
        "T_I",
        "T_II",
        "max_eps_I",
        "max_eps_II",
    ] {
        exact_pair(&mut cols, name);
    }
    let counts = ["collisions", "repeated_collisions", "separations"];
    cols.extend(counts.map(String::from));
    for c in &template.constraints {
        cols.extend(counts.map(|k| format!("{k}.{c}")));
    }
    for s in &template.segments {
        exact_pair(&mut cols, &format!("eps_I.{s}"));
        exact_pair(&mut cols, &format!("eps_II.{s}"));
    }
    cols.push("events".to_string());
    cols
}

fn exact_pair(cols: &mut Vec<String>, name: &str) {
    cols.push(name.to_string());
    cols.push(format!("{name}_decimal"));
}

/// The cells of `row`, one per column of [`columns`].
pub fn cells(template: &Template, row: &SweepRow) -> Vec<Cell> {
    let mut out = vec![Cell::Count(row.index as u64)];
    for v in &row.values {
        exact(&mut out, Some(v));
    }
    out.push(Cell::Text(row.status.as_str().to_string()));
    out.push(match &row.message {
        // One line per row, for line-based tools: problems joined by "; ".
        Some(m) => Cell::Text(m.replace('\n', "; ")),
        None => Cell::Empty,
    });
    let m = row.measures.as_ref();
    for v in [
        m.map(|m| m.solved_until.clone()),
        m.and_then(|m| m.certified_at.clone()),
        m.and_then(|m| m.t_i.clone()),
        m.and_then(|m| m.t_ii.clone()),
        m.and_then(|m| m.max_eps_i()),
        m.and_then(|m| m.max_eps_ii()),
    ] {
        exact(&mut out, v.as_ref());
    }
    let count = |n: Option<usize>| n.map_or(Cell::Empty, |n| Cell::Count(n as u64));
    out.push(count(m.map(|m| m.collisions())));
    out.push(count(m.map(|m| m.repeated())));
    out.push(count(m.map(|m| m.separations())));
    for name in &template.constraints {
        let c = m.and_then(|m| m.constraints.iter().find(|c| &c.name == name));
        out.push(count(c.map(|c| c.collisions)));
        out.push(count(c.map(|c| c.repeated)));
        out.push(count(c.map(|c| c.separations)));
    }
    let eps = |list: Option<&Vec<(String, Option<BigRational>)>>, s: &str| {
        list.and_then(|l| l.iter().find(|(n, _)| n == s))
            .and_then(|(_, e)| e.clone())
    };
    for s in &template.segments {
        exact(&mut out, eps(m.and_then(|m| m.eps_i.as_ref()), s).as_ref());
        exact(&mut out, eps(m.and_then(|m| m.eps_ii.as_ref()), s).as_ref());
    }
    out.push(count(m.map(|m| m.events as usize)));
    out
}

fn exact(out: &mut Vec<Cell>, v: Option<&BigRational>) {
    match v {
        Some(v) => {
            out.push(Cell::Text(v.exact_text()));
            out.push(Cell::Text(to_decimal(v, DECIMALS)));
        }
        None => out.extend([Cell::Empty, Cell::Empty]),
    }
}

/// A CSV record (no line end handling: the csv writer does it).
pub fn csv_record(cells: &[Cell]) -> Vec<String> {
    cells
        .iter()
        .map(|c| match c {
            Cell::Text(t) => t.clone(),
            Cell::Count(n) => n.to_string(),
            Cell::Empty => String::new(),
        })
        .collect()
}

/// One JSON object on one line, keys in column order, `null` for an
/// empty cell.
pub fn json_line(columns: &[String], cells: &[Cell]) -> String {
    let fields: Vec<String> = columns
        .iter()
        .zip(cells)
        .map(|(k, c)| {
            let value = match c {
                Cell::Text(t) => serde_json::Value::from(t.as_str()),
                Cell::Count(n) => serde_json::Value::from(*n),
                Cell::Empty => serde_json::Value::Null,
            };
            format!("{}:{value}", serde_json::Value::from(k.as_str()))
        })
        .collect();
    format!("{{{}}}", fields.join(","))
}

/// Why a written row cannot be taken back.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RowKeyError {
    /// The row's index is missing or not a grid index.
    #[error("its index {0:?} is not a point of this grid")]
    Index(String),
    /// The row's parameter values are not those of its grid point.
    #[error("its {name} = {found:?} is not the grid's value {expected} at index {index}")]
    Value {
        /// The point index.
        index: usize,
        /// The parameter.
        name: String,
        /// The value found.
        found: String,
        /// The value the grid has there.
        expected: String,
    },
}

/// The grid index of a written row, given its `index` and its exact
/// parameter texts (in parameter order), checked against the template's
/// grid so that a file written for another grid is never resumed.
pub fn row_index(
    template: &Template,
    index: &str,
    values: &[Option<&str>],
) -> Result<usize, RowKeyError> {
    let i: usize = index
        .trim()
        .parse()
        .ok()
        .filter(|i| *i < template.len())
        .ok_or_else(|| RowKeyError::Index(index.to_string()))?;
    for ((p, expected), found) in template
        .parameters
        .iter()
        .zip(template.point(i))
        .zip(values)
    {
        let found_value = found.and_then(|f| parse_exact(f).ok());
        if found_value.as_ref() != Some(&expected) {
            return Err(RowKeyError::Value {
                index: i,
                name: p.name.clone(),
                found: found.unwrap_or("").to_string(),
                expected: expected.exact_text(),
            });
        }
    }
    Ok(i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::{SweepOptions, solve_point};

    /// A bar at velocity v (1 here) towards a wall at gap g (P-012).
    const BAR: &str = include_str!("../../examples/templates/bar-toward-wall.toml");

    #[test]
    fn a_row_has_one_cell_per_column_exact_beside_decimal() {
        let t = Template::from_toml_str(BAR, "bar", &["g=1/3,-1".into()]).unwrap();
        let cols = columns(&t);
        for i in 0..2 {
            let row = solve_point(&t, i, &SweepOptions::default());
            let cells = cells(&t, &row);
            assert_eq!(cells.len(), cols.len());
            let at = |name: &str| cells[cols.iter().position(|c| c == name).unwrap()].clone();
            if i == 0 {
                // The bar leaves the wall at g + 2 = 7/3.
                assert_eq!(at("T_II"), Cell::Text("7/3".into()));
                assert_eq!(at("T_II_decimal"), Cell::Text("2.333333333".into()));
                assert_eq!(at("collisions.wall"), Cell::Count(1));
                assert_eq!(at("g_decimal"), Cell::Text("0.333333333".into()));
            } else {
                assert_eq!(at("status"), Cell::Text("invalid".into()));
                assert_eq!(at("T_II"), Cell::Empty);
            }
        }
        let line = json_line(
            &cols,
            &cells(&t, &solve_point(&t, 0, &SweepOptions::default())),
        );
        assert!(line.starts_with(r#"{"index":0,"v":"1","v_decimal":"1.000000000","g":"1/3","g_decimal":"0.333333333","status":"proven","message":null,"#), "{line}");
    }

    #[test]
    fn a_row_of_another_grid_is_refused() {
        let t = Template::from_toml_str(BAR, "bar", &["g=1/3,-1".into()]).unwrap();
        assert_eq!(row_index(&t, "1", &[Some("1"), Some("-1")]), Ok(1));
        assert_eq!(row_index(&t, "0", &[Some("1.0"), Some("2/6")]), Ok(0));
        assert!(matches!(
            row_index(&t, "0", &[Some("1"), Some("1/2")]),
            Err(RowKeyError::Value { .. })
        ));
        assert!(matches!(
            row_index(&t, "2", &[Some("1"), Some("1/3")]),
            Err(RowKeyError::Index(_))
        ));
        assert!(matches!(
            row_index(&t, "x", &[None, None]),
            Err(RowKeyError::Index(_))
        ));
    }
}
