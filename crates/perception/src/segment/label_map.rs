//! Which segmenter class a detector label reads: COCO detector names to VOC segmenter
//! names ("dining table" -> "diningtable", "tv" -> "tvmonitor", ...).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// A map from detector label to segmenter label.
///
/// Lookup ([`LabelMap::resolve`]) tries the mapped name, then the detector's own name,
/// and compares names loosely (lower case, letters and digits only), so "tv/monitor",
/// "tvmonitor" and "TV monitor" are the same class and label files that differ only in
/// spelling still match. The segmenter's class 0 ("background") is never a target.
///
/// ```
/// use semcell_perception::segment::LabelMap;
/// let voc = ["background", "chair", "diningtable", "sofa", "tv"].map(String::from);
/// let map = LabelMap::default();
/// assert_eq!(map.resolve("dining table", &voc), Some(2));
/// assert_eq!(map.resolve("couch", &voc), Some(3));
/// assert_eq!(map.resolve("tv", &voc), Some(4));
/// assert_eq!(map.resolve("cup", &voc), None);
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct LabelMap {
    entries: BTreeMap<String, String>,
}

impl Default for LabelMap {
    /// [`LabelMap::coco_to_voc`].
    fn default() -> Self {
        Self::coco_to_voc()
    }
}

impl LabelMap {
    /// No renames: detector and segmenter names must agree (loosely).
    pub fn identity() -> Self {
        Self {
            entries: BTreeMap::new(),
        }
    }

    /// COCO-80 names to the PASCAL VOC 2012 names where they differ.
    pub fn coco_to_voc() -> Self {
        Self::from_pairs([
            ("airplane", "aeroplane"),
            ("couch", "sofa"),
            ("dining table", "diningtable"),
            ("motorcycle", "motorbike"),
            ("potted plant", "pottedplant"),
            ("tv", "tvmonitor"),
        ])
    }

    /// A map from `(detector, segmenter)` name pairs.
    pub fn from_pairs<'a>(pairs: impl IntoIterator<Item = (&'a str, &'a str)>) -> Self {
        Self {
            entries: pairs
                .into_iter()
                .map(|(d, s)| (d.to_string(), s.to_string()))
                .collect(),
        }
    }

    /// Adds or replaces one entry.
    pub fn insert(&mut self, detector: &str, segmenter: &str) {
        self.entries
            .insert(detector.to_string(), segmenter.to_string());
    }

    /// The segmenter name `detector` maps to (itself when not in the map).
    pub fn get<'a>(&'a self, detector: &'a str) -> &'a str {
        self.entries.get(detector).map_or(detector, String::as_str)
    }

    /// `(detector, segmenter)` entries in name order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &str)> {
        self.entries.iter().map(|(d, s)| (d.as_str(), s.as_str()))
    }

    /// The index into `segmenter_labels` of the class `detector` reads: the mapped
    /// name, else the detector name itself; `None` when the segmenter does not know the
    /// class (or it would be index 0, the background).
    pub fn resolve(&self, detector: &str, segmenter_labels: &[String]) -> Option<usize> {
        let find = |name: &str| {
            let key = loose(name);
            segmenter_labels
                .iter()
                .position(|l| loose(l) == key)
                .filter(|&i| i > 0)
        };
        find(self.get(detector)).or_else(|| find(detector))
    }
}

/// Lower case, letters and digits only.
fn loose(name: &str) -> String {
    name.chars()
        .filter(|c| c.is_alphanumeric())
        .flat_map(char::to_lowercase)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 21 VOC names as ../shared/models/deeplabv3-mnv2-voc/voc_labels.txt spells
    /// them (its last class is "tv", not VOC's "tvmonitor").
    fn voc() -> Vec<String> {
        "background aeroplane bicycle bird boat bottle bus car cat chair cow diningtable \
         dog horse motorbike person pottedplant sheep sofa train tv"
            .split_whitespace()
            .map(str::to_string)
            .collect()
    }

    #[test]
    fn coco_names_reach_voc_classes() {
        let voc = voc();
        let map = LabelMap::default();
        let idx = |d: &str| map.resolve(d, &voc).map(|i| voc[i].as_str());
        assert_eq!(idx("airplane"), Some("aeroplane"));
        assert_eq!(idx("motorcycle"), Some("motorbike"));
        assert_eq!(idx("potted plant"), Some("pottedplant"));
        assert_eq!(idx("person"), Some("person"));
        assert_eq!(idx("chair"), Some("chair"));
        assert_eq!(idx("tv"), Some("tv"));
        for unknown in [
            "cup",
            "laptop",
            "keyboard",
            "mouse",
            "scissors",
            "background",
        ] {
            assert_eq!(idx(unknown), None, "{unknown}");
        }
    }

    #[test]
    fn loose_matching_and_identity() {
        let labels = vec!["bg".to_string(), "tv/monitor".to_string()];
        assert_eq!(LabelMap::default().resolve("tv", &labels), Some(1));
        assert_eq!(LabelMap::identity().resolve("TV Monitor", &labels), Some(1));
        assert_eq!(LabelMap::identity().resolve("bg", &labels), None);
        let mut m = LabelMap::identity();
        m.insert("screen", "tvmonitor");
        assert_eq!(m.resolve("screen", &labels), Some(1));
        assert_eq!(m.get("other"), "other");
    }
}
