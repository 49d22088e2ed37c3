//! Where in a JSON document a parse error lies, as a field path like `vehicles[0].turn_radius`.
//!
//! serde_json reports a line and column; users want the field. This scans the text up to that
//! position and reads the path off the open objects and arrays. One small non-generic function
//! instead of `serde_path_to_error`'s wrappers around every visitor: in the browser's wasm those
//! cost ~4 KB gzipped of a 150 KB budget. `tests/json_path.rs` checks it gives the same paths.

use serde_json::error::Category;

/// The path (`.` for the top level) of the value serde_json was reading at 1-based `line`,
/// `column` (its position: `column` bytes of that line have been read) when it failed with an
/// error of `category`.
///
/// A field is in the path while its value is read (an element from its first byte). Its key
/// alone, or its complete value, count only for data errors, which serde raises about what was
/// just read (an unknown key, a wrong type, a missing field); a syntax error or the end of
/// input there belongs to the object or array around it.
pub fn at(text: &str, line: usize, column: usize, category: Category) -> String {
    let end = offset(text, line, column);
    let mut stack: Vec<Frame<'_>> = Vec::new();
    // Where the scalar (number or literal) being read began, if one is.
    let mut scalar: Option<usize> = None;
    let mut bytes = text.as_bytes()[..end].iter();
    while let Some(&b) = bytes.next() {
        let at = end - bytes.len() - 1;
        let token = |from: usize| &text.as_bytes()[from..at];
        let structural =
            matches!(b, b'"' | b'{' | b'[' | b'}' | b']' | b':' | b',') || b.is_ascii_whitespace();
        if !structural {
            let number_byte = b.is_ascii_digit() || matches!(b, b'.' | b'e' | b'E' | b'+' | b'-');
            match scalar {
                // A byte after a complete value is garbage, not a new value.
                None if stack.last().is_some_and(|f| f.slot == Slot::Done) => {}
                None => {
                    open_value(&mut stack);
                    scalar = Some(at);
                }
                Some(from)
                    if is_literal(token(from)) || (is_number(token(from)) && !number_byte) =>
                {
                    // serde_json has read a whole value; what follows is garbage after it.
                    scalar = None;
                    close_value(&mut stack);
                }
                Some(_) => {}
            }
            continue;
        }
        if scalar.take().is_some() {
            close_value(&mut stack);
        }
        match b {
            b'"' => {
                let is_key =
                    matches!(stack.last(), Some(f) if f.is_object && f.slot == Slot::Empty);
                if !is_key {
                    open_value(&mut stack);
                }
                let from = at + 1;
                let mut closed = false;
                while let Some(&c) = bytes.next() {
                    match c {
                        b'"' => {
                            closed = true;
                            break;
                        }
                        b'\\' => drop(bytes.next()),
                        _ => {}
                    }
                }
                match (is_key, stack.last_mut()) {
                    (true, Some(frame)) if closed => {
                        // As written (escapes too): quotes are ASCII, so these are char bounds.
                        frame.key = &text[from..end - bytes.len() - 1];
                        frame.slot = Slot::Key;
                    }
                    _ if closed => close_value(&mut stack),
                    _ => {}
                }
            }
            b'{' | b'[' => {
                open_value(&mut stack);
                stack.push(Frame {
                    is_object: b == b'{',
                    key: "",
                    index: 0,
                    slot: Slot::Empty,
                });
            }
            // A bracket of the wrong kind is the syntax error itself and closes nothing.
            b'}' | b']' if stack.last().is_some_and(|f| f.is_object == (b == b'}')) => {
                stack.pop();
                close_value(&mut stack);
            }
            b':' => {
                if let Some(frame) = stack
                    .last_mut()
                    .filter(|f| f.is_object && f.slot == Slot::Key)
                {
                    frame.slot = Slot::Open;
                }
            }
            b',' => {
                if let Some(frame) = stack.last_mut() {
                    frame.slot = Slot::Empty;
                    frame.index += 1;
                }
            }
            _ => {}
        }
    }
    // A number or literal at the error is still being read (e.g. `1e999`, out of range), unless
    // the input ends there and it is complete.
    let bytes = text.as_bytes();
    let complete = |from: usize| is_literal(&bytes[from..end]) || is_number(&bytes[from..end]);
    if scalar.is_some_and(complete) && end == text.len() {
        close_value(&mut stack);
    }
    let mut path = String::new();
    for frame in &stack {
        let shown = match frame.slot {
            Slot::Empty => false,
            Slot::Open => true,
            Slot::Key | Slot::Done => category == Category::Data,
        };
        match (shown, frame.is_object) {
            (false, _) => {}
            (true, true) => {
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(frame.key);
            }
            (true, false) => {
                path.push('[');
                path.push_str(&frame.index.to_string());
                path.push(']');
            }
        }
    }
    if path.is_empty() {
        path.push('.');
    }
    path
}

