//! One pure function per LSP feature, each over an analysed [`crate::documents::Document`].

pub mod code_action;
pub mod completion;
pub mod diagnostics;
pub mod formatting;
pub mod hover;
pub mod inlay_hints;
pub mod navigation;
pub mod outline;
pub mod preview;
pub mod project;
pub mod semantic_tokens;

/// The texts of other files: imports (by canonical path) and the stdlib (`std::formats`).
pub trait Files {
    fn text(&self, name: &str) -> Option<String>;
}

/// The stdlib's files need no reading.
pub fn std_text(name: &str) -> Option<&'static str> {
    asmrep::stdlib::module(name.strip_prefix("std::")?).map(|m| m.text)
}

#[cfg(test)]
pub(crate) mod tests {
    use crate::documents::Document;
    use std::str::FromStr;
    use tower_lsp_server::ls_types::Uri;

    /// An unsaved document (imports only from the stdlib).
    pub fn doc(text: &str) -> Document {
        Document::new(
            Uri::from_str("untitled:test.asm").expect("a URI"),
            1,
            text.to_string(),
            &Default::default(),
        )
    }

    /// A document saved at `path`.
    pub fn doc_at(path: &std::path::Path, text: &str) -> Document {
        Document::new(
            Uri::from_file_path(path).expect("an absolute path"),
            1,
            text.to_string(),
            &Default::default(),
        )
    }

    pub struct NoFiles;

    impl super::Files for NoFiles {
        fn text(&self, name: &str) -> Option<String> {
            super::std_text(name).map(String::from)
        }
    }
}
