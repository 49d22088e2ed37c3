#![cfg(not(target_arch = "wasm32"))]
//! Scene links and file import (`veer::share`), as a specification: a link is `v1.` + unpadded
//! base64url of the scenario's compact JSON, uses only URL-fragment-safe characters and gives
//! back exactly the scenario it was made from; a damaged, foreign or oversized link or file gives
//! a [`ShareError`] that says what is wrong, never a panic and never a different scene.
//!
//! Exactness of the round trip rests on serde_json reading back every f64 it writes, which it
//! does with its `float_roundtrip` feature (on in native builds; see Cargo.toml).

use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine;
use proptest::prelude::*;
use veer::presets::{busy_sky, preset, PRESETS};
use veer::scenario::ScenarioError;
use veer::scenario::{Obstacle, Scenario, ScenarioPose, Vehicle, Velocity};
use veer::share::{
    decode, encode, import, ShareError, ShareInput, LINK_VERSION_PREFIX, MAX_LINK_LEN,
    MAX_SCENARIO_BYTES,
};

const EXAMPLE: &str = include_str!("fixtures/scenario.json");
const DOC: &str = include_str!("../docs/formats.md");

fn example() -> Scenario {
    Scenario::from_json(EXAMPLE).unwrap()
}

/// The link of arbitrary bytes (to build damaged links).
fn link_of(bytes: &[u8]) -> String {
    format!("{LINK_VERSION_PREFIX}{}", URL_SAFE_NO_PAD.encode(bytes))
}

fn pose(x: f64, y: f64, heading: f64) -> ScenarioPose {
    ScenarioPose { x, y, heading }
}

fn awkward() -> Scenario {
    Scenario {
        vehicles: vec![
            Vehicle {
                id: "uav \"1\" é ✈".into(),
                start: pose(0.1 + 0.2, 1e-300, -0.0),
                goal: pose(9999999.999999998, -1e7, 359.99999999999994),
                turn_radius: 0.0010000000000000002,
                speed: None,
                min_speed: None,
                max_speed: None,
                waypoints: Vec::new(),
            },
            Vehicle {
                id: "uav2".into(),
                start: pose(1685.7346560423657, -4.9e-324, 1e22),
                goal: pose(1234567.8912345679, 2.2250738585072014e-308, 1e23),
                turn_radius: 50.0,
                speed: Some(20.000000000000004),
                min_speed: None,
                max_speed: None,
                waypoints: Vec::new(),
            },
        ],
        obstacles: vec![
            Obstacle {
                id: "o1".into(),
                x: 4503599.627370497,
                y: -0.0,
                radius: 1e-10,
                margin: 0.0,
                velocity: Some(Velocity { x: -0.0, y: 1e-7 }),
            },
            Obstacle {
                id: "o2".into(),
                x: 0.30000000000000004,
                y: -9999999.999999998,
                radius: 9999999.999999998,
                margin: 1e7,
                velocity: None,
            },
        ],
        min_separation: None,
        arrive_together: false,
        arrival_time: None,
    }
}

#[test]
fn a_link_is_v1_then_base64url_of_the_compact_json() {
    let s = example();
    let link = encode(&s);
    let payload = link.strip_prefix("v1.").expect("starts with v1.");
    let json = URL_SAFE_NO_PAD.decode(payload).unwrap();
    assert_eq!(
        String::from_utf8(json).unwrap(),
        serde_json::to_string(&s).unwrap()
    );
    assert!(!link.contains('='), "no padding");
}

#[test]
fn the_round_trip_is_exact_for_awkward_numbers() {
    let s = awkward();
    s.validate().unwrap();
    let back = decode(&encode(&s)).unwrap();
    assert_eq!(back, s);
    // Bit for bit, not only `==` (which has 0.0 == -0.0): the re-encoded link is the same.
    assert_eq!(encode(&back), encode(&s));
    // serde_json writes −0.0 as `-0.0` and reads the sign back.
    assert_eq!(
        back.vehicles[0].start.heading.to_bits(),
        (-0.0f64).to_bits()
    );
    assert_eq!(back.obstacles[0].y.to_bits(), (-0.0f64).to_bits());
    assert_eq!(back.vehicles[0].start.x, 0.1 + 0.2);
    assert_eq!(back.vehicles[0].turn_radius, 0.0010000000000000002);
    assert_eq!(back.vehicles[0].start.y, 1e-300);
}

