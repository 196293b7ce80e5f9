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
        let mut line_starts = vec![0];
        line_starts.extend(
            text.bytes()
                .enumerate()
                .filter(|(_, b)| *b == b'\n')
                .map(|(i, _)| i + 1),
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
}
