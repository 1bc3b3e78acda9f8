//! Unit tests of Eq. F.1-F.4b (`super::ClassEvidence`), worked by hand.

use super::*;

#[test]
fn one_frame_worked_by_hand() {
    let mut e = ClassEvidence::default();
    // q = 0.75 of class 7: lambda_7 = 0.75 ln 5 = 1.2071, lambda_o = 0; shifted by
    // the max: l_7 = 0, l_o = -0.75 ln 5.
    e.update(&[(7, 0.75)]);
    // Tolerance: f32 logarithms, a few ulps.
    assert!((e.log_evidence(7) - 0.0).abs() < 1e-6);
    assert!((e.other() + 0.75 * 5f32.ln()).abs() < 1e-6, "{e:?}");
    assert_eq!(e.label(), Some(7));
    // p_7 = 1 / (1 + 5^-0.75) = 1 / 1.29907.
    assert!((e.probability(7) - 1.0 / (1.0 + 5f64.powf(-0.75))).abs() < 1e-6);
}

/// Regression: under the floored likelihood `ln(eps + (1 - eps) q)` a detection
/// scored below 0.5 gave "other" more evidence than its class, so apc_shelf's many
/// 0.3-0.5 detections never labelled a leaf.
#[test]
fn a_weak_detection_is_evidence_for_its_class() {
    let mut e = ClassEvidence::default();
    e.update(&[(7, 0.35)]);
    assert_eq!(e.label(), Some(7), "{e:?}");
    // Gap 0.35 ln 5 = 0.5633 (f32 tolerance).
    assert!((e.other() + 0.35 * 5f32.ln()).abs() < 1e-6, "{e:?}");
    // Two weak frames of another class beat one of it.
    e.update(&[(9, 0.35)]);
    e.update(&[(9, 0.35)]);
    assert_eq!(e.label(), Some(9), "{e:?}");
}

#[test]
fn background_wins_a_leaf_back_from_a_class() {
    let mut e = ClassEvidence::default();
    for _ in 0..10 {
        e.update(&[(4, 1.0)]);
    }
    // Seen three times more as perceived background (q_o = 1): the gap of 4 is
    // closed after 3 * 1.609 = 4.83.
    for k in 0..3 {
        assert_eq!(e.label(), Some(4), "after {k} background frames");
        e.update_with_other(&[], 1.0);
    }
    assert_eq!(e.label(), None, "{e:?}");
}

#[test]
fn one_frame_moves_a_gap_by_at_most_ln_one_over_step() {
    let bound = (1.0 / STEP).ln() + 1e-5; // f32 rounding
    let observations: [(&[(u16, f32)], f32); 9] = [
        (&[(1, 1.0)], 0.0),
        (&[(2, 1.0)], 0.0),
        (&[(1, 0.5), (2, 0.5)], 0.0),
        (&[(3, 0.9), (4, 0.1)], 0.0),
        (&[(2, 0.3)], 0.7),
        (&[], 1.0),
        (&[(5, 0.2)], 0.0),
        (&[], 1.0),
        (&[], 1.0),
    ];
    let mut e = ClassEvidence::default();
    for (k, (q, q_o)) in observations.iter().cycle().take(50).enumerate() {
        let before = e;
        e.update_with_other(q, *q_o);
        // Class 99 is never observed: its log-evidence is "other"'s. A class
        // evicted into "other" (or entering at its level) this frame is left out:
        // eviction moves no evidence, it forgets; so is "other" itself on a frame
        // with an eviction (`l_o = max(l_o, l_evicted)` merges the evicted class
        // into it; with "no object" taking a slot since Eq. F.4b, this cycle
        // evicts).
        let entry = |x: &ClassEvidence, c: u16| x.entries().any(|(t, _)| t == c);
        let evicted = before.entries().any(|(c, _)| !entry(&e, c));
        let tracked = |x: &ClassEvidence, c: u16| (c == 99 && !evicted) || entry(x, c);
        let kept: Vec<u16> = [1, 2, 3, 4, 5, 99u16, LABEL_BACKGROUND]
            .into_iter()
            .filter(|&c| tracked(&before, c) && tracked(&e, c))
            .collect();
        for &a in &kept {
            for &b in &kept {
                let gap = |x: &ClassEvidence| x.log_evidence(a) - x.log_evidence(b);
                let moved = (gap(&e) - gap(&before)).abs();
                assert!(moved <= bound, "frame {k}, classes {a} {b}: {moved}");
            }
        }
    }
}