#[test]
fn optional_fields_absent_stay_absent_and_present_stay_present() {
    let mut s = example();
    s.vehicles[0].speed = None;
    s.obstacles[0].velocity = None;
    let link = encode(&s);
    let json = String::from_utf8(URL_SAFE_NO_PAD.decode(&link[3..]).unwrap()).unwrap();
    assert!(
        !json.contains("speed") && !json.contains("velocity"),
        "{json}"
    );
    assert_eq!(decode(&link).unwrap(), s);
    let full = example();
    assert!(full.vehicles[0].speed.is_some() && full.obstacles[0].velocity.is_some());
    assert_eq!(decode(&encode(&full)).unwrap(), full);
    let empty = Scenario {
        vehicles: vec![],
        obstacles: vec![],
        min_separation: None,
        arrive_together: false,
        arrival_time: None,
    };
    assert_eq!(decode(&encode(&empty)).unwrap(), empty);
}

#[test]
fn every_preset_survives_a_link() {
    for p in PRESETS {
        let s = preset(p.id, 7).unwrap();
        assert_eq!(decode(&encode(&s)).unwrap(), s, "{}", p.id);
    }
}

#[test]
fn a_leading_hash_and_surrounding_whitespace_are_accepted() {
    let s = example();
    let link = encode(&s);
    assert_eq!(decode(&format!("#{link}")).unwrap(), s);
    assert_eq!(decode(&format!("  #{link}\n")).unwrap(), s);
    // Only one '#'.
    assert!(decode(&format!("##{link}")).is_err());
}

#[test]
fn the_example_link_is_documented() {
    let link = encode(&example());
    assert!(
        DOC.contains(&format!("#{link}")),
        "docs/formats.md shows the example's link:\n#{link}"
    );
}

#[test]
fn one_character_changed_is_caught() {
    let link = encode(&example());
    // The first character after "v1." carries the top bits of the JSON's '{': changing 'e' to
    // 'f' makes it '~'.
    assert_eq!(&link[3..4], "e");
    let tampered = format!("v1.f{}", &link[4..]);
    let err = decode(&tampered).unwrap_err();
    assert!(
        matches!(
            err,
            ShareError::Scenario {
                input: ShareInput::Link,
                error: ScenarioError::Parse { .. }
            }
        ),
        "{err:?}"
    );
    assert!(
        err.to_string()
            .starts_with("the link's scene is not valid: .: expected value at line 1 column 1"),
        "{err}"
    );
    // A character outside the alphabet.
    let tampered = format!("{}!{}", &link[..10], &link[11..]);
    let err = decode(&tampered).unwrap_err();
    assert!(matches!(err, ShareError::NotBase64 { .. }), "{err:?}");
    assert_eq!(
        err.to_string(),
        "the link is damaged: not valid base64url (invalid character '!' at offset 7)"
    );
    // A '+' or '/' (plain base64, not base64url).
    let tampered = format!("{}+{}", &link[..10], &link[11..]);
    assert!(matches!(
        decode(&tampered),
        Err(ShareError::NotBase64 { .. })
    ));
}

#[test]
fn a_truncated_link_is_caught() {
    let link = encode(&example());
    // A whole base64 quantum (4 characters, 3 bytes) less: valid base64 of cut-off JSON.
    let err = decode(&link[..link.len() - 4]).unwrap_err();
    assert!(
        matches!(
            err,
            ShareError::Scenario {
                error: ScenarioError::Parse { .. },
                ..
            }
        ),
        "{err:?}"
    );
    assert!(err.to_string().contains("EOF while parsing"), "{err}");
    // Any cut is an error, of one of the damage kinds.
    for n in 4..link.len() {
        match decode(&link[..n]) {
            Err(ShareError::NotBase64 { .. } | ShareError::NotUtf8 { .. }) => {}
            Err(ShareError::Scenario { error, .. }) => {
                assert!(matches!(error, ScenarioError::Parse { .. }), "{n}: {error}")
            }
            other => panic!("cut at {n}: {other:?}"),
        }
    }
    // Nothing after the version.
    let err = decode("v1.").unwrap_err();
    assert!(
        err.to_string().contains("EOF while parsing a value"),
        "{err}"
    );
}

