//! Harder sheets for the benchmark: the same drawing as a scan, drawn by hand, or with a corner
//! lost, each decided by a seed so that a sheet can be made again byte for byte.
//!
//! * **scanned**: the content turned by a fraction of a degree and shifted, on off-white paper,
//!   blurred, with grain, one side washed out and the other darker, the corners shaded. All SVG
//!   filters and gradients, so the SVG carries the look as well as the PNG.
//! * **hand**: every line a gently bowed stroke with jittered ends that overshoot the corners,
//!   circles slightly irregular, text in a handwriting-like font, [`HAND_FONT_FAMILY`].
//! * **clipped**: the bottom-right corner of the sheet lost along a slanted cut through detail
//!   A's width dimension; the elevation and the notes stay whole.
//!
//! The randomness is a splitmix64 generator of our own, one stream per look, so that one seed
//! gives the same sheet on every machine and adding a look does not change another's draws. No
//! trigonometry from the platform's maths library is used (its last bits may differ between
//! machines): rotations are left to SVG's `rotate()`, circles are stepped by a fixed rotation.

use super::svg::n;

/// The handwriting-like family the hand-drawn look names; `asmc` embeds it (Comic Neue, SIL OFL
/// 1.1) next to [`super::FONT_FAMILY`].
pub const HAND_FONT_FAMILY: &str = "Comic Neue";
/// How much larger text is set in it: its figures are smaller than DejaVu Sans's at one size
/// (and its advance narrower, so the labels still fit where DejaVu's would).
pub(super) const HAND_TEXT_SCALE: f64 = 1.12;

/// One way of making a sheet harder to read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Degradation {
    /// Rotated, blurred, grainy, unevenly lit.
    Scanned,
    /// Wobbly strokes, a handwriting-like font.
    HandDrawn,
    /// A corner lost along a cut through detail A.
    Clipped,
}

impl Degradation {
    pub const ALL: [Degradation; 3] = [Degradation::Scanned, Degradation::HandDrawn, Degradation::Clipped];

    /// The name on the command line (`--look scanned,hand`).
    pub fn name(self) -> &'static str {
        match self {
            Degradation::Scanned => "scanned",
            Degradation::HandDrawn => "hand",
            Degradation::Clipped => "clipped",
        }
    }

    fn bit(self) -> u8 {
        1 << self as u8
    }

    /// The random stream of this look, mixed into the seed.
    fn stream(self) -> u64 {
        self as u64 + 1
    }
}

impl std::str::FromStr for Degradation {
    type Err = String;

    fn from_str(s: &str) -> Result<Degradation, String> {
        Degradation::ALL
            .into_iter()
            .find(|d| d.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown look `{s}`: expected one of {}",
                    Degradation::ALL.map(Degradation::name).join(", ")
                )
            })
    }
}

/// The degradations a sheet has, and the seed they draw from. The default has none: the plain
/// sheet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Look {
    set: u8,
    pub seed: u64,
}

impl Look {
    pub fn new(degradations: impl IntoIterator<Item = Degradation>, seed: u64) -> Look {
        Look {
            set: degradations.into_iter().fold(0, |set, d| set | d.bit()),
            seed,
        }
    }

    pub fn has(self, degradation: Degradation) -> bool {
        self.set & degradation.bit() != 0
    }

    /// The generator of `degradation`'s draws.
    pub(super) fn rng(self, degradation: Degradation) -> Rng {
        Rng::new(self.seed, degradation.stream())
    }
}

/// splitmix64 (Steele, Lea and Flood 2014): small, fast, and the same on every machine.
#[derive(Debug, Clone)]
pub(super) struct Rng(u64);

