//! The semantic payload of the map's octree: occupancy log-odds, the running average
//! colour of the points that hit the cell, and a label histogram (how many labelled
//! points of each class fell into the cell, so later stages can fuse probabilities).
//!
//! # Pruning rule
//!
//! Eight sibling leaves are "identical" and collapse into their parent when their
//! log-odds are equal (OctoMap's rule) and, if they are occupied, their label
//! histograms are equal too: pruning never merges different label evidence on
//! occupied cells. Colour is ignored, as OctoMap's `ColorOcTree` ignores it; the
//! parent gets the weighted mean colour. Free leaves prune on log-odds alone and drop
//! their histograms: labels of cells later carved free carry no evidence about a
//! surface. Expanding a pruned node gives every child the parent's payload, so
//! prune-then-expand loses nothing but colour detail.

use semcell_core::LABEL_NONE;

use crate::octree::payload::max_child_log_odds;
use crate::octree::{Hit, OccupancyParams, Octree, Payload};

/// Counts of labelled observations per class id, sorted by id; never holds
/// [`LABEL_NONE`].
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct LabelHistogram(Box<[(u16, u32)]>);

impl LabelHistogram {
    /// `(label, count)` pairs sorted by label.
    pub fn counts(&self) -> &[(u16, u32)] {
        &self.0
    }

    /// True when no labelled point was seen.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// Count for `label`.
    pub fn count(&self, label: u16) -> u32 {
        self.0
            .binary_search_by_key(&label, |&(l, _)| l)
            .map_or(0, |i| self.0[i].1)
    }

    /// Total labelled observations.
    pub fn total(&self) -> u64 {
        self.0.iter().map(|&(_, c)| c as u64).sum()
    }

    /// The label with the highest count (the smaller id on ties), `None` when empty.
    pub fn dominant(&self) -> Option<u16> {
        let mut best: Option<(u16, u32)> = None;
        for &(l, c) in self.0.iter() {
            if best.is_none_or(|(_, bc)| c > bc) {
                best = Some((l, c));
            }
        }
        best.map(|(l, _)| l)
    }

    /// A histogram from `(label, count)` pairs (unsorted, repeats added,
    /// [`LABEL_NONE`] and zero counts dropped).
    pub fn from_counts(pairs: impl IntoIterator<Item = (u16, u32)>) -> Self {
        let mut v: Vec<(u16, u32)> = pairs
            .into_iter()
            .filter(|&(l, c)| l != LABEL_NONE && c > 0)
            .collect();
        v.sort_unstable_by_key(|&(l, _)| l);
        let mut out: Vec<(u16, u32)> = Vec::with_capacity(v.len());
        for (l, c) in v {
            match out.last_mut() {
                Some(last) if last.0 == l => last.1 = last.1.saturating_add(c),
                _ => out.push((l, c)),
            }
        }
        Self(out.into_boxed_slice())
    }

    /// Adds the counts of `other`.
    pub fn add(&mut self, other: &[(u16, u32)]) {
        if other.is_empty() {
            return;
        }
        *self = Self::from_counts(self.0.iter().chain(other.iter()).copied());
    }
}

/// One scan's contribution to a hit cell: colour sums and label counts of its points.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SemanticHit {
    color_sum: [u32; 3],
    color_count: u32,
    labels: Vec<(u16, u32)>,
}

impl Hit for SemanticHit {
    fn add_point(&mut self, color: Option<[u8; 3]>, label: Option<u16>) {
        if let Some(c) = color {
            for (s, v) in self.color_sum.iter_mut().zip(c) {
                *s += v as u32;
            }
            self.color_count += 1;
        }
        if let Some(l) = label.filter(|&l| l != LABEL_NONE) {
            match self.labels.iter_mut().find(|(x, _)| *x == l) {
                Some(e) => e.1 += 1,
                None => self.labels.push((l, 1)),
            }
        }
    }

    fn merge(&mut self, other: &Self) {
        for a in 0..3 {
            self.color_sum[a] += other.color_sum[a];
        }
        self.color_count += other.color_count;
        for &(l, c) in &other.labels {
            match self.labels.iter_mut().find(|(x, _)| *x == l) {
                Some(e) => e.1 += c,
                None => self.labels.push((l, c)),
            }
        }
    }

