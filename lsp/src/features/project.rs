//! `textDocument/completion` in the project file `asmrep.toml`: its keys where a key is
//! typed, by the table around the cursor (the top, `[[walls]]`, `match = { … }`,
//! `[preview]`), leaving out the keys that table already has. Its diagnostics are the
//! document's (see [`crate::documents::Kind`]).

use crate::documents::Document;
use crate::features::completion::item;
use asmrep::project::{KeySpec, MATCH_KEYS, PREVIEW_KEYS, TOP_KEYS, WALL_KEYS};
use tower_lsp_server::ls_types::{CompletionItem, CompletionItemKind};

pub fn completion(document: &Document, offset: usize) -> Vec<CompletionItem> {
    let text = document.text();
    let offset = offset.min(text.len());
    if !text.is_char_boundary(offset) {
        return Vec::new();
    }
    let Some(table) = table_at(&text[..offset]) else {
        return Vec::new();
    };
    let (keys, place) = match table.kind {
        Table::Top => (TOP_KEYS, "asmrep.toml"),
        Table::Walls => (WALL_KEYS, "[[walls]]"),
        Table::Match => (MATCH_KEYS, "match"),
        Table::Preview => (PREVIEW_KEYS, "[preview]"),
        Table::PreviewFile => (&PREVIEW_KEYS[..2], "[preview.files]"),
    };
    keys.iter()
        .filter(|k| !table.written.iter().any(|w| w == k.name))
        .map(|k| key_item(k, place, table.kind))
        .collect()
}

fn key_item(key: &KeySpec, place: &str, table: Table) -> CompletionItem {
    let mut item = item(
        key.name,
        CompletionItemKind::FIELD,
        place,
        format!("{}\n\nvalue: {}", key.meaning, key.value),
    );
    item.insert_text = Some(match (table, key.name) {
        (Table::Top, "walls") => "[[walls]]".to_string(),
        (Table::Top, "preview") => "[preview]".to_string(),
        (Table::Walls, "match") => "match = { ".to_string(),
        _ => format!("{} = ", key.name),
    });
    item
}

/// The kinds of table keys are completed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Table {
    Top,
    Walls,
    Match,
    Preview,
    PreviewFile,
}

/// The table a key typed at the end of `before` goes in, and the keys it has before it;
/// `None` where no key is typed (in a value, a string, a comment or a header).
#[derive(Debug, PartialEq)]
struct At {
    kind: Table,
    written: Vec<String>,
}

/// An open `{` or `[` of a value: the key it is the value of, and the keys written in it.
struct Open {
    key: String,
    brace: bool,
    written: Vec<String>,
}

fn table_at(before: &str) -> Option<At> {
    // Headers are read from the last one on: what is above belongs to other tables.
    let header_at = header_start(before);
    let kind = match header_at {
        Some(at) => header_kind(&before[at..]),
        None => Some(Table::Top),
    };
    let body = match header_at {
        Some(at) => {
            let line_end = before[at..].find('\n').map(|i| at + i + 1)?;
            &before[line_end..]
        }
        None => before,
    };
    let mut root: Vec<String> = Vec::new();
    let mut open: Vec<Open> = Vec::new();
    let mut word = String::new();
    let mut key = String::new();
    // Whether the cursor's place takes a key: after a line start, `{` or `,` in a table.
    let mut at_key = true;
    let mut chars = body.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' | '\'' => {
                skip_string(&mut chars, c)?;
                at_key = false;
            }
            '#' => {
                // To the line's end; a comment the cursor is in takes no key.
                chars.by_ref().find(|&c| c == '\n')?;
                at_key = open.last().is_none_or(|o| o.brace);
                word.clear();
            }
            '=' => {
                let written = std::mem::take(&mut word);
                match open.last_mut() {
                    Some(o) => o.written.push(written.clone()),
                    None => root.push(written.clone()),
                }
                key = written;
                at_key = false;
            }
            '{' | '[' => {
                open.push(Open {
                    key: std::mem::take(&mut key),
                    brace: c == '{',
                    written: Vec::new(),
                });
                at_key = c == '{';
                word.clear();
            }
            '}' | ']' => {
                open.pop();
                at_key = false;
            }
            ',' => at_key = open.last().is_some_and(|o| o.brace),
            '\n' => {
                // A new line of a table, or of a multi-line inline table or array.
                at_key = open.last().is_none_or(|o| o.brace);
                word.clear();
            }
            c if c.is_ascii_alphanumeric() || c == '_' || c == '-' => word.push(c),
            c if c.is_whitespace() => {
                if !word.is_empty() {
                    // A key is one word: what follows it is `=`, not another key.
                    at_key = false;
                }
            }
            _ => at_key = false,
        }
    }
    if !at_key {
        return None;
    }
    let kind = kind?;
    match open.as_slice() {
        [] => Some(At { kind, written: root }),
        // `walls = [{ … }, …]`: a wall rule as an inline table.
        [.., parent, inner] if inner.brace && parent.key == "walls" && !parent.brace => Some(At {
            kind: Table::Walls,
            written: inner.written.clone(),
        }),
        [.., inner] if inner.brace && inner.key == "match" => Some(At {
            kind: Table::Match,
            written: inner.written.clone(),
        }),
        _ => None,
    }
}

