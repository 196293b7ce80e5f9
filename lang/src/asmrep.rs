//! The lowered rules, the AsmRep `S = (B, P, L)` of the paper (§3.2), with the lintels.
//!
//! A plain serde struct in millimetres with every default made explicit, so that the compiler
//! never has to know which values were written and which were implied. Its JSON form is the
//! exchange format for tools and structured-output models (`asmc check --emit asmrep`,
//! `asmc fmt --from-json`, `asmc schema asmrep`).

use crate::diagnostic::Span;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The AsmRep JSON format tag.
pub const ASMREP_FORMAT: &str = "asmrep/1";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AsmRep {
    /// Always `"asmrep/1"`.
    pub format: String,
    /// Unit of every length in this document; always `"mm"`.
    pub length_unit: LengthUnit,
    pub block: Block,
    pub pattern: Pattern,
    pub layout: Layout,
    pub lintel: Lintel,
    /// The laying order. Rules written before it existed lower to its defaults (the paper's
    /// centre-out order), so their JSON stays valid.
    #[serde(default)]
    pub sequence: Sequence,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub enum LengthUnit {
    #[serde(rename = "mm")]
    Millimetre,
}

/// B = (d_unit, id): the unit laid, by its nominal dimensions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Block {
    /// The stdlib format the size came from (`"NF"`), if any; informative only.
    pub format: Option<String>,
    /// l_u: length along the wall, mm.
    pub length: f64,
    /// w_u: width across the wall, mm.
    pub width: f64,
    /// h_u: height, mm.
    pub height: f64,
    /// Material id, free text (`"clay brick"`).
    pub material: Option<String>,
}

/// P = (τ, α, d_joint): the bond.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Pattern {
    pub bond: Bond,
    /// α ∈ [0, 1): course c is shifted by frac(c·α)·m_x.
    pub offset: f64,
    /// j_h, mm.
    pub head_joint: f64,
    /// j_b, mm.
    pub bed_joint: f64,
    /// ü, mm: the least overlap of the units of adjacent courses, between the head-joint
    /// centres of one course and the next (not for a stack bond).
    pub overlap: f64,
    /// The bond's courses, repeating from course 0 up: what each lays on its face, how it is
    /// shifted, how it closes at stopped ends. Empty for a stretcher or stack bond, whose
    /// courses are all stretchers shifted by `offset`: one leaf, as before courses were data.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub courses: Vec<Course>,
    /// j_c, mm: the joint between leaves (and between a header's end and a leaf behind it).
    /// Set whenever `courses` is; `null` for a one-leaf bond.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collar_joint: Option<f64>,
}

/// One course of a bond with headers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Course {
    /// What the course shows on the wall's face.
    pub lay: CourseLay,
    /// In [0, 1): the course is shifted by this share of the module m_x = l_u + j_h (of a
    /// brick) against the layout line's anchor.
    pub shift: f64,
    /// How the course closes at a stopped end (a wall end, a jamb, a lintel).
    pub closer: Closer,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CourseLay {
    /// Stretchers on the face, the rest of the thickness headers (as many as fit), then
    /// stretcher leaves.
    Stretcher,
    /// Headers on the face, as many as fit end to end in the thickness, then stretcher leaves.
    Header,
    /// Headers and stretchers alternating along the course (Flemish bond): each header through
    /// the wall, each stretcher one in each leaf.
    Flemish,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Closer {
    /// The course runs to the stopped end as its pattern and the edge policy lay it.
    None,
    /// A header course: the cut a quarter-brick shift leaves at a stopped end (a queen closer,
    /// (w_u − j_h) / 2 on the face) goes after the quoin header, not at the arris.
    QueenCloser,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Bond {
    /// Every course in the same phase (α = 0): continuous vertical head joints.
    Stack,
    /// Stretchers, each course shifted by α of a module.
    Running,
    /// Headers in every course, each course shifted by a quarter brick.
    Header,
    /// Header and stretcher courses alternating, a queen closer after each quoin header.
    English,
    /// English bond with every second stretcher course shifted by half a brick (St Andrew's).
    EnglishCross,
    /// English cross bond whose stretcher courses start with a three-quarter bat.
    Dutch,
    /// Headers and stretchers alternating in every course, each header centred over the
    /// stretcher below.
    Flemish,
    /// A bond whose courses the rule file gives.
    Custom,
}

impl Bond {
    /// Whether the courses are all stretchers of one leaf, shifted by the offset α (the two
    /// bonds the paper knows), rather than the bond's `courses`.
    pub fn is_stretcher_only(self) -> bool {
        matches!(self, Bond::Stack | Bond::Running)
    }

    /// Its name in the rule file and the JSON form: `english_cross`.
    pub fn name(self) -> &'static str {
        match self {
            Bond::Stack => "stack",
            Bond::Running => "running",
            Bond::Header => "header",
            Bond::English => "english",
            Bond::EnglishCross => "english_cross",
            Bond::Dutch => "dutch",
            Bond::Flemish => "flemish",
            Bond::Custom => "custom",
        }
    }

    /// In a drawing's notes: `English cross bond`.
    pub fn words(self) -> &'static str {
        match self {
            Bond::Stack => "stack bond",
            Bond::Running => "running bond",
            Bond::Header => "header bond",
            Bond::English => "English bond",
            Bond::EnglishCross => "English cross bond",
            Bond::Dutch => "Dutch bond",
            Bond::Flemish => "Flemish bond",
            Bond::Custom => "bond as its courses give",
        }
    }

    /// Whether adjacent courses keep the overlap ü: every bond but stack bond, whose continuous
    /// joints are its design.
    pub fn keeps_overlap(self) -> bool {
        self != Bond::Stack
    }
}

