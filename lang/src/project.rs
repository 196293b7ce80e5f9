//! The project file `asmrep.toml`: the model, and which rules apply to which walls.
//!
//! ```toml
//! model = "house.ifc"                     # relative to the project file
//!
//! [[walls]]                               # first match wins
//! match = { thickness = "300 mm" }        # and/or name, storey, class, id
//! rules = "exterior.asm"                  # relative to the project file
//!
//! [[walls]]
//! match = { thickness = "240 mm", storey = "Level *" }
//! rules = "interior.asm"
//!
//! [preview]                               # the language server's (see `lsp/src/config.rs`)
//! model = "house.ifc"
//! ```
//!
//! A `match` with several keys needs all of them: `thickness` is a length as the rule
//! language writes it (`"300 mm"`, `"0.3 m"`, `"11-5/8 in"`), equal within
//! [`THICKNESS_TOLERANCE_MM`] (a model in metres gives 300.00000000000006 mm); `name` and
//! `storey` are globs (`*` any run of characters, `?` one; case matters); `class` is an IFC wall
//! class in any case, `IfcWall` taking its standard and elemented cases too; `id` is the
//! GlobalId. [`parse`] reads the text into a [`Project`] with the diagnostics (`E11xx`,
//! `W11xx`); [`Project::assign`] gives each wall its rule, [`Project::unmatched`] the walls
//! none gives one. Paths stay as written: resolving them against the project file's folder
//! is the caller's, as is reading them.

use crate::check::{nearest, replacement, unit_mm, UNITS};
use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Edit, Span};
use crate::elem::ifc::WALL_CLASSES;
use crate::elem::ElemRep;
use crate::source::SourceFile;
use crate::syntax::lexer::{lex, Token};
use crate::syntax::number::parse_number;
use crate::syntax::tree::Ident;
use toml_edit::{Item, TableLike};

/// The project file's name: the CLI's default, the language server's trigger.
pub const FILE_NAME: &str = "asmrep.toml";

/// How far (mm) a wall's thickness may be from a `match`'s and still match it: rounding in
/// the model, never a different wall type.
pub const THICKNESS_TOLERANCE_MM: f64 = 0.5;

/// A value and where it is written.
#[derive(Debug, Clone, PartialEq)]
pub struct Spanned<T> {
    pub value: T,
    pub span: Span,
}

/// An `asmrep.toml` that reads without errors.
#[derive(Debug, Clone, PartialEq)]
pub struct Project {
    /// `model = "…"`, as written.
    pub model: Option<Spanned<String>>,
    /// The `[[walls]]` tables, in order: the first that matches a wall gives its rules.
    pub walls: Vec<WallRule>,
}

/// One `[[walls]]` table.
#[derive(Debug, Clone, PartialEq)]
pub struct WallRule {
    pub matcher: WallMatch,
    /// The rule file, as written.
    pub rules: Spanned<String>,
    /// The table's header (`[[walls]]`), or the inline table.
    pub span: Span,
}

/// What a wall must be for a rule to apply: every key given (none: every wall).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WallMatch {
    /// In millimetres.
    pub thickness: Option<f64>,
    pub name: Option<Glob>,
    pub storey: Option<Glob>,
    /// As written (any case).
    pub class: Option<String>,
    pub id: Option<String>,
}

/// A name pattern: `*` any run of characters, `?` any one, anything else itself.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Glob(pub String);

/// A key of the project file: its name, the value it takes and what it means (for messages
/// and completion).
#[derive(Debug)]
pub struct KeySpec {
    pub name: &'static str,
    pub value: &'static str,
    pub meaning: &'static str,
}

const fn key(name: &'static str, value: &'static str, meaning: &'static str) -> KeySpec {
    KeySpec { name, value, meaning }
}

