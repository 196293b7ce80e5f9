//! Name resolution: the modules of one analysis (the file, its imports, the stdlib modules
//! it names), their definitions, `use`, and the lookup of a name from a module.

use super::eval::Evaluated;
use super::schema::{words, SectionKind, SECTIONS};
use super::suggest::{nearest, replacement};
use super::{Analysis, Definition, Loader, Reference, Symbols};
use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Edit, Span};
use crate::source::{LineIndex, SourceFile};
use crate::stdlib;
use crate::syntax::parse;
use crate::syntax::tree::{Entry, File, Item, Path, UseTarget};
use std::collections::{BTreeMap, HashMap};
use std::sync::{Arc, OnceLock};

pub(super) type ModuleId = usize;
/// A definition: its module and its item index there.
pub(super) type DefId = (ModuleId, usize);

pub(super) struct Module {
    pub name: String,
    pub text: String,
    pub tree: Arc<File>,
    pub diagnostics: Vec<Diagnostic>,
    pub defs: BTreeMap<String, usize>,
    /// Names brought in by `use`: the definition or module, and the `use` item's index.
    pub scope: BTreeMap<String, (Target, usize)>,
    /// The import cycle this module closes, as `a.asm → b.asm → a.asm`, if any.
    pub cycle: Option<String>,
}

#[derive(Clone, Copy)]
pub(super) enum Target {
    Def(DefId),
    Module(ModuleId),
    /// A `use` that failed (already reported): its name is known, so its uses stay quiet.
    Unresolved,
}

pub(super) struct Checker<'l> {
    loader: &'l dyn Loader,
    pub modules: Vec<Module>,
    by_name: HashMap<String, ModuleId>,
    /// Canonical names of the files being imported, outermost first: a cycle's witness.
    loading: Vec<String>,
    pub memo: HashMap<DefId, Option<Evaluated>>,
    pub evaluating: Vec<DefId>,
    /// `use` items of module 0 that something referred to.
    used: std::collections::HashSet<(ModuleId, usize)>,
    pub symbols: Symbols,
}

impl<'l> Checker<'l> {
    pub fn new(loader: &'l dyn Loader) -> Self {
        Checker {
            loader,
            modules: Vec::new(),
            by_name: HashMap::new(),
            loading: Vec::new(),
            memo: HashMap::new(),
            evaluating: Vec::new(),
            used: Default::default(),
            symbols: Symbols::default(),
        }
    }

    pub fn emit(&mut self, module: ModuleId, diagnostic: Diagnostic) {
        self.modules[module].diagnostics.push(diagnostic);
    }

    pub fn run(mut self, file: &SourceFile) -> Analysis {
        let canonical = self.loader.canonical(&file.name);
        self.loading.push(canonical.clone());
        let main = self.add_module(file.name.clone(), file.text.to_string());
        self.by_name.insert(canonical, main);
        self.process(main);
        let tree = self.modules[main].tree.clone();
        let (asmrep, spans) = self.check_rules(main, &tree);
        self.report_unused_uses(main, &tree);
        let mut diagnostics = std::mem::take(&mut self.modules[main].diagnostics);
        diagnostics.sort_by_key(|d| (d.span, d.code));
        diagnostics.dedup();
        let has_errors = diagnostics.iter().any(Diagnostic::is_error);
        // Hand the tree over without copying it: the modules held the only other reference.
        let Checker { modules, symbols, .. } = self;
        drop(modules);
        let tree = Arc::try_unwrap(tree).unwrap_or_else(|shared| (*shared).clone());
        Analysis {
            tree,
            diagnostics,
            asmrep: if has_errors { None } else { asmrep },
            spans,
            symbols,
        }
    }

    fn add_module(&mut self, name: String, text: String) -> ModuleId {
        let (tree, diagnostics) = parse(&text);
        self.add_parsed(name, text, Arc::new(tree), diagnostics)
    }

