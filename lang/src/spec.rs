//! The task spec `T = (U, π)`: the compiler's output, as JSON.
//!
//! [`TaskSpec`] is the serde struct of the format (what `asmc verify` and `asmc render` read);
//! [`write`] is the writer of compiled layouts: hand-rolled, streaming, and deterministic, so
//! that the same inputs give the same bytes and snapshots stay stable. It writes a spec as
//! [`Pieces`], each written on its own: a caller with threads may write several at once and
//! put them together in order (`asmc` does, for a large wall), for the same bytes.
//!
//! Conventions, stated in every spec's header as well:
//! * lengths in metres (wall-local values too), printed rounded to [`LENGTH_DECIMALS`] decimals
//!   (1 µm); unit quaternions and axis directions rounded to [`DIRECTION_DECIMALS`] decimals;
//!   trailing zeros dropped, −0 printed as 0. The embedded `asmrep` block keeps its own unit, mm.
//! * `position` is a unit's centroid in IFC world coordinates, `orientation` its rotation as a
//!   quaternion (x, y, z, w) with w ≥ 0; `local` is its box in the wall frame, `size` its
//!   (length, width, height) in its own frame.
//! * Unit ids are `c{course}u{index}`: course from the base, index along the course from x = 0
//!   (lintels included).
//! * The layout is pretty-printed one record per line: a course, a unit, a gap, a diagnostic,
//!   or the ids of one course in `sequence`.
//!
//! Additions to the shape of issue 4, needed for a spec to be checkable on its own:
//! * `local` has `y_min`/`y_max` too, and `wall.reference_face_x` says where the reference
//!   face is (so a verifier can tell the stretch linear mode leaves empty).
//! * `courses` (after `wall`) is the gauge rod: one record per course from the base, `index`,
//!   its band `z_min`..`z_max` and its `kind`, `regular` (units of their nominal height) or
//!   `levelling` (units cut lower, to bring sills, heads or the top onto course lines).
//! * A unit's `kind` is `whole`, `cut` or `lintel`. A lintel is a unit record like the others
//!   (id, pose, size, `local`, `supports`: the units under its bearings) plus `openings`, the
//!   ids of the openings it spans (written for lintels only). It lies in the course whose bottom
//!   is the openings' head, spans them plus the bearing each side, is as wide as the wall and
//!   `lintel.courses` courses high; units resting on it list it in `supports`.
//! * `laying` reports the rules' strategy and what its order asks: `travel` (m, from each unit's
//!   centre to the next one's along the wall, summed), `stations` (how many places a base of the
//!   rules' `sequence.reach` stands at to follow the order, moving only when the next unit is out
//!   of reach), `moves` (stations − 1) and `lead_ahead` (the most courses laid units stand above
//!   the lowest unfinished course).
//! * `precedence`, after `sequence`, is the partial order behind it: for each unit id (a course
//!   a line), the ids that must be laid before it, which are what carries it (for a lintel, the
//!   units under its bearings); `sequence` is one topological order of it.
//! * `gaps` lists what the rules leave open in a course, with the reason as its `kind`:
//!   `shift` (linear mode: between the reference face and the shifted layout line) and `pier`
//!   (a pier narrower than `min_cut`, left for in-situ work). `jamb` and `end` (holes beside
//!   openings and at wall ends, no wider than J_range's maximum) are still read while the
//!   compiler writes them.
//! * A wall with a clipped top (a gable, a sloped top) lists its `clips` (after
//!   `reference_face_x`, only when it has some): planes `{"point", "normal"}` in world
//!   coordinates, metres, the wall being what lies where (p − point) · normal ≤ 0. A unit cut
//!   to them (its `cut` is `rake`) keeps its box and lists the planes it is cut to in
//!   `cut_planes`, each through the point of the plane nearest the unit's centre; it keeps
//!   the part of its box where (p − point) · normal ≤ 0 for every one. `gaps` of kind `rake`
//!   are units under the slope left out (`rake = leave`, or too little of them under it).

use crate::asmrep::{AsmRep, Strategy};
use crate::compile::junction::{Courses, JoinStop};
use crate::compile::{
    Built, Course, CourseKind, Cut, Facing, GapKind, LocalOpening, Unit, UnitKind, WallLayout,
};
use crate::diagnostic::{Diagnostic, Severity};
use crate::source::{LineIndex, SourceFile};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io::{self, Write};
use std::ops::Range;

pub const FORMAT: &str = "asmrep.taskspec/1";
/// Decimals of every length, in metres: 1 µm.
pub const LENGTH_DECIMALS: u32 = 6;
/// Decimals of quaternion components and axis directions.
pub const DIRECTION_DECIMALS: u32 = 9;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskSpec {
    pub format: String,
    pub length_unit: String,
    pub quaternion: String,
    pub frame: String,
    pub source: Source,
    pub asmrep: AsmRep,
    pub wall: SpecWall,
    pub courses: Vec<SpecCourse>,
    pub units: Vec<SpecUnit>,
    /// The strategy and what its order asks; absent in specs written before it.
    #[serde(default)]
    pub laying: Option<SpecLaying>,
    pub sequence: Vec<String>,
    /// For each unit id, the ids that must be laid before it; absent in specs written before
    /// it.
    #[serde(default)]
    pub precedence: Option<BTreeMap<String, Vec<String>>>,
    pub gaps: Vec<SpecGap>,
    pub diagnostics: Vec<SpecDiagnostic>,
}

/// The laying strategy and what its order asks of whoever lays it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecLaying {
    pub strategy: Strategy,
    /// m: the distance along the wall from each unit's centre to the next one's, summed.
    pub travel: f64,
    /// How many places a base of the rules' reach stands at to follow the order.
    pub stations: u32,
    /// `stations` − 1.
    pub moves: u32,
    /// The largest number of courses laid units stand above the lowest unfinished course.
    pub lead_ahead: u32,
}

/// Where the spec came from: file names as given, and the SHA-256 of their bytes.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Source {
    pub rules: String,
    pub rules_sha256: String,
    pub model: String,
    pub model_sha256: String,
    pub wall_id: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecWall {
    pub id: String,
    pub origin: [f64; 3],
    pub x_axis: [f64; 3],
    pub y_axis: [f64; 3],
    pub z_axis: [f64; 3],
    pub length: f64,
    pub height: f64,
    pub thickness: f64,
    pub openings: Vec<SpecOpening>,
    pub layout_line_x: f64,
    /// The face of the structure the wall is laid against (ElemRep R), wall-local x; `null`
    /// when there is none. Linear mode leaves the wall between it and the layout line empty.
    pub reference_face_x: Option<f64>,
    /// The stretches of its courses other walls take at bonded junctions (`asmc build`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub joins: Vec<SpecJoin>,
    /// The wall ties across the butt joints where it stops against another wall.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub ties: Vec<SpecTie>,
    /// The planes that cut the wall (its top, its ends against walls met at an angle other
    /// than 90°), world coordinates; none for a box.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub clips: Vec<SpecPlane>,
}

