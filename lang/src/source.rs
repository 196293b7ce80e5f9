//! Source texts and the byte-offset ↔ line/column mapping used by every textual report.

use crate::diagnostic::Span;

/// One text with the name it is reported under (a path, `<stdin>` or `std::formats`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SourceFile {
    pub name: String,
    pub text: String,
}

impl SourceFile {
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Self {
        SourceFile {
            name: name.into(),
            text: text.into(),
        }
    }
}

/// Whether a line ends at byte `i`: a `\n`, or a `\r` not followed by `\n` (a file from an old
/// Mac). The `\r` of `\r\n` belongs to the line it ends. Every part of asmrep counts lines
/// this way (the lexer, line numbers, the formatter, the server), as the renderer does.
pub fn is_line_end(bytes: &[u8], i: usize) -> bool {
    match bytes.get(i) {
        Some(b'\n') => true,
        Some(b'\r') => bytes.get(i + 1) != Some(&b'\n'),
        _ => false,
    }
}

/// The offset of the first line end in `text` (see [`is_line_end`]), at its `\r` for `\r\n`.
pub fn find_line_break(text: &str) -> Option<usize> {
    text.bytes().position(|b| b == b'\n' || b == b'\r')
}

/// The offset just after the last line break in `text`, or 0: where the line of `text`'s end
/// starts.
pub fn last_line_start(text: &str) -> usize {
    text.bytes()
        .rposition(|b| b == b'\n' || b == b'\r')
        .map_or(0, |i| i + 1)
}

/// How many lines end in `text`.
pub fn line_break_count(text: &str) -> usize {
    let bytes = text.as_bytes();
    (0..bytes.len()).filter(|&i| is_line_end(bytes, i)).count()
}

/// The lines of `text`, without their ends (`\n`, `\r\n` or `\r`); like [`str::split`] on `\n`
/// (a text ending in a line break has an empty last line).
pub fn split_lines(text: &str) -> impl Iterator<Item = &str> {
    let bytes = text.as_bytes();
    let mut start = 0;
    let mut done = false;
    std::iter::from_fn(move || {
        if done {
            return None;
        }
        let mut i = start;
        while i < bytes.len() && !is_line_end(bytes, i) {
            i += 1;
        }
        let line = text[start..i].strip_suffix('\r').unwrap_or(&text[start..i]);
        if i < bytes.len() {
            start = i + 1;
        } else {
            done = true;
        }
        Some(line)
    })
}

/// Line starts of a text, for turning byte offsets into 1-based lines and columns.
/// Columns count Unicode scalar values (characters), as the CLI's JSON output promises.
#[derive(Debug, Clone)]
pub struct LineIndex {
    line_starts: Vec<usize>,
}

/// A 1-based line and column (columns in characters).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
pub struct LineCol {
    pub line: usize,
    pub column: usize,
}

impl LineIndex {
    pub fn new(text: &str) -> Self {
        let bytes = text.as_bytes();
        let mut line_starts = vec![0];
        line_starts.extend(
            memchr::memchr2_iter(b'\n', b'\r', bytes)
                .filter(|&i| is_line_end(bytes, i))
                .map(|i| i + 1),
        );
        LineIndex { line_starts }
    }

    /// The 0-based line containing `offset` and that line's starting byte.
    pub fn line_of(&self, offset: usize) -> (usize, usize) {
        let line = self.line_starts.partition_point(|&s| s <= offset) - 1;
        (line, self.line_starts[line])
    }

    /// 1-based line and character column of a byte offset; offsets past the end or inside a
    /// multi-byte character are clamped to the nearest character boundary before it.
    pub fn line_col(&self, text: &str, offset: usize) -> LineCol {
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let (line, start) = self.line_of(offset);
        LineCol {
            line: line + 1,
            column: text[start..offset].chars().count() + 1,
        }
    }

    /// Byte offset of a 1-based line and character column (clamped to the line's end).
    pub fn offset(&self, text: &str, pos: LineCol) -> usize {
        let Some(&start) = self.line_starts.get(pos.line.saturating_sub(1)) else {
            return text.len();
        };
        let end = self.line_starts.get(pos.line).map_or(text.len(), |&s| s - 1);
        text[start..end]
            .char_indices()
            .nth(pos.column.saturating_sub(1))
            .map_or(end, |(i, _)| start + i)
    }

    pub fn span_start_end(&self, text: &str, span: Span) -> (LineCol, LineCol) {
        (self.line_col(text, span.start), self.line_col(text, span.end))
    }

    /// The byte offset where 0-based `line` starts, if the text has that line.
    pub fn line_start(&self, line: usize) -> Option<usize> {
        self.line_starts.get(line).copied()
    }

    pub fn line_count(&self) -> usize {
        self.line_starts.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_count_characters_not_bytes() {
        let text = "a\nß = 1\n";
        let index = LineIndex::new(text);
        let eq = text.find('=').unwrap();
        assert_eq!(index.line_col(text, eq), LineCol { line: 2, column: 3 });
        assert_eq!(index.offset(text, LineCol { line: 2, column: 3 }), eq);
    }

    #[test]
    fn lines_end_at_lf_crlf_and_a_lone_cr() {
        let text = "a\nb\r\nc\rd\r";
        assert_eq!(split_lines(text).collect::<Vec<_>>(), ["a", "b", "c", "d", ""]);
        assert_eq!(line_break_count(text), 4);
        assert_eq!(split_lines("").collect::<Vec<_>>(), [""]);
        let index = LineIndex::new(text);
        assert_eq!(index.line_count(), 5);
        assert_eq!(
            index.line_col(text, text.find('d').unwrap()),
            LineCol { line: 4, column: 1 }
        );
        assert_eq!(last_line_start("x\r\ny"), 3);
        assert_eq!(find_line_break("xy\r\n"), Some(2));
    }
}