/// The keys at the top of the file.
pub const TOP_KEYS: &[KeySpec] = &[
    key(
        "model",
        "a path",
        "the building model: an IFC file, or ElemRep / ElemFile JSON, relative to this file",
    ),
    key(
        "walls",
        "`[[walls]]` tables",
        "which rules apply to which walls: one `[[walls]]` table per rule file, the first match wins",
    ),
    key(
        "preview",
        "a table",
        "the language server's preview: `model`, `wall`, and `[preview.files.\"rules.asm\"]` per rule file",
    ),
];

/// The keys of a `[[walls]]` table.
pub const WALL_KEYS: &[KeySpec] = &[
    key(
        "match",
        "a table",
        "the walls this rule file applies to: `{ thickness = \"300 mm\" }`; several keys must all hold",
    ),
    key(
        "rules",
        "a path",
        "the rule file (`.asm`) for the walls matched, relative to this file",
    ),
];

/// The keys of a `match`.
pub const MATCH_KEYS: &[KeySpec] = &[
    key("thickness", "a length", "the wall's thickness, written as in the rules (`\"300 mm\"`, `\"11-5/8 in\"`), within 0.5 mm"),
    key("name", "a glob", "the wall's name: `*` any run of characters, `?` any one (`\"Wand-Ext-*\"`)"),
    key("storey", "a glob", "the name of the building storey holding the wall (its GlobalId if it has no name), as a glob"),
    key("class", "an IFC wall class", "`IfcWall` (with its standard and elemented cases), `IfcWallStandardCase` or `IfcWallElementedCase`, in any case"),
    key("id", "a GlobalId", "one wall, by its IFC GlobalId"),
];

/// The keys of `[preview]` (`files` holds per-file tables of `model` and `wall`).
pub const PREVIEW_KEYS: &[KeySpec] = &[
    key(
        "model",
        "a path",
        "the model the preview compiles against, relative to this file",
    ),
    key(
        "wall",
        "a wall",
        "the wall of that model: GlobalId, name or STEP id (`#44`); else the first wall",
    ),
    key(
        "files",
        "a table",
        "per rule file: `[preview.files.\"rules.asm\"]` with its own `model` and `wall`",
    ),
];

fn names(keys: &'static [KeySpec]) -> impl Iterator<Item = &'static str> + Clone {
    keys.iter().map(|k| k.name)
}

/// Reads a project file. The project is `None` when the file has errors; the diagnostics
/// have byte spans into `file.text`.
pub fn parse(file: &SourceFile) -> (Option<Project>, Vec<Diagnostic>) {
    let text = file.text.as_str();
    let document = match toml_edit::Document::parse(text) {
        Ok(document) => document,
        Err(e) => {
            let span = e.span().map_or(Span::at(0), Span::from);
            let d = Diagnostic::error(Code::E1101, span, format!("not TOML: {}", e.message()))
                .with_hint("a project file is TOML: `model = \"house.ifc\"`, then `[[walls]]` tables of `match` and `rules`");
            return (None, vec![d]);
        }
    };
    let mut reader = Reader {
        text,
        diagnostics: Vec::new(),
    };
    let project = reader.project(document.as_table());
    let Reader { mut diagnostics, .. } = reader;
    diagnostics.sort_by_key(|d| d.span.map(|s| s.start));
    let project = (!diagnostics.iter().any(Diagnostic::is_error)).then_some(project);
    (project, diagnostics)
}

struct Reader<'t> {
    text: &'t str,
    diagnostics: Vec<Diagnostic>,
}

fn span_of(item: &Item) -> Span {
    item.span().map_or(Span::at(0), Span::from)
}

/// The keys of `table` with the span of each key and its item.
fn entries(table: &dyn TableLike) -> Vec<(&str, Span, &Item)> {
    table
        .iter()
        .filter_map(|(name, item)| {
            let (key, _) = table.get_key_value(name)?;
            Some((name, key.span().map_or(Span::at(0), Span::from), item))
        })
        .collect()
}

