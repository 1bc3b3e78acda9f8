//! The server's configuration.

use std::net::SocketAddr;
use std::path::PathBuf;

use serde::{Deserialize, Serialize};

/// How the server listens and what it accepts. The default works: loopback port 8080,
/// 32 MiB bodies, no data roots besides the cell directory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ServerConfig {
    /// Address to listen on. Loopback by default; anything else must be asked for.
    pub addr: SocketAddr,
    /// The cell directory (always a root for request paths).
    pub cell_dir: PathBuf,
    /// Further directories request paths may name (datasets).
    pub data_roots: Vec<PathBuf>,
    /// Largest request body accepted, bytes (two full-HD PNGs fit).
    pub body_limit_bytes: usize,
}

impl Default for ServerConfig {
    fn default() -> Self {
        Self {
            addr: SocketAddr::from(([127, 0, 0, 1], 8080)),
            cell_dir: PathBuf::from("."),
            data_roots: Vec::new(),
            body_limit_bytes: 32 * 1024 * 1024,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_loopback_and_unknown_keys_fail() {
        let c = ServerConfig::default();
        assert!(c.addr.ip().is_loopback());
        let parsed: ServerConfig = serde_json::from_str(r#"{"body_limit_bytes": 10}"#).unwrap();
        assert_eq!(parsed.body_limit_bytes, 10);
        assert_eq!(parsed.addr, c.addr);
        let err = serde_json::from_str::<ServerConfig>(r#"{"bodylimit": 10}"#).unwrap_err();
        assert!(
            err.to_string().contains("unknown field `bodylimit`"),
            "{err}"
        );
    }
}
