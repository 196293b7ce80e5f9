//! Deterministic IFC GlobalIds: a name-based UUID (version 8, from SHA-256 of a name such as
//! the wall's GlobalId and a unit id) in IFC's 22-character base-64 form, so that exporting the
//! same spec twice gives the same ids, and the same bytes.

use sha2::{Digest, Sha256};

/// IFC's alphabet for compressed GUIDs (not RFC 4648's).
const ALPHABET: &[u8; 64] = b"0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";

/// The GlobalId named by `parts` (joined by `/`, which no GlobalId or unit id contains).
pub fn global_id(parts: &[&str]) -> [u8; 22] {
    let mut hash = Sha256::new();
    for (i, part) in parts.iter().enumerate() {
        if i > 0 {
            hash.update(b"/");
        }
        hash.update(part.as_bytes());
    }
    let digest = hash.finalize();
    let mut bytes = [0u8; 16];
    bytes.copy_from_slice(&digest[..16]);
    // RFC 9562: version 8 (custom, here name-based on SHA-256), variant 10.
    bytes[6] = (bytes[6] & 0x0F) | 0x80;
    bytes[8] = (bytes[8] & 0x3F) | 0x80;
    compress(u128::from_be_bytes(bytes))
}

/// 128 bits as 22 characters: the first carries the top 2 bits, each other one 6.
pub fn compress(value: u128) -> [u8; 22] {
    let mut out = [0u8; 22];
    for (i, c) in out.iter_mut().enumerate() {
        let shift = 6 * (21 - i);
        *c = ALPHABET[((value >> shift) & 0x3F) as usize];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compression_matches_ifc_form() {
        // IfcOpenShell's ifcopenshell.guid.compress("00000000000000000000000000000000") and of all ones.
        assert_eq!(&compress(0), b"0000000000000000000000");
        assert_eq!(&compress(u128::MAX), b"3$$$$$$$$$$$$$$$$$$$$$");
    }

    #[test]
    fn ids_are_stable_and_distinct() {
        let a = global_id(&["1Zmlh46q91mB9EyXQvK4hq", "c0u1", "part"]);
        assert_eq!(a, global_id(&["1Zmlh46q91mB9EyXQvK4hq", "c0u1", "part"]));
        assert_ne!(a, global_id(&["1Zmlh46q91mB9EyXQvK4hq", "c0u1", "pset"]));
        assert!(b"0123".contains(&a[0]), "the first character holds 2 bits");
    }
}
