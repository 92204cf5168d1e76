//! Scene templates: a scene TOML whose number fields may be exact
//! expressions of named parameters ([`super::expression`]), and a `[sweep]`
//! table giving each parameter's values.
//!
//! ```toml
//! [sweep]
//! lambda = ["2", "3", "1/2", "1/3"]   # a list (strings or integers)
//! l1 = "0.2:0.6:0.2"                  # start:stop:step, stop included
//!
//! [[segment]]
//! name = "rod3"
//! length = "1 - l1 - 0.2"
//! area = "1/lambda^2"
//! ```
//!
//! Which strings are expressions: every string value of the scene, at any
//! depth, except `name`, `kind` and the strings of arrays (`ends`). Under
//! the number keys the scene loader knows (`until`, `length`, `area`,
//! `modulus`, `wave_speed`, `velocity`, `strain`, `gap`) a string that does
//! not parse or names an unknown parameter is an error; under any other key
//! it is left as written, for the scene loader to judge.
//!
//! A point of the grid becomes a scene by writing each expression's exact
//! value into the TOML and loading the result with
//! [`Scene::from_toml_str`]: the scene loader's validation is the only one.

use num_rational::BigRational;
use toml::{Table, Value};

use crate::network::{Item, Problem, Problems};
use crate::number::Number;
use crate::scene::raw::{NODE_KEYS, SCENE_KEYS, SEGMENT_KEYS};
use crate::scene::{Scene, SceneError};

use super::expression::{Expression, ExpressionError};

/// The largest number of values one parameter may take: a range with a
/// mistyped step is refused rather than run.
pub const MAX_VALUES: usize = 1_000_000;

/// The largest number of points of a grid (the product of the parameters'
/// value counts). A point is an exact run of a millisecond or more and a
/// row of some 500 bytes, so ten million points are hours of runs and a
/// file of gigabytes: a larger grid, each of its ranges under
/// [`MAX_VALUES`], is more likely a mistyped step than a plan, and is
/// refused before any point is made.
pub const MAX_POINTS: usize = 10_000_000;

/// The scene keys whose values are numbers (P-000, Segments and Nodes).
const NUMBER_KEYS: &[&str] = &[
    "until",
    "length",
    "area",
    "modulus",
    "wave_speed",
    "velocity",
    "strain",
    "gap",
];
/// The keys whose strings are words, never expressions.
const WORD_KEYS: &[&str] = &["name", "kind"];

/// One parameter and the values it takes, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Its name, as the expressions use it.
    pub name: String,
    /// Its values, exact.
    pub values: Vec<BigRational>,
}

/// A parameter's values given outside the template: its `NAME=VALUES`
/// text and the option its problems are reported under.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// The option, as problems name it (`--param "lambda=2"`).
    pub item: Item,
    /// `NAME=VALUES`: a list `V1,V2,…` or a range `START:STOP:STEP`.
    pub text: String,
}

impl Override {
    /// A `--param NAME=VALUES`.
    pub fn param(text: &str) -> Override {
        Override {
            item: Item::Option(format!("--param {text:?}")),
            text: text.to_string(),
        }
    }
}

/// A step of a path into the TOML document.
#[derive(Debug, Clone, PartialEq)]
enum Step {
    Key(String),
    Index(usize),
}

/// A field of the template that holds an expression.
#[derive(Debug, Clone)]
struct Field {
    path: Vec<Step>,
    /// The item and field it is reported under.
    item: Item,
    field: String,
    text: String,
    expression: Expression,
}

/// A parsed template: the scene without its `[sweep]` table, the fields
/// holding expressions, and the parameters.
#[derive(Debug, Clone)]
pub struct Template {
    /// The file path or label, for messages.
    pub origin: String,
    /// The scene's name (its `name`, else the file's stem).
    pub name: String,
    /// The parameters in declaration order (the `[sweep]` table's, then
    /// those added on the command line).
    pub parameters: Vec<Parameter>,
    /// The segments of the network a point loads into, in scene order (for
    /// the columns of the rows; a segment given in pieces is its pieces).
    pub segments: Vec<String>,
    /// The unilateral constraints (contacts and barriers) of that network,
    /// in scene order.
    pub constraints: Vec<String>,
    body: Table,
    fields: Vec<Field>,
}