#[test]
fn a_label_is_won_back_in_three_frames_whatever_the_history() {
    let mut e = ClassEvidence::default();
    for _ in 0..1000 {
        e.update(&[(3, 1.0)]);
    }
    assert_eq!(e.label(), Some(3));
    assert_eq!(e.other(), -CLAMP, "clamped");
    e.update(&[(5, 1.0)]);
    assert_eq!(e.label(), Some(3));
    e.update(&[(5, 1.0)]);
    assert_eq!(e.label(), Some(3), "gap 4 - 2 * 1.609 = 0.78 left");
    e.update(&[(5, 1.0)]);
    assert_eq!(e.label(), Some(5));
}

/// Regression: with "no object" pooled into "other", a class seen for the first
/// time entered at the level the background frames had given "other" and one weak
/// detection took a leaf from the class seen there before (apc_shelf: a 0.33
/// "microwave" over the cup).
#[test]
fn a_new_class_does_not_inherit_the_background_evidence() {
    let mut e = ClassEvidence::default();
    for _ in 0..3 {
        e.update(&[(3, 1.0)]);
    }
    for _ in 0..3 {
        e.update_with_other(&[], 1.0);
    }
    assert_eq!(e.label(), None, "background leads: {e:?}");
    e.update(&[(9, 0.35)]);
    assert_ne!(e.label(), Some(9), "{e:?}");
    // Class 3 comes back with one detection scored 0.6 (0.97 > the lead of 0.80).
    e.update(&[(3, 0.6)]);
    assert_eq!(e.label(), Some(3), "{e:?}");
}

/// Regression: a run of frames that saw nothing at a leaf buried its class under
/// the clamp (4), so the detector's next detection there (apc_shelf's cup, seen
/// again in frame 34 after 6 frames without it) left the leaf unlabelled for
/// 3 more frames while the previous frame predicted the next one's label.
#[test]
fn a_confident_detection_wins_a_leaf_back_from_background_at_once() {
    let mut e = ClassEvidence::default();
    e.update(&[(3, 0.5)]);
    for _ in 0..20 {
        e.update_with_other(&[], 1.0);
    }
    // Eq. F.4b: the lead is ln 5 / 2 (f32 tolerance).
    assert!((e.background() - e.log_evidence(3) - (1.0 / STEP).ln() / 2.0).abs() < 1e-5);
    assert!((BACKGROUND_LEAD - (1.0 / STEP).ln() / 2.0).abs() < 1e-6);
    let mut weak = e;
    e.update(&[(3, 0.55)]);
    assert_eq!(e.label(), Some(3), "{e:?}");
    // A weak one (0.4: 0.64 < 0.80) needs a second frame.
    weak.update(&[(3, 0.4)]);
    assert_eq!(weak.label(), None, "{weak:?}");
    weak.update(&[(3, 0.4)]);
    assert_eq!(weak.label(), Some(3), "{weak:?}");
}

#[test]
fn only_top_k_classes_are_tracked() {
    let mut e = ClassEvidence::default();
    for c in 1..=6u16 {
        e.update(&[(c, 1.0)]);
    }
    assert_eq!(e.entries().count(), TOP_K);
    // The newest class wins; evicted ones live on in "other".
    assert_eq!(e.label(), Some(6));
    assert!(e.entries().all(|(_, l)| (-CLAMP..=0.0).contains(&l)));
}

/// Every term of Eq. F.2-F.4b is a multiple of `ln(1 / eps)`: doubling it (eps 0.2 ->
/// 0.04) with `C` and `C_b` doubled gives the same labels and gaps times 2.
#[test]
fn only_the_ratios_to_one_frame_matter() {
    let a = EvidenceRule::DEFAULT;
    let b = EvidenceRule {
        step: STEP * STEP,
        clamp: 2.0 * CLAMP,
        background_lead: 2.0 * BACKGROUND_LEAD,
    };
    let frames: [(&[(u16, f32)], f32); 6] = [
        (&[(1, 0.9)], 0.0),
        (&[(2, 0.4)], 0.6),
        (&[], 1.0),
        (&[(2, 0.7), (3, 0.2)], 0.1),
        (&[], 1.0),
        (&[(1, 0.35)], 0.0),
    ];
    let (mut ea, mut eb) = (ClassEvidence::default(), ClassEvidence::default());
    for (k, (q, q_o)) in frames.iter().cycle().take(40).enumerate() {
        ea.update_with_rule(q, *q_o, &a);
        eb.update_with_rule(q, *q_o, &b);
        assert_eq!(ea.label(), eb.label(), "frame {k}");
        for c in [1, 2, 3, LABEL_BACKGROUND] {
            // f32 rounding of sums of logarithms over 40 frames.
            let d = (2.0 * ea.log_evidence(c) - eb.log_evidence(c)).abs();
            assert!(d < 1e-4, "frame {k}, class {c}: {ea:?} {eb:?}");
        }
    }
}
