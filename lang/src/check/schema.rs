//! What the checker knows about the language, in one table: every section and field (its type,
//! unit, paper symbol, meaning, default, allowed range) and every enum value (its meaning and
//! the defaults it implies). The checker, the formatter, `asmc fmt --from-json`, the language
//! server's hover and completion and a model's prompt all read this table; adding a bond is
//! one entry in [`BOND`] (plus its variant in [`crate::asmrep::Bond`], whose serde name must be
//! the value's name — a test keeps the two in step).

use crate::asmrep::RulePath;
use crate::syntax::number::Rational;

/// The table's entries are statics: two are equal when they are the same entry.
macro_rules! identity_eq {
    ($($t:ty),*) => {$(
        impl PartialEq for $t {
            fn eq(&self, other: &Self) -> bool {
                std::ptr::eq(self, other)
            }
        }
        impl Eq for $t {}
    )*};
}
identity_eq!(FieldSpec, EnumSpec, EnumValue, SectionSpec);

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum SectionKind {
    Block,
    Pattern,
    Course,
    Layout,
    Edge,
    Gauge,
    Lintel,
    Sequence,
}

#[derive(Debug)]
pub struct SectionSpec {
    pub kind: SectionKind,
    pub name: &'static str,
    /// The dotted path of the section in the AsmRep JSON.
    pub json_path: RulePath,
    /// The section it is nested in; `None` for the top level.
    pub parent: Option<SectionKind>,
    /// Whether the rules must have it. Only top-level sections may be required; an optional
    /// one left out lowers with the defaults of its fields, as a nested section does.
    pub required: bool,
    /// Whether it may be written any number of times in its parent, in order: together one
    /// value, a list (a bond's courses), that an override replaces as a whole.
    pub repeated: bool,
    pub meaning: &'static str,
}

pub static SECTIONS: &[SectionSpec] = &[
    SectionSpec {
        kind: SectionKind::Block,
        name: "block",
        json_path: RulePath::Block,
        parent: None,
        required: true,
        repeated: false,
        meaning: "B: the unit laid — its size (l x w x h) and material",
    },
    SectionSpec {
        kind: SectionKind::Pattern,
        name: "pattern",
        json_path: RulePath::Pattern,
        parent: None,
        required: true,
        repeated: false,
        meaning: "P: the bond — its type, the course-to-course offset or its courses, and the joints",
    },
    SectionSpec {
        kind: SectionKind::Course,
        name: "course",
        json_path: RulePath::PatternCourses,
        parent: Some(SectionKind::Pattern),
        required: false,
        repeated: true,
        meaning: "one course of the bond, repeated in order from course 0 at the base: what it shows on the face, its shift, how it closes at a stopped end",
    },
    SectionSpec {
        kind: SectionKind::Layout,
        name: "layout",
        json_path: RulePath::Layout,
        parent: None,
        required: true,
        repeated: false,
        meaning: "L: the layout line the grid is set out from, the anchor on it, the edge policy and the gauge rod",
    },
    SectionSpec {
        kind: SectionKind::Edge,
        name: "edge",
        json_path: RulePath::LayoutEdge,
        parent: Some(SectionKind::Layout),
        required: false,
        repeated: false,
        meaning: "C_edge: what happens at the wall ends, jambs and piers — the shortest cut, the joint tolerance, the remainder absorbed, a pier too narrow to cut",
    },
    SectionSpec {
        kind: SectionKind::Gauge,
        name: "gauge",
        json_path: RulePath::LayoutGauge,
        parent: Some(SectionKind::Layout),
        required: false,
        repeated: false,
        meaning: "the gauge rod: how the course heights meet sills, heads and the wall's top — the bed-joint range, the levelling course, the tolerance, the top",
    },
    SectionSpec {
        kind: SectionKind::Lintel,
        name: "lintel",
        json_path: RulePath::Lintel,
        parent: None,
        required: false,
        repeated: false,
        meaning: "the lintels over the openings — their height in courses, bearing and material; may be left out for the defaults",
    },
    SectionSpec {
        kind: SectionKind::Sequence,
        name: "sequence",
        json_path: RulePath::Sequence,
        parent: None,
        required: false,
        repeated: false,
        meaning: "the laying order — the strategy (the paper's centre-out, leads first as a mason works, reach windows as a robot works), the robot's reach and how far leads run ahead; may be left out for centre-out",
    },
];

impl SectionKind {
    pub fn spec(self) -> &'static SectionSpec {
        SECTIONS
            .iter()
            .find(|s| s.kind == self)
            .expect("every kind has a spec")
    }

    pub fn name(self) -> &'static str {
        self.spec().name
    }

    pub fn from_name(name: &str) -> Option<SectionKind> {
        SECTIONS.iter().find(|s| s.name == name).map(|s| s.kind)
    }

    /// The sections that stand at the top level of the rules, in canonical order.
    pub fn top_level() -> impl Iterator<Item = SectionKind> {
        SECTIONS.iter().filter(|s| s.parent.is_none()).map(|s| s.kind)
    }

    /// The fields of this section, in canonical order.
    pub fn fields(self) -> impl Iterator<Item = &'static FieldSpec> {
        FIELDS.iter().filter(move |f| f.section == self)
    }

    pub fn field(self, name: &str) -> Option<&'static FieldSpec> {
        self.fields().find(|f| f.name == name)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldType {
    /// A length with its unit: `10 mm`, `7-5/8 in`.
    Length,
    /// A plain number, decimal or fraction: `0.5`, `1/2`.
    Ratio,
    /// A plain whole number: `2`.
    Count,
    /// Three lengths, `l x w x h`.
    Size,
    /// Two lengths, `min .. max`.
    LengthRange,
    /// Free text in quotes.
    Text,
    /// One of a fixed set of bare words.
    Enum(&'static EnumSpec),
    /// A named unit format, a `block` definition (`NF`, `std::formats::NF`).
    Format,
    /// A nested section, written `name { … }` or `name = definition`.
    Section(SectionKind),
}

impl FieldType {
    /// How a message names what is expected.
    pub fn expectation(self) -> String {
        match self {
            FieldType::Length => "a length with its unit, like `10 mm`".into(),
            FieldType::Ratio => "a ratio without unit, like `1/2` or `0.5`".into(),
            FieldType::Count => "a whole number without unit, like `2`".into(),
            FieldType::Size => "a size, like `240 mm x 115 mm x 71 mm`".into(),
            FieldType::LengthRange => "a range of lengths, like `8 mm .. 14 mm`".into(),
            FieldType::Text => "a text in quotes, like `\"clay brick\"`".into(),
            FieldType::Enum(e) => format!("one of {}", e.list()),
            FieldType::Format => "a unit format, like `NF` or `std::formats::NF`".into(),
            FieldType::Section(kind) => format!("a `{} {{ … }}` section or the name of one", kind.name()),
        }
    }
}

/// Values a field may take beyond its type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bounds {
    Any,
    /// ≥ 0 (joints, cuts, tolerances).
    NonNegative,
    /// > 0 (unit dimensions).
    Positive,
    /// In [0, 1) (the offset ratio α).
    UnitInterval,
    /// A whole number, 1 or more (a lintel's courses).
    WholeNumber,
}

