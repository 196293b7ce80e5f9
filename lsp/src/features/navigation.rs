//! Go to definition, find references and rename, for named definitions, presets and imported
//! files. Places are named by file (a canonical path, or `std::MODULE` for the stdlib) and byte
//! span; the server turns them into locations, serving the stdlib as read-only files.

use crate::documents::Document;
use asmrep::check::query::{self, Symbol};
use asmrep::Span;
use std::sync::Arc;

/// A span in a file: a canonical path, or `std::formats` for a stdlib module.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Place {
    pub file: String,
    pub span: Span,
}

impl Place {
    pub fn is_stdlib(&self) -> bool {
        self.file.starts_with("std::")
    }
}

/// The name a document's analysis gives `file` (its own name for itself), made comparable
/// across documents.
fn file_key(document: &Document, file: &str) -> String {
    if file == document.source.name {
        document.canonical.clone()
    } else {
        file.to_string()
    }
}

/// Where the name at `offset` is defined: a definition, or the start of an imported file or
/// a stdlib module.
pub fn definition(document: &Document, offset: usize) -> Option<Place> {
    let place = |file: &str, span| Place {
        file: file_key(document, file),
        span,
    };
    match query::symbol_at(&document.analysis, offset)? {
        Symbol::Reference(r) => Some(place(&r.file, r.target)),
        Symbol::Definition(d) => Some(place(&document.source.name, d.span)),
        Symbol::StdModule(_, module) => Some(place(&module.path(), Span::at(0))),
        Symbol::Import(path) => {
            let base = std::path::Path::new(&document.source.name).parent()?;
            let file = base.join(&path.value);
            Some(place(
                &crate::documents::canonical_name(&file.display().to_string()),
                Span::at(0),
            ))
        }
        _ => None,
    }
}

/// Every place in the open documents naming the definition at `target`, the definition first
/// when `with_declaration`, then by document and position.
pub fn references(documents: &[Arc<Document>], target: &Place, with_declaration: bool) -> Vec<Place> {
    let mut found = Vec::new();
    if with_declaration {
        found.push(target.clone());
    }
    for document in documents {
        for r in &document.analysis.symbols.references {
            if r.target == target.span && file_key(document, &r.file) == target.file {
                found.push(Place {
                    file: document.canonical.clone(),
                    span: r.span,
                });
            }
        }
    }
    found
}

/// The name at `offset` if it can be renamed: a definition of this file, or a reference to
/// one outside the stdlib.
pub fn prepare_rename(document: &Document, offset: usize) -> Option<Span> {
    match query::symbol_at(&document.analysis, offset)? {
        Symbol::Definition(d) => Some(d.span),
        Symbol::Reference(r) if !r.file.starts_with("std::") => Some(r.span),
        _ => None,
    }
}

/// Why a definition cannot be renamed, or the places to rewrite.
pub fn rename(documents: &[Arc<Document>], target: &Place, new_name: &str) -> Result<Vec<Place>, String> {
    if target.is_stdlib() {
        return Err("the standard library is read-only; define your own and use that".into());
    }
    let is_name = new_name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && new_name.chars().any(|c| c.is_ascii_alphabetic() || c == '_');
    if !is_name {
        return Err(format!(
            "`{new_name}` is not a name: use letters, digits and `_`, with at least one letter"
        ));
    }
    if target.span.is_empty() {
        return Err("only named definitions can be renamed".into());
    }
    Ok(references(documents, target, true))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::tests::{doc, doc_at};

    const TEXT: &str = "asmrep 1\nuse std::formats::NF\npattern p {\n    bond = stack\n}\nblock {\n    unit = NF\n}\npattern = p\nlayout {\n    align = wall_center\n    anchor = unit_center\n}\n";

    #[test]
    fn definition_of_a_local_name_and_of_a_stdlib_format() {
        let document = doc(TEXT);
        let use_p = TEXT.rfind("= p").unwrap() + 2;
        let place = definition(&document, use_p).expect("defined");
        assert_eq!(place.span.start, TEXT.find("p {").unwrap());
        assert_eq!(place.file, document.canonical);
        let nf = TEXT.rfind("NF").unwrap();
        let place = definition(&document, nf).expect("defined");
        assert_eq!(place.file, "std::formats");
        let std_text = crate::features::std_text("std::formats").unwrap();
        assert!(std_text[place.span.start..].starts_with("NF {"));
        let module = definition(&document, TEXT.find("formats").unwrap()).unwrap();
        assert_eq!(
            module,
            Place {
                file: "std::formats".into(),
                span: Span::at(0)
            }
        );
    }

    #[test]
    fn references_and_rename_cover_every_open_document() {
        let dir = tempdir();
        let common = dir.join("common.asm");
        std::fs::write(&common, "asmrep 1\npattern half {\n    bond = running\n}\n").unwrap();
        let main_text = "asmrep 1\nuse \"common.asm\"\npattern = half\n";
        std::fs::write(dir.join("main.asm"), main_text).unwrap();
        let main = Arc::new(doc_at(&dir.join("main.asm"), main_text));
        let common_doc = Arc::new(doc_at(&common, &std::fs::read_to_string(&common).unwrap()));
        let at_half = main_text.rfind("half").unwrap();
        let target = definition(&main, at_half).expect("defined in common.asm");
        assert_eq!(target.file, common_doc.canonical);
        let from_definition = definition(&common_doc, common_doc.text().find("half").unwrap()).unwrap();
        assert_eq!(from_definition, target);
        let places = references(&[Arc::clone(&main), Arc::clone(&common_doc)], &target, true);
        assert_eq!(
            places,
            [
                target.clone(),
                Place {
                    file: main.canonical.clone(),
                    span: Span::new(at_half, at_half + 4)
                }
            ]
        );
        assert_eq!(
            rename(std::slice::from_ref(&main), &target, "half_bond")
                .unwrap()
                .len(),
            2
        );
        assert!(rename(std::slice::from_ref(&main), &target, "no way").is_err());
        let import = definition(&main, main_text.find("common").unwrap()).unwrap();
        assert_eq!(
            import,
            Place {
                file: common_doc.canonical.clone(),
                span: Span::at(0)
            }
        );
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn the_stdlib_cannot_be_renamed() {
        let document = doc(TEXT);
        let (use_p, def_p) = (TEXT.rfind("= p").unwrap() + 2, TEXT.find("p {").unwrap());
        assert_eq!(
            prepare_rename(&document, use_p),
            Some(Span::new(use_p, use_p + 1))
        );
        assert_eq!(
            prepare_rename(&document, def_p),
            Some(Span::new(def_p, def_p + 1))
        );
        assert_eq!(
            prepare_rename(&document, TEXT.rfind("NF").unwrap()),
            None,
            "a stdlib name"
        );
        assert_eq!(
            prepare_rename(&document, TEXT.find("bond").unwrap()),
            None,
            "a field"
        );
        let target = definition(&document, TEXT.rfind("NF").unwrap()).unwrap();
        assert!(rename(&[Arc::new(document)], &target, "X")
            .unwrap_err()
            .contains("read-only"));
    }

    fn tempdir() -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("asm-lsp-nav-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }
}
