//! The ElemRep `G = (E, O, R)` of the paper (§3.1): one wall, its openings and the structure
//! it is laid against. Global coordinates and all lengths in millimetres.
//!
//! This is both what `asmc elem` prints and what `asmc compile --elem` reads, so geometry that
//! did not come from IFC can be compiled too.

use serde::{Deserialize, Serialize};

/// What `asmc elem` prints: every wall of one model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ElemFile {
    /// `"IFC2X3"`, `"IFC4"`, `"IFC4X3"`, or `"none"` for hand-written geometry.
    pub schema: String,
    /// The model's length unit in metres (0.001 for mm); the values below are mm regardless.
    pub length_unit_m: f64,
    pub walls: Vec<ElemRep>,
    #[serde(default)]
    pub warnings: Vec<ElemWarning>,
    /// The junctions the model declares between its walls (`IfcRelConnectsPathElements`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub connections: Vec<Connection>,
}

/// Two walls the model says meet, by GlobalId, and where along each (IFC's
/// `IfcConnectionTypeEnum`): the relating wall's end, the related wall's end.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Connection {
    pub relating: String,
    pub related: String,
    pub relating_end: ConnectionEnd,
    pub related_end: ConnectionEnd,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ConnectionEnd {
    AtStart,
    AtEnd,
    AtPath,
    NotDefined,
}

impl ConnectionEnd {
    /// From the STEP enumeration's name (`ATSTART`); anything else is not defined.
    pub fn of_step(name: Option<&str>) -> ConnectionEnd {
        match name {
            Some("ATSTART") => ConnectionEnd::AtStart,
            Some("ATEND") => ConnectionEnd::AtEnd,
            Some("ATPATH") => ConnectionEnd::AtPath,
            _ => ConnectionEnd::NotDefined,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ElemRep {
    pub wall: Wall,
    #[serde(default)]
    pub openings: Vec<Opening>,
    #[serde(default)]
    pub reference: Option<Reference>,
    /// The planes that cut the wall's top (a gable, a sloped top), wall-local; the wall is what
    /// lies inside every one of them and inside its box. Empty for a wall that is a box.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub clips: Vec<ClipPlane>,
}

/// A plane through `point` (wall-local, mm) that keeps what lies where
/// (p − point) · normal ≤ 0; `normal` is a unit vector with an upward part (it cuts a top).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ClipPlane {
    pub point: [f64; 3],
    pub normal: [f64; 3],
}

impl ClipPlane {
    /// How far `p` lies beyond the plane (mm): positive where it is cut away.
    pub fn beyond(&self, p: [f64; 3]) -> f64 {
        (0..3).map(|k| (p[k] - self.point[k]) * self.normal[k]).sum()
    }
}

/// E = (p_e, s_e). The frame: origin at the start of the wall's axis, x along the axis,
/// y across the thickness, z up; the wall occupies x ∈ [0, length], y ∈ [0, thickness],
/// z ∈ [0, height] in it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Wall {
    /// IFC GlobalId (or any unique id for hand-written geometry).
    pub id: String,
    pub name: Option<String>,
    pub ifc_class: String,
    /// The IfcBuildingStorey containing the wall: its name, else its GlobalId; `None` when the
    /// model puts the wall on no storey (or for hand-written geometry that says none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub storey: Option<String>,
    pub origin: [f64; 3],
    pub x_axis: [f64; 3],
    pub y_axis: [f64; 3],
    pub z_axis: [f64; 3],
    pub length: f64,
    pub height: f64,
    pub thickness: f64,
}

/// o_k, as a box in wall-local x and z (its depth is the wall's).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Opening {
    pub id: String,
    pub name: Option<String>,
    /// Id of the window or door filling it.
    pub filling: Option<String>,
    pub x_min: f64,
    pub x_max: f64,
    pub z_min: f64,
    pub z_max: f64,
}

/// R = (c_ref, v_ref, d_offset): the structure the wall is laid against.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    pub id: String,
    pub ifc_class: String,
    /// c_ref, global, mm.
    pub centroid: [f64; 3],
    /// v_ref, the element's normalised axis direction (global).
    pub axis: [f64; 3],
    /// d_offset: signed distance, mm, from the wall end it touches to the touching face
    /// (positive when the face lies outside the wall's length).
    pub offset: f64,
    /// The touching face's position along the wall axis, wall-local x, mm.
    pub face_x: f64,
}

/// A problem the reader worked around (a skipped complex instance, a mitred wall).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ElemWarning {
    /// Stable code, as for every diagnostic.
    pub code: String,
    pub message: String,
    /// The wall concerned, if any.
    #[serde(default)]
    pub wall: Option<String>,
    /// The STEP entity (`#44`) and its 1-based line, if any.
    #[serde(default)]
    pub entity: Option<String>,
    #[serde(default)]
    pub line: Option<usize>,
}
