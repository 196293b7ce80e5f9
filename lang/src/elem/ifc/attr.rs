//! Typed access to an instance's attributes. Every failure is a [`Diagnostic`] that names the
//! entity (`#44 IFCWALL`), the attribute and what was found, with its span in the file.

use crate::diagnostic::{Diagnostic, Span};
use crate::elem::codes;
use crate::elem::step::{
    lex, parameter_at, plain, split_parameters, Instance, List, StepFile, SyntaxError, Value,
};

/// The most attributes we decode of one instance; later ones are never read by the subset.
const MAX_ATTRS: usize = 16;

/// An instance with the positions of its first attributes; each is decoded when asked for,
/// so that a malformed attribute we never read does not matter, and nothing is copied.
#[derive(Clone, Copy)]
pub struct Ent<'f> {
    pub inst: Instance<'f>,
    starts: [u32; MAX_ATTRS],
    close: u32,
    len: usize,
}

#[cold]
pub fn syntax_error(inst: &Instance<'_>, e: SyntaxError) -> Diagnostic {
    Diagnostic::error(
        codes::SYNTAX,
        e.span,
        format!("#{} {}: {}", inst.id, inst.type_name, e.message),
    )
    .with_label(inst.head_span(), "in this instance")
}

/// Where a reference was written, for the message if its target is missing. An attribute's
/// span is only worked out then, not on every lookup.
#[derive(Clone, Copy)]
pub enum At {
    Attr(usize),
    Span(Span),
}

