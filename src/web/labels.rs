//! Grid labels ("200 m") as page text over the canvas, placed where the scene says; the spans
//! are reused from frame to frame.

use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlElement};

use crate::scene::GridLabel;

/// The id of the overlay element that holds the labels (see `www/index.html`).
pub const LABELS_ELEMENT_ID: &str = "labels";

#[derive(Default)]
pub struct Labels {
    spans: Vec<HtmlElement>,
}

impl Labels {
    /// Shows `labels` (screen positions in physical pixels) at `pixel_ratio`.
    pub fn update(&mut self, labels: &[GridLabel], pixel_ratio: f64) {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let Some(overlay) = document.get_element_by_id(LABELS_ELEMENT_ID) else {
            return;
        };
        while self.spans.len() < labels.len() {
            let Some(span) = new_span(&document) else {
                return;
            };
            if overlay.append_child(&span).is_err() {
                return;
            }
            self.spans.push(span);
        }
        for (i, span) in self.spans.iter().enumerate() {
            let style = span.style();
            match labels.get(i) {
                Some(label) => {
                    let (x, y) = (label.screen.x / pixel_ratio, label.screen.y / pixel_ratio);
                    // Vertical lines are labelled along the bottom edge, horizontal ones on the left.
                    let (dx, dy) = if label.vertical {
                        (3.0, -16.0)
                    } else {
                        (3.0, -14.0)
                    };
                    span.set_text_content(Some(&label.text));
                    let _ = style.set_property(
                        "transform",
                        &format!("translate({:.1}px, {:.1}px)", x + dx, y + dy),
                    );
                    let _ = style.set_property("display", "block");
                }
                None => {
                    let _ = style.set_property("display", "none");
                }
            }
        }
    }
}

fn new_span(document: &Document) -> Option<HtmlElement> {
    document
        .create_element("span")
        .ok()?
        .dyn_into::<HtmlElement>()
        .ok()
}