impl Reader<'_> {
    fn project(&mut self, top: &toml_edit::Table) -> Project {
        let mut project = Project {
            model: None,
            walls: Vec::new(),
        };
        for (name, key, item) in entries(top) {
            match name {
                "model" => project.model = self.string(item, "`model`", "a path"),
                "walls" => project.walls = self.walls(item, key),
                "preview" => self.preview(item),
                _ => self.unknown_key(name, key, TOP_KEYS, "at the top of a project file"),
            }
        }
        self.unreachable_rules(&project.walls);
        project
    }

    /// `[[walls]]` tables, or `walls = [{ … }, …]`.
    fn walls(&mut self, item: &Item, key: Span) -> Vec<WallRule> {
        let tables: Vec<(&dyn TableLike, Span)> = match item {
            Item::ArrayOfTables(tables) => tables
                .iter()
                .map(|t| (t as &dyn TableLike, t.span().map_or(key, Span::from)))
                .collect(),
            Item::Value(toml_edit::Value::Array(array)) => {
                let mut tables = Vec::new();
                for value in array.iter() {
                    match value.as_inline_table() {
                        Some(t) => tables.push((t as &dyn TableLike, value.span().map_or(key, Span::from))),
                        None => self.wrong_type(
                            value.span().map_or(key, Span::from),
                            "a wall rule",
                            "a table",
                            value.type_name(),
                        ),
                    }
                }
                tables
            }
            _ => {
                self.wrong_type(
                    span_of(item),
                    "`walls`",
                    "a list of `[[walls]]` tables",
                    item.type_name(),
                );
                return Vec::new();
            }
        };
        tables
            .into_iter()
            .filter_map(|(table, span)| self.wall_rule(table, span))
            .collect()
    }

    fn wall_rule(&mut self, table: &dyn TableLike, span: Span) -> Option<WallRule> {
        let mut matcher = None;
        let mut rules = None;
        // `rule = …` is reported as a slip for `rules`, not again as missing.
        let mut misspelt_rules = false;
        for (name, key, item) in entries(table) {
            match name {
                "match" => matcher = Some(self.matcher(item, key)),
                "rules" => rules = Some(self.string(item, "`rules`", "a path")),
                _ => {
                    misspelt_rules |= nearest(name, names(WALL_KEYS)) == Some("rules");
                    self.unknown_key(name, key, WALL_KEYS, "in `[[walls]]`");
                }
            }
        }
        if rules.is_none() && !misspelt_rules {
            self.diagnostics.push(
                Diagnostic::error(
                    Code::E1106,
                    span,
                    "this `[[walls]]` has no `rules`: which rule file lays its walls?",
                )
                .with_hint("add `rules = \"exterior.asm\"`, a rule file relative to this file"),
            );
        }
        let matcher = matcher.unwrap_or_else(|| {
            self.diagnostics.push(
                Diagnostic::warning(Code::W1101, span, "this `[[walls]]` has no `match`: it applies to every wall")
                    .with_hint("add `match = { thickness = \"300 mm\" }` (or name, storey, class, id); as a default for the walls left, put it last"),
            );
            Some(WallMatch::default())
        });
        Some(WallRule {
            matcher: matcher?,
            rules: rules??,
            span,
        })
    }

    /// A `match` table; `None` (reported) when it is not one or a key of it cannot be read.
    fn matcher(&mut self, item: &Item, key: Span) -> Option<WallMatch> {
        let Some(table) = item.as_table_like() else {
            self.wrong_type(
                span_of(item),
                "`match`",
                "a table like `{ thickness = \"300 mm\" }`",
                item.type_name(),
            );
            return None;
        };
        let mut matcher = WallMatch::default();
        let mut readable = true;
        for (name, key, value) in entries(table) {
            let read = match name {
                "thickness" => self.thickness(value).map(|t| matcher.thickness = Some(t)),
                "name" => self
                    .string(value, "`name`", "a glob")
                    .map(|s| matcher.name = Some(Glob(s.value))),
                "storey" => self
                    .string(value, "`storey`", "a glob")
                    .map(|s| matcher.storey = Some(Glob(s.value))),
                "class" => self.class(value).map(|c| matcher.class = Some(c)),
                "id" => self
                    .string(value, "`id`", "a GlobalId")
                    .map(|s| matcher.id = Some(s.value)),
                _ => {
                    self.unknown_key(name, key, MATCH_KEYS, "in `match`");
                    None
                }
            };
            readable &= read.is_some();
        }
        if readable && matcher == WallMatch::default() {
            self.diagnostics.push(
                Diagnostic::warning(Code::W1101, key, "this `match` is empty: it matches every wall")
                    .with_hint("give it a key (thickness, name, storey, class, id); as a default for the walls left, put it last"),
            );
        }
        readable.then_some(matcher)
    }

    /// `[preview]`: `model`, `wall`, and `files."rules.asm"` tables of `model` and `wall`.
    fn preview(&mut self, item: &Item) {
        let Some(table) = item.as_table_like() else {
            self.wrong_type(span_of(item), "`preview`", "a table", item.type_name());
            return;
        };
        for (name, key, item) in entries(table) {
            match name {
                "model" | "wall" => {
                    self.string(item, &format!("`{name}`"), "a text");
                }
                "files" => match item.as_table_like() {
                    Some(files) => {
                        for (_, _, file) in entries(files) {
                            self.preview_file(file);
                        }
                    }
                    None => self.wrong_type(
                        span_of(item),
                        "`files`",
                        "a table of rule files",
                        item.type_name(),
                    ),
                },
                _ => self.unknown_key(name, key, PREVIEW_KEYS, "in `[preview]`"),
            }
        }
    }

    fn preview_file(&mut self, item: &Item) {
        let Some(table) = item.as_table_like() else {
            self.wrong_type(
                span_of(item),
                "a rule file's preview",
                "a table of `model` and `wall`",
                item.type_name(),
            );
            return;
        };
        for (name, key, item) in entries(table) {
            match name {
                "model" | "wall" => {
                    self.string(item, &format!("`{name}`"), "a text");
                }
                _ => self.unknown_key(name, key, &PREVIEW_KEYS[..2], "in a rule file's preview"),
            }
        }
    }

    /// A non-empty string (reported when it is not one).
    fn string(&mut self, item: &Item, what: &str, expected: &str) -> Option<Spanned<String>> {
        let span = span_of(item);
        match item.as_str() {
            Some(s) if !s.is_empty() => Some(Spanned {
                value: s.to_string(),
                span,
            }),
            Some(_) => {
                self.wrong_type(span, what, expected, "empty");
                None
            }
            None => {
                self.wrong_type(span, what, &format!("{expected} in quotes"), item.type_name());
                None
            }
        }
    }

    /// `found`: a TOML type's name (`integer`, `array`), or `empty`.
    fn wrong_type(&mut self, span: Span, what: &str, expected: &str, found: &str) {
        let found = match found {
            "empty" => "an empty text".to_string(),
            "string" => "a text".to_string(),
            _ => format!("{} {found}", article(found)),
        };
        self.diagnostics.push(Diagnostic::error(
            Code::E1103,
            span,
            format!("{what} is {expected}, not {found}"),
        ));
    }

    fn unknown_key(&mut self, name: &str, key: Span, keys: &'static [KeySpec], place: &str) {
        let ident = Ident {
            span: key,
            text: name.to_string(),
        };
        let mut d =
            Diagnostic::error(Code::E1102, key, format!("unknown key `{name}` {place}")).with_hint(format!(
                "the keys here are {}",
                crate::check::schema::words(names(keys).map(|n| format!("`{n}`")), "and")
            ));
        if let Some(fix) = replacement(&ident, names(keys)) {
            d.fixes.push(fix);
        }
        self.diagnostics.push(d);
    }

    /// Where the text of a string value starts, if it is written as it reads (quoted, no
    /// escapes), so that a fix can edit inside it.
    fn inner_start(&self, span: Span, value: &str) -> Option<usize> {
        let raw = self.text.get(span.start..span.end)?;
        let inner = raw.get(1..raw.len().checked_sub(1)?)?;
        (inner == value).then_some(span.start + 1)
    }

    /// A thickness: a length as the rules write one, in a string.
    fn thickness(&mut self, item: &Item) -> Option<f64> {
        let span = span_of(item);
        let Some(text) = item.as_str() else {
            let written = self.text.get(span.start..span.end).unwrap_or("");
            let mut d = Diagnostic::error(
                Code::E1104,
                span,
                format!(
                    "`thickness` is a length with its unit in quotes, like `\"300 mm\"`, not {} {}",
                    article(item.type_name()),
                    item.type_name()
                ),
            );
            if item.as_integer().is_some() || item.as_float().is_some() {
                d = d.with_fix(
                    format!("write `\"{written} mm\"`"),
                    vec![Edit {
                        span,
                        text: format!("\"{written} mm\""),
                    }],
                );
            }
            self.diagnostics.push(d);
            return None;
        };
        let at = self.inner_start(span, text);
        match length_mm(text) {
            Ok(mm) if mm > 0.0 => Some(mm),
            Ok(_) => {
                self.bad_length(span, format!("a thickness is more than zero, not `{text}`"));
                None
            }
            Err(BadLength::NoUnit { end }) => {
                let mut d = Diagnostic::error(Code::E1104, span, format!("`{text}` needs a unit"))
                    .with_hint("every length says its unit: mm, cm, m, in or ft");
                if let Some(at) = at {
                    d = d.with_fix(
                        "add `mm`",
                        vec![Edit {
                            span: Span::at(at + end),
                            text: " mm".into(),
                        }],
                    );
                }
                self.diagnostics.push(d);
                None
            }
            Err(BadLength::Unit {
                unit,
                span: unit_span,
            }) => {
                let mut d = Diagnostic::error(Code::E1104, span, format!("`{unit}` is not a unit of length"))
                    .with_hint("the units are mm, cm, m, in and ft");
                if let Some(at) = at {
                    let ident = Ident {
                        span: Span::new(at + unit_span.start, at + unit_span.end),
                        text: unit,
                    };
                    d.fixes.extend(replacement(&ident, UNITS.iter().map(|u| u.0)));
                }
                self.diagnostics.push(d);
                None
            }
            Err(BadLength::NotALength) => {
                self.bad_length(
                    span,
                    format!("`{text}` is not a length like `300 mm`, `0.3 m` or `11-5/8 in`"),
                );
                None
            }
        }
    }

    fn bad_length(&mut self, span: Span, message: String) {
        self.diagnostics
            .push(Diagnostic::error(Code::E1104, span, message));
    }

    /// An IFC wall class, in any case.
    fn class(&mut self, item: &Item) -> Option<String> {
        let written = self.string(item, "`class`", "an IFC wall class")?;
        if WALL_CLASSES
            .iter()
            .any(|(_, c)| c.eq_ignore_ascii_case(&written.value))
        {
            return Some(written.value);
        }
        let mut d = Diagnostic::error(
            Code::E1105,
            written.span,
            format!("`{}` is not an IFC wall class", written.value),
        )
        .with_hint("the wall classes are IfcWall (with its standard and elemented cases), IfcWallStandardCase and IfcWallElementedCase");
        if let Some(at) = self.inner_start(written.span, &written.value) {
            let ident = Ident {
                span: Span::new(at, at + written.value.len()),
                text: written.value.clone(),
            };
            d.fixes
                .extend(replacement(&ident, WALL_CLASSES.iter().map(|c| c.1)));
        }
        self.diagnostics.push(d);
        None
    }

    /// A rule after one that matches every wall it would (the same match, or one with fewer
    /// keys that all agree) never applies.
    fn unreachable_rules(&mut self, rules: &[WallRule]) {
        for (i, rule) in rules.iter().enumerate() {
            if let Some(earlier) = rules[..i].iter().find(|e| e.matcher.covers(&rule.matcher)) {
                self.diagnostics.push(
                    Diagnostic::warning(
                        Code::W1102,
                        rule.span,
                        format!(
                            "this `[[walls]]` never applies (`{}`): an earlier one matches every wall it does",
                            rule.rules.value
                        ),
                    )
                    .with_label(earlier.span, "this one matches them first")
                    .with_hint("the first match wins: put the narrower match first, or remove this one"),
                );
            }
        }
    }
}

