//! Unpadded base64url (RFC 4648 §5): the link's alphabet `A–Z a–z 0–9 - _`. Hand-written
//! rather than the `base64` crate because it is 2 KB less of the page's wasm, whose WebGPU build
//! is at its budget; `tests/share.rs` checks it against that crate on random bytes.

const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

/// Appends the unpadded base64url of `bytes` to `out`.
pub fn encode_into(bytes: &[u8], out: &mut String) {
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = u32::from(b[0]) << 16 | u32::from(b[1]) << 8 | u32::from(b[2]);
        // 2, 3 or 4 characters for 1, 2 or 3 bytes.
        for i in 0..=chunk.len() {
            out.push(char::from(ALPHABET[(n >> (18 - 6 * i) & 63) as usize]));
        }
    }
}

/// Why a text is not unpadded base64url.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Invalid {
    /// A byte outside the alphabet, at this offset.
    Symbol {
        /// The byte.
        byte: u8,
        /// Its offset in the text.
        offset: usize,
    },
    /// A length of 4k + 1 characters (no whole byte in the last one).
    Length,
    /// The last character carries bits that no encoder writes (a non-canonical ending).
    Trailing {
        /// The offset of that character.
        offset: usize,
    },
}

impl std::fmt::Display for Invalid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Invalid::Symbol { byte, offset } if byte.is_ascii_graphic() => {
                write!(
                    f,
                    "invalid character '{}' at offset {offset}",
                    char::from(byte)
                )
            }
            Invalid::Symbol { byte, offset } => {
                write!(f, "invalid byte 0x{byte:02x} at offset {offset}")
            }
            Invalid::Length => f.write_str("its length leaves one character over"),
            Invalid::Trailing { offset } => {
                write!(f, "non-canonical last character at offset {offset}")
            }
        }
    }
}

fn value(byte: u8) -> Option<u32> {
    let v = match byte {
        b'A'..=b'Z' => byte - b'A',
        b'a'..=b'z' => byte - b'a' + 26,
        b'0'..=b'9' => byte - b'0' + 52,
        b'-' => 62,
        b'_' => 63,
        _ => return None,
    };
    Some(u32::from(v))
}

/// The bytes of an unpadded base64url text.
pub fn decode(text: &str) -> Result<Vec<u8>, Invalid> {
    let input = text.as_bytes();
    if input.len() % 4 == 1 {
        return Err(Invalid::Length);
    }
    let mut out = Vec::with_capacity(input.len() / 4 * 3 + 2);
    for (c, chunk) in input.chunks(4).enumerate() {
        let mut n = 0u32;
        for (i, &byte) in chunk.iter().enumerate() {
            let v = value(byte).ok_or(Invalid::Symbol {
                byte,
                offset: 4 * c + i,
            })?;
            n |= v << (18 - 6 * i);
        }
        let bytes = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
        let whole = chunk.len() - 1;
        // The bits below the last whole byte must be zero.
        if whole < 3 && n & ((1 << (24 - 8 * whole)) - 1) != 0 {
            return Err(Invalid::Trailing {
                offset: 4 * c + chunk.len() - 1,
            });
        }
        out.extend_from_slice(&bytes[..whole]);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn enc(bytes: &[u8]) -> String {
        let mut s = String::new();
        encode_into(bytes, &mut s);
        s
    }

    #[test]
    fn rfc_4648_test_vectors_without_padding() {
        for (plain, coded) in [
            ("", ""),
            ("f", "Zg"),
            ("fo", "Zm8"),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg"),
            ("fooba", "Zm9vYmE"),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(enc(plain.as_bytes()), coded);
            assert_eq!(decode(coded).unwrap(), plain.as_bytes());
        }
        // The two characters that differ from plain base64.
        assert_eq!(enc(&[0xfb, 0xff]), "-_8");
        assert_eq!(decode("-_8").unwrap(), [0xfb, 0xff]);
    }

    #[test]
    fn bad_input_says_what_and_where() {
        assert_eq!(
            decode("Zm9v!A"),
            Err(Invalid::Symbol {
                byte: b'!',
                offset: 4
            })
        );
        assert_eq!(
            decode("Zm+v"),
            Err(Invalid::Symbol {
                byte: b'+',
                offset: 2
            })
        );
        assert_eq!(decode("Zm9vY"), Err(Invalid::Length));
        // "Zh" decodes the same byte as "Zg" with a stray low bit.
        assert_eq!(decode("Zh"), Err(Invalid::Trailing { offset: 1 }));
        assert_eq!(decode("Zm9"), Err(Invalid::Trailing { offset: 2 }));
        assert_eq!(
            Invalid::Symbol {
                byte: b'!',
                offset: 7
            }
            .to_string(),
            "invalid character '!' at offset 7"
        );
        assert_eq!(
            Invalid::Symbol {
                byte: 0xc3,
                offset: 0
            }
            .to_string(),
            "invalid byte 0xc3 at offset 0"
        );
    }
}