/// Where the last table header (`[table]` or `[[table]]` at a line's start) begins.
fn header_start(before: &str) -> Option<usize> {
    let mut at = None;
    let mut start = 0;
    for line in before.split_inclusive('\n') {
        if line.trim_start().starts_with('[') && line.ends_with('\n') {
            at = Some(start + (line.len() - line.trim_start().len()));
        }
        start += line.len();
    }
    at
}

/// The table a header opens (`None` for one whose keys are not the project file's).
fn header_kind(header: &str) -> Option<Table> {
    let name: String = header
        .trim_start_matches('[')
        .split(']')
        .next()?
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect();
    let array = header.starts_with("[[");
    match (array, name.as_str()) {
        (true, "walls") => Some(Table::Walls),
        (false, "walls.match") => Some(Table::Match),
        (false, "preview") => Some(Table::Preview),
        (false, n) if n.starts_with("preview.files.") => Some(Table::PreviewFile),
        _ => None,
    }
}

/// Skips a string's rest (escapes in `"…"`); `None` when it runs to the cursor (inside it).
fn skip_string(chars: &mut std::iter::Peekable<std::str::Chars<'_>>, quote: char) -> Option<()> {
    while let Some(c) = chars.next() {
        match c {
            '\\' if quote == '"' => {
                chars.next();
            }
            c if c == quote => return Some(()),
            '\n' => return Some(()),
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::tests::doc_at;

    /// The labels offered where `|` is, in an `asmrep.toml`.
    fn labels(marked: &str) -> Vec<String> {
        let offset = marked.find('|').expect("a cursor");
        let text = marked.replace('|', "");
        let document = doc_at(std::path::Path::new("/project/asmrep.toml"), &text);
        completion(&document, offset)
            .into_iter()
            .map(|i| i.label)
            .collect()
    }

    #[test]
    fn keys_by_the_table_around_the_cursor() {
        assert_eq!(labels("|"), ["model", "walls", "preview"]);
        assert_eq!(labels("model = \"m.ifc\"\n|"), ["walls", "preview"]);
        assert_eq!(labels("[[walls]]\n|"), ["match", "rules"]);
        assert_eq!(labels("[[walls]]\nrules = \"a.asm\"\nma|"), ["match"]);
        assert_eq!(
            labels("[[walls]]\nmatch = { |"),
            ["thickness", "name", "storey", "class", "id"]
        );
        assert_eq!(
            labels("[[walls]]\nmatch = { thickness = \"300 mm\", st|"),
            ["name", "storey", "class", "id"]
        );
        assert_eq!(
            labels("[walls.match]\nid = \"x\"\n|"),
            ["thickness", "name", "storey", "class"]
        );
        assert_eq!(labels("walls = [\n  { |"), ["match", "rules"]);
        assert_eq!(
            labels("walls = [\n  { match = { na|"),
            ["thickness", "name", "storey", "class", "id"]
        );
        assert_eq!(labels("[preview]\n|"), ["model", "wall", "files"]);
        assert_eq!(labels("[preview.files.\"a.asm\"]\n|"), ["model", "wall"]);
    }

    #[test]
    fn nothing_where_no_key_is_typed() {
        for marked in [
            "model = |",
            "model = \"ho|",
            "[[walls]]\nmatch = { thickness = |",
            "[[walls]]\nmatch = { thickness = \"3|",
            "# a comm|",
            "[[wal|",
            "[other]\n|",
            "walls = [|",
            "model |",
        ] {
            assert_eq!(labels(marked), Vec::<String>::new(), "{marked:?}");
        }
        assert_eq!(labels("# a comment\n|"), ["model", "walls", "preview"]);
    }
}