impl Template {
    /// Parses a template; `overrides` are `name=values` texts (the CLI's
    /// `--param`) that replace or add parameters. Every problem is reported
    /// at once, each naming its item and field.
    ///
    /// ```
    /// use exactwave::sweep::Template;
    /// let t = Template::from_toml_str(r#"
    ///     [sweep]
    ///     l = "1/2:1:1/4"
    ///     [[segment]]
    ///     name = "bar"
    ///     length = "2*l"
    ///     area = "1"
    ///     velocity = "-1"
    ///     [[node]]
    ///     name = "tail"
    ///     kind = "free"
    ///     ends = ["bar.left"]
    ///     [[node]]
    ///     name = "wall"
    ///     kind = "barrier"
    ///     ends = ["bar.right"]
    /// "#, "inline", &[]).unwrap();
    /// assert_eq!(t.parameters[0].values.len(), 3); // 1/2, 3/4, 1
    /// let scene = t.scene_at(&t.point(2)).unwrap();
    /// assert_eq!(scene.network.segment(scene.network.find_segment("bar").unwrap()).length.to_string(), "2");
    /// ```
    pub fn from_toml_str(
        text: &str,
        origin: &str,
        overrides: &[String],
    ) -> Result<Template, SceneError> {
        let overrides: Vec<Override> = overrides.iter().map(|t| Override::param(t)).collect();
        Self::with_overrides(text, origin, &overrides)
    }

