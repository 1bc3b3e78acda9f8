//! Why the map disagrees with a held-back frame: the disagreeing grid cells split by
//! kind (the map has no label where the frame has one; the map has one where the
//! frame has none; both labelled, different classes), each with what the map's first
//! occupied leaf on the cell's ray holds (Eq. H.3's leaf) and what the warped previous
//! frame says at the same cells.
//!
//! # Units
//! Counts of grid cells; log-evidence in nats.

use std::collections::BTreeMap;

use semcell_core::{ClassTable, LABEL_NONE};
use semcell_map::fusion::FusedPayload;
use serde::Serialize;

/// The map's first occupied leaf on a cell's ray, as [`HeldBackSplit::add`] reads it.
#[derive(Debug, Clone, Copy)]
pub struct CastLeaf {
    /// The leaf's payload.
    pub payload: FusedPayload,
    /// Camera depth of the ray's first step in the leaf minus the measured depth, metres.
    pub depth_offset_m: f64,
}

/// One kind of disagreement.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct SplitPart {
    /// Grid cells of this kind.
    pub cells: usize,
    /// Of those, cells where the warped previous frame agrees with the frame's own label.
    pub warp_agrees: usize,
    /// Cells with no occupied leaf on the ray.
    pub no_leaf: usize,
    /// Cells whose leaf lies more than `OFF_SURFACE_LEAVES` leaves in front of
    /// the measured depth (another surface than the one the frame sees).
    pub in_front: usize,
    /// Cells whose leaf lies that far behind the measured depth.
    pub behind: usize,
    /// Cells whose leaf holds no class evidence at all.
    pub no_evidence: usize,
    /// Cells whose leaf has evidence but "other" leads (rendered unlabelled).
    pub other_leads: usize,
    /// Cells whose leaf tracks the frame's own class.
    pub own_tracked: usize,
    /// Mean log-evidence of the frame's own class relative to the leaf's best, over
    /// `own_tracked` (0 = it leads).
    pub own_gap_mean: f64,
    /// Mean log-evidence gap of the leaf's winner over "other" (winning leaves only).
    pub winner_margin_mean: f64,
    /// Cells by class: the frame's own class (map none), the map's (own none), or
    /// `"own -> map"` (both labelled).
    pub by_class: BTreeMap<String, usize>,
    #[serde(skip)]
    winners: usize,
}

/// Leaves further than this many leaf edges from the measured depth count as another
/// surface ([`SplitPart::in_front`], [`SplitPart::behind`]).
pub const OFF_SURFACE_LEAVES: f64 = 1.5;

/// The disagreements of one held-back frame (module docs).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct HeldBackSplit {
    /// The frame labels the cell, the map does not.
    pub map_none: SplitPart,
    /// The map labels the cell, the frame does not.
    pub own_none: SplitPart,
    /// Both label it, different classes.
    pub different: SplitPart,
    /// Both label it with the same class (for comparison).
    pub agree: SplitPart,
}

