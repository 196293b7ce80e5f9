//! Exact numbers. Literals are parsed into rationals and every unit conversion is exact
//! (1 in = 25.4 mm, 1 ft = 304.8 mm); only the lowered AsmRep is in f64, converted once at
//! the end with correct rounding. This keeps `7-5/8 in` and `193.675 mm` the same length.

use std::fmt;

/// A reduced fraction `num / den` with `den > 0`. Arithmetic is checked: `None` means the
/// result does not fit, which the checker reports as a number too large to be a measurement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Rational {
    num: i128,
    den: i128,
}

fn gcd(mut a: i128, mut b: i128) -> i128 {
    a = a.abs();
    b = b.abs();
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

impl Rational {
    pub const ZERO: Rational = Rational { num: 0, den: 1 };

    /// `num / den`, reduced; `None` for a zero denominator.
    pub fn new(num: i128, den: i128) -> Option<Rational> {
        if den == 0 {
            return None;
        }
        // Most lengths are whole millimetres: skip the (slow, 128-bit) reduction.
        if den == 1 {
            return Some(Rational { num, den });
        }
        let g = gcd(num, den).max(1);
        let sign = if den < 0 { -1 } else { 1 };
        Some(Rational {
            num: sign * (num / g),
            den: sign * (den / g),
        })
    }

    pub const fn integer(n: i128) -> Rational {
        Rational { num: n, den: 1 }
    }

    pub fn numer(self) -> i128 {
        self.num
    }

    pub fn denom(self) -> i128 {
        self.den
    }

    pub fn checked_add(self, other: Rational) -> Option<Rational> {
        if self.den == 1 && other.den == 1 {
            return Some(Rational::integer(self.num.checked_add(other.num)?));
        }
        let g = gcd(self.den, other.den);
        let den = (self.den / g).checked_mul(other.den)?;
        let num = self
            .num
            .checked_mul(other.den / g)?
            .checked_add(other.num.checked_mul(self.den / g)?)?;
        Rational::new(num, den)
    }

    pub fn checked_sub(self, other: Rational) -> Option<Rational> {
        self.checked_add(Rational {
            num: other.num.checked_neg()?,
            den: other.den,
        })
    }

    pub fn checked_mul(self, other: Rational) -> Option<Rational> {
        if self.den == 1 && other.den == 1 {
            return Some(Rational::integer(self.num.checked_mul(other.num)?));
        }
        let g1 = gcd(self.num, other.den).max(1);
        let g2 = gcd(other.num, self.den).max(1);
        Rational::new(
            (self.num / g1).checked_mul(other.num / g2)?,
            (self.den / g2).checked_mul(other.den / g1)?,
        )
    }

    pub fn checked_div(self, other: Rational) -> Option<Rational> {
        if other.num == 0 {
            return None;
        }
        self.checked_mul(Rational {
            num: other.den,
            den: other.num,
        })
    }

    pub fn is_negative(self) -> bool {
        self.num < 0
    }

    pub fn min(self, other: Rational) -> Rational {
        if self <= other {
            self
        } else {
            other
        }
    }

    /// The nearest f64 (correctly rounded, up to ties in the 40th significant digit): the
    /// exact decimal expansion is handed to Rust's correctly rounding float parser.
    pub fn to_f64(self) -> f64 {
        self.decimal(40).parse().unwrap_or(f64::NAN)
    }

    /// The exact value of a finite f64, as written by its shortest round-trip decimal form;
    /// `None` for NaN, infinities and values beyond i128.
    pub fn from_f64(value: f64) -> Option<Rational> {
        if !value.is_finite() {
            return None;
        }
        parse_decimal(&format!("{value}"))
    }

    /// The decimal expansion with at most `digits` digits after the point, truncated.
    fn decimal(self, digits: usize) -> String {
        let mut out = String::new();
        if self.num < 0 {
            out.push('-');
        }
        let num = self.num.unsigned_abs();
        let den = self.den.unsigned_abs();
        out.push_str(&(num / den).to_string());
        let mut rem = num % den;
        if rem != 0 {
            out.push('.');
            for _ in 0..digits {
                if rem == 0 {
                    break;
                }
                // den < 2^127, so rem * 10 < 2^131 could overflow u128 only for dens above
                // 2^124, which checked arithmetic never produces from measurements.
                let Some(scaled) = rem.checked_mul(10) else {
                    break;
                };
                out.push(char::from(b'0' + (scaled / den) as u8));
                rem = scaled % den;
            }
        }
        out
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Rational {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        // Cross-multiplication can overflow; compare through the exact difference when it
        // fits, else fall back to floats (only ever reached for absurd literals).
        match self.checked_sub(*other) {
            Some(d) => d.num.cmp(&0),
            None => self.to_f64().total_cmp(&other.to_f64()),
        }
    }
}

/// Written the way the formatter writes it: an integer, a terminating decimal, or a fraction.
impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.den == 1 {
            return write!(f, "{}", self.num);
        }
        let mut d = self.den;
        while d % 2 == 0 {
            d /= 2;
        }
        while d % 5 == 0 {
            d /= 5;
        }
        if d == 1 {
            f.write_str(&self.decimal(64))
        } else {
            write!(f, "{}/{}", self.num, self.den)
        }
    }
}

