use glam::DVec3;

use crate::Aabb;

/// A point cloud with optional per-point colours and labels.
///
/// Invariant: `colors` and `labels` are either empty or as long as `positions`.
///
/// # Units
/// Positions in metres (double precision, as Open3D stores them), in the frame the
/// producer states (camera frame for a single view, world frame for posed data).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PointCloud {
    /// Point positions, metres.
    pub positions: Vec<DVec3>,
    /// 8-bit RGB colour per point, or empty.
    pub colors: Vec<[u8; 3]>,
    /// Class id per point ([`crate::LABEL_NONE`] = unlabelled), or empty.
    pub labels: Vec<u16>,
}

impl PointCloud {
    /// An empty cloud with room for `n` points.
    pub fn with_capacity(n: usize, colors: bool, labels: bool) -> Self {
        Self {
            positions: Vec::with_capacity(n),
            colors: if colors {
                Vec::with_capacity(n)
            } else {
                Vec::new()
            },
            labels: if labels {
                Vec::with_capacity(n)
            } else {
                Vec::new()
            },
        }
    }

    /// Number of points.
    #[inline]
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// True for a cloud without points.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// True when every point has a colour.
    pub fn has_colors(&self) -> bool {
        !self.positions.is_empty() && self.colors.len() == self.positions.len()
    }

    /// True when every point has a label.
    pub fn has_labels(&self) -> bool {
        !self.positions.is_empty() && self.labels.len() == self.positions.len()
    }

    /// Checks the length invariant; returns a description of the violation.
    pub fn check(&self) -> Result<(), String> {
        let n = self.positions.len();
        if !self.colors.is_empty() && self.colors.len() != n {
            return Err(format!("{} colours for {n} points", self.colors.len()));
        }
        if !self.labels.is_empty() && self.labels.len() != n {
            return Err(format!("{} labels for {n} points", self.labels.len()));
        }
        Ok(())
    }

    /// Bounding box of the positions.
    pub fn bounds(&self) -> Aabb {
        Aabb::from_points(self.positions.iter().copied())
    }

    /// Mean position, `None` when empty.
    pub fn centroid(&self) -> Option<DVec3> {
        if self.positions.is_empty() {
            return None;
        }
        let sum: DVec3 = self.positions.iter().copied().sum();
        Some(sum / self.positions.len() as f64)
    }

    /// Applies `target_from_source` to every position (in place).
    pub fn transform(&mut self, target_from_source: &crate::Pose) {
        if target_from_source.is_identity() {
            return;
        }
        for p in &mut self.positions {
            *p = target_from_source.transform_point(*p);
        }
    }

    /// Appends all points of `other`; colours/labels are kept only if both have them.
    pub fn extend(&mut self, other: &PointCloud) {
        let keep_colors = (self.is_empty() || self.has_colors()) && other.has_colors();
        let keep_labels = (self.is_empty() || self.has_labels()) && other.has_labels();
        self.positions.extend_from_slice(&other.positions);
        if keep_colors {
            self.colors.extend_from_slice(&other.colors);
        } else {
            self.colors.clear();
        }
        if keep_labels {
            self.labels.extend_from_slice(&other.labels);
        } else {
            self.labels.clear();
        }
    }

    /// The points whose label is `label`, as a new cloud.
    pub fn select_label(&self, label: u16) -> PointCloud {
        let mut out = PointCloud::default();
        if !self.has_labels() {
            return out;
        }
        for i in 0..self.len() {
            if self.labels[i] == label {
                out.positions.push(self.positions[i]);
                if self.has_colors() {
                    out.colors.push(self.colors[i]);
                }
                out.labels.push(label);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extend_drops_missing_attributes() {
        let mut a = PointCloud {
            positions: vec![DVec3::ZERO],
            colors: vec![[1, 2, 3]],
            labels: vec![4],
        };
        let b = PointCloud {
            positions: vec![DVec3::ONE],
            colors: vec![[5, 6, 7]],
            labels: vec![],
        };
        a.extend(&b);
        assert_eq!(a.len(), 2);
        assert!(a.has_colors());
        assert!(!a.has_labels());
        assert!(a.check().is_ok());
        assert_eq!(a.centroid(), Some(DVec3::splat(0.5)));
    }
}
