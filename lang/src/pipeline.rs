//! One wall from rules and geometry to its task spec: [`compile`](crate::compile::compile),
//! then the spec with its provenance and its diagnostics located in the rules file. Every front
//! end runs this sequence (`asmc compile`, `render`, `draw`, `eval`, the language server's
//! preview, the golden tests), so it is written once, here.
//!
//! [`Inputs`] holds what is the same for every wall of a model (the rules, their file, the
//! model's name and bytes); [`Inputs::compile`] lays one wall into a [`Wall`]; [`Wall::spec`]
//! is its spec when no error stopped the compiler, written by streaming ([`Spec::write`]) or
//! read back as a [`TaskSpec`].

use crate::asmrep::{AsmRep, RuleSpans};
use crate::compile::{self, WallLayout};
use crate::diagnostic::Diagnostic;
use crate::elem::ElemRep;
use crate::source::SourceFile;
use crate::spec::{self, SpecDiagnostic, TaskSpec};
use std::io::{self, Write};
use std::sync::{Mutex, OnceLock};

/// The rules and the model's provenance, shared by every wall compiled from them (and by the
/// threads that compile them).
pub struct Inputs<'a> {
    pub rules: &'a AsmRep,
    pub spans: &'a RuleSpans,
    /// The rules as read: its name and bytes are the spec's `source`, and its text locates the
    /// diagnostics that point at a rule.
    pub rules_file: &'a SourceFile,
    pub model_name: &'a str,
    pub model_bytes: &'a [u8],
    /// The SHA-256 of the rules and of the model, computed at the first spec: once per model,
    /// not once per wall (an IFC model of 1,000 walls is hashed once), and not at all when no
    /// spec is asked for (the language server's diagnostics).
    sha256: OnceLock<[String; 2]>,
    /// The edge policy's scratch space, one per wall being laid at a time: the walls of a
    /// model share the memo of stretches laid (a building repeats its piers and walls).
    scratch: Mutex<Vec<compile::edge::Scratch>>,
}

impl<'a> Inputs<'a> {
    pub fn new(
        rules: &'a AsmRep,
        spans: &'a RuleSpans,
        rules_file: &'a SourceFile,
        model_name: &'a str,
        model_bytes: &'a [u8],
    ) -> Inputs<'a> {
        Inputs {
            rules,
            spans,
            rules_file,
            model_name,
            model_bytes,
            sha256: OnceLock::new(),
            scratch: Mutex::default(),
        }
    }

    /// The same inputs, the model's SHA-256 given: a caller laying walls with several rule files
    /// hashes the model once for all of them.
    pub fn with_model_sha256(self, model_sha256: String) -> Inputs<'a> {
        let rules_sha256 = spec::sha256_hex(self.rules_file.text.as_bytes());
        let _ = self.sha256.set([rules_sha256, model_sha256]);
        self
    }

    /// Compiles `elem`, one wall of the model. Deterministic, and never panics on bad input (see
    /// [`compile::compile`]).
    pub fn compile<'w>(&'w self, elem: &'w ElemRep) -> Wall<'w> {
        self.compile_joined(elem, &compile::junction::Joins::default())
    }

    /// [`Inputs::compile`] for a wall of a building, laid around what the walls joining it
    /// take ([`crate::building::plan`]).
    pub fn compile_joined<'w>(&'w self, elem: &'w ElemRep, joins: &compile::junction::Joins) -> Wall<'w> {
        // A poisoned lock only means another wall panicked: the scratch is still sound.
        let pool = || {
            self.scratch
                .lock()
                .unwrap_or_else(|poisoned| poisoned.into_inner())
        };
        let mut scratch = pool().pop().unwrap_or_default();
        let compiled = compile::compile_joined(self.rules, self.spans, elem, joins, &mut scratch);
        pool().push(scratch);
        let has_errors = compiled.has_errors();
        Wall {
            inputs: self,
            elem,
            layout: compiled.layout.filter(|_| !has_errors),
            diagnostics: compiled.diagnostics,
        }
    }

    /// The spec's `source` for the wall `wall_id`.
    pub fn source(&self, wall_id: &str) -> spec::Source {
        let [rules_sha256, model_sha256] = self.sha256.get_or_init(|| {
            [
                spec::sha256_hex(self.rules_file.text.as_bytes()),
                spec::sha256_hex(self.model_bytes),
            ]
        });
        spec::Source {
            rules: self.rules_file.name.clone(),
            rules_sha256: rules_sha256.clone(),
            model: self.model_name.to_string(),
            model_sha256: model_sha256.clone(),
            wall_id: wall_id.to_string(),
        }
    }
}

/// One wall, compiled.
pub struct Wall<'a> {
    inputs: &'a Inputs<'a>,
    pub elem: &'a ElemRep,
    /// The layout; `None` when an error stopped the compiler or was found in what it laid.
    pub layout: Option<WallLayout>,
    /// Every diagnostic, errors and warnings, in the order the compiler found them.
    pub diagnostics: Vec<Diagnostic>,
}

impl<'a> Wall<'a> {
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(Diagnostic::is_error)
    }

    /// The wall's task spec, when it was laid.
    pub fn spec(&self) -> Option<Spec<'_>> {
        let layout = self.layout.as_ref()?;
        Some(Spec {
            source: self.inputs.source(&self.elem.wall.id),
            rules: self.inputs.rules,
            layout,
            diagnostics: SpecDiagnostic::from_diagnostics(self.inputs.rules_file, &self.diagnostics),
        })
    }
}

/// A laid wall's task spec, before it is written.
pub struct Spec<'a> {
    pub source: spec::Source,
    pub rules: &'a AsmRep,
    pub layout: &'a WallLayout,
    /// The compiler's diagnostics, located in the rules file.
    pub diagnostics: Vec<SpecDiagnostic>,
}

impl Spec<'_> {
    /// Writes the spec; streams, so memory does not grow with the wall (see [`spec::write`]).
    pub fn write<W: Write + ?Sized>(&self, w: &mut W) -> io::Result<()> {
        spec::write(w, &self.source, self.rules, self.layout, &self.diagnostics)
    }

    /// The spec in pieces to write independently, on threads say (see [`spec::Pieces`]).
    pub fn pieces(&self) -> spec::Pieces<'_> {
        spec::Pieces::new(&self.source, self.rules, self.layout, &self.diagnostics)
    }

    /// The spec's bytes in memory, for small walls (tests, tools).
    pub fn to_vec(&self) -> Vec<u8> {
        let mut out = Vec::new();
        self.write(&mut out).expect("writing to memory cannot fail");
        out
    }

    /// The spec as a reader of the file sees it (written, then read back: rounding included),
    /// for the exporters and the renderer.
    pub fn task_spec(&self) -> TaskSpec {
        serde_json::from_slice(&self.to_vec()).expect("the writer writes task specs")
    }

    /// The wall's elevation drawn from its spec, as `asmc render` and the editor's preview
    /// show it.
    pub fn elevation_svg(&self) -> String {
        crate::render::elevation_svg(&self.task_spec())
    }
}
