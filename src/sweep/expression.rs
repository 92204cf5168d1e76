//! Exact arithmetic expressions over named parameters: `"lambda^2"`,
//! `"1 - l1 - l2"`, `"3*lambda/2"`.
//!
//! The syntax: `+ - * /`, integer powers `^` (right-associative, binding
//! tighter than unary minus: `-2^2 = -4`), parentheses, unary `+`/`-`,
//! parameter names (`[A-Za-z_][A-Za-z0-9_]*`) and numbers in the forms the
//! scene loader accepts (`3`, `0.2`, `1.5e-3`; a fraction `37/20` is a
//! division and has the same value). Every value is a `BigRational`: no
//! rounding anywhere.
//!
//! A small recursive-descent parser is written here because no crate
//! evaluates expressions in exact rationals (evalexpr and meval compute in
//! `f64`).
//!
//! ```
//! use exactwave::sweep::Expression;
//! use exactwave::number::parse_exact;
//! let e = Expression::parse("1 - l1/2").unwrap();
//! let v = e.eval(&|name| (name == "l1").then(|| parse_exact("0.4").unwrap())).unwrap();
//! assert_eq!(v.to_string(), "4/5");
//! ```

use num_rational::BigRational;
use num_traits::{ToPrimitive, Zero};

use crate::number::parse_exact;

/// The largest `|n|` accepted in `x^n`: enough for any geometry, small
/// enough that a typo cannot ask for a number of millions of digits.
pub const MAX_POWER: i64 = 1000;

/// The deepest nesting accepted (parentheses, signs and powers inside one
/// another): no formula of a geometry comes near it, and parsing and
/// evaluating recurse a few frames a level, so 200 levels fit the 2 MiB
/// stack of a worker thread even in a debug build (about 1.5 MiB there).
pub const MAX_NESTING: usize = 200;

/// The most bits accepted for the numerator or the denominator of any
/// intermediate result (about 30,000 decimal digits): far beyond any
/// geometry, and small enough that each operation takes milliseconds (the
/// big-number crate's gcd is quadratic in the size).
pub const MAX_BITS: u64 = 100_000;

/// A parsed expression: evaluate it with [`Expression::eval`].
#[derive(Debug, Clone, PartialEq)]
pub struct Expression {
    node: Node,
}

#[derive(Debug, Clone, PartialEq)]
enum Node {
    Number(BigRational),
    /// A parameter name and its 1-based position in the text.
    Name(String, usize),
    Neg(Box<Node>),
    /// A run of `+ -` or of `* /`, left to right: the first operand, then
    /// each operator with its position and its operand. A list rather than
    /// nested pairs, so that `1+1+…+1` is no deeper than `1+1`.
    Chain(Box<Node>, Vec<(Op, usize, Node)>),
    /// Base, exponent and the operator's position.
    Pow(Box<Node>, Box<Node>, usize),
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Op {
    Add,
    Sub,
    Mul,
    Div,
}

/// What is wrong with an expression, and where (1-based character
/// position in its text).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ExpressionError {
    /// The text does not parse: what was expected.
    #[error("at position {position}: {message}")]
    Syntax {
        /// Where.
        position: usize,
        /// What was expected or found.
        message: String,
    },
    /// A name that is not a parameter.
    #[error("at position {position}: unknown parameter {name:?} (known: {known})")]
    UnknownParameter {
        /// Where.
        position: usize,
        /// The name.
        name: String,
        /// The known parameters, comma-separated (or "none").
        known: String,
    },
    /// A division by zero (or zero to a negative power).
    #[error("at position {position}: division by zero")]
    DivisionByZero {
        /// The operator's position.
        position: usize,
    },
    /// A power whose exponent is not an integer, or beyond ±[`MAX_POWER`].
    #[error(
        "at position {position}: the exponent must be an integer within ±{MAX_POWER}, got {exponent}"
    )]
    BadPower {
        /// The operator's position.
        position: usize,
        /// The exponent's exact value.
        exponent: String,
    },
    /// Parentheses, signs and powers nested deeper than [`MAX_NESTING`].
    #[error(
        "at position {position}: nested deeper than {MAX_NESTING} levels (parentheses, signs and powers)"
    )]
    TooDeep {
        /// Where the level beyond the limit starts.
        position: usize,
    },
    /// A result whose numerator or denominator would exceed [`MAX_BITS`].
    #[error(
        "at position {position}: the result would have up to {bits} bits, beyond the limit of {MAX_BITS} bits (about 30,000 digits)"
    )]
    TooLarge {
        /// The operator's position.
        position: usize,
        /// The bound on the result's size, estimated from the operands'.
        bits: u64,
    },
}

