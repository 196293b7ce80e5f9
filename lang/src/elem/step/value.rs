//! Decoding the parameters of one entity instance, lazily: a list is a byte range that is
//! walked when asked for, strings stay raw until [`StepStr::decode`], so reading an attribute
//! allocates nothing.

use super::lex::{self, ScanError};
use crate::diagnostic::Span;

/// One parameter value, borrowing from the file's bytes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value<'a> {
    /// `$`: not given.
    Null,
    /// `*`: derived from a supertype's attribute.
    Derived,
    Integer(i64),
    Real(f64),
    String(StepStr<'a>),
    /// `.NAME.`, without the dots.
    Enum(&'a str),
    /// `#123`.
    Ref(u32),
    /// `"…"`, hexadecimal, without the quotes.
    Binary(&'a [u8]),
    List(List<'a>),
    /// A typed parameter `IFCLABEL('x')`: the type name and its own parameter list.
    Typed(&'a str, List<'a>),
}

impl<'a> Value<'a> {
    /// What this value is, for messages ("a string", "a reference").
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Null => "`$` (not given)",
            Value::Derived => "`*` (derived)",
            Value::Integer(_) => "an integer",
            Value::Real(_) => "a real number",
            Value::String(_) => "a string",
            Value::Enum(_) => "an enumeration",
            Value::Ref(_) => "a reference",
            Value::Binary(_) => "a binary",
            Value::List(_) => "a list",
            Value::Typed(..) => "a typed value",
        }
    }

    /// A number, integers included; a typed value (`IFCLENGTHMEASURE(2.5)`) gives its content.
    pub fn as_f64(&self) -> Option<f64> {
        match *self {
            Value::Real(x) => Some(x),
            Value::Integer(i) => Some(i as f64),
            Value::Typed(_, list) => match list.iter().next() {
                Some(Ok((inner, _))) => inner.as_f64(),
                _ => None,
            },
            _ => None,
        }
    }
}

/// The raw text of a STEP string, between its quotes, still escaped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepStr<'a>(pub &'a [u8]);

impl StepStr<'_> {
    /// Is this string `text` (ASCII, compared case-insensitively)? Without decoding when the
    /// raw text has no escapes, which is the case for identifiers like `'Body'`.
    pub fn is(&self, text: &str) -> bool {
        if self.0.contains(&b'\\') || self.0.contains(&b'\'') {
            return self.decode().eq_ignore_ascii_case(text);
        }
        self.0.eq_ignore_ascii_case(text.as_bytes())
    }

    /// Decodes `''`, `\\`, `\S\c` (ISO 8859-1 upper half), `\X\hh`, `\X2\…\X0\` (UTF-16) and
    /// `\X4\…\X0\` (UCS-4). Code-page switches `\Px\` are dropped; a malformed escape is kept
    /// as written, since a name is better shown oddly than not at all.
    pub fn decode(&self) -> String {
        let raw = self.0;
        if !raw.iter().any(|&b| b == b'\\' || b == b'\'') {
            if let Ok(plain) = std::str::from_utf8(raw) {
                return plain.to_string();
            }
        }
        let mut out = String::with_capacity(raw.len());
        let mut i = 0;
        while i < raw.len() {
            let rest = &raw[i..];
            if rest.starts_with(b"''") {
                out.push('\'');
                i += 2;
            } else if rest.starts_with(b"\\\\") {
                out.push('\\');
                i += 2;
            } else if rest.len() >= 4 && rest.starts_with(b"\\S\\") {
                out.push(char::from(rest[3].wrapping_add(128)));
                i += 4;
            } else if rest.len() >= 5 && rest[0] == b'\\' && rest[1] == b'P' && rest[3] == b'\\' {
                i += 4;
            } else if let Some((text, used)) = decode_hex_escape(rest) {
                out.push_str(&text);
                i += used;
            } else {
                // Multi-byte UTF-8 written directly (not allowed by the standard, common in files).
                let len = utf8_len(raw[i]).min(raw.len() - i);
                match std::str::from_utf8(&raw[i..i + len]) {
                    Ok(s) => out.push_str(s),
                    Err(_) => out.push(char::from(raw[i])),
                }
                i += len.max(1);
            }
        }
        out
    }
}

fn utf8_len(first: u8) -> usize {
    match first {
        0xC0..=0xDF => 2,
        0xE0..=0xEF => 3,
        0xF0..=0xF7 => 4,
        _ => 1,
    }
}

