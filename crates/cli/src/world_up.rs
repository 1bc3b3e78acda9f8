//! `--world-up`: which way is up in a dataset's world, for the offline and online stages
//! (work surfaces are the planes facing up; placements are measured along up).
//!
//! `auto` (the default) keeps a `world_up` the stage config sets; else z for TUM (its
//! motion-capture world is z-up) and for a synthetic cell (`cell.json`, z-up by
//! construction); else, for another posed dataset (3DMatch/7-Scenes, Redwood, slambook:
//! poses in a camera's frame), estimates it from up to 12 frames spread over the
//! sequence (`semcell_recon::gravity`). `X,Y,Z` gives it. The choice is announced (a
//! terminal's stderr, else the `info` log) and lands in each run's config.json.

use semcell_core::glam::DVec3;
use semcell_io::{Dataset, Layout};
use semcell_recon::config::{StageConfig, WorldUp};
use semcell_recon::gravity::{estimate_up, GravityConfig};

use crate::exit::{bad_input, ResultExt};

/// Frames read for an estimate.
const FRAMES: usize = 12;

/// Sets `config`'s world up (both stages) as `arg` asks; `config_sets_up` is true when
/// the user's config file names `world_up`. Returns the line saying what was chosen.
pub fn resolve(
    arg: &str,
    config: &mut StageConfig,
    config_sets_up: bool,
    dataset: Option<&Dataset>,
) -> anyhow::Result<Option<String>> {
    let set = |config: &mut StageConfig, up: DVec3| {
        config.offline.world_up = WorldUp(up.to_array());
        config.online.world_up = WorldUp(up.to_array());
    };
    if arg != "auto" {
        let up = parse(arg)?;
        set(config, up);
        return Ok(Some(format!("up: {} (given)", fmt(up))));
    }
    if config_sets_up {
        return Ok(Some("up: the stage config's world_up".into()));
    }
    let Some(ds) = dataset.filter(|d| d.has_poses()) else {
        return Ok(None);
    };
    if ds.layout() == Layout::Tum {
        return Ok(Some("up: z (TUM's world is z-up)".into()));
    }
    if ds.root().join("cell.json").is_file() {
        return Ok(Some("up: z (a synthetic cell is z-up)".into()));
    }
    let n = ds.len().min(FRAMES);
    let frames = (0..n)
        .map(|k| ds.frame(k * ds.len() / n))
        .collect::<Result<Vec<_>, _>>()
        .bad_input()?;
    let Some(est) = estimate_up(&frames, &GravityConfig::default()) else {
        return Ok(None);
    };
    set(config, est.up);
    Ok(Some(format!(
        "up: {} estimated from {} ({} planes over {n} frames, {:.0} % of the points; \
         the cameras' axis is {:.0} deg from it); --world-up X,Y,Z to set it",
        fmt(est.up),
        est.source,
        est.planes,
        est.support * 100.0,
        est.cameras_up
            .dot(est.up)
            .clamp(-1.0, 1.0)
            .acos()
            .to_degrees()
    )))
}

/// Up in `dataset`'s world as `arg` says (`auto` or `X,Y,Z`, as [`resolve`] with no
/// stage config), with the line saying what was chosen: z when nothing tells.
pub fn up_of(arg: &str, dataset: Option<&Dataset>) -> anyhow::Result<(DVec3, String)> {
    let mut config = StageConfig::default();
    let line = resolve(arg, &mut config, false, dataset)?;
    let up = config.online.world_up.vector().unwrap_or(DVec3::Z);
    Ok((up, line.unwrap_or_else(|| "up: z (the default)".into())))
}

/// True when a stage config file's JSON sets `offline.world_up` or `online.world_up`.
pub fn config_sets_up(text: &str) -> bool {
    let Ok(v) = serde_json::from_str::<serde_json::Value>(text) else {
        return false;
    };
    ["offline", "online"]
        .iter()
        .any(|s| v.get(s).and_then(|s| s.get("world_up")).is_some())
}

fn parse(arg: &str) -> anyhow::Result<DVec3> {
    let v: Vec<f64> = arg
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| {
            bad_input(anyhow::anyhow!(
                "--world-up {arg:?}: expected `auto` or three numbers X,Y,Z"
            ))
        })?;
    match v[..] {
        [x, y, z] => DVec3::new(x, y, z).try_normalize().ok_or_else(|| {
            bad_input(anyhow::anyhow!(
                "--world-up {arg:?}: not a direction (zero or not finite)"
            ))
        }),
        _ => Err(bad_input(anyhow::anyhow!(
            "--world-up {arg:?}: expected `auto` or three numbers X,Y,Z"
        ))),
    }
}

fn fmt(v: DVec3) -> String {
    format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn given_values_are_checked_and_normalised() {
        assert_eq!(parse("0,0,2").unwrap(), DVec3::Z);
        assert!(parse("0,0").is_err());
        assert!(parse("0,0,0").is_err());
        assert!(parse("up").is_err());
        let mut c = StageConfig::default();
        let line = resolve("0,-1,0", &mut c, false, None).unwrap().unwrap();
        assert_eq!(c.offline.world_up, WorldUp([0.0, -1.0, 0.0]));
        assert_eq!(c.online.world_up, WorldUp([0.0, -1.0, 0.0]));
        assert!(line.contains("given"), "{line}");
    }

    #[test]
    fn a_config_that_names_world_up_is_kept() {
        assert!(config_sets_up(r#"{"online": {"world_up": [0, 1, 0]}}"#));
        assert!(!config_sets_up(r#"{"online": {"roi": {}}}"#));
        let mut c = StageConfig::default();
        c.offline.world_up = WorldUp([0.0, 1.0, 0.0]);
        resolve("auto", &mut c, true, None).unwrap();
        assert_eq!(c.offline.world_up, WorldUp([0.0, 1.0, 0.0]));
    }
}