impl Expression {
    /// Parses `text`; the error names the position and what was expected.
    pub fn parse(text: &str) -> Result<Expression, ExpressionError> {
        let mut p = Parser {
            chars: text.chars().collect(),
            at: 0,
            depth: 0,
        };
        let node = p.sum()?;
        p.skip_space();
        if p.at < p.chars.len() {
            return Err(p.error(format!("unexpected {:?}", p.chars[p.at])));
        }
        Ok(Expression { node })
    }

    /// The parameter names it uses, in order of appearance, each once.
    pub fn names(&self) -> Vec<(String, usize)> {
        fn walk(n: &Node, out: &mut Vec<(String, usize)>) {
            match n {
                Node::Number(_) => {}
                Node::Name(s, at) => {
                    if !out.iter().any(|(o, _)| o == s) {
                        out.push((s.clone(), *at));
                    }
                }
                Node::Neg(a) => walk(a, out),
                Node::Chain(first, rest) => {
                    walk(first, out);
                    for (_, _, b) in rest {
                        walk(b, out);
                    }
                }
                Node::Pow(a, b, _) => {
                    walk(a, out);
                    walk(b, out);
                }
            }
        }
        let mut out = Vec::new();
        walk(&self.node, &mut out);
        out
    }

    /// Evaluates exactly, `value(name)` giving each parameter's value
    /// (`None`: unknown, reported with no list of known names; callers
    /// check names first with [`Expression::check_names`]).
    pub fn eval(
        &self,
        value: &dyn Fn(&str) -> Option<BigRational>,
    ) -> Result<BigRational, ExpressionError> {
        eval(&self.node, value)
    }

    /// Every name that is not among `known`, as errors listing the known
    /// ones.
    pub fn check_names(&self, known: &[&str]) -> Vec<ExpressionError> {
        let list = if known.is_empty() {
            "none".to_string()
        } else {
            known.join(", ")
        };
        self.names()
            .into_iter()
            .filter(|(n, _)| !known.contains(&n.as_str()))
            .map(|(name, position)| ExpressionError::UnknownParameter {
                position,
                name,
                known: list.clone(),
            })
            .collect()
    }
}

fn eval(
    node: &Node,
    value: &dyn Fn(&str) -> Option<BigRational>,
) -> Result<BigRational, ExpressionError> {
    Ok(match node {
        Node::Number(q) => q.clone(),
        Node::Name(name, position) => {
            value(name).ok_or_else(|| ExpressionError::UnknownParameter {
                position: *position,
                name: name.clone(),
                known: "see the [sweep] table".to_string(),
            })?
        }
        Node::Neg(a) => -eval(a, value)?,
        Node::Chain(first, rest) => {
            let mut a = eval(first, value)?;
            for (op, position, b) in rest {
                a = apply(*op, a, eval(b, value)?, *position)?;
            }
            a
        }
        Node::Pow(a, b, position) => power(eval(a, value)?, &eval(b, value)?, *position)?,
    })
}

fn apply(
    op: Op,
    a: BigRational,
    b: BigRational,
    position: usize,
) -> Result<BigRational, ExpressionError> {
    if op == Op::Div && b.is_zero() {
        return Err(ExpressionError::DivisionByZero { position });
    }
    // The unreduced result's numerator and denominator bound the reduced
    // one's, and cost nothing to estimate.
    let ((an, ad), (bn, bd)) = (bits(&a), bits(&b));
    check_size(
        match op {
            Op::Add | Op::Sub => ((an + bd).max(bn + ad) + 1).max(ad + bd),
            Op::Mul => (an + bn).max(ad + bd),
            Op::Div => (an + bd).max(ad + bn),
        },
        position,
    )?;
    Ok(match op {
        Op::Add => a + b,
        Op::Sub => a - b,
        Op::Mul => a * b,
        Op::Div => a / b,
    })
}

/// The bit lengths of the numerator and the denominator.
fn bits(q: &BigRational) -> (u64, u64) {
    (q.numer().bits(), q.denom().bits())
}

fn check_size(bits: u64, position: usize) -> Result<(), ExpressionError> {
    if bits > MAX_BITS {
        return Err(ExpressionError::TooLarge { position, bits });
    }
    Ok(())
}