/// L = (λ_align, λ_anchor, δ, C_edge): where the grid is referenced and how ends are treated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Layout {
    pub align: Align,
    /// For `opening_center`: the opening (IFC GlobalId or name) whose centre line is used;
    /// `null` means the first opening along the wall.
    pub opening: Option<String>,
    pub anchor: Anchor,
    /// Grid (tile both ways from x_ref) or linear (tile away from x_ref in one direction).
    /// Defaults to grid for centre lines and linear for `finish_face`.
    pub mode: Mode,
    /// δ, mm: added to x_ref (for `finish_face`, positive moves away from the face into the wall).
    pub shift: f64,
    pub edge: Edge,
    pub gauge: Gauge,
    /// How the wall meets the walls of a building it joins; written only when it is not
    /// `bonded`, read as `bonded` from rules written before it.
    #[serde(default, skip_serializing_if = "JunctionRule::is_bonded")]
    pub junction: JunctionRule,
}

#[derive(
    Debug, Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum JunctionRule {
    /// Bonded (the walls take the shared square in turns) where the walls' units and levels
    /// allow, else butted.
    #[default]
    Bonded,
    /// Butted: the wall stops a joint short of the wall it meets, tied with wall ties (or runs
    /// on, where it is the through wall).
    Butt,
}

impl JunctionRule {
    pub fn is_bonded(&self) -> bool {
        *self == JunctionRule::Bonded
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Align {
    /// x_ref = L/2.
    WallCenter,
    /// x_ref = the centre of an opening.
    OpeningCenter,
    /// x_ref = the face of the reference structure (ElemRep R), projected on the wall axis.
    FinishFace,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Anchor {
    /// A unit's centre lies on x_ref.
    UnitCenter,
    /// A unit's end face lies on x_ref.
    UnitEdge,
    /// A head joint's centre lies on x_ref.
    JointCenter,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    Grid,
    Linear,
}

/// C_edge = (s_min, J_range, ε_adj).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Edge {
    /// s_min, mm: no cut unit is shorter.
    pub min_cut: f64,
    /// J_range, mm: every head joint stays inside it.
    pub joint_range: LengthRange,
    /// ε_adj, mm: remainders up to this are absorbed by widening head joints.
    pub absorb: f64,
    /// What is done with a pier narrower than `min_cut`.
    pub narrow_pier: NarrowPier,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum NarrowPier {
    /// Filled with one short cut piece in each course.
    Fill,
    /// Left empty for in-situ work.
    Leave,
}

/// The gauge rod: how the course heights meet sills, heads and the wall's top.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Gauge {
    /// mm: every bed joint stays inside it where the courses are spread.
    pub bed_joint_range: LengthRange,
    /// Where a levelling course (units cut to height) goes in a stretch of courses.
    pub levelling: Levelling,
    /// mm: no levelling course is lower.
    pub levelling_min: f64,
    /// mm: a sill or head this close to a course line counts as on it.
    pub tolerance: f64,
    pub top: Top,
    /// What is done with a unit a clipped top (a gable, a sloped top) crosses; written only
    /// when it is not `cut`, read as `cut` from rules written before it.
    #[serde(default, skip_serializing_if = "Rake::is_cut")]
    pub rake: Rake,
}

#[derive(
    Debug, Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Rake {
    /// Cut to the slope (a raking cut), unless too little of it is left.
    #[default]
    Cut,
    /// Left out, the stretch under the slope reported as a gap.
    Leave,
}

impl Rake {
    pub fn is_cut(&self) -> bool {
        *self == Rake::Cut
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Levelling {
    /// At the bottom of the stretch.
    Base,
    /// At the top of the stretch.
    Top,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Top {
    /// The courses reach the wall's top.
    Closed,
    /// The space over the top course is left open (a slab joint).
    Open,
}

/// The lintels laid over the openings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Lintel {
    /// The lintel's height in courses, ≥ 1.
    pub courses: u32,
    /// mm: how far a lintel reaches past each jamb onto the masonry.
    pub bearing: f64,
    /// Material id, free text (`"precast concrete"`).
    pub material: Option<String>,
}

/// The order the units are laid in: every strategy lays the same units, never one before what
/// carries it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Sequence {
    pub strategy: Strategy,
    /// mm: how far along the wall the robot lays from one base station (`reach_windows`).
    pub reach: f64,
    /// How many courses one part of the wall is raised ahead of the rest: a lead at an end or
    /// a jamb (`leads_first`), a robot's window (`reach_windows`).
    pub lead: u32,
}

impl Default for Sequence {
    fn default() -> Self {
        Sequence {
            strategy: Strategy::CentreOut,
            reach: 1200.0,
            lead: 5,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Strategy {
    /// The paper's order: course by course from the base, each course from the layout line
    /// outwards.
    CentreOut,
    /// As a mason works: the leads at the ends and jambs raised `lead` courses ahead, then the
    /// infill between them course by course.
    LeadsFirst,
    /// As a robot on a track or a mobile base works: the wall in lifts, each swept window by
    /// window of `reach`, every window racked back so nothing is laid before what carries it.
    ReachWindows,
}

impl Strategy {
    /// As the rules and the spec write it.
    pub fn name(self) -> &'static str {
        match self {
            Strategy::CentreOut => "centre_out",
            Strategy::LeadsFirst => "leads_first",
            Strategy::ReachWindows => "reach_windows",
        }
    }
}

/// A closed range `min ..= max` of lengths in mm.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LengthRange {
    pub min: f64,
    pub max: f64,
}

impl Block {
    /// Horizontal module m_x = l_u + j_h.
    pub fn module_x(&self, pattern: &Pattern) -> f64 {
        self.length + pattern.head_joint
    }

    /// Vertical module m_z = h_u + j_b.
    pub fn module_z(&self, pattern: &Pattern) -> f64 {
        self.height + pattern.bed_joint
    }
}

/// The JSON Schema of the AsmRep JSON form, as `asmc schema asmrep` prints it.
pub fn json_schema() -> serde_json::Value {
    serde_json::to_value(schemars::schema_for!(AsmRep)).expect("a schema is plain JSON")
}

/// Each value of the AsmRep a rule sets, with its dotted path in the JSON form and the path it
/// is nested in.
macro_rules! rule_paths {
    ($($path:ident = $text:literal $(in $parent:ident)?,)*) => {
        /// A value (or section) of the AsmRep by its place in the JSON form: what
        /// [`RuleSpans`] is keyed by, so a lookup names a path that exists.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub enum RulePath {
            $(#[doc = concat!("`", $text, "`")] $path,)*
        }

        impl RulePath {
            pub const ALL: &[RulePath] = &[$(RulePath::$path),*];

            /// The dotted JSON path: `"layout.edge.min_cut"`.
            pub const fn as_str(self) -> &'static str {
                match self {
                    $(RulePath::$path => $text,)*
                }
            }

            /// The section it is in; `None` at the top level.
            pub const fn parent(self) -> Option<RulePath> {
                match self {
                    $(RulePath::$path => rule_paths!(@parent $($parent)?),)*
                }
            }
        }
    };
    (@parent) => { None };
    (@parent $parent:ident) => { Some(RulePath::$parent) };
}

rule_paths! {
    Format = "format",
    Block = "block",
    BlockFormat = "block.format" in Block,
    BlockLength = "block.length" in Block,
    BlockWidth = "block.width" in Block,
    BlockHeight = "block.height" in Block,
    BlockMaterial = "block.material" in Block,
    Pattern = "pattern",
    PatternBond = "pattern.bond" in Pattern,
    PatternOffset = "pattern.offset" in Pattern,
    PatternHeadJoint = "pattern.head_joint" in Pattern,
    PatternBedJoint = "pattern.bed_joint" in Pattern,
    PatternOverlap = "pattern.overlap" in Pattern,
    PatternCourses = "pattern.courses" in Pattern,
    PatternCollarJoint = "pattern.collar_joint" in Pattern,
    Layout = "layout",
    LayoutAlign = "layout.align" in Layout,
    LayoutOpening = "layout.opening" in Layout,
    LayoutAnchor = "layout.anchor" in Layout,
    LayoutMode = "layout.mode" in Layout,
    LayoutShift = "layout.shift" in Layout,
    LayoutEdge = "layout.edge" in Layout,
    LayoutEdgeMinCut = "layout.edge.min_cut" in LayoutEdge,
    LayoutEdgeJointRange = "layout.edge.joint_range" in LayoutEdge,
    LayoutEdgeAbsorb = "layout.edge.absorb" in LayoutEdge,
    LayoutEdgeNarrowPier = "layout.edge.narrow_pier" in LayoutEdge,
    LayoutGauge = "layout.gauge" in Layout,
    LayoutGaugeBedJointRange = "layout.gauge.bed_joint_range" in LayoutGauge,
    LayoutGaugeLevelling = "layout.gauge.levelling" in LayoutGauge,
    LayoutGaugeLevellingMin = "layout.gauge.levelling_min" in LayoutGauge,
    LayoutGaugeTolerance = "layout.gauge.tolerance" in LayoutGauge,
    LayoutGaugeTop = "layout.gauge.top" in LayoutGauge,
    LayoutGaugeRake = "layout.gauge.rake" in LayoutGauge,
    LayoutJunction = "layout.junction" in Layout,
    Lintel = "lintel",
    LintelCourses = "lintel.courses" in Lintel,
    LintelBearing = "lintel.bearing" in Lintel,
    LintelMaterial = "lintel.material" in Lintel,
    Sequence = "sequence",
    SequenceStrategy = "sequence.strategy" in Sequence,
    SequenceReach = "sequence.reach" in Sequence,
    SequenceLead = "sequence.lead" in Sequence,
}

impl RulePath {
    /// The path written `text` (`"layout.align"`), if it is one.
    pub fn parse(text: &str) -> Option<RulePath> {
        RulePath::ALL.iter().copied().find(|path| path.as_str() == text)
    }
}

impl std::fmt::Display for RulePath {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Where each lowered value was written, by its [`RulePath`]. Lets later stages (the compiler's
/// wall-dependent checks) point their diagnostics at the rule that caused them. A value that
/// was implied by a default maps to the span of its enclosing section, or is absent.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct RuleSpans {
    spans: std::collections::BTreeMap<RulePath, Span>,
}

impl RuleSpans {
    pub fn insert(&mut self, path: RulePath, span: Span) {
        self.spans.insert(path, span);
    }

    /// The span of `path`, else of its nearest recorded section (`layout.edge.absorb` →
    /// `layout.edge` → `layout`); `None` when not even its section was written (rules given
    /// without their text).
    pub fn get(&self, path: RulePath) -> Option<Span> {
        std::iter::successors(Some(path), |p| p.parent()).find_map(|p| self.spans.get(&p).copied())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each path is its section's path and one more name, and names a member of the AsmRep
    /// JSON: a path that the JSON form does not have would never be recorded from it.
    #[test]
    fn every_rule_path_is_a_member_of_the_asmrep_json() {
        let schema = json_schema();
        for &path in RulePath::ALL {
            let (section, name) = match path.as_str().rsplit_once('.') {
                Some((section, name)) => (Some(section), name),
                None => (None, path.as_str()),
            };
            assert_eq!(section, path.parent().map(RulePath::as_str), "{path}");
            let mut object = &schema;
            for key in section.into_iter().flat_map(|s| s.split('.')) {
                let reference = object["properties"][key]["$ref"]
                    .as_str()
                    .unwrap_or_else(|| panic!("{path}: {key} is not a section"));
                let definition = reference.trim_start_matches("#/$defs/");
                object = &schema["$defs"][definition];
            }
            assert!(object["properties"].get(name).is_some(), "{path}");
        }
    }

    #[test]
    fn a_missing_value_falls_back_to_its_section_then_to_none() {
        let mut spans = RuleSpans::default();
        spans.insert(RulePath::Layout, Span::new(10, 20));
        spans.insert(RulePath::LayoutEdgeMinCut, Span::new(12, 14));
        assert_eq!(spans.get(RulePath::LayoutEdgeMinCut), Some(Span::new(12, 14)));
        assert_eq!(spans.get(RulePath::LayoutEdgeAbsorb), Some(Span::new(10, 20)));
        assert_eq!(spans.get(RulePath::BlockWidth), None);
    }
}
