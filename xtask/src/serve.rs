//! A small static file server for `www/` (tiny_http): the dev server and the E2E tests' server.

use std::path::{Component, Path, PathBuf};

use crate::util::Result;

/// A bound server; call [`Server::run`] to answer requests.
pub struct Server {
    http: tiny_http::Server,
    root: PathBuf,
}

impl Server {
    /// Binds `addr` (e.g. "127.0.0.1:8080"; port 0 picks a free one) to serve `root`.
    pub fn bind(addr: &str, root: &Path) -> Result<Self> {
        let http =
            tiny_http::Server::http(addr).map_err(|e| format!("cannot listen on {addr}: {e}"))?;
        Ok(Self {
            http,
            root: root.to_path_buf(),
        })
    }

    /// The port actually bound.
    pub fn port(&self) -> u16 {
        self.http.server_addr().to_ip().map_or(0, |a| a.port())
    }

    /// Answers requests until the process ends, each response written on a thread of its own:
    /// a browser that stops reading one (a page closed while a wasm downloads) cannot hold up
    /// the next request (the end-to-end tests open page after page).
    pub fn run(self) {
        for request in self.http.incoming_requests() {
            let response = respond(&self.root, request.method(), request.url());
            std::thread::spawn(move || {
                let _ = request.respond(response);
            });
        }
    }
}

type Response = tiny_http::Response<std::io::Cursor<Vec<u8>>>;

fn respond(root: &Path, method: &tiny_http::Method, url: &str) -> Response {
    use tiny_http::Method;
    if !matches!(method, Method::Get | Method::Head) {
        return text(405, "only GET and HEAD are served");
    }
    let Some(file) = resolve(root, url) else {
        return text(404, "not found");
    };
    match std::fs::read(&file) {
        Ok(bytes) => tiny_http::Response::from_data(bytes)
            .with_header(header("Content-Type", content_type(&file)))
            // A dev server: always serve the latest build.
            .with_header(header("Cache-Control", "no-store")),
        Err(_) => text(404, "not found"),
    }
}

/// Maps a request path to a file below `root`; `None` for anything that would escape it.
pub fn resolve(root: &Path, url: &str) -> Option<PathBuf> {
    let path = url.split(['?', '#']).next().unwrap_or("");
    let decoded = percent_decode(path)?;
    let mut file = root.to_path_buf();
    for component in Path::new(decoded.trim_start_matches('/')).components() {
        match component {
            Component::Normal(part) => file.push(part),
            Component::CurDir => {}
            _ => return None,
        }
    }
    if file.is_dir() {
        file.push("index.html");
    }
    file.is_file().then_some(file)
}

fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// MIME type by extension; `application/wasm` lets browsers compile while downloading.
pub fn content_type(file: &Path) -> &'static str {
    match file.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js" | "mjs") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("json") => "application/json",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        Some("ico") => "image/x-icon",
        Some("txt" | "md") => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

fn header(name: &str, value: &str) -> tiny_http::Header {
    tiny_http::Header::from_bytes(name.as_bytes(), value.as_bytes())
        .expect("static header is valid")
}

fn text(status: u16, body: &str) -> Response {
    tiny_http::Response::from_data(body.as_bytes().to_vec())
        .with_status_code(status)
        .with_header(header("Content-Type", "text/plain; charset=utf-8"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn site() -> PathBuf {
        let dir = std::env::temp_dir().join(format!("veer-serve-test-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("pkg")).unwrap();
        std::fs::write(dir.join("index.html"), "<!doctype html>").unwrap();
        std::fs::write(dir.join("pkg/veer_bg.wasm"), b"\0asm").unwrap();
        dir
    }

    #[test]
    fn resolves_files_and_directories_to_index() {
        let root = site();
        assert_eq!(resolve(&root, "/"), Some(root.join("index.html")));
        assert_eq!(
            resolve(&root, "/index.html?x=1#s"),
            Some(root.join("index.html"))
        );
        assert_eq!(
            resolve(&root, "/pkg/veer%5Fbg.wasm"),
            Some(root.join("pkg/veer_bg.wasm"))
        );
        assert_eq!(resolve(&root, "/missing.js"), None);
    }

    #[test]
    fn refuses_paths_that_escape_the_root() {
        let root = site();
        assert_eq!(resolve(&root, "/../etc/passwd"), None);
        assert_eq!(resolve(&root, "/pkg/%2e%2e/%2e%2e/etc/passwd"), None);
        assert_eq!(resolve(&root, "/%zz"), None);
    }

    #[test]
    fn wasm_is_served_as_application_wasm() {
        assert_eq!(
            content_type(Path::new("a/veer_bg.wasm")),
            "application/wasm"
        );
        assert_eq!(
            content_type(Path::new("main.js")),
            "text/javascript; charset=utf-8"
        );
    }
}
