//! The standard library: the `.asm` files of `stdlib/`, compiled into the binary so that
//! `use std::formats::NF` works everywhere, with no files installed.

pub struct StdModule {
    /// The name after `std::` (`formats`).
    pub name: &'static str,
    pub text: &'static str,
}

pub static MODULES: &[StdModule] = &[
    StdModule {
        name: "formats",
        text: include_str!("../../stdlib/formats.asm"),
    },
    StdModule {
        name: "bonds",
        text: include_str!("../../stdlib/bonds.asm"),
    },
];

pub fn module(name: &str) -> Option<&'static StdModule> {
    MODULES.iter().find(|m| m.name == name)
}

impl StdModule {
    /// The name the module's diagnostics and definitions are reported under.
    pub fn path(&self) -> String {
        format!("std::{}", self.name)
    }
}