/// A stretch `x_min .. x_max` (wall-local, m) of the `even`, `odd` or `all` courses that wall
/// `with` lays its units in: the square two bonded walls share, taken in turns, with the head
/// joint between their units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecJoin {
    pub with: String,
    pub x_min: f64,
    pub x_max: f64,
    pub courses: SpecCourses,
    /// `with` is lower: it has only the courses under this one, and above it this wall lays
    /// the stretch itself (absent: the walls are as high).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub below_course: Option<u32>,
}

impl SpecJoin {
    /// Whether `with` takes the stretch in course `course`.
    pub fn holds(&self, course: u32) -> bool {
        Courses::from(self.courses).holds_below(course as usize, self.below_course.map(|n| n as usize))
    }

    /// As the compiler's [`JoinStop`], x in mm.
    pub fn stop(&self) -> JoinStop {
        JoinStop {
            with: self.with.clone(),
            x: [self.x_min * 1000.0, self.x_max * 1000.0],
            courses: self.courses.into(),
            below: self.below_course.map(|n| n as usize),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SpecCourses {
    Even,
    Odd,
    All,
}

impl From<SpecCourses> for Courses {
    fn from(courses: SpecCourses) -> Self {
        match courses {
            SpecCourses::Even => Courses::Even,
            SpecCourses::Odd => Courses::Odd,
            SpecCourses::All => Courses::All,
        }
    }
}

impl SpecCourses {
    pub fn holds(self, course: u32) -> bool {
        Courses::from(self).holds(course as usize)
    }
}

/// A wall tie in the bed joint at `z` (wall-local, m), at the wall's end `x`, tying it to `with`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecTie {
    pub with: String,
    pub x: f64,
    pub z: f64,
}

/// A plane through `point` (world, m) keeping what lies where (p − point) · normal ≤ 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecPlane {
    pub point: [f64; 3],
    pub normal: [f64; 3],
}

impl SpecWall {
    /// `plane` in the wall frame, mm: as the compiler and the ElemRep hold clips.
    pub fn local_plane(&self, plane: &SpecPlane) -> crate::elem::ClipPlane {
        let axes = [self.x_axis, self.y_axis, self.z_axis];
        let dot = |a: [f64; 3], b: [f64; 3]| (0..3).map(|k| a[k] * b[k]).sum::<f64>();
        let d = [0, 1, 2].map(|k| plane.point[k] - self.origin[k]);
        crate::elem::ClipPlane {
            point: axes.map(|a| dot(d, a) * 1000.0),
            normal: axes.map(|a| dot(plane.normal, a)),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecOpening {
    pub id: String,
    pub x_min: f64,
    pub x_max: f64,
    pub z_min: f64,
    pub z_max: f64,
}

/// One course of the gauge rod: its band, from the base.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecCourse {
    pub index: u32,
    pub z_min: f64,
    pub z_max: f64,
    pub kind: SpecCourseKind,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SpecCourseKind {
    Regular,
    Levelling,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SpecKind {
    Whole,
    Cut,
    Lintel,
}

impl SpecKind {
    /// As the spec writes it.
    pub fn name(self) -> &'static str {
        match self {
            SpecKind::Whole => "whole",
            SpecKind::Cut => "cut",
            SpecKind::Lintel => "lintel",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecUnit {
    pub id: String,
    pub course: u32,
    pub kind: SpecKind,
    /// A cut unit's: what its cut is (a queen closer, a three-quarter bat, …).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cut: Option<Cut>,
    pub size: [f64; 3],
    pub position: [f64; 3],
    pub orientation: [f64; 4],
    pub local: LocalBox,
    pub supports: Vec<String>,
    /// A lintel's: the ids of the openings it spans.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub openings: Vec<String>,
    /// A raked unit's: the planes it is cut to; it keeps the part of its box inside all.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub cut_planes: Vec<SpecPlane>,
    /// `built` for a unit measured as laid (`asmc replan`); none for a planned unit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub status: Option<UnitStatus>,
}

/// Whether a unit is on the wall already: a re-planned spec marks those measured as laid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum UnitStatus {
    Built,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LocalBox {
    pub x_min: f64,
    pub x_max: f64,
    pub y_min: f64,
    pub y_max: f64,
    pub z_min: f64,
    pub z_max: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SpecGapKind {
    Jamb,
    End,
    Shift,
    Pier,
    Rake,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecGap {
    pub course: u32,
    pub kind: SpecGapKind,
    pub x_min: f64,
    pub x_max: f64,
}

/// A compile diagnostic as the spec carries it: located in the rules file when it points at a
/// rule (1-based line, character column).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecDiagnostic {
    pub code: String,
    pub severity: Severity,
    pub message: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub line: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub column: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hint: Option<String>,
}

impl SpecDiagnostic {
    pub fn from_diagnostics(rules: &SourceFile, diagnostics: &[Diagnostic]) -> Vec<SpecDiagnostic> {
        let index = LineIndex::new(&rules.text);
        diagnostics
            .iter()
            .map(|d| {
                let at = d.span.map(|span| index.line_col(&rules.text, span.start));
                SpecDiagnostic {
                    code: d.code.to_string(),
                    severity: d.severity,
                    message: d.message.clone(),
                    line: at.map(|p| p.line),
                    column: at.map(|p| p.column),
                    hint: d.hint.clone(),
                }
            })
            .collect()
    }
}

/// The SHA-256 of `bytes`, lowercase hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::Digest;
    let digest = sha2::Sha256::digest(bytes);
    let mut hex = String::with_capacity(64);
    for b in digest {
        hex.push(char::from_digit((b >> 4) as u32, 16).expect("a nibble"));
        hex.push(char::from_digit((b & 15) as u32, 16).expect("a nibble"));
    }
    hex
}

/// The bytes of a spec's piece as they are written.
struct Out {
    buf: Vec<u8>,
    /// Where numbers are spelled before they are appended; kept, not zeroed for each number
    /// (every byte appended from it has just been written).
    scratch: Window,
}

/// "00" to "99", for writing two digits per division.
static DIGIT_PAIRS: [u8; 200] = {
    let mut pairs = [0u8; 200];
    let mut i = 0;
    while i < 100 {
        pairs[2 * i] = b'0' + (i / 10) as u8;
        pairs[2 * i + 1] = b'0' + (i % 10) as u8;
        i += 1;
    }
    pairs
};

/// A scratch buffer for one number or unit id, written backwards from [`MID`] (the integer
/// digits end there; a fraction follows it). Anything written is at most [`COPY`] bytes long
/// and starts at or before `MID`, so `COPY` bytes from its start are always inside.
type Window = [u8; MID + COPY];
const MID: usize = 32;
const COPY: usize = 32;

/// Writes the decimal digits of `v` so that they end at `end`; returns where they start.
#[inline(always)]
fn digits_before<const N: usize>(w: &mut [u8; N], mut end: usize, mut v: u64) -> usize {
    while v >= 100 {
        let pair = (v % 100) as usize * 2;
        v /= 100;
        end -= 2;
        w[end..end + 2].copy_from_slice(&DIGIT_PAIRS[pair..pair + 2]);
    }
    if v >= 10 {
        let pair = v as usize * 2;
        end -= 2;
        w[end..end + 2].copy_from_slice(&DIGIT_PAIRS[pair..pair + 2]);
    } else {
        end -= 1;
        w[end] = b'0' + v as u8;
    }
    end
}

/// Writes `v` as exactly `D` digits (zero-padded) from `at`.
#[inline(always)]
fn padded<const D: u32>(w: &mut Window, at: usize, mut v: u64) {
    let mut end = at + D as usize;
    for _ in 0..D / 2 {
        let pair = (v % 100) as usize * 2;
        v /= 100;
        end -= 2;
        w[end..end + 2].copy_from_slice(&DIGIT_PAIRS[pair..pair + 2]);
    }
    if D % 2 == 1 {
        w[at] = b'0' + v as u8;
    }
}

/// How many of the `D` digits from `at` are trailing zeros, not all of them being zeros.
#[inline(always)]
fn trailing_zeros<const D: u32>(w: &Window, at: usize) -> usize {
    if D <= 8 {
        // Eight digits at a time: a '0' becomes a zero byte, the last digit is the highest byte
        // in use, so the zero bytes above the last non-zero digit are the trailing zeros.
        let unused = 64 - 8 * D.min(8);
        let bytes: [u8; 8] = w[at..at + 8].try_into().expect("eight bytes");
        let digits = (u64::from_le_bytes(bytes) ^ 0x3030_3030_3030_3030) & (u64::MAX >> unused);
        (digits.leading_zeros() - unused) as usize / 8
    } else {
        w[at..at + D as usize]
            .iter()
            .rev()
            .take_while(|&&d| d == b'0')
            .count()
    }
}

impl Out {
    fn new(buf: Vec<u8>) -> Self {
        Out {
            buf,
            scratch: [0; MID + COPY],
        }
    }

    #[inline]
    fn raw(&mut self, s: &[u8]) {
        self.buf.extend_from_slice(s);
    }

    /// Appends `scratch[start..end]` (`end - start` ≤ [`COPY`]): a fixed-size copy, then a
    /// cut, is cheaper than a copy of the exact, variable length.
    #[inline(always)]
    fn window(&mut self, start: usize, end: usize) {
        let len = self.buf.len();
        self.buf.extend_from_slice(&self.scratch[start..start + COPY]);
        self.buf.truncate(len + (end - start));
    }

    #[inline]
    fn uint(&mut self, v: u64) {
        let start = digits_before(&mut self.scratch, MID, v);
        self.window(start, MID);
    }

    /// `value` rounded to `D` decimals (half away from zero), trailing zeros dropped, −0 as 0.
    #[inline(always)]
    fn fixed<const D: u32>(&mut self, value: f64) {
        let unit = 10u64.pow(D);
        let scaled = value * unit as f64;
        if !scaled.is_finite() || scaled.abs() >= 4e15 {
            // Not representable exactly: write JSON null so that readers fail loudly.
            self.raw(b"null");
            return;
        }
        // f64::round without the libm call: below 2^52 the fraction is exact. Via i64, as the
        // conversion to u64 takes several instructions.
        let magnitude = scaled.abs();
        let truncated = magnitude as i64;
        let n = (truncated + i64::from(magnitude - truncated as f64 >= 0.5)) as u64;
        let (whole, frac) = (n / unit, n % unit);
        let w = &mut self.scratch;
        let mut start = digits_before(w, MID, whole);
        if n != 0 && scaled < 0.0 {
            start -= 1;
            w[start] = b'-';
        }
        let mut end = MID;
        if frac != 0 {
            w[MID] = b'.';
            padded::<D>(w, MID + 1, frac);
            end = MID + 1 + D as usize - trailing_zeros::<D>(w, MID + 1);
        }
        self.window(start, end);
    }

    /// A length given in mm, written in metres.
    #[inline(always)]
    fn metres(&mut self, mm: f64) {
        self.fixed::<LENGTH_DECIMALS>(mm / 1000.0);
    }

    /// A unit's size, the end of its array and the start of its position.
    fn size_to_position(&mut self, size: [f64; 3]) {
        self.metres(size[0]);
        self.raw(b",");
        self.metres(size[1]);
        self.raw(b",");
        self.metres(size[2]);
        self.raw(b"],\"position\":[");
    }

    fn metres3(&mut self, v: [f64; 3]) {
        self.raw(b"[");
        for (i, c) in v.iter().enumerate() {
            if i > 0 {
                self.raw(b",");
            }
            self.metres(*c);
        }
        self.raw(b"]");
    }

    fn directions(&mut self, v: &[f64]) {
        self.raw(b"[");
        for (i, c) in v.iter().enumerate() {
            if i > 0 {
                self.raw(b",");
            }
            self.fixed::<DIRECTION_DECIMALS>(*c);
        }
        self.raw(b"]");
    }

    fn string(&mut self, s: &str) {
        // serde_json's escaping, so that every string is valid JSON.
        serde_json::to_writer(&mut self.buf, s).expect("writing to a Vec cannot fail");
    }

    fn key(&mut self, indent: &[u8], name: &str) {
        self.raw(indent);
        self.string(name);
        self.raw(b": ");
    }

    /// The rest of a unit's `local` box after `x_max`, and the opening of its `supports`.
    fn local_yz(&mut self, y: [f64; 2], z: [f64; 2]) {
        for (name, v) in [
            (&b",\"y_min\":"[..], y[0]),
            (b",\"y_max\":", y[1]),
            (b",\"z_min\":", z[0]),
            (b",\"z_max\":", z[1]),
        ] {
            self.raw(name);
            self.metres(v);
        }
        self.raw(b"},\"supports\":[");
    }

    /// `{"point":[…],"normal":[…]}` of the plane through `point` (wall-local, mm) with
    /// `normal` (wall-local), in world coordinates.
    fn plane(&mut self, frame: &crate::compile::WallFrame, point: [f64; 3], normal: [f64; 3]) {
        let axes = frame.axes();
        let world = [0, 1, 2].map(|k| (0..3).map(|a| normal[a] * axes[a][k]).sum::<f64>());
        self.raw(b"{\"point\":");
        self.metres3(frame.point_to_world(point));
        self.raw(b",\"normal\":");
        self.directions(&world);
        self.raw(b"}");
    }

    /// `,` and the wall's member `key`: a list of `items`, one a line, each written by `record`.
    fn wall_records<T>(&mut self, key: &str, items: &[T], mut record: impl FnMut(&mut Self, &T)) {
        self.raw(b",\n");
        self.key(b"    ", key);
        self.raw(b"[");
        for (i, item) in items.iter().enumerate() {
            self.raw(if i == 0 { b"\n      " } else { b",\n      " });
            record(self, item);
        }
        self.raw(b"\n    ]");
    }

    /// A unit's id, quoted, from its slot in [`UnitIds`].
    #[inline(always)]
    fn id(&mut self, slot: &IdSlot) {
        let len = self.buf.len();
        self.buf.extend_from_slice(slot);
        self.buf.truncate(len + slot[ID_LEN] as usize);
    }

    /// The ids of `units`, comma-separated.
    #[inline]
    fn ids(&mut self, ids: &UnitIds, units: &[u32]) {
        for (i, &u) in units.iter().enumerate() {
            if i > 0 {
                self.raw(b",");
            }
            self.id(ids.of(u));
        }
    }
}

/// A unit's id written out once, quoted, in a fixed-size slot whose last byte is its length:
/// every unit's id is written five to seven times (its record, the supports of the units it
/// carries, the sequence, the precedence graph), and copying a slot is a few instructions where
/// writing the digits is tens.
type IdSlot = [u8; 32];
/// Where an [`IdSlot`] keeps its length; `"c{u32}u{u32}"` is at most 24 bytes.
const ID_LEN: usize = 31;

/// The ids of a layout's units, by unit.
struct UnitIds(Vec<IdSlot>);

impl UnitIds {
    fn new(layout: &WallLayout) -> Self {
        let decimals = |v: u32| v.checked_ilog10().map_or(1, |log| log as usize + 1);
        let mut ids = Vec::with_capacity(layout.units.len());
        // `"c{course}u`, at most 13 bytes, for the course's units.
        let (mut prefix, mut prefix_len, mut course) = ([0u8; 16], 0, None);
        for u in &layout.units {
            if course != Some(u.course) {
                course = Some(u.course);
                prefix_len = 2 + decimals(u.course);
                prefix[..2].copy_from_slice(b"\"c");
                digits_before(&mut prefix, prefix_len, u.course as u64);
                prefix[prefix_len] = b'u';
                prefix_len += 1;
            }
            let mut slot: IdSlot = [0; 32];
            slot[..16].copy_from_slice(&prefix);
            let end = prefix_len + decimals(u.index);
            digits_before(&mut slot, end, u.index as u64);
            slot[end] = b'"';
            slot[ID_LEN] = end as u8 + 1;
            ids.push(slot);
        }
        UnitIds(ids)
    }

    #[inline(always)]
    fn of(&self, unit: u32) -> &IdSlot {
        &self.0[unit as usize]
    }
}

/// A unit's id in the spec, `c{course}u{index}` (the writer writes the same bytes without
/// allocating, [`UnitIds`]).
pub fn unit_id(course: u32, index: u32) -> String {
    format!("c{course}u{index}")
}

/// Writes the spec of `layout`, compiled from `rules`, a piece at a time ([`Pieces`]): memory
/// use does not grow with the number of units.
pub fn write<W: Write + ?Sized>(
    w: &mut W,
    source: &Source,
    rules: &AsmRep,
    layout: &WallLayout,
    diagnostics: &[SpecDiagnostic],
) -> io::Result<()> {
    let pieces = Pieces::new(source, rules, layout, diagnostics);
    let mut bytes = Vec::new();
    for piece in 0..pieces.count() {
        bytes.clear();
        pieces.write(piece, &mut bytes)?;
        w.write_all(&bytes)?;
    }
    w.flush()
}

/// A spec cut into pieces that are written independently: the spec is their bytes in order.
/// A caller with threads may write several at once (the core has none); [`write`] writes them
/// one after another.
pub struct Pieces<'s> {
    context: Context<'s>,
    parts: Vec<Part>,
}

impl<'s> Pieces<'s> {
    pub fn new(
        source: &'s Source,
        rules: &'s AsmRep,
        layout: &'s WallLayout,
        diagnostics: &'s [SpecDiagnostic],
    ) -> Self {
        let context = Context {
            source,
            rules,
            layout,
            diagnostics,
            ids: UnitIds::new(layout),
            wall: WallParts::new(layout),
            any_units: layout.courses.iter().any(|c| !c.units.is_empty()),
        };
        let parts = context.parts();
        Pieces { context, parts }
    }

    /// How many pieces there are (never none).
    pub fn count(&self) -> usize {
        self.parts.len()
    }

    /// Appends the bytes of piece `piece` (`< count()`) to `out`.
    pub fn write(&self, piece: usize, out: &mut Vec<u8>) -> io::Result<()> {
        let mut o = Out::new(std::mem::take(out));
        let written = self.context.write_part(&mut o, &self.parts[piece]);
        *out = o.buf;
        written
    }
}

/// About how many bytes a piece of a spec is at most (but for a course of more): large enough
/// that a piece is worth handing to a thread, small enough that a few of them are little memory.
const PIECE_BYTES: usize = 1 << 16;
/// What a unit takes in each part cut into pieces, about: its record, its id in the sequence,
/// its line of the precedence graph.
const RECORD_BYTES: usize = 256;
const SEQUENCE_ID_BYTES: usize = 10;
const PRECEDENCE_BYTES: usize = 32;

/// A part of the spec's bytes: the spec is its parts in order. The units, the sequence and
/// the precedence graph are cut into many (of whole courses, where a course's records share
/// parts); the rest is a few.
#[derive(Clone)]
enum Part {
    /// `{`, the conventions, the source, the rules, the wall, the courses, `"units": [`.
    Head,
    /// The records of the units of these courses.
    Units(Range<usize>),
    /// The end of `units`, `laying`, `"sequence": [`.
    AfterUnits,
    /// These entries of the sequence.
    Sequence(Range<usize>),
    /// The end of `sequence`, `"precedence": {`.
    AfterSequence,
    /// The precedence graph's lines of these courses.
    Precedence(Range<usize>),
    /// The end of `precedence`, the gaps, the diagnostics, `}`.
    Tail,
}

/// What every piece of a spec is written from.
struct Context<'s> {
    source: &'s Source,
    rules: &'s AsmRep,
    layout: &'s WallLayout,
    diagnostics: &'s [SpecDiagnostic],
    ids: UnitIds,
    wall: WallParts,
    any_units: bool,
}

impl Context<'_> {
    fn parts(&self) -> Vec<Part> {
        let layout = self.layout;
        let mut parts = vec![Part::Head];
        parts.extend(course_groups(&layout.courses, PIECE_BYTES / RECORD_BYTES).map(Part::Units));
        parts.push(Part::AfterUnits);
        let (entries, step) = (layout.sequence.len(), PIECE_BYTES / SEQUENCE_ID_BYTES);
        parts.extend(
            (0..entries)
                .step_by(step)
                .map(|from| Part::Sequence(from..(from + step).min(entries))),
        );
        parts.push(Part::AfterSequence);
        parts.extend(course_groups(&layout.courses, PIECE_BYTES / PRECEDENCE_BYTES).map(Part::Precedence));
        parts.push(Part::Tail);
        parts
    }

    fn write_part(&self, o: &mut Out, part: &Part) -> io::Result<()> {
        let layout = self.layout;
        match part {
            Part::Head => {
                o.raw(b"{\n");
                write_header(o, self.source, self.rules)?;
                write_wall(o, layout);
                write_courses(o, layout);
                o.raw(b"  \"units\": [");
            }
            Part::Units(courses) => write_units(o, layout, &self.wall, &self.ids, courses.clone()),
            Part::AfterUnits => {
                o.raw(if self.any_units { b"\n  ],\n" } else { b"],\n" });
                write_laying(o, self.rules, layout);
                o.raw(b"  \"sequence\": [");
            }
            Part::Sequence(entries) => write_sequence(o, layout, &self.ids, entries.clone()),
            Part::AfterSequence => {
                o.raw(if layout.sequence.is_empty() {
                    b"],\n"
                } else {
                    b"\n  ],\n"
                });
                o.raw(b"  \"precedence\": {");
            }
            Part::Precedence(courses) => write_precedence(o, layout, &self.ids, courses.clone()),
            Part::Tail => {
                o.raw(if self.any_units { b"\n  },\n" } else { b"},\n" });
                write_gaps(o, layout);
                write_diagnostics(o, self.diagnostics)?;
                o.raw(b"}\n");
            }
        }
        Ok(())
    }
}

/// Consecutive courses in groups of at most `units` units, or of one course that has more.
fn course_groups(courses: &[Course], units: usize) -> impl Iterator<Item = Range<usize>> + '_ {
    let mut start = 0;
    std::iter::from_fn(move || {
        if start == courses.len() {
            return None;
        }
        let mut end = start + 1;
        let mut count = courses[start].units.len();
        while end < courses.len() && count + courses[end].units.len() <= units {
            count += courses[end].units.len();
            end += 1;
        }
        let group = start..end;
        start = end;
        Some(group)
    })
}

/// Whether a unit lies in a course before `course`: a part that starts there does not write
/// the first record of its list.
fn units_before(layout: &WallLayout, course: usize) -> bool {
    layout.courses[..course].iter().any(|c| !c.units.is_empty())
}

/// The conventions, the source and the rules.
fn write_header(o: &mut Out, source: &Source, rules: &AsmRep) -> io::Result<()> {
    for (name, value) in [
        ("format", FORMAT),
        ("length_unit", "m"),
        ("quaternion", "xyzw"),
        ("frame", "IFC world, z up"),
    ] {
        o.key(b"  ", name);
        o.string(value);
        o.raw(b",\n");
    }
    o.raw(b"  \"source\": ");
    o.buf.extend_from_slice(&serde_json::to_vec(source)?);
    o.raw(b",\n  \"asmrep\": ");
    o.buf.extend_from_slice(&serde_json::to_vec(rules)?);
    o.raw(b",\n");
    Ok(())
}

fn write_diagnostics(o: &mut Out, diagnostics: &[SpecDiagnostic]) -> io::Result<()> {
    o.raw(b"  \"diagnostics\": [");
    for (i, d) in diagnostics.iter().enumerate() {
        o.raw(if i == 0 { b"\n    " } else { b",\n    " });
        o.buf.extend_from_slice(&serde_json::to_vec(d)?);
    }
    o.raw(if diagnostics.is_empty() {
        b"]\n"
    } else {
        b"\n  ]\n"
    });
    Ok(())
}

fn write_wall(o: &mut Out, layout: &WallLayout) {
    let frame = &layout.frame;
    let [x, y, z] = frame.axes();
    o.raw(b"  \"wall\": {\n");
    o.key(b"    ", "id");
    o.string(&layout.wall_id);
    o.raw(b",\n");
    o.key(b"    ", "origin");
    o.metres3(frame.origin());
    for (name, axis) in [("x_axis", x), ("y_axis", y), ("z_axis", z)] {
        o.raw(b",\n");
        o.key(b"    ", name);
        o.directions(&axis);
    }
    for (name, v) in [
        ("length", layout.length),
        ("height", layout.height),
        ("thickness", layout.thickness),
    ] {
        o.raw(b",\n");
        o.key(b"    ", name);
        o.metres(v);
    }
    o.raw(b",\n");
    write_openings(o, &layout.openings);
    o.key(b"    ", "layout_line_x");
    o.metres(layout.layout_line_x);
    o.raw(b",\n");
    o.key(b"    ", "reference_face_x");
    match layout.reference_face_x {
        Some(x) => o.metres(x),
        None => o.raw(b"null"),
    }
    // Only walls laid in a building have them: the specs of walls laid alone keep their bytes.
    if !layout.joins.is_empty() {
        o.wall_records("joins", &layout.joins, |o, join| {
            o.raw(b"{\"with\":");
            o.string(&join.with);
            o.raw(b",\"x_min\":");
            o.metres(join.x[0]);
            o.raw(b",\"x_max\":");
            o.metres(join.x[1]);
            o.raw(b",\"courses\":");
            o.string(join.courses.name());
            if let Some(n) = join.below {
                o.raw(b",\"below_course\":");
                o.uint(n as u64);
            }
            o.raw(b"}");
        });
    }
    if !layout.ties.is_empty() {
        o.wall_records("ties", &layout.ties, |o, tie| {
            o.raw(b"{\"with\":");
            o.string(&tie.with);
            o.raw(b",\"x\":");
            o.metres(tie.x);
            o.raw(b",\"z\":");
            o.metres(tie.z);
            o.raw(b"}");
        });
    }
    if !layout.clips.is_empty() {
        o.raw(b",\n");
        o.key(b"    ", "clips");
        o.raw(b"[");
        for (i, clip) in layout.clips.iter().enumerate() {
            if i > 0 {
                o.raw(b",");
            }
            o.plane(&layout.frame, clip.point, clip.normal);
        }
        o.raw(b"]");
    }
    o.raw(b"\n  },\n");
}

fn write_openings(o: &mut Out, openings: &[LocalOpening]) {
    o.key(b"    ", "openings");
    o.raw(b"[");
    for (i, op) in openings.iter().enumerate() {
        o.raw(if i == 0 {
            b"\n      {\"id\":"
        } else {
            b",\n      {\"id\":"
        });
        o.string(&op.id);
        for (name, v) in [
            (",\"x_min\":", op.x_min),
            (",\"x_max\":", op.x_max),
            (",\"z_min\":", op.z_min),
            (",\"z_max\":", op.z_max),
        ] {
            o.raw(name.as_bytes());
            o.metres(v);
        }
        o.raw(b"}");
    }
    o.raw(if openings.is_empty() {
        b"],\n"
    } else {
        b"\n    ],\n"
    });
}

fn write_courses(o: &mut Out, layout: &WallLayout) {
    o.raw(b"  \"courses\": [");
    for (i, c) in layout.courses.iter().enumerate() {
        o.raw(if i == 0 {
            b"\n    {\"index\":"
        } else {
            b",\n    {\"index\":"
        });
        o.uint(i as u64);
        o.raw(b",\"z_min\":");
        o.metres(c.z_min);
        o.raw(b",\"z_max\":");
        o.metres(c.z_max);
        o.raw(match c.kind {
            CourseKind::Regular => b",\"kind\":\"regular\"}",
            CourseKind::Levelling => b",\"kind\":\"levelling\"}",
        });
    }
    o.raw(if layout.courses.is_empty() {
        b"],\n"
    } else {
        b"\n  ],\n"
    });
}

/// A cut unit's record from its kind to the opening of its size.
fn cut_head(cut: Option<Cut>) -> &'static [u8] {
    match cut {
        Some(Cut::QueenCloser) => b",\"kind\":\"cut\",\"cut\":\"queen_closer\",\"size\":[",
        Some(Cut::Closer) => b",\"kind\":\"cut\",\"cut\":\"closer\",\"size\":[",
        Some(Cut::ThreeQuarterBat) => b",\"kind\":\"cut\",\"cut\":\"three_quarter_bat\",\"size\":[",
        Some(Cut::HalfBat) => b",\"kind\":\"cut\",\"cut\":\"half_bat\",\"size\":[",
        Some(Cut::QuarterBat) => b",\"kind\":\"cut\",\"cut\":\"quarter_bat\",\"size\":[",
        Some(Cut::Height) => b",\"kind\":\"cut\",\"cut\":\"height\",\"size\":[",
        Some(Cut::Rake) => b",\"kind\":\"cut\",\"cut\":\"rake\",\"size\":[",
        Some(Cut::Length) | None => b",\"kind\":\"cut\",\"cut\":\"length\",\"size\":[",
    }
}

/// From the end of `position` to `"x_min":`, with the orientation `q`.
fn orientation_between(o: &mut Out, q: &[f64; 4]) {
    o.raw(b"],\"orientation\":");
    o.directions(q);
    o.raw(b",\"local\":{\"x_min\":");
}

/// The quaternion (x, y, z, w) of a unit with `facing`.
pub fn orientation_of(layout: &WallLayout, facing: Facing) -> [f64; 4] {
    let q = match facing {
        Facing::Stretcher => layout.frame.to_world.rotation,
        Facing::Header => {
            layout.frame.to_world.rotation
                * nalgebra::UnitQuaternion::from_axis_angle(
                    &nalgebra::Vector3::z_axis(),
                    std::f64::consts::FRAC_PI_2,
                )
        }
    };
    [q.i, q.j, q.k, q.w]
}

/// The bytes of `fill` on a scratch buffer (for the parts of a unit record that a wall shares).
fn bytes_of(fill: impl FnOnce(&mut Out)) -> Vec<u8> {
    let mut bytes = Vec::new();
    refill(&mut bytes, fill);
    bytes
}

/// Replaces the contents of `bytes` with what `fill` writes, reusing its capacity (for the parts
/// of a unit record that a course shares: no allocation per course).
fn refill(bytes: &mut Vec<u8>, fill: impl FnOnce(&mut Out)) {
    let mut o = Out::new(std::mem::take(bytes));
    o.buf.clear();
    // Room for any shared part at once: each piece of a spec makes its own (a part grown a
    // few bytes at a time is several reallocations).
    o.buf.reserve(SHARED_PART_BYTES);
    fill(&mut o);
    *bytes = o.buf;
}

/// More than any part [`refill`] writes: a quaternion, a box, a size and their keys.
const SHARED_PART_BYTES: usize = 128;

/// The records of the units of `courses`, course by course.
fn write_units(
    o: &mut Out,
    layout: &WallLayout,
    wall: &WallParts,
    unit_ids: &UnitIds,
    courses: Range<usize>,
) {
    let mut parts = SharedParts::new(layout, wall, unit_ids);
    let mut first = !units_before(layout, courses.start);
    let courses = &layout.courses[courses];
    // Sorted by unit, as the units are written.
    let from = courses.first().map_or(0, |c| c.units.start);
    let mut built = layout.built[layout.built.partition_point(|b| b.unit < from)..]
        .iter()
        .peekable();
    for course in courses {
        let units = &layout.units[course.units.start as usize..course.units.end as usize];
        let Some(sample) = units.first() else { continue };
        parts.start_course(sample.course);
        for (i, u) in (course.units.start..).zip(units) {
            o.raw(&parts.ids.record_start[usize::from(first)..]);
            first = false;
            // A built unit's pose is its own, not its row's.
            let built = built.next_if(|b| b.unit == i);
            let row = if built.is_some() { None } else { parts.row_of(u) };
            parts.write_unit(o, u, row, built);
        }
    }
}

/// How many kinds of row a course shares parts for: a leaf of stretchers on each face and a row
/// of headers, and a few more in thicker walls; the units of any further row are written whole.
const SHARED_ROWS: usize = 8;

/// The parts of unit records that every course of a wall shares: made once for its spec, not
/// once for each of its pieces.
struct WallParts {
    /// `],"orientation":[…],"local":{"x_min":` of a stretcher and of a header.
    stretcher: Vec<u8>,
    header: Vec<u8>,
    x_axis: [f64; 3],
    /// A wall whose axis is level puts every unit of a row at the same world height (base +
    /// x · axis has no z part): its z and what follows it are shared too.
    level: bool,
}

impl WallParts {
    fn new(layout: &WallLayout) -> Self {
        let middle = |facing| bytes_of(|p| orientation_between(p, &orientation_of(layout, facing)));
        let x_axis = layout.frame.axes()[0];
        WallParts {
            stretcher: middle(Facing::Stretcher),
            header: middle(Facing::Header),
            x_axis,
            level: x_axis[2] == 0.0,
        }
    }

