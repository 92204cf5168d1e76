//! Exact parsing of the number strings of scene files and the command line:
//! integers `"3"`, fractions `"37/20"`, decimals `"0.2"` (read as 1/5) and
//! decimals with an exponent `"1.5e-3"`, each with an optional sign.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Zero;

/// Why a number string was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ParseNumberError {
    /// The text is empty or only whitespace.
    #[error("is empty")]
    Empty,
    /// A fraction `p/q` with `q = 0` (the text as given).
    #[error("{0:?} divides by zero")]
    ZeroDenominator(String),
    /// Not an integer, fraction or decimal (the text as given).
    #[error("{0:?} is not an exact number (write \"3\", \"37/20\", \"0.2\" or \"1.5e-3\")")]
    Malformed(String),
    /// A decimal whose exponent is beyond the accepted range (the text as
    /// given).
    #[error("{0:?} has an exponent beyond ±{MAX_EXPONENT}")]
    ExponentOutOfRange(String),
    /// A text of more than `MAX_LENGTH` characters (its first 20, and
    /// its length: the whole text could be megabytes).
    #[error("{0:?}… has {1} characters, more than the {MAX_LENGTH} accepted for one number")]
    TooLong(String, usize),
}

/// Parses an exact number.
///
/// ```
/// use exactwave::number::parse_exact;
/// assert_eq!(parse_exact("0.2").unwrap().to_string(), "1/5");
/// assert_eq!(parse_exact("-37/20").unwrap().to_string(), "-37/20");
/// assert_eq!(parse_exact("2.5e-1").unwrap().to_string(), "1/4");
/// assert!(parse_exact("1/0").is_err());
/// assert!(parse_exact("0.2.3").is_err());
/// ```
pub fn parse_exact(text: &str) -> Result<BigRational, ParseNumberError> {
    let length = text.chars().count();
    if length > MAX_LENGTH {
        let start = text.chars().take(20).collect();
        return Err(ParseNumberError::TooLong(start, length));
    }
    let s = text.trim();
    if s.is_empty() {
        return Err(ParseNumberError::Empty);
    }
    let malformed = || ParseNumberError::Malformed(text.to_string());
    if let Some((num, den)) = s.split_once('/') {
        let n = parse_integer(num).ok_or_else(malformed)?;
        let d = parse_unsigned(den).ok_or_else(malformed)?;
        if d.is_zero() {
            return Err(ParseNumberError::ZeroDenominator(text.to_string()));
        }
        return Ok(BigRational::new(n, d));
    }
    match parse_decimal(s) {
        Some(Decimal::Value(q)) => Ok(q),
        Some(Decimal::ExponentOutOfRange) => {
            Err(ParseNumberError::ExponentOutOfRange(text.to_string()))
        }
        None => Err(malformed()),
    }
}

/// The longest number text accepted, in characters: exact results of
/// thousands of digits paste in whole, and reading one stays under a
/// second (the big-number crate reads and reduces in quadratic time: a
/// million digits took over a minute).
pub const MAX_LENGTH: usize = 100_000;

/// The largest decimal exponent accepted: `1e1000` has 3,322 bits, already
/// far beyond any physical scene; `1e999999` would take megabytes.
pub const MAX_EXPONENT: i64 = 1000;

enum Decimal {
    Value(BigRational),
    ExponentOutOfRange,
}

fn parse_unsigned(s: &str) -> Option<BigInt> {
    if s.is_empty() || !s.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    s.parse().ok()
}

fn split_sign(s: &str) -> (bool, &str) {
    match s.as_bytes().first() {
        Some(b'-') => (true, &s[1..]),
        Some(b'+') => (false, &s[1..]),
        _ => (false, s),
    }
}

fn parse_integer(s: &str) -> Option<BigInt> {
    let (neg, digits) = split_sign(s);
    let n = parse_unsigned(digits)?;
    Some(if neg { -n } else { n })
}