    fn add_parsed(
        &mut self,
        name: String,
        text: String,
        tree: Arc<File>,
        diagnostics: Vec<Diagnostic>,
    ) -> ModuleId {
        self.modules.push(Module {
            name,
            text,
            tree,
            diagnostics,
            defs: BTreeMap::new(),
            scope: BTreeMap::new(),
            cycle: None,
        });
        self.modules.len() - 1
    }

    /// Collects a module's definitions, resolves its `use`s, and checks every definition.
    fn process(&mut self, module: ModuleId) {
        let tree = self.modules[module].tree.clone();
        for (index, item) in tree.items.iter().enumerate() {
            match item {
                Item::Entry(entry) => {
                    if let Some(name) = &entry.name {
                        self.declare(module, index, entry, name.text.to_string());
                    }
                }
                Item::Use(u) => self.resolve_use(module, index, u),
                Item::Error { .. } => {}
            }
        }
        for (index, item) in tree.items.iter().enumerate() {
            if let Item::Entry(entry) = item {
                if entry.name.is_some() && SectionKind::from_name(&entry.key.text).is_some() {
                    self.check_definition((module, index));
                }
            }
        }
    }

    fn declare(&mut self, module: ModuleId, index: usize, entry: &Entry, name: String) {
        let name_span = entry.name.as_ref().map_or(entry.key.span, |n| n.span);
        let Some(kind) = SectionKind::from_name(&entry.key.text) else {
            let kinds = SECTIONS.iter().map(|s| s.name);
            let forms = words(kinds.clone().map(|k| format!("`{k} NAME {{ … }}`")), "or");
            let mut d = Diagnostic::error(
                Code::E0101,
                entry.key.span,
                format!("`{}` is not a kind of definition", entry.key.text),
            )
            .with_hint(format!("a definition is {forms}"));
            if let Some(fix) = replacement(&entry.key, kinds) {
                d.fixes.push(fix);
            }
            self.emit(module, d);
            return;
        };
        if let Some(&first) = self.modules[module].defs.get(&name) {
            let first_span = match &self.modules[module].tree.items[first] {
                Item::Entry(e) => e.name.as_ref().map_or(e.span, |n| n.span),
                other => other.span(),
            };
            let d = Diagnostic::error(Code::E0108, name_span, format!("`{name}` is defined twice"))
                .with_label(first_span, "first defined here")
                .with_hint("rename one of the two definitions");
            self.emit(module, d);
            return;
        }
        if module == 0 {
            self.symbols.definitions.push(Definition {
                name: name.clone(),
                kind,
                span: name_span,
                entry_span: entry.span,
            });
        }
        self.modules[module].defs.insert(name, index);
    }

    fn resolve_use(&mut self, module: ModuleId, index: usize, u: &crate::syntax::tree::Use) {
        match &u.target {
            UseTarget::File(path) => self.import_file(module, index, u.span, &path.value, path.span),
            UseTarget::Path(path) => {
                let Some(std_module) = self.std_module_of(module, path) else {
                    self.poison(module, path, index);
                    return;
                };
                let segments = &path.segments;
                match segments.len() {
                    2 => {
                        let alias = segments[1].text.to_string();
                        self.bring_into_scope(module, alias, Target::Module(std_module), index, path.span);
                    }
                    _ => {
                        let Some(def) = self.lookup_in(module, std_module, &segments[2]) else {
                            self.poison(module, path, index);
                            return;
                        };
                        if segments.len() > 3 {
                            let d = Diagnostic::error(
                                Code::E0105,
                                Span::new(segments[3].span.start, path.span.end),
                                format!("`{}` has no parts", path.to_text()),
                            );
                            self.emit(module, d);
                        }
                        self.record_reference(module, segments[2].span, def);
                        self.bring_into_scope(
                            module,
                            segments[2].text.to_string(),
                            Target::Def(def),
                            index,
                            path.span,
                        );
                    }
                }
            }
        }
    }

