//! The `fmuResourceLocation` URI of `fmi2Instantiate`, decoded to a local path (RFC 3986).

use std::path::PathBuf;

/// Decodes a `file:` URI to a directory path.
///
/// Accepted forms: `file:///abs/path/`, `file://localhost/abs/path/`, `file:/abs/path/`.
/// Percent-escapes are decoded (`%20` is a space, `%25` a percent sign); `+` stays a plus
/// sign (it means a space only in form encoding, not in URIs). A `%` not followed by two hex
/// digits is kept as it is (some masters send raw, unescaped paths). A host other than empty
/// or `localhost`, a relative path, or an escape decoding to a NUL byte or to invalid UTF-8 is
/// an error.
///
/// ```
/// use fmi2::uri::decode_file_uri;
/// assert_eq!(decode_file_uri("file:///a%20b/c+d/").unwrap().to_str(), Some("/a b/c+d/"));
/// assert_eq!(decode_file_uri("file:/x/%25y").unwrap().to_str(), Some("/x/%y"));
/// assert!(decode_file_uri("http://example/").is_err());
/// ```
pub fn decode_file_uri(uri: &str) -> Result<PathBuf, String> {
    let scheme_end = uri
        .find(':')
        .ok_or_else(|| format!("resource location {uri:?} is not a URI"))?;
    if !uri[..scheme_end].eq_ignore_ascii_case("file") {
        return Err(format!(
            "resource location {uri:?}: only file: URIs are supported"
        ));
    }
    let rest = &uri[scheme_end + 1..];
    let path = if let Some(after) = rest.strip_prefix("//") {
        let slash = after.find('/').unwrap_or(after.len());
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location {uri:?}: host {host:?} is not local"
            ));
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!(
            "resource location {uri:?}: path {path:?} is not absolute"
        ));
    }
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .filter(|h| h.iter().all(u8::is_ascii_hexdigit))
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok());
            let Some(hex) = hex else {
                // Not an escape: some masters send raw paths; keep the percent sign.
                out.push(b'%');
                i += 1;
                continue;
            };
            if hex == 0 {
                return Err(format!(
                    "resource location {uri:?}: escape %00 is not allowed"
                ));
            }
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let s = String::from_utf8(out)
        .map_err(|_| format!("resource location {uri:?}: not UTF-8 after decoding"))?;
    Ok(PathBuf::from(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_the_forms_masters_send() {
        let cases = [
            ("file:///a/b/", "/a/b/"),
            ("file:/a/b/", "/a/b/"),
            ("file://localhost/a/b", "/a/b"),
            ("FILE:///a%20b/", "/a b/"),
            (
                "file:///dir%20with%20space%20%25x%25n/resources",
                "/dir with space %x%n/resources",
            ),
            ("file:///a+b/", "/a+b/"),
            ("file:///%C3%A9t%C3%A9/", "/été/"),
            ("file:///dir with space %x%n/", "/dir with space %x%n/"),
        ];
        for (uri, path) in cases {
            assert_eq!(
                decode_file_uri(uri).unwrap().to_str().unwrap(),
                path,
                "{uri}"
            );
        }
    }

    #[test]
    fn refuses_what_is_not_a_local_file_uri() {
        for uri in [
            "",
            "resources",
            "http://host/a",
            "file://server/a",
            "file:relative/a",
            "file:///a%00b",
            "file:///%FF",
        ] {
            assert!(decode_file_uri(uri).is_err(), "{uri}");
        }
    }
}