    /// [`Template::from_toml_str`] with overrides that name their own
    /// option (a map's axes are reported under `--x` and `--y`). Each
    /// parameter may be given once among them, and every parameter must be
    /// used by an expression of the template: a typo of its name would
    /// otherwise add a column while the template keeps its values.
    pub fn with_overrides(
        text: &str,
        origin: &str,
        overrides: &[Override],
    ) -> Result<Template, SceneError> {
        let mut body: Table = toml::from_str(text).map_err(|e| SceneError::Syntax {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        let mut problems = Vec::new();
        let mut parameters = Vec::new();
        // Where each parameter was declared, in parameter order: its
        // `[sweep]` entry, else the override that added it.
        let mut declared: Vec<(Item, Option<String>)> = Vec::new();
        if let Some(sweep) = body.remove("sweep") {
            match sweep {
                Value::Table(t) => {
                    for (name, v) in t {
                        let place = (Item::Scene, format!("sweep.{name}"));
                        if let Some(values) = parameter_values(&v, &place, &mut problems)
                            && push_parameter(&mut parameters, &name, values, &place, &mut problems)
                        {
                            declared.push((place.0, Some(place.1)));
                        }
                    }
                }
                _ => problems.push(Problem::new(
                    Item::Scene,
                    Some("sweep"),
                    "must be a table of parameters, e.g. [sweep] lambda = [\"1/2\", \"2\"]",
                )),
            }
        }
        let mut given: Vec<(&str, &Item)> = Vec::new();
        for o in overrides {
            let (item, text) = (o.item.clone(), &o.text);
            let Some((name, values)) = text.split_once('=') else {
                problems.push(Problem::new(
                    item,
                    None,
                    "must be NAME=VALUES, e.g. lambda=1/3,1/2 or l1=0.2:0.6:0.2",
                ));
                continue;
            };
            let (name, place) = (name.trim(), (item, "VALUES".to_string()));
            if let Some((_, first)) = given.iter().find(|(n, _)| *n == name) {
                // Only one of the two could be kept: neither is guessed.
                problems.push(Problem::new(
                    place.0.clone(),
                    None,
                    format!("gives {name:?} again, after {first}: give each parameter once"),
                ));
                continue;
            }
            given.push((name, &o.item));
            let values = if values.contains(':') {
                range_values(values, &place, &mut problems)
            } else {
                list_values(values.split(',').map(str::to_string), &place, &mut problems)
            };
            // An override keeps the parameter's place in the grid order.
            match (values, parameters.iter_mut().find(|p| p.name == name)) {
                (Some(values), Some(p)) => p.values = values,
                (Some(values), None) => {
                    if push_parameter(&mut parameters, name, values, &place, &mut problems) {
                        declared.push((place.0, None));
                    }
                }
                (None, _) => {}
            }
        }
        grid_size_problem(&parameters, &mut problems);
        let known: Vec<&str> = parameters.iter().map(|p| p.name.as_str()).collect();
        let mut fields = Vec::new();
        let before = problems.len();
        collect_fields(&body, &mut Vec::new(), &known, &mut fields, &mut problems);
        // A parameter of a broken expression looks unused: that
        // expression's problem says all there is.
        if problems.len() == before {
            unused_parameter_problems(&parameters, &declared, &fields, &mut problems);
        }
        if !problems.is_empty() {
            return Err(SceneError::Invalid {
                origin: origin.to_string(),
                problems: Problems(problems),
            });
        }
        let name = body
            .get("name")
            .and_then(Value::as_str)
            .map(str::to_string)
            .unwrap_or_default();
        let mut template = Template {
            origin: origin.to_string(),
            name,
            parameters,
            segments: Vec::new(),
            constraints: Vec::new(),
            body,
            fields,
        };
        // The columns are those of the network the loader builds — a
        // segment given in pieces is solved as its pieces (P-015) — read off
        // the first point that loads: points differ only in numbers, so
        // every point that loads has the same segments and nodes. When none
        // loads, every row says why and no column is filled. The problems
        // of the first point the loader reads that every point would have
        // refuse the template: a sweep of rows all saying the same is none.
        let mut first_loaded = true;
        for i in 0..template.len() {
            let point = template.point(i);
            let Ok(text) = template.text_at(&point) else {
                continue;
            };
            let scene = match Scene::from_toml_str(&text, origin) {
                Ok(scene) => scene,
                Err(e) if first_loaded => {
                    first_loaded = false;
                    template.problems_of_every_point(e)?;
                    continue;
                }
                Err(_) => continue,
            };
            let net = &scene.network;
            template.segments = net.segments().map(|(_, s)| s.name.clone()).collect();
            // The unilateral constraints of P-000 (Nodes): the nodes whose
            // collisions and separations the rows count.
            template.constraints = net
                .nodes()
                .filter(|(_, n)| n.kind.is_constraint())
                .map(|(_, n)| n.name.clone())
                .collect();
            break;
        }
        Ok(template)
    }

    /// Reads and parses a template file (named after its stem when the
    /// scene has no `name`).
    pub fn from_file(
        path: impl AsRef<std::path::Path>,
        overrides: &[String],
    ) -> Result<Template, SceneError> {
        let overrides: Vec<Override> = overrides.iter().map(|t| Override::param(t)).collect();
        Self::file_with_overrides(path, &overrides)
    }

    /// [`Template::from_file`] with [`Template::with_overrides`]'s
    /// overrides.
    pub fn file_with_overrides(
        path: impl AsRef<std::path::Path>,
        overrides: &[Override],
    ) -> Result<Template, SceneError> {
        let (text, origin, stem) = crate::scene::read_scene_file(path.as_ref())?;
        let mut t = Self::with_overrides(&text, &origin, overrides)?;
        if t.name.is_empty() {
            t.name = stem;
        }
        Ok(t)
    }

    /// The number of grid points (the product of the value counts; 1 for
    /// a template without parameters).
    pub fn len(&self) -> usize {
        self.parameters
            .iter()
            .map(|p| p.values.len())
            .fold(1usize, usize::saturating_mul)
    }

    /// Whether the grid has no point (never: a parameter has at least one
    /// value).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The parameter values of grid point `index`: parameters in
    /// declaration order, the last varying fastest.
    pub fn point(&self, index: usize) -> Vec<BigRational> {
        let mut rest = index;
        let mut values: Vec<BigRational> = self
            .parameters
            .iter()
            .rev()
            .map(|p| {
                let v = p.values[rest % p.values.len()].clone();
                rest /= p.values.len();
                v
            })
            .collect();
        values.reverse();
        values
    }

    /// `lambda=2, l1=1/5`: a point as text, for messages.
    pub fn point_text(&self, values: &[BigRational]) -> String {
        let parts: Vec<String> = self
            .parameters
            .iter()
            .zip(values)
            .map(|(p, v)| format!("{}={}", p.name, v.exact_text()))
            .collect();
        parts.join(", ")
    }

    /// The scene at a point (`values` in parameter order): every
    /// expression evaluated exactly and written into the TOML, then loaded
    /// by the scene loader. Errors name the point in their origin.
    pub fn scene_at(&self, values: &[BigRational]) -> Result<Scene, SceneError> {
        let origin = format!("{} at {}", self.origin, self.point_text(values));
        let text = self
            .text_at(values)
            .map_err(|problems| SceneError::Invalid {
                origin: origin.clone(),
                problems: Problems(problems),
            })?;
        let mut scene = Scene::from_toml_str(&text, &origin)?;
        if scene.name.is_empty() {
            scene.name = self.name.clone();
        }
        Ok(scene)
    }

    /// The scene's TOML at a point, every expression evaluated exactly and
    /// written in; else the problem of each expression that fails there.
    fn text_at(&self, values: &[BigRational]) -> Result<String, Vec<Problem>> {
        let lookup = |name: &str| {
            self.parameters
                .iter()
                .position(|p| p.name == name)
                .map(|i| values[i].clone())
        };
        let mut body = self.body.clone();
        let mut problems = Vec::new();
        for f in &self.fields {
            match f.expression.eval(&lookup) {
                Ok(v) => *place_mut(&mut body, &f.path) = Value::String(v.exact_text()),
                Err(e) => problems.push(expression_problem(f.item.clone(), &f.field, &f.text, &e)),
            }
        }
        match problems.is_empty() {
            true => Ok(toml::to_string(&body).expect("a TOML table always serializes")),
            false => Err(problems),
        }
    }

    /// The problems of a point's scene that every point has, as an error of
    /// the template: the scene loader's TOML errors, and the problems of
    /// fields no expression fills (a field-less problem is an unknown key
    /// or an end no node takes; names, kinds, ends and histories are never
    /// expressions). Anything else may differ from point to point.
    fn problems_of_every_point(&self, error: SceneError) -> Result<(), SceneError> {
        let problems = match error {
            SceneError::Syntax { message, .. } => {
                return Err(SceneError::Syntax {
                    origin: self.origin.clone(),
                    message,
                });
            }
            SceneError::Invalid { problems, .. } => problems.0,
            SceneError::Read { .. } => return Ok(()),
        };
        let known_key = |k: &str| [SCENE_KEYS, SEGMENT_KEYS, NODE_KEYS].concat().contains(&k);
        let fixed = |p: &Problem| match p.field.as_deref() {
            None | Some("name" | "kind" | "ends" | "history" | "segment") => true,
            Some(field) if field.starts_with("history ") => true,
            // A key outside the model (`mass`): reported under its name.
            Some(field) if !field.contains(' ') && !known_key(field) => true,
            // A number no parameter enters.
            Some(field) => {
                (NUMBER_KEYS.contains(&field) || field == "damping")
                    && !self.fields.iter().any(|f| {
                        f.item == p.item && f.field == field && !f.expression.names().is_empty()
                    })
            }
        };
        let fixed: Vec<Problem> = problems.into_iter().filter(fixed).collect();
        if fixed.is_empty() {
            return Ok(());
        }
        Err(SceneError::Invalid {
            origin: self.origin.clone(),
            problems: Problems(fixed),
        })
    }
}

/// A problem when the grid has more than [`MAX_POINTS`] points, naming
/// each parameter's count (the product is taken in `u128`, saturating, so
/// that no count of counts overflows).
fn grid_size_problem(parameters: &[Parameter], problems: &mut Vec<Problem>) {
    let points = parameters
        .iter()
        .fold(1u128, |n, p| n.saturating_mul(p.values.len() as u128));
    if points > MAX_POINTS as u128 {
        let factors: Vec<String> = parameters
            .iter()
            .map(|p| format!("{} ({} values)", p.name, p.values.len()))
            .collect();
        problems.push(Problem::new(
            Item::Scene,
            None,
            format!(
                "the grid {} has {points} points, more than {MAX_POINTS}: take fewer values",
                factors.join(" × ")
            ),
        ));
    }
}

/// A problem for each parameter that no expression uses, at the place it
/// was declared, with the used name it is one edit from, if just one.
fn unused_parameter_problems(
    parameters: &[Parameter],
    declared: &[(Item, Option<String>)],
    fields: &[Field],
    problems: &mut Vec<Problem>,
) {
    let mut used: Vec<String> = Vec::new();
    for (name, _) in fields.iter().flat_map(|f| f.expression.names()) {
        if !used.contains(&name) {
            used.push(name);
        }
    }
    for (p, (item, field)) in parameters.iter().zip(declared) {
        if used.contains(&p.name) {
            continue;
        }
        let close: Vec<&String> = used.iter().filter(|u| one_edit_apart(&p.name, u)).collect();
        let hint = match close.as_slice() {
            [only] => format!(" (did you mean {only:?}?)"),
            _ => String::new(),
        };
        let message = match field {
            Some(_) => format!("is used by no expression of the template{hint}"),
            None => format!(
                "names {:?}, which no expression of the template uses{hint}",
                p.name
            ),
        };
        problems.push(Problem::new(item.clone(), field.as_deref(), message));
    }
}

/// Whether `a` becomes `b` by one edit: a character inserted, removed or
/// replaced, or two neighbours swapped (the typos whose fix is obvious).
fn one_edit_apart(a: &str, b: &str) -> bool {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let prefix = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let (a, b) = (&a[prefix..], &b[prefix..]);
    let suffix = a
        .iter()
        .rev()
        .zip(b.iter().rev())
        .take_while(|(x, y)| x == y)
        .count();
    let (a, b) = (&a[..a.len() - suffix], &b[..b.len() - suffix]);
    match (a, b) {
        ([], []) => false,
        ([] | [_], [] | [_]) => true,
        ([x, y], [z, w]) => x == w && y == z,
        _ => false,
    }
}

/// Adds the parameter (`true`), or a problem when its name is not one.
fn push_parameter(
    parameters: &mut Vec<Parameter>,
    name: &str,
    values: Vec<BigRational>,
    (item, field): &(Item, String),
    problems: &mut Vec<Problem>,
) -> bool {
    let valid = !name.is_empty()
        && name.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if valid {
        parameters.push(Parameter {
            name: name.to_string(),
            values,
        });
    } else {
        problems.push(Problem::new(
            item.clone(),
            Some(field),
            format!("{name:?} is not a parameter name (letters, digits and _, not starting with a digit)"),
        ));
    }
    valid
}

/// A `[sweep]` entry: a list of numbers, or a `start:stop:step` range.
fn parameter_values(
    v: &Value,
    place: &(Item, String),
    problems: &mut Vec<Problem>,
) -> Option<Vec<BigRational>> {
    let bad = |problems: &mut Vec<Problem>, message: String| {
        problems.push(Problem::new(place.0.clone(), Some(&place.1), message));
        None
    };
    match v {
        Value::String(s) if s.contains(':') => range_values(s, place, problems),
        Value::String(s) => list_values([s.clone()], place, problems),
        Value::Integer(n) => list_values([n.to_string()], place, problems),
        Value::Array(items) => {
            let mut texts = Vec::new();
            for item in items {
                match item {
                    Value::String(s) => texts.push(s.clone()),
                    Value::Integer(n) => texts.push(n.to_string()),
                    other => {
                        return bad(
                            problems,
                            format!(
                                "values must be exact numbers as strings (\"0.2\", \"1/3\"), got {other}"
                            ),
                        );
                    }
                }
            }
            list_values(texts, place, problems)
        }
        other => bad(
            problems,
            format!("must be a list of values or a \"start:stop:step\" range, got {other}"),
        ),
    }
}

/// Each text a constant expression (`"1/3"`, `"2^-1"`); none may repeat.
fn list_values(
    texts: impl IntoIterator<Item = String>,
    (item, field): &(Item, String),
    problems: &mut Vec<Problem>,
) -> Option<Vec<BigRational>> {
    let before = problems.len();
    let mut values: Vec<BigRational> = Vec::new();
    for text in texts {
        match constant(&text) {
            Ok(v) if values.contains(&v) => problems.push(Problem::new(
                item.clone(),
                Some(field),
                format!("value {text:?} is given twice"),
            )),
            Ok(v) => values.push(v),
            Err(e) => problems.push(expression_problem(item.clone(), field, &text, &e)),
        }
    }
    if values.is_empty() && problems.len() == before {
        problems.push(Problem::new(item.clone(), Some(field), "has no value"));
    }
    (problems.len() == before).then_some(values)
}

/// `start:stop:step`, exact: start, start + step, … up to stop included.
fn range_values(
    text: &str,
    (item, field): &(Item, String),
    problems: &mut Vec<Problem>,
) -> Option<Vec<BigRational>> {
    let mut bad = |message: String| {
        problems.push(Problem::new(item.clone(), Some(field), message));
        None
    };
    let parts: Vec<&str> = text.split(':').collect();
    let [start, stop, step] = parts.as_slice() else {
        return bad(format!(
            "range {text:?} must be start:stop:step, e.g. \"0.2:0.6:0.2\""
        ));
    };
    let mut parsed = Vec::new();
    for (what, t) in [("start", start), ("stop", stop), ("step", step)] {
        match constant(t) {
            Ok(v) => parsed.push(v),
            Err(e) => return bad(format!("range {text:?}: {what} {t:?}: {e}")),
        }
    }
    let [start, stop, step] = <[BigRational; 3]>::try_from(parsed).expect("three parts");
    let span = stop.clone() - start.clone();
    if step.is_zero() || (!span.is_zero() && span.is_negative() != step.is_negative()) {
        return bad(format!(
            "range {text:?}: the step must be nonzero and go from start towards stop"
        ));
    }
    let count = ((stop - start.clone()) / step.clone()).floor().to_integer();
    match usize::try_from(count).ok().filter(|n| *n < MAX_VALUES) {
        Some(n) => Some(
            (0..=n)
                .map(|k| start.clone() + step.clone() * BigRational::from_integer(k.into()))
                .collect(),
        ),
        None => bad(format!("range {text:?} has more than {MAX_VALUES} values")),
    }
}

/// An expression without parameters.
fn constant(text: &str) -> Result<BigRational, ExpressionError> {
    let e = Expression::parse(text)?;
    if let Some(err) = e.check_names(&[]).into_iter().next() {
        return Err(err);
    }
    e.eval(&|_| None)
}

fn expression_problem(item: Item, field: &str, text: &str, e: &ExpressionError) -> Problem {
    Problem::new(item, Some(field), format!("expression {text:?}: {e}"))
}

/// Walks the document, collecting the string fields that are expressions
/// and a problem for each number field whose expression is wrong.
fn collect_fields(
    table: &Table,
    path: &mut Vec<Step>,
    known: &[&str],
    fields: &mut Vec<Field>,
    problems: &mut Vec<Problem>,
) {
    for (key, value) in table {
        path.push(Step::Key(key.clone()));
        match value {
            Value::String(text) if !WORD_KEYS.contains(&key.as_str()) => {
                let (item, field) = reported_as(path, table.get("name").and_then(Value::as_str));
                let parsed = Expression::parse(text).and_then(|e| {
                    match e.check_names(known).into_iter().next() {
                        Some(err) => Err(err),
                        None => Ok(e),
                    }
                });
                match parsed {
                    Ok(expression) => fields.push(Field {
                        path: path.clone(),
                        item,
                        field,
                        text: text.clone(),
                        expression,
                    }),
                    Err(e) if NUMBER_KEYS.contains(&key.as_str()) => {
                        problems.push(expression_problem(item, &field, text, &e));
                    }
                    // Not a number key: left for the scene loader to judge.
                    Err(_) => {}
                }
            }
            Value::Table(t) => collect_fields(t, path, known, fields, problems),
            Value::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    if let Value::Table(t) = item {
                        path.push(Step::Index(i));
                        collect_fields(t, path, known, fields, problems);
                        path.pop();
                    }
                }
            }
            _ => {}
        }
        path.pop();
    }
}