#[test]
fn a_wrong_or_missing_version_is_named() {
    let link = encode(&example());
    let v2 = format!("v2.{}", &link[3..]);
    let err = decode(&v2).unwrap_err();
    assert_eq!(
        err,
        ShareError::UnknownVersion {
            found: "v2.".into()
        }
    );
    assert_eq!(
        err.to_string(),
        "the link does not start with a known version (expected \"v1.\"), it starts with \"v2.\""
    );
    // A bare payload: what was found is quoted, cut to 16 characters.
    let err = decode(&link[3..]).unwrap_err();
    assert_eq!(
        err,
        ShareError::UnknownVersion {
            found: link[3..19].into()
        }
    );
    assert_eq!(
        decode("").unwrap_err(),
        ShareError::UnknownVersion { found: "".into() }
    );
    assert_eq!(
        decode("#V1.abc").unwrap_err(),
        ShareError::UnknownVersion {
            found: "V1.".into()
        }
    );
    // Non-ASCII is cut at a character, not a byte.
    let err = decode(&"✈".repeat(40)).unwrap_err();
    assert_eq!(
        err,
        ShareError::UnknownVersion {
            found: "✈".repeat(16)
        }
    );
}

#[test]
fn base64_of_something_else_is_caught() {
    // Not JSON.
    let err = decode(&link_of(b"hello")).unwrap_err();
    assert!(
        matches!(
            err,
            ShareError::Scenario {
                error: ScenarioError::Parse { .. },
                ..
            }
        ),
        "{err:?}"
    );
    assert!(err.to_string().contains("line 1 column 1"), "{err}");
    // Not text.
    let err = decode(&link_of(&[b'{', 0xff, 0xfe])).unwrap_err();
    assert_eq!(err, ShareError::NotUtf8 { valid_up_to: 1 });
    assert_eq!(
        err.to_string(),
        "the link is damaged: its scene is not UTF-8 text (invalid byte at position 1)"
    );
    // JSON, but not a scenario.
    let err = decode(&link_of(br#""hello""#)).unwrap_err();
    assert!(
        err.to_string().contains("expected struct Scenario"),
        "{err}"
    );
}

#[test]
fn a_scenario_with_an_unknown_field_or_a_bad_value_is_named() {
    let err = decode(&link_of(
        br#"{"vehicles":[],"obstacles":[],"colour":"red"}"#,
    ))
    .unwrap_err();
    assert!(matches!(err, ShareError::Scenario { .. }), "{err:?}");
    assert!(err.to_string().contains("unknown field `colour`"), "{err}");

    let mut s = example();
    s.vehicles[0].turn_radius = -5.0;
    let err = decode(&encode(&s)).unwrap_err();
    assert_eq!(
        err.to_string(),
        "the link's scene is not valid: vehicles[0].turn_radius: must be greater than 0, got -5"
    );
    assert_eq!(
        err,
        ShareError::Scenario {
            input: ShareInput::Link,
            error: ScenarioError::Invalid {
                field: "vehicles[0].turn_radius".into(),
                reason: "must be greater than 0, got -5".into()
            }
        }
    );
}

#[test]
fn the_size_limit_is_checked_before_decoding() {
    assert_eq!(MAX_LINK_LEN, 3 + 1_333_334);
    // Too long, whatever it holds (not even a version).
    let long = "!".repeat(MAX_LINK_LEN + 1);
    let err = decode(&long).unwrap_err();
    assert_eq!(
        err,
        ShareError::TooLarge {
            input: ShareInput::Link,
            size: MAX_LINK_LEN + 1,
            limit: MAX_LINK_LEN
        }
    );
    assert_eq!(
        err.to_string(),
        "the link is 1333338 characters; the limit is 1333337"
    );
    // The longest allowed is decoded: here 10⁶ zero bytes, which are not JSON.
    let longest = format!("v1.{}", "A".repeat(MAX_LINK_LEN - 3));
    assert!(matches!(decode(&longest), Err(ShareError::Scenario { .. })));
}

#[test]
fn a_scene_up_to_the_limit_fits_in_a_link() {
    // A busy sky cut to the most obstacles whose JSON fits in MAX_SCENARIO_BYTES.
    let mut s = busy_sky(3, 20_000);
    let size = |s: &Scenario| serde_json::to_string(s).unwrap().len();
    assert!(size(&s) > MAX_SCENARIO_BYTES);
    let (mut lo, mut hi) = (0, s.obstacles.len());
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        let mut t = s.clone();
        t.obstacles.truncate(mid);
        if size(&t) <= MAX_SCENARIO_BYTES {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    s.obstacles.truncate(hi);
    let over = s.clone();
    s.obstacles.truncate(lo);
    assert_eq!(decode(&encode(&s)).unwrap(), s);
    assert!(matches!(
        decode(&encode(&over)),
        Err(ShareError::TooLarge {
            input: ShareInput::Link,
            ..
        })
    ));
}

#[test]
fn import_reads_the_scenario_format() {
    assert_eq!(import(EXAMPLE).unwrap(), example());
    // Pretty-printed, with a byte-order mark, as an editor may save it.
    let pretty = format!("\u{feff}{}", example().to_json());
    assert_eq!(import(&pretty).unwrap(), example());
}

#[test]
fn import_refuses_a_file_over_the_limit() {
    let text = " ".repeat(MAX_SCENARIO_BYTES + 1);
    let err = import(&text).unwrap_err();
    assert_eq!(
        err,
        ShareError::TooLarge {
            input: ShareInput::File,
            size: 1_000_001,
            limit: 1_000_000
        }
    );
    assert_eq!(
        err.to_string(),
        "the file is 1000001 bytes; the limit is 1000000"
    );
    // At the limit it is parsed (whitespace around the example).
    let padded = format!(
        "{EXAMPLE}{}",
        " ".repeat(MAX_SCENARIO_BYTES - EXAMPLE.len())
    );
    assert_eq!(import(&padded).unwrap(), example());
}

#[test]
fn import_of_broken_json_names_the_line_and_field() {
    let err = import("{\n  \"vehicles\": [\n    {\"id\": \"uav1\",,\n").unwrap_err();
    assert!(
        matches!(
            err,
            ShareError::Scenario {
                input: ShareInput::File,
                error: ScenarioError::Parse { .. }
            }
        ),
        "{err:?}"
    );
    let msg = err.to_string();
    assert!(
        msg.starts_with("the file's scene is not valid: vehicles[0]"),
        "{msg}"
    );
    assert!(msg.contains("line 3 column"), "{msg}");

    let err = import(&EXAMPLE.replace("\"margin\":10", "\"margin\":-1")).unwrap_err();
    assert_eq!(
        err.to_string(),
        "the file's scene is not valid: obstacles[0].margin: must be at least 0, got -1"
    );
}

// --- properties -------------------------------------------------------------------------

/// Any finite f64, every bit pattern class (subnormals, ±0, huge).
fn any_finite() -> impl Strategy<Value = f64> + Clone {
    use proptest::num::f64::{NEGATIVE, NORMAL, POSITIVE, SUBNORMAL, ZERO};
    POSITIVE | NEGATIVE | NORMAL | SUBNORMAL | ZERO
}

/// A finite f64 of every bit pattern class within the supported range of positions (±10⁷):
/// any finite value, scaled down into it where it is larger.
fn finite() -> impl Strategy<Value = f64> + Clone {
    any_finite().prop_map(|x| if x.abs() <= 1e7 { x } else { x % 1e7 })
}

/// A velocity component of every bit pattern class within the supported range (±10⁴ m/s).
fn speed() -> impl Strategy<Value = f64> + Clone {
    any_finite().prop_map(|x| if x.abs() <= 1e4 { x } else { x % 1e4 })
}

/// A positive f64 within the supported range of turn radii (10⁻³ to 10⁶ m), awkward digits
/// included.
fn positive() -> impl Strategy<Value = f64> {
    prop_oneof![1e-3..1e6f64, 1.0..1000.0f64]
}

fn scenario() -> impl Strategy<Value = Scenario> {
    let pose = || (finite(), finite(), finite()).prop_map(|(x, y, heading)| pose(x, y, heading));
    let vehicle = (
        any::<String>(),
        pose(),
        pose(),
        positive(),
        proptest::option::of(positive()),
    );
    let obstacle = (
        any::<String>(),
        finite(),
        finite(),
        positive(),
        prop_oneof![Just(0.0), positive()],
        proptest::option::of((speed(), speed()).prop_map(|(x, y)| Velocity { x, y })),
    );
    (
        proptest::collection::vec(vehicle, 0..4),
        proptest::collection::vec(obstacle, 0..6),
    )
        .prop_map(|(vs, os)| Scenario {
            // Unique ids: the index, then anything (the index has no ':').
            vehicles: vs
                .into_iter()
                .enumerate()
                .map(|(i, (name, start, goal, turn_radius, speed))| Vehicle {
                    id: format!("{i}:{name}"),
                    start,
                    goal,
                    turn_radius,
                    speed,
                    min_speed: None,
                    max_speed: None,
                    waypoints: Vec::new(),
                })
                .collect(),
            obstacles: os
                .into_iter()
                .enumerate()
                .map(|(i, (name, x, y, radius, margin, velocity))| Obstacle {
                    id: format!("{i}:{name}"),
                    x,
                    y,
                    radius,
                    margin,
                    velocity,
                })
                .collect(),
            min_separation: None,
            arrive_together: false,
            arrival_time: None,
        })
}

fn fragment_safe(link: &str) -> bool {
    link.bytes()
        .all(|b| b.is_ascii_alphanumeric() || matches!(b, b'_' | b'.' | b'-'))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn decode_of_encode_is_the_scenario_bit_for_bit(s in scenario()) {
        prop_assume!(s.validate().is_ok());
        let link = encode(&s);
        prop_assert!(fragment_safe(&link), "{}", link);
        let back = decode(&link).unwrap();
        prop_assert_eq!(&back, &s);
        prop_assert_eq!(encode(&back), link);
    }

    #[test]
    fn one_character_changed_never_panics(s in scenario(), at in any::<prop::sample::Index>(), c in any::<char>()) {
        let link = encode(&s);
        let i = 3 + at.index(link.len() - 3);
        let tampered = format!("{}{c}{}", &link[..i], &link[i + 1..]);
        // Either an error or a scene that passed validation (a link carries no checksum: a
        // changed digit is another valid scene).
        if let Ok(t) = decode(&tampered) {
            prop_assert!(t.validate().is_ok());
        }
    }

    #[test]
    fn any_text_gives_a_scene_or_an_error(text in any::<String>()) {
        let _ = decode(&text);
        let _ = import(&text);
    }
}

proptest! {
    /// share.rs's own base64url codec agrees with the `base64` crate's on any bytes, both ways,
    /// and refuses what the crate refuses.
    #[test]
    fn the_link_codec_agrees_with_the_base64_crate(
        bytes in proptest::collection::vec(any::<u8>(), 0..300),
        text in "[A-Za-z0-9_+/!-]{0,12}",
    ) {
        let mut ours = String::new();
        veer::share::base64url::encode_into(&bytes, &mut ours);
        prop_assert_eq!(&ours, &URL_SAFE_NO_PAD.encode(&bytes));
        prop_assert_eq!(veer::share::base64url::decode(&ours).ok(), Some(bytes));
        prop_assert_eq!(veer::share::base64url::decode(&text).ok(), URL_SAFE_NO_PAD.decode(&text).ok());
    }
}
