//! Grid labels ("200 m") and construction notes ("L 78.5 m") as page text over the canvas,
//! placed where the scene says; the spans are reused from frame to frame.

use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlElement};

use veer_picture::scene::{GridLabel, Note};

/// The id of the overlay element that holds the labels (see `www/index.html`).
pub const LABELS_ELEMENT_ID: &str = "labels";

#[derive(Default)]
pub struct Labels {
    spans: Vec<HtmlElement>,
}

impl Labels {
    /// Shows `labels` and `notes` (screen positions in physical pixels) at `pixel_ratio`.
    pub fn update(&mut self, labels: &[GridLabel], notes: &[Note], pixel_ratio: f64) {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let Some(overlay) = document.get_element_by_id(LABELS_ELEMENT_ID) else {
            return;
        };
        while self.spans.len() < labels.len() + notes.len() {
            let Some(span) = new_span(&document) else {
                return;
            };
            if overlay.append_child(&span).is_err() {
                return;
            }
            self.spans.push(span);
        }
        // Vertical grid lines are labelled along the bottom edge, horizontal ones on the left;
        // a note is centred on its point.
        let placed = labels
            .iter()
            .map(|l| {
                (
                    l.screen,
                    &l.text,
                    if l.vertical {
                        (3.0, -16.0)
                    } else {
                        (3.0, -14.0)
                    },
                    "",
                )
            })
            .chain(
                notes
                    .iter()
                    .map(|n| (n.screen, &n.text, (0.0, 0.0), "note")),
            );
        let mut spans = self.spans.iter();
        for ((screen, text, (dx, dy), class), span) in placed.zip(&mut spans) {
            let (x, y) = (screen.x / pixel_ratio + dx, screen.y / pixel_ratio + dy);
            span.set_text_content(Some(text));
            span.set_class_name(class);
            let style = span.style();
            let _ = style.set_property("transform", &format!("translate({x:.1}px, {y:.1}px)"));
            let _ = style.set_property("display", "block");
        }
        for span in spans {
            let _ = span.style().set_property("display", "none");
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