impl Rng {
    pub fn new(seed: u64, stream: u64) -> Rng {
        Rng(seed ^ stream.wrapping_mul(0xD1B5_4A32_D192_ED03))
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), from the top 53 bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn between(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in (-amplitude, amplitude).
    pub fn jitter(&mut self, amplitude: f64) -> f64 {
        self.between(-amplitude, amplitude)
    }

    pub fn sign(&mut self) -> f64 {
        if self.next_u64() >> 63 == 0 {
            1.0
        } else {
            -1.0
        }
    }
}

/// What the scanned and clipped looks put around the sheet's content.
#[derive(Debug, Default)]
pub(super) struct Wrapping {
    /// Filters, gradients and clip paths, inside the sheet's `<defs>`.
    pub defs: String,
    /// Before the paper.
    pub open: String,
    /// The paper's colour.
    pub paper: &'static str,
    /// After the paper, before the content.
    pub open_content: String,
    /// After the content, to the end of the sheet.
    pub close: String,
}

/// The plain sheet's paper.
const WHITE: &str = "#fff";
/// A scan's paper: off-white, a little warm.
const SCAN_PAPER: &str = "#f3f0e7";

/// The wrapping of a `width` × `height` sheet in `look`; a clipped sheet loses its bottom-right
/// corner along a cut through `cut_through` (paper mm).
pub(super) fn wrapping(look: Look, width: f64, height: f64, cut_through: (f64, f64)) -> Wrapping {
    let mut w = Wrapping {
        paper: WHITE,
        ..Wrapping::default()
    };
    let mut close_content = String::new();
    if look.has(Degradation::Scanned) {
        let mut rng = look.rng(Degradation::Scanned);
        let turn = rng.sign() * rng.between(0.3, 1.0);
        let (dx, dy) = (rng.jitter(2.0), rng.jitter(2.0));
        w.defs.push_str(&scan_defs(&mut rng, width, height));
        w.open.push_str("<g filter=\"url(#scan)\">\n");
        w.paper = SCAN_PAPER;
        w.open_content.push_str(&format!(
            "<g class=\"scan-skew\" transform=\"translate({} {}) rotate({} {} {})\">\n",
            n(dx),
            n(dy),
            n(turn),
            n(width / 2.0),
            n(height / 2.0)
        ));
        close_content.push_str("</g>\n");
        // Over the content, so the light falls on the drawing as on the paper.
        w.close.push_str(&format!(
            "<rect class=\"scan-light\" x=\"0\" y=\"0\" width=\"{0}\" height=\"{1}\" fill=\"url(#scan-side)\"/>\n\
             <rect class=\"scan-light\" x=\"0\" y=\"0\" width=\"{0}\" height=\"{1}\" fill=\"url(#scan-corners)\"/>\n</g>\n",
            n(width),
            n(height)
        ));
    }
    if look.has(Degradation::Clipped) {
        let kept = kept_by_cut(&mut look.rng(Degradation::Clipped), width, height, cut_through);
        let points: Vec<String> = kept.iter().map(|&(x, y)| format!("{},{}", n(x), n(y))).collect();
        w.defs.push_str(&format!(
            "<clipPath id=\"cut\" clipPathUnits=\"userSpaceOnUse\"><polygon points=\"{}\"/></clipPath>",
            points.join(" ")
        ));
        w.open_content
            .push_str("<g class=\"cut\" clip-path=\"url(#cut)\">\n");
        close_content.insert_str(0, "</g>\n");
    }
    w.close.insert_str(0, &close_content);
    w
}

/// Blur, grain and a softer contrast (the filter), and the two gradients of the uneven light: a
/// washed-out side facing a darker one, and shaded corners.
fn scan_defs(rng: &mut Rng, width: f64, height: f64) -> String {
    // Which side is washed out: the gradient runs from it to the opposite side.
    let (x1, y1, x2, y2) = match rng.next_u64() % 4 {
        0 => (0, 0, 1, 0),
        1 => (1, 0, 0, 0),
        2 => (0, 0, 0, 1),
        _ => (0, 1, 0, 0),
    };
    let washed = rng.between(0.2, 0.35);
    let dark = rng.between(0.08, 0.16);
    // feTurbulence takes a non-negative integer seed; its noise repeats past 2^31.
    let grain_seed = rng.next_u64() % (1 << 31);
    format!(
        concat!(
            "<filter id=\"scan\" filterUnits=\"userSpaceOnUse\" x=\"0\" y=\"0\" width=\"{w}\" height=\"{h}\" color-interpolation-filters=\"sRGB\">",
            "<feGaussianBlur in=\"SourceGraphic\" stdDeviation=\"0.1\" result=\"soft\"/>",
            "<feTurbulence type=\"fractalNoise\" baseFrequency=\"2.2\" numOctaves=\"2\" seed=\"{grain_seed}\" result=\"noise\"/>",
            "<feColorMatrix in=\"noise\" type=\"matrix\" values=\"0.7 0 0 0 0.66 0.7 0 0 0 0.66 0.7 0 0 0 0.66 0 0 0 0 1\" result=\"grain\"/>",
            "<feBlend in=\"soft\" in2=\"grain\" mode=\"multiply\" result=\"grainy\"/>",
            "<feComponentTransfer in=\"grainy\">",
            "<feFuncR type=\"linear\" slope=\"0.86\" intercept=\"0.1\"/>",
            "<feFuncG type=\"linear\" slope=\"0.86\" intercept=\"0.1\"/>",
            "<feFuncB type=\"linear\" slope=\"0.86\" intercept=\"0.1\"/>",
            "</feComponentTransfer></filter>",
            "<linearGradient id=\"scan-side\" x1=\"{x1}\" y1=\"{y1}\" x2=\"{x2}\" y2=\"{y2}\">",
            "<stop offset=\"0\" stop-color=\"#fff\" stop-opacity=\"{washed}\"/>",
            "<stop offset=\"0.5\" stop-color=\"#fff\" stop-opacity=\"0\"/>",
            "<stop offset=\"0.5\" stop-color=\"#000\" stop-opacity=\"0\"/>",
            "<stop offset=\"1\" stop-color=\"#000\" stop-opacity=\"{dark}\"/>",
            "</linearGradient>",
            "<radialGradient id=\"scan-corners\" cx=\"0.5\" cy=\"0.5\" r=\"0.75\">",
            "<stop offset=\"0.55\" stop-color=\"#000\" stop-opacity=\"0\"/>",
            "<stop offset=\"1\" stop-color=\"#000\" stop-opacity=\"0.18\"/>",
            "</radialGradient>"
        ),
        w = n(width),
        h = n(height),
        washed = n(washed),
        dark = n(dark),
        grain_seed = grain_seed,
        x1 = x1,
        y1 = y1,
        x2 = x2,
        y2 = y2,
    )
}

/// How far over the bottom band the cut may reach at the sheet's right edge, mm: the corner
/// under the gauge rod is blank.
const CUT_OVER_BAND: f64 = 12.0;

/// The part of the sheet a cut through `through` keeps: all but the bottom-right corner. The
/// cut rises to the right, steep enough to pass under the notes' box (it leaves the frame right
/// of it) and shallow enough to stay under the elevation; were both not possible (a detail
/// drawn far left), the elevation wins and the cut clips the notes box's empty corner.
fn kept_by_cut(rng: &mut Rng, width: f64, height: f64, through: (f64, f64)) -> Vec<(f64, f64)> {
    use super::sheet::{BAND, BOTTOM, NOTES_RIGHT};
    let (qx, qy) = through;
    let under_notes = (BOTTOM + 1.0 - qy) / (qx - NOTES_RIGHT);
    let under_elevation = (qy - (BAND - CUT_OVER_BAND)) / (width - qx);
    let slope = (under_notes + rng.between(0.0, 0.02)).min(under_elevation);
    let at_right = qy - slope * (width - qx);
    let at_bottom = qx - (height - qy) / slope;
    vec![
        (0.0, 0.0),
        (width, 0.0),
        (width, at_right),
        (at_bottom, height),
        (0.0, height),
    ]
}

/// Hand-drawn strokes: each shape as a pen would draw it, from the hand-drawn look's stream.
#[derive(Debug, Clone)]
pub(super) struct Hand(Rng);

impl Hand {
    pub fn new(look: Look) -> Option<Hand> {
        look.has(Degradation::HandDrawn)
            .then(|| Hand(look.rng(Degradation::HandDrawn)))
    }