    /// `],"orientation":[…],"local":{"x_min":` of a unit with `facing`.
    fn middle(&self, facing: Facing) -> &[u8] {
        match facing {
            Facing::Stretcher => &self.stretcher,
            Facing::Header => &self.header,
        }
    }
}

/// The parts of unit records that many units share, written once and copied into each record.
struct SharedParts<'l> {
    layout: &'l WallLayout,
    wall: &'l WallParts,
    ids: CourseIds,
    unit_ids: &'l UnitIds,
    /// The course's rows met so far (`rows[..rows_used]`; the buffers beyond are reused).
    rows: Vec<RowParts>,
    rows_used: usize,
}

/// The parts of the ids a course writes.
#[derive(Default)]
struct CourseIds {
    /// `,\n    {"id":"c{course}u`: the record's start up to the unit's index.
    record_start: Vec<u8>,
    /// `","course":{course}`.
    course_head: Vec<u8>,
}

/// Most of a record is the same for every unit of a row (its facing, y and z: its size, its
/// orientation, its box across and up): those parts are written once per row of a course.
/// Every unit's centre lies on the row's axis line, lifted once (`base`), plus its x along the
/// wall axis.
#[derive(Default)]
struct RowParts {
    facing: Facing,
    y: [f64; 2],
    z: [f64; 2],
    base: [f64; 3],
    /// `,{width},{height}],"position":[` of a cut stretcher (only its length varies).
    cut_size_tail: Vec<u8>,
    /// The head of a whole unit, from `","course":` to `"position":[`.
    whole_head: Vec<u8>,
    /// The local box after `x_max`, and the opening of `supports`.
    local_tail: Vec<u8>,
    /// `,{z}` and the orientation, up to `"x_min":` (for a level wall).
    level_tail: Vec<u8>,
}

impl RowParts {
    fn holds(&self, u: &Unit) -> bool {
        self.facing == u.facing && self.y == u.y && self.z == u.z
    }