/// `a` or `an`, for a TOML type's name.
fn article(word: &str) -> &'static str {
    if word.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

/// Why a string is not a length.
enum BadLength {
    /// A number alone; `end` is where it ends.
    NoUnit {
        end: usize,
    },
    /// A number and a word that is no unit (`span` within the string).
    Unit {
        unit: String,
        span: Span,
    },
    NotALength,
}

/// A length written as the rule language writes one (`300 mm`, `7-5/8 in`, `10mm`), by its
/// lexer, number literals and units, in millimetres.
fn length_mm(text: &str) -> Result<f64, BadLength> {
    let lexed = lex(text);
    if !lexed.diagnostics.is_empty() {
        return Err(BadLength::NotALength);
    }
    let number = |n: &str| parse_number(n).ok_or(BadLength::NotALength);
    match lexed.tokens.as_slice() {
        [(Token::Number(n), span)] => {
            number(n)?;
            Err(BadLength::NoUnit { end: span.end })
        }
        [(Token::Number(n), _), (Token::Ident(unit), span)] => {
            let value = number(n)?;
            let per_unit = unit_mm(unit).ok_or_else(|| BadLength::Unit {
                unit: unit.to_string(),
                span: Span::new(span.start, span.end),
            })?;
            value
                .checked_mul(per_unit)
                .map(|mm| mm.to_f64())
                .ok_or(BadLength::NotALength)
        }
        _ => Err(BadLength::NotALength),
    }
}

