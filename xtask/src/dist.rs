//! `cargo xtask dist`: the static site for any host. `www/` (with both wasm builds) is copied to
//! `dist/` with a content hash in every asset's name, so that a host may cache them forever;
//! the pages (`index.html`, `embed.html`) keep their names and are the only files to
//! revalidate. Every reference is relative, so the site works under any sub-path. `_headers`
//! gives the pages' policies as headers, for hosts that read it (`crate::headers`).

use std::path::Path;

use crate::util::Result;

/// The assets, leaves first: a file is hashed after the files it names have been renamed in it.
/// Each entry: the file, and the files it refers to by name.
const ASSETS: &[(&str, &[&str])] = &[
    ("pkg/webgpu/veer_bg.wasm", &[]),
    ("pkg/webgpu/veer.js", &[]),
    ("pkg/webgl/veer_bg.wasm", &[]),
    ("pkg/webgl/veer.js", &[]),
    ("pkg/figure/veer_bg.wasm", &[]),
    ("pkg/figure/veer.js", &[]),
    ("dom.js", &[]),
    ("pkg/extras/veer_bg.wasm", &[]),
    ("pkg/extras/veer.js", &[]),
    (
        "extras.js",
        &["pkg/extras/veer.js", "pkg/extras/veer_bg.wasm"],
    ),
    ("calls.js", &[]),
    ("plan-worker.js", &["calls.js", "extras.js"]),
    (
        "planner.js",
        &["calls.js", "dom.js", "extras.js", "plan-worker.js"],
    ),
    ("planned.js", &["dom.js"]),
    ("timeline.js", &["dom.js"]),
    ("embedding.js", &[]),
    ("view.js", &["dom.js", "embedding.js"]),
    ("explain.js", &["dom.js", "view.js"]),
    ("ids.js", &[]),
    ("legend.js", &[]),
    ("keys.js", &["view.js"]),
    ("profile.js", &[]),
    ("controls.js", &["dom.js", "view.js"]),
    (
        "files.js",
        &[
            "pkg/figure/veer.js",
            "pkg/figure/veer_bg.wasm",
            "dom.js",
            "embedding.js",
            "view.js",
        ],
    ),
    (
        "ui.js",
        &[
            "controls.js",
            "dom.js",
            "explain.js",
            "files.js",
            "ids.js",
            "keys.js",
            "legend.js",
            "planner.js",
            "planned.js",
            "profile.js",
            "timeline.js",
            "view.js",
        ],
    ),
    ("style.css", &[]),
    ("embed.css", &[]),
    ("favicon.svg", &[]),
    (
        "boot.js",
        &[
            "dom.js",
            "pkg/webgpu/veer.js",
            "pkg/webgpu/veer_bg.wasm",
            "pkg/webgl/veer.js",
            "pkg/webgl/veer_bg.wasm",
        ],
    ),
    ("main.js", &["boot.js", "dom.js", "ui.js"]),
    (
        "embed.js",
        &[
            "boot.js",
            "dom.js",
            "embedding.js",
            "explain.js",
            "ids.js",
            "keys.js",
            "planner.js",
            "planned.js",
            "timeline.js",
            "view.js",
        ],
    ),
];
/// The pages, kept by name, and the assets each names.
const PAGES: &[(&str, &[&str])] = &[
    ("index.html", &["style.css", "main.js", "favicon.svg"]),
    (
        "embed.html",
        &["style.css", "embed.css", "embed.js", "favicon.svg"],
    ),
];

/// FNV-1a, 64 bit (Fowler, Noll & Vo): a content hash for cache busting, not for security.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// `dir/name.ext` → `dir/name.HASH.ext`.
fn hashed_name(path: &str, bytes: &[u8]) -> String {
    let hash = format!("{:016x}", fnv1a(bytes));
    let (stem, ext) = path.rsplit_once('.').unwrap_or((path, ""));
    format!("{stem}.{}.{ext}", &hash[..10])
}

/// Replaces each reference to `names` in `text` by its hashed name. References are written
/// relative to the referring file (`./ui.js`, `pkg/webgl/veer.js` or `"style.css"`); every one
/// must be found, so that a renamed file cannot go unnoticed.
fn rewrite(
    file: &str,
    mut text: String,
    names: &[&str],
    renamed: &[(String, String)],
) -> Result<String> {
    for name in names {
        let to = renamed
            .iter()
            .find(|(from, _)| from == name)
            .map(|(_, to)| to)
            .ok_or_else(|| format!("dist: {name} (named in {file}) was not hashed before it"))?;
        let mut found = false;
        for quote in ['\'', '"', '`'] {
            for prefix in ["./", ""] {
                let from = format!("{quote}{prefix}{name}{quote}");
                if text.contains(&from) {
                    text = text.replace(&from, &format!("{quote}{prefix}{to}{quote}"));
                    found = true;
                }
            }
        }
        if !found {
            return Err(format!("dist: {file} does not name {name} as expected"));
        }
    }
    Ok(text)
}

