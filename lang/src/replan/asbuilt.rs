//! The as-built measurement file (`asmrep.asbuilt/1`): what a robot or a surveyor measured of the
//! units laid so far, and of course heights. Its JSON Schema is `asmc schema as-built`.

use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Span};
use crate::source::{LineCol, LineIndex};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The format tag of an as-built file.
pub const ASBUILT_FORMAT: &str = "asmrep.asbuilt/1";

/// What was laid: the units (each as planned, or with its measured pose) and, optionally,
/// measured course tops. Poses are in the spec's world frame and unit (metres).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AsBuilt {
    /// Always `"asmrep.asbuilt/1"`.
    pub format: String,
    /// The units laid. A unit not listed is not laid yet; one listed without a pose was laid as
    /// planned.
    pub units: Vec<MeasuredUnit>,
    /// Measured course tops; a course not listed takes its top from its measured units.
    #[serde(default)]
    pub courses: Vec<MeasuredCourse>,
}

/// One unit laid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MeasuredUnit {
    /// The unit's id in the spec (`c2u4`).
    pub id: String,
    /// Its measured centroid, world coordinates, metres; with `orientation`, or neither.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position: Option<[f64; 3]>,
    /// Its measured rotation as a unit quaternion (x, y, z, w); with `position`, or neither.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientation: Option<[f64; 4]>,
}

/// One course's measured top.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MeasuredCourse {
    /// The course, from 0 at the base.
    pub course: u32,
    /// The measured top of its units, world z, metres.
    pub top: f64,
}

/// The JSON Schema of the as-built file, as `asmc schema as-built` prints it.
pub fn json_schema() -> serde_json::Value {
    serde_json::to_value(schemars::schema_for!(AsBuilt)).expect("a schema is plain JSON")
}

/// Reads an as-built file (a byte-order mark is the caller's to strip). A malformed file is one
/// error at the place the reader stopped, naming the JSON path.
pub fn parse(text: &str) -> Result<AsBuilt, Box<Diagnostic>> {
    let mut reader = serde_json::Deserializer::from_str(text);
    let as_built: AsBuilt = serde_path_to_error::deserialize(&mut reader).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        let index = LineIndex::new(text);
        let at = index
            .offset(
                text,
                LineCol {
                    line: inner.line().max(1),
                    column: inner.column().max(1),
                },
            )
            .min(text.len());
        let before = text[..at].chars().next_back().map_or(0, char::len_utf8);
        bad_file(Span::new(at - before, at), format!("at `{path}`: {inner}"))
    })?;
    if as_built.format != ASBUILT_FORMAT {
        let span = text
            .find("\"format\"")
            .map_or(Span::new(0, text.len().min(1)), |at| Span::new(at, at + 8));
        return Err(bad_file(
            span,
            format!(
                "at `format`: {:?} is not an as-built format (expected {ASBUILT_FORMAT:?})",
                as_built.format
            ),
        ));
    }
    Ok(as_built)
}

fn bad_file(span: Span, message: String) -> Box<Diagnostic> {
    Box::new(
        Diagnostic::error(Code::E0801, span, format!("not an as-built file: {message}"))
            .with_hint("`asmc schema as-built` prints the JSON Schema of this format"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_unit_with_a_pose_and_one_as_planned_read() {
        let text = r#"{"format": "asmrep.asbuilt/1", "units": [{"id": "c0u0"},
            {"id": "c2u4", "position": [1, 2, 3], "orientation": [0, 0, 0, 1]}],
            "courses": [{"course": 1, "top": 0.16}]}"#;
        let a = parse(text).unwrap();
        assert_eq!(a.units.len(), 2);
        assert_eq!(a.units[1].orientation, Some([0.0, 0.0, 0.0, 1.0]));
        assert_eq!(a.courses[0].course, 1);
    }

    #[test]
    fn errors_name_the_json_path() {
        let e =
            parse(r#"{"format": "asmrep.asbuilt/1", "units": [{"id": "c0u0", "pos": [1]}]}"#).unwrap_err();
        assert!(
            e.message.contains("at `units[0].pos`: unknown field"),
            "{}",
            e.message
        );
        let e = parse(r#"{"format": "asmrep.asbuilt/1", "units": [{"id": "c0u0", "position": [1, 2]}]}"#)
            .unwrap_err();
        assert!(e.message.contains("units[0].position"), "{}", e.message);
        let e = parse(r#"{"format": "asmrep.taskspec/1", "units": []}"#).unwrap_err();
        assert!(e.message.contains("at `format`"), "{}", e.message);
        let e = parse("").unwrap_err();
        assert_eq!(e.code, Code::E0801);
    }
}
