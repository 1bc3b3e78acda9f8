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

/// The constants of Eq. F.2-F.4b together: `eps` ([`STEP`]), `C` ([`CLAMP`]) and `C_b`
/// ([`BACKGROUND_LEAD`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EvidenceRule {
    /// `eps` of Eq. F.2: a certain frame moves a gap by `ln(1 / eps)`.
    pub step: f32,
    /// `C` of Eq. F.4.
    pub clamp: f32,
    /// `C_b` of Eq. F.4b.
    pub background_lead: f32,
}

impl EvidenceRule {
    /// The constants of this module.
    pub const DEFAULT: Self = Self {
        step: STEP,
        clamp: CLAMP,
        background_lead: BACKGROUND_LEAD,
    };
}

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
        self.update_with_rule(q, q_other, &EvidenceRule::DEFAULT);
    }

    /// [`ClassEvidence::update_with_other`] with the constants `rule`. Only the ratios
    /// `C / ln(1 / eps)` and `C_b / ln(1 / eps)` decide the labels: every term is a
    /// multiple of `ln(1 / eps)` (unit test `only_the_ratios_to_one_frame_matter`).
    pub fn update_with_rule(&mut self, q: &[(u16, f32)], q_other: f32, rule: &EvidenceRule) {
        // Eq. F.2: evidence relative to "other", positive for every labelled point.
        let lambda = |v: f32| v.clamp(0.0, 1.0) * (1.0 / rule.step).ln();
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
            *l = (*l - m).max(-rule.clamp);
        }
        self.other = (self.other - m).max(-rule.clamp);
        // Eq. F.4b: "no object" leads every class by at most BACKGROUND_LEAD: when it
        // leads by more, the classes (tracked and untracked) are raised together.
        let best_class = (0..n)
            .filter(|&i| self.ids[i] != LABEL_BACKGROUND)
            .map(|i| self.log_evidence[i])
            .fold(self.other, f32::max);
        let background = self.log_evidence(LABEL_BACKGROUND);
        let raise = background - rule.background_lead - best_class;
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
mod tests;
