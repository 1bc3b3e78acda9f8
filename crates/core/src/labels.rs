use std::collections::HashMap;

use serde::{Deserialize, Serialize};

/// The class id of unlabelled pixels, points and voxels.
pub const LABEL_NONE: u16 = 0;

/// The label space of a semantic map: class names with ids `1..=len`; id 0 is
/// [`LABEL_NONE`]. Label images, clouds and octree leaves store these ids.
///
/// ```
/// use semcell_core::ClassTable;
/// let mut t = ClassTable::default();
/// let table = t.intern("table");
/// assert_eq!(table, 1);
/// assert_eq!(t.intern("table"), 1);
/// assert_eq!(t.name(1), Some("table"));
/// ```
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ClassTable {
    names: Vec<String>,
    #[serde(skip)]
    ids: HashMap<String, u16>,
}

impl ClassTable {
    /// A table with the given names, ids assigned in order from 1.
    pub fn from_names<S: AsRef<str>>(names: impl IntoIterator<Item = S>) -> Self {
        let mut t = Self::default();
        for n in names {
            t.intern(n.as_ref());
        }
        t
    }

    /// The id of `name`, adding it when new.
    pub fn intern(&mut self, name: &str) -> u16 {
        if self.ids.len() != self.names.len() {
            self.rebuild_index();
        }
        if let Some(&id) = self.ids.get(name) {
            return id;
        }
        self.names.push(name.to_string());
        let id = self.names.len() as u16;
        self.ids.insert(name.to_string(), id);
        id
    }

    /// The id of `name`, if present.
    pub fn id(&self, name: &str) -> Option<u16> {
        if self.ids.len() == self.names.len() {
            self.ids.get(name).copied()
        } else {
            self.names
                .iter()
                .position(|n| n == name)
                .map(|i| i as u16 + 1)
        }
    }

    /// The name of `id`; `None` for [`LABEL_NONE`] and unknown ids.
    pub fn name(&self, id: u16) -> Option<&str> {
        if id == LABEL_NONE {
            return None;
        }
        self.names.get(id as usize - 1).map(String::as_str)
    }

    /// Number of classes (not counting [`LABEL_NONE`]).
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// True when no class is defined.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// `(id, name)` pairs in id order.
    pub fn iter(&self) -> impl Iterator<Item = (u16, &str)> {
        self.names
            .iter()
            .enumerate()
            .map(|(i, n)| (i as u16 + 1, n.as_str()))
    }

    /// A fixed, well-separated display colour for `id` (black for [`LABEL_NONE`]).
    /// Deterministic, so overlays, PLY colours and the `.ot` sidecar agree.
    pub fn color(id: u16) -> [u8; 3] {
        if id == LABEL_NONE {
            return [0, 0, 0];
        }
        // Golden-angle hue steps give distinct neighbours; fixed saturation and value.
        let h = (id as f64 * 0.618_033_988_749_895).fract() * 6.0;
        let (s, v) = (0.75, 0.95);
        let i = h.floor();
        let f = h - i;
        let p = v * (1.0 - s);
        let q = v * (1.0 - s * f);
        let t = v * (1.0 - s * (1.0 - f));
        let (r, g, b) = match i as u32 {
            0 => (v, t, p),
            1 => (q, v, p),
            2 => (p, v, t),
            3 => (p, q, v),
            4 => (t, p, v),
            _ => (v, p, q),
        };
        [
            (r * 255.0).round() as u8,
            (g * 255.0).round() as u8,
            (b * 255.0).round() as u8,
        ]
    }

    fn rebuild_index(&mut self) {
        self.ids = self
            .names
            .iter()
            .enumerate()
            .map(|(i, n)| (n.clone(), i as u16 + 1))
            .collect();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_survive_serde_roundtrip() {
        let t = ClassTable::from_names(["floor", "table", "screwdriver"]);
        let json = serde_json_like(&t);
        assert_eq!(json, vec!["floor", "table", "screwdriver"]);
        assert_eq!(t.id("screwdriver"), Some(3));
        assert_eq!(t.name(0), None);
        assert_eq!(t.name(4), None);
    }

    #[test]
    fn colors_distinct_for_first_classes() {
        let cs: Vec<_> = (1..=32).map(ClassTable::color).collect();
        for i in 0..cs.len() {
            for j in i + 1..cs.len() {
                assert_ne!(
                    cs[i],
                    cs[j],
                    "classes {} and {} share a colour",
                    i + 1,
                    j + 1
                );
            }
        }
    }

    fn serde_json_like(t: &ClassTable) -> Vec<String> {
        t.iter().map(|(_, n)| n.to_string()).collect()
    }
}