impl Glob {
    /// Whether `text` is matched whole (iterative, with one backtrack point per `*`: linear
    /// for the patterns people write, never exponential).
    pub fn matches(&self, text: &str) -> bool {
        let pattern: Vec<char> = self.0.chars().collect();
        let text: Vec<char> = text.chars().collect();
        let (mut p, mut t) = (0, 0);
        // The last `*` seen and the text position it was tried at.
        let mut star: Option<(usize, usize)> = None;
        while t < text.len() {
            match pattern.get(p) {
                Some('*') => {
                    star = Some((p, t));
                    p += 1;
                }
                Some(&c) if c == '?' || c == text[t] => {
                    p += 1;
                    t += 1;
                }
                _ => match star {
                    Some((sp, st)) => {
                        p = sp + 1;
                        t = st + 1;
                        star = Some((sp, st + 1));
                    }
                    None => return false,
                },
            }
        }
        pattern[p..].iter().all(|&c| c == '*')
    }

    /// Whether every text `other` matches, this matches too (best effort: the same pattern,
    /// a pattern of `*` only, or `other` without wildcards that this matches).
    fn covers(&self, other: &Glob) -> bool {
        self == other
            || self.0.chars().all(|c| c == '*')
            || (!other.0.contains(['*', '?']) && self.matches(&other.0))
    }
}

