//! Every length the core prints for a person, one formatter per purpose. All of them round
//! alike ([`decimals`]: half away from zero at a fixed number of decimals, trailing zeros
//! dropped, never `-0`), so one length reads the same wherever two purposes share a precision.
//!
//! | purpose | formatter | precision | example |
//! |---|---|---|---|
//! | a length in a diagnostic message (compiler, IFC reader, verifier) | [`in_message`] | 1 µm, as the spec holds it | `83.333 mm` |
//! | a figure in a message that writes the unit once for several (`spans 10 to 20.5 mm`) | [`figure_in_message`] | 1 µm | `20.5` |
//! | a length written on a drawing (notes, legends) | [`on_drawing`] | 0.1 mm, as a drafter writes | `12.5 mm` |
//! | a drawn figure whose unit is stated once (dimension chains, `240 × 115 × 71 mm`) | [`figure_on_drawing`] | 0.1 mm | `12.5` |
//! | a length on a drawing in US customary units (every figure and note of an imperial sheet) | [`feet_inches`] | 1/16 in, as US builders write | `20'-4 3/8"` |
//! | a number in SVG coordinates (paper or wall millimetres, the scale) | [`svg_number`] | as the drawing needs | `12.25` |
//! | a length in a table headed "mm" (`asmc elem --format table`) | [`in_table`] | 1 µm | `193.675` |
//! | a length in the cut list (CSV), whole tenths of a millimetre | [`in_cut_list`] | 0.1 mm, exact | `135.2` |
//!
//! Not here, on purpose: the canonical `.asm` form, exact fractions that read back to the same
//! value (`crate::syntax::format`'s `length`), and the task spec's numbers, which its streaming
//! writer prints itself without allocating (`crate::spec`).

/// `v` rounded to `places` decimals, without trailing zeros, `-0` as `0`: the rounding every
/// formatter here shares, and the one for numbers that are not lengths (directions).
pub fn decimals(v: f64, places: usize) -> String {
    let scale = 10f64.powi(places as i32);
    let r = (v * scale).round() / scale;
    if r == 0.0 {
        return "0".into();
    }
    let mut s = format!("{r:.places$}");
    if s.contains('.') {
        let kept = s.trim_end_matches('0').trim_end_matches('.').len();
        s.truncate(kept);
    }
    s
}

/// A length in mm in a diagnostic message: `83.333 mm`. To the micrometre, the precision of the
/// spec, so that a small gap the compiler reports never reads as `0 mm`.
pub fn in_message(mm: f64) -> String {
    format!("{} mm", figure_in_message(mm))
}

/// A length in mm in a message that writes the unit once for several figures: `20.5`.
pub fn figure_in_message(mm: f64) -> String {
    decimals(mm, 3)
}

/// A length in mm written on a drawing: `12.5 mm`.
pub fn on_drawing(mm: f64) -> String {
    format!("{} mm", figure_on_drawing(mm))
}

/// A length in mm on a drawing whose unit is written once for several: `12.5`.
pub fn figure_on_drawing(mm: f64) -> String {
    decimals(mm, 1)
}

