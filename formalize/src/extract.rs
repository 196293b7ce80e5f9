//! Getting the rule file out of a model's answer. Models wrap code in prose and Markdown
//! fences however they are asked; we take the first fenced block that looks like a rule file,
//! else the only fenced block, else the whole answer (trimmed).

/// The `.asm` text in `answer`.
pub fn rules_text(answer: &str) -> String {
    let blocks = fenced_blocks(answer);
    let pick = blocks
        .iter()
        .find(|b| b.info == "asm" || b.info == "asmrep" || b.body.trim_start().starts_with("asmrep"))
        .or(blocks.first());
    match pick {
        Some(block) => ensure_newline(block.body.trim_start_matches(['\r', '\n']).trim_end()),
        None => ensure_newline(answer.trim()),
    }
}

/// The JSON text in `answer` (for structured-output mode, where some servers still fence it).
pub fn json_text(answer: &str) -> String {
    let blocks = fenced_blocks(answer);
    match blocks.iter().find(|b| b.info == "json").or(blocks.first()) {
        Some(block) => block.body.trim().to_string(),
        None => answer.trim().to_string(),
    }
}

fn ensure_newline(text: &str) -> String {
    let mut text = text.to_string();
    if !text.ends_with('\n') {
        text.push('\n');
    }
    text
}

struct Fenced<'a> {
    info: &'a str,
    body: &'a str,
}

/// Fenced code blocks (``` or ~~~, three or more), CommonMark-style: a closing fence uses the
/// same character, at least as many, on a line of its own. An unclosed fence runs to the end.
fn fenced_blocks(text: &str) -> Vec<Fenced<'_>> {
    let mut blocks = Vec::new();
    let mut lines = LineOffsets::new(text);
    while let Some((line, _, end)) = lines.next() {
        let trimmed = line.trim_start();
        let Some(fence_char) = trimmed.chars().next().filter(|c| *c == '`' || *c == '~') else {
            continue;
        };
        let fence_len = trimmed.chars().take_while(|c| *c == fence_char).count();
        if fence_len < 3 {
            continue;
        }
        let info = trimmed[fence_len..].trim();
        let body_start = end;
        let mut body_end = text.len();
        for (line, line_start, _) in lines.by_ref() {
            let t = line.trim();
            if t.len() >= fence_len && t.chars().all(|c| c == fence_char) {
                body_end = line_start;
                break;
            }
        }
        let body = &text[body_start.min(body_end)..body_end];
        blocks.push(Fenced {
            info: info.split_whitespace().next().unwrap_or(""),
            body,
        });
    }
    blocks
}

/// Lines of a text with the byte offset just past each (its newline included).
struct LineOffsets<'a> {
    text: &'a str,
    pos: usize,
}

impl<'a> LineOffsets<'a> {
    fn new(text: &'a str) -> Self {
        LineOffsets { text, pos: 0 }
    }
}

impl<'a> Iterator for LineOffsets<'a> {
    /// The line without its line ending, its start, and the offset after its newline.
    type Item = (&'a str, usize, usize);

    fn next(&mut self) -> Option<Self::Item> {
        if self.pos >= self.text.len() {
            return None;
        }
        let start = self.pos;
        let rest = &self.text[start..];
        let (line, advance) = match rest.find('\n') {
            Some(i) => (&rest[..i], i + 1),
            None => (rest, rest.len()),
        };
        self.pos += advance;
        Some((line.strip_suffix('\r').unwrap_or(line), start, self.pos))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn takes_the_rule_block_out_of_prose() {
        let answer = "Here is the file:\n\n```asm\nasmrep 1\nblock {\n}\n```\n\nThe bond is running.";
        assert_eq!(rules_text(answer), "asmrep 1\nblock {\n}\n");
    }

    #[test]
    fn prefers_the_block_that_is_a_rule_file() {
        let answer = "```text\nnotes\n```\n~~~~\nasmrep 1\n~~~~\n";
        assert_eq!(rules_text(answer), "asmrep 1\n");
    }

    #[test]
    fn an_unfenced_answer_is_taken_whole_and_an_unclosed_fence_runs_to_the_end() {
        assert_eq!(rules_text("  asmrep 1\n\n"), "asmrep 1\n");
        assert_eq!(rules_text("```\nasmrep 1\nblock {"), "asmrep 1\nblock {\n");
    }

    #[test]
    fn json_blocks() {
        assert_eq!(json_text("Sure!\n```json\n{\"a\": 1}\n```"), "{\"a\": 1}");
        assert_eq!(json_text("{\"a\": 1}"), "{\"a\": 1}");
    }

    #[test]
    fn crlf_answers() {
        assert_eq!(rules_text("x\r\n```asm\r\nasmrep 1\r\n```\r\n"), "asmrep 1\n");
    }
}