/// Whether a `class` written in a match takes a wall of IFC class `class`.
fn class_matches(wanted: &str, class: &str) -> bool {
    wanted.eq_ignore_ascii_case(class)
        || (wanted.eq_ignore_ascii_case("IfcWall")
            && WALL_CLASSES.iter().any(|(_, c)| c.eq_ignore_ascii_case(class)))
}

impl WallMatch {
    /// Whether `rep`'s wall is one this takes: every key given holds.
    pub fn matches(&self, rep: &ElemRep) -> bool {
        let wall = &rep.wall;
        let glob = |g: &Option<Glob>, value: &Option<String>| {
            g.as_ref()
                .is_none_or(|g| value.as_deref().is_some_and(|v| g.matches(v)))
        };
        self.thickness
            .is_none_or(|t| (wall.thickness - t).abs() <= THICKNESS_TOLERANCE_MM)
            && glob(&self.name, &wall.name)
            && glob(&self.storey, &wall.storey)
            && self
                .class
                .as_deref()
                .is_none_or(|c| class_matches(c, &wall.ifc_class))
            && self.id.as_deref().is_none_or(|id| id == wall.id)
    }

    /// Whether every wall `other` takes, this takes too (best effort; see [`Glob::covers`]).
    fn covers(&self, other: &WallMatch) -> bool {
        fn key<T>(mine: &Option<T>, theirs: &Option<T>, covers: impl Fn(&T, &T) -> bool) -> bool {
            match (mine, theirs) {
                (None, _) => true,
                (Some(m), Some(t)) => covers(m, t),
                (Some(_), None) => false,
            }
        }
        key(&self.thickness, &other.thickness, |a, b| a == b)
            && key(&self.name, &other.name, Glob::covers)
            && key(&self.storey, &other.storey, Glob::covers)
            && key(&self.class, &other.class, |a, b| class_matches(a, b))
            && key(&self.id, &other.id, |a, b| a == b)
    }
}

