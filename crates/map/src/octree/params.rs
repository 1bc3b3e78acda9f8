//! The occupancy sensor model: hit/miss probabilities, clamping and the occupancy
//! threshold, stored as single-precision log-odds exactly as OctoMap stores them.

use serde::{Deserialize, Serialize};

/// Log-odds of a probability, `ln(p / (1 - p))`, rounded to `f32` (OctoMap
/// `logodds(double)` returns `(float) log(p / (1 - p))`).
#[inline]
pub fn logodds(probability: f64) -> f32 {
    (probability / (1.0 - probability)).ln() as f32
}

/// Probability of a log-odds value, `1 - 1 / (1 + exp(l))` (OctoMap `probability`).
#[inline]
pub fn probability(log_odds: f32) -> f64 {
    1.0 - 1.0 / (1.0 + (log_odds as f64).exp())
}

/// Occupancy parameters as probabilities. The defaults are OctoMap's:
/// hit 0.7, miss 0.4, clamping 0.1192 / 0.971 (log-odds -2.00003 / 3.51103), threshold
/// 0.5.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OccupancyConfig {
    /// Probability that a cell holding a measured end point is occupied.
    pub prob_hit: f64,
    /// Probability that a cell traversed by a ray is occupied.
    pub prob_miss: f64,
    /// Lower clamping bound.
    pub clamping_min: f64,
    /// Upper clamping bound.
    pub clamping_max: f64,
    /// Cells at or above this probability are occupied.
    pub occupancy_threshold: f64,
}

impl Default for OccupancyConfig {
    fn default() -> Self {
        Self {
            prob_hit: 0.7,
            prob_miss: 0.4,
            clamping_min: 0.1192,
            clamping_max: 0.971,
            occupancy_threshold: 0.5,
        }
    }
}

impl OccupancyConfig {
    /// Checks that the probabilities are in (0, 1), a hit raises and a miss lowers the
    /// log-odds, and `clamping_min < occupancy_threshold < clamping_max`.
    pub fn validate(&self) -> Result<(), String> {
        let all = [
            ("prob_hit", self.prob_hit),
            ("prob_miss", self.prob_miss),
            ("clamping_min", self.clamping_min),
            ("clamping_max", self.clamping_max),
            ("occupancy_threshold", self.occupancy_threshold),
        ];
        for (name, p) in all {
            if !(p > 0.0 && p < 1.0) {
                return Err(format!("{name} = {p} is not a probability in (0, 1)"));
            }
        }
        if self.prob_hit <= 0.5 || self.prob_miss >= 0.5 {
            return Err(format!(
                "prob_hit must be > 0.5 and prob_miss < 0.5, got {} and {}",
                self.prob_hit, self.prob_miss
            ));
        }
        if !(self.clamping_min < self.occupancy_threshold
            && self.occupancy_threshold < self.clamping_max)
        {
            return Err(format!(
                "need clamping_min < occupancy_threshold < clamping_max, got {} {} {}",
                self.clamping_min, self.occupancy_threshold, self.clamping_max
            ));
        }
        Ok(())
    }

    /// The same parameters as log-odds.
    pub fn log_odds(&self) -> OccupancyParams {
        OccupancyParams {
            hit: logodds(self.prob_hit),
            miss: logodds(self.prob_miss),
            clamp_min: logodds(self.clamping_min),
            clamp_max: logodds(self.clamping_max),
            occupied: logodds(self.occupancy_threshold),
        }
    }
}

/// The occupancy parameters in log-odds, as the tree uses them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OccupancyParams {
    /// Log-odds added for a hit (0.8473 by default).
    pub hit: f32,
    /// Log-odds added for a miss (-0.4055 by default).
    pub miss: f32,
    /// Lower clamping bound (-2.00003 by default).
    pub clamp_min: f32,
    /// Upper clamping bound (3.51103 by default).
    pub clamp_max: f32,
    /// Occupancy threshold (0 by default): occupied when `log_odds >= occupied`.
    pub occupied: f32,
}

impl Default for OccupancyParams {
    fn default() -> Self {
        OccupancyConfig::default().log_odds()
    }
}

impl OccupancyParams {
    /// OctoMap `updateNodeLogOdds`: add in `f32`, then clamp.
    #[inline]
    pub fn apply(&self, log_odds: f32, update: f32) -> f32 {
        let v = log_odds + update;
        if v < self.clamp_min {
            self.clamp_min
        } else if v > self.clamp_max {
            self.clamp_max
        } else {
            v
        }
    }

    /// OctoMap's early abort in `updateNode`: a cell already clamped in the direction
    /// of the update does not change.
    #[inline]
    pub fn is_saturated(&self, log_odds: f32, update: f32) -> bool {
        (update >= 0.0 && log_odds >= self.clamp_max)
            || (update <= 0.0 && log_odds <= self.clamp_min)
    }

    /// OctoMap `isNodeOccupied`: `log_odds >= threshold`.
    #[inline]
    pub fn is_occupied(&self, log_odds: f32) -> bool {
        log_odds >= self.occupied
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_octomaps_log_odds() {
        let p = OccupancyParams::default();
        // Exact: the same f64 log rounded to f32 as OctoMap's logodds().
        assert_eq!(p.hit, (0.7f64 / 0.3).ln() as f32);
        assert_eq!(p.miss, (0.4f64 / 0.6).ln() as f32);
        // Exact: the values pyoctomap 1.10 reports for getClampingThresMin/MaxLog
        // (OctoMap's comments round them to -2 and 3.5).
        assert_eq!(p.clamp_min as f64, -2.000_027_894_973_755);
        assert_eq!(p.clamp_max as f64, 3.511_030_673_980_713);
        assert_eq!(p.occupied, 0.0);
        assert!(OccupancyConfig::default().validate().is_ok());
    }

    #[test]
    fn apply_clamps_and_saturation_stops_updates() {
        let p = OccupancyParams::default();
        let mut l = 0.0;
        for _ in 0..10 {
            l = p.apply(l, p.hit);
        }
        assert_eq!(l, p.clamp_max);
        assert!(p.is_saturated(l, p.hit));
        assert!(!p.is_saturated(l, p.miss));
        for _ in 0..20 {
            l = p.apply(l, p.miss);
        }
        assert_eq!(l, p.clamp_min);
        assert!(p.is_saturated(l, p.miss));
        // Tolerance 1e-7: the log-odds is rounded to f32 (relative 6e-8), which moves the
        // probability by about 1e-8.
        assert!((probability(logodds(0.7)) - 0.7).abs() < 1e-7);
        let bad = OccupancyConfig {
            prob_hit: 0.4,
            ..Default::default()
        };
        assert!(bad.validate().is_err());
    }
}
