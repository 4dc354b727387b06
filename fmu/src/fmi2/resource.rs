//! Turning `fmuResourceLocation` into a directory.
//!
//! Masters pass it as `file:///p`, `file:///p/`, `file:/p` or `file://localhost/p`,
//! percent-encoded. It is parsed as a URI (the `url` crate), never by string slicing.

use std::path::PathBuf;

/// Why a resource location names no local directory.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ResourceError {
    /// Not a URI.
    #[error("resource location \"{uri}\": {source}")]
    Parse {
        /// The location.
        uri: String,
        /// The parser's complaint.
        source: url::ParseError,
    },
    /// Another scheme than `file:`.
    #[error("resource location \"{uri}\": only file: URIs are supported, not {scheme}:")]
    Scheme {
        /// The location.
        uri: String,
        /// Its scheme.
        scheme: String,
    },
    /// A remote host.
    #[error("resource location \"{uri}\": remote host \"{host}\" is not supported")]
    Remote {
        /// The location.
        uri: String,
        /// The host.
        host: String,
    },
    /// Not a local path.
    #[error("resource location \"{0}\" is not a local path")]
    NotLocal(String),
}

/// The directory named by a resource-location URI, or why it names none.
pub fn resource_dir(uri: &str) -> Result<PathBuf, ResourceError> {
    let parsed = url::Url::parse(uri).map_err(|source| ResourceError::Parse {
        uri: uri.to_string(),
        source,
    })?;
    if parsed.scheme() != "file" {
        return Err(ResourceError::Scheme {
            uri: uri.to_string(),
            scheme: parsed.scheme().to_string(),
        });
    }
    match parsed.host_str() {
        None | Some("") | Some("localhost") => {}
        Some(h) => {
            return Err(ResourceError::Remote {
                uri: uri.to_string(),
                host: h.to_string(),
            })
        }
    }
    // `to_file_path` refuses non-local hosts, so map localhost to none first.
    let mut local = parsed.clone();
    let _ = local.set_host(None);
    local
        .to_file_path()
        .map_err(|()| ResourceError::NotLocal(uri.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_every_form_masters_send() {
        let want = PathBuf::from("/tmp/a b/resources");
        for uri in [
            "file:///tmp/a%20b/resources",
            "file:///tmp/a%20b/resources/",
            "file:/tmp/a%20b/resources",
            "file://localhost/tmp/a%20b/resources",
        ] {
            let got = resource_dir(uri).unwrap();
            assert_eq!(
                got.components().collect::<Vec<_>>(),
                want.components().collect::<Vec<_>>(),
                "{uri}"
            );
        }
    }

    #[test]
    fn refuses_what_is_not_a_local_file() {
        assert!(resource_dir("http://example.com/x").is_err());
        assert!(resource_dir("file://otherhost/x").is_err());
        assert!(resource_dir("not a uri").is_err());
        assert!(resource_dir("").is_err());
    }
}