impl HeldBackSplit {
    /// Adds one compared cell: `own` the frame's label, `map` the map's (ray cast),
    /// `warp` the warped previous frame's, `leaf` the cast's leaf, `resolution_m` the
    /// leaf edge.
    #[allow(clippy::too_many_arguments)]
    pub fn add(
        &mut self,
        own: u16,
        map: u16,
        warp: u16,
        leaf: Option<CastLeaf>,
        resolution_m: f64,
        classes: &ClassTable,
    ) {
        let name = |c: u16| classes.name(c).unwrap_or("?").to_string();
        let (part, key) = match (own != LABEL_NONE, map != LABEL_NONE) {
            _ if own == map && own != LABEL_NONE => (&mut self.agree, name(own)),
            _ if own == map => return,
            (true, false) => (&mut self.map_none, name(own)),
            (false, true) => (&mut self.own_none, name(map)),
            (true, true) => (
                &mut self.different,
                format!("{} -> {}", name(own), name(map)),
            ),
            (false, false) => return,
        };
        part.cells += 1;
        part.warp_agrees += usize::from(warp == own);
        *part.by_class.entry(key).or_default() += 1;
        let Some(leaf) = leaf else {
            part.no_leaf += 1;
            return;
        };
        let off = OFF_SURFACE_LEAVES * resolution_m;
        part.in_front += usize::from(leaf.depth_offset_m < -off);
        part.behind += usize::from(leaf.depth_offset_m > off);
        let e = &leaf.payload.evidence;
        if e.is_empty() {
            part.no_evidence += 1;
            return;
        }
        let best = e.entries().map(|(_, l)| l).fold(e.other(), f32::max);
        match e.label() {
            None => part.other_leads += 1,
            Some(c) => {
                let margin = f64::from(e.log_evidence(c) - e.other());
                part.winner_margin_mean +=
                    (margin - part.winner_margin_mean) / (part.winners + 1) as f64;
                part.winners += 1;
            }
        }
        if own != LABEL_NONE && e.entries().any(|(c, _)| c == own) {
            let gap = f64::from(e.log_evidence(own) - best);
            part.own_tracked += 1;
            part.own_gap_mean += (gap - part.own_gap_mean) / part.own_tracked as f64;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semcell_map::fusion::ClassEvidence;

    #[test]
    fn cells_are_split_by_kind_worked_by_hand() {
        let classes = ClassTable::from_names(["cup", "book"]);
        let (cup, book) = (classes.id("cup").unwrap(), classes.id("book").unwrap());
        let leaf = |e: ClassEvidence, offset: f64| {
            Some(CastLeaf {
                payload: FusedPayload {
                    log_odds: 1.0,
                    evidence: e,
                },
                depth_offset_m: offset,
            })
        };
        let mut background = ClassEvidence::default();
        background.update(&[(cup, 0.5)]);
        background.update_with_other(&[], 1.0);
        let mut s = HeldBackSplit::default();
        // The frame sees a cup, the map's leaf 10 cm in front is "no object" with the
        // cup tracked (gap -0.80); the warp agrees with the frame.
        s.add(
            cup,
            LABEL_NONE,
            cup,
            leaf(background, -0.10),
            0.02,
            &classes,
        );
        // The map has a book where the frame sees nothing; leaf at the surface.
        s.add(
            LABEL_NONE,
            book,
            LABEL_NONE,
            leaf(ClassEvidence::certain(book), 0.0),
            0.02,
            &classes,
        );
        // Both labelled, different: no leaf on the ray.
        s.add(cup, book, book, None, 0.02, &classes);
        // Agreement and "both none" (not counted anywhere).
        s.add(
            cup,
            cup,
            cup,
            leaf(ClassEvidence::certain(cup), -0.01),
            0.02,
            &classes,
        );
        s.add(LABEL_NONE, LABEL_NONE, cup, None, 0.02, &classes);
        let m = &s.map_none;
        assert_eq!((m.cells, m.warp_agrees, m.in_front, m.behind), (1, 1, 1, 0));
        assert_eq!((m.other_leads, m.own_tracked, m.no_evidence), (1, 1, 0));
        // Eq. F.4b: "no object" leads the cup by ln 5 / 2 (f32 tolerance).
        assert!((m.own_gap_mean + 0.804_719).abs() < 1e-5, "{m:?}");
        let o = &s.own_none;
        assert_eq!(
            (o.cells, o.warp_agrees, o.in_front, o.own_tracked),
            (1, 1, 0, 0)
        );
        assert_eq!(o.by_class.get("book"), Some(&1));
        // `certain`: the class at 0, "other" at -4.
        assert!((o.winner_margin_mean - 4.0).abs() < 1e-6);
        let d = &s.different;
        assert_eq!((d.cells, d.no_leaf, d.warp_agrees), (1, 1, 0));
        assert_eq!(d.by_class.get("cup -> book"), Some(&1));
        assert_eq!((s.agree.cells, s.agree.in_front), (1, 0));
    }
}