    fn poison(&mut self, module: ModuleId, path: &Path, index: usize) {
        let name = path
            .segments
            .last()
            .expect("a path has a segment")
            .text
            .to_string();
        self.modules[module]
            .scope
            .entry(name)
            .or_insert((Target::Unresolved, index));
        self.used.insert((module, index));
    }

    fn bring_into_scope(&mut self, module: ModuleId, name: String, target: Target, index: usize, span: Span) {
        if self.modules[module].scope.contains_key(&name) || self.modules[module].defs.contains_key(&name) {
            let d = Diagnostic::error(
                Code::E0108,
                span,
                format!("`{name}` is already defined or imported"),
            )
            .with_hint("import a name once, and do not define one with the same name");
            self.emit(module, d);
            return;
        }
        self.modules[module].scope.insert(name, (target, index));
    }

    /// The stdlib module a `std::MODULE…` path names (loading it), or a reported error.
    fn std_module_of(&mut self, module: ModuleId, path: &Path) -> Option<ModuleId> {
        let segments = &path.segments;
        if segments[0].text != "std" {
            let d = Diagnostic::error(
                Code::E0105,
                path.span,
                format!("`{}` is not something that can be used", path.to_text()),
            )
            .with_hint("use a module of the standard library (`use std::formats::NF`) or a file in quotes (`use \"common.asm\"`)");
            self.emit(module, d);
            return None;
        }
        let Some(name) = segments.get(1) else {
            let d = Diagnostic::error(Code::E0105, path.span, "`std` alone names no module")
                .with_hint(format!("the modules are {}", std_module_list()));
            self.emit(module, d);
            return None;
        };
        match stdlib::module(&name.text) {
            Some(m) => Some(self.load_std(m)),
            None => {
                let mut d = Diagnostic::error(
                    Code::E0105,
                    name.span,
                    format!("the standard library has no module `{}`", name.text),
                )
                .with_hint(format!("the modules are {}", std_module_list()));
                if let Some(fix) = replacement(name, stdlib::MODULES.iter().map(|m| m.name)) {
                    d.fixes.push(fix);
                }
                self.emit(module, d);
                None
            }
        }
    }

    fn load_std(&mut self, m: &'static stdlib::StdModule) -> ModuleId {
        let key = m.path();
        if let Some(&id) = self.by_name.get(&key) {
            return id;
        }
        let (tree, diagnostics) = std_tree(m);
        let id = self.add_parsed(key.clone(), m.text.to_string(), tree, diagnostics);
        self.by_name.insert(key, id);
        self.process(id);
        id
    }

    fn import_file(&mut self, module: ModuleId, index: usize, use_span: Span, import: &str, at: Span) {
        let from = self.modules[module].name.clone();
        let file = match self.loader.load(&from, import) {
            Ok(file) => file,
            Err(reason) => {
                let d = Diagnostic::error(Code::E0106, at, format!("`{import}` cannot be read"))
                    .with_hint(reason);
                self.emit(module, d);
                return;
            }
        };
        if let Some(position) = self.loading.iter().position(|n| *n == file.name) {
            let mut chain: Vec<String> = self.loading[position..].iter().map(|n| short_name(n)).collect();
            chain.push(short_name(&file.name));
            let d = Diagnostic::error(
                Code::E0107,
                at,
                format!("importing `{import}` here closes a cycle: {}", chain.join(" → ")),
            )
            .with_hint("move the shared definitions into a file that imports neither");
            self.emit(module, d);
            self.modules[module].cycle = Some(chain.join(" → "));
            return;
        }
        let id = match self.by_name.get(&file.name) {
            Some(&id) => id,
            None => {
                let id = self.add_module(file.name.clone(), file.text);
                self.by_name.insert(file.name.clone(), id);
                self.loading.push(file.name.clone());
                self.process(id);
                self.loading.pop();
                id
            }
        };
        self.report_import_errors(module, id, import, at);
        let tree = self.modules[id].tree.clone();
        if tree.entries().any(|e| e.name.is_none()) {
            let d = Diagnostic::warning(
                Code::W0102,
                use_span,
                format!("the rules in `{import}` are not used; only its named definitions are"),
            )
            .with_hint("name them (`pattern NAME { … }`) to use them here, or move them to this file");
            self.emit(module, d);
        }
        let names: Vec<(String, usize)> = self.modules[id]
            .defs
            .iter()
            .map(|(n, &i)| (n.clone(), i))
            .collect();
        if names.is_empty() {
            self.used.insert((module, index));
        }
        for (name, item) in names {
            self.bring_into_scope(module, name, Target::Def((id, item)), index, use_span);
        }
    }