/// `\X\hh`, `\X2\hhhh…\X0\` or `\X4\hhhhhhhh…\X0\` at the start of `rest`: the text and the
/// bytes used.
fn decode_hex_escape(rest: &[u8]) -> Option<(String, usize)> {
    let hex = |s: &[u8]| {
        std::str::from_utf8(s)
            .ok()
            .and_then(|s| u32::from_str_radix(s, 16).ok())
    };
    if rest.starts_with(b"\\X\\") && rest.len() >= 5 {
        let c = char::from_u32(hex(&rest[3..5])?)?;
        return Some((c.to_string(), 5));
    }
    let width = if rest.starts_with(b"\\X2\\") {
        4
    } else if rest.starts_with(b"\\X4\\") {
        8
    } else {
        return None;
    };
    let body_end = memchr::memmem::find(&rest[4..], b"\\X0\\")? + 4;
    let body = &rest[4..body_end];
    if body.len() % width != 0 {
        return None;
    }
    let units: Vec<u32> = body.chunks(width).map(hex).collect::<Option<_>>()?;
    let text = if width == 4 {
        let units: Vec<u16> = units.iter().map(|&u| u as u16).collect();
        String::from_utf16(&units).ok()?
    } else {
        units
            .iter()
            .map(|&u| char::from_u32(u))
            .collect::<Option<String>>()?
    };
    Some((text, body_end + 4))
}

/// A parenthesised parameter list: the offsets just after its `(` and of its `)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct List<'a> {
    bytes: &'a [u8],
    start: usize,
    end: usize,
}

impl<'a> List<'a> {
    /// `open` is the offset of a `(`; finds its `)`.
    pub fn at(bytes: &'a [u8], open: usize) -> Result<Self, SyntaxError> {
        let end = list_end(bytes, open)?;
        Ok(List {
            bytes,
            start: open + 1,
            end,
        })
    }

    /// The span of the whole list, parentheses included.
    pub fn span(&self) -> Span {
        Span::new(self.start - 1, self.end + 1)
    }

    pub fn iter(&self) -> Items<'a> {
        Items {
            bytes: self.bytes,
            pos: self.start,
            end: self.end,
            first: true,
        }
    }

    /// Number of items (walks the list).
    pub fn len(&self) -> usize {
        self.iter().count()
    }

    pub fn is_empty(&self) -> bool {
        self.iter().next().is_none()
    }
}

/// A malformed parameter: where, and what was wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SyntaxError {
    pub span: Span,
    pub message: String,
}

impl From<ScanError> for SyntaxError {
    fn from(e: ScanError) -> Self {
        SyntaxError {
            span: Span::new(e.offset, e.offset + 1),
            message: e.kind.describe().to_string(),
        }
    }
}

fn syntax(offset: usize, message: impl Into<String>) -> SyntaxError {
    SyntaxError {
        span: Span::new(offset, offset + 1),
        message: message.into(),
    }
}

/// The offset of the `)` matching the `(` at `open`; parentheses inside strings and comments
/// do not count.
fn list_end(bytes: &[u8], open: usize) -> Result<usize, SyntaxError> {
    let mut depth = 0usize;
    let mut pos = open;
    loop {
        let Some(at) = lex::find_any(bytes, pos, [b'(', b')', b'\'', b'/']) else {
            return Err(syntax(open, "this `(` is never closed"));
        };
        pos = at;
        match bytes[pos] {
            b'(' => depth += 1,
            b')' => {
                depth -= 1;
                if depth == 0 {
                    return Ok(pos);
                }
            }
            b'\'' => {
                pos = lex::string_end(bytes, pos)?;
                continue;
            }
            _ if bytes.get(pos + 1) == Some(&b'*') => {
                pos = lex::comment_end(bytes, pos)?;
                continue;
            }
            _ => {}
        }
        pos += 1;
    }
}

/// The items of a [`List`], each with its span.
#[derive(Debug, Clone)]
pub struct Items<'a> {
    bytes: &'a [u8],
    pos: usize,
    end: usize,
    first: bool,
}