    fn is_empty(&self) -> bool {
        self.color_count == 0 && self.labels.is_empty()
    }
}

/// Node data of the semantic map: log-odds, mean colour with its weight (number of
/// points averaged), label histogram.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SemanticPayload {
    /// Occupancy log-odds.
    pub log_odds: f32,
    color_mean: [f32; 3],
    color_weight: f32,
    /// Labelled observations per class.
    pub labels: LabelHistogram,
}

impl SemanticPayload {
    /// A payload with the given log-odds, colour (weight 1) and histogram.
    pub fn new(log_odds: f32, color: Option<[u8; 3]>, labels: LabelHistogram) -> Self {
        let (color_mean, color_weight) = match color {
            Some(c) => (c.map(|v| v as f32), 1.0),
            None => ([0.0; 3], 0.0),
        };
        Self {
            log_odds,
            color_mean,
            color_weight,
            labels,
        }
    }

    /// The mean colour, rounded; `None` when no coloured point hit the cell.
    pub fn color(&self) -> Option<[u8; 3]> {
        (self.color_weight > 0.0)
            .then(|| self.color_mean.map(|v| v.round().clamp(0.0, 255.0) as u8))
    }

    /// Number of points the colour averages (fractional after pruning).
    pub fn color_weight(&self) -> f32 {
        self.color_weight
    }

    /// The dominant label, `None` when unlabelled.
    pub fn label(&self) -> Option<u16> {
        self.labels.dominant()
    }
}

/// Weighted mean colour of several payloads and the mean of their weights.
fn mean_color<'a>(items: impl Iterator<Item = &'a SemanticPayload>) -> ([f32; 3], f32) {
    let (mut sum, mut w, mut n) = ([0f64; 3], 0f64, 0u32);
    for p in items {
        n += 1;
        let pw = p.color_weight as f64;
        for (s, m) in sum.iter_mut().zip(p.color_mean) {
            *s += m as f64 * pw;
        }
        w += pw;
    }
    if w <= 0.0 {
        return ([0.0; 3], 0.0);
    }
    (sum.map(|s| (s / w) as f32), (w / n as f64) as f32)
}

impl Payload for SemanticPayload {
    type Hit = SemanticHit;

    #[inline]
    fn log_odds(&self) -> f32 {
        self.log_odds
    }

    #[inline]
    fn set_log_odds(&mut self, log_odds: f32) {
        self.log_odds = log_odds;
    }

    fn integrate_hit(&mut self, hit: &SemanticHit) {
        if hit.color_count > 0 {
            // Running mean: (mean * w + sum) / (w + n).
            let w = self.color_weight as f64;
            let n = hit.color_count as f64;
            for a in 0..3 {
                let m = self.color_mean[a] as f64;
                self.color_mean[a] = ((m * w + hit.color_sum[a] as f64) / (w + n)) as f32;
            }
            self.color_weight = (w + n) as f32;
        }
        self.labels.add(&hit.labels);
    }

    fn collapsible(children: &[&Self; 8], params: &OccupancyParams) -> bool {
        let first = children[0];
        if children.iter().any(|c| c.log_odds != first.log_odds) {
            return false;
        }
        !params.is_occupied(first.log_odds) || children.iter().all(|c| c.labels == first.labels)
    }

    fn pruned(children: &[&Self; 8], params: &OccupancyParams) -> Self {
        let (color_mean, color_weight) = mean_color(children.iter().copied());
        let first = children[0];
        Self {
            log_odds: first.log_odds,
            color_mean,
            color_weight,
            labels: if params.is_occupied(first.log_odds) {
                first.labels.clone()
            } else {
                LabelHistogram::default()
            },
        }
    }

    fn summarize(children: &[Option<&Self>; 8]) -> Self {
        let (color_mean, color_weight) = mean_color(children.iter().flatten().copied());
        Self {
            log_odds: max_child_log_odds(children),
            color_mean,
            color_weight,
            labels: LabelHistogram::default(),
        }
    }

    fn heap_bytes(&self) -> usize {
        std::mem::size_of_val(self.labels.counts())
    }
}

/// The semantic map's octree.
pub type SemanticOctree = Octree<SemanticPayload>;

mod query;
