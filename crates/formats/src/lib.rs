//! veer's formats and what plans a file whole: the scenario JSON ([`scenario`], with errors
//! naming the field, [`json_path`]), the plan JSON `veer plan` prints ([`plan`]), scene links
//! ([`share`]), the example scenes ([`presets`]) and the page's timeline of a scene in time
//! ([`timeline`], with its wire list). Built on `veer_core`; nothing below imports it.
#![warn(missing_docs)]

pub mod json_path;
pub mod plan;
pub mod presets;
pub mod scenario;
pub mod share;
pub mod timeline;
