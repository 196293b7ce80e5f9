//! Property tests of the IFC reader: what it recovers from models built with known geometry,
//! and that no input makes it panic or hang.

use asmrep::elem::ifc::{extract, ExtractOptions};
use asmrep::elem::step::{List, StepFile, StepStr, Value};
use proptest::prelude::*;

/// Encodes `s` as the body of a STEP string: `''`, `\\`, and `\X2\…\X0\` for non-ASCII.
fn encode(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        match c {
            '\'' => out.push_str("''"),
            '\\' => out.push_str("\\\\"),
            ' '..='~' => out.push(c),
            _ => {
                out.push_str("\\X2\\");
                let mut units = [0u16; 2];
                for u in c.encode_utf16(&mut units) {
                    out.push_str(&format!("{u:04X}"));
                }
                out.push_str("\\X0\\");
            }
        }
    }
    out
}

/// One wall (length `l`, height `h`, thickness `t`, mm in the file times `unit_mm`) placed at
/// `origin` rotated by `angle` about z, with a RefDirection scaled by `ref_scale` and tilted by
/// `tilt` out of the plane (both must be undone by the reader), an opening at `(ox, oz)` of
/// `ow × oh`, and a column against its end at a gap of `gap` mm.
#[allow(clippy::too_many_arguments)]
fn model(
    unit: &str,
    unit_mm: f64,
    origin: [f64; 3],
    angle: f64,
    ref_scale: f64,
    tilt: f64,
    size: [f64; 3],
    opening: [f64; 4],
    gap: f64,
) -> String {
    let f = |mm: f64| format!("{:?}", mm / unit_mm);
    let [l, h, t] = size;
    let [ox, oz, ow, oh] = opening;
    let (c, s) = (angle.cos() * ref_scale, angle.sin() * ref_scale);
    format!(
        "ISO-10303-21;\nHEADER;\nFILE_SCHEMA(('IFC4'));\nENDSEC;\nDATA;\n\
         #1=IFCPROJECT('p',$,$,$,$,$,$,$,#2);\n#2=IFCUNITASSIGNMENT((#3));\n#3=IFCSIUNIT(*,.LENGTHUNIT.,{unit},.METRE.);\n\
         #10=IFCCARTESIANPOINT(({},{},{}));\n#11=IFCDIRECTION((0.,0.,3.));\n#12=IFCDIRECTION(({c:?},{s:?},{tilt:?}));\n\
         #13=IFCAXIS2PLACEMENT3D(#10,#11,#12);\n#14=IFCLOCALPLACEMENT($,#13);\n\
         #20=IFCCARTESIANPOINTLIST2D(((0.,0.),({l},0.),({l},{t}),(0.,{t}),(0.,0.)));\n#21=IFCINDEXEDPOLYCURVE(#20,$,.F.);\n\
         #22=IFCARBITRARYCLOSEDPROFILEDEF(.AREA.,$,#21);\n#23=IFCDIRECTION((0.,0.,1.));\n\
         #24=IFCEXTRUDEDAREASOLID(#22,$,#23,{h});\n#25=IFCSHAPEREPRESENTATION($,'Body','SweptSolid',(#24));\n\
         #26=IFCPOLYLINE((#27,#28));\n#27=IFCCARTESIANPOINT((0.,0.));\n#28=IFCCARTESIANPOINT(({l},0.));\n\
         #29=IFCSHAPEREPRESENTATION($,'Axis','Curve2D',(#26));\n#30=IFCPRODUCTDEFINITIONSHAPE($,$,(#25,#29));\n\
         #31=IFCWALL('w',$,'Wall',$,$,#14,#30,$,$);\n\
         #40=IFCCARTESIANPOINT(({},{},{}));\n#41=IFCAXIS2PLACEMENT3D(#40,$,$);\n#42=IFCLOCALPLACEMENT(#14,#41);\n\
         #43=IFCRECTANGLEPROFILEDEF(.AREA.,$,#44,{},{});\n#44=IFCAXIS2PLACEMENT2D(#45,$);\n#45=IFCCARTESIANPOINT(({},{}));\n\
         #46=IFCEXTRUDEDAREASOLID(#43,$,#23,{});\n#47=IFCSHAPEREPRESENTATION($,'Body','SweptSolid',(#46));\n\
         #48=IFCPRODUCTDEFINITIONSHAPE($,$,(#47));\n#49=IFCOPENINGELEMENT('o',$,'Opening',$,$,#42,#48,$,$);\n\
         #50=IFCRELVOIDSELEMENT('v',$,$,$,#31,#49);\n\
         #60=IFCCARTESIANPOINT(({},{},0.));\n#61=IFCAXIS2PLACEMENT3D(#60,$,$);\n#62=IFCLOCALPLACEMENT(#14,#61);\n\
         #63=IFCRECTANGLEPROFILEDEF(.AREA.,$,$,{},{});\n#64=IFCEXTRUDEDAREASOLID(#63,$,#23,{});\n\
         #65=IFCSHAPEREPRESENTATION($,'Body','SweptSolid',(#64));\n#66=IFCPRODUCTDEFINITIONSHAPE($,$,(#65));\n\
         #67=IFCCOLUMN('c',$,'Column',$,$,#62,#66,$,$);\nENDSEC;\nEND-ISO-10303-21;\n",
        f(origin[0]),
        f(origin[1]),
        f(origin[2]),
        // Opening: a box overshooting both faces by 50 mm, its profile centred.
        f(ox),
        f(-50.0),
        f(oz),
        f(ow),
        f(t + 100.0),
        f(ow / 2.0),
        f((t + 100.0) / 2.0),
        f(oh),
        // Column 300 × 300, centred on the wall's thickness, its face `gap` beyond the end.
        f(l + gap + 150.0),
        f(t / 2.0),
        f(300.0),
        f(300.0),
        f(h),
        l = f(l),
        t = f(t),
        h = f(h),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn strings_decode_what_was_encoded(s in "\\PC{0,40}") {
        let encoded = encode(&s);
        prop_assert_eq!(StepStr(encoded.as_bytes()).decode(), s);
    }

    #[test]
    fn arbitrary_bytes_never_panic(data in proptest::collection::vec(any::<u8>(), 0..400)) {
        let mut text = b"ISO-10303-21;HEADER;FILE_SCHEMA(('IFC4'));ENDSEC;DATA;".to_vec();
        text.extend(&data);
        if let Ok(step) = StepFile::parse(text) {
            let _ = extract(&step, &ExtractOptions::default());
        }
    }

    #[test]
    fn arbitrary_parameters_never_panic_or_loop(text in "\\((\\$|\\*|#[0-9]{1,3}|'[a-z']{0,4}'|\\.[A-Z]\\.?|[0-9.E+-]{1,5}|[A-Z]{2,5}\\(|\\(|\\)|,| |/\\*|\\*/){0,30}\\)") {
        if let Ok(list) = List::at(text.as_bytes(), 0) {
            let n = list.iter().take(1000).count();
            prop_assert!(n < 1000);
            for v in list.iter().flatten() {
                if let (Value::List(inner), _) = v {
                    prop_assert!(inner.iter().take(1000).count() < 1000);
                }
            }
        }
    }

    #[test]
    fn walls_are_recovered_in_any_pose_and_unit(
        x in -1.0e5..1.0e5f64, y in -1.0e5..1.0e5f64, z in -5.0e3..5.0e4f64,
        angle in -std::f64::consts::PI..std::f64::consts::PI,
        ref_scale in 0.01..100.0f64, tilt in -5.0..5.0f64,
        l in 1000.0..20000.0f64, h in 500.0..8000.0f64, t in 50.0..600.0f64,
        fx in 0.05..0.5f64, fz in 0.0..0.4f64, fw in 0.1..0.4f64, fh in 0.1..0.5f64,
        gap in -15.0..15.0f64,
        metre in any::<bool>(),
    ) {
        let (unit, unit_mm) = if metre { ("$", 1000.0) } else { (".MILLI.", 1.0) };
        let opening = [fx * l, fz * h, fw * l, fh * h];
        let text = model(unit, unit_mm, [x, y, z], angle, ref_scale, tilt, [l, h, t], opening, gap);
        let step = StepFile::parse(text.into_bytes()).unwrap();
        let extraction = extract(&step, &ExtractOptions::default()).unwrap();
        prop_assert!(!extraction.has_errors(), "{:?}", extraction.diagnostics);
        let rep = &extraction.elem.walls[0];
        let w = &rep.wall;
        let tol = 1e-3;
        for (got, want) in w.origin.iter().zip([x, y, z]) {
            prop_assert!((got - want).abs() < tol, "origin {:?}", w.origin);
        }
        prop_assert!((w.x_axis[0] - angle.cos()).abs() < 1e-9 && (w.x_axis[1] - angle.sin()).abs() < 1e-9);
        prop_assert!((w.length - l).abs() < tol && (w.height - h).abs() < tol && (w.thickness - t).abs() < tol);
        let o = &rep.openings[0];
        prop_assert!((o.x_min - opening[0]).abs() < tol && (o.x_max - opening[0] - opening[2]).abs() < tol);
        prop_assert!((o.z_min - opening[1]).abs() < tol && (o.z_max - opening[1] - opening[3]).abs() < tol);
        let r = rep.reference.as_ref().expect("the column touches the end");
        prop_assert!((r.face_x - (l + gap)).abs() < tol && (r.offset - gap).abs() < tol, "{r:?}");
        prop_assert!((r.centroid[2] - (z + h / 2.0)).abs() < tol);
    }
}
