//! A large, deterministic IFC4 model for the reader's benchmark: `walls` walls on a grid, each
//! rotated, with an axis, a material layer set usage, a window opening with its IfcWindow, a
//! property set (data the reader indexes but never decodes, as in real exports), and every
//! other wall a column touching its end.

use std::fmt::Write as _;
use std::io::Write;

/// A GlobalId-shaped (22 characters of the IFC base-64 alphabet) id, unique per `n`.
pub fn guid(n: usize) -> String {
    const ALPHABET: &[u8] = b"0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";
    let mut s = String::with_capacity(22);
    let mut x = (n as u128).wrapping_mul(0x9E37_79B9_7F4A_7C15_F39C_C060_5CED_C835) | 1;
    for _ in 0..22 {
        s.push(char::from(ALPHABET[(x % 64) as usize]));
        x /= 64;
        if x == 0 {
            x = n as u128 + 7;
        }
    }
    s
}

/// Writes the model to `out`; returns the number of walls.
pub fn write_model(out: &mut impl Write, walls: usize) -> std::io::Result<usize> {
    let mut s = String::with_capacity(1 << 20);
    s.push_str(
        "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('ViewDefinition [DesignTransferView]'),'2;1');\n\
         FILE_NAME('bench.ifc','2026-01-01T00:00:00',('asmrep'),('asmrep'),'asmrep bench','asmrep bench','');\n\
         FILE_SCHEMA(('IFC4'));\nENDSEC;\nDATA;\n\
         #1=IFCPROJECT('0000000000000000000001',$,'Bench',$,$,$,$,(#7),#2);\n\
         #2=IFCUNITASSIGNMENT((#3,#4));\n#3=IFCSIUNIT(*,.LENGTHUNIT.,.MILLI.,.METRE.);\n\
         #4=IFCSIUNIT(*,.PLANEANGLEUNIT.,$,.RADIAN.);\n#5=IFCCARTESIANPOINT((0.,0.,0.));\n\
         #6=IFCAXIS2PLACEMENT3D(#5,$,$);\n#7=IFCGEOMETRICREPRESENTATIONCONTEXT($,'Model',3,1.E-05,#6,$);\n\
         #8=IFCGEOMETRICREPRESENTATIONSUBCONTEXT('Body','Model',*,*,*,*,#7,$,.MODEL_VIEW.,$);\n\
         #9=IFCGEOMETRICREPRESENTATIONSUBCONTEXT('Axis','Model',*,*,*,*,#7,$,.GRAPH_VIEW.,$);\n\
         #10=IFCLOCALPLACEMENT($,#6);\n\
         #11=IFCBUILDINGSTOREY('0000000000000000000002',$,'Level 0',$,$,#10,$,$,.ELEMENT.,0.);\n\
         #12=IFCDIRECTION((0.,0.,1.));\n#13=IFCMATERIAL('Masonry',$,$);\n\
         #14=IFCMATERIALLAYER(#13,240.,$,$,$,$,$);\n#15=IFCMATERIALLAYERSET((#14),'Brick 240',$);\n",
    );
    let mut next = 100usize;
    let mut id = || {
        next += 1;
        next
    };
    let mut contained = Vec::with_capacity(walls * 3);
    let (length, height, thickness) = (5000.0, 2750.0, 240.0);
    for i in 0..walls {
        let angle = ((i * 37) % 360) as f64 * std::f64::consts::PI / 180.0;
        let (x, y) = ((i % 100) as f64 * 12000.0, (i / 100) as f64 * 12000.0);
        let (c, sn) = (angle.cos(), angle.sin());
        let [p, d, a, pl] = std::array::from_fn(|_| id());
        let _ = write!(
            s,
            "#{p}=IFCCARTESIANPOINT(({x:.1},{y:.1},0.));\n#{d}=IFCDIRECTION(({c},{sn},0.));\n\
             #{a}=IFCAXIS2PLACEMENT3D(#{p},#12,#{d});\n#{pl}=IFCLOCALPLACEMENT(#10,#{a});\n"
        );
        let [fp, fc, pr, ex, br, ap, ac, ar, sh, wall, us, ram] = std::array::from_fn(|_| id());
        let _ = write!(
            s,
            "#{fp}=IFCCARTESIANPOINTLIST2D((({z},{z}),({length:.1},{z}),({length:.1},{thickness:.1}),({z},{thickness:.1}),({z},{z})));\n\
             #{fc}=IFCINDEXEDPOLYCURVE(#{fp},$,.F.);\n#{pr}=IFCARBITRARYCLOSEDPROFILEDEF(.AREA.,$,#{fc});\n\
             #{ex}=IFCEXTRUDEDAREASOLID(#{pr},$,#12,{height:.1});\n\
             #{br}=IFCSHAPEREPRESENTATION(#8,'Body','SweptSolid',(#{ex}));\n\
             #{ap}=IFCCARTESIANPOINTLIST2D((({z},{z}),({length:.1},{z})));\n#{ac}=IFCINDEXEDPOLYCURVE(#{ap},$,.F.);\n\
             #{ar}=IFCSHAPEREPRESENTATION(#9,'Axis','Curve2D',(#{ac}));\n#{sh}=IFCPRODUCTDEFINITIONSHAPE($,$,(#{br},#{ar}));\n\
             #{wall}=IFCWALL('{g}',$,'Wall-{i}','Generated wall /* not a comment */ with an escaped '' quote',$,#{pl},#{sh},$,.STANDARD.);\n\
             #{us}=IFCMATERIALLAYERSETUSAGE(#15,.AXIS2.,.POSITIVE.,0.,$);\n\
             #{ram}=IFCRELASSOCIATESMATERIAL('{gm}',$,$,$,(#{wall}),#{us});\n",
            z = "0.",
            g = guid(4 * i),
            gm = guid(4 * i + 1),
        );
        contained.push(wall);
        let props: Vec<usize> = (0..6).map(|_| id()).collect();
        for (k, prop) in props.iter().enumerate() {
            let _ = writeln!(
                s,
                "#{prop}=IFCPROPERTYSINGLEVALUE('Property{k}','Generated property {k} of wall {i}',IFCLABEL('value {k}; with text'),$);"
            );
        }
        let [pset, rdp] = std::array::from_fn(|_| id());
        let list: Vec<String> = props.iter().map(|p| format!("#{p}")).collect();
        let _ = write!(
            s,
            "#{pset}=IFCPROPERTYSET('{gp}',$,'Pset_WallCommon',$,({}));\n\
             #{rdp}=IFCRELDEFINESBYPROPERTIES('{gr}',$,$,$,(#{wall}),#{pset});\n",
            list.join(","),
            gp = guid(4 * i + 2),
            gr = guid(4 * i + 3),
        );
        // A window opening relative to the wall, overshooting both faces.
        let (ox, oz, ow, oh) = (1000.0 + (i % 7) as f64 * 250.0, 900.0, 1200.0, 1250.0);
        let [op, oa, ol, ofp, ofc, opr, oex, obr, osh, opening, rv] = std::array::from_fn(|_| id());
        let _ = write!(
            s,
            "#{op}=IFCCARTESIANPOINT(({ox:.1},-50.,{oz:.1}));\n#{oa}=IFCAXIS2PLACEMENT3D(#{op},$,$);\n\
             #{ol}=IFCLOCALPLACEMENT(#{pl},#{oa});\n\
             #{ofp}=IFCCARTESIANPOINTLIST2D(((0.,0.),({ow:.1},0.),({ow:.1},340.),(0.,340.),(0.,0.)));\n\
             #{ofc}=IFCINDEXEDPOLYCURVE(#{ofp},$,.F.);\n#{opr}=IFCARBITRARYCLOSEDPROFILEDEF(.AREA.,$,#{ofc});\n\
             #{oex}=IFCEXTRUDEDAREASOLID(#{opr},$,#12,{oh:.1});\n\
             #{obr}=IFCSHAPEREPRESENTATION(#8,'Body','SweptSolid',(#{oex}));\n\
             #{osh}=IFCPRODUCTDEFINITIONSHAPE($,$,(#{obr}));\n\
             #{opening}=IFCOPENINGELEMENT('{g1}',$,'Opening-{i}',$,$,#{ol},#{osh},$,.OPENING.);\n\
             #{rv}=IFCRELVOIDSELEMENT('{g2}',$,$,$,#{wall},#{opening});\n",
            g1 = guid(1_000_000 + 4 * i),
            g2 = guid(1_000_000 + 4 * i + 1),
        );
        let [wa, wl, window, rf] = std::array::from_fn(|_| id());
        let _ = write!(
            s,
            "#{wa}=IFCAXIS2PLACEMENT3D(#5,$,$);\n#{wl}=IFCLOCALPLACEMENT(#{ol},#{wa});\n\
             #{window}=IFCWINDOW('{g3}',$,'Window-{i}',$,$,#{wl},$,$,{oh:.1},{ow:.1},.WINDOW.,$,$);\n\
             #{rf}=IFCRELFILLSELEMENT('{g4}',$,$,$,#{opening},#{window});\n",
            g3 = guid(1_000_000 + 4 * i + 2),
            g4 = guid(1_000_000 + 4 * i + 3),
        );
        contained.push(window);
        if i % 2 == 0 {
            let [cp, ca, cl, c2, cpa, cpr, cex, cbr, csh, column] = std::array::from_fn(|_| id());
            let _ = write!(
                s,
                "#{cp}=IFCCARTESIANPOINT(({cx:.1},120.,0.));\n#{ca}=IFCAXIS2PLACEMENT3D(#{cp},$,$);\n\
                 #{cl}=IFCLOCALPLACEMENT(#{pl},#{ca});\n#{c2}=IFCCARTESIANPOINT((0.,0.));\n\
                 #{cpa}=IFCAXIS2PLACEMENT2D(#{c2},$);\n#{cpr}=IFCRECTANGLEPROFILEDEF(.AREA.,$,#{cpa},300.,300.);\n\
                 #{cex}=IFCEXTRUDEDAREASOLID(#{cpr},$,#12,{height:.1});\n\
                 #{cbr}=IFCSHAPEREPRESENTATION(#8,'Body','SweptSolid',(#{cex}));\n\
                 #{csh}=IFCPRODUCTDEFINITIONSHAPE($,$,(#{cbr}));\n\
                 #{column}=IFCCOLUMN('{g5}',$,'Column-{i}',$,$,#{cl},#{csh},$,.COLUMN.);\n",
                cx = length + 150.0,
                g5 = guid(2_000_000 + i),
            );
            contained.push(column);
        }
        if s.len() > 1 << 20 {
            out.write_all(s.as_bytes())?;
            s.clear();
        }
    }
    let list: Vec<String> = contained.iter().map(|c| format!("#{c}")).collect();
    let _ = write!(
        s,
        "#{}=IFCRELCONTAINEDINSPATIALSTRUCTURE('0000000000000000000003',$,$,$,({}),#11);\nENDSEC;\nEND-ISO-10303-21;\n",
        id(),
        list.join(",")
    );
    out.write_all(s.as_bytes())?;
    Ok(walls)
}