    /// A stroke from `a` to `b` as path data: both ends jittered across it and run past the
    /// end a little (more on long lines), bowed gently.
    pub fn stroke(&mut self, a: (f64, f64), b: (f64, f64)) -> String {
        let r = &mut self.0;
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let length = (dx * dx + dy * dy).sqrt();
        if length < 1e-6 {
            return format!("M{} {} L{} {}", n(a.0), n(a.1), n(b.0), n(b.1));
        }
        let (ux, uy) = (dx / length, dy / length);
        let reach = (length / 20.0).min(1.0);
        let (over_a, over_b) = (r.between(0.0, 0.5) * reach, r.between(0.0, 0.5) * reach);
        let across = 0.12 * (length / 5.0).min(1.0);
        let (off_a, off_b) = (r.jitter(across), r.jitter(across));
        let start = (a.0 - ux * over_a - uy * off_a, a.1 - uy * over_a + ux * off_a);
        let end = (b.0 + ux * over_b - uy * off_b, b.1 + uy * over_b + ux * off_b);
        format!("M{} {}{}", n(start.0), n(start.1), self.bowed(start, end))
    }

    /// An open or closed outline through `points`, each nudged a little, its sides bowed: one
    /// path, so that a filled shape stays filled.
    pub fn polyline(&mut self, points: &[(f64, f64)], closed: bool) -> String {
        let nudged: Vec<(f64, f64)> = points.iter().map(|&p| self.nudge(p)).collect();
        let mut d = format!("M{} {}", n(nudged[0].0), n(nudged[0].1));
        let back = closed.then_some(nudged[0]);
        for pair in nudged.windows(2) {
            d.push_str(&self.bowed(pair[0], pair[1]));
        }
        if let Some(first) = back {
            d.push_str(&self.bowed(nudged[nudged.len() - 1], first));
            d.push_str(" Z");
        }
        d
    }

