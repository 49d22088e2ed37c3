//! A small static file server for `www/`: the dev server and the E2E tests' server.
//!
//! Written on `std::net` rather than on tiny_http (0.12), whose thread pool can leave a new
//! connection queued behind connections that a browser keeps alive, so that a page load hangs
//! (`tests::a_burst_of_kept_alive_connections_is_answered`). Here each connection has a thread
//! of its own and is answered once, with `Connection: close`: a static dev server needs nothing
//! more. A page is sent with its Content-Security-Policy as a header too, for what only a
//! header can say: who may frame it (`crate::headers`).

use std::io::{Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};
use std::time::Duration;

use crate::headers;
use crate::util::Result;

/// The longest request head read (bytes); a longer one is refused.
const MAX_HEAD: usize = 16 * 1024;

/// A bound server; call [`Server::run`] to answer requests.
pub struct Server {
    listener: TcpListener,
    root: PathBuf,
}

impl Server {
    /// Binds `addr` (e.g. "127.0.0.1:8080"; port 0 picks a free one) to serve `root`.
    pub fn bind(addr: &str, root: &Path) -> Result<Self> {
        let listener =
            TcpListener::bind(addr).map_err(|e| format!("cannot listen on {addr}: {e}"))?;
        Ok(Self {
            listener,
            root: root.to_path_buf(),
        })
    }

    /// The port actually bound.
    pub fn port(&self) -> u16 {
        self.listener.local_addr().map_or(0, |a| a.port())
    }

    /// Answers requests until the process ends, each connection on a thread of its own: a
    /// browser that stops reading one (a page closed while a wasm downloads) or keeps one open
    /// cannot hold up the next.
    pub fn run(self) {
        for stream in self.listener.incoming().flatten() {
            let root = self.root.clone();
            std::thread::spawn(move || {
                let _ = answer(stream, &root);
            });
        }
    }
}

/// A response: status, content type, a page's Content-Security-Policy and the body.
struct Reply {
    status: u16,
    content_type: &'static str,
    policy: Option<String>,
    body: Vec<u8>,
}

/// Reads one request from `stream` and answers it, then closes the connection.
fn answer(mut stream: TcpStream, root: &Path) -> std::io::Result<()> {
    stream.set_read_timeout(Some(Duration::from_secs(30)))?;
    let mut head = Vec::new();
    let mut buf = [0u8; 2048];
    while !head.windows(4).any(|w| w == b"\r\n\r\n") {
        let n = stream.read(&mut buf)?;
        if n == 0 {
            return Ok(());
        }
        head.extend_from_slice(&buf[..n]);
        if head.len() > MAX_HEAD {
            return send(&mut stream, &text(431, "request head too large"), false);
        }
    }
    let line = head.split(|&b| b == b'\r').next().unwrap_or_default();
    let line = String::from_utf8_lossy(line);
    let mut parts = line.split(' ');
    let (method, url) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
    let reply = respond(root, method, url);
    send(&mut stream, &reply, method != "HEAD")
}

/// Writes `reply` (with its body unless `body` is false) and `Connection: close`.
fn send(stream: &mut TcpStream, reply: &Reply, body: bool) -> std::io::Result<()> {
    let reason = match reply.status {
        200 => "OK",
        404 => "Not Found",
        405 => "Method Not Allowed",
        _ => "Request Header Fields Too Large",
    };
    let policy = reply
        .policy
        .as_ref()
        .map(|p| format!("Content-Security-Policy: {p}\r\n"))
        .unwrap_or_default();
    let head = format!(
        "HTTP/1.1 {} {reason}\r\nContent-Type: {}\r\nContent-Length: {}\r\n{policy}\
         Cache-Control: no-store\r\nConnection: close\r\n\r\n",
        reply.status,
        reply.content_type,
        reply.body.len()
    );
    stream.write_all(head.as_bytes())?;
    if body {
        stream.write_all(&reply.body)?;
    }
    stream.flush()
}

fn respond(root: &Path, method: &str, url: &str) -> Reply {
    if !matches!(method, "GET" | "HEAD") {
        return text(405, "only GET and HEAD are served");
    }
    let Some(file) = resolve(root, url) else {
        return text(404, "not found");
    };
    match std::fs::read(&file) {
        // A dev server: always the latest build (`Cache-Control: no-store`).
        Ok(body) => Reply {
            status: 200,
            content_type: content_type(&file),
            policy: page_policy(&file, &body),
            body,
        },
        Err(_) => text(404, "not found"),
    }
}