fn parse_decimal(s: &str) -> Option<Decimal> {
    let (neg, rest) = split_sign(s);
    let (mantissa, exponent) = match rest.find(['e', 'E']) {
        Some(i) => (&rest[..i], Some(&rest[i + 1..])),
        None => (rest, None),
    };
    let (int_part, frac_part) = match mantissa.split_once('.') {
        Some((i, f)) => (i, f),
        None => (mantissa, ""),
    };
    if int_part.is_empty() && frac_part.is_empty() {
        return None;
    }
    let all_digits = |p: &str| p.bytes().all(|b| b.is_ascii_digit());
    if !all_digits(int_part) || !all_digits(frac_part) {
        return None;
    }
    let digits: BigInt = format!("{int_part}{frac_part}").parse().ok()?;
    let mut exp: i64 = -(frac_part.len() as i64);
    if let Some(e) = exponent {
        let (eneg, edigits) = split_sign(e);
        if edigits.is_empty() || !all_digits(edigits) {
            return None;
        }
        let e: i64 = match edigits.parse() {
            Ok(e) if e <= MAX_EXPONENT => e,
            _ => return Some(Decimal::ExponentOutOfRange),
        };
        exp += if eneg { -e } else { e };
    }
    if exp.abs() > MAX_EXPONENT + 100_000 {
        return Some(Decimal::ExponentOutOfRange);
    }
    let ten = BigInt::from(10);
    let value = if exp >= 0 {
        BigRational::from_integer(digits * ten.pow(exp as u32))
    } else {
        BigRational::new(digits, ten.pow((-exp) as u32))
    };
    Some(Decimal::Value(if neg { -value } else { value }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> String {
        parse_exact(s).unwrap().to_string()
    }

    #[test]
    fn accepts_every_documented_form() {
        assert_eq!(q("3"), "3");
        assert_eq!(q("-3"), "-3");
        assert_eq!(q("37/20"), "37/20");
        assert_eq!(q("-6/4"), "-3/2");
        assert_eq!(q("0.2"), "1/5");
        assert_eq!(q(".5"), "1/2");
        assert_eq!(q("5."), "5");
        assert_eq!(q("-0.25"), "-1/4");
        assert_eq!(q("1e3"), "1000");
        assert_eq!(q("1.5E-3"), "3/2000");
    }

    #[test]
    fn refuses_malformed_numbers() {
        for bad in [
            "", "abc", "0.2.3", "1/", "/2", "1/-2", "1/2/3", "--1", ".", "1e", "1e+", "0x10", "1 2",
        ] {
            assert!(parse_exact(bad).is_err(), "{bad:?} should be refused");
        }
        assert_eq!(
            parse_exact("1/0"),
            Err(ParseNumberError::ZeroDenominator("1/0".into()))
        );
    }

    /// Exponents are bounded so that a typo cannot ask for a megabyte number.
    #[test]
    fn exponents_are_bounded() {
        assert_eq!(
            parse_exact("1e999999"),
            Err(ParseNumberError::ExponentOutOfRange("1e999999".into()))
        );
        assert_eq!(
            parse_exact("1e1000").unwrap(),
            BigRational::from_integer(BigInt::from(10).pow(1000))
        );
        assert_eq!(
            parse_exact("-2.5e-1000").unwrap(),
            BigRational::new((-25).into(), BigInt::from(10).pow(1001))
        );
    }

    /// A scene of `1` and a million zeros took over a minute to read: the
    /// length is refused before any big-number work, the longest accepted
    /// text still reads, with or without an exponent.
    #[test]
    fn overlong_numbers_are_refused_before_reading_them() {
        let zeros = |k| "0".repeat(k);
        let long = format!("1{}", zeros(1_000_000));
        assert_eq!(
            parse_exact(&long),
            Err(ParseNumberError::TooLong(
                "1".to_string() + &zeros(19),
                1_000_001
            ))
        );
        assert_eq!(
            parse_exact(&format!("0.{}1", zeros(MAX_LENGTH - 2)))
                .unwrap_err()
                .to_string(),
            format!(
                "\"0.{}\"… has 100001 characters, more than the 100000 accepted for one number",
                zeros(18)
            )
        );
        let ten = BigInt::from(10);
        assert_eq!(
            parse_exact(&format!("1{}", zeros(MAX_LENGTH - 1))).unwrap(),
            BigRational::from_integer(ten.pow(99_999))
        );
        assert_eq!(
            parse_exact(&format!("0.{}1", zeros(MAX_LENGTH - 3))).unwrap(),
            BigRational::new(1.into(), ten.pow(99_998))
        );
        assert_eq!(
            parse_exact(&format!("1{}e-1000", zeros(MAX_LENGTH - 7))).unwrap(),
            BigRational::from_integer(ten.pow(98_993))
        );
    }
}
