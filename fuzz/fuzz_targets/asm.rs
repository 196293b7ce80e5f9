#![no_main]

#[path = "../../lang/tests/invariants/mod.rs"]
mod invariants;

libfuzzer_sys::fuzz_target!(|data: &[u8]| invariants::asm_bytes(data));
