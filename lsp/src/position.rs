//! The one place where byte offsets of `lang` meet LSP positions.
//!
//! `lang` speaks byte spans; the protocol speaks 0-based lines and a character offset whose
//! unit is negotiated at `initialize` (UTF-16 unless client and server agree on another).
//! Every feature converts through [`PositionMap`], never by hand.

use asmrep::{LineIndex, Span};
use tower_lsp_server::ls_types::{Position, PositionEncodingKind, Range};

/// The unit of `Position::character`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Encoding {
    Utf8,
    #[default]
    Utf16,
    Utf32,
}

impl Encoding {
    /// The server's choice from the client's offer: UTF-8 when offered (no conversion), else
    /// UTF-16, which every client must support.
    pub fn negotiate(offered: Option<&[PositionEncodingKind]>) -> Encoding {
        match offered {
            Some(kinds) if kinds.contains(&PositionEncodingKind::UTF8) => Encoding::Utf8,
            _ => Encoding::Utf16,
        }
    }

    pub fn kind(self) -> PositionEncodingKind {
        match self {
            Encoding::Utf8 => PositionEncodingKind::UTF8,
            Encoding::Utf16 => PositionEncodingKind::UTF16,
            Encoding::Utf32 => PositionEncodingKind::UTF32,
        }
    }

    fn width(self, c: char) -> usize {
        match self {
            Encoding::Utf8 => c.len_utf8(),
            Encoding::Utf16 => c.len_utf16(),
            Encoding::Utf32 => 1,
        }
    }
}

/// A text with its line index, converting in both directions.
pub struct PositionMap<'a> {
    text: &'a str,
    index: &'a LineIndex,
    encoding: Encoding,
}

impl<'a> PositionMap<'a> {
    pub fn new(text: &'a str, index: &'a LineIndex, encoding: Encoding) -> Self {
        PositionMap {
            text,
            index,
            encoding,
        }
    }

    pub fn position(&self, offset: usize) -> Position {
        self.forward().position(offset)
    }

    /// For offsets taken in increasing order: each is counted on from the last, so a long
    /// line's every token costs the line once, not once a token.
    pub fn forward(&self) -> Forward<'_, 'a> {
        Forward {
            map: self,
            line: usize::MAX,
            at: 0,
            character: 0,
        }
    }

    pub fn range(&self, span: Span) -> Range {
        Range {
            start: self.position(span.start),
            end: self.position(span.end),
        }
    }

    /// The byte offset of a position. Past the end of its line it means the line's end (as the
    /// protocol says); past the last line, the end of the text; inside a UTF-16 surrogate pair,
    /// the character's start.
    pub fn offset(&self, position: Position) -> usize {
        let Some(start) = self.index.line_start(position.line as usize) else {
            return self.text.len();
        };
        let line_end =
            asmrep::source::find_line_break(&self.text[start..]).map_or(self.text.len(), |i| start + i);
        let mut units = 0usize;
        for (i, c) in self.text[start..line_end].char_indices() {
            let width = self.encoding.width(c);
            if units + width > position.character as usize {
                return start + i;
            }
            units += width;
        }
        line_end
    }

    pub fn span(&self, range: Range) -> Span {
        let start = self.offset(range.start);
        Span::new(start, self.offset(range.end).max(start))
    }
}

/// Positions of a [`PositionMap`], remembering the last one (see [`PositionMap::forward`]).
pub struct Forward<'m, 'a> {
    map: &'m PositionMap<'a>,
    line: usize,
    /// The last offset, and its character in the line.
    at: usize,
    character: usize,
}