/// A length in mm as builders in the US write it, to the nearest 1/16 in: `3/8"`, `7 5/8"`,
/// `4"`, and from one foot up `20'-4 3/8"`, `1'-0"`. Fractions are reduced; a length that
/// rounds to nothing is `0"`, never `-0"`.
pub fn feet_inches(mm: f64) -> String {
    // Rounded to a millionth of a sixteenth first, so that a length exactly halfway (as
    // written in inches, then converted to mm) rounds up despite the conversion's float noise.
    let sixteenths = ((mm / 25.4 * 16.0 * 1e6).round() / 1e6).round() as i64;
    let n = sixteenths.unsigned_abs();
    if n == 0 {
        return "0\"".into();
    }
    let sign = if sixteenths < 0 { "-" } else { "" };
    let (feet, inches, fraction) = (n / 192, n % 192 / 16, n % 16);
    let fraction = match fraction {
        0 => String::new(),
        f => {
            let g = gcd(f, 16);
            format!("{}/{}", f / g, 16 / g)
        }
    };
    let inches = match (inches, fraction.is_empty()) {
        (0, false) if feet == 0 => fraction,
        (i, false) => format!("{i} {fraction}"),
        (i, true) => i.to_string(),
    };
    if feet == 0 {
        format!("{sign}{inches}\"")
    } else {
        format!("{sign}{feet}'-{inches}\"")
    }
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// A number in the SVG we write (coordinates, sizes, the scale), at the `places` the drawing
/// needs: fixed decimals keep a drawing byte-identical for identical inputs.
pub fn svg_number(v: f64, places: usize) -> String {
    decimals(v, places)
}

/// A length in mm in a table whose header gives the unit: `193.675`.
pub fn in_table(mm: f64) -> String {
    decimals(mm, 3)
}

/// A cut-list length given in whole tenths of a millimetre (the list groups units by it), in
/// mm: `1352` → `135.2`. Integer arithmetic: exact, whatever the magnitude.
pub fn in_cut_list(tenths: i64) -> String {
    let sign = if tenths < 0 { "-" } else { "" };
    let tenths = tenths.unsigned_abs();
    if tenths % 10 == 0 {
        format!("{sign}{}", tenths / 10)
    } else {
        format!("{sign}{}.{}", tenths / 10, tenths % 10)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_fixed_decimals_without_trailing_zeros_or_negative_zero() {
        assert_eq!(decimals(12.0, 1), "12");
        assert_eq!(decimals(12.25, 1), "12.3");
        assert_eq!(decimals(-0.04, 1), "0");
        assert_eq!(decimals(0.1 + 0.2, 2), "0.3");
        assert_eq!(decimals(-2.71249, 3), "-2.712");
        assert_eq!(decimals(6000.0, 2), "6000");
    }

    #[test]
    fn each_purpose_has_its_precision_and_unit() {
        assert_eq!(in_message(250.0 / 3.0), "83.333 mm");
        assert_eq!(in_message(0.04), "0.04 mm", "a small gap is not 0 mm");
        assert_eq!(figure_in_message(20.5), "20.5");
        assert_eq!(on_drawing(12.25), "12.3 mm");
        assert_eq!(figure_on_drawing(240.0), "240");
        assert_eq!(in_table(193.675), "193.675");
        assert_eq!(in_cut_list(1352), "135.2");
        assert_eq!(in_cut_list(2400), "240");
        assert_eq!(in_cut_list(-5), "-0.5");
    }

    #[test]
    fn inches_round_to_sixteenths_and_carry_into_feet() {
        let inch = |i: f64| i * 25.4;
        assert_eq!(feet_inches(inch(7.625)), "7 5/8\"");
        assert_eq!(feet_inches(inch(0.375)), "3/8\"");
        assert_eq!(feet_inches(inch(4.0)), "4\"");
        assert_eq!(feet_inches(inch(2.0 * 12.0 + 2.25)), "2'-2 1/4\"");
        assert_eq!(feet_inches(inch(20.0 * 12.0 + 4.375)), "20'-4 3/8\"");
        assert_eq!(feet_inches(inch(12.0 + 0.1875)), "1'-0 3/16\"");
        assert_eq!(feet_inches(inch(8.0 / 16.0)), "1/2\"", "fractions are reduced");
        assert_eq!(
            feet_inches(inch(11.0 + 15.0 / 16.0 + 1.0 / 32.0)),
            "1'-0\"",
            "a half rounds up"
        );
        assert_eq!(feet_inches(inch(11.0 + 15.0 / 16.0 + 1.0 / 64.0)), "11 15/16\"");
        assert_eq!(feet_inches(101.6), "4\"");
        assert_eq!(
            feet_inches(193.7),
            "7 5/8\"",
            "the nearest sixteenth of a rounded mm"
        );
        assert_eq!(feet_inches(0.0), "0\"");
        assert_eq!(feet_inches(-0.5), "0\"", "never -0");
        assert_eq!(feet_inches(inch(-0.375)), "-3/8\"");
        assert_eq!(feet_inches(inch(-14.5)), "-1'-2 1/2\"");
    }
}
