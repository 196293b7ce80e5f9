//! "Did you mean …": the nearest valid name by edit distance.

use crate::diagnostic::{Edit, Fix};
use crate::syntax::tree::Ident;

/// Levenshtein distance over characters.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = if ca == cb {
                diagonal
            } else {
                1 + diagonal.min(above).min(row[j])
            };
            diagonal = above;
        }
    }
    row[b.len()]
}

/// The candidate nearest to `word`, if it is near enough to be a slip of the keyboard: at most
/// a third of the word's length in edits (at least one, at most three); case is ignored, and
/// ties go to the candidate listed first.
pub fn nearest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let lower = word.to_lowercase();
    let limit = (word.chars().count() / 3).clamp(1, 3);
    // Ties go to the earlier candidate: callers list the likelier ones first (`mm` before `in`).
    candidates
        .into_iter()
        .enumerate()
        .map(|(i, c)| (edit_distance(&lower, &c.to_lowercase()), i, c))
        .filter(|(d, ..)| *d <= limit)
        .min()
        .map(|(.., c)| c)
}

/// The fix that replaces `word` with the nearest of `candidates`, if one is near enough.
pub fn replacement<'a>(word: &Ident, candidates: impl IntoIterator<Item = &'a str>) -> Option<Fix> {
    let best = nearest(&word.text, candidates)?;
    Some(Fix {
        message: format!("replace with `{best}`"),
        edits: vec![Edit {
            span: word.span,
            text: best.into(),
        }],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slips_find_their_word() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(
            nearest("head_jiont", ["bond", "head_joint", "bed_joint"]),
            Some("head_joint")
        );
        assert_eq!(nearest("runing", ["stack", "running"]), Some("running"));
        assert_eq!(nearest("nf", ["NF", "DF"]), Some("NF"));
        assert_eq!(nearest("colour", ["bond", "offset"]), None);
    }
}
