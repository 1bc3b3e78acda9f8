//! The class evidence of one leaf: a sparse top-k log-evidence vector with an "other"
//! mass, and its update from one frame's observation (Eq. F.1-F.4 of ARCHITECTURE.md).
//!
//! A leaf tracks at most [`TOP_K`] classes, each with a log-evidence `l_c`; every
//! class it does not track shares the log-evidence `l_o` of "other". Values are kept
//! relative to the best one (the maximum is 0) and clamped at `-CLAMP`.
//!
//! One frame observes the leaf through the labelled points that fall into it, giving
//! a score mass `q_c` per class and the share `q_o` of background points (perceived,
//! no object; Eq. F.1). Each gains evidence in proportion to it, `lambda_c = q_c
//! ln(1 / STEP)`, `lambda_o = q_o ln(1 / STEP)` (Eq. F.2): positive for every labelled
//! point whatever its score (a detection scored 0.35 is weak evidence *for* its
//! class, not evidence against it), and at most `ln(1 / STEP)` = 1.61 in all
//! (`sum q_c + q_o <= 1`) whatever the number of points, so no frame dominates. After adding it (Eq. F.3) the vector is shifted so its maximum is
//! 0 and clamped at `-CLAMP` = -4 (Eq. F.4): a label that lost can be won back by
//! `ceil(CLAMP / ln(1 / STEP))` = 3 frames that see the other class with score 1.

/// Classes a leaf tracks; the rest share the "other" mass.
pub const TOP_K: usize = 4;
/// `epsilon` of Eq. F.2: a frame that labels all of a leaf's points with score 1
/// moves its class by `ln(1 / STEP)` over the others.
pub const STEP: f32 = 0.2;
/// The clamp `C` on the log-evidence gap to the best class (Eq. F.4).
pub const CLAMP: f32 = 4.0;
/// `C_b` of Eq. F.4b: how far "no object" may lead the best class, half a frame of
/// certain evidence (`ln(1 / STEP) / 2`): a detection scored above 0.5 wins a leaf back
/// from background in one frame, a weaker one in two, however many frames saw nothing
/// there (a detector's misses repeat from frame to frame, they are not independent
/// evidence).
pub const BACKGROUND_LEAD: f32 = 0.804_719;

use super::LABEL_BACKGROUND;

/// Sparse top-k log-evidence with an "other" mass (see the module docs). The default
/// is "no evidence": nothing tracked, `l_o = 0`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ClassEvidence {
    ids: [u16; TOP_K],
    log_evidence: [f32; TOP_K],
    len: u8,
    other: f32,
}