fn power(
    base: BigRational,
    exponent: &BigRational,
    position: usize,
) -> Result<BigRational, ExpressionError> {
    let n = exponent
        .is_integer()
        .then(|| exponent.to_integer().to_i64())
        .flatten()
        .filter(|n| n.abs() <= MAX_POWER)
        .ok_or_else(|| ExpressionError::BadPower {
            position,
            exponent: exponent.to_string(),
        })?;
    if n < 0 && base.is_zero() {
        return Err(ExpressionError::DivisionByZero { position });
    }
    let (num, den) = bits(&base);
    check_size(n.unsigned_abs() * num.max(den), position)?;
    let magnitude = num_traits::pow(base, n.unsigned_abs() as usize);
    Ok(if n < 0 { magnitude.recip() } else { magnitude })
}

/// A lone operand stays itself: no node for a run of one.
fn chain(first: Node, rest: Vec<(Op, usize, Node)>) -> Node {
    if rest.is_empty() {
        first
    } else {
        Node::Chain(Box::new(first), rest)
    }
}

struct Parser {
    chars: Vec<char>,
    at: usize,
    /// How many calls of `unary` are open: every recursion passes there.
    depth: usize,
}

impl Parser {
    fn error(&self, message: String) -> ExpressionError {
        ExpressionError::Syntax {
            position: self.at + 1,
            message,
        }
    }

    fn skip_space(&mut self) {
        while self.chars.get(self.at).is_some_and(|c| c.is_whitespace()) {
            self.at += 1;
        }
    }

    /// The next non-space character, not consumed.
    fn peek(&mut self) -> Option<char> {
        self.skip_space();
        self.chars.get(self.at).copied()
    }

    fn sum(&mut self) -> Result<Node, ExpressionError> {
        let first = self.product()?;
        let mut rest = Vec::new();
        while let Some(c @ ('+' | '-')) = self.peek() {
            let position = self.at + 1;
            self.at += 1;
            let op = if c == '+' { Op::Add } else { Op::Sub };
            rest.push((op, position, self.product()?));
        }
        Ok(chain(first, rest))
    }

    fn product(&mut self) -> Result<Node, ExpressionError> {
        let first = self.unary()?;
        let mut rest = Vec::new();
        while let Some(c @ ('*' | '/')) = self.peek() {
            let position = self.at + 1;
            self.at += 1;
            let op = if c == '*' { Op::Mul } else { Op::Div };
            rest.push((op, position, self.unary()?));
        }
        Ok(chain(first, rest))
    }

    fn unary(&mut self) -> Result<Node, ExpressionError> {
        if self.depth > MAX_NESTING {
            self.skip_space();
            return Err(ExpressionError::TooDeep {
                position: self.at + 1,
            });
        }
        self.depth += 1;
        let node = self.signed();
        self.depth -= 1;
        node
    }

