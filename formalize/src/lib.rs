//! Task formalization from 2D drawings (paper §3.2): a vision-language model reads a shop
//! drawing and writes `.asm` rules, which are checked at once and sent back until clean.

pub mod client;
pub mod eval;
pub mod extract;
pub mod prompt;
pub mod repair;
