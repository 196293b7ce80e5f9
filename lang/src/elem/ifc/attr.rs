//! Typed access to an instance's attributes. Every failure is a [`Diagnostic`] that names the
//! entity (`#44 IFCWALL`), the attribute and what was found, with its span in the file.

use crate::diagnostic::{Diagnostic, Span};
use crate::elem::codes;
use crate::elem::step::{Instance, List, StepFile, SyntaxError, Value};

/// The most attributes we decode of one instance; later ones are never read by the subset.
const MAX_ATTRS: usize = 16;

/// An instance with its first attributes decoded (in place, no allocation).
#[derive(Clone, Copy)]
pub struct Ent<'f> {
    pub inst: Instance<'f>,
    attrs: [(Value<'f>, Span); MAX_ATTRS],
    len: usize,
}

pub fn syntax_error(inst: &Instance<'_>, e: SyntaxError) -> Diagnostic {
    Diagnostic::error(
        codes::SYNTAX,
        e.span,
        format!("#{} {}: {}", inst.id, inst.type_name, e.message),
    )
    .with_label(inst.head_span(), "in this instance")
}

/// Decodes instance `id`; `from` is the referring attribute, for the message if it is missing.
pub fn ent<'f>(step: &'f StepFile, id: u32, from: Option<(&Ent<'f>, Span)>) -> Result<Ent<'f>, Diagnostic> {
    let Some(inst) = step.get(id) else {
        return Err(match from {
            Some((referrer, span)) => Diagnostic::error(
                codes::DANGLING_REFERENCE,
                span,
                format!("{} refers to #{id}, which is not in the file", referrer.name()),
            )
            .with_label(referrer.inst.head_span(), "in this instance")
            .with_hint("the file is incomplete or was edited by hand; export it again"),
            None => Diagnostic::error(
                codes::DANGLING_REFERENCE,
                Span::at(0),
                format!("#{id} is not in the file"),
            ),
        });
    };
    if inst.is_complex() {
        let span = from.map_or(inst.head_span(), |(_, s)| s);
        return Err(Diagnostic::error(
            codes::BAD_ATTRIBUTE,
            span,
            format!("#{id} is a complex instance, which this reader does not decode"),
        )
        .with_label(inst.head_span(), "defined here"));
    }
    let args = inst.args().map_err(|e| syntax_error(&inst, e))?;
    let mut attrs = [(Value::Null, Span::default()); MAX_ATTRS];
    let mut len = 0;
    for item in args.iter() {
        let item = item.map_err(|e| syntax_error(&inst, e))?;
        if len < MAX_ATTRS {
            attrs[len] = item;
        }
        len += 1;
    }
    Ok(Ent { inst, attrs, len })
}

impl<'f> Ent<'f> {
    /// `#44 IFCWALL`.
    pub fn name(&self) -> String {
        format!("#{} {}", self.inst.id, self.inst.type_name)
    }

    pub fn id(&self) -> u32 {
        self.inst.id
    }

    pub fn ty(&self) -> &'f str {
        self.inst.type_name
    }

    pub fn is(&self, types: &[&str]) -> bool {
        types.contains(&self.inst.type_name)
    }

    /// An error about attribute `index` (`name` as in the IFC schema).
    pub fn error(&self, index: usize, name: &str, message: impl std::fmt::Display) -> Diagnostic {
        let span = self.attr_span(index);
        Diagnostic::error(
            codes::BAD_ATTRIBUTE,
            span,
            format!("{}: {name} (attribute {}) {message}", self.name(), index + 1),
        )
        .with_label(self.inst.head_span(), "in this instance")
    }

    /// The span of attribute `index`, or of the whole instance if it has fewer attributes.
    pub fn attr_span(&self, index: usize) -> Span {
        if index < self.len.min(MAX_ATTRS) {
            self.attrs[index].1
        } else {
            self.inst.span
        }
    }

    pub fn attr(&self, index: usize, name: &str) -> Result<Value<'f>, Diagnostic> {
        if index >= self.len {
            return Err(self.error(
                index,
                name,
                format_args!("is missing: the instance has only {} attributes", self.len),
            ));
        }
        Ok(self.attrs[index].0)
    }

    /// A reference, or `None` for `$`.
    pub fn opt_ref(&self, index: usize, name: &str) -> Result<Option<u32>, Diagnostic> {
        match self.attr(index, name)? {
            Value::Ref(id) => Ok(Some(id)),
            Value::Null | Value::Derived => Ok(None),
            other => Err(self.error(
                index,
                name,
                format_args!("should be a reference, found {}", other.kind()),
            )),
        }
    }

    /// Follows the reference in attribute `index` ( `None` for `$`), checking the target's type
    /// when `types` is not empty.
    pub fn opt_follow(
        &self,
        step: &'f StepFile,
        index: usize,
        name: &str,
        types: &[&str],
    ) -> Result<Option<Ent<'f>>, Diagnostic> {
        let Some(id) = self.opt_ref(index, name)? else {
            return Ok(None);
        };
        let target = ent(step, id, Some((self, self.attr_span(index))))?;
        if !types.is_empty() && !target.is(types) {
            return Err(self
                .error(
                    index,
                    name,
                    format_args!("should refer to {}, but #{id} is {}", one_of(types), target.ty()),
                )
                .with_label(target.inst.head_span(), "the referred instance"));
        }
        Ok(Some(target))
    }

    /// Like [`Ent::opt_follow`], for a required attribute.
    pub fn follow(
        &self,
        step: &'f StepFile,
        index: usize,
        name: &str,
        types: &[&str],
    ) -> Result<Ent<'f>, Diagnostic> {
        self.opt_follow(step, index, name, types)?
            .ok_or_else(|| self.error(index, name, "is required but not given (`$`)"))
    }

    /// Follows one reference of a list (`span` is the item's).
    pub fn follow_item(&self, step: &'f StepFile, id: u32, span: Span) -> Result<Ent<'f>, Diagnostic> {
        ent(step, id, Some((self, span)))
    }

    pub fn opt_real(&self, index: usize, name: &str) -> Result<Option<f64>, Diagnostic> {
        let value = self.attr(index, name)?;
        match value {
            Value::Null | Value::Derived => Ok(None),
            _ => value.as_f64().map(Some).ok_or_else(|| {
                self.error(
                    index,
                    name,
                    format_args!("should be a number, found {}", value.kind()),
                )
            }),
        }
    }

    pub fn real(&self, index: usize, name: &str) -> Result<f64, Diagnostic> {
        self.opt_real(index, name)?
            .ok_or_else(|| self.error(index, name, "is required but not given (`$`)"))
    }

    /// A string attribute, decoded; `None` for `$` or a value of another kind.
    pub fn string(&self, index: usize) -> Option<String> {
        match self.attrs.get(index).filter(|_| index < self.len)?.0 {
            Value::String(s) => Some(s.decode()),
            Value::Typed(_, list) => match list.iter().next() {
                Some(Ok((Value::String(s), _))) => Some(s.decode()),
                _ => None,
            },
            _ => None,
        }
    }

    /// An enumeration attribute, without dots; `None` for `$`.
    pub fn opt_enum(&self, index: usize, name: &str) -> Result<Option<&'f str>, Diagnostic> {
        match self.attr(index, name)? {
            Value::Enum(e) => Ok(Some(e)),
            Value::Null | Value::Derived => Ok(None),
            other => Err(self.error(
                index,
                name,
                format_args!("should be an enumeration, found {}", other.kind()),
            )),
        }
    }

    /// A list attribute; `$` gives `None`.
    pub fn opt_list(&self, index: usize, name: &str) -> Result<Option<List<'f>>, Diagnostic> {
        match self.attr(index, name)? {
            Value::List(l) => Ok(Some(l)),
            Value::Null | Value::Derived => Ok(None),
            other => Err(self.error(
                index,
                name,
                format_args!("should be a list, found {}", other.kind()),
            )),
        }
    }

    pub fn list(&self, index: usize, name: &str) -> Result<List<'f>, Diagnostic> {
        self.opt_list(index, name)?
            .ok_or_else(|| self.error(index, name, "is required but not given (`$`)"))
    }

    /// The references of a list attribute, each with its span; `$` gives an empty list.
    pub fn refs(&self, index: usize, name: &str) -> Result<Vec<(u32, Span)>, Diagnostic> {
        let Some(list) = self.opt_list(index, name)? else {
            return Ok(Vec::new());
        };
        list.iter()
            .map(|item| match item.map_err(|e| syntax_error(&self.inst, e))? {
                (Value::Ref(id), span) => Ok((id, span)),
                (other, span) => Err(Diagnostic::error(
                    codes::BAD_ATTRIBUTE,
                    span,
                    format!(
                        "{}: {name} should hold references, found {}",
                        self.name(),
                        other.kind()
                    ),
                )),
            })
            .collect()
    }

    /// The numbers of a list attribute (coordinates, direction ratios).
    pub fn reals(&self, index: usize, name: &str) -> Result<Vec<f64>, Diagnostic> {
        let list = self.list(index, name)?;
        self.numbers_of(list, name)
    }

    /// The numbers of `list`, an item of one of this instance's attributes.
    pub fn numbers_of(&self, list: List<'f>, name: &str) -> Result<Vec<f64>, Diagnostic> {
        list.iter()
            .map(|item| {
                let (value, span) = item.map_err(|e| syntax_error(&self.inst, e))?;
                value.as_f64().ok_or_else(|| {
                    Diagnostic::error(
                        codes::BAD_ATTRIBUTE,
                        span,
                        format!(
                            "{}: {name} should hold numbers, found {}",
                            self.name(),
                            value.kind()
                        ),
                    )
                })
            })
            .collect()
    }
}

/// `IFCLOCALPLACEMENT` or `one of IFCA, IFCB`.
fn one_of(types: &[&str]) -> String {
    match types {
        [one] => one.to_string(),
        _ => format!("one of {}", types.join(", ")),
    }
}