/// Parses `12`, `12.5`, `-3`, `1/2`, `7-5/8` (a mixed number, as inch sizes are written).
pub fn parse_number(text: &str) -> Option<Rational> {
    let (negative, body) = match text.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, text),
    };
    // One pass for the separators: this runs for every number of every keystroke's re-check.
    let (mut dash, mut slash) = (None, None);
    for (i, b) in body.bytes().enumerate() {
        match b {
            b'-' if dash.is_none() => dash = Some(i),
            b'/' if slash.is_none() => slash = Some(i),
            _ => {}
        }
    }
    let value = match (dash, slash) {
        (Some(dash), Some(slash)) if dash < slash => {
            let whole = Rational::integer(parse_digits(&body[..dash])?);
            let frac = Rational::new(
                parse_digits(&body[dash + 1..slash])?,
                parse_digits(&body[slash + 1..])?,
            )?;
            whole.checked_add(frac)?
        }
        (None, Some(slash)) => {
            Rational::new(parse_digits(&body[..slash])?, parse_digits(&body[slash + 1..])?)?
        }
        (None, None) => parse_decimal(body)?,
        _ => return None,
    };
    if negative {
        Rational::new(value.num.checked_neg()?, value.den)
    } else {
        Some(value)
    }
}

fn parse_digits(digits: &str) -> Option<i128> {
    if digits.is_empty() {
        return None;
    }
    digits.bytes().try_fold(0i128, |n, b| {
        if !b.is_ascii_digit() {
            return None;
        }
        n.checked_mul(10)?.checked_add(i128::from(b - b'0'))
    })
}

fn parse_decimal(text: &str) -> Option<Rational> {
    let (negative, text) = match text.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, text),
    };
    let (whole, frac) = match text.bytes().position(|b| b == b'.') {
        Some(dot) => (&text[..dot], &text[dot + 1..]),
        None => (text, ""),
    };
    let mut num = parse_digits(whole)?;
    let mut den: i128 = 1;
    for b in frac.bytes() {
        if !b.is_ascii_digit() {
            return None;
        }
        num = num.checked_mul(10)?.checked_add(i128::from(b - b'0'))?;
        den = den.checked_mul(10)?;
    }
    Rational::new(if negative { -num } else { num }, den)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i128, d: i128) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn literals_parse_exactly() {
        assert_eq!(parse_number("12"), Some(r(12, 1)));
        assert_eq!(parse_number("12.50"), Some(r(25, 2)));
        assert_eq!(parse_number("1/2"), Some(r(1, 2)));
        assert_eq!(parse_number("7-5/8"), Some(r(61, 8)));
        assert_eq!(parse_number("-3"), Some(r(-3, 1)));
        assert_eq!(parse_number("1/0"), None);
        assert_eq!(parse_number("999999999999999999999999999999999999999999"), None);
    }

    #[test]
    fn inches_convert_exactly() {
        let inch = r(254, 10);
        let length = parse_number("7-5/8").unwrap().checked_mul(inch).unwrap();
        assert_eq!(length, r(193675, 1000));
        assert_eq!(length.to_f64(), 193.675);
        assert_eq!(length.to_string(), "193.675");
    }

    #[test]
    fn floats_round_trip_through_rationals() {
        for value in [0.1, 1.0 / 3.0, 193.675, 1e-7, 123456.789, -2.5] {
            assert_eq!(Rational::from_f64(value).unwrap().to_f64(), value);
        }
        assert_eq!(r(1, 3).to_string(), "1/3");
        assert_eq!(r(1, 3).to_f64(), 1.0 / 3.0);
    }
}