    fn signed(&mut self) -> Result<Node, ExpressionError> {
        match self.peek() {
            Some('-') => {
                self.at += 1;
                Ok(Node::Neg(Box::new(self.unary()?)))
            }
            Some('+') => {
                self.at += 1;
                self.unary()
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<Node, ExpressionError> {
        let base = self.atom()?;
        if self.peek() == Some('^') {
            let position = self.at + 1;
            self.at += 1;
            // Right-associative, and `2^-1` is allowed.
            let exponent = self.unary()?;
            return Ok(Node::Pow(Box::new(base), Box::new(exponent), position));
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Node, ExpressionError> {
        match self.peek() {
            Some('(') => {
                self.at += 1;
                let inner = self.sum()?;
                if self.peek() != Some(')') {
                    return Err(self.error("expected \")\"".to_string()));
                }
                self.at += 1;
                Ok(inner)
            }
            Some(c) if c.is_ascii_digit() || c == '.' => self.number(),
            Some(c) if c.is_ascii_alphabetic() || c == '_' => {
                let start = self.at;
                while self
                    .chars
                    .get(self.at)
                    .is_some_and(|c| c.is_ascii_alphanumeric() || *c == '_')
                {
                    self.at += 1;
                }
                let name: String = self.chars[start..self.at].iter().collect();
                Ok(Node::Name(name, start + 1))
            }
            Some(c) => Err(self.error(format!(
                "expected a number, a parameter or \"(\", found {c:?}"
            ))),
            None => {
                Err(self
                    .error("expected a number, a parameter or \"(\", found the end".to_string()))
            }
        }
    }

    /// Digits, an optional fraction, an optional exponent `e±N`: the
    /// lexeme is read by the scene loader's own number parser.
    fn number(&mut self) -> Result<Node, ExpressionError> {
        let start = self.at;
        let digit = |p: &Parser, i: usize| p.chars.get(i).is_some_and(char::is_ascii_digit);
        while digit(self, self.at) || self.chars.get(self.at) == Some(&'.') {
            self.at += 1;
        }
        if matches!(self.chars.get(self.at), Some('e' | 'E')) {
            let sign = matches!(self.chars.get(self.at + 1), Some('+' | '-')) as usize;
            if digit(self, self.at + 1 + sign) {
                self.at += 1 + sign;
                while digit(self, self.at) {
                    self.at += 1;
                }
            }
        }
        let lexeme: String = self.chars[start..self.at].iter().collect();
        parse_exact(&lexeme)
            .map(Node::Number)
            .map_err(|e| ExpressionError::Syntax {
                position: start + 1,
                message: format!("number {e}"),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> BigRational {
        parse_exact(s).unwrap()
    }

    fn eval_with(text: &str, params: &[(&str, &str)]) -> Result<BigRational, ExpressionError> {
        let e = Expression::parse(text)?;
        e.eval(&|name| params.iter().find(|(n, _)| *n == name).map(|(_, v)| q(v)))
    }

    #[test]
    fn arithmetic_by_hand() {
        // 1 - 0.2 - 0.4 = 2/5
        assert_eq!(
            eval_with("1 - l1 - l2", &[("l1", "0.2"), ("l2", "0.4")]),
            Ok(q("2/5"))
        );
        // (1/3)^2 = 1/9
        assert_eq!(eval_with("lambda^2", &[("lambda", "1/3")]), Ok(q("1/9")));
        // 3*3/2 = 9/2
        assert_eq!(eval_with("3*lambda/2", &[("lambda", "3")]), Ok(q("9/2")));
        // a fraction is a division: 37/20
        assert_eq!(eval_with("37/20", &[]), Ok(q("1.85")));
        // 1e-3 and 2.5E+1
        assert_eq!(eval_with("1e-3 + 2.5E+1", &[]), Ok(q("25001/1000")));
        // -2^2 = -(2^2); 2^3^2 = 2^9; 2^-2 = 1/4
        assert_eq!(eval_with("-2^2", &[]), Ok(q("-4")));
        assert_eq!(eval_with("2^3^2", &[]), Ok(q("512")));
        assert_eq!(eval_with("2^-2", &[]), Ok(q("1/4")));
        // precedence and parentheses: 1 + 2*3 = 7, (1 + 2)*3 = 9
        assert_eq!(eval_with("1 + 2*3", &[]), Ok(q("7")));
        assert_eq!(eval_with("(1 + 2)*3", &[]), Ok(q("9")));
        // left-associative: 8/4/2 = 1, 5-3-1 = 1
        assert_eq!(eval_with("8/4/2", &[]), Ok(q("1")));
        assert_eq!(eval_with("5-3-1", &[]), Ok(q("1")));
        // (2/3)^-2 = 9/4, exactly
        assert_eq!(eval_with("(2/3)^(0-2)", &[]), Ok(q("9/4")));
    }

    #[test]
    fn errors_name_the_position_and_the_problem() {
        assert_eq!(
            eval_with("1/(l1 - l1)", &[("l1", "1")]),
            Err(ExpressionError::DivisionByZero { position: 2 })
        );
        assert_eq!(
            eval_with("2^(1/2)", &[]),
            Err(ExpressionError::BadPower {
                position: 2,
                exponent: "1/2".into()
            })
        );
        assert_eq!(
            eval_with("0^-1", &[]),
            Err(ExpressionError::DivisionByZero { position: 2 })
        );
        assert!(matches!(
            eval_with("2^2000", &[]),
            Err(ExpressionError::BadPower { .. })
        ));
        let e = Expression::parse("1 + * 2").unwrap_err();
        assert!(
            matches!(e, ExpressionError::Syntax { position: 5, .. }),
            "{e}"
        );
        let e = Expression::parse("(1 + 2").unwrap_err();
        assert!(
            matches!(e, ExpressionError::Syntax { position: 7, .. }),
            "{e}"
        );
        let e = Expression::parse("1 2").unwrap_err();
        assert!(
            matches!(e, ExpressionError::Syntax { position: 3, .. }),
            "{e}"
        );
        let e = Expression::parse("0.2.3").unwrap_err();
        assert!(
            matches!(e, ExpressionError::Syntax { position: 1, .. }),
            "{e}"
        );
        assert!(Expression::parse("").is_err());
    }

    /// Nesting one level beyond the limit, the forms the fuzzer found
    /// (signs, powers, parentheses) and far beyond: an error at the first
    /// character of the level too many, not a stack overflow.
    #[test]
    fn nesting_beyond_the_limit_is_an_error_not_a_stack_overflow() {
        let signs = |k| format!("{}1", "-".repeat(k));
        let powers = |k| format!("2{}", "^1".repeat(k));
        let parens = |k| format!("{}1{}", "(".repeat(k), ")".repeat(k));
        for k in [MAX_NESTING + 1, 5000, 20_000] {
            for (text, position) in [(signs(k), 202), (powers(k), 403), (parens(k), 202)] {
                assert_eq!(
                    Expression::parse(&text),
                    Err(ExpressionError::TooDeep { position }),
                    "{k}"
                );
            }
        }
        let e = Expression::parse(&signs(MAX_NESTING + 1)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "at position 202: nested deeper than 200 levels (parentheses, signs and powers)"
        );
    }

    /// The deepest accepted expressions, and a sum of 100,000 terms, parse
    /// and evaluate on the 2 MiB stack of a spawned thread (rayon's workers
    /// evaluate) in a debug build: neither the parser nor the evaluator
    /// recurses more than a few frames a level. 200 parentheses take about
    /// 1.5 MiB here, the most of these.
    #[test]
    fn the_deepest_accepted_nesting_evaluates_on_a_worker_stack() {
        let n = MAX_NESTING;
        let cases = [
            (format!("{}1", "-".repeat(n)), "1"),
            (format!("2{}", "^1".repeat(n)), "2"),
            (format!("{}1{}", "(".repeat(n), ")".repeat(n)), "1"),
            // A sign, parentheses and a power each time, around a sum and
            // a product: -(1 + 2*1^-3) = -3.
            (
                format!("{}1{}", "-(1+2*1^".repeat(n / 3), ")".repeat(n / 3)),
                "-3",
            ),
            (format!("{}1", "1+".repeat(100_000)), "100001"),
        ];
        let run = std::thread::Builder::new()
            .stack_size(2 * 1024 * 1024)
            .spawn(move || {
                for (text, value) in cases {
                    assert_eq!(eval_with(&text, &[]), Ok(q(value)), "{}", &text[..20]);
                }
            })
            .unwrap();
        run.join().unwrap();
    }

    /// `(10^1000)^1000` used to take minutes (and stacked once more,
    /// forever): each result is bounded from its operands' sizes before it
    /// is computed. 2^99 has 100 bits, 2^100 has 101.
    #[test]
    fn results_beyond_the_size_limit_are_refused_before_computing() {
        let too_large = |position, bits| Err(ExpressionError::TooLarge { position, bits });
        assert_eq!(eval_with("(2^99)^1000", &[]), Ok(q("2").pow(99_000)));
        assert_eq!(eval_with("(2^100)^1000", &[]), too_large(8, 101_000));
        assert_eq!(eval_with("(2^100)^-1000", &[]), too_large(8, 101_000));
        assert_eq!(eval_with("(10^1000)^200", &[]), too_large(10, 664_400));
        assert_eq!(
            eval_with("(10^1000)^1000*0+1", &[]),
            too_large(10, 3_322_000)
        );
        assert_eq!(
            eval_with("((10^1000)^1000)^1000", &[]),
            too_large(11, 3_322_000)
        );
        // Products, quotients and sums: 2^60000 has 60,001 bits.
        let big = [("x", "2"), ("y", "3")];
        assert_eq!(
            eval_with("x^600 * 2^1000", &big).map(|v| v.numer().bits()),
            Ok(1601)
        );
        let huge = "(2^1000)^60";
        assert_eq!(
            eval_with(&format!("{huge} * {huge}"), &[]),
            too_large(13, 120_002)
        );
        assert_eq!(
            eval_with(&format!("{huge} / (1/{huge})"), &[]),
            too_large(13, 120_002)
        );
        assert_eq!(
            eval_with(&format!("{huge} + 1/{huge}"), &[]),
            too_large(13, 120_003)
        );
        assert_eq!(
            eval_with(&format!("{huge} + {huge}"), &[]).map(|v| v.numer().bits()),
            Ok(60_002)
        );
        let e = eval_with("(2^100)^1000", &[]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "at position 8: the result would have up to 101000 bits, beyond the limit of 100000 bits (about 30,000 digits)"
        );
    }

    #[test]
    fn unknown_names_list_the_known_ones() {
        let e = Expression::parse("lamda * 2 + l1").unwrap();
        let errors = e.check_names(&["lambda", "l1"]);
        assert_eq!(errors.len(), 1);
        assert_eq!(
            errors[0].to_string(),
            "at position 1: unknown parameter \"lamda\" (known: lambda, l1)"
        );
        assert_eq!(e.names(), vec![("lamda".into(), 1), ("l1".into(), 13)]);
    }
}