    /// A curve from `a` (where the path is) to `b` through two control points off the straight
    /// line by up to 1.2 % of its length, at most 0.9 mm.
    fn bowed(&mut self, a: (f64, f64), b: (f64, f64)) -> String {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let length = (dx * dx + dy * dy).sqrt();
        let bow = (0.012 * length).min(0.9);
        let (bow_1, bow_2) = (self.0.jitter(bow), self.0.jitter(bow));
        // Off the line across it: (-dy, dx) / length scaled by the bow.
        let scale = |bow: f64| if length > 0.0 { bow / length } else { 0.0 };
        let c1 = (
            a.0 + dx / 3.0 - dy * scale(bow_1),
            a.1 + dy / 3.0 + dx * scale(bow_1),
        );
        let c2 = (
            a.0 + dx * 2.0 / 3.0 - dy * scale(bow_2),
            a.1 + dy * 2.0 / 3.0 + dx * scale(bow_2),
        );
        format!(
            " C{} {} {} {} {} {}",
            n(c1.0),
            n(c1.1),
            n(c2.0),
            n(c2.1),
            n(b.0),
            n(b.1)
        )
    }

    /// `point` moved by up to 0.08 mm each way: a corner as a hand puts it.
    fn nudge(&mut self, (x, y): (f64, f64)) -> (f64, f64) {
        (x + self.0.jitter(0.08), y + self.0.jitter(0.08))
    }

    /// A closed outline through `corners`, each nudged a little: the fill under hand strokes.
    pub fn outline(&mut self, corners: &[(f64, f64)]) -> String {
        let mut d = String::new();
        for (i, &corner) in corners.iter().enumerate() {
            let (x, y) = self.nudge(corner);
            d.push_str(&format!("{}{} {}", if i == 0 { "M" } else { " L" }, n(x), n(y)));
        }
        d.push_str(" Z");
        d
    }

