//! Fast paths for the parameters extraction reads most, in their plainest form: a reference
//! (or `$`, `*`), a number, a list of up to a few numbers, a list of references, a list of
//! coordinate lists — with spaces but no comments, typed values or other surprises.
//!
//! Each function reads the parameter starting at `start` (a [`split_parameters`] offset) of
//! a list closing at `close`, and gives `None` for anything but the plain form: the caller
//! then falls back to [`parameter_at`] and [`Items`], which decode the same text to the same
//! values (a property test checks it) or say what is wrong with it. The general decoder
//! finds a list's end before walking it and returns each value through a `Result`; here a
//! list is read in one pass.
//!
//! [`split_parameters`]: super::split_parameters
//! [`parameter_at`]: super::parameter_at
//! [`Items`]: super::Items

use super::value::decimal;
use super::Value;
use crate::diagnostic::Span;

fn spaces(bytes: &[u8], mut pos: usize) -> usize {
    while bytes.get(pos).is_some_and(u8::is_ascii_whitespace) {
        pos += 1;
    }
    pos
}

/// `pos` is just after a parameter: is it followed by `,` or the list's `)`?
fn ends_parameter(bytes: &[u8], pos: usize, close: usize) -> Option<()> {
    let pos = spaces(bytes, pos);
    (pos == close || (pos < close && bytes[pos] == b',')).then_some(())
}

/// The number at `pos` and the offset after it: [`decimal`]'s, if it is the general decoder's
/// whole token (digits, signs, points, exponents); an integer is its value as an f64 (never
/// −0, as `Value::Integer(0)` gives 0).
fn number(bytes: &[u8], pos: usize) -> Option<(f64, usize)> {
    let (x, end, real) = decimal(bytes, pos)?;
    if bytes
        .get(end)
        .is_some_and(|b| matches!(b, b'0'..=b'9' | b'+' | b'-' | b'.' | b'E' | b'e'))
    {
        return None;
    }
    Some((if real || x != 0.0 { x } else { 0.0 }, end))
}

/// `#id` at `pos` (up to nine digits, so that it cannot overflow) and the offset after it.
fn reference_at(bytes: &[u8], pos: usize) -> Option<(u32, usize)> {
    if bytes.get(pos) != Some(&b'#') {
        return None;
    }
    let mut end = pos + 1;
    let mut id = 0u32;
    while let Some(&d) = bytes.get(end).filter(|d| d.is_ascii_digit()) {
        if end - pos > 9 {
            return None;
        }
        id = id * 10 + u32::from(d - b'0');
        end += 1;
    }
    (end > pos + 1).then_some((id, end))
}

/// A reference, `$` or `*` ([`Value::Ref`], [`Value::Null`], [`Value::Derived`]).
pub fn reference(bytes: &[u8], start: usize, close: usize) -> Option<Value<'static>> {
    let pos = spaces(bytes, start);
    let (value, end) = match bytes.get(pos)? {
        b'$' => (Value::Null, pos + 1),
        b'*' => (Value::Derived, pos + 1),
        _ => {
            let (id, end) = reference_at(bytes, pos)?;
            (Value::Ref(id), end)
        }
    };
    ends_parameter(bytes, end, close)?;
    Some(value)
}

/// A number (integer or real), as an f64.
pub fn real(bytes: &[u8], start: usize, close: usize) -> Option<f64> {
    let pos = spaces(bytes, start);
    if !matches!(bytes.get(pos)?, b'0'..=b'9' | b'+' | b'-' | b'.') {
        return None;
    }
    let (x, end) = number(bytes, pos)?;
    ends_parameter(bytes, end, close)?;
    Some(x)
}

/// Walks the plain list opened at `open`: `item` reads the item starting at the offset it is
/// given and returns the offset after it. The offset after the list's `)`.
fn items_in(bytes: &[u8], open: usize, mut item: impl FnMut(usize) -> Option<usize>) -> Option<usize> {
    if bytes.get(open) != Some(&b'(') {
        return None;
    }
    let mut pos = spaces(bytes, open + 1);
    if bytes.get(pos) == Some(&b')') {
        return Some(pos + 1);
    }
    loop {
        pos = spaces(bytes, item(pos)?);
        match bytes.get(pos)? {
            b',' => pos = spaces(bytes, pos + 1),
            b')' => return Some(pos + 1),
            _ => return None,
        }
    }
}

