//! A streaming ISO 10303-21 writer: entity instances appended one by one into a buffer that is
//! handed to the output every 64 KiB, so memory does not grow with the file.
//!
//! Parameters are written in order, the commas between them by the writer: [`StepWriter::begin`]
//! opens an instance, each value call writes one parameter, [`StepWriter::open`] and
//! [`StepWriter::close`] a list or a typed value, [`StepWriter::end`] the instance. Reals are
//! written as the shortest decimal that reads back as the same `f64` (always with a `.`, as
//! Part 21 wants); strings are escaped with `''`, `\\` and `\X2\…\X0\` / `\X4\…\X0\` for
//! everything outside printable ASCII.

use std::io::{self, Write};

/// Flush to the output once the buffer holds this much.
const FLUSH_AT: usize = 64 * 1024;

pub struct StepWriter<'w> {
    out: &'w mut dyn Write,
    buf: Vec<u8>,
    next_id: u32,
    /// A parameter was written in the current list: the next one needs a comma.
    comma: bool,
    newline: &'static [u8],
    written: u64,
}

impl<'w> StepWriter<'w> {
    /// Instances get ids from `first_id` on; each ends with `newline` (`\n` or `\r\n`, as the
    /// file being added to).
    pub fn new(out: &'w mut dyn Write, first_id: u32, newline: &'static [u8]) -> Self {
        StepWriter {
            out,
            buf: Vec::with_capacity(FLUSH_AT + 4096),
            next_id: first_id,
            comma: false,
            newline,
            written: 0,
        }
    }

    /// The id the next [`StepWriter::begin`] gives.
    pub fn next_id(&self) -> u32 {
        self.next_id
    }

    /// Bytes copied through as they are (the kept parts of the input file).
    pub fn bytes(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.flush_buffer()?;
        self.written += bytes.len() as u64;
        self.out.write_all(bytes)
    }

    /// `#id=NAME(`; returns the id.
    pub fn begin(&mut self, name: &str) -> u32 {
        let id = self.next_id;
        self.next_id += 1;
        self.buf.push(b'#');
        self.integer(u64::from(id));
        self.buf.push(b'=');
        self.buf.extend_from_slice(name.as_bytes());
        self.buf.push(b'(');
        self.comma = false;
        id
    }

    /// `);` and the line break.
    pub fn end(&mut self) -> io::Result<()> {
        self.buf.extend_from_slice(b");");
        self.buf.extend_from_slice(self.newline);
        if self.buf.len() >= FLUSH_AT {
            self.flush_buffer()?;
        }
        Ok(())
    }

    /// A header entity `NAME(` (no id).
    pub fn begin_header(&mut self, name: &str) {
        self.buf.extend_from_slice(name.as_bytes());
        self.buf.push(b'(');
        self.comma = false;
    }

    /// `);` of a header entity, without a line break: it takes the place of one in the input.
    pub fn end_header(&mut self) {
        self.buf.extend_from_slice(b");");
    }

    fn separate(&mut self) {
        if self.comma {
            self.buf.push(b',');
        }
        self.comma = true;
    }

    /// `(`: a list's parameters follow until [`StepWriter::close`].
    pub fn open(&mut self) {
        self.separate();
        self.buf.push(b'(');
        self.comma = false;
    }

    /// `NAME(`: a typed parameter (`IFCLABEL('x')`), closed by [`StepWriter::close`].
    pub fn typed(&mut self, name: &str) {
        self.separate();
        self.buf.extend_from_slice(name.as_bytes());
        self.buf.push(b'(');
        self.comma = false;
    }

    pub fn close(&mut self) {
        self.buf.push(b')');
        self.comma = true;
    }

    /// `$`.
    pub fn null(&mut self) {
        self.separate();
        self.buf.push(b'$');
    }

    /// `#id`.
    pub fn reference(&mut self, id: u32) {
        self.separate();
        self.buf.push(b'#');
        self.integer(u64::from(id));
    }

    /// `.NAME.`.
    pub fn enumeration(&mut self, name: &str) {
        self.separate();
        self.buf.push(b'.');
        self.buf.extend_from_slice(name.as_bytes());
        self.buf.push(b'.');
    }

    /// A parameter copied from the input as written (a reference, `$`).
    pub fn raw(&mut self, text: &[u8]) {
        self.separate();
        self.buf.extend_from_slice(text);
    }

    pub fn int(&mut self, value: i64) {
        self.separate();
        if value < 0 {
            self.buf.push(b'-');
        }
        self.integer(value.unsigned_abs());
    }

    /// A real: the shortest decimal that reads back as `value`, with its `.`; −0 as `0.`.
    /// Not finite values have no STEP form: the callers only pass lengths and directions that
    /// the spec and the model already hold finite.
    pub fn real(&mut self, value: f64) {
        self.separate();
        let value = if value == 0.0 { 0.0 } else { value };
        let start = self.buf.len();
        // `Display` of an f64 is its shortest round-trip decimal, without an exponent.
        let _ = write!(self.buf, "{value}");
        if !self.buf[start..].contains(&b'.') {
            self.buf.push(b'.');
        }
    }