    /// The parts of the row of `sample` in the course whose ids are `ids`, reusing the buffers.
    fn rewrite(&mut self, layout: &WallLayout, sample: &Unit, ids: &CourseIds, orientation: &[u8]) {
        let c = sample.centre();
        self.base = layout.frame.point_to_world([0.0, c[1], c[2]]);
        (self.facing, self.y, self.z) = (sample.facing, sample.y, sample.z);
        let (dy, dz) = (sample.y[1] - sample.y[0], sample.z[1] - sample.z[0]);
        refill(&mut self.cut_size_tail, |p| {
            p.raw(b",");
            p.metres(dy);
            p.raw(b",");
            p.metres(dz);
            p.raw(b"],\"position\":[");
        });
        // A whole unit is written with exactly the unit's size, whatever the joints left.
        let whole = match sample.facing {
            Facing::Stretcher => [layout.unit_length, dy, dz],
            Facing::Header => [dy, layout.unit_width, dz],
        };
        refill(&mut self.whole_head, |p| {
            p.raw(&ids.course_head);
            p.raw(b",\"kind\":\"whole\",\"size\":[");
            p.size_to_position(whole);
        });
        refill(&mut self.local_tail, |p| p.local_yz(sample.y, sample.z));
        refill(&mut self.level_tail, |p| {
            p.raw(b",");
            p.metres(self.base[2]);
            p.raw(orientation);
        });
    }
}

impl<'l> SharedParts<'l> {
    fn new(layout: &'l WallLayout, wall: &'l WallParts, unit_ids: &'l UnitIds) -> Self {
        SharedParts {
            layout,
            wall,
            ids: CourseIds::default(),
            unit_ids,
            rows: Vec::new(),
            rows_used: 0,
        }
    }