/// The list of numbers opened at `open` into `out`: how many, and the offset after its `)`.
/// `None` for more numbers than `out` holds.
fn numbers_in(bytes: &[u8], open: usize, out: &mut [f64]) -> Option<(usize, usize)> {
    let mut n = 0;
    let end = items_in(bytes, open, |pos| {
        let (x, end) = number(bytes, pos)?;
        *out.get_mut(n)? = x;
        n += 1;
        Some(end)
    })?;
    Some((n, end))
}

/// A list of numbers into `out`; how many there are.
pub fn numbers(bytes: &[u8], start: usize, close: usize, out: &mut [f64]) -> Option<usize> {
    let (n, end) = numbers_in(bytes, spaces(bytes, start), out)?;
    ends_parameter(bytes, end, close)?;
    Some(n)
}

/// A list of lists of two or three numbers (`IfcCartesianPointList`'s CoordList), appended to
/// `out` as `[x, y, z]` (`z` = 0 for two). On `None`, `out` may hold part of the list.
pub fn coordinates(bytes: &[u8], start: usize, close: usize, out: &mut Vec<[f64; 3]>) -> Option<()> {
    let end = items_in(bytes, spaces(bytes, start), |pos| {
        let mut xyz = [0.0; 3];
        let (n, end) = numbers_in(bytes, pos, &mut xyz)?;
        out.push(xyz);
        (n >= 2).then_some(end)
    })?;
    ends_parameter(bytes, end, close)
}

/// A list of references, each with its span: checked in one pass, then read as it is
/// iterated, without a vector.
pub fn references(bytes: &[u8], start: usize, close: usize) -> Option<References<'_>> {
    let open = spaces(bytes, start);
    let end = items_in(bytes, open, |pos| reference_at(bytes, pos).map(|(_, end)| end))?;
    ends_parameter(bytes, end, close)?;
    Some(References { bytes, pos: open + 1 })
}

