//! Per-leaf semantic fusion on a synthetic sequence with exact labels: every steady
//! tool's surface leaves carry its class, no leaf is left by the person walking past,
//! the map file round-trips bit for bit and refuses damaged or other-version files
//! with one line naming them, and OctoMap itself (pyoctomap) reads the label-coloured
//! `.ot` with our log-odds and label colours.

mod octree_common;

use octree_common::{have_pyoctomap, octomap_answers, sample_points};
use semcell_core::glam::DVec3;
use semcell_core::{Aabb, ClassTable};
use semcell_map::fusion::{self, integrate_labelled_frame, FusedOctree, FusionConfig};
use semcell_map::octomap::{read_semantic_ot, write_semantic_ot, ColorMode};
use semcell_synth::{EventKind, Sequence, SequenceConfig, PERSON};

const RES: f64 = 0.02;

fn short(seed: u64) -> SequenceConfig {
    let mut c = SequenceConfig::with_seed(seed);
    c.visit_frames = 6;
    c.laps = 4;
    c.occlusion_frames = 12;
    c
}

/// Every second pixel of every second row: at 320x240 and 1-2 m a pixel spans 4-8 mm,
/// two still less than a 2 cm leaf (and a third of the time).
fn config() -> FusionConfig {
    let mut c = FusionConfig::default();
    c.cloud.stride = 2;
    c
}

fn fused(seq: &Sequence) -> FusedOctree {
    fused_until(seq, seq.cell.frames.len())
}

/// The map of the first `frames` frames.
fn fused_until(seq: &Sequence, frames: usize) -> FusedOctree {
    let config = FusionConfig {
        excluded_classes: vec![seq.cell.classes.id(PERSON).unwrap()],
        ..config()
    };
    let mut tree = FusedOctree::new(RES).unwrap();
    for f in &seq.cell.frames[..frames] {
        integrate_labelled_frame(&mut tree, &f.frame, &f.class_labels, None, &config).unwrap();
    }
    tree
}

fn grown(b: &Aabb, m: f64) -> Aabb {
    Aabb::new(b.min - DVec3::splat(m), b.max + DVec3::splat(m))
}

#[test]
fn steady_tools_carry_their_class_and_the_person_leaves_nothing() {
    for seed in [1, 2] {
        let seq = Sequence::generate(&short(seed)).unwrap();
        let tree = fused(&seq);
        let params = *tree.params();
        let last = seq.truth.last().unwrap();
        for id in seq.steady_tools() {
            let truth = last.get(id).unwrap();
            let class = seq.cell.classes.id(&truth.class).unwrap();
            let b = grown(&truth.aabb_world, 0.25 * RES);
            // Leaves a whole leaf above the table top: the one straddling it holds
            // table points too.
            let above = truth.aabb_world.min.z + RES;
            let occupied: Vec<_> = tree
                .leaves_in_box(&b)
                .filter(|l| params.is_occupied(l.payload.log_odds) && b.contains(l.center))
                .filter(|l| l.center.z > above)
                .collect();
            if occupied.is_empty() {
                continue; // never in view
            }
            let right = occupied
                .iter()
                .filter(|l| l.payload.label() == Some(class))
                .count();
            // 80 %: leaves on the tool's outline also hold points of what is behind it.
            assert!(
                right as f64 >= 0.8 * occupied.len() as f64,
                "seed {seed} tool {id} {}: {right} of {} leaves labelled",
                truth.class,
                occupied.len()
            );
        }
        // No occupied leaf where the person stands, except inside other objects, right
        // after each frame that sees the person (the next views carve it free anyway;
        // and one hit does not turn space seen free before occupied, so the label check
        // below is what fails first when people are integrated).
        let person = seq.event(EventKind::Person).unwrap();
        let config = FusionConfig {
            excluded_classes: vec![seq.cell.classes.id(PERSON).unwrap()],
            ..config()
        };
        let mut tree = fused_until(&seq, person.frame);
        let mut stray = 0;
        for f in person.frame..person.until.unwrap() {
            let frame = &seq.cell.frames[f];
            integrate_labelled_frame(&mut tree, &frame.frame, &frame.class_labels, None, &config)
                .unwrap();
            let t = &seq.truth[f];
            let p = t.get(person.id).unwrap();
            for l in tree.leaves_in_box(&p.aabb_world) {
                let inside_other = t
                    .present
                    .iter()
                    .any(|o| o.id != person.id && grown(&o.aabb_world, RES).contains(l.center));
                if params.is_occupied(l.payload.log_odds) && l.center.z > 0.05 && !inside_other {
                    stray += 1;
                }
            }
        }
        assert_eq!(
            stray, 0,
            "seed {seed}: occupied leaves where the person walked"
        );
        let person_class = seq.cell.classes.id(PERSON).unwrap();
        assert!(tree
            .leaves()
            .all(|l| l.payload.label() != Some(person_class)));
    }
}