    fn report_import_errors(&mut self, module: ModuleId, id: ModuleId, import: &str, at: Span) {
        let imported = &self.modules[id];
        // A cycle is this file's problem too: say so, rather than "the import has errors".
        if let Some(cycle) = &imported.cycle {
            let d = Diagnostic::error(
                Code::E0107,
                at,
                format!("`{import}` imports back: the imports form a cycle, {cycle}"),
            )
            .with_hint("move the shared definitions into a file that imports neither");
            self.emit(module, d);
            return;
        }
        let errors: Vec<&Diagnostic> = imported.diagnostics.iter().filter(|d| d.is_error()).collect();
        // The checker places every diagnostic in the file it checked.
        let Some((first, start)) = errors
            .iter()
            .filter_map(|d| Some((d, d.span?.start)))
            .min_by_key(|&(_, start)| start)
        else {
            return;
        };
        let line = LineIndex::new(&imported.text)
            .line_col(&imported.text, start)
            .line;
        let count = match errors.len() {
            1 => "an error".to_string(),
            n => format!("{n} errors"),
        };
        let d = Diagnostic::error(
            Code::E0111,
            at,
            format!(
                "`{import}` has {count}; the first, on line {line}: {}",
                first.message
            ),
        )
        .with_hint(format!("run `asmc check` on {}", imported.name));
        self.emit(module, d);
    }

    /// Looks up the definition `path` names from `module`, expecting a definition of `kind`.
    pub fn resolve(&mut self, module: ModuleId, path: &Path, kind: SectionKind) -> Option<DefId> {
        let segments = &path.segments;
        let found = if segments[0].text == "std" {
            let std_module = self.std_module_of(module, path)?;
            let Some(name) = segments.get(2) else {
                let d = Diagnostic::error(
                    Code::E0104,
                    path.span,
                    format!("`{}` is a module; name one of its definitions", path.to_text()),
                )
                .with_hint(format!(
                    "for example `{}::{}`",
                    path.to_text(),
                    self.first_def(std_module)
                ));
                self.emit(module, d);
                return None;
            };
            self.lookup_in(module, std_module, name)?
        } else if segments.len() == 1 {
            let name = &segments[0];
            if let Some(&index) = self.modules[module].defs.get(name.text.as_str()) {
                (module, index)
            } else if let Some(&(target, use_index)) = self.modules[module].scope.get(name.text.as_str()) {
                self.used.insert((module, use_index));
                match target {
                    Target::Def(def) => def,
                    Target::Unresolved => return None,
                    Target::Module(_) => {
                        let d = Diagnostic::error(
                            Code::E0104,
                            path.span,
                            format!("`{}` is a module; name one of its definitions", name.text),
                        );
                        self.emit(module, d);
                        return None;
                    }
                }
            } else {
                self.unknown_name(module, name, kind);
                return None;
            }
        } else {
            let alias = &segments[0];
            match self.modules[module].scope.get(alias.text.as_str()).copied() {
                Some((Target::Unresolved, _)) => return None,
                Some((Target::Module(m), use_index)) => {
                    self.used.insert((module, use_index));
                    self.lookup_in(module, m, &segments[1])?
                }
                _ => {
                    let d = Diagnostic::error(
                        Code::E0105,
                        alias.span,
                        format!("no module `{}` is in use", alias.text),
                    )
                    .with_hint(format!(
                        "write `std::{}` or add `use std::{}`",
                        path.to_text(),
                        alias.text
                    ));
                    self.emit(module, d);
                    return None;
                }
            }
        };
        let def_kind = self.def_kind(found);
        if def_kind != Some(kind) {
            let what = def_kind.map_or("something else", SectionKind::name);
            let d = Diagnostic::error(
                Code::E0110,
                path.span,
                format!(
                    "`{}` is a {what}, but a {} is needed here",
                    path.to_text(),
                    kind.name()
                ),
            );
            self.emit(module, d);
            return None;
        }
        let last = segments.last().expect("a path has a segment");
        self.record_reference(module, last.span, found);
        Some(found)
    }