/// A constant in the table, written as the `.asm` text would write it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Literal {
    /// Millimetres `num / den`.
    Length(i128, i128),
    Ratio(i128, i128),
    Count(u32),
    Enum(&'static str),
}

impl Literal {
    pub fn rational(self) -> Option<Rational> {
        match self {
            Literal::Length(n, d) | Literal::Ratio(n, d) => Rational::new(n, d),
            Literal::Count(n) => Some(Rational::integer(n.into())),
            Literal::Enum(_) => None,
        }
    }

    /// In `.asm` syntax: `10 mm`, `1/2`, `grid`.
    pub fn to_asm(self) -> String {
        match self {
            Literal::Length(n, d) => format!("{} mm", Rational::new(n, d).unwrap_or(Rational::ZERO)),
            Literal::Ratio(n, 1) => n.to_string(),
            Literal::Ratio(n, d) => format!("{n}/{d}"),
            Literal::Count(n) => n.to_string(),
            Literal::Enum(name) => name.to_string(),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DefaultRule {
    Required,
    /// Required unless the named sibling field is given (`unit` or `size`).
    RequiredUnless(&'static str),
    /// Optional; lowered as `null`.
    Null,
    Value(Literal),
    /// Implied by the value of the named enum field (see [`EnumValue::implies`]).
    FromEnum(&'static str),
    /// Computed from other fields when lowering.
    Computed(Computed),
    /// A nested section: each of its fields has its own default.
    Section,
}

impl DefaultRule {
    /// The default in words, for docs and hover.
    pub fn describe(self) -> String {
        match self {
            DefaultRule::Required => "required".into(),
            DefaultRule::RequiredUnless(other) => format!("required unless `{other}` is given"),
            DefaultRule::Null => "none".into(),
            DefaultRule::Value(v) => v.to_asm(),
            DefaultRule::FromEnum(field) => format!("set by `{field}`"),
            DefaultRule::Computed(how) => how.describe(),
            DefaultRule::Section => "the defaults of its fields".into(),
        }
    }
}

/// A default computed from other fields when lowering, with its constants: the lowering reads
/// them here, and docs and hover describe them from here.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Computed {
    /// This share of one of the unit's dimensions, and at least `at_least` if given
    /// (`min_cut`, `overlap`, `levelling_min`).
    ShareOfUnit {
        dimension: UnitDimension,
        share: Literal,
        at_least: Option<Literal>,
    },
    /// The pattern's `joint` field less `below` .. plus `above`, not below 0 mm (`joint_range`
    /// around the head joint, `bed_joint_range` around the bed joint).
    AroundJoint {
        joint: &'static str,
        below: Literal,
        above: Literal,
    },
    /// This, or less if the joint range lets the [`ABSORB_JOINTS`] joints nearest a wall end take
    /// less (`absorb`).
    CappedByJointRange(Literal),
    /// The pattern's joint of this name (`collar_joint`: the head joint).
    Joint(&'static str),
}

impl Computed {
    /// The value of a share of the unit for a unit of `size` (l x w x h); `None` for another
    /// rule, or on overflow.
    pub fn of_unit(self, [length, _, height]: [Rational; 3]) -> Option<Rational> {
        let Computed::ShareOfUnit {
            dimension,
            share,
            at_least,
        } = self
        else {
            return None;
        };
        let dimension = match dimension {
            UnitDimension::Length => length,
            UnitDimension::Height => height,
        };
        let share = dimension.checked_mul(share.rational()?)?;
        match at_least.and_then(Literal::rational) {
            Some(least) if share < least => Some(least),
            _ => Some(share),
        }
    }

    /// The rule in words, for docs and hover.
    pub fn describe(self) -> String {
        match self {
            Computed::ShareOfUnit {
                dimension,
                share,
                at_least,
            } => {
                let share = match share {
                    Literal::Ratio(1, 4) => "a quarter".to_string(),
                    Literal::Ratio(1, 3) => "a third".to_string(),
                    other => other.to_asm(),
                };
                let least = at_least.map_or(String::new(), |l| format!(", at least {}", l.to_asm()));
                format!("{share} of the unit {}{least}", dimension.name())
            }
            Computed::AroundJoint { joint, below, above } => format!(
                "{joint} - {} .. {joint} + {} (not below 0 mm)",
                below.to_asm(),
                above.to_asm()
            ),
            Computed::CappedByJointRange(most) => {
                format!("{}, or less if the joint range allows less", most.to_asm())
            }
            Computed::Joint(joint) => format!("the {}", joint.replace('_', " ")),
        }
    }
}

/// A dimension of the unit, that a computed default is a share of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnitDimension {
    /// l_u, along the wall.
    Length,
    /// h_u.
    Height,
}

impl UnitDimension {
    pub fn name(self) -> &'static str {
        match self {
            UnitDimension::Length => "length",
            UnitDimension::Height => "height",
        }
    }
}

/// EN 1996-1-1 §8.1.4.1: max(0.4 · h_u, 40 mm).
const EN_1996_OVERLAP: Computed = Computed::ShareOfUnit {
    dimension: UnitDimension::Height,
    share: Literal::Ratio(2, 5),
    at_least: Some(Literal::Length(40, 1)),
};

/// The least overlap that each building code asks (the first is `overlap`'s default), for
/// the field's documentation and the hint of a bond that cannot give it.
pub static OVERLAP_CODES: &[(&str, Computed)] = &[
    ("EN 1996-1-1", EN_1996_OVERLAP),
    (
        "DIN EN 1996/NA (Germany)",
        Computed::ShareOfUnit {
            dimension: UnitDimension::Height,
            share: Literal::Ratio(2, 5),
            at_least: Some(Literal::Length(45, 1)),
        },
    ),
    (
        "TMS 402",
        Computed::ShareOfUnit {
            dimension: UnitDimension::Length,
            share: Literal::Ratio(1, 4),
            at_least: None,
        },
    ),
];

#[derive(Debug)]
pub struct FieldSpec {
    pub section: SectionKind,
    pub name: &'static str,
    pub ty: FieldType,
    pub bounds: Bounds,
    pub default: DefaultRule,
    /// The dotted AsmRep JSON paths this field sets.
    pub json_paths: &'static [RulePath],
    /// The symbol of the paper's formalism (`α`, `j_h`), empty if none.
    pub symbol: &'static str,
    pub meaning: &'static str,
    /// Where a shop drawing gives this value, for a reader (or a model) of the drawing.
    pub drawn_as: &'static str,
}

impl FieldSpec {
    /// Whether the field may be written more than once: a repeated section (`course`).
    pub fn repeats(&self) -> bool {
        matches!(self.ty, FieldType::Section(kind) if kind.spec().repeated)
    }
}

#[derive(Debug)]
pub struct EnumSpec {
    pub name: &'static str,
    pub values: &'static [EnumValue],
}

impl EnumSpec {
    pub fn value(&'static self, name: &str) -> Option<&'static EnumValue> {
        self.values.iter().find(|v| v.name == name)
    }

    /// `a`, `b` or `c`.
    pub fn list(&self) -> String {
        words(self.values.iter().map(|v| format!("`{}`", v.name)), "or")
    }
}

/// `a`, `b` `conjunction` `c`: the names of a list in a sentence.
pub fn words(names: impl IntoIterator<Item = String>, conjunction: &str) -> String {
    let names: Vec<String> = names.into_iter().collect();
    match names.split_last() {
        Some((last, init)) if !init.is_empty() => format!("{} {conjunction} {last}", init.join(", ")),
        _ => names.join(""),
    }
}

#[derive(Debug)]
pub struct EnumValue {
    pub name: &'static str,
    pub meaning: &'static str,
    /// How a shop drawing shows this value: the convention a reader (or a model) looks for,
    /// and the one `asmc draw` follows.
    pub drawn_as: &'static str,
    /// Defaults this value sets for its section's fields when they are not written.
    pub implies: &'static [(&'static str, Literal)],
    /// Implied values that are not defaults but facts: writing another value contradicts it
    /// (a stack bond has offset 0).
    pub fixes: &'static [&'static str],
    /// Fields of its section that do not apply with this value, and why: writing one is a
    /// warning (a stack bond has no overlap).
    pub excludes: &'static [(&'static str, &'static str)],
    /// Values that are legal but almost certainly a slip (a running bond with offset 0).
    pub discourages: &'static [(&'static str, Literal, &'static str)],
}

/// Why a stretcher bond has no collar joint.
const ONE_LEAF: &str = "it is one leaf of stretchers, with no joint between leaves";

/// A bond laid by its courses (`course { … }` sections or a stdlib bond's): each course has its
/// own shift, so the offset is 0 and writing one says nothing.
const fn coursed(name: &'static str, meaning: &'static str, drawn_as: &'static str) -> EnumValue {
    EnumValue {
        name,
        meaning,
        drawn_as,
        implies: &[("offset", Literal::Ratio(0, 1))],
        fixes: &[],
        excludes: &[("offset", "each of its courses has its own shift")],
        discourages: &[],
    }
}

pub static BOND: EnumSpec = EnumSpec {
    name: "bond",
    values: &[
        EnumValue {
            name: "stack",
            meaning: "every course in the same phase: continuous vertical head joints (α = 0)",
            drawn_as: "head joints line up from course to course: continuous vertical joint lines run the full height; every course is drawn in the same phase",
            implies: &[("offset", Literal::Ratio(0, 1))],
            fixes: &["offset"],
            excludes: &[
                ("overlap", "its head joints line up from course to course by design"),
                ("collar_joint", ONE_LEAF),
            ],
            discourages: &[],
        },
        EnumValue {
            name: "running",
            meaning: "stretchers, each course shifted by α of a module (α = 1/2 unless given)",
            drawn_as: "head joints are staggered: each course is shifted against the one below, by half a unit for a half bond (joints of every second course line up), by a third or a quarter for third or quarter bond; the shift is the offset",
            implies: &[("offset", Literal::Ratio(1, 2))],
            fixes: &[],
            excludes: &[("collar_joint", ONE_LEAF)],
            discourages: &[(
                "offset",
                Literal::Ratio(0, 1),
                "a running bond with offset 0 lays every course in the same phase, which is a stack bond",
            )],
        },
        coursed(
            "header",
            "headers only: every course shows the ends of units laid across the wall, each course shifted by a quarter brick against the one below (its courses are those of `std::bonds::header`)",
            "only short header ends on the face, about half a unit long each; the head joints of every second course line up, the courses between are shifted by a quarter of a unit",
        ),
        coursed(
            "english",
            "English bond: courses of headers and courses of stretchers alternate; a header course starts with a queen closer after the quoin header (its courses are those of `std::bonds::english`)",
            "alternate courses of long stretchers and of short header ends; every header sits centred over a stretcher's joint or middle; next to the corner unit of each header course a narrow piece (a queen closer, a quarter unit on the face)",
        ),
        coursed(
            "english_cross",
            "English cross bond (St Andrew's): English bond whose stretcher courses are shifted by half a brick every second time, so the joints form crosses (its courses are those of `std::bonds::english_cross`)",
            "like English bond, alternate header and stretcher courses, but the stretcher courses alternate by half a unit: the head joints draw diagonal lines and cross shapes over four courses",
        ),
        coursed(
            "dutch",
            "Dutch bond: English cross bond whose stretcher courses start with a three-quarter bat at a stopped end, without queen closers (its courses are those of `std::bonds::dutch`)",
            "like English cross bond, alternate header and stretcher courses with a cross pattern, but the stretcher courses begin at a wall end or jamb with a three-quarter unit, and no narrow closers next to the corner headers",
        ),
        coursed(
            "flemish",
            "Flemish bond: headers and stretchers alternate in every course, each header centred over the stretcher below; a course closes with a queen closer after the quoin header, or a three-quarter bat (its courses are those of `std::bonds::flemish`)",
            "every course alternates one long stretcher and one short header end; each header sits centred over the stretcher of the course below, so the headers line up vertically every second course; narrow closers or three-quarter units next to the corners",
        ),
        coursed(
            "custom",
            "a bond of the rule file's own: its courses are given by `course { … }` sections in the pattern, course 0 first",
            "a bond of courses that is none of the named ones: each course of the repeating group read off the elevation (stretchers or headers, and its shift against the layout line)",
        ),
    ],
};

pub static ALIGN: EnumSpec = EnumSpec {
    name: "align",
    values: &[
        EnumValue {
            name: "wall_center",
            meaning: "the layout line is the wall's centre line (x_ref = L/2); the grid tiles both ways",
            drawn_as: "the layout line at the middle of the wall's length (the dimension chain along the bottom halves the length), with no opening or structure on it",
            implies: &[("mode", Literal::Enum("grid"))],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "opening_center",
            meaning: "the layout line is an opening's centre line (see `opening`); the grid tiles both ways",
            drawn_as: "the layout line through the middle of an opening (window or door): the chain along the bottom halves the opening's width",
            implies: &[("mode", Literal::Enum("grid"))],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "finish_face",
            meaning: "the layout line is the finish face of the structure the wall is laid against; the units run away from it",
            drawn_as: "the layout line on the face of the hatched structure (column, wall) the wall is laid against, or dimensioned from it; the units are set out from there",
            implies: &[("mode", Literal::Enum("linear"))],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
    ],
};

pub static ANCHOR: EnumSpec = EnumSpec {
    name: "anchor",
    values: &[
        EnumValue {
            name: "unit_center",
            meaning: "a unit's centre lies on the layout line",
            drawn_as: "the anchor mark at the foot of the layout line is a circle: the line runs through the middle of a unit",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "unit_edge",
            meaning: "a unit's end face lies on the layout line",
            drawn_as:
                "the anchor mark is a bracket opening towards the unit: the line runs along a unit's end face",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "joint_center",
            meaning: "the centre of a head joint lies on the layout line",
            drawn_as: "the anchor mark is two arrowheads meeting on the line: the line runs through the middle of a head joint",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
    ],
};

pub static MODE: EnumSpec = EnumSpec {
    name: "mode",
    values: &[
        EnumValue {
            name: "grid",
            meaning: "tile both ways from the layout line, clipped to the wall",
            drawn_as: "units are set out both ways from the layout line",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "linear",
            meaning: "tile in one direction, away from the layout line, clipped to the wall",
            drawn_as: "units are set out in one direction, away from the layout line",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
    ],
};

pub static NARROW_PIER: EnumSpec = EnumSpec {
    name: "narrow_pier",
    values: &[
        EnumValue {
            name: "fill",
            meaning: "filled in every course with one short cut piece, shorter than `min_cut`",
            drawn_as: "the narrow pier drawn full of short cut pieces",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "leave",
            meaning: "left empty for in-situ work (concrete, say), and the compiler says so",
            drawn_as: "the narrow pier drawn empty or hatched as in-situ work, with a note",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
    ],
};

pub static LEVELLING: EnumSpec = EnumSpec {
    name: "levelling",
    values: &[
        EnumValue {
            name: "base",
            meaning: "the levelling course is the lowest course of the stretch",
            drawn_as: "a course of units cut to height at the foot of the wall, or just over a sill or head line",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "top",
            meaning: "the levelling course is the highest course of the stretch, under the sill, head or top it meets",
            drawn_as: "a course of units cut to height just under a sill, a head or the wall's top",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
    ],
};

pub static TOP: EnumSpec = EnumSpec {
    name: "top",
    values: &[
        EnumValue {
            name: "closed",
            meaning: "the courses reach the wall's top",
            drawn_as: "the top course meets the top of the wall",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "open",
            meaning: "the space over the top course is left open (for a slab joint, say)",
            drawn_as: "a gap drawn over the top course, with a note (\"slab joint\")",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
    ],
};

pub static RAKE: EnumSpec = EnumSpec {
    name: "rake",
    values: &[
        EnumValue {
            name: "cut",
            meaning: "a unit the clipped top (a gable, a sloped top) crosses is cut to the slope, a raking cut; a piece keeping less than `min_cut` on its bed is left out",
            drawn_as: "units cut along the raking line of a gable or a sloped top",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "leave",
            meaning: "a unit the clipped top crosses is left out, the stretch under the slope reported as a gap (for a cast or cut-in-place verge)",
            drawn_as: "a stepped edge under the raking line, the triangles above the courses left empty",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
    ],
};

pub static JUNCTION: EnumSpec = EnumSpec {
    name: "junction",
    values: &[
        EnumValue {
            name: "bonded",
            meaning: "at a corner, tee or crossing of a building the walls take the shared square in turns, course by course (a quoin), where both walls' units, courses and levels allow; else butted",
            drawn_as: "units of the two walls interlocking at the corner or junction, alternate courses running through",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "butt",
            meaning: "the wall is butt-jointed to the walls it meets: it stops a head joint short of their face, tied with wall ties in the bed joints (or runs on, where it is the wall the other stops against)",
            drawn_as: "a straight vertical joint the full height where the wall meets another, wall ties marked in the bed joints",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
    ],
};

pub static STRATEGY: EnumSpec = EnumSpec {
    name: "strategy",
    values: &[
        EnumValue {
            name: "centre_out",
            meaning: "the paper's order: course by course from the base, each course from the layout line outwards",
            drawn_as: "not drawn: the order is the crew's or the robot's",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "leads_first",
            meaning: "as a mason works: the leads at the wall ends and jambs raised `lead` courses ahead, racked back, then the infill between them course by course",
            drawn_as: "not drawn: the order is the crew's or the robot's",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "reach_windows",
            meaning: "as a robot with a reach works: the wall in lifts, each swept window by window of `reach` from one base station, every window racked back so that no unit is laid before what carries it",
            drawn_as: "not drawn: the order is the crew's or the robot's",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
    ],
};

pub static COURSE_LAY: EnumSpec = EnumSpec {
    name: "lay",
    values: &[
        EnumValue {
            name: "stretcher",
            meaning: "stretchers on the face, laid along the wall; the rest of the thickness headers (as many as fit), then stretcher leaves",
            drawn_as: "a course of long units, their length along the wall",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "header",
            meaning: "headers on the face, laid across the wall, as many as fit end to end in the thickness, then stretcher leaves",
            drawn_as: "a course of short unit ends, about half a unit long each",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "flemish",
            meaning: "a stretcher and a header alternating along the course (Flemish bond): the header through the wall, the stretcher one in each leaf; the shift is of the pair's start",
            drawn_as: "a course of long units and short unit ends alternating",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
    ],
};

pub static CLOSER: EnumSpec = EnumSpec {
    name: "closer",
    values: &[
        EnumValue {
            name: "none",
            meaning: "the course runs to a stopped end as its pattern and the edge policy lay it",
            drawn_as: "no narrow piece near the corner unit of the course",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
        EnumValue {
            name: "queen_closer",
            meaning: "the cut that a quarter-brick shift leaves at a stopped end (a queen closer, (w_u − j_h) / 2 on the face) goes after the quoin header, not at the arris",
            drawn_as: "a narrow piece, a quarter unit on the face, next to the corner header of the course",
            implies: &[],
            fixes: &[],
            excludes: &[],
            discourages: &[],
        },
    ],
};

/// Every enum of the language, for tools that list them.
pub static ENUMS: &[&EnumSpec] = &[
    &BOND,
    &COURSE_LAY,
    &CLOSER,
    &ALIGN,
    &ANCHOR,
    &MODE,
    &NARROW_PIER,
    &LEVELLING,
    &TOP,
    &RAKE,
    &JUNCTION,
    &STRATEGY,
];

/// How many head joints at a wall end share the remainder that `absorb` lets them take: the
/// two nearest the end, as in the design's worked example (5 mm → 2.5 mm each). So `absorb`
/// may be at most `ABSORB_JOINTS × (joint_range.max − head_joint)`.
pub const ABSORB_JOINTS: i128 = 2;

pub static FIELDS: &[FieldSpec] = &[
    FieldSpec {
        section: SectionKind::Block,
        name: "unit",
        ty: FieldType::Format,
        bounds: Bounds::Any,
        default: DefaultRule::RequiredUnless("size"),
        json_paths: &[RulePath::BlockFormat, RulePath::BlockLength, RulePath::BlockWidth, RulePath::BlockHeight],
        symbol: "d_unit",
        meaning: "the unit format, by name (`NF`, `std::formats::DF`): its size, and the name kept in the AsmRep",
        drawn_as: "a format name in the notes or title block (\"NF\", \"DF\", \"2DF\")",
    },
    FieldSpec {
        section: SectionKind::Block,
        name: "size",
        ty: FieldType::Size,
        bounds: Bounds::Positive,
        default: DefaultRule::RequiredUnless("unit"),
        json_paths: &[RulePath::BlockLength, RulePath::BlockWidth, RulePath::BlockHeight],
        symbol: "d_unit",
        meaning: "the unit's actual dimensions: length along the wall x width across it x height",
        drawn_as: "dimension lines on one unit (its length and height) and the width in a note or section; \"240 x 115 x 71\"",
    },
    FieldSpec {
        section: SectionKind::Block,
        name: "material",
        ty: FieldType::Text,
        bounds: Bounds::Any,
        default: DefaultRule::Null,
        json_paths: &[RulePath::BlockMaterial],
        symbol: "id",
        meaning: "the material, as free text (`\"clay brick\"`)",
        drawn_as: "the material in the notes (\"clay brick\", \"calcium silicate\")",
    },
    FieldSpec {
        section: SectionKind::Pattern,
        name: "bond",
        ty: FieldType::Enum(&BOND),
        bounds: Bounds::Any,
        default: DefaultRule::Required,
        json_paths: &[RulePath::PatternBond],
        symbol: "τ",
        meaning: "the bond type",
        drawn_as: "the pattern of the head joints in the elevation, or the bond named in the notes",
    },
    FieldSpec {
        section: SectionKind::Pattern,
        name: "offset",
        ty: FieldType::Ratio,
        bounds: Bounds::UnitInterval,
        default: DefaultRule::FromEnum("bond"),
        json_paths: &[RulePath::PatternOffset],
        symbol: "α",
        meaning: "the row-wise offset ratio: course c is shifted by frac(c·α) of a module, in [0, 1)",
        drawn_as: "how far a course's head joints are shifted against the course below, as a share of a unit plus joint (half, third, quarter)",
    },
    FieldSpec {
        section: SectionKind::Pattern,
        name: "head_joint",
        ty: FieldType::Length,
        bounds: Bounds::NonNegative,
        default: DefaultRule::Value(Literal::Length(10, 1)),
        json_paths: &[RulePath::PatternHeadJoint],
        symbol: "j_h",
        meaning: "the nominal width of the vertical joints between the units of a course",
        drawn_as: "a callout or dimension at a vertical joint between two units",
    },
    FieldSpec {
        section: SectionKind::Pattern,
        name: "bed_joint",
        ty: FieldType::Length,
        bounds: Bounds::NonNegative,
        default: DefaultRule::Value(Literal::Length(12, 1)),
        json_paths: &[RulePath::PatternBedJoint],
        symbol: "j_b",
        meaning: "the thickness of the horizontal joints between courses",
        drawn_as: "a callout or dimension at a horizontal joint between two courses",
    },
    FieldSpec {
        section: SectionKind::Pattern,
        name: "overlap",
        ty: FieldType::Length,
        bounds: Bounds::NonNegative,
        default: DefaultRule::Computed(EN_1996_OVERLAP),
        json_paths: &[RulePath::PatternOverlap],
        symbol: "ü",
        meaning: "the least overlap of the units of adjacent courses, measured between the head-joint centres of one course and the next; the default is EN 1996-1-1's (§8.1.4.1), max(0.4 · h_u, 40 mm); for DIN EN 1996/NA (Germany) write max(0.4 · h_u, 45 mm), for TMS 402 a quarter of the unit length; not for a stack bond",
        drawn_as: "the note on the least overlap of the units (\"overlap min. 45 mm\", German \"Überbindemaß\")",
    },
    FieldSpec {
        section: SectionKind::Pattern,
        name: "collar_joint",
        ty: FieldType::Length,
        bounds: Bounds::NonNegative,
        default: DefaultRule::Computed(Computed::Joint("head_joint")),
        json_paths: &[RulePath::PatternCollarJoint],
        symbol: "j_c",
        meaning: "for a bond with courses: the joint between leaves, and between a header's end and the leaf behind it",
        drawn_as: "a callout or dimension at the vertical joint inside the wall's thickness, in a section or plan",
    },
    FieldSpec {
        section: SectionKind::Pattern,
        name: "course",
        ty: FieldType::Section(SectionKind::Course),
        bounds: Bounds::Any,
        default: DefaultRule::Section,
        json_paths: &[RulePath::PatternCourses],
        symbol: "",
        meaning: "one course of the bond, written once per course in order from course 0, the courses repeating up the wall; the first one in an override replaces every course of the base; for `custom` required, for the named bonds with headers those of their `std::bonds` definition unless written, for `stack` and `running` not allowed",
        drawn_as: "the courses of the bond's repeating group, read off the elevation from the bottom course up",
    },
    FieldSpec {
        section: SectionKind::Course,
        name: "lay",
        ty: FieldType::Enum(&COURSE_LAY),
        bounds: Bounds::Any,
        default: DefaultRule::Required,
        json_paths: &[RulePath::PatternCourses],
        symbol: "",
        meaning: "what the course shows on the wall's face",
        drawn_as: "the course in the elevation: long stretchers, or short header ends",
    },
    FieldSpec {
        section: SectionKind::Course,
        name: "shift",
        ty: FieldType::Ratio,
        bounds: Bounds::UnitInterval,
        default: DefaultRule::Value(Literal::Ratio(0, 1)),
        json_paths: &[RulePath::PatternCourses],
        symbol: "",
        meaning: "the course's shift against the layout line's anchor, as a share of the module l_u + j_h, in [0, 1)",
        drawn_as: "how far the course's head joints are shifted against the layout line, as a share of a unit plus joint (none, a quarter, a half, three quarters)",
    },
    FieldSpec {
        section: SectionKind::Course,
        name: "closer",
        ty: FieldType::Enum(&CLOSER),
        bounds: Bounds::Any,
        default: DefaultRule::Value(Literal::Enum("none")),
        json_paths: &[RulePath::PatternCourses],
        symbol: "",
        meaning: "how the course closes at a stopped end (a wall end, a jamb)",
        drawn_as: "the pieces next to the corner unit of the course: a narrow closer, or none",
    },
    FieldSpec {
        section: SectionKind::Layout,
        name: "align",
        ty: FieldType::Enum(&ALIGN),
        bounds: Bounds::Any,
        default: DefaultRule::Required,
        json_paths: &[RulePath::LayoutAlign],
        symbol: "λ_align",
        meaning: "the layout line the grid is set out from",
        drawn_as: "the layout line: a dash-dot line across the courses with a circled tag (\"LL\"), and where it is",
    },
    FieldSpec {
        section: SectionKind::Layout,
        name: "opening",
        ty: FieldType::Text,
        bounds: Bounds::Any,
        default: DefaultRule::Null,
        json_paths: &[RulePath::LayoutOpening],
        symbol: "",
        meaning: "for `opening_center`: the opening (IFC GlobalId or name) whose centre line is used; the first opening along the wall if not given",
        drawn_as: "the opening's mark or name, when the wall has several openings",
    },
    FieldSpec {
        section: SectionKind::Layout,
        name: "anchor",
        ty: FieldType::Enum(&ANCHOR),
        bounds: Bounds::Any,
        default: DefaultRule::Required,
        json_paths: &[RulePath::LayoutAnchor],
        symbol: "λ_anchor",
        meaning: "which feature of a unit or joint lies on the layout line",
        drawn_as: "the anchor mark at the foot of the layout line, on the bottom course",
    },
    FieldSpec {
        section: SectionKind::Layout,
        name: "mode",
        ty: FieldType::Enum(&MODE),
        bounds: Bounds::Any,
        default: DefaultRule::FromEnum("align"),
        json_paths: &[RulePath::LayoutMode],
        symbol: "",
        meaning: "how the grid is tiled from the layout line",
        drawn_as: "whether the units are set out both ways from the layout line or one way from it (a note, or implied by the layout line)",
    },
    FieldSpec {
        section: SectionKind::Layout,
        name: "shift",
        ty: FieldType::Length,
        bounds: Bounds::Any,
        default: DefaultRule::Value(Literal::Length(0, 1)),
        json_paths: &[RulePath::LayoutShift],
        symbol: "δ",
        meaning: "moves the layout line along the wall (for `finish_face`, positive is away from the face): finish thickness or a design shift",
        drawn_as: "a dimension between the layout line and the face or line it is set out from (in the chain along the bottom)",
    },
    FieldSpec {
        section: SectionKind::Layout,
        name: "junction",
        ty: FieldType::Enum(&JUNCTION),
        bounds: Bounds::Any,
        default: DefaultRule::Value(Literal::Enum("bonded")),
        json_paths: &[RulePath::LayoutJunction],
        symbol: "",
        meaning: "how the wall meets the walls of a building it joins (`asmc build`): bonded where the units allow, or butt-jointed with wall ties; a junction is butted when either wall's rules say `butt`",
        drawn_as: "at corners and junctions in the plan: interlocking courses (bonded) or a straight joint with wall ties (butt)",
    },
    FieldSpec {
        section: SectionKind::Layout,
        name: "edge",
        ty: FieldType::Section(SectionKind::Edge),
        bounds: Bounds::Any,
        default: DefaultRule::Section,
        json_paths: &[RulePath::LayoutEdge],
        symbol: "C_edge",
        meaning: "the edge policy at the wall ends",
        drawn_as: "the edge-policy notes at the wall ends",
    },
    FieldSpec {
        section: SectionKind::Layout,
        name: "gauge",
        ty: FieldType::Section(SectionKind::Gauge),
        bounds: Bounds::Any,
        default: DefaultRule::Section,
        json_paths: &[RulePath::LayoutGauge],
        symbol: "",
        meaning: "the gauge rod: how the course heights meet sills, heads and the wall's top",
        drawn_as: "the gauge rod (the course heights chained up the wall) and its notes",
    },
    FieldSpec {
        section: SectionKind::Edge,
        name: "min_cut",
        ty: FieldType::Length,
        bounds: Bounds::NonNegative,
        default: DefaultRule::Computed(Computed::ShareOfUnit {
            dimension: UnitDimension::Length,
            share: Literal::Ratio(1, 4),
            at_least: None,
        }),
        json_paths: &[RulePath::LayoutEdgeMinCut],
        symbol: "s_min",
        meaning: "no cut unit is shorter than this",
        drawn_as: "the note on the shortest cut piece (\"min. cut 60 mm\")",
    },
    FieldSpec {
        section: SectionKind::Edge,
        name: "joint_range",
        ty: FieldType::LengthRange,
        bounds: Bounds::NonNegative,
        default: DefaultRule::Computed(Computed::AroundJoint {
            joint: "head_joint",
            below: Literal::Length(2, 1),
            above: Literal::Length(4, 1),
        }),
        json_paths: &[RulePath::LayoutEdgeJointRange],
        symbol: "J_range",
        meaning: "every head joint stays inside this range, also where remainders are absorbed",
        drawn_as: "the note on the head-joint tolerance (\"joints 8–14 mm\")",
    },
    FieldSpec {
        section: SectionKind::Edge,
        name: "absorb",
        ty: FieldType::Length,
        bounds: Bounds::NonNegative,
        default: DefaultRule::Computed(Computed::CappedByJointRange(Literal::Length(5, 1))),
        json_paths: &[RulePath::LayoutEdgeAbsorb],
        symbol: "ε_adj",
        meaning: "a remainder at a wall end up to this is absorbed by widening the two nearest head joints",
        drawn_as: "the note on how much a wall end's remainder may be taken up in the joints",
    },
    FieldSpec {
        section: SectionKind::Edge,
        name: "narrow_pier",
        ty: FieldType::Enum(&NARROW_PIER),
        bounds: Bounds::Any,
        default: DefaultRule::Value(Literal::Enum("fill")),
        json_paths: &[RulePath::LayoutEdgeNarrowPier],
        symbol: "",
        meaning: "what is done with a pier (between openings, or between an opening and a wall end or reference face) narrower than `min_cut`",
        drawn_as: "how a pier too narrow for a cut is drawn: full of short cuts, or left for in-situ work",
    },
    FieldSpec {
        section: SectionKind::Gauge,
        name: "bed_joint_range",
        ty: FieldType::LengthRange,
        bounds: Bounds::NonNegative,
        default: DefaultRule::Computed(Computed::AroundJoint {
            joint: "bed_joint",
            below: Literal::Length(2, 1),
            above: Literal::Length(4, 1),
        }),
        json_paths: &[RulePath::LayoutGaugeBedJointRange],
        symbol: "",
        meaning: "every bed joint stays inside this range, also where the courses are spread to meet a sill, a head or the top",
        drawn_as: "the note on the bed-joint tolerance (\"bed joints 10–16 mm\")",
    },
    FieldSpec {
        section: SectionKind::Gauge,
        name: "levelling",
        ty: FieldType::Enum(&LEVELLING),
        bounds: Bounds::Any,
        default: DefaultRule::Value(Literal::Enum("base")),
        json_paths: &[RulePath::LayoutGaugeLevelling],
        symbol: "",
        meaning: "where in a stretch of courses a levelling course (units cut to height) goes when spreading the bed joints cannot make the courses meet a sill, a head or the top",
        drawn_as: "where the course of units cut to height is drawn",
    },
    FieldSpec {
        section: SectionKind::Gauge,
        name: "levelling_min",
        ty: FieldType::Length,
        bounds: Bounds::NonNegative,
        default: DefaultRule::Computed(Computed::ShareOfUnit {
            dimension: UnitDimension::Height,
            share: Literal::Ratio(1, 3),
            at_least: None,
        }),
        json_paths: &[RulePath::LayoutGaugeLevellingMin],
        symbol: "",
        meaning: "no levelling course is lower than this",
        drawn_as: "the note on the lowest levelling course (\"levelling course min. 25 mm\")",
    },
    FieldSpec {
        section: SectionKind::Gauge,
        name: "tolerance",
        ty: FieldType::Length,
        bounds: Bounds::NonNegative,
        default: DefaultRule::Value(Literal::Length(3, 1)),
        json_paths: &[RulePath::LayoutGaugeTolerance],
        symbol: "",
        meaning: "an opening's sill or head this close to a course line counts as on it",
        drawn_as: "the note on how far a sill or head may be off a course line",
    },
    FieldSpec {
        section: SectionKind::Gauge,
        name: "top",
        ty: FieldType::Enum(&TOP),
        bounds: Bounds::Any,
        default: DefaultRule::Value(Literal::Enum("closed")),
        json_paths: &[RulePath::LayoutGaugeTop],
        symbol: "",
        meaning: "whether the courses reach the wall's top or leave the space over the top course open",
        drawn_as: "the top of the wall: courses up to it, or a gap over the top course with a note",
    },
    FieldSpec {
        section: SectionKind::Gauge,
        name: "rake",
        ty: FieldType::Enum(&RAKE),
        bounds: Bounds::Any,
        default: DefaultRule::Value(Literal::Enum("cut")),
        json_paths: &[RulePath::LayoutGaugeRake],
        symbol: "",
        meaning: "what is done with the units a clipped top (a gable, a sloped top) crosses: cut to the slope, or left out",
        drawn_as: "the units under a raking line: cut along it, or stepped with the triangles left empty",
    },
    FieldSpec {
        section: SectionKind::Lintel,
        name: "courses",
        ty: FieldType::Count,
        bounds: Bounds::WholeNumber,
        default: DefaultRule::Value(Literal::Count(1)),
        json_paths: &[RulePath::LintelCourses],
        symbol: "",
        meaning: "the lintel's height in courses: it takes the place of this many courses over an opening",
        drawn_as: "the lintel drawn over an opening, one course high or more (\"lintel 2 courses\")",
    },
    FieldSpec {
        section: SectionKind::Lintel,
        name: "bearing",
        ty: FieldType::Length,
        bounds: Bounds::NonNegative,
        default: DefaultRule::Value(Literal::Length(100, 1)),
        json_paths: &[RulePath::LintelBearing],
        symbol: "",
        meaning: "how far a lintel reaches past each jamb onto the masonry",
        drawn_as: "a dimension of the lintel's end past the jamb (\"bearing 100 mm\")",
    },
    FieldSpec {
        section: SectionKind::Lintel,
        name: "material",
        ty: FieldType::Text,
        bounds: Bounds::Any,
        default: DefaultRule::Null,
        json_paths: &[RulePath::LintelMaterial],
        symbol: "",
        meaning: "the lintel's material, as free text (`\"precast concrete\"`)",
        drawn_as: "the lintel's material in the notes",
    },
    FieldSpec {
        section: SectionKind::Sequence,
        name: "strategy",
        ty: FieldType::Enum(&STRATEGY),
        bounds: Bounds::Any,
        default: DefaultRule::Value(Literal::Enum("centre_out")),
        json_paths: &[RulePath::SequenceStrategy],
        symbol: "",
        meaning: "the order the units are laid in; every strategy lays the same units and none before what carries it",
        drawn_as: "not drawn: the laying order is the robot's, not the wall's",
    },
    FieldSpec {
        section: SectionKind::Sequence,
        name: "reach",
        ty: FieldType::Length,
        bounds: Bounds::Positive,
        default: DefaultRule::Value(Literal::Length(1200, 1)),
        json_paths: &[RulePath::SequenceReach],
        symbol: "",
        meaning: "how far along the wall the robot lays from one base station (`reach_windows`)",
        drawn_as: "not drawn: it is the robot's",
    },
    FieldSpec {
        section: SectionKind::Sequence,
        name: "lead",
        ty: FieldType::Count,
        bounds: Bounds::WholeNumber,
        default: DefaultRule::Value(Literal::Count(5)),
        json_paths: &[RulePath::SequenceLead],
        symbol: "",
        meaning: "how many courses one part of the wall is raised ahead of the rest: a lead at a wall end or a jamb (`leads_first`), a robot's window (`reach_windows`)",
        drawn_as: "not drawn: it is the crew's",
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_enum_value_is_a_variant_of_the_asmrep() {
        for value in BOND.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::Bond>(json).is_ok(),
                "{}",
                value.name
            );
        }
        for value in ALIGN.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::Align>(json).is_ok(),
                "{}",
                value.name
            );
        }
        for value in COURSE_LAY.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::CourseLay>(json).is_ok(),
                "{}",
                value.name
            );
        }
        for value in CLOSER.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::Closer>(json).is_ok(),
                "{}",
                value.name
            );
        }
        for value in ANCHOR.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::Anchor>(json).is_ok(),
                "{}",
                value.name
            );
        }
        for value in MODE.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::Mode>(json).is_ok(),
                "{}",
                value.name
            );
        }
        for value in NARROW_PIER.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::NarrowPier>(json).is_ok(),
                "{}",
                value.name
            );
        }
        for value in LEVELLING.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::Levelling>(json).is_ok(),
                "{}",
                value.name
            );
        }
        for value in TOP.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::Top>(json).is_ok(),
                "{}",
                value.name
            );
        }
        for value in RAKE.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::Rake>(json).is_ok(),
                "{}",
                value.name
            );
        }
        for value in JUNCTION.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::JunctionRule>(json).is_ok(),
                "{}",
                value.name
            );
        }
        for value in STRATEGY.values {
            let json = serde_json::Value::String(value.name.into());
            assert!(
                serde_json::from_value::<crate::asmrep::Strategy>(json).is_ok(),
                "{}",
                value.name
            );
        }
    }

    #[test]
    fn every_asmrep_variant_has_a_table_entry() {
        let schema = crate::asmrep::json_schema();
        let defs = &schema["$defs"];
        for (name, spec) in [
            ("Bond", &BOND),
            ("CourseLay", &COURSE_LAY),
            ("Closer", &CLOSER),
            ("Align", &ALIGN),
            ("Anchor", &ANCHOR),
            ("Mode", &MODE),
            ("NarrowPier", &NARROW_PIER),
            ("Levelling", &LEVELLING),
            ("Top", &TOP),
            ("Rake", &RAKE),
            ("JunctionRule", &JUNCTION),
            ("Strategy", &STRATEGY),
        ] {
            let variants = collect_enum(&defs[name]);
            let mut table: Vec<String> = spec.values.iter().map(|v| v.name.to_string()).collect();
            table.sort();
            assert_eq!(variants, table, "{name}");
        }
    }

    fn collect_enum(schema: &serde_json::Value) -> Vec<String> {
        let mut out = Vec::new();
        if let Some(values) = schema["enum"].as_array() {
            out.extend(values.iter().filter_map(|v| v.as_str().map(String::from)));
        }
        if let Some(one_of) = schema["oneOf"].as_array() {
            for alt in one_of {
                out.extend(collect_enum(alt));
                if let Some(c) = alt["const"].as_str() {
                    out.push(c.into());
                }
            }
        }
        out.sort();
        out
    }

    /// The AsmRep's `format` is its header, not a rule; every other path is a section's or a
    /// field's, so a compiler diagnostic about any of them can point at the rule.
    #[test]
    fn every_rule_path_but_the_format_is_in_the_table() {
        for &path in RulePath::ALL {
            let in_table = SECTIONS.iter().any(|s| s.json_path == path)
                || FIELDS.iter().any(|f| f.json_paths.contains(&path));
            assert_eq!(in_table, path != RulePath::Format, "{path}");
        }
    }

    /// `overlap` documents the value each code asks; the hint of E0310 computes them from
    /// [`OVERLAP_CODES`].
    #[test]
    fn the_overlap_names_every_code() {
        let overlap = SectionKind::Pattern.field("overlap").unwrap();
        assert_eq!(overlap.default, DefaultRule::Computed(OVERLAP_CODES[0].1));
        for (code, _) in OVERLAP_CODES {
            assert!(overlap.meaning.contains(code), "{code}");
        }
    }

    #[test]
    fn only_top_level_sections_are_required_and_nested_ones_are_fields() {
        for section in SECTIONS {
            assert!(!section.required || section.parent.is_none(), "{}", section.name);
            if let Some(parent) = section.parent {
                let field = parent.fields().find(|f| f.ty == FieldType::Section(section.kind));
                assert!(field.is_some_and(|f| f.name == section.name), "{}", section.name);
            }
        }
    }

    /// A repeated section is a list inside its parent: never at the top level, never required.
    #[test]
    fn only_nested_optional_sections_repeat() {
        for section in SECTIONS.iter().filter(|s| s.repeated) {
            assert!(section.parent.is_some() && !section.required, "{}", section.name);
        }
        let repeated: Vec<&str> = FIELDS.iter().filter(|f| f.repeats()).map(|f| f.name).collect();
        assert_eq!(repeated, ["course"]);
    }

    #[test]
    fn implied_and_excluded_fields_exist_in_their_section() {
        for field in FIELDS {
            if let FieldType::Enum(spec) = field.ty {
                for value in spec.values {
                    let excluded = value.excludes.iter().map(|(name, _)| name);
                    for name in value.implies.iter().map(|(name, _)| name).chain(excluded) {
                        assert!(
                            field.section.field(name).is_some(),
                            "{} implies or excludes {name}",
                            value.name
                        );
                    }
                }
            }
        }
    }
}
