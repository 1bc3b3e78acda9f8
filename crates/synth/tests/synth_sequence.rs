//! Synthetic sequences: every scripted event is in the per-frame truth and in the
//! rendered label images; the folder reads back through semcell_io's 3DMatch reader
//! with the truth's poses; the same seed gives the same frames.

use semcell_io::{Dataset, Layout};
use semcell_synth::{EventKind, Sequence, SequenceConfig};

/// A short sequence (3 laps of 2 tables, 6 frames a visit) at a small size.
fn short(seed: u64) -> SequenceConfig {
    let mut c = SequenceConfig::with_seed(seed);
    c.visit_frames = 6;
    c.laps = 3;
    c.occlusion_frames = 12;
    c.cell.width = 160;
    c.cell.height = 120;
    c
}

#[test]
fn events_are_in_the_truth_and_the_labels() {
    for seed in [1, 2] {
        let seq = Sequence::generate(&short(seed)).unwrap();
        assert_eq!(seq.truth.len(), 36);
        let pixels = |frame: usize, id: u16| seq.cell.frames[frame].instance_mask(id).count();
        let present = |frame: usize, id: u16| seq.truth[frame].get(id).is_some();

        let removed = seq.event(EventKind::Removed).unwrap();
        assert!(present(removed.frame - 1, removed.id) && !present(removed.frame, removed.id));
        assert!((removed.frame..36).all(|f| pixels(f, removed.id) == 0));
        // Its place comes back into view after the removal.
        let place = removed.from_world.unwrap();
        assert!(
            (removed.frame..36).any(|f| seq.place_in_view(&place, f)),
            "seed {seed}"
        );

        let moved = seq.event(EventKind::Moved).unwrap();
        let before = seq.truth[moved.frame - 1].get(moved.id).unwrap();
        let after = seq.truth[moved.frame].get(moved.id).unwrap();
        let to = moved.to_centroid_world.unwrap();
        // Tolerance: the same solids re-posed, so the centroid moves exactly (1e-9 m).
        assert!((after.centroid_world - to).length() < 1e-9);
        assert!(
            (before.centroid_world - to).length() > 0.1,
            "seed {seed}: moved {:?}",
            to
        );
        assert_ne!(
            moved.to_static,
            seq.cell.object(moved.id).unwrap().parent_static
        );

        let added = seq.event(EventKind::Added).unwrap();
        assert!(!present(added.frame - 1, added.id) && present(added.frame, added.id));
        assert!((0..added.frame).all(|f| pixels(f, added.id) == 0));

        let hidden = seq.event(EventKind::Occluded).unwrap();
        let cover = hidden.cover_id.unwrap();
        let until = hidden.until.unwrap();
        assert!(until - hidden.frame >= 12);
        for f in 0..36 {
            let during = (hidden.frame..until).contains(&f);
            assert_eq!(present(f, cover), during, "seed {seed} frame {f}");
            if during {
                assert_eq!(pixels(f, hidden.id), 0, "the box hides the tool entirely");
            }
        }
        assert!((hidden.frame..until).any(|f| pixels(f, cover) > 0));

        let person = seq.event(EventKind::Person).unwrap();
        let seen: Vec<usize> = (0..36).filter(|&f| pixels(f, person.id) > 0).collect();
        assert!(!seen.is_empty(), "seed {seed}: the person is never in view");
        assert!(seen
            .iter()
            .all(|f| (person.frame..person.until.unwrap()).contains(f)));
        // The steady tools are present in every frame.
        let steady = seq.steady_tools();
        assert!(steady.len() >= 3, "{steady:?}");
        assert!(steady.iter().all(|&id| (0..36).all(|f| present(f, id))));
    }
}

#[test]
fn written_sequence_reads_back_with_its_poses_and_is_deterministic() {
    let tmp = tempfile::tempdir().unwrap();
    let seq = Sequence::generate(&short(3)).unwrap();
    seq.write(tmp.path().join("a"), false).unwrap();
    let ds = Dataset::open(tmp.path().join("a")).unwrap();
    assert_eq!(ds.layout(), Layout::ThreeDMatch);
    assert_eq!(ds.len(), 36);
    for i in [0, 17, 35] {
        let frame = ds.frame(i).unwrap();
        let pose = frame.world_from_camera.unwrap();
        let truth = seq.truth[i].world_from_camera;
        // Tolerance: pose.txt is printed with enough digits for 1e-9.
        assert!((pose.translation - truth.translation).length() < 1e-9);
        assert_eq!(frame.depth, seq.cell.frames[i].frame.depth, "frame {i}");
    }
    let text = std::fs::read_to_string(tmp.path().join("a/truth/sequence.json")).unwrap();
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(json["events"].as_array().unwrap().len(), 5);
    assert_eq!(json["frames"].as_array().unwrap().len(), 36);
    let again = Sequence::generate(&short(3)).unwrap();
    for (a, b) in seq.cell.frames.iter().zip(&again.cell.frames) {
        assert_eq!(a.frame.depth, b.frame.depth);
        assert_eq!(a.instance_labels, b.instance_labels);
    }
    assert_eq!(seq.truth, again.truth);
    let other = Sequence::generate(&short(4)).unwrap();
    assert_ne!(other.truth[0].present, seq.truth[0].present);
}