impl Project {
    /// The index of the rule in [`Project::walls`] that applies to each of `walls` (the first
    /// that matches it), or `None`.
    pub fn assign(&self, walls: &[ElemRep]) -> Vec<Option<usize>> {
        walls
            .iter()
            .map(|wall| self.walls.iter().position(|rule| rule.matcher.matches(wall)))
            .collect()
    }

    /// The ids of the walls `assignment` (of [`Project::assign`]) gives no rule, in order.
    pub fn unmatched<'w>(assignment: &[Option<usize>], walls: &'w [ElemRep]) -> Vec<&'w str> {
        walls
            .iter()
            .zip(assignment)
            .filter(|(_, rule)| rule.is_none())
            .map(|(wall, _)| wall.wall.id.as_str())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn globs_match_whole_names() {
        let g = |p: &str| Glob(p.to_string());
        assert!(g("Wand-Ext-*").matches("Wand-Ext-12"));
        assert!(g("Wand-Ext-*").matches("Wand-Ext-"));
        assert!(!g("Wand-Ext-*").matches("Wand-Int-12"));
        assert!(g("W?ll").matches("Wall") && !g("W?ll").matches("Wll"));
        assert!(g("*a*b").matches("xxaxxab") && !g("*a*b").matches("xxaxxa"));
        assert!(g("Ebene ü*").matches("Ebene ü1"));
        assert!(!g("wall").matches("Wall"), "case matters");
        assert!(g("").matches("") && !g("").matches("a"));
    }

    #[test]
    fn lengths_read_as_the_rules_write_them() {
        assert_eq!(length_mm("300 mm").ok(), Some(300.0));
        assert_eq!(length_mm("0.3 m").ok(), Some(300.0));
        assert_eq!(length_mm("30cm").ok(), Some(300.0));
        assert_eq!(length_mm("11-5/8 in").ok(), Some(295.275));
        assert!(matches!(length_mm("300"), Err(BadLength::NoUnit { end: 3 })));
        assert!(matches!(length_mm("3 yd"), Err(BadLength::Unit { .. })));
        assert!(matches!(length_mm("thick"), Err(BadLength::NotALength)));
        assert!(matches!(length_mm("300 mm 2"), Err(BadLength::NotALength)));
    }
}