    /// The definition `std::MODULE::NAME` if it is one of `kind`: where the checker finds a
    /// default the stdlib holds as data (a named bond's courses). Nothing is reported.
    pub fn std_definition(&mut self, module: &str, name: &str, kind: SectionKind) -> Option<DefId> {
        let id = self.load_std(stdlib::module(module)?);
        let def = (id, *self.modules[id].defs.get(name)?);
        (self.def_kind(def) == Some(kind)).then_some(def)
    }

    fn first_def(&self, module: ModuleId) -> String {
        self.modules[module]
            .defs
            .keys()
            .next()
            .cloned()
            .unwrap_or_default()
    }

    pub fn def_kind(&self, (module, index): DefId) -> Option<SectionKind> {
        match &self.modules[module].tree.items[index] {
            Item::Entry(e) => SectionKind::from_name(&e.key.text),
            _ => None,
        }
    }

    fn lookup_in(
        &mut self,
        module: ModuleId,
        target: ModuleId,
        name: &crate::syntax::tree::Ident,
    ) -> Option<DefId> {
        if let Some(&index) = self.modules[target].defs.get(name.text.as_str()) {
            return Some((target, index));
        }
        let names: Vec<String> = self.modules[target].defs.keys().cloned().collect();
        let mut d = Diagnostic::error(
            Code::E0104,
            name.span,
            format!("`{}` has no `{}`", self.modules[target].name, name.text),
        )
        .with_hint(format!(
            "it has {}",
            names
                .iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ")
        ));
        if let Some(fix) = replacement(name, names.iter().map(String::as_str)) {
            d.fixes.push(fix);
        }
        self.emit(module, d);
        None
    }

    fn unknown_name(&mut self, module: ModuleId, name: &crate::syntax::tree::Ident, kind: SectionKind) {
        let m = &self.modules[module];
        let mut candidates: Vec<String> = Vec::new();
        for (n, &i) in &m.defs {
            if self.def_kind((module, i)) == Some(kind) {
                candidates.push(n.clone());
            }
        }
        for (n, (target, _)) in &m.scope {
            if matches!(target, Target::Def(def) if self.def_kind(*def) == Some(kind)) {
                candidates.push(n.clone());
            }
        }
        let mut d = Diagnostic::error(
            Code::E0104,
            name.span,
            format!("no {} named `{}` is defined or imported", kind.name(), name.text),
        );
        if let Some(fix) = replacement(name, candidates.iter().map(String::as_str)) {
            d.fixes.push(fix);
        } else if kind == SectionKind::Block {
            // The likely intent: a standard format that was not imported.
            let formats = stdlib::module("formats").map_or("", |m| m.text);
            let std_names = crate::syntax::parse(formats).0;
            let known: Vec<String> = std_names
                .entries()
                .filter_map(|e| e.name.as_ref().map(|n| n.text.to_string()))
                .collect();
            if let Some(best) = nearest(&name.text, known.iter().map(String::as_str)) {
                d = d.with_fix(
                    format!("import `std::formats::{best}`"),
                    vec![
                        Edit {
                            span: Span::at(self.use_insertion_point(module)),
                            text: format!("use std::formats::{best}\n"),
                        },
                        Edit {
                            span: name.span,
                            text: best.into(),
                        },
                    ],
                );
            }
        }
        self.emit(
            module,
            d.with_hint("define it at the top level, or import it with `use`"),
        );
    }