impl<'a> Iterator for Items<'a> {
    type Item = Result<(Value<'a>, Span), SyntaxError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.pos >= self.end {
            return None;
        }
        let step = (|| {
            let mut pos = lex::skip_trivia(self.bytes, self.pos)?;
            if pos >= self.end {
                return Ok(None);
            }
            if !self.first {
                if self.bytes[pos] != b',' {
                    return Err(syntax(pos, "expected `,` between values"));
                }
                pos = lex::skip_trivia(self.bytes, pos + 1)?;
                if pos >= self.end {
                    return Err(syntax(pos, "expected a value after `,`"));
                }
            }
            let (value, span) = parse_value(self.bytes, pos, self.end)?;
            self.pos = span.end;
            self.first = false;
            Ok(Some((value, span)))
        })();
        if !matches!(step, Ok(Some(_))) {
            // Stop after the end or the first error: a consumer that goes on gets `None`.
            self.pos = self.end;
        }
        step.transpose()
    }
}

/// Finds where each top-level parameter of the list opened at `open` starts, in one pass over
/// its bytes, without decoding anything: `starts` receives the first offsets (later ones are
/// counted, not kept). Returns the number of parameters and the offset of the closing `)`.
pub fn split_parameters(
    bytes: &[u8],
    open: usize,
    starts: &mut [u32],
) -> Result<(usize, usize), SyntaxError> {
    let mut depth = 0usize;
    let mut count = 0usize;
    let mut pos = open;
    loop {
        // Most bytes are none of the seven that matter here: skip them by table.
        while bytes.get(pos).is_some_and(|&b| !SPLIT_BYTES[usize::from(b)]) {
            pos += 1;
        }
        let Some(&b) = bytes.get(pos) else {
            return Err(syntax(open, "this `(` is never closed"));
        };
        match b {
            b'(' => {
                depth += 1;
                if depth == 1 {
                    if let Some(s) = starts.first_mut() {
                        *s = (pos + 1) as u32;
                    }
                    count = 1;
                }
            }
            b')' => {
                depth -= 1;
                if depth == 0 {
                    // `()` has no parameter, not one empty one.
                    if count == 1 && lex::skip_trivia(bytes, open + 1)? == pos {
                        count = 0;
                    }
                    return Ok((count, pos));
                }
            }
            b',' => {
                if depth == 1 {
                    if let Some(s) = starts.get_mut(count) {
                        *s = (pos + 1) as u32;
                    }
                    count += 1;
                }
            }
            _ => {
                pos = skip_quoted(bytes, pos)?;
                continue;
            }
        }
        pos += 1;
    }
}

/// After a `'`, `"` or `/` at `pos` that [`split_parameters`] stopped at: the offset after the
/// string, binary or comment it starts (or after a plain `/`). Out of line, so that the loop
/// over parentheses and commas keeps its state in registers.
#[inline(never)]
fn skip_quoted(bytes: &[u8], pos: usize) -> Result<usize, SyntaxError> {
    Ok(match bytes[pos] {
        b'\'' => lex::string_end(bytes, pos)?,
        b'"' => lex::binary_end(bytes, pos)?,
        _ if bytes.get(pos + 1) == Some(&b'*') => lex::skip_trivia(bytes, pos)?,
        _ => pos + 1,
    })
}

/// The bytes [`split_parameters`] stops at.
const SPLIT_BYTES: [bool; 256] = {
    let mut table = [false; 256];
    let mut i = 0;
    let special = b"(),'\"/";
    while i < special.len() {
        table[special[i] as usize] = true;
        i += 1;
    }
    table
};

/// The parameter starting at `start` (a [`split_parameters`] offset) of a list closing at
/// `close`: its value, which must be followed by `,` or the `)`.
pub fn parameter_at(bytes: &[u8], start: usize, close: usize) -> Result<(Value<'_>, Span), SyntaxError> {
    let pos = lex::skip_trivia(bytes, start)?;
    let (value, span) = parse_value(bytes, pos, close)?;
    let after = lex::skip_trivia(bytes, span.end)?;
    if after < close && bytes[after] != b',' {
        return Err(syntax(after, "expected `,` between values"));
    }
    Ok((value, span))
}