    fn start_course(&mut self, course: u32) {
        let ids = &mut self.ids;
        refill(&mut ids.record_start, |p| {
            p.raw(b",\n    {\"id\":\"c");
            p.uint(course as u64);
            p.raw(b"u");
        });
        refill(&mut ids.course_head, |p| {
            p.raw(b"\",\"course\":");
            p.uint(course as u64);
        });
        self.rows_used = 0;
    }

    /// The shared parts of `u`'s row, made when the row is new; `None` for a lintel (a row of
    /// its own) and past [`SHARED_ROWS`] rows.
    #[inline]
    fn row_of(&mut self, u: &Unit) -> Option<usize> {
        if u.kind == UnitKind::Lintel {
            return None;
        }
        if let Some(i) = self.rows[..self.rows_used].iter().position(|r| r.holds(u)) {
            return Some(i);
        }
        if self.rows_used == SHARED_ROWS {
            return None;
        }
        if self.rows_used == self.rows.len() {
            self.rows.push(RowParts::default());
        }
        self.rows[self.rows_used].rewrite(self.layout, u, &self.ids, self.wall.middle(u.facing));
        self.rows_used += 1;
        Some(self.rows_used - 1)
    }

    /// The record of `u` after its start (up to its index), with the parts of row `row`.
    #[inline]
    fn write_unit(&self, o: &mut Out, u: &Unit, row: Option<usize>, built: Option<&Built>) {
        let row = row.map(|i| &self.rows[i]);
        o.uint(u.index as u64);
        self.write_course_kind_size(o, u, row);
        self.write_position_orientation(o, u, row, built.and_then(|b| b.orientation));
        self.write_local(o, u, row);
        self.write_supports(o, u);
        self.write_openings(o, u);
        self.write_cut_planes(o, u);
        if built.is_some() {
            o.raw(b",\"status\":\"built\"");
        }
        o.raw(b"}");
    }

