//! Keys and cell centres against OctoMap itself: `golden/octomap/keys.json` holds
//! pyoctomap's `coordToKeyChecked`, `keyToCoord` and `keyToCoord(key, depth)` for
//! coordinates at cell boundaries (and one float step either side), negative values
//! and the edges of the tree's range. Regenerate with `python3 reference/octomap_keys.py`.

use semcell_map::octree::{KeyCoder, OcTreeKey};
use serde_json::Value;

fn golden() -> Value {
    let text = include_str!("golden/octomap/keys.json");
    serde_json::from_str(text).expect("golden keys JSON parses")
}

fn f32s(v: &Value) -> [f32; 3] {
    let a = v.as_array().expect("array of 3");
    [0, 1, 2].map(|i| a[i].as_f64().expect("number") as f32)
}

#[test]
fn keys_match_octomap_at_boundaries_and_negative_coordinates() {
    let doc = golden();
    let cases = doc["cases"].as_array().expect("cases");
    assert!(cases.len() > 300, "the golden file covers every resolution");
    let (mut inside, mut outside) = (0, 0);
    for case in cases {
        let res = case["res"].as_f64().unwrap();
        let coder = KeyCoder::new(res);
        // The golden points are float32 values (OctoMap's point3d).
        let p = f32s(&case["point"]);
        let ours = coder.key_checked_f32(p);
        match case["key"].as_array() {
            None => {
                assert_eq!(
                    ours, None,
                    "res {res} point {p:?}: OctoMap says out of range"
                );
                outside += 1;
            }
            Some(k) => {
                let want = OcTreeKey::new(
                    k[0].as_u64().unwrap() as u16,
                    k[1].as_u64().unwrap() as u16,
                    k[2].as_u64().unwrap() as u16,
                );
                assert_eq!(ours, Some(want), "res {res} point {p:?}");
                // Exact: OctoMap returns the double centre rounded to float.
                let c = coder.center(want).map(|v| v as f32);
                assert_eq!(c, f32s(&case["center"]), "centre of {want} at res {res}");
                for (d, v) in case["center_at_depth"].as_object().unwrap() {
                    let depth: u8 = d.parse().unwrap();
                    let c = coder.center_at_depth(want, depth).map(|v| v as f32);
                    assert_eq!(c, f32s(v), "centre of {want} at depth {depth}, res {res}");
                }
                inside += 1;
            }
        }
    }
    assert!(
        inside > 300 && outside > 10,
        "{inside} inside, {outside} outside"
    );
}

#[test]
fn double_precision_keys_follow_octomaps_double_formula() {
    // OctoMap search(x, y, z): floor(x * (1 / res)) + 32768 in double precision.
    let coder = KeyCoder::new(0.1);
    assert_eq!(coder.axis_key_checked(0.0), Some(32768));
    assert_eq!(coder.axis_key_checked(-1e-12), Some(32767));
    assert_eq!(coder.axis_key_checked(0.1), Some(32769));
    // 0.3 * 10 = 3.0000000000000004 in double: key 32771, not 32770.
    assert_eq!(coder.axis_key_checked(0.3), Some(32771));
    assert_eq!(coder.axis_key_checked(-3276.8), Some(0));
    assert_eq!(coder.axis_key_checked(-3276.8000001), None);
    assert_eq!(coder.axis_key_checked(3276.79999), Some(65535));
    assert_eq!(coder.axis_key_checked(3276.8), None);
    assert_eq!(coder.axis_key_checked(f64::NAN), None);
    assert_eq!(coder.axis_key_checked(f64::INFINITY), None);
    assert_eq!(coder.axis_key_checked(-1e300), None);
}
