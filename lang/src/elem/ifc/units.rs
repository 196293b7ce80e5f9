//! The project's units: IfcProject.UnitsInContext → IfcUnitAssignment → the LENGTHUNIT and
//! PLANEANGLEUNIT, each an IfcSIUnit (with its prefix) or an IfcConversionBasedUnit (foot,
//! inch, degree) over one.

use super::attr::{ent, Ent};
use crate::diagnostic::{Diagnostic, Span};
use crate::elem::codes;
use crate::elem::step::StepFile;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Units {
    /// One file length unit in metres.
    pub length_m: f64,
    /// One file plane-angle unit in radians.
    pub angle_rad: f64,
}

impl Units {
    /// One file length unit in millimetres.
    pub fn mm(&self) -> f64 {
        self.length_m * 1000.0
    }
}

const PROJECTS: &[&str] = &["IFCPROJECT"];

/// Reads the units of the (first) IfcProject. A file without a project or without a length
/// unit gets metres (as IFC's default SI unit) and a warning in `warnings`.
pub fn project_units(step: &StepFile, warnings: &mut Vec<Diagnostic>) -> Result<Units, Diagnostic> {
    let mut units = Units {
        length_m: 1.0,
        angle_rad: 1.0,
    };
    let Some(project) = step.instances_of(PROJECTS).next() else {
        warnings.push(
            Diagnostic::warning(
                codes::NO_LENGTH_UNIT,
                Span::new(0, 12),
                "the file has no IFCPROJECT: lengths are read as metres",
            )
            .with_hint("a complete IFC export has one IfcProject with its units"),
        );
        return Ok(units);
    };
    let project = ent(step, project.id, None)?;
    let mut found_length = false;
    if let Some(assignment) = project.opt_follow(step, 8, "UnitsInContext", &["IFCUNITASSIGNMENT"])? {
        for (id, span) in assignment.refs(0, "Units")? {
            let unit = assignment.follow_item(step, id, span)?;
            match unit_type(&unit)? {
                Some("LENGTHUNIT") => {
                    units.length_m = unit_scale(step, &unit)?;
                    found_length = true;
                }
                Some("PLANEANGLEUNIT") => units.angle_rad = unit_scale(step, &unit)?,
                _ => {}
            }
        }
    }
    if !found_length {
        warnings.push(
            Diagnostic::warning(
                codes::NO_LENGTH_UNIT,
                project.inst.head_span(),
                "the project defines no length unit: lengths are read as metres",
            )
            .with_hint("add an IfcSIUnit(*,.LENGTHUNIT.,…) to the project's IfcUnitAssignment"),
        );
    }
    Ok(units)
}

/// The UnitType of a named unit (`None` for derived and monetary units, which we ignore).
fn unit_type<'f>(unit: &Ent<'f>) -> Result<Option<&'f str>, Diagnostic> {
    if unit.is(&[
        "IFCSIUNIT",
        "IFCCONVERSIONBASEDUNIT",
        "IFCCONVERSIONBASEDUNITWITHOFFSET",
        "IFCCONTEXTDEPENDENTUNIT",
    ]) {
        unit.opt_enum(1, "UnitType")
    } else {
        Ok(None)
    }
}

/// The size of `unit` in SI base units (metres, radians).
fn unit_scale(step: &StepFile, unit: &Ent<'_>) -> Result<f64, Diagnostic> {
    if unit.is(&["IFCSIUNIT"]) {
        let prefix = unit.opt_enum(2, "Prefix")?;
        return match prefix.map(si_prefix) {
            None => Ok(1.0),
            Some(Some(factor)) => Ok(factor),
            Some(None) => Err(unit.error(
                2,
                "Prefix",
                format_args!("`.{}.` is not an SI prefix", prefix.unwrap_or("")),
            )),
        };
    }
    if unit.is(&["IFCCONVERSIONBASEDUNIT", "IFCCONVERSIONBASEDUNITWITHOFFSET"]) {
        let measure = unit.follow(step, 3, "ConversionFactor", &["IFCMEASUREWITHUNIT"])?;
        let value = measure.real(0, "ValueComponent")?;
        let base = measure.follow(step, 1, "UnitComponent", &[])?;
        return Ok(value * unit_scale(step, &base)?);
    }
    Err(unit.error(
        1,
        "UnitType",
        "is given by a unit this reader does not convert (use an IfcSIUnit or IfcConversionBasedUnit)",
    ))
}

fn si_prefix(prefix: &str) -> Option<f64> {
    Some(match prefix {
        "EXA" => 1e18,
        "PETA" => 1e15,
        "TERA" => 1e12,
        "GIGA" => 1e9,
        "MEGA" => 1e6,
        "KILO" => 1e3,
        "HECTO" => 1e2,
        "DECA" => 1e1,
        "DECI" => 1e-1,
        "CENTI" => 1e-2,
        "MILLI" => 1e-3,
        "MICRO" => 1e-6,
        "NANO" => 1e-9,
        "PICO" => 1e-12,
        "FEMTO" => 1e-15,
        "ATTO" => 1e-18,
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn units_of(data: &str) -> (Units, usize) {
        let text =
            format!("ISO-10303-21;HEADER;FILE_SCHEMA(('IFC4'));ENDSEC;DATA;{data}ENDSEC;END-ISO-10303-21;");
        let step = StepFile::parse(text.into_bytes()).unwrap();
        let mut warnings = Vec::new();
        let units = project_units(&step, &mut warnings).unwrap();
        (units, warnings.len())
    }

    const PROJECT: &str = "#1=IFCPROJECT('g',$,$,$,$,$,$,$,#2);";

    #[test]
    fn si_prefixes_and_conversion_based_units() {
        let (mm, _) = units_of(&format!(
            "{PROJECT}#2=IFCUNITASSIGNMENT((#3));#3=IFCSIUNIT(*,.LENGTHUNIT.,.MILLI.,.METRE.);"
        ));
        assert_eq!(mm.length_m, 1e-3);
        let (ft, _) = units_of(&format!(
            "{PROJECT}#2=IFCUNITASSIGNMENT((#3,#6));#3=IFCCONVERSIONBASEDUNIT(#4,.LENGTHUNIT.,'FOOT',#5);\
             #4=IFCDIMENSIONALEXPONENTS(1,0,0,0,0,0,0);#5=IFCMEASUREWITHUNIT(IFCLENGTHMEASURE(0.3048),#7);\
             #6=IFCCONVERSIONBASEDUNIT(#4,.PLANEANGLEUNIT.,'DEGREE',#8);#7=IFCSIUNIT(*,.LENGTHUNIT.,$,.METRE.);\
             #8=IFCMEASUREWITHUNIT(IFCPLANEANGLEMEASURE(0.017453292519943295),#9);#9=IFCSIUNIT(*,.PLANEANGLEUNIT.,$,.RADIAN.);"
        ));
        assert_eq!(ft.length_m, 0.3048);
        assert!((ft.angle_rad - std::f64::consts::PI / 180.0).abs() < 1e-15);
    }

    #[test]
    fn missing_units_warn_and_use_metres() {
        let (u, warnings) = units_of("#5=IFCWALL('x',$,$,$,$,$,$,$,$);");
        assert_eq!((u.length_m, warnings), (1.0, 1));
        let (u, warnings) = units_of(&format!("{PROJECT}#2=IFCUNITASSIGNMENT(());"));
        assert_eq!((u.length_m, warnings), (1.0, 1));
    }
}