    /// From `","course":` to `"position":[`.
    #[inline]
    fn write_course_kind_size(&self, o: &mut Out, u: &Unit, row: Option<&RowParts>) {
        match row {
            Some(row) if u.kind == UnitKind::Whole => o.raw(&row.whole_head),
            Some(row) if u.kind == UnitKind::Cut && u.facing == Facing::Stretcher => {
                o.raw(&self.ids.course_head);
                o.raw(cut_head(u.cut));
                o.metres(u.x[1] - u.x[0]);
                o.raw(&row.cut_size_tail);
            }
            _ => {
                let size = u.size();
                o.raw(&self.ids.course_head);
                o.raw(match u.kind {
                    UnitKind::Whole => b",\"kind\":\"whole\",\"size\":[",
                    UnitKind::Cut => cut_head(u.cut),
                    UnitKind::Lintel => b",\"kind\":\"lintel\",\"size\":[",
                });
                o.size_to_position(size);
            }
        }
    }

    /// The centre in world coordinates, the orientation (`measured`, else its facing's), up to
    /// `"x_min":`.
    #[inline]
    fn write_position_orientation(
        &self,
        o: &mut Out,
        u: &Unit,
        row: Option<&RowParts>,
        measured: Option<[f64; 4]>,
    ) {
        let position = match row {
            Some(row) => {
                let (base, x_axis) = (&row.base, &self.wall.x_axis);
                let xc = (u.x[0] + u.x[1]) / 2.0;
                [
                    base[0] + xc * x_axis[0],
                    base[1] + xc * x_axis[1],
                    base[2] + xc * x_axis[2],
                ]
            }
            None => self.layout.frame.point_to_world(u.centre()),
        };
        o.metres(position[0]);
        o.raw(b",");
        o.metres(position[1]);
        match row {
            Some(row) if self.wall.level => o.raw(&row.level_tail),
            _ => {
                o.raw(b",");
                o.metres(position[2]);
                match measured {
                    Some(q) => orientation_between(o, &q),
                    None => o.raw(self.wall.middle(u.facing)),
                }
            }
        }
    }

