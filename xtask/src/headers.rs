//! The headers the pages need that a `<meta>` cannot give. Each page states its
//! Content-Security-Policy in a `<meta http-equiv>`, but a policy there cannot say
//! `frame-ancestors`: only a header can. The app's page (`index.html`, and any other page) may
//! be framed by no one (`frame-ancestors 'none'`); the embed (`embed.html`) by any origin
//! (`frame-ancestors *`). `xtask serve` sends them; `cargo xtask dist` writes them for static
//! hosts in `_headers` (Netlify's and Cloudflare Pages' format; README, "Embedding").

/// The page that any origin may frame.
pub const EMBED_PAGE: &str = "embed.html";

/// The policy a page's `<meta http-equiv="Content-Security-Policy" content="…">` states.
pub fn meta_policy(html: &str) -> Option<&str> {
    let at = html.find("http-equiv=\"Content-Security-Policy\"")?;
    let tag_end = at + html[at..].find('>')?;
    let tag_start = html[..at].rfind('<')?;
    let tag = &html[tag_start..tag_end];
    let content = tag.find("content=\"")? + "content=\"".len();
    let len = tag[content..].find('"')?;
    Some(&tag[content..content + len])
}

/// Who may frame page `name` (its file name).
pub fn frame_ancestors(name: &str) -> &'static str {
    if name == EMBED_PAGE {
        "*"
    } else {
        "'none'"
    }
}

/// The Content-Security-Policy header of page `name` with text `html`: its `<meta>` policy, and
/// who may frame it.
pub fn page_policy(name: &str, html: &str) -> String {
    let ancestors = format!("frame-ancestors {}", frame_ancestors(name));
    match meta_policy(html) {
        Some(policy) => format!("{}; {ancestors}", policy.trim_end_matches([';', ' '])),
        None => ancestors,
    }
}

/// `_headers` for pages `pages` (file name, text) at the site's root: each page by its path,
/// without and with `.html` (Cloudflare Pages serves `/embed.html` as `/embed`), `index.html`
/// also as `/`. Exact paths only: rules that both matched a page would each add a policy, and
/// a browser enforces every policy it is sent.
pub fn netlify(pages: &[(&str, &str)]) -> String {
    let mut out = String::from(
        "# The pages' Content-Security-Policy as headers (written by `cargo xtask dist`): only a\n\
         # header can say frame-ancestors. The app may be framed by no one, embed.html by anyone.\n",
    );
    for (name, html) in pages {
        let stem = name.strip_suffix(".html").unwrap_or(name);
        let mut paths = vec![format!("/{stem}"), format!("/{name}")];
        if *name == "index.html" {
            paths.insert(0, "/".to_owned());
        }
        for path in paths {
            out.push_str(&format!(
                "{path}\n  Content-Security-Policy: {}\n",
                page_policy(name, html)
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAGE: &str = "<head>\n  <meta charset=\"utf-8\">\n  <meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'self'; object-src 'none'\">\n</head>";

    #[test]
    fn reads_the_meta_policy() {
        assert_eq!(
            meta_policy(PAGE),
            Some("default-src 'self'; object-src 'none'")
        );
        assert_eq!(meta_policy("<head><meta charset=\"utf-8\"></head>"), None);
    }

    #[test]
    fn only_the_embed_may_be_framed() {
        assert_eq!(
            page_policy("embed.html", PAGE),
            "default-src 'self'; object-src 'none'; frame-ancestors *"
        );
        assert_eq!(
            page_policy("index.html", PAGE),
            "default-src 'self'; object-src 'none'; frame-ancestors 'none'"
        );
        assert_eq!(page_policy("other.html", ""), "frame-ancestors 'none'");
    }

    #[test]
    fn writes_one_rule_per_path() {
        let text = netlify(&[("index.html", PAGE), ("embed.html", PAGE)]);
        let rules: Vec<&str> = text.lines().filter(|l| l.starts_with('/')).collect();
        assert_eq!(
            rules,
            ["/", "/index", "/index.html", "/embed", "/embed.html"]
        );
        assert_eq!(text.matches("frame-ancestors 'none'").count(), 3);
        assert_eq!(text.matches("frame-ancestors *").count(), 2);
        assert!(text.contains("/embed.html\n  Content-Security-Policy: default-src 'self'; object-src 'none'; frame-ancestors *\n"));
    }
}