/// Parses the value starting at `pos` (after trivia), which must end before `limit`.
fn parse_value(bytes: &[u8], pos: usize, limit: usize) -> Result<(Value<'_>, Span), SyntaxError> {
    let text = |a: usize, b: usize| ascii(&bytes[a..b]);
    let Some(&first) = bytes.get(pos).filter(|_| pos < limit) else {
        return Err(syntax(pos, "expected a value"));
    };
    let (value, end) = match first {
        b'$' => (Value::Null, pos + 1),
        b'*' => (Value::Derived, pos + 1),
        b'#' => {
            let end = digits_end(bytes, pos + 1);
            let id = bytes[pos + 1..end]
                .iter()
                .try_fold(0u32, |n, d| n.checked_mul(10)?.checked_add(u32::from(d - b'0')))
                .filter(|_| end > pos + 1)
                .ok_or_else(|| syntax(pos, "expected an entity number after `#`"))?;
            (Value::Ref(id), end)
        }
        b'\'' => {
            let end = lex::string_end(bytes, pos)?;
            (Value::String(StepStr(&bytes[pos + 1..end - 1])), end)
        }
        b'"' => {
            let end = lex::binary_end(bytes, pos)?;
            (Value::Binary(&bytes[pos + 1..end - 1]), end)
        }
        b'.' if bytes
            .get(pos + 1)
            .is_some_and(|b| b.is_ascii_alphabetic() || *b == b'_') =>
        {
            let end = lex::keyword_end(bytes, pos + 1);
            if bytes.get(end) != Some(&b'.') {
                return Err(syntax(pos, "an enumeration value must end with `.`"));
            }
            (Value::Enum(text(pos + 1, end)), end + 1)
        }
        b'(' => {
            let list = List::at(bytes, pos)?;
            (Value::List(list), list.end + 1)
        }
        b'+' | b'-' | b'.' | b'0'..=b'9' => parse_number(bytes, pos)?,
        b if b.is_ascii_alphabetic() => {
            let name_end = lex::keyword_end(bytes, pos);
            let open = lex::skip_trivia(bytes, name_end)?;
            if bytes.get(open) != Some(&b'(') {
                return Err(syntax(open, "expected `(` after a type name"));
            }
            let list = List::at(bytes, open)?;
            (Value::Typed(text(pos, name_end), list), list.end + 1)
        }
        _ => {
            return Err(syntax(
                pos,
                format!("expected a value, found `{}`", char::from(first)),
            ))
        }
    };
    if end > limit {
        return Err(syntax(pos, "this value runs past the end of its list"));
    }
    Ok((value, Span::new(pos, end)))
}

/// A slice the scanner has checked to be ASCII (digits, letters, `_`, signs, dots) as text.
fn ascii(bytes: &[u8]) -> &str {
    assert!(bytes.is_ascii(), "callers only pass scanned ASCII");
    // SAFETY: ASCII (just checked, cheaply, without UTF-8 decoding) is valid UTF-8.
    unsafe { std::str::from_utf8_unchecked(bytes) }
}

fn digits_end(bytes: &[u8], mut pos: usize) -> usize {
    while pos < bytes.len() && bytes[pos].is_ascii_digit() {
        pos += 1;
    }
    pos
}

fn parse_number(bytes: &[u8], pos: usize) -> Result<(Value<'_>, usize), SyntaxError> {
    let mut end = pos;
    let mut real = false;
    while end < bytes.len() {
        match bytes[end] {
            b'0'..=b'9' | b'+' | b'-' => {}
            b'.' | b'E' | b'e' => real = true,
            _ => break,
        }
        end += 1;
    }
    let text = ascii(&bytes[pos..end]);
    let value = if real {
        decimal_real(text.as_bytes())
            .or_else(|| text.parse::<f64>().ok())
            .map(Value::Real)
    } else {
        text.parse::<i64>().ok().map(Value::Integer)
    };
    value
        .map(|v| (v, end))
        .ok_or_else(|| syntax(pos, format!("`{text}` is not a number")))
}

/// The powers of ten that an f64 holds exactly.
const EXACT_POWERS_OF_TEN: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18,
    1e19, 1e20, 1e21, 1e22,
];

/// `text` as an f64 when it is a plain decimal (`-12.5`, `0.`, `1.E-05`) of at most 19 digits,
/// at most 2^53 without its point, and a power of ten within ±22: then `digits × 10^e` (or
/// `digits / 10^−e`) is one correctly rounded operation on exact operands (Clinger's fast
/// path), so the result is exactly what `str::parse` gives. `None` for anything else (more
/// digits, a larger exponent, a malformed number), which `str::parse` then decides.
pub(super) fn decimal_real(text: &[u8]) -> Option<f64> {
    match decimal(text, 0)? {
        (x, end, _) if end == text.len() => Some(x),
        _ => None,
    }
}

