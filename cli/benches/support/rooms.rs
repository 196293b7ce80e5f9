//! A generated building for `asmc build`'s benchmark, in the style of the reader's benchmark
//! model (`lang/benches/support`), whose GlobalIds it shares.

use super::support::guid;
use std::fmt::Write as _;
use std::io::Write;

/// Writes a building of `storeys` storeys of `rooms` rooms each to `out`: every room four
/// 115 mm walls on centre lines 4875 × 3625 mm apart (outside 4990 × 3740, on the NF module),
/// 2750 mm high, meeting at square corners; one window a room. Storeys 2950 mm apart, each an
/// IfcBuildingStorey holding its walls. Returns the number of walls.
pub fn write_rooms(out: &mut impl Write, storeys: usize, rooms: usize) -> std::io::Result<usize> {
    let mut s = String::with_capacity(1 << 20);
    s.push_str(
        "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('ViewDefinition [DesignTransferView]'),'2;1');\n\
         FILE_NAME('rooms.ifc','2026-01-01T00:00:00',('asmrep'),('asmrep'),'asmrep bench','asmrep bench','');\n\
         FILE_SCHEMA(('IFC4'));\nENDSEC;\nDATA;\n\
         #1=IFCPROJECT('0000000000000000000001',$,'Rooms',$,$,$,$,(#7),#2);\n\
         #2=IFCUNITASSIGNMENT((#3,#4));\n#3=IFCSIUNIT(*,.LENGTHUNIT.,.MILLI.,.METRE.);\n\
         #4=IFCSIUNIT(*,.PLANEANGLEUNIT.,$,.RADIAN.);\n#5=IFCCARTESIANPOINT((0.,0.,0.));\n\
         #6=IFCAXIS2PLACEMENT3D(#5,$,$);\n#7=IFCGEOMETRICREPRESENTATIONCONTEXT($,'Model',3,1.E-05,#6,$);\n\
         #8=IFCGEOMETRICREPRESENTATIONSUBCONTEXT('Body','Model',*,*,*,*,#7,$,.MODEL_VIEW.,$);\n\
         #9=IFCGEOMETRICREPRESENTATIONSUBCONTEXT('Axis','Model',*,*,*,*,#7,$,.GRAPH_VIEW.,$);\n\
         #10=IFCLOCALPLACEMENT($,#6);\n#12=IFCDIRECTION((0.,0.,1.));\n",
    );
    let mut next = 100usize;
    let mut id = || {
        next += 1;
        next
    };
    let (w, d, height, thickness, storey_height) = (4875.0, 3625.0, 2750.0, 115.0, 2950.0);
    let per_row = (rooms as f64).sqrt().ceil().max(1.0) as usize;
    let mut walls = 0;
    let mut contained_rels = Vec::new();
    for storey in 0..storeys {
        let z = storey as f64 * storey_height;
        let [sp, sa, sl, st] = std::array::from_fn(|_| id());
        let _ = write!(
            s,
            "#{sp}=IFCCARTESIANPOINT((0.,0.,{z:.1}));\n#{sa}=IFCAXIS2PLACEMENT3D(#{sp},$,$);\n\
             #{sl}=IFCLOCALPLACEMENT(#10,#{sa});\n\
             #{st}=IFCBUILDINGSTOREY('{g}',$,'Level {storey}',$,$,#{sl},$,$,.ELEMENT.,{z:.1});\n",
            g = guid(3_000_000 + storey),
        );
        let mut contained = Vec::new();
        for room in 0..rooms {
            let (ox, oy) = ((room % per_row) as f64 * 7000.0, (room / per_row) as f64 * 6000.0);
            // Centre lines: S, E, N, W, each from one corner to the next, counterclockwise.
            let corners = [(ox, oy), (ox + w, oy), (ox + w, oy + d), (ox, oy + d)];
            for k in 0..4 {
                let (x0, y0) = corners[k];
                let (x1, y1) = corners[(k + 1) % 4];
                let length = (x1 - x0).hypot(y1 - y0);
                let (c, sn) = ((x1 - x0) / length, (y1 - y0) / length);
                let [p, dir, a, pl] = std::array::from_fn(|_| id());
                let _ = write!(
                    s,
                    "#{p}=IFCCARTESIANPOINT(({x0:.1},{y0:.1},0.));\n#{dir}=IFCDIRECTION(({c},{sn},0.));\n\
                     #{a}=IFCAXIS2PLACEMENT3D(#{p},#12,#{dir});\n#{pl}=IFCLOCALPLACEMENT(#{sl},#{a});\n"
                );
                let half = thickness / 2.0;
                let [fp, fc, pr, ex, br, ap, ac, ar, sh, wall] = std::array::from_fn(|_| id());
                let _ = write!(
                    s,
                    "#{fp}=IFCCARTESIANPOINTLIST2D(((0.,{m}),({length:.1},{m}),({length:.1},{half:.1}),(0.,{half:.1}),(0.,{m})));\n\
                     #{fc}=IFCINDEXEDPOLYCURVE(#{fp},$,.F.);\n#{pr}=IFCARBITRARYCLOSEDPROFILEDEF(.AREA.,$,#{fc});\n\
                     #{ex}=IFCEXTRUDEDAREASOLID(#{pr},$,#12,{height:.1});\n\
                     #{br}=IFCSHAPEREPRESENTATION(#8,'Body','SweptSolid',(#{ex}));\n\
                     #{ap}=IFCCARTESIANPOINTLIST2D(((0.,0.),({length:.1},0.)));\n#{ac}=IFCINDEXEDPOLYCURVE(#{ap},$,.F.);\n\
                     #{ar}=IFCSHAPEREPRESENTATION(#9,'Axis','Curve2D',(#{ac}));\n#{sh}=IFCPRODUCTDEFINITIONSHAPE($,$,(#{br},#{ar}));\n\
                     #{wall}=IFCWALL('{g}',$,'Wall-{storey}-{room}-{k}',$,$,#{pl},#{sh},$,.STANDARD.);\n",
                    m = -half,
                    g = guid(4_000_000 + walls),
                );
                contained.push(wall);
                // A window in the south wall: 1010 wide, sill 900, head 2150.
                if k == 0 {
                    let [op, oa, ol, ofp, ofc, opr, oex, obr, osh, opening, rv] =
                        std::array::from_fn(|_| id());
                    let _ = write!(
                        s,
                        "#{op}=IFCCARTESIANPOINT((1870.,{y:.1},900.));\n#{oa}=IFCAXIS2PLACEMENT3D(#{op},$,$);\n\
                         #{ol}=IFCLOCALPLACEMENT(#{pl},#{oa});\n\
                         #{ofp}=IFCCARTESIANPOINTLIST2D(((0.,0.),(1010.,0.),(1010.,{t:.1}),(0.,{t:.1}),(0.,0.)));\n\
                         #{ofc}=IFCINDEXEDPOLYCURVE(#{ofp},$,.F.);\n#{opr}=IFCARBITRARYCLOSEDPROFILEDEF(.AREA.,$,#{ofc});\n\
                         #{oex}=IFCEXTRUDEDAREASOLID(#{opr},$,#12,1250.);\n\
                         #{obr}=IFCSHAPEREPRESENTATION(#8,'Body','SweptSolid',(#{oex}));\n\
                         #{osh}=IFCPRODUCTDEFINITIONSHAPE($,$,(#{obr}));\n\
                         #{opening}=IFCOPENINGELEMENT('{g1}',$,'Opening-{storey}-{room}',$,$,#{ol},#{osh},$,.OPENING.);\n\
                         #{rv}=IFCRELVOIDSELEMENT('{g2}',$,$,$,#{wall},#{opening});\n",
                        y = -half - 50.0,
                        t = thickness + 100.0,
                        g1 = guid(5_000_000 + 2 * walls),
                        g2 = guid(5_000_000 + 2 * walls + 1),
                    );
                }
                walls += 1;
            }
            if s.len() > 1 << 20 {
                out.write_all(s.as_bytes())?;
                s.clear();
            }
        }
        contained_rels.push((st, contained));
    }
    for (k, (storey, contained)) in contained_rels.iter().enumerate() {
        let list: Vec<String> = contained.iter().map(|c| format!("#{c}")).collect();
        let _ = writeln!(
            s,
            "#{}=IFCRELCONTAINEDINSPATIALSTRUCTURE('{}',$,$,$,({}),#{storey});",
            id(),
            guid(6_000_000 + k),
            list.join(",")
        );
    }
    s.push_str("ENDSEC;\nEND-ISO-10303-21;\n");
    out.write_all(s.as_bytes())?;
    Ok(walls)
}
