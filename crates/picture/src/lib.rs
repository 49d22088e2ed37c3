//! What veer shows of a plan, as plain values (no GPU): the [`camera`], the [`theme`], the draw
//! data a renderer takes ([`draw`]), the page's picture of a scenario ([`scene`]), SVG figures
//! ([`svg`]), editing by pointer and keys ([`edit`]), and the words of the panel ([`summary`])
//! and of Explain ([`explain`]), written from the plan's structure.
#![warn(missing_docs)]

pub mod camera;
pub mod draw;
pub mod edit;
pub mod explain;
pub mod scene;
pub mod summary;
pub mod svg;
pub mod theme;