/// An open object or array while scanning.
struct Frame<'a> {
    is_object: bool,
    /// The last key read (objects).
    key: &'a str,
    /// The element being read (arrays).
    index: usize,
    slot: Slot,
}

/// How far the current field or element has been read.
#[derive(Clone, Copy, PartialEq)]
enum Slot {
    /// Nothing of it yet (after `{`, `[` or `,`).
    Empty,
    /// Its key has been read (objects), not yet the `:`.
    Key,
    /// Its value is being read.
    Open,
    /// Its value is complete.
    Done,
}

/// A value starts in the innermost container: an array's element with its first byte, an
/// object's with the `:` after its key (anything else there is a syntax error, not a value).
fn open_value(stack: &mut [Frame<'_>]) {
    if let Some(frame) = stack.last_mut() {
        if !frame.is_object {
            frame.slot = Slot::Open;
        }
    }
}

/// The value in the innermost container is complete.
fn close_value(stack: &mut [Frame<'_>]) {
    if let Some(frame) = stack.last_mut() {
        frame.slot = Slot::Done;
    }
}

/// `true`, `false` or `null`.
fn is_literal(s: &[u8]) -> bool {
    matches!(s, b"true" | b"false" | b"null")
}

/// A complete number, given serde_json accepted its bytes so far: one that ends in a digit
/// (`1.`, `1e` and `-` are cut short).
fn is_number(s: &[u8]) -> bool {
    s.last().is_some_and(u8::is_ascii_digit)
}

/// The byte offset of serde_json's `line`, `column` (clamped to the text).
fn offset(text: &str, line: usize, column: usize) -> usize {
    let line_start = text
        .match_indices('\n')
        .nth(line.saturating_sub(2))
        .map_or(0, |(i, _)| i + 1);
    let start = if line <= 1 { 0 } else { line_start };
    (start + column).min(text.len())
}

#[cfg(test)]
mod tests {
    use super::at;
    use serde_json::error::Category::{Data, Eof};

    #[test]
    fn names_the_field_being_read() {
        let text = r#"{"vehicles": [{"id": "a"}, {"turn_radius": "x"}]}"#;
        let col = text.find("\"x\"").unwrap() + 3;
        assert_eq!(at(text, 1, col, Data), "vehicles[1].turn_radius");
        assert_eq!(at(text, 1, col, Eof), "vehicles[1]");
        let col = text.find('}').unwrap() + 1;
        assert_eq!(at(text, 1, col, Data), "vehicles[0]");
        assert_eq!(at(text, 1, 0, Data), ".");
    }

    #[test]
    fn counts_lines_and_skips_escaped_quotes() {
        let text = "{\n \"a\\\"b\": 1,\n \"obstacles\": [1, 2,\n 3";
        assert_eq!(at(text, 4, 2, Eof), "obstacles");
        assert_eq!(at(text, 4, 2, Data), "obstacles[2]");
        assert_eq!(at(text, 2, 10, Data), r#"a\"b"#, "keys as written");
        assert_eq!(at(text, 2, 11, Data), ".");
    }

    #[test]
    fn never_panics_on_any_text_or_position() {
        let pieces = [
            "{", "}", "[", "]", "\"", "\\", ":", ",", "é", "1", "e", "tru", " ", "\n", "ключ",
        ];
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = |n: usize| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 33) as usize % n
        };
        for _ in 0..20_000 {
            let text: String = (0..next(24)).map(|_| pieces[next(pieces.len())]).collect();
            let (line, column) = (next(4), next(text.len() + 3));
            let path = at(&text, line, column, if next(2) == 0 { Data } else { Eof });
            assert!(!path.is_empty());
        }
    }
}