    /// The box in the wall frame from `x_min`'s value, up to `"supports":[`.
    #[inline]
    fn write_local(&self, o: &mut Out, u: &Unit, row: Option<&RowParts>) {
        o.metres(u.x[0]);
        o.raw(b",\"x_max\":");
        o.metres(u.x[1]);
        match row {
            Some(row) => o.raw(&row.local_tail),
            None => o.local_yz(u.y, u.z),
        }
    }

    /// The ids of the units that carry `u`, and the end of `supports`.
    #[inline]
    fn write_supports(&self, o: &mut Out, u: &Unit) {
        o.ids(self.unit_ids, self.layout.supports_of(u));
        o.raw(b"]");
    }

    /// A lintel's `openings`; nothing for other units.
    #[inline]
    fn write_openings(&self, o: &mut Out, u: &Unit) {
        let layout = self.layout;
        let spanned = &layout.lintel_openings[u.openings.start as usize..u.openings.end as usize];
        if spanned.is_empty() {
            return;
        }
        o.raw(b",\"openings\":[");
        for (i, &op) in spanned.iter().enumerate() {
            if i > 0 {
                o.raw(b",");
            }
            o.string(&layout.openings[op as usize].id);
        }
        o.raw(b"]");
    }
}

impl SharedParts<'_> {
    /// A raked unit's `cut_planes`, each through its point nearest the unit's centre;
    /// nothing for other units.
    #[inline]
    fn write_cut_planes(&self, o: &mut Out, u: &Unit) {
        let layout = self.layout;
        let planes = &layout.cut_planes[u.cut_planes.start as usize..u.cut_planes.end as usize];
        if planes.is_empty() {
            return;
        }
        o.raw(b",\"cut_planes\":[");
        let centre = u.centre();
        for (i, &p) in planes.iter().enumerate() {
            if i > 0 {
                o.raw(b",");
            }
            let clip = &layout.clips[p as usize];
            let beyond = clip.beyond(centre);
            let foot = [0, 1, 2].map(|k| centre[k] - beyond * clip.normal[k]);
            o.plane(&layout.frame, foot, clip.normal);
        }
        o.raw(b"]");
    }
}

/// The sequence's `entries`, the ids of a course a line.
fn write_sequence(o: &mut Out, layout: &WallLayout, ids: &UnitIds, entries: Range<usize>) {
    let course_of = |i: usize| layout.units[layout.sequence[i] as usize].course;
    let mut course = entries.start.checked_sub(1).map(course_of);
    for i in entries {
        let here = course_of(i);
        if course != Some(here) {
            o.raw(if i == 0 { b"\n    " } else { b",\n    " });
            course = Some(here);
        } else {
            o.raw(b",");
        }
        o.id(ids.of(layout.sequence[i]));
    }
}