/// How a field is named in problems: `segment "rod3"` / `length` as the
/// scene loader names them (by position when unnamed), else the scene and
/// the dotted path.
fn reported_as(path: &[Step], name: Option<&str>) -> (Item, String) {
    if let [Step::Key(kind), Step::Index(i), Step::Key(field)] = path {
        let item = match kind.as_str() {
            "segment" => Some(Item::named(Item::Segment, name, *i)),
            "node" => Some(Item::named(Item::Node, name, *i)),
            _ => None,
        };
        if let Some(item) = item {
            return (item, field.clone());
        }
    }
    let dotted: Vec<String> = path
        .iter()
        .map(|s| match s {
            Step::Key(k) => k.clone(),
            Step::Index(i) => format!("[{}]", i + 1),
        })
        .collect();
    (Item::Scene, dotted.join(".").replace(".[", "["))
}

fn place_mut<'a>(table: &'a mut Table, path: &[Step]) -> &'a mut Value {
    let (Step::Key(first), rest) = path.split_first().expect("a field has a path") else {
        unreachable!("a path starts with a key")
    };
    let mut at = table
        .get_mut(first)
        .expect("the path was read from this table");
    for step in rest {
        at = match step {
            Step::Key(k) => at.get_mut(k.as_str()),
            Step::Index(i) => at.get_mut(*i),
        }
        .expect("the path was read from this table");
    }
    at
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::parse_exact;

    const BAR: &str = r#"
        [sweep]
        l = ["1", "3/2"]
        v = "1:2:1/2"
        [[segment]]
        name = "bar"
        length = "l"
        area = "1"
        velocity = "-v/2"
        [[node]]
        name = "tail"
        kind = "free"
        ends = ["bar.left"]
        [[node]]
        name = "wall"
        kind = "barrier"
        ends = ["bar.right"]
        gap = "l/10"
    "#;

    fn q(s: &str) -> BigRational {
        parse_exact(s).unwrap()
    }

    /// The problems of a refused template, one line each.
    fn problem_lines(parsed: Result<Template, SceneError>) -> Vec<String> {
        let err = parsed.unwrap_err();
        err.problems().iter().map(|p| p.to_string()).collect()
    }

    #[test]
    fn grid_order_is_declaration_order_last_fastest() {
        let t = Template::from_toml_str(BAR, "bar", &[]).unwrap();
        let names: Vec<&str> = t.parameters.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["l", "v"]);
        // 2 values of l times 3 of v (1, 3/2, 2).
        assert_eq!(t.len(), 6);
        assert_eq!(t.point(0), [q("1"), q("1")]);
        assert_eq!(t.point(1), [q("1"), q("3/2")]);
        assert_eq!(t.point(3), [q("3/2"), q("1")]);
        assert_eq!(t.point(5), [q("3/2"), q("2")]);
        assert_eq!(t.segments, ["bar"]);
        assert_eq!(t.constraints, ["wall"]);
    }

    /// A segment given in pieces is solved as its pieces `bar[1]`,
    /// `bar[2]` (P-015): the columns are theirs, so every row's strain
    /// maxima find their column. The first point (`h = 0`) does not load
    /// (a piece of zero length): the columns come from the next.
    #[test]
    fn columns_are_those_of_the_solved_network() {
        let t = Template::from_toml_str(
            r#"
            [sweep]
            h = ["0", "1/2"]
            [[segment]]
            name = "bar"
            length = "1"
            area = "1"
            [[segment.initial]]
            from = "0"
            to = "h"
            velocity = "1"
            [[segment.initial]]
            from = "h"
            to = "1"
            [[node]]
            name = "tail"
            kind = "free"
            ends = ["bar.left"]
            [[node]]
            name = "wall"
            kind = "barrier"
            gap = "1/4"
            ends = ["bar.right"]
            "#,
            "pieces",
            &[],
        )
        .unwrap();
        assert!(t.scene_at(&t.point(0)).is_err());
        assert_eq!(t.segments, ["bar[1]", "bar[2]"]);
        assert_eq!(t.constraints, ["wall"]);
    }

    #[test]
    fn a_point_is_loaded_with_its_exact_values() {
        let t = Template::from_toml_str(BAR, "bar", &[]).unwrap();
        let s = t.scene_at(&t.point(4)).unwrap();
        let bar = s.network.segment(s.network.find_segment("bar").unwrap());
        // l = 3/2, v = 3/2: velocity -3/4, gap 3/20.
        assert_eq!(bar.length, q("3/2"));
        let wall = s.network.node(s.network.find_node("wall").unwrap());
        assert_eq!(
            wall.kind,
            crate::network::NodeKind::Barrier { gap: q("3/20") }
        );
    }

    #[test]
    fn overrides_replace_and_add_parameters() {
        let overrides = ["v=1/3,1/2".to_string(), "w=0:1:1/2".to_string()];
        let text = BAR.replace("area = \"1\"", "area = \"1 + w\"");
        let t = Template::from_toml_str(&text, "bar", &overrides).unwrap();
        let names: Vec<&str> = t.parameters.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["l", "v", "w"]);
        assert_eq!(t.parameters[1].values, [q("1/3"), q("1/2")]);
        assert_eq!(t.parameters[2].values, [q("0"), q("1/2"), q("1")]);
    }

    /// A parameter no expression uses is refused where it was declared
    /// (it added a column while the template kept its values), with the
    /// used name one edit away when there is just one.
    #[test]
    fn a_parameter_no_expression_uses_is_refused() {
        let text = BAR.replace("v = \"1:2:1/2\"", "v = \"1:2:1/2\"\nvv = [\"1\"]");
        let overrides = ["lx=2".to_string(), "w=1".to_string()];
        let lines = problem_lines(Template::from_toml_str(&text, "bar", &overrides));
        assert_eq!(
            lines,
            [
                r#"scene: sweep.vv is used by no expression of the template (did you mean "v"?)"#,
                // One edit from both l and v's neighbours: l only.
                r#"option --param "lx=2": names "lx", which no expression of the template uses (did you mean "l"?)"#,
                // Two used names one edit away: no guess.
                r#"option --param "w=1": names "w", which no expression of the template uses"#,
            ]
        );
    }

    #[test]
    fn a_parameter_given_twice_is_refused() {
        let overrides = ["v=1".to_string(), "v=2".to_string(), "l=1".to_string()];
        let err = Template::from_toml_str(BAR, "bar", &overrides).unwrap_err();
        assert_eq!(
            err.to_string(),
            "bar: 1 problem:\noption --param \"v=2\": gives \"v\" again, after option --param \
             \"v=1\": give each parameter once"
        );
    }

    #[test]
    fn one_edit_apart_is_one_insertion_removal_replacement_or_swap() {
        for (a, b) in [
            ("lamda", "lambda"),
            ("lambdaa", "lambda"),
            ("lambda", "lambda_"),
            ("lanbda", "lambda"),
            ("lmabda", "lambda"),
            ("x", "y"),
            ("x", ""),
        ] {
            assert!(one_edit_apart(a, b), "{a} {b}");
            assert!(one_edit_apart(b, a), "{b} {a}");
        }
        for (a, b) in [
            ("lambda", "lambda"),
            ("lmbad", "lambda"),
            ("l1", "l23"),
            ("ab", "cd"),
        ] {
            assert!(!one_edit_apart(a, b), "{a} {b}");
        }
    }

    #[test]
    fn every_bad_field_is_reported_at_once() {
        let text = BAR
            .replace("length = \"l\"", "length = \"lx + 1\"")
            .replace("area = \"1\"", "area = \"(1\"")
            .replace("gap = \"l/10\"", "gap = \"l/\"");
        let err = Template::from_toml_str(&text, "bad.toml", &["z=1,1".into()]).unwrap_err();
        let text = err.to_string();
        assert!(text.contains(r#"segment "bar": length expression "lx + 1": at position 1: unknown parameter "lx" (known: l, v)"#), "{text}");
        assert!(
            text.contains(r#"segment "bar": area expression "(1": at position 3: expected ")""#),
            "{text}"
        );
        assert!(
            text.contains(r#"node "wall": gap expression "l/": at position 3: expected a number"#),
            "{text}"
        );
        assert!(
            text.contains(r#"option --param "z=1,1": VALUES value "1" is given twice"#),
            "{text}"
        );
        assert_eq!(err.problems().len(), 4, "{text}");
    }

    #[test]
    fn bad_ranges_are_refused() {
        for (range, words) in [
            ("1:0:1/2", "towards stop"),
            ("0:1:0", "nonzero"),
            ("0:1", "start:stop:step"),
            ("0:1:x", "unknown parameter"),
            ("0:1e9:1/1000", "more than"),
        ] {
            let err = Template::from_toml_str(BAR, "bar", &[format!("v={range}")]).unwrap_err();
            assert!(err.to_string().contains(words), "{range}: {err}");
        }
        // A decreasing range with a negative step is fine: 1, 1/2, 0.
        let t = Template::from_toml_str(BAR, "bar", &["v=1:0:-1/2".into()]).unwrap();
        assert_eq!(t.parameters[1].values, [q("1"), q("1/2"), q("0")]);
    }

    /// Each range under MAX_VALUES, a grid of more than MAX_POINTS points
    /// is refused before any point is made (10^12 points grew to gigabytes
    /// with no row written).
    #[test]
    fn a_grid_of_more_than_max_points_is_refused() {
        let overrides = ["l=1:3163:1".to_string(), "v=1:3163:1".to_string()];
        let err = Template::from_toml_str(BAR, "bar", &overrides).unwrap_err();
        assert_eq!(
            err.to_string(),
            "bar: 1 problem:\nscene: the grid l (3163 values) × v (3163 values) has \
             10004569 points, more than 10000000: take fewer values"
        );
        // MAX_POINTS itself is allowed (3125 × 3200).
        let at_cap = ["l=1:3125:1".to_string(), "v=1:3200:1".to_string()];
        let t = Template::from_toml_str(BAR, "bar", &at_cap).unwrap();
        assert_eq!(t.len(), MAX_POINTS);
    }

    /// Problems every point would have are the template's, refused at
    /// once and all listed (each point's row said the same, exit 0): an
    /// unknown key, even filled by an expression, a key outside the model
    /// and a number no parameter enters; a problem of a number a parameter
    /// enters is not (the first point's gap -1/4 below).
    #[test]
    fn problems_of_every_point_are_the_templates() {
        let text = BAR
            .replace("velocity = \"-v/2\"", "velocty = \"-v/2\"\nmass = \"1\"")
            .replace("area = \"1\"", "area = \"-1\"")
            .replace("gap = \"l/10\"", "gap = \"v/2 - 3/4\"");
        let err = Template::from_toml_str(&text, "bad.toml", &[]);
        assert_eq!(err.as_ref().unwrap_err().origin(), "bad.toml");
        let lines = problem_lines(err);
        assert_eq!(lines.len(), 3, "{lines:?}");
        assert!(
            lines[0].starts_with(r#"segment "bar": mass is refused"#),
            "{lines:?}"
        );
        assert_eq!(
            lines[1..],
            [
                r#"segment "bar": unknown key "velocty" (did you mean "velocity"?)"#,
                r#"segment "bar": area must be > 0, got -1"#,
            ]
        );
        // The gap alone, negative at the first point only: rows, no refusal.
        let text = BAR.replace("gap = \"l/10\"", "gap = \"v/2 - 3/4\"");
        let t = Template::from_toml_str(&text, "gap.toml", &[]).unwrap();
        assert!(t.scene_at(&t.point(0)).is_err());
        assert_eq!(t.segments, ["bar"]);
    }

    #[test]
    fn a_value_that_breaks_the_geometry_fails_that_point_only() {
        // l = 0 makes the bar's length 0: the scene loader refuses it, and
        // a division by l fails at that point with the field named.
        let t = Template::from_toml_str(
            &BAR.replace("gap = \"l/10\"", "gap = \"1/l\""),
            "bar",
            &["l=0,1".into()],
        )
        .unwrap();
        let err = t.scene_at(&t.point(0)).unwrap_err().to_string();
        assert!(err.contains("bar at l=0, v=1"), "{err}");
        assert!(
            err.contains(r#"node "wall": gap expression "1/l": at position 2: division by zero"#),
            "{err}"
        );
        assert!(t.scene_at(&t.point(3)).is_ok());
        let t = Template::from_toml_str(BAR, "bar", &["l=0,1".into()]).unwrap();
        let err = t.scene_at(&t.point(0)).unwrap_err().to_string();
        assert!(
            err.contains(r#"segment "bar": length must be > 0"#),
            "{err}"
        );
    }
}