/// The decimal number of [`decimal_real`]'s fast path that starts at `pos`: its value, the
/// offset after it, and whether it is written as a real (with a point or an exponent).
pub(super) fn decimal(bytes: &[u8], pos: usize) -> Option<(f64, usize, bool)> {
    let digit = |i: usize| bytes.get(i).map(|b| b.wrapping_sub(b'0')).filter(|d| *d < 10);
    let (negative, mut i) = match bytes.get(pos) {
        Some(b'-') => (true, pos + 1),
        Some(b'+') => (false, pos + 1),
        _ => (false, pos),
    };
    // Wrapping: more than 19 digits may overflow, and are refused below.
    let mut digits: u64 = 0;
    let start = i;
    while let Some(d) = digit(i) {
        digits = digits.wrapping_mul(10).wrapping_add(u64::from(d));
        i += 1;
    }
    let mut exponent: i32 = 0;
    let mut real = false;
    let mut count = i - start;
    if bytes.get(i) == Some(&b'.') {
        real = true;
        i += 1;
        let fraction = i;
        while let Some(d) = digit(i) {
            digits = digits.wrapping_mul(10).wrapping_add(u64::from(d));
            i += 1;
        }
        exponent = -((i - fraction) as i32);
        count += i - fraction;
    }
    if count == 0 || count > 19 || digits > 1 << 53 {
        return None;
    }
    if let Some(b'E' | b'e') = bytes.get(i) {
        real = true;
        let (negative_exponent, mut j) = match bytes.get(i + 1) {
            Some(b'-') => (true, i + 2),
            Some(b'+') => (false, i + 2),
            _ => (false, i + 1),
        };
        let start = j;
        let mut e: i32 = 0;
        while let Some(d) = digit(j).filter(|_| j - start < 4) {
            e = e * 10 + i32::from(d);
            j += 1;
        }
        if j == start {
            return None;
        }
        exponent += if negative_exponent { -e } else { e };
        i = j;
    }
    let power = *EXACT_POWERS_OF_TEN.get(exponent.unsigned_abs() as usize)?;
    let magnitude = if exponent < 0 {
        digits as f64 / power
    } else {
        digits as f64 * power
    };
    Some((if negative { -magnitude } else { magnitude }, i, real))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn values(text: &str) -> Vec<Value<'_>> {
        let list = List::at(text.as_bytes(), 0).unwrap();
        list.iter().map(|r| r.unwrap().0).collect()
    }

    #[test]
    fn every_kind_of_parameter() {
        let v = values("($,*,12,-0.5,1.E-05,0.,'a''b',.T.,#7,(),(1,2),IFCLABEL('x'),\"0F\")");
        assert_eq!(v[0], Value::Null);
        assert_eq!(v[1], Value::Derived);
        assert_eq!(v[2], Value::Integer(12));
        assert_eq!(v[3], Value::Real(-0.5));
        assert_eq!(v[4], Value::Real(1e-5));
        assert_eq!(v[5], Value::Real(0.0));
        assert_eq!(v[6], Value::String(StepStr(b"a''b")));
        assert_eq!(v[7], Value::Enum("T"));
        assert_eq!(v[8], Value::Ref(7));
        assert!(matches!(v[9], Value::List(l) if l.is_empty()));
        assert!(matches!(v[10], Value::List(l) if l.len() == 2));
        assert!(matches!(v[11], Value::Typed("IFCLABEL", l) if l.len() == 1));
        assert_eq!(v[12], Value::Binary(b"0F"));
    }

    #[test]
    fn comments_and_spaces_between_parameters() {
        let v = values("( 1 , /* two */ 2 ,\n 3 )");
        assert_eq!(v, vec![Value::Integer(1), Value::Integer(2), Value::Integer(3)]);
    }

    #[test]
    fn parentheses_in_comments_and_strings_do_not_close_a_nested_list() {
        let v = values("((1, /* ) */ 2), 'a)b', (3 /* ( */))");
        assert!(matches!(v[0], Value::List(l) if l.len() == 2), "{v:?}");
        assert_eq!(v[1], Value::String(StepStr(b"a)b")));
        assert!(matches!(v[2], Value::List(l) if l.len() == 1), "{v:?}");
        assert_eq!(v.len(), 3);
    }

    #[test]
    fn malformed_lists_are_errors_not_panics() {
        for text in ["(1,,2)", "(1 2)", "(1,)", "(#x)", "(.T)", "(?)"] {
            let list = List::at(text.as_bytes(), 0).unwrap();
            assert!(list.iter().any(|r| r.is_err()), "{text}");
        }
        assert!(List::at(b"(1,(2)", 0).is_err());
    }

    #[test]
    fn parameters_split_in_one_pass() {
        let text = b"(1,'a,b',(2,3),/* , */ #4,IFCLABEL('x'))";
        let mut starts = [0u32; 8];
        let (n, close) = split_parameters(text, 0, &mut starts).unwrap();
        assert_eq!((n, close), (5, text.len() - 1));
        let values: Vec<Value<'_>> = starts[..n]
            .iter()
            .map(|&s| parameter_at(text, s as usize, close).unwrap().0)
            .collect();
        assert_eq!(values[0], Value::Integer(1));
        assert_eq!(values[3], Value::Ref(4));
        assert_eq!(split_parameters(b"( )", 0, &mut starts).unwrap().0, 0);
        let (n, close) = split_parameters(b"(1 2,)", 0, &mut starts).unwrap();
        assert_eq!(n, 2);
        assert!(parameter_at(b"(1 2,)", starts[0] as usize, close).is_err());
        assert!(parameter_at(b"(1 2,)", starts[1] as usize, close).is_err());
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(20_000))]

        /// Where the fast path gives a value, it is `str::parse`'s to the bit (sign of zero
        /// included); malformed or long numbers are left to `str::parse`.
        #[test]
        fn decimal_reals_are_exactly_what_str_parse_gives(
            text in "[+-]?[0-9]{0,21}(\\.[0-9]{0,21})?([eE][+-]?[0-9]{0,5})?[.eE+-]?"
        ) {
            if let Some(fast) = decimal_real(text.as_bytes()) {
                let parsed = text.parse::<f64>();
                proptest::prop_assert_eq!(parsed.map(f64::to_bits), Ok(fast.to_bits()), "{}", text);
            }
        }

        /// The reals exporters write (shortest round trip, fixed or exponent notation, STEP's
        /// `1.E-05`) take the fast path whenever they fit it, and agree with `str::parse`.
        #[test]
        fn written_reals_parse_back_exactly(x in proptest::num::f64::NORMAL | proptest::num::f64::ZERO, decimals in 0usize..12) {
            for text in [format!("{x:?}"), format!("{x:.decimals$}"), format!("{x:E}").replace('E', ".E")] {
                let expected = text.parse::<f64>().map(f64::to_bits);
                if let Some(fast) = decimal_real(text.as_bytes()) {
                    proptest::prop_assert_eq!(expected.clone(), Ok(fast.to_bits()), "{}", text);
                }
            }
        }
    }

    #[test]
    fn the_fast_path_takes_the_usual_reals() {
        for (text, value) in [
            ("0.", 0.0),
            ("-0.5", -0.5),
            ("1.E-05", 1e-5),
            ("5000.0", 5000.0),
            ("+2.5e3", 2500.0),
        ] {
            assert_eq!(decimal_real(text.as_bytes()), Some(value), "{text}");
        }
        assert_eq!(decimal_real(b"-0.").map(f64::to_bits), Some((-0.0f64).to_bits()));
        for text in [
            "",
            ".",
            "-",
            "1e",
            "1.5.2",
            "1e-",
            "12345678901234567890.",
            "1E23",
            "1-2",
        ] {
            assert_eq!(decimal_real(text.as_bytes()), None, "{text}");
        }
    }

    #[test]
    fn string_escapes_decode() {
        let s = |raw: &str| StepStr(raw.as_bytes()).decode();
        assert_eq!(s("it''s"), "it's");
        assert_eq!(s("\\X2\\00FC\\X0\\ber"), "über");
        assert_eq!(s("\\X\\E9t\\X\\E9"), "été");
        assert_eq!(s("\\S\\i"), "é");
        assert_eq!(s("\\X4\\0001F600\\X0\\"), "😀");
        assert_eq!(s("back\\\\slash"), "back\\slash");
        assert_eq!(s("\\X2\\00F"), "\\X2\\00F");
    }
}
