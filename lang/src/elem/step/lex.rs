//! Byte-level scanning of ISO 10303-21 text: whitespace, comments, strings and the end of an
//! entity instance. Everything works on offsets into the whole file, so that every position
//! can be reported as a span, and nothing allocates.

/// Why scanning stopped: a byte offset and what was expected there.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ScanError {
    pub offset: usize,
    pub kind: ScanErrorKind,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScanErrorKind {
    /// A `/*` without its `*/`.
    UnterminatedComment,
    /// A `'` without its closing `'`.
    UnterminatedString,
    /// A `"` binary without its closing `"`.
    UnterminatedBinary,
    /// An entity instance without its final `;`.
    UnterminatedEntity,
}

impl ScanErrorKind {
    pub fn describe(self) -> &'static str {
        match self {
            ScanErrorKind::UnterminatedComment => "this comment is never closed with `*/`",
            ScanErrorKind::UnterminatedString => "this string is never closed with `'`",
            ScanErrorKind::UnterminatedBinary => "this binary value is never closed with `\"`",
            ScanErrorKind::UnterminatedEntity => {
                "the file ends inside this entity instance: it has no final `;`"
            }
        }
    }
}

/// Skips spaces, line breaks, tabs and `/* … */` comments from `pos`; returns the next offset.
#[inline]
pub fn skip_trivia(bytes: &[u8], pos: usize) -> Result<usize, ScanError> {
    // Most calls are at a token already: that is decided without a call or a loop.
    match bytes.get(pos) {
        Some(&b) if !b.is_ascii_whitespace() && b != b'/' => Ok(pos),
        _ => skip_some_trivia(bytes, pos),
    }
}

fn skip_some_trivia(bytes: &[u8], mut pos: usize) -> Result<usize, ScanError> {
    loop {
        while pos < bytes.len() && bytes[pos].is_ascii_whitespace() {
            pos += 1;
        }
        if bytes.get(pos) == Some(&b'/') && bytes.get(pos + 1) == Some(&b'*') {
            pos = comment_end(bytes, pos)?;
        } else {
            return Ok(pos);
        }
    }
}

/// `start` is at `/*`; returns the offset after the closing `*/`.
pub fn comment_end(bytes: &[u8], start: usize) -> Result<usize, ScanError> {
    memchr::memmem::find(&bytes[start + 2..], b"*/")
        .map(|i| start + 2 + i + 2)
        .ok_or(ScanError {
            offset: start,
            kind: ScanErrorKind::UnterminatedComment,
        })
}

/// `start` is at the opening `'`; returns the offset after the closing one. `''` inside a
/// string is an escaped quote, not its end.
pub fn string_end(bytes: &[u8], start: usize) -> Result<usize, ScanError> {
    let mut pos = start + 1;
    loop {
        match find_any(bytes, pos, [b'\'']) {
            Some(at) if bytes.get(at + 1) == Some(&b'\'') => pos = at + 2,
            Some(at) => return Ok(at + 1),
            None => {
                return Err(ScanError {
                    offset: start,
                    kind: ScanErrorKind::UnterminatedString,
                })
            }
        }
    }
}

/// `start` is at the opening `"`; returns the offset after the closing one.
pub fn binary_end(bytes: &[u8], start: usize) -> Result<usize, ScanError> {
    memchr::memchr(b'"', &bytes[start + 1..])
        .map(|i| start + 1 + i + 1)
        .ok_or(ScanError {
            offset: start,
            kind: ScanErrorKind::UnterminatedBinary,
        })
}

/// The offset of the `;` that ends the instance whose parameters start at `pos`: the first
/// one outside strings, binaries and comments (only these can hide a `;`).
pub fn instance_end(bytes: &[u8], entity_start: usize, mut pos: usize) -> Result<usize, ScanError> {
    // A binary `"…"` cannot contain `;`, `'` or `/` (it is hexadecimal): no case.
    while let Some(at) = find_any(bytes, pos, [b';', b'\'', b'/']) {
        pos = at;
        match bytes[pos] {
            b';' => return Ok(pos),
            b'\'' => pos = string_end(bytes, pos)?,
            _ if bytes.get(pos + 1) == Some(&b'*') => pos = comment_end(bytes, pos)?,
            _ => pos += 1,
        }
    }
    Err(ScanError {
        offset: entity_start,
        kind: ScanErrorKind::UnterminatedEntity,
    })
}