#[test]
fn map_file_round_trips_and_refuses_damage() {
    let seq = Sequence::generate(&short(3)).unwrap();
    let tree = fused(&seq);
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("map.semcell");
    fusion::save(&tree, &path).unwrap();
    let back = fusion::load(&path).unwrap();
    assert_eq!(fusion::encode(&back), std::fs::read(&path).unwrap());
    let bits = |t: &FusedOctree| -> Vec<_> {
        t.leaves()
            .map(|l| {
                let e = l.payload.evidence;
                let entries: Vec<_> = e.entries().map(|(c, v)| (c, v.to_bits())).collect();
                (
                    l.key,
                    l.depth,
                    l.payload.log_odds.to_bits(),
                    entries,
                    e.other().to_bits(),
                )
            })
            .collect()
    };
    assert_eq!(bits(&tree), bits(&back));
    assert!(tree.leaves().any(|l| !l.payload.evidence.is_empty()));

    let bytes = std::fs::read(&path).unwrap();
    let mut damaged = bytes.clone();
    damaged[bytes.len() / 2] ^= 0x40;
    std::fs::write(&path, &damaged).unwrap();
    let err = fusion::load(&path).unwrap_err().to_string();
    assert!(
        err.contains("map.semcell") && err.contains("corrupt") && !err.contains('\n'),
        "{err}"
    );
    let mut old = bytes.clone();
    // Version 1: "no object" kept in "other" (before Eq. F.4b).
    old[fusion::MAP_MAGIC.len()] = 1;
    std::fs::write(&path, &old).unwrap();
    let err = fusion::load(&path).unwrap_err().to_string();
    assert!(
        err.contains("map.semcell") && err.contains("version 1, this build reads version 2"),
        "{err}"
    );
    std::fs::write(&path, &bytes[..bytes.len() - 3]).unwrap();
    assert!(fusion::load(&path).is_err());
}

#[test]
fn labelled_ot_is_read_by_octomap() {
    let test = "labelled_ot_is_read_by_octomap";
    let seq = Sequence::generate(&short(4)).unwrap();
    let tree = fused(&seq);
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("live.ot");
    let side = write_semantic_ot(&tree, &path, ColorMode::Labels, Some(&seq.cell.classes))
        .unwrap()
        .unwrap();
    assert!(side.is_file());
    // Our reader: the labels come back leaf for leaf.
    let (back, sidecar) = read_semantic_ot(&path).unwrap();
    assert!(sidecar.is_some());
    let ours: Vec<_> = tree.leaves().map(|l| (l.key, l.payload.label())).collect();
    let theirs: Vec<_> = back.leaves().map(|l| (l.key, l.payload.label())).collect();
    assert_eq!(ours, theirs);
    if !have_pyoctomap(test) {
        return;
    }
    let points = sample_points(&tree, 11, 600);
    let answers = octomap_answers(&path, &points);
    assert_eq!(answers.size, tree.size());
    for (i, p) in points.iter().enumerate() {
        let ours = tree.search(*p).map(|(n, _)| n);
        // Tolerance: OctoMap reads the same f32 we wrote; it prints doubles.
        match (ours, answers.log_odds[i]) {
            (Some(n), Some(l)) => assert!((n.log_odds as f64 - l).abs() < 1e-6, "point {i}"),
            (None, None) => {}
            (a, b) => panic!("point {i} {p:?}: ours {a:?}, OctoMap {b:?}"),
        }
        if let (Some(n), Some(c)) = (ours, answers.colors[i]) {
            let want = n.label().map_or([255, 255, 255], ClassTable::color);
            assert_eq!(c, want, "point {i}");
        }
    }
}