impl ClassEvidence {
    /// The tracked `(class, log-evidence)` pairs, in insertion order.
    pub fn entries(&self) -> impl Iterator<Item = (u16, f32)> + '_ {
        (0..self.len as usize).map(|i| (self.ids[i], self.log_evidence[i]))
    }

    /// The log-evidence of "other" (every untracked class).
    pub fn other(&self) -> f32 {
        self.other
    }

    /// True when no class was ever observed.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The log-evidence of `class` (`l_o` when untracked).
    pub fn log_evidence(&self, class: u16) -> f32 {
        self.entries()
            .find(|&(c, _)| c == class)
            .map_or(self.other, |(_, l)| l)
    }

    /// The winning class: the tracked class with the highest log-evidence (smaller id
    /// on ties) when it beats "other" and "no object"; `None` without evidence or when
    /// either leads.
    pub fn label(&self) -> Option<u16> {
        let mut best: Option<(u16, f32)> = None;
        for (c, l) in self.entries().filter(|&(c, _)| c != LABEL_BACKGROUND) {
            if best.is_none_or(|(bc, bl)| l > bl || (l == bl && c < bc)) {
                best = Some((c, l));
            }
        }
        let beaten = self.other.max(self.background());
        best.filter(|&(_, l)| l > beaten).map(|(c, _)| c)
    }

    /// The normalised probability of `class` over the tracked classes and "other"
    /// (softmax of the log-evidence, "other" counted once).
    pub fn probability(&self, class: u16) -> f64 {
        let z: f64 =
            self.entries().map(|(_, l)| (l as f64).exp()).sum::<f64>() + (self.other as f64).exp();
        (self.log_evidence(class) as f64).exp() / z
    }

    /// Rebuilds evidence from its parts (file readers); `None` when there are more
    /// than [`TOP_K`] entries.
    pub fn from_parts(entries: &[(u16, f32)], other: f32) -> Option<Self> {
        if entries.len() > TOP_K {
            return None;
        }
        let mut e = Self {
            other,
            ..Self::default()
        };
        for (i, &(c, l)) in entries.iter().enumerate() {
            e.ids[i] = c;
            e.log_evidence[i] = l;
        }
        e.len = entries.len() as u8;
        Some(e)
    }

    /// Evidence for one class only, as a label-coloured file gives it: `class` at 0,
    /// "other" at `-CLAMP`.
    pub fn certain(class: u16) -> Self {
        Self::from_parts(&[(class, 0.0)], -CLAMP).unwrap_or_default()
    }

    /// Fuses one frame's observation `q`: `(class, q_c)` pairs with `q_c` in `[0, 1]`
    /// and `sum q_c <= 1`; each class gains `q_c ln(1 / STEP)` over "other"
    /// (Eq. F.1-F.4). No background: [`ClassEvidence::update_with_other`] with 0.
    pub fn update(&mut self, q: &[(u16, f32)]) {
        self.update_with_other(q, 0.0);
    }

    /// [`ClassEvidence::update`] with the background share `q_other` (`sum q_c +
    /// q_other <= 1`): "no object" is tracked as an entry of its own
    /// ([`LABEL_BACKGROUND`], never evicted, never a label) that gains `q_other ln(1 /
    /// STEP)` (Eq. F.3), so a class seen for the first time enters at the untracked
    /// classes' level `l_o`, not at the level the frames that saw nothing there gave
    /// "no object"; and "no object" leads the best class by at most
    /// [`BACKGROUND_LEAD`] (Eq. F.4b).
    pub fn update_with_other(&mut self, q: &[(u16, f32)], q_other: f32) {
        // Eq. F.2: evidence relative to "other", positive for every labelled point.
        let lambda = |v: f32| v.clamp(0.0, 1.0) * (1.0 / STEP).ln();
        // Start tracking observed classes at the "other" level, evicting the weakest
        // tracked class into "other" when full (the largest q first; background is
        // tracked like a class but never evicted).
        let mut observed: Vec<(u16, f32)> = q
            .iter()
            .copied()
            .filter(|&(c, v)| v > 0.0 && c != LABEL_BACKGROUND)
            .collect();
        if q_other > 0.0 {
            observed.push((LABEL_BACKGROUND, q_other));
        }
        observed.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        for &(c, _) in observed.iter().take(TOP_K) {
            if self.entries().any(|(t, _)| t == c) {
                continue;
            }
            let start = self.other;
            if (self.len as usize) < TOP_K {
                let i = self.len as usize;
                self.ids[i] = c;
                self.log_evidence[i] = start;
                self.len += 1;
            } else {
                let weakest = (0..TOP_K)
                    .filter(|&i| {
                        self.ids[i] != LABEL_BACKGROUND
                            && !observed.iter().any(|&(o, _)| o == self.ids[i])
                    })
                    .min_by(|&a, &b| self.log_evidence[a].total_cmp(&self.log_evidence[b]));
                let Some(i) = weakest else { continue };
                self.other = self.other.max(self.log_evidence[i]);
                self.ids[i] = c;
                self.log_evidence[i] = start;
            }
        }
        // Eq. F.3: add the frame's evidence (unobserved classes: 0).
        for i in 0..self.len as usize {
            let v = observed
                .iter()
                .find(|&&(c, _)| c == self.ids[i])
                .map_or(0.0, |&(_, v)| v);
            self.log_evidence[i] += lambda(v);
        }
        // Eq. F.4: best at 0, gaps clamped at -CLAMP.
        let n = self.len as usize;
        let m = self.log_evidence[..n]
            .iter()
            .copied()
            .fold(self.other, f32::max);
        for l in &mut self.log_evidence[..n] {
            *l = (*l - m).max(-CLAMP);
        }
        self.other = (self.other - m).max(-CLAMP);
        // Eq. F.4b: "no object" leads every class by at most BACKGROUND_LEAD: when it
        // leads by more, the classes (tracked and untracked) are raised together.
        let best_class = (0..n)
            .filter(|&i| self.ids[i] != LABEL_BACKGROUND)
            .map(|i| self.log_evidence[i])
            .fold(self.other, f32::max);
        let background = self.log_evidence(LABEL_BACKGROUND);
        let raise = background - BACKGROUND_LEAD - best_class;
        if raise > 0.0 {
            for i in (0..n).filter(|&i| self.ids[i] != LABEL_BACKGROUND) {
                self.log_evidence[i] += raise;
            }
            self.other += raise;
        }
    }

    /// The log-evidence of "no object" ([`LABEL_BACKGROUND`]; "other"'s when the leaf
    /// was never seen as background).
    pub fn background(&self) -> f32 {
        self.log_evidence(LABEL_BACKGROUND)
    }
}

#[cfg(test)]
mod tests {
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
}