    /// A string, escaped per ISO 10303-21.
    pub fn string(&mut self, text: &str) {
        self.separate();
        self.buf.push(b'\'');
        escape_into(&mut self.buf, text);
        self.buf.push(b'\'');
    }

    fn integer(&mut self, mut n: u64) {
        let mut digits = [0u8; 20];
        let mut at = digits.len();
        loop {
            at -= 1;
            digits[at] = b'0' + (n % 10) as u8;
            n /= 10;
            if n == 0 {
                break;
            }
        }
        self.buf.extend_from_slice(&digits[at..]);
    }

    fn flush_buffer(&mut self) -> io::Result<()> {
        self.written += self.buf.len() as u64;
        self.out.write_all(&self.buf)?;
        self.buf.clear();
        Ok(())
    }

    /// Writes out what is buffered; returns the bytes written in all.
    pub fn finish(mut self) -> io::Result<u64> {
        self.flush_buffer()?;
        self.out.flush()?;
        Ok(self.written)
    }
}

/// `text` as the inside of a STEP string: printable ASCII as it is (`'` and `\` doubled), every
/// run of other characters as one `\X2\…\X0\` of UTF-16 code units, or `\X4\…\X0\` of code
/// points for those beyond the BMP.
pub fn escape_into(buf: &mut Vec<u8>, text: &str) {
    const HEX: &[u8; 16] = b"0123456789ABCDEF";
    let mut chars = text.chars().peekable();
    let plain = |c: char| (' '..='~').contains(&c);
    while let Some(c) = chars.next() {
        if plain(c) {
            if c == '\'' || c == '\\' {
                buf.push(c as u8);
            }
            buf.push(c as u8);
            continue;
        }
        let wide = u32::from(c) > 0xFFFF;
        buf.extend_from_slice(if wide { b"\\X4\\" } else { b"\\X2\\" });
        let mut next = Some(c);
        while let Some(c) = next {
            let code = u32::from(c);
            let digits = if wide { 8 } else { 4 };
            for shift in (0..digits).rev() {
                buf.push(HEX[(code >> (shift * 4)) as usize & 0xF]);
            }
            next = chars.next_if(|&n| !plain(n) && (u32::from(n) > 0xFFFF) == wide);
        }
        buf.extend_from_slice(b"\\X0\\");
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::elem::step::StepStr;

    fn escaped(text: &str) -> String {
        let mut buf = Vec::new();
        escape_into(&mut buf, text);
        String::from_utf8(buf).unwrap()
    }

    #[test]
    fn strings_are_escaped_per_part_21() {
        assert_eq!(escaped("it's a\\b"), "it''s a\\\\b");
        assert_eq!(escaped("Ziegel größer"), "Ziegel gr\\X2\\00F600DF\\X0\\er");
        assert_eq!(escaped("a😀b"), "a\\X4\\0001F600\\X0\\b");
        assert_eq!(escaped("é😀"), "\\X2\\00E9\\X0\\\\X4\\0001F600\\X0\\");
        assert_eq!(escaped("line\nbreak"), "line\\X2\\000A\\X0\\break");
    }

    proptest::proptest! {
        /// What the writer escapes, the reader decodes back.
        #[test]
        fn the_reader_decodes_what_the_writer_escapes(text in "\\PC{0,40}") {
            let mut buf = Vec::new();
            escape_into(&mut buf, &text);
            proptest::prop_assert!(buf.is_ascii());
            proptest::prop_assert_eq!(StepStr(&buf).decode(), text);
        }

        /// Reals read back exactly, always with a decimal point.
        #[test]
        fn reals_read_back_exactly(value in proptest::num::f64::NORMAL | proptest::num::f64::ZERO) {
            let mut out = Vec::new();
            let mut w = StepWriter::new(&mut out, 1, b"\n");
            w.begin("X");
            w.real(value);
            w.end().unwrap();
            w.finish().unwrap();
            let text = String::from_utf8(out).unwrap();
            let number = &text["#1=X(".len()..text.len() - ");\n".len()];
            proptest::prop_assert!(number.contains('.'));
            proptest::prop_assert_eq!(number.parse::<f64>().unwrap(), if value == 0.0 { 0.0 } else { value });
        }
    }

    #[test]
    fn parameters_are_separated_and_nested() {
        let mut out = Vec::new();
        let mut w = StepWriter::new(&mut out, 7, b"\n");
        assert_eq!(w.begin("IFCA"), 7);
        w.string("x");
        w.null();
        w.open();
        w.real(1.0);
        w.real(-0.0);
        w.real(0.25);
        w.close();
        w.typed("IFCLABEL");
        w.string("y");
        w.close();
        w.enumeration("T");
        w.reference(3);
        w.int(-12);
        w.end().unwrap();
        assert_eq!(w.next_id(), 8);
        assert_eq!(w.finish().unwrap(), out_len());
        assert_eq!(
            String::from_utf8(out).unwrap(),
            "#7=IFCA('x',$,(1.,0.,0.25),IFCLABEL('y'),.T.,#3,-12);\n"
        );
        fn out_len() -> u64 {
            "#7=IFCA('x',$,(1.,0.,0.25),IFCLABEL('y'),.T.,#3,-12);\n".len() as u64
        }
    }
}
