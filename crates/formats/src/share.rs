//! Scenes in a link and scenes from files: a scenario as a URL fragment (`v1.` + unpadded
//! base64url of its compact JSON, see docs/formats.md) and the import of a scenario file's text.
//! Both refuse oversized input before parsing and report what is wrong as a [`ShareError`].

pub mod base64url;

use thiserror::Error;

use crate::scenario::Scenario;
use crate::scenario::ScenarioError;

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
    let json = serde_json::to_string(scenario).expect("a scenario serialises");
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

/// Where a shared scene came from, to say so in [`ShareError`]'s messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShareInput {
    /// A scene link (the URL fragment made by [`crate::share::encode`]).
    Link,
    /// An imported scenario file.
    File,
}

impl ShareInput {
    /// What its size is counted in, for the messages.
    pub const fn unit(self) -> &'static str {
        match self {
            ShareInput::Link => "characters",
            ShareInput::File => "bytes",
        }
    }
}

impl std::fmt::Display for ShareInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ShareInput::Link => "link",
            ShareInput::File => "file",
        })
    }
}

/// A scene link or an imported file that does not give a scenario (see [`crate::share`]).
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ShareError {
    /// Longer than a scene of [`crate::share::MAX_SCENARIO_BYTES`] can be; refused before
    /// decoding anything.
    #[error("the {input} is {size} {unit}; the limit is {limit}", unit = .input.unit())]
    TooLarge {
        /// A link or a file.
        input: ShareInput,
        /// Its length (bytes; a valid link is ASCII, so also its characters).
        size: usize,
        /// The most allowed.
        limit: usize,
    },
    /// The link does not start with a version this code reads ([`crate::share::LINK_VERSION_PREFIX`]).
    #[error(
        "the link does not start with a known version (expected \"v1.\"), it starts with {found:?}"
    )]
    UnknownVersion {
        /// The start of the link up to its first `.` (at most 16 characters).
        found: String,
    },
    /// After the version, the link is not unpadded base64url.
    #[error("the link is damaged: not valid base64url ({reason})")]
    NotBase64 {
        /// What the decoder found, e.g. `Invalid symbol 61, offset 12.`
        reason: String,
    },
    /// The decoded bytes are not UTF-8 text.
    #[error(
        "the link is damaged: its scene is not UTF-8 text (invalid byte at position {valid_up_to})"
    )]
    NotUtf8 {
        /// How many bytes are valid text.
        valid_up_to: usize,
    },
    /// The text is not a valid scenario; the message names the field.
    #[error("the {input}'s scene is not valid: {error}")]
    Scenario {
        /// A link or a file.
        input: ShareInput,
        /// Why, naming the field (e.g. `vehicles[0].turn_radius: must be greater than 0, got -5`).
        error: ScenarioError,
    },
}
