//! The fixed Dubins cases of tests/fixtures/dubins_cases.json, shared by the native test that
//! produces and checks them and the wasm test that must reproduce them.
#![allow(dead_code)]

use serde::{Deserialize, Serialize};
use veer::geom::Pose;

/// One query and its expected shortest path, as computed natively.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// Start `[x, y, heading_deg]`.
    pub start: [f64; 3],
    /// Goal `[x, y, heading_deg]`.
    pub goal: [f64; 3],
    /// Turn radius.
    pub rho: f64,
    /// Expected shortest length.
    pub length: f64,
    /// Expected word.
    pub word: String,
    /// Whether another word is within 1e-9 of the shortest (then only the length is
    /// compared: which of two equal paths wins may differ in the last bit between platforms).
    pub tie: bool,
}

impl Case {
    pub fn start_pose(&self) -> Pose {
        Pose::from_degrees(self.start[0], self.start[1], self.start[2])
    }

    pub fn goal_pose(&self) -> Pose {
        Pose::from_degrees(self.goal[0], self.goal[1], self.goal[2])
    }
}

pub const FIXTURE: &str = include_str!("../fixtures/dubins_cases.json");

pub fn load() -> Vec<Case> {
    serde_json::from_str(FIXTURE).expect("tests/fixtures/dubins_cases.json is a list of cases")
}