/// Finds instance `id`; `from` is the referring instance and where in it, for the message if
/// it is missing.
pub fn ent<'f>(step: &'f StepFile, id: u32, from: Option<(&Ent<'f>, At)>) -> Result<Ent<'f>, Diagnostic> {
    let inst = match step.get(id) {
        Some(inst) if !inst.is_complex() => inst,
        found => return Err(unreadable(id, found, from)),
    };
    let mut starts = [0u32; MAX_ATTRS];
    let (len, close) = split_parameters(inst.bytes(), inst.args_offset(), &mut starts)
        .map_err(|e| syntax_error(&inst, e))?;
    Ok(Ent {
        inst,
        starts,
        close: close as u32,
        len,
    })
}

/// Why instance `id` cannot be an [`Ent`]: it is missing (`found` is `None`) or complex.
/// `from` is where it is referred to.
#[cold]
fn unreadable<'f>(id: u32, found: Option<Instance<'f>>, from: Option<(&Ent<'f>, At)>) -> Diagnostic {
    let from = from.map(|(referrer, at)| {
        let span = match at {
            At::Attr(i) => referrer.attr_span(i),
            At::Span(s) => s,
        };
        (referrer, span)
    });
    let Some(inst) = found else {
        return match from {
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
        };
    };
    let span = from.map_or(inst.head_span(), |(_, s)| s);
    Diagnostic::error(
        codes::BAD_ATTRIBUTE,
        span,
        format!("#{id} is a complex instance, which this reader does not decode"),
    )
    .with_label(inst.head_span(), "defined here")
}

/// Instance `id`, related by relationship `rel` (attribute `index`): the relationship is
/// only decoded if `id` is missing, to say which relationship refers to it.
pub fn related<'f>(step: &'f StepFile, id: u32, rel: u32, index: usize) -> Result<Ent<'f>, Diagnostic> {
    match ent(step, id, None) {
        Ok(found) => Ok(found),
        Err(_) => {
            let rel = ent(step, rel, None)?;
            ent(step, id, Some((&rel, At::Attr(index))))
        }
    }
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
    #[cold]
    pub fn error(&self, index: usize, name: &str, message: impl std::fmt::Display) -> Diagnostic {
        let span = self.attr_span(index);
        Diagnostic::error(
            codes::BAD_ATTRIBUTE,
            span,
            format!("{}: {name} (attribute {}) {message}", self.name(), index + 1),
        )
        .with_label(self.inst.head_span(), "in this instance")
    }

    /// The span of attribute `index`, or of the whole instance if it cannot be read.
    pub fn attr_span(&self, index: usize) -> Span {
        self.attr_with_span(index)
            .map_or(self.inst.span, |(_, span)| span)
    }

    fn attr_with_span(&self, index: usize) -> Result<(Value<'f>, Span), SyntaxError> {
        if index >= self.len.min(MAX_ATTRS) {
            return Err(SyntaxError {
                span: self.inst.span,
                message: String::new(),
            });
        }
        parameter_at(
            self.inst.bytes(),
            self.starts[index] as usize,
            self.close as usize,
        )
    }

    /// The file, where attribute `index` starts and where the instance's list closes: what
    /// the [`plain`] fast paths read.
    fn plain(&self, index: usize) -> Option<(&'f [u8], usize, usize)> {
        (index < self.len.min(MAX_ATTRS)).then(|| {
            (
                self.inst.bytes(),
                self.starts[index] as usize,
                self.close as usize,
            )
        })
    }

    /// Is attribute `index` written as a list, `(…)`? Without decoding it (a malformed one is
    /// reported by whatever reads it).
    pub fn is_list(&self, index: usize) -> bool {
        self.plain(index).is_some_and(|(bytes, start, _)| {
            lex::skip_trivia(bytes, start).is_ok_and(|pos| bytes.get(pos) == Some(&b'('))
        })
    }

    pub fn attr(&self, index: usize, name: &str) -> Result<Value<'f>, Diagnostic> {
        if index >= self.len {
            return Err(self.error(
                index,
                name,
                format_args!("is missing: the instance has only {} attributes", self.len),
            ));
        }
        self.attr_with_span(index)
            .map(|(value, _)| value)
            .map_err(|e| syntax_error(&self.inst, e))
    }

    /// A reference, or `None` for `$`.
    pub fn opt_ref(&self, index: usize, name: &str) -> Result<Option<u32>, Diagnostic> {
        let value = match self.plain(index).and_then(|(b, s, c)| plain::reference(b, s, c)) {
            Some(value) => value,
            None => self.attr(index, name)?,
        };
        match value {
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
        let target = ent(step, id, Some((self, At::Attr(index))))?;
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
        ent(step, id, Some((self, At::Span(span))))
    }

    pub fn opt_real(&self, index: usize, name: &str) -> Result<Option<f64>, Diagnostic> {
        if let Some(x) = self.plain(index).and_then(|(b, s, c)| plain::real(b, s, c)) {
            return Ok(Some(x));
        }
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

    /// A required IfcPositiveLengthMeasure: finite and greater than zero.
    pub fn positive_length(&self, index: usize, name: &str) -> Result<f64, Diagnostic> {
        let value = self.real(index, name)?;
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(self.error(
                index,
                name,
                format_args!("is {value}, but a length here must be positive (IfcPositiveLengthMeasure)"),
            ))
        }
    }

    /// A string attribute, decoded; `None` for `$` or a value of another kind.
    pub fn string(&self, index: usize) -> Option<String> {
        match self.attr_with_span(index).ok()?.0 {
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
    pub fn refs(&self, index: usize, name: &str) -> Result<Refs<'f>, Diagnostic> {
        if let Some(refs) = self.plain(index).and_then(|(b, s, c)| plain::references(b, s, c)) {
            return Ok(Refs::Plain(refs));
        }
        let Some(list) = self.opt_list(index, name)? else {
            return Ok(Refs::Decoded(Vec::new().into_iter()));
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
            .collect::<Result<Vec<_>, _>>()
            .map(|refs| Refs::Decoded(refs.into_iter()))
    }

    /// The 2 or 3 numbers of a list attribute (coordinates, direction ratios), without
    /// allocating: `[x, y, 0]` for two.
    pub fn xyz(&self, index: usize, name: &str) -> Result<[f64; 3], Diagnostic> {
        let mut xyz = [0.0; 3];
        if let Some(2..=3) = self
            .plain(index)
            .and_then(|(b, s, c)| plain::numbers(b, s, c, &mut xyz))
        {
            return Ok(xyz);
        }
        let list = self.list(index, name)?;
        self.xyz_of(list, name)
    }

    /// Like [`Ent::xyz`] for `list`, an item of one of this instance's attributes.
    pub fn xyz_of(&self, list: List<'f>, name: &str) -> Result<[f64; 3], Diagnostic> {
        let mut out = [0.0; 3];
        let mut n = 0;
        for item in list.iter() {
            let x = self.number(item, name)?;
            if n == 3 {
                return Err(Diagnostic::error(
                    codes::BAD_ATTRIBUTE,
                    list.span(),
                    format!("{}: {name} should have 2 or 3 values", self.name()),
                ));
            }
            out[n] = x;
            n += 1;
        }
        if n < 2 {
            return Err(Diagnostic::error(
                codes::BAD_ATTRIBUTE,
                list.span(),
                format!("{}: {name} should have 2 or 3 values, has {n}", self.name()),
            ));
        }
        Ok(out)
    }

    /// The coordinate lists of a list attribute (an IfcCartesianPointList's CoordList), each
    /// as [`Ent::xyz`] gives it.
    pub fn coordinates(&self, index: usize, name: &str) -> Result<Vec<[f64; 3]>, Diagnostic> {
        // Room for a closed rectangle (five points), the commonest outline.
        let mut points = Vec::with_capacity(5);
        if let Some(()) = self
            .plain(index)
            .and_then(|(b, s, c)| plain::coordinates(b, s, c, &mut points))
        {
            return Ok(points);
        }
        points.clear();
        for item in self.list(index, name)?.iter() {
            let (value, span) = item.map_err(|e| syntax_error(&self.inst, e))?;
            let Value::List(xyz) = value else {
                return Err(Diagnostic::error(
                    codes::BAD_ATTRIBUTE,
                    span,
                    format!("{}: {name} should hold coordinate lists", self.name()),
                ));
            };
            points.push(self.xyz_of(xyz, name)?);
        }
        Ok(points)
    }

    /// The numbers of `list`, an item of one of this instance's attributes.
    pub fn numbers_of(&self, list: List<'f>, name: &str) -> Result<Vec<f64>, Diagnostic> {
        list.iter().map(|item| self.number(item, name)).collect()
    }

    /// One item of a list of numbers.
    fn number(&self, item: Result<(Value<'f>, Span), SyntaxError>, name: &str) -> Result<f64, Diagnostic> {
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
    }
}

/// The references of a list attribute ([`Ent::refs`]): read as they are iterated when the
/// list is plain, decoded up front otherwise.
pub enum Refs<'f> {
    Plain(plain::References<'f>),
    Decoded(std::vec::IntoIter<(u32, Span)>),
}

impl Iterator for Refs<'_> {
    type Item = (u32, Span);

    fn next(&mut self) -> Option<(u32, Span)> {
        match self {
            Refs::Plain(refs) => refs.next(),
            Refs::Decoded(refs) => refs.next(),
        }
    }
}

/// `IFCLOCALPLACEMENT` or `one of IFCA, IFCB`.
#[cold]
fn one_of(types: &[&str]) -> String {
    match types {
        [one] => one.to_string(),
        _ => format!("one of {}", types.join(", ")),
    }
}