/// The items of a list that [`references`] has checked.
#[derive(Debug, Clone)]
pub struct References<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl Iterator for References<'_> {
    type Item = (u32, Span);

    fn next(&mut self) -> Option<(u32, Span)> {
        let pos = spaces(self.bytes, self.pos);
        let (id, end) = reference_at(self.bytes, pos)?;
        let after = spaces(self.bytes, end);
        self.pos = after + usize::from(self.bytes[after] == b',');
        Some((id, Span::new(pos, end)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::elem::step::{parameter_at, split_parameters, List};
    use proptest::prelude::*;

    /// Parameters of every kind, plain and not: references (some too long for a u32), `$`,
    /// `*`, numbers well and badly formed, enumerations, strings, typed values, comments.
    fn atom() -> impl Strategy<Value = String> {
        prop_oneof![
            "#[0-9]{1,11}",
            Just("$".to_string()),
            Just("*".to_string()),
            "[+-]?[0-9]{0,4}(\\.[0-9]{0,4})?([eE][+-]?[0-9]{1,2})?",
            "[0-9]{1,25}\\.",
            Just(".T.".to_string()),
            Just("'a,)'".to_string()),
            Just("IFCREAL(2.)".to_string()),
            Just("/* c */ 1.".to_string()),
            Just("#1 /* c */".to_string()),
            Just("".to_string()),
        ]
    }

    fn list(item: impl Strategy<Value = String>) -> impl Strategy<Value = String> {
        let separator = prop_oneof![Just(","), Just(" , "), Just(",,"), Just(" "), Just(",\n")];
        (proptest::collection::vec((item, separator), 0..5), " ?").prop_map(|(items, space)| {
            let mut text = format!("({space}");
            for (i, (item, sep)) in items.iter().enumerate() {
                if i > 0 {
                    text.push_str(sep);
                }
                text.push_str(item);
            }
            text + ")"
        })
    }

    fn parameter() -> impl Strategy<Value = String> {
        let value = prop_oneof![
            atom(),
            list(atom()),
            list(list(atom())),
            // Two values where one belongs.
            (atom(), list(atom())).prop_map(|(a, l)| format!("{a} {l}")),
            (list(atom()), atom()).prop_map(|(l, a)| format!("{l}{a}")),
        ];
        (" ?", value, " ?").prop_map(|(a, v, b)| format!("{a}{v}{b}"))
    }

    /// The numbers of a list value as the general decoder reads them (`None` if an item is
    /// not a number).
    fn general_numbers(list: List<'_>) -> Option<Vec<f64>> {
        list.iter().map(|item| item.ok()?.0.as_f64()).collect()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(5_000))]

        #[test]
        fn fast_paths_agree_with_the_general_decoder(
            params in proptest::collection::vec(parameter(), 1..4),
        ) {
            let text = format!("({})", params.join(","));
            let bytes = text.as_bytes();
            let mut starts = [0u32; 8];
            let Ok((count, close)) = split_parameters(bytes, 0, &mut starts) else {
                return Ok(());
            };
            for &start in &starts[..count.min(8)] {
                let start = start as usize;
                let general = parameter_at(bytes, start, close).map(|(v, _)| v);
                if let Some(value) = reference(bytes, start, close) {
                    prop_assert_eq!(&general, &Ok(value), "{}", text);
                }
                if let Some(x) = real(bytes, start, close) {
                    let expected = general.clone().ok().and_then(|v| v.as_f64()).map(f64::to_bits);
                    prop_assert_eq!(expected, Some(x.to_bits()), "{}", text);
                }
                let list = match &general {
                    Ok(Value::List(list)) => Some(*list),
                    _ => None,
                };
                let mut out = [0.0; 3];
                if let Some(n) = numbers(bytes, start, close, &mut out) {
                    let expected = list.and_then(general_numbers);
                    prop_assert_eq!(expected, Some(out[..n].to_vec()), "{}", text);
                }
                let mut points = Vec::new();
                if coordinates(bytes, start, close, &mut points).is_some() {
                    let expected: Option<Vec<[f64; 3]>> = list.and_then(|l| {
                        l.iter()
                            .map(|item| match item.ok()?.0 {
                                Value::List(inner) => {
                                    let xs = general_numbers(inner)?;
                                    (2..=3).contains(&xs.len()).then(|| [xs[0], xs[1], xs.get(2).copied().unwrap_or(0.0)])
                                }
                                _ => None,
                            })
                            .collect()
                    });
                    prop_assert_eq!(expected, Some(points), "{}", text);
                }
                if let Some(refs) = references(bytes, start, close) {
                    let refs: Vec<(u32, Span)> = refs.collect();
                    let expected: Option<Vec<(u32, Span)>> = list.and_then(|l| {
                        l.iter()
                            .map(|item| match item.ok()? {
                                (Value::Ref(id), span) => Some((id, span)),
                                _ => None,
                            })
                            .collect()
                    });
                    prop_assert_eq!(expected, Some(refs), "{}", text);
                }
            }
        }
    }

    #[test]
    fn plain_parameters_take_the_fast_path() {
        let text = b"(#12, $,-2.5E-1 ,(1.,2, 3.),((0.,0.),(5.,0.,1.)),(#1,#22),())";
        let mut starts = [0u32; 8];
        let (count, close) = split_parameters(text, 0, &mut starts).unwrap();
        assert_eq!(count, 7);
        let at = |i: usize| starts[i] as usize;
        assert_eq!(reference(text, at(0), close), Some(Value::Ref(12)));
        assert_eq!(reference(text, at(1), close), Some(Value::Null));
        assert_eq!(real(text, at(2), close), Some(-0.25));
        let mut xyz = [0.0; 3];
        assert_eq!(numbers(text, at(3), close, &mut xyz), Some(3));
        assert_eq!(xyz, [1.0, 2.0, 3.0]);
        let mut points = Vec::new();
        assert_eq!(coordinates(text, at(4), close, &mut points), Some(()));
        assert_eq!(points, vec![[0.0, 0.0, 0.0], [5.0, 0.0, 1.0]]);
        let refs: Vec<u32> = references(text, at(5), close).unwrap().map(|r| r.0).collect();
        assert_eq!(refs, vec![1, 22]);
        assert_eq!(references(text, at(6), close).unwrap().count(), 0);
    }
}
