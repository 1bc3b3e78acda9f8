//! Point queries: what the map says about the cell containing a point.

use semcell_core::glam::DVec3;

use super::params::probability;
use super::payload::Payload;
use super::tree::Octree;

/// The map's answer for one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CellState {
    /// No node covers the point: never observed (or outside the tree's range).
    Unknown,
    /// Observed, occupancy probability below the threshold.
    Free {
        /// Occupancy probability.
        probability: f64,
    },
    /// Observed, occupancy probability at or above the threshold.
    Occupied {
        /// Occupancy probability.
        probability: f64,
    },
}

impl CellState {
    /// True for [`CellState::Occupied`].
    pub fn is_occupied(&self) -> bool {
        matches!(self, CellState::Occupied { .. })
    }

    /// True for [`CellState::Free`].
    pub fn is_free(&self) -> bool {
        matches!(self, CellState::Free { .. })
    }

    /// True for [`CellState::Unknown`].
    pub fn is_unknown(&self) -> bool {
        matches!(self, CellState::Unknown)
    }

    /// A short name: `occupied`, `free` or `unknown`.
    pub fn name(&self) -> &'static str {
        match self {
            CellState::Unknown => "unknown",
            CellState::Free { .. } => "free",
            CellState::Occupied { .. } => "occupied",
        }
    }
}

impl<P: Payload> Octree<P> {
    /// The leaf containing `p` (metres, map frame) and its depth, `None` in unknown
    /// space or outside the tree (OctoMap `search(x, y, z)`, double-precision keys).
    pub fn search(&self, p: DVec3) -> Option<(&P, u8)> {
        let key = self.coder().key_checked(p.to_array())?;
        self.search_key(key)
    }

    /// Occupancy log-odds of the leaf containing `p`, `None` in unknown space.
    pub fn log_odds_at(&self, p: DVec3) -> Option<f32> {
        self.search(p).map(|(n, _)| n.log_odds())
    }

    /// Occupied / free / unknown at `p`, with the probability (OctoMap
    /// `isNodeOccupied`: occupied when `log_odds >= logodds(threshold)`).
    pub fn state_at(&self, p: DVec3) -> CellState {
        match self.log_odds_at(p) {
            None => CellState::Unknown,
            Some(l) if self.params().is_occupied(l) => CellState::Occupied {
                probability: probability(l),
            },
            Some(l) => CellState::Free {
                probability: probability(l),
            },
        }
    }
}
