//! Scenes in a link and scenes from files: a scenario as a URL fragment (`v1.` + unpadded
//! base64url of its compact JSON, see docs/formats.md) and the import of a scenario file's text.
//! Both refuse oversized input before parsing and report what is wrong as a [`ShareError`].

pub mod base64url;

pub use crate::error::{ShareError, ShareInput};
use crate::scenario::Scenario;

/// What every link of this format starts with; a later format gets a new prefix.
pub const LINK_VERSION_PREFIX: &str = "v1.";

/// The largest scenario (bytes of JSON) a link or a file may carry: far beyond any hand-made
/// scene, small enough that a pasted or hostile input cannot stall the page.
pub const MAX_SCENARIO_BYTES: usize = 1_000_000;

/// The longest link [`decode`] reads (without the `#`): the prefix and the base64url of a
/// scenario of [`MAX_SCENARIO_BYTES`] (4 characters per 3 bytes).
pub const MAX_LINK_LEN: usize = LINK_VERSION_PREFIX.len() + (4 * MAX_SCENARIO_BYTES).div_ceil(3);

/// How much of an unknown version [`ShareError::UnknownVersion`] quotes.
const MAX_QUOTED: usize = 16;

/// The scene link (URL fragment, without `#`) of `scenario`. Uses only `[A-Za-z0-9_.-]`, so it
/// needs no escaping in a URL; `decode(&encode(s)) == Ok(s)` for every valid scenario.
pub fn encode(scenario: &Scenario) -> String {
    // Plain data with string keys: serialising cannot fail.
    let json = serde_json::to_string(scenario).unwrap_or_default();
    let mut link = String::with_capacity(LINK_VERSION_PREFIX.len() + json.len().div_ceil(3) * 4);
    link.push_str(LINK_VERSION_PREFIX);
    base64url::encode_into(json.as_bytes(), &mut link);
    link
}

/// The scenario of a scene link, with or without its leading `#` (surrounding whitespace, as
/// from a paste, is ignored). Checked in order: length, version, base64url, UTF-8, then the
/// scenario itself ([`Scenario::from_json`]: parse and validate).
pub fn decode(fragment: &str) -> Result<Scenario, ShareError> {
    let trimmed = fragment.trim();
    let link = trimmed.strip_prefix('#').unwrap_or(trimmed);
    if link.len() > MAX_LINK_LEN {
        return Err(ShareError::TooLarge {
            input: ShareInput::Link,
            size: link.len(),
            limit: MAX_LINK_LEN,
        });
    }
    let Some(payload) = link.strip_prefix(LINK_VERSION_PREFIX) else {
        let version = link.split_inclusive('.').next().unwrap_or("");
        return Err(ShareError::UnknownVersion {
            found: version.chars().take(MAX_QUOTED).collect(),
        });
    };
    let bytes = base64url::decode(payload).map_err(|e| ShareError::NotBase64 {
        reason: e.to_string(),
    })?;
    let text = String::from_utf8(bytes).map_err(|e| ShareError::NotUtf8 {
        valid_up_to: e.utf8_error().valid_up_to(),
    })?;
    Scenario::from_json(&text).map_err(|error| ShareError::Scenario {
        input: ShareInput::Link,
        error,
    })
}

/// The scenario of a file's text (the scenario JSON of docs/formats.md, as `veer plan` reads
/// it; a leading byte-order mark is ignored). Refused unparsed above [`MAX_SCENARIO_BYTES`].
pub fn import(text: &str) -> Result<Scenario, ShareError> {
    if text.len() > MAX_SCENARIO_BYTES {
        return Err(ShareError::TooLarge {
            input: ShareInput::File,
            size: text.len(),
            limit: MAX_SCENARIO_BYTES,
        });
    }
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    Scenario::from_json(text).map_err(|error| ShareError::Scenario {
        input: ShareInput::File,
        error,
    })
}