    /// Where a new `use` line goes: after the header and the existing `use` lines.
    fn use_insertion_point(&self, module: ModuleId) -> usize {
        let m = &self.modules[module];
        let after = m
            .tree
            .uses()
            .map(|u| u.span.end)
            .max()
            .or(m.tree.header.as_ref().map(|h| h.span.end));
        match after {
            Some(end) => m.text[end..].find('\n').map_or(m.text.len(), |i| end + i + 1),
            None => 0,
        }
    }

    fn record_reference(&mut self, module: ModuleId, span: Span, (def_module, index): DefId) {
        if module != 0 {
            return;
        }
        let m = &self.modules[def_module];
        if let Item::Entry(e) = &m.tree.items[index] {
            if let (Some(name), Some(kind)) = (&e.name, SectionKind::from_name(&e.key.text)) {
                self.symbols.references.push(Reference {
                    span,
                    file: m.name.clone(),
                    name: name.text.to_string(),
                    kind,
                    target: name.span,
                    entry: e.span,
                });
            }
        }
    }

    fn report_unused_uses(&mut self, module: ModuleId, tree: &File) {
        let text = self.modules[module].text.to_string();
        // With errors in the file, an import may look unused only because the name that
        // would use it is misspelt.
        if self.modules[module].diagnostics.iter().any(Diagnostic::is_error) {
            return;
        }
        for (index, item) in tree.items.iter().enumerate() {
            let Item::Use(u) = item else { continue };
            let resolved = self.modules[module].scope.values().any(|(_, i)| *i == index);
            if resolved && !self.used.contains(&(module, index)) {
                let d = Diagnostic::warning(Code::W0101, u.span, "this import is never used").with_fix(
                    "remove the line",
                    vec![Edit {
                        span: line_span(&text, u.span),
                        text: String::new(),
                    }],
                );
                self.emit(module, d);
            }
        }
    }
}

/// A stdlib module's tree, parsed once per process: it is the same for every analysis, and
/// re-checking on every keystroke should not re-read it.
pub(super) fn std_tree(m: &'static stdlib::StdModule) -> (Arc<File>, Vec<Diagnostic>) {
    static TREES: OnceLock<Vec<(Arc<File>, Vec<Diagnostic>)>> = OnceLock::new();
    let trees = TREES.get_or_init(|| {
        stdlib::MODULES
            .iter()
            .map(|m| {
                let (tree, diagnostics) = parse(m.text);
                (Arc::new(tree), diagnostics)
            })
            .collect()
    });
    let index = stdlib::MODULES
        .iter()
        .position(|other| std::ptr::eq(other, m))
        .unwrap_or(0);
    trees[index].clone()
}

fn std_module_list() -> String {
    let names: Vec<String> = stdlib::MODULES
        .iter()
        .map(|m| format!("`std::{}`", m.name))
        .collect();
    names.join(", ")
}

fn short_name(path: &str) -> String {
    std::path::Path::new(path)
        .file_name()
        .map_or_else(|| path.to_string(), |n| n.to_string_lossy().into_owned())
}

/// The whole line(s) of `span` with the line end, when nothing else is on them; else `span`.
pub(super) fn line_span(text: &str, span: Span) -> Span {
    let start = crate::source::last_line_start(&text[..span.start]);
    let rest = &text[span.end..];
    // After the line's end: past the `\n` of a `\r\n`.
    let line_end = crate::source::find_line_break(rest).map_or(text.len(), |i| {
        let end = span.end + i + 1;
        if rest[i..].starts_with("\r\n") {
            end + 1
        } else {
            end
        }
    });
    let before_blank = text[start..span.start].trim().is_empty();
    let after = text[span.end..line_end].trim();
    if before_blank && (after.is_empty() || after.starts_with('#')) {
        Span::new(start, line_end)
    } else {
        span
    }
}