/// The strategy and what its order asks.
fn write_laying(o: &mut Out, rules: &AsmRep, layout: &WallLayout) {
    let laying = &layout.laying;
    o.raw(b"  \"laying\": {\"strategy\":");
    o.string(rules.sequence.strategy.name());
    o.raw(b",\"travel\":");
    o.metres(laying.travel);
    o.raw(b",\"stations\":");
    o.uint(laying.stations as u64);
    o.raw(b",\"moves\":");
    o.uint(laying.moves() as u64);
    o.raw(b",\"lead_ahead\":");
    o.uint(laying.lead_ahead as u64);
    o.raw(b"},\n");
}

/// For each unit of `courses`, the units that must be laid before it: what carries it (a
/// lintel's: the units under its bearings). No strategy adds to it.
fn write_precedence(o: &mut Out, layout: &WallLayout, ids: &UnitIds, courses: Range<usize>) {
    let mut any = units_before(layout, courses.start);
    for course in &layout.courses[courses] {
        // A course a line; a course may be empty (a levelling course cut away under a sill).
        let mut line_open = false;
        for i in course.units.clone() {
            let u = &layout.units[i as usize];
            o.raw(match (any, line_open) {
                (false, _) => b"\n    ",
                (true, false) => b",\n    ",
                (true, true) => b",",
            });
            (any, line_open) = (true, true);
            o.id(ids.of(i));
            o.raw(b":[");
            o.ids(ids, layout.supports_of(u));
            o.raw(b"]");
        }
    }
}

fn write_gaps(o: &mut Out, layout: &WallLayout) {
    o.raw(b"  \"gaps\": [");
    for (i, g) in layout.gaps.iter().enumerate() {
        o.raw(if i == 0 {
            b"\n    {\"course\":"
        } else {
            b",\n    {\"course\":"
        });
        o.uint(g.course as u64);
        o.raw(match g.kind {
            GapKind::Shift => b",\"kind\":\"shift\",\"x_min\":",
            GapKind::Pier => b",\"kind\":\"pier\",\"x_min\":",
            GapKind::Rake => b",\"kind\":\"rake\",\"x_min\":",
        });
        o.metres(g.x_min);
        o.raw(b",\"x_max\":");
        o.metres(g.x_max);
        o.raw(b"}");
    }
    o.raw(if layout.gaps.is_empty() {
        b"],\n"
    } else {
        b"\n  ],\n"
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::strategy::{Just, Strategy};
    use proptest::{arbitrary::any, prop_oneof};

    fn fixed(v: f64, d: u32) -> String {
        let bytes = match d {
            6 => bytes_of(|o| o.fixed::<6>(v)),
            _ => bytes_of(|o| o.fixed::<9>(v)),
        };
        String::from_utf8(bytes).unwrap()
    }

    #[test]
    fn numbers_are_rounded_to_fixed_decimals_without_trailing_zeros_or_negative_zero() {
        assert_eq!(fixed(0.24, 6), "0.24");
        assert_eq!(fixed(11.3240381056766, 6), "11.324038");
        assert_eq!(fixed(-0.0000001, 6), "0");
        assert_eq!(fixed(-2.5, 6), "-2.5");
        assert_eq!(fixed(6.0, 6), "6");
        assert_eq!(fixed(0.000001, 6), "0.000001");
        assert_eq!(fixed(0.25881904510252074, 9), "0.258819045");
        assert_eq!(fixed(f64::NAN, 6), "null");
    }

    /// The documented rule spelled with the standard library: `value × 10^d` rounded half away
    /// from zero by `f64::round`, printed by `format!` with `d` decimals, trailing zeros and a
    /// bare point dropped, −0 as 0; `null` where the scaled value is not below 4·10^15.
    fn reference(value: f64, d: u32) -> String {
        let scaled = value * 10f64.powi(d as i32);
        if !scaled.is_finite() || scaled.abs() >= 4e15 {
            return "null".into();
        }
        let n = scaled.round() as i64;
        let unit = 10i64.pow(d);
        let sign = if n < 0 { "-" } else { "" };
        let (whole, frac) = (n.abs() / unit, n.abs() % unit);
        let text = format!("{sign}{whole}.{frac:0width$}", width = d as usize);
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    }

    /// Values whose scaled form is near a rounding tie: `(k + 0.5 + ε) / 10^d`.
    fn near_ties(d: u32) -> impl Strategy<Value = f64> {
        let unit = 10f64.powi(d as i32);
        let k = prop_oneof![-1e3f64..1e3, -1e9f64..1e9, -4e15f64..4e15];
        (k, -2i32..=2).prop_map(move |(k, ulps)| {
            let tie = (k.trunc() + 0.5) / unit;
            let step = tie.abs().max(f64::MIN_POSITIVE) * f64::EPSILON;
            tie + f64::from(ulps) * step
        })
    }

    /// Lengths (m) and directions as the writer meets them, and the awkward rest: any f64
    /// (NaN, infinities, subnormals), both zeros, values around the 4·10^15 limit.
    fn values(d: u32) -> impl Strategy<Value = f64> {
        let limit = 4e15 / 10f64.powi(d as i32);
        prop_oneof![
            -1e4f64..1e4,
            -1.0f64..1.0,
            any::<f64>(),
            Just(0.0),
            Just(-0.0),
            -1e-5f64..1e-5,
            (0.99 * limit)..(1.01 * limit),
            -(1.01 * limit)..-(0.99 * limit),
            near_ties(d),
        ]
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(20_000))]

        #[test]
        fn fixed_lengths_follow_the_documented_rounding(v in values(LENGTH_DECIMALS)) {
            proptest::prop_assert_eq!(fixed(v, LENGTH_DECIMALS), reference(v, LENGTH_DECIMALS));
        }

        #[test]
        fn fixed_directions_follow_the_documented_rounding(v in values(DIRECTION_DECIMALS)) {
            proptest::prop_assert_eq!(fixed(v, DIRECTION_DECIMALS), reference(v, DIRECTION_DECIMALS));
        }

        /// Away from a tie (where `format!` rounds the exact binary value half to even, and we
        /// round the scaled product half away from zero), the result is `format!`'s.
        #[test]
        fn fixed_agrees_with_format_away_from_ties(
            v in prop_oneof![-1e4f64..1e4, -1.0f64..1.0, -1e-5f64..1e-5, -1e7f64..1e7]
        ) {
            let scaled = v * 1e6;
            let tie_distance = (scaled.abs().fract() - 0.5).abs();
            proptest::prop_assume!(scaled.abs() < 4e15 && tie_distance > 2.0 * scaled.abs() * f64::EPSILON);
            let formatted = format!("{v:.6}");
            let trimmed = formatted.trim_end_matches('0').trim_end_matches('.');
            let expected = if trimmed == "-0" { "0" } else { trimmed };
            proptest::prop_assert_eq!(fixed(v, LENGTH_DECIMALS), expected);
        }
    }

    #[test]
    fn sha256_of_nothing_is_the_known_digest() {
        assert_eq!(
            sha256_hex(b""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
        );
    }
}