/// The first offset from `pos` that holds one of `targets`. Eight bytes at a time (SWAR): the
/// delimiters are close together in IFC text (strings are everywhere), where a vectorised
/// search pays its set-up cost every few bytes. In `x = word ^ target·0x01…01` a matching byte
/// is zero, and `(x − 0x01…01) & !x` sets the high bit of every zero byte: the lowest set bit
/// is always a true match (a borrow can only mark bytes above one).
pub fn find_any<const N: usize>(bytes: &[u8], mut pos: usize, targets: [u8; N]) -> Option<usize> {
    const ONES: u64 = 0x0101_0101_0101_0101;
    const HIGHS: u64 = 0x8080_8080_8080_8080;
    let zero_bytes = |x: u64| x.wrapping_sub(ONES) & !x & HIGHS;
    let spread = targets.map(|t| ONES * u64::from(t));
    while let Some(chunk) = bytes.get(pos..pos + 8) {
        let word = u64::from_le_bytes(chunk.try_into().expect("8 bytes"));
        let found = spread.iter().fold(0, |found, t| found | zero_bytes(word ^ t));
        if found != 0 {
            return Some(pos + found.trailing_zeros() as usize / 8);
        }
        pos += 8;
    }
    let rest = bytes.get(pos..)?;
    rest.iter().position(|b| targets.contains(b)).map(|i| pos + i)
}

/// Characters of a STEP keyword (entity or type name): letters, digits, `_`, and the `!` of
/// user-defined keywords.
pub fn is_keyword_byte(b: u8) -> bool {
    KEYWORD_BYTES[usize::from(b)]
}

/// [`is_keyword_byte`] by table: names are most of the bytes the index looks at one by one.
static KEYWORD_BYTES: [bool; 256] = {
    let mut table = [false; 256];
    let mut b = 0;
    while b < 256 {
        let c = b as u8;
        table[b] = c.is_ascii_alphanumeric() || c == b'_' || c == b'!';
        b += 1;
    }
    table
};

/// The end of the keyword starting at `pos`.
pub fn keyword_end(bytes: &[u8], mut pos: usize) -> usize {
    while pos < bytes.len() && is_keyword_byte(bytes[pos]) {
        pos += 1;
    }
    pos
}

/// Does `bytes[pos..]` start with `word` (case-insensitively) not followed by a keyword byte?
pub fn at_keyword(bytes: &[u8], pos: usize, word: &[u8]) -> bool {
    bytes.len() >= pos + word.len()
        && bytes[pos..pos + word.len()].eq_ignore_ascii_case(word)
        && !bytes.get(pos + word.len()).is_some_and(|&b| is_keyword_byte(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trivia_skips_comments_and_whitespace() {
        let text = b"  /* a ; ' */\n /**/x";
        assert_eq!(skip_trivia(text, 0), Ok(text.len() - 1));
    }

    #[test]
    fn strings_keep_doubled_quotes() {
        let text = b"'it''s';";
        assert_eq!(string_end(text, 0), Ok(7));
    }

    #[test]
    fn instance_end_ignores_semicolons_in_strings_and_comments() {
        let text = b"#1=A('a;b',/* ; */ 1.);";
        assert_eq!(instance_end(text, 0, 4), Ok(text.len() - 1));
    }

    proptest::proptest! {
        /// Whatever the bytes around them and wherever the 8-byte words fall, the first
        /// delimiter is found (bytes one below or above a delimiter, and 0x80, catch a wrong
        /// borrow or sign in the word trick).
        #[test]
        fn find_any_finds_the_first_delimiter(
            bytes in proptest::collection::vec(
                proptest::sample::select(vec![b'a', b';', b':', b'<', b'\'', b'&', b'(', b'/', b'0', 0x80, 0xFF, 0]),
                0..40,
            ),
            from in 0usize..40,
        ) {
            let targets = [b';', b'\'', b'/'];
            let expected = bytes.iter().enumerate().skip(from).find(|(_, b)| targets.contains(b)).map(|(i, _)| i);
            proptest::prop_assert_eq!(find_any(&bytes, from, targets), expected);
        }
    }

    #[test]
    fn unterminated_things_are_errors_at_their_start() {
        assert_eq!(
            instance_end(b"#1=A('abc", 0, 4).unwrap_err().kind,
            ScanErrorKind::UnterminatedString
        );
        assert_eq!(
            skip_trivia(b"  /* never", 0).unwrap_err(),
            ScanError {
                offset: 2,
                kind: ScanErrorKind::UnterminatedComment
            }
        );
        assert_eq!(
            instance_end(b"#1=A(1,2", 0, 4).unwrap_err().kind,
            ScanErrorKind::UnterminatedEntity
        );
    }
}