/// Refuses a module that still imports (`from './x.js'`) a page module by its plain name once
/// rewritten: one its `ASSETS` entry does not name, which the site would fetch unhashed and
/// fail to find. (JSDoc's `import('./x.js')` types are comments, not imports.)
fn unlisted(file: &str, text: &str) -> Result<()> {
    for (asset, _) in ASSETS.iter().filter(|(a, _)| a.ends_with(".js")) {
        if ['\'', '"']
            .iter()
            .any(|q| text.contains(&format!("from {q}./{asset}{q}")))
        {
            return Err(format!(
                "dist: {file} imports ./{asset}, which its entry in ASSETS does not name"
            ));
        }
    }
    Ok(())
}

/// Writes the site in `site` (built) to `out` (emptied first). Returns (original, hashed) names.
pub fn write(site: &Path, out: &Path) -> Result<Vec<(String, String)>> {
    if out.exists() {
        std::fs::remove_dir_all(out).map_err(|e| format!("cannot empty {}: {e}", out.display()))?;
    }
    let mut renamed: Vec<(String, String)> = Vec::new();
    let mut pages = Vec::new();
    for (file, names) in ASSETS.iter().chain(PAGES).copied() {
        let bytes = std::fs::read(site.join(file)).map_err(|e| {
            format!(
                "dist: cannot read {} (run `cargo xtask build` first): {e}",
                site.join(file).display()
            )
        })?;
        let bytes = if names.is_empty() {
            bytes
        } else {
            let text =
                String::from_utf8(bytes).map_err(|_| format!("dist: {file} is not UTF-8"))?;
            rewrite(file, text, names, &renamed)?.into_bytes()
        };
        if file.ends_with(".js") {
            unlisted(file, &String::from_utf8_lossy(&bytes))?;
        }
        let page = PAGES.iter().any(|(p, _)| *p == file);
        if page {
            pages.push((file, String::from_utf8_lossy(&bytes).into_owned()));
        }
        let name = if page {
            file.to_owned()
        } else {
            hashed_name(file, &bytes)
        };
        let target = out.join(&name);
        if let Some(dir) = target.parent() {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
        std::fs::write(&target, &bytes)
            .map_err(|e| format!("cannot write {}: {e}", target.display()))?;
        // Names inside a file are relative to it: a page at the root names `pkg/...`, main.js
        // (also at the root) too.
        renamed.push((file.to_owned(), name));
    }
    let pages: Vec<(&str, &str)> = pages.iter().map(|(f, t)| (*f, t.as_str())).collect();
    let target = out.join("_headers");
    std::fs::write(&target, crate::headers::netlify(&pages))
        .map_err(|e| format!("cannot write {}: {e}", target.display()))?;
    renamed.push(("_headers".to_owned(), "_headers".to_owned()));
    Ok(renamed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hashed_names_keep_the_folder_and_extension_and_follow_the_content() {
        let a = hashed_name("pkg/webgl/veer_bg.wasm", b"one");
        assert!(
            a.starts_with("pkg/webgl/veer_bg.") && a.ends_with(".wasm"),
            "{a}"
        );
        assert_eq!(a.len(), "pkg/webgl/veer_bg..wasm".len() + 10);
        assert_ne!(a, hashed_name("pkg/webgl/veer_bg.wasm", b"two"));
        assert_eq!(a, hashed_name("pkg/webgl/veer_bg.wasm", b"one"));
        // FNV-1a's published test vector.
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
    }

    #[test]
    fn rewrite_replaces_every_quoted_reference_and_refuses_a_missing_one() {
        let renamed = vec![("ui.js".to_owned(), "ui.0123456789.js".to_owned())];
        let out = rewrite(
            "main.js",
            "import { a } from './ui.js';\nx('ui.js')".into(),
            &["ui.js"],
            &renamed,
        )
        .unwrap();
        assert_eq!(
            out,
            "import { a } from './ui.0123456789.js';\nx('ui.0123456789.js')"
        );
        assert!(rewrite("main.js", "nothing here".into(), &["ui.js"], &renamed).is_err());
        assert!(rewrite("main.js", "'./other.js'".into(), &["other.js"], &renamed).is_err());
        // A name inside a longer one is not a reference.
        assert!(rewrite("main.js", "'./myui.js'".into(), &["ui.js"], &renamed).is_err());
    }

    #[test]
    fn an_import_its_entry_does_not_name_is_refused() {
        let e = unlisted("keys.js", "import { f } from './view.js';").unwrap_err();
        assert!(e.contains("keys.js imports ./view.js"), "{e}");
        assert!(unlisted("keys.js", "import { f } from './view.0123456789.js';").is_ok());
        assert!(unlisted("extras.js", "/** @typedef {import('./calls.js').X} X */").is_ok());
    }
}