    /// A circle drawn freehand: sixteen points off the radius by up to 4 %, joined by curves
    /// through their midpoints.
    pub fn circle(&mut self, cx: f64, cy: f64, r: f64) -> String {
        // cos and sin of 22.5°, written out (see the module's note on trigonometry).
        const COS: f64 = 0.923_879_532_511_286_7;
        const SIN: f64 = 0.382_683_432_365_089_8;
        let (mut ux, mut uy) = (1.0, 0.0);
        let mut points = Vec::with_capacity(16);
        for _ in 0..16 {
            let radius = r * (1.0 + self.0.jitter(0.04));
            points.push((cx + ux * radius, cy + uy * radius));
            (ux, uy) = (ux * COS - uy * SIN, ux * SIN + uy * COS);
        }
        let mid = |p: (f64, f64), q: (f64, f64)| ((p.0 + q.0) / 2.0, (p.1 + q.1) / 2.0);
        let start = mid(points[15], points[0]);
        let mut d = format!("M{} {}", n(start.0), n(start.1));
        for i in 0..16 {
            let (p, m) = (points[i], mid(points[i], points[(i + 1) % 16]));
            d.push_str(&format!(" Q{} {} {} {}", n(p.0), n(p.1), n(m.0), n(m.1)));
        }
        d.push_str(" Z");
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn looks_parse_from_their_names_and_bad_names_list_the_choices() {
        for d in Degradation::ALL {
            assert_eq!(d.name().parse::<Degradation>(), Ok(d));
        }
        let err = "blurry".parse::<Degradation>().unwrap_err();
        assert!(err.contains("scanned, hand, clipped"), "{err}");
    }

    #[test]
    fn a_look_holds_exactly_the_degradations_put_in() {
        let look = Look::new([Degradation::Scanned, Degradation::Clipped], 7);
        assert!(look.has(Degradation::Scanned) && look.has(Degradation::Clipped));
        assert!(!look.has(Degradation::HandDrawn));
        assert!(Degradation::ALL.iter().all(|&d| !Look::default().has(d)));
    }

    /// A small sheet in `look`: a line, a rectangle, a circle and a text.
    fn sheet(look: Look) -> String {
        use super::super::svg::{Align, Svg, Text, THIN};
        let mut svg = Svg::new(420.0, 297.0, "test", look, (228.0, 267.0));
        svg.group("shapes", THIN, "none");
        svg.line(30.0, 30.0, 300.0, 30.0);
        svg.rect(40.0, 40.0, 100.0, 50.0);
        svg.circle(200.0, 100.0, 5.0);
        svg.end();
        svg.text_group("words");
        svg.text(Text::at(30.0, 200.0, 3.5, Align::Start), "NOTES");
        svg.end();
        svg.finish()
    }

    #[test]
    fn each_look_changes_the_sheet_the_same_way_for_a_seed_and_otherwise_for_another() {
        let plain = sheet(Look::default());
        assert_eq!(sheet(Look::new([], 5)), plain, "a seed alone changes nothing");
        for d in Degradation::ALL {
            let looked = sheet(Look::new([d], 1));
            assert_ne!(looked, plain, "{d:?}");
            assert_eq!(looked, sheet(Look::new([d], 1)), "{d:?}");
            assert_ne!(looked, sheet(Look::new([d], 2)), "{d:?}: seeds differ");
        }
        let hand = sheet(Look::new([Degradation::HandDrawn], 1));
        assert!(
            !hand.contains("<line x1=\"30\"")
                && !hand.contains("<rect x=\"40\"")
                && !hand.contains("<circle"),
            "no straight shape is left: {hand}"
        );
        assert!(hand.contains(HAND_FONT_FAMILY) && !plain.contains(HAND_FONT_FAMILY));
        let all = sheet(Look::new(Degradation::ALL, 1));
        assert!(all.contains("url(#scan)") && all.contains("url(#cut)") && all.contains(HAND_FONT_FAMILY));
    }

    #[test]
    fn the_generator_is_splitmix64_and_the_same_for_a_seed() {
        // The first outputs of splitmix64 seeded with 0 (the reference implementation's).
        let mut rng = Rng(0);
        assert_eq!(rng.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(rng.next_u64(), 0x6E78_9E6A_A1B9_65F4);
        let draws = |seed| {
            let mut rng = Rng::new(seed, 1);
            (0..8).map(|_| rng.next_u64()).collect::<Vec<_>>()
        };
        assert_eq!(draws(42), draws(42));
        assert_ne!(draws(42), draws(43));
        assert_ne!(
            Rng::new(42, 1).next_u64(),
            Rng::new(42, 2).next_u64(),
            "streams differ"
        );
        let mut rng = Rng::new(5, 1);
        assert!((0..1000).map(|_| rng.unit()).all(|u| (0.0..1.0).contains(&u)));
    }

    #[test]
    fn a_stroke_starts_and_ends_near_its_line_and_bows_gently() {
        let mut hand = Hand::new(Look::new([Degradation::HandDrawn], 3)).unwrap();
        let d = hand.stroke((10.0, 20.0), (110.0, 20.0));
        let numbers: Vec<f64> = d
            .split(|c: char| c == ' ' || c.is_ascii_alphabetic())
            .filter(|s| !s.is_empty())
            .map(|s| s.parse().unwrap())
            .collect();
        assert_eq!(numbers.len(), 8, "{d}");
        assert!(numbers[0] <= 10.0 && numbers[0] > 9.4, "overshoots a little: {d}");
        assert!(numbers[6] >= 110.0 && numbers[6] < 110.6, "{d}");
        assert!(
            numbers.iter().skip(1).step_by(2).all(|y| (y - 20.0).abs() <= 0.9),
            "{d}"
        );
        assert!(
            numbers.iter().skip(1).step_by(2).any(|y| *y != 20.0),
            "not straight: {d}"
        );
    }

    #[test]
    fn a_freehand_circle_stays_near_its_radius() {
        let mut hand = Hand::new(Look::new([Degradation::HandDrawn], 9)).unwrap();
        let d = hand.circle(0.0, 0.0, 10.0);
        let numbers: Vec<f64> = d
            .split(|c: char| c == ' ' || c.is_ascii_alphabetic())
            .filter(|s| !s.is_empty())
            .map(|s| s.parse().unwrap())
            .collect();
        let radii: Vec<f64> = numbers
            .chunks(2)
            .map(|p| (p[0] * p[0] + p[1] * p[1]).sqrt())
            .collect();
        assert!(radii.iter().all(|r| (9.0..=10.5).contains(r)), "{radii:?}");
        assert!(
            radii.iter().any(|r| (r - 10.0).abs() > 0.05),
            "irregular: {radii:?}"
        );
    }

    #[test]
    fn the_cut_keeps_the_notes_and_the_top_and_passes_through_its_point() {
        use super::super::sheet::{BAND, BOTTOM, NOTES_RIGHT};
        for seed in 0..50 {
            let through = (228.0, 267.0);
            let kept = kept_by_cut(&mut Rng::new(seed, 3), 420.0, 297.0, through);
            let ((rx, ry), (bx, by)) = (kept[2], kept[3]);
            let on_cut = |x: f64| ry + (by - ry) * (x - rx) / (bx - rx);
            assert!((on_cut(through.0) - through.1).abs() < 0.02, "seed {seed}");
            assert!(on_cut(NOTES_RIGHT) >= BOTTOM, "seed {seed}: under the notes");
            assert!(
                ry >= BAND - CUT_OVER_BAND - 1e-9,
                "seed {seed}: under the elevation ({ry})"
            );
        }
        // A detail far left: the elevation is kept whole.
        let kept = kept_by_cut(&mut Rng::new(1, 3), 420.0, 297.0, (180.0, 260.0));
        assert!((kept[2].1 - (BAND - CUT_OVER_BAND)).abs() < 1e-9, "{kept:?}");
    }
}
