//! The Zenoh session's configuration, chosen as rmw_zenoh chooses it.
//!
//! Sources (ros2/rmw_zenoh): `docs/design.md` ("Default Configuration for Zenoh Sessions
//! and Router"), `rmw_zenoh_cpp/src/detail/zenoh_config.cpp` and
//! `rmw_zenoh_cpp/config/DEFAULT_RMW_ZENOH_SESSION_CONFIG.json5`.
//!
//! 1. The base: the Zenoh configuration file `ZENOH_SESSION_CONFIG_URI` names, whole,
//!    when set (rmw_zenoh's rule); else our defaults: connect to the router at
//!    `tcp/localhost:7447` (rmw_zenohd's port), **multicast scouting off** (rmw_zenoh's
//!    default too: no UDP multicast from semcell, ever, unless a config file asks), and
//!    mode `client`: the node needs no listening socket, everything goes through the one
//!    connection (rmw_zenoh's sessions are peers that listen on `tcp/localhost:0` and
//!    gossip; set `mode="peer"` below to behave so, the listener then stays on loopback).
//! 2. `ZENOH_CONFIG_OVERRIDE`: `key=json5 value` pairs separated by `;`
//!    (e.g. `connect/endpoints=["tcp/127.0.0.1:7448"];mode="peer"`), each inserted with
//!    `Config::insert_json5` (`_get_z_config`); a pair that does not apply is an error
//!    here, not a warning, so a typo cannot go unnoticed.
//! 3. The command line's `--connect` endpoints, last.
//!
//! `ROS_DOMAIN_ID` (0 when unset) is the first chunk of every key expression.

use std::path::PathBuf;

use crate::RosError;

/// rmw_zenohd's listening endpoint, where nodes connect by default.
pub const DEFAULT_ROUTER: &str = "tcp/localhost:7447";

/// How the node's session is configured.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ZenohOptions {
    /// A Zenoh configuration file replacing the defaults (`ZENOH_SESSION_CONFIG_URI`).
    pub config_file: Option<PathBuf>,
    /// `key=value;...` overrides (`ZENOH_CONFIG_OVERRIDE`).
    pub overrides: Option<String>,
    /// Endpoints to connect to instead of the config's (`--connect`).
    pub connect: Vec<String>,
}

impl ZenohOptions {
    /// The options the environment gives (`ZENOH_SESSION_CONFIG_URI`,
    /// `ZENOH_CONFIG_OVERRIDE`; empty values count as unset), plus `connect`.
    pub fn from_env(connect: Vec<String>) -> Self {
        let var = |k| std::env::var(k).ok().filter(|v: &String| !v.is_empty());
        Self {
            config_file: var("ZENOH_SESSION_CONFIG_URI").map(PathBuf::from),
            overrides: var("ZENOH_CONFIG_OVERRIDE"),
            connect,
        }
    }

    /// The effective Zenoh configuration.
    pub fn build(&self) -> Result<zenoh::Config, RosError> {
        let mut config = match &self.config_file {
            Some(path) => zenoh::Config::from_file(path).map_err(|e| RosError::Config {
                what: format!("Zenoh config file {}", path.display()),
                message: e.to_string(),
            })?,
            None => defaults()?,
        };
        if let Some(pairs) = &self.overrides {
            for pair in pairs.split(';').filter(|p| !p.trim().is_empty()) {
                let Some((key, value)) = pair.split_once('=') else {
                    return Err(RosError::Config {
                        what: format!("ZENOH_CONFIG_OVERRIDE pair {pair:?}"),
                        message: "expected key=value".into(),
                    });
                };
                insert(
                    &mut config,
                    key.trim(),
                    value.trim(),
                    "ZENOH_CONFIG_OVERRIDE",
                )?;
            }
        }
        if !self.connect.is_empty() {
            let list = serde_json::to_string(&self.connect).unwrap_or_default();
            insert(&mut config, "connect/endpoints", &list, "--connect")?;
        }
        Ok(config)
    }
}

/// Our defaults (see the module docs).
fn defaults() -> Result<zenoh::Config, RosError> {
    let mut c = zenoh::Config::default();
    for (key, value) in [
        ("mode", "\"client\"".to_string()),
        ("connect/endpoints", format!("[\"{DEFAULT_ROUTER}\"]")),
        (
            "listen/endpoints",
            "{\"peer\": [\"tcp/localhost:0\"]}".into(),
        ),
        ("scouting/multicast/enabled", "false".into()),
        // The publication caches of latched topics order samples by timestamp (rmw_zenoh's
        // session config enables it too).
        ("timestamping/enabled", "true".into()),
    ] {
        insert(&mut c, key, &value, "the defaults")?;
    }
    Ok(c)
}

fn insert(c: &mut zenoh::Config, key: &str, value: &str, from: &str) -> Result<(), RosError> {
    c.insert_json5(key, value).map_err(|e| RosError::Config {
        what: format!("{from}: {key}={value}"),
        message: e.to_string(),
    })
}

/// The settings that decide where the session sends packets, for the log line and the
/// tests: mode, connect and listen endpoints, multicast and gossip scouting.
pub fn summary(config: &zenoh::Config) -> String {
    let get = |k: &str| config.get_json(k).unwrap_or_else(|_| "?".into());
    format!(
        "mode={} connect={} listen={} multicast_scouting={} gossip_scouting={}",
        get("mode"),
        get("connect/endpoints"),
        get("listen/endpoints"),
        get("scouting/multicast/enabled"),
        get("scouting/gossip/enabled"),
    )
}

/// `ROS_DOMAIN_ID`, 0 when unset; anything but a number 0-232 is an error.
pub fn domain_id_from_env() -> Result<u32, RosError> {
    match std::env::var("ROS_DOMAIN_ID") {
        Err(_) => Ok(0),
        Ok(v) if v.trim().is_empty() => Ok(0),
        Ok(v) => v
            .trim()
            .parse::<u32>()
            .ok()
            .filter(|d| *d <= 232)
            .ok_or_else(|| RosError::Config {
                what: format!("ROS_DOMAIN_ID={v:?}"),
                message: "not a domain id (0-232)".into(),
            }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_connect_to_the_router_without_multicast() {
        let c = ZenohOptions::default().build().unwrap();
        let s = summary(&c);
        assert!(s.contains("mode=\"client\""), "{s}");
        assert!(s.contains("connect=[\"tcp/localhost:7447\"]"), "{s}");
        assert!(s.contains("multicast_scouting=false"), "{s}");
    }

    #[test]
    fn overrides_then_connect_apply_in_order() {
        let o = ZenohOptions {
            config_file: None,
            overrides: Some("mode=\"peer\";connect/endpoints=[\"tcp/127.0.0.1:1\"]".into()),
            connect: vec!["tcp/127.0.0.1:2".into()],
        };
        let s = summary(&o.build().unwrap());
        assert!(s.contains("mode=\"peer\""), "{s}");
        assert!(s.contains("connect=[\"tcp/127.0.0.1:2\"]"), "{s}");
        let bad = ZenohOptions {
            overrides: Some("no/such/key=1".into()),
            ..Default::default()
        };
        let e = bad.build().unwrap_err().to_string();
        assert!(e.contains("ZENOH_CONFIG_OVERRIDE: no/such/key=1"), "{e}");
        let missing = ZenohOptions {
            config_file: Some("/nonexistent/zenoh.json5".into()),
            ..Default::default()
        };
        let e = missing.build().unwrap_err().to_string();
        assert!(e.contains("/nonexistent/zenoh.json5"), "{e}");
    }
}
