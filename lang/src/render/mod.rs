//! Drawings of task specs. Today: the wall elevation of the paper's Figure 3. The shop drawings
//! of rules (the paper's Figure 2) are in [`crate::draw`]; both write numbers and text alike.

pub mod elevation;

pub use elevation::elevation_svg;

/// `v` rounded to `decimals` decimals, without trailing zeros, −0 as 0: the one number format of
/// the SVG we write, so that a drawing is byte-identical for identical inputs.
pub(crate) fn number(v: f64, decimals: usize) -> String {
    let scale = 10f64.powi(decimals as i32);
    let r = (v * scale).round() / scale;
    if r == 0.0 {
        return "0".into();
    }
    let mut s = format!("{r:.decimals$}");
    if s.contains('.') {
        let kept = s.trim_end_matches('0').trim_end_matches('.').len();
        s.truncate(kept);
    }
    s
}

/// Text made safe for SVG character data and attribute values.
pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::number;

    #[test]
    fn numbers_have_fixed_decimals_without_trailing_zeros_or_negative_zero() {
        assert_eq!(number(12.0, 1), "12");
        assert_eq!(number(12.25, 1), "12.3");
        assert_eq!(number(-0.04, 1), "0");
        assert_eq!(number(0.1 + 0.2, 2), "0.3");
        assert_eq!(number(-2.71249, 3), "-2.712");
        assert_eq!(number(6000.0, 2), "6000");
    }
}