/// The Content-Security-Policy header of an HTML page (`headers::page_policy`); none for
/// other files.
fn page_policy(file: &Path, body: &[u8]) -> Option<String> {
    if file.extension().and_then(|e| e.to_str()) != Some("html") {
        return None;
    }
    let name = file.file_name()?.to_str()?;
    Some(headers::page_policy(name, &String::from_utf8_lossy(body)))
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

fn text(status: u16, body: &str) -> Reply {
    Reply {
        status,
        content_type: "text/plain; charset=utf-8",
        policy: None,
        body: body.as_bytes().to_vec(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn site() -> PathBuf {
        let dir = std::env::temp_dir().join(format!("veer-serve-test-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("pkg")).unwrap();
        std::fs::write(dir.join("index.html"), "<!doctype html>").unwrap();
        std::fs::write(
            dir.join("embed.html"),
            "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'self'\">",
        )
        .unwrap();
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

    /// A page opens several connections at once and keeps them alive; every request on each
    /// is answered at once, however many others are held open.
    #[test]
    fn a_burst_of_kept_alive_connections_is_answered() {
        use std::io::{Read, Write};
        use std::net::TcpStream;
        use std::time::Duration;
        let server = Server::bind("127.0.0.1:0", &site()).unwrap();
        let port = server.port();
        std::thread::spawn(move || server.run());
        for round in 0..20 {
            let streams: Vec<TcpStream> = (0..8)
                .map(|_| TcpStream::connect(("127.0.0.1", port)).unwrap())
                .collect();
            for mut s in &streams {
                s.write_all(b"GET / HTTP/1.1\r\nHost: x\r\nConnection: keep-alive\r\n\r\n")
                    .unwrap();
            }
            for (i, mut s) in streams.iter().enumerate() {
                s.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
                let mut buf = [0u8; 12];
                let read = s.read_exact(&mut buf);
                assert!(
                    read.is_ok() && buf.starts_with(b"HTTP/1.1 200"),
                    "round {round}, connection {i}: {read:?} {:?}",
                    String::from_utf8_lossy(&buf)
                );
            }
        }
    }

    /// The status line, the headers and the body of one request's answer.
    fn fetch(port: u16, request: &str) -> String {
        use std::io::{Read, Write};
        let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
        s.write_all(request.as_bytes()).unwrap();
        let mut out = String::new();
        s.read_to_string(&mut out).unwrap();
        out
    }

    #[test]
    fn answers_get_and_head_and_refuses_the_rest() {
        let server = Server::bind("127.0.0.1:0", &site()).unwrap();
        let port = server.port();
        std::thread::spawn(move || server.run());
        let get = fetch(port, "GET /pkg/veer_bg.wasm HTTP/1.1\r\nHost: x\r\n\r\n");
        assert!(get.starts_with("HTTP/1.1 200 OK\r\n"), "{get}");
        assert!(get.contains("Content-Type: application/wasm\r\n"));
        assert!(get.contains("Content-Length: 4\r\n") && get.contains("Connection: close"));
        assert!(get.ends_with("\r\n\r\n\0asm"));
        let head = fetch(port, "HEAD / HTTP/1.1\r\nHost: x\r\n\r\n");
        assert!(head.starts_with("HTTP/1.1 200 OK\r\n") && head.ends_with("\r\n\r\n"));
        assert!(head.contains("Content-Length: 15\r\n"), "{head}");
        let missing = fetch(port, "GET /nope.js HTTP/1.1\r\n\r\n");
        assert!(
            missing.starts_with("HTTP/1.1 404 Not Found\r\n"),
            "{missing}"
        );
        let post = fetch(port, "POST / HTTP/1.1\r\nContent-Length: 0\r\n\r\n");
        assert!(post.starts_with("HTTP/1.1 405 "), "{post}");
    }

    #[test]
    fn pages_say_who_may_frame_them() {
        let server = Server::bind("127.0.0.1:0", &site()).unwrap();
        let port = server.port();
        std::thread::spawn(move || server.run());
        let app = fetch(port, "GET / HTTP/1.1\r\n\r\n");
        assert!(
            app.contains("\r\nContent-Security-Policy: frame-ancestors 'none'\r\n"),
            "{app}"
        );
        let embed = fetch(port, "GET /embed.html?edit=0 HTTP/1.1\r\n\r\n");
        assert!(
            embed
                .contains("\r\nContent-Security-Policy: default-src 'self'; frame-ancestors *\r\n"),
            "{embed}"
        );
        let wasm = fetch(port, "GET /pkg/veer_bg.wasm HTTP/1.1\r\n\r\n");
        assert!(!wasm.contains("Content-Security-Policy"), "{wasm}");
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