impl Forward<'_, '_> {
    pub fn position(&mut self, offset: usize) -> Position {
        let text = self.map.text;
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let (line, start) = self.map.index.line_of(offset);
        if line != self.line || offset < self.at {
            (self.line, self.at, self.character) = (line, start, 0);
        }
        let encoding = self.map.encoding;
        self.character += text[self.at..offset]
            .chars()
            .map(|c| encoding.width(c))
            .sum::<usize>();
        self.at = offset;
        Position {
            line: line as u32,
            character: self.character as u32,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn pos(line: u32, character: u32) -> Position {
        Position { line, character }
    }

    #[test]
    fn utf16_counts_surrogate_pairs_as_two() {
        let text = "a = \"🧱\" x\nb";
        let index = LineIndex::new(text);
        let map = PositionMap::new(text, &index, Encoding::Utf16);
        let x = text.find(" x").unwrap() + 1;
        assert_eq!(map.position(x), pos(0, 9));
        assert_eq!(map.offset(pos(0, 9)), x);
        // The second half of the surrogate pair means the emoji itself.
        assert_eq!(map.offset(pos(0, 6)), text.find('🧱').unwrap());
        assert_eq!(map.position(text.len()), pos(1, 1));
    }

    proptest! {
        #[test]
        fn forward_positions_are_the_positions(text in "[a-z🧱é\n\r ]{0,60}", mut offsets in proptest::collection::vec(0usize..70, 0..20)) {
            offsets.sort_unstable();
            let index = LineIndex::new(&text);
            let map = PositionMap::new(&text, &index, Encoding::Utf16);
            let mut forward = map.forward();
            for offset in offsets {
                let expected = {
                    let mut o = offset.min(text.len());
                    while !text.is_char_boundary(o) {
                        o -= 1;
                    }
                    let (line, start) = index.line_of(o);
                    pos(line as u32, text[start..o].chars().map(char::len_utf16).sum::<usize>() as u32)
                };
                prop_assert_eq!(forward.position(offset), expected);
            }
        }
    }

    #[test]
    fn positions_past_the_line_clamp_to_its_end() {
        let text = "ab\ncd\n";
        let index = LineIndex::new(text);
        let map = PositionMap::new(text, &index, Encoding::Utf16);
        assert_eq!(map.offset(pos(0, 99)), 2);
        assert_eq!(map.offset(pos(7, 0)), text.len());
    }

    /// The protocol's line ends are `\n`, `\r\n` and a lone `\r`.
    #[test]
    fn every_line_end_the_protocol_names_ends_a_line() {
        for text in ["ab\ncd", "ab\r\ncd", "ab\rcd"] {
            let index = LineIndex::new(text);
            let map = PositionMap::new(text, &index, Encoding::Utf16);
            let c = text.find('c').unwrap();
            assert_eq!(map.position(c), pos(1, 0), "{text:?}");
            assert_eq!(map.offset(pos(1, 1)), c + 1, "{text:?}");
            assert_eq!(
                map.offset(pos(0, 99)),
                2,
                "{text:?}: the first line ends before its line end"
            );
        }
    }

    #[test]
    fn utf8_and_utf32_units() {
        let text = "ßé = 1";
        let index = LineIndex::new(text);
        let eq = text.find('=').unwrap();
        assert_eq!(
            PositionMap::new(text, &index, Encoding::Utf8).position(eq),
            pos(0, 5)
        );
        assert_eq!(
            PositionMap::new(text, &index, Encoding::Utf32).position(eq),
            pos(0, 3)
        );
    }

    proptest! {
        #[test]
        fn offset_of_position_round_trips_on_char_boundaries(text in "\\PC{0,40}(\n\\PC{0,20}){0,3}", pick in 0usize..200) {
            let index = LineIndex::new(&text);
            for encoding in [Encoding::Utf8, Encoding::Utf16, Encoding::Utf32] {
                let map = PositionMap::new(&text, &index, encoding);
                let boundaries: Vec<usize> = text.char_indices().map(|(i, _)| i).chain([text.len()]).collect();
                let offset = boundaries[pick % boundaries.len()];
                prop_assert_eq!(map.offset(map.position(offset)), offset);
            }
        }
    }
}
