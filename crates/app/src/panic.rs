//! Errors and panics shown in the page, not only in the console: a user sees what went wrong.

use wasm_bindgen::JsCast;

/// The id of the page element that shows fatal errors (see `www/index.html`).
pub const ERROR_ELEMENT_ID: &str = "error";

/// Writes `message` into the page's error element and the console.
pub fn show_error(message: &str) {
    web_sys::console::error_1(&message.into());
    let element = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id(ERROR_ELEMENT_ID))
        .and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok());
    if let Some(element) = element {
        element.set_text_content(Some(message));
        element.set_hidden(false);
    }
}

/// Routes Rust panics to [`show_error`]; idempotent.
pub fn install_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            show_error(&format!(
                "veer stopped because of an internal error: {info}"
            ));
        }));
    });
}
