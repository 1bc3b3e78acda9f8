//! Whole-dataset operations: checks that need every image ([`check_set`]),
//! statistics ([`Stats`]), seeded splits grouped by source photo ([`split`]),
//! merging ([`merge`]) and class maps ([`map_classes`]).

use std::collections::{BTreeMap, HashMap};

use serde::Serialize;

use super::{LabelSet, Problems};

/// The largest image (in pixels) a label file may claim: masks are painted at the
/// image's size, and a claimed 100000 x 100000 image would need 10 GB.
pub const MAX_IMAGE_PIXELS: u64 = 1 << 28;

/// Problems only the whole set shows: an image file listed twice, the same object
/// (class and box) twice in one image; and images of no pixels or over
/// [`MAX_IMAGE_PIXELS`].
pub fn check_set(set: &LabelSet, problems: &mut Problems) {
    let mut first: HashMap<&std::path::Path, usize> = HashMap::new();
    for (i, image) in set.images.iter().enumerate() {
        let file = image.label_file.as_deref().unwrap_or(&image.file);
        let pixels = image.width as u64 * image.height as u64;
        if pixels == 0 || pixels > MAX_IMAGE_PIXELS {
            problems.push(
                file,
                None,
                format!(
                    "image size {}x{} is empty or over {MAX_IMAGE_PIXELS} pixels",
                    image.width, image.height
                ),
            );
        }
        if let Some(&j) = first.get(image.file.as_path()) {
            problems.push(
                file,
                None,
                format!(
                    "image {:?} is listed twice (also entry {})",
                    image.file,
                    j + 1
                ),
            );
        } else {
            first.insert(&image.file, i);
        }
        for (k, o) in image.objects.iter().enumerate() {
            if let Some(d) = image.objects[..k]
                .iter()
                .find(|p| p.class == o.class && p.bbox == o.bbox && p.region == o.region)
            {
                let what = match d.line {
                    Some(l) => format!("entry {l}"),
                    None => "an earlier object".into(),
                };
                problems.push(
                    file,
                    o.line,
                    format!("duplicate object (same class and box as {what})"),
                );
            }
        }
    }
}

/// A dataset's numbers: per class instances and images, sizes, masks.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Stats {
    /// Images.
    pub images: usize,
    /// Images without objects.
    pub empty_images: usize,
    /// Objects (ignore regions not counted).
    pub objects: usize,
    /// Objects with a mask.
    pub with_mask: usize,
    /// Ignore regions.
    pub ignore_regions: usize,
    /// Distinct source photos.
    pub sources: usize,
    /// Images per split (`none` for images without one).
    pub splits: BTreeMap<String, usize>,
    /// Per class, in class order.
    pub classes: Vec<ClassStats>,
    /// Image sizes `WxH` and how many images have each.
    pub image_sizes: BTreeMap<String, usize>,
}

/// One class's numbers.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ClassStats {
    /// Class name.
    pub name: String,
    /// Instances.
    pub instances: usize,
    /// Images with at least one instance.
    pub images: usize,
    /// Median box width and height in pixels (0 when none).
    pub median_box_px: [f64; 2],
}

impl Stats {
    /// The numbers of `set`.
    pub fn of(set: &LabelSet) -> Stats {
        let n = set.classes.len();
        let mut instances = vec![0usize; n];
        let mut images = vec![0usize; n];
        let mut sizes: Vec<(Vec<f64>, Vec<f64>)> = vec![(Vec::new(), Vec::new()); n];
        let mut stats = Stats {
            images: set.images.len(),
            empty_images: 0,
            objects: 0,
            with_mask: 0,
            ignore_regions: 0,
            sources: 0,
            splits: BTreeMap::new(),
            classes: Vec::new(),
            image_sizes: BTreeMap::new(),
        };
        let mut sources: Vec<&str> = Vec::new();
        for image in &set.images {
            sources.push(&image.source);
            *stats
                .splits
                .entry(image.split.clone().unwrap_or_else(|| "none".into()))
                .or_default() += 1;
            *stats
                .image_sizes
                .entry(format!("{}x{}", image.width, image.height))
                .or_default() += 1;
            let mut seen = vec![false; n];
            let mut any = false;
            for o in &image.objects {
                let Some(c) = o.class else {
                    stats.ignore_regions += 1;
                    continue;
                };
                any = true;
                stats.objects += 1;
                stats.with_mask += o.region.is_some() as usize;
                instances[c] += 1;
                seen[c] = true;
                sizes[c].0.push(o.bbox[2] - o.bbox[0]);
                sizes[c].1.push(o.bbox[3] - o.bbox[1]);
            }
            stats.empty_images += !any as usize;
            for (c, s) in seen.iter().enumerate() {
                images[c] += *s as usize;
            }
        }
        sources.sort_unstable();
        sources.dedup();
        stats.sources = sources.len();
        stats.classes = set
            .classes
            .iter()
            .enumerate()
            .map(|(c, name)| ClassStats {
                name: name.clone(),
                instances: instances[c],
                images: images[c],
                median_box_px: [median(&mut sizes[c].0), median(&mut sizes[c].1)],
            })
            .collect();
        stats
    }
}

/// The median (mean of the middle two for an even count), 0 for none.
fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if !v.len().is_multiple_of(2) {
        v[m]
    } else {
        (v[m - 1] + v[m]) / 2.0
    }
}

impl std::fmt::Display for Stats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "images {} ({} without objects), source photos {}, objects {} ({} with masks), ignore regions {}", self.images, self.empty_images, self.sources, self.objects, self.with_mask, self.ignore_regions)?;
        let splits: Vec<String> = self
            .splits
            .iter()
            .map(|(k, v)| format!("{k} {v}"))
            .collect();
        writeln!(f, "splits: {}", splits.join(", "))?;
        let sizes: Vec<String> = self
            .image_sizes
            .iter()
            .map(|(k, v)| format!("{k} ({v})"))
            .collect();
        writeln!(f, "image sizes: {}", sizes.join(", "))?;
        writeln!(
            f,
            "{:<4} {:<24} {:>9} {:>7} {:>16}",
            "id", "class", "instances", "images", "median box px"
        )?;
        for (i, c) in self.classes.iter().enumerate() {
            writeln!(
                f,
                "{i:<4} {:<24} {:>9} {:>7} {:>7.1} x {:>6.1}",
                c.name, c.instances, c.images, c.median_box_px[0], c.median_box_px[1]
            )?;
        }
        Ok(())
    }
}

/// Splits `set` into named parts with the given weights (`[("train", 0.8), ("valid",
/// 0.2)]`), seeded: source photos ([`super::LabelledImage::source`]) are shuffled with
/// SplitMix64 and each goes whole to the part furthest below its share of images, so
/// augmented copies of one photo never straddle parts. Each image's `split` is set.
pub fn split(set: &LabelSet, parts: &[(String, f64)], seed: u64) -> Vec<LabelSet> {
    let mut groups: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
    for (i, image) in set.images.iter().enumerate() {
        groups.entry(image.source.as_str()).or_default().push(i);
    }
    let mut groups: Vec<Vec<usize>> = groups.into_values().collect();
    semcell_core::rng::SplitMix64::new(seed).shuffle(&mut groups);
    let total: f64 = parts.iter().map(|(_, w)| w).sum();
    let mut out: Vec<LabelSet> = parts
        .iter()
        .map(|_| LabelSet::new(set.classes.clone()))
        .collect();
    let mut placed = 0usize;
    for group in groups {
        // The part whose count is furthest below its target after this group.
        let after = placed + group.len();
        let pick = (0..parts.len())
            .max_by(|&a, &b| {
                let need =
                    |p: usize| parts[p].1 / total * after as f64 - out[p].images.len() as f64;
                need(a).total_cmp(&need(b)).then(b.cmp(&a))
            })
            .unwrap_or(0);
        for i in group {
            let mut image = set.images[i].clone();
            image.split = Some(parts[pick].0.clone());
            out[pick].images.push(image);
        }
        placed = after;
    }
    out
}

/// The union of `sets`: classes joined by name (in order of first appearance), images
/// appended with their objects' classes renumbered.
pub fn merge(sets: &[LabelSet]) -> LabelSet {
    let mut out = LabelSet::default();
    for set in sets {
        let map: Vec<usize> = set.classes.iter().map(|c| out.class_index(c)).collect();
        for image in &set.images {
            let mut image = image.clone();
            for o in &mut image.objects {
                o.class = o.class.map(|c| map[c]);
            }
            out.images.push(image);
        }
    }
    out
}

/// Renames, merges and drops classes: `map` sends an old name to a new one (an
/// existing name merges the two classes) or to `None` (its objects are dropped).
/// Unmapped classes keep their names; the class list keeps the order of first
/// appearance of the new names. Returns an error naming a mapped class that the set
/// does not have.
pub fn map_classes(set: &LabelSet, map: &[(String, Option<String>)]) -> Result<LabelSet, String> {
    for (old, _) in map {
        if !set.classes.contains(old) {
            return Err(format!(
                "no class {old:?} to map (classes: {})",
                set.classes.join(", ")
            ));
        }
    }
    let mut out = LabelSet::default();
    let new_index: Vec<Option<usize>> = set
        .classes
        .iter()
        .map(|c| match map.iter().find(|(old, _)| old == c) {
            Some((_, None)) => None,
            Some((_, Some(new))) => Some(out.class_index(new)),
            None => Some(out.class_index(c)),
        })
        .collect();
    for image in &set.images {
        let mut image = image.clone();
        image.objects.retain_mut(|o| match o.class {
            None => true,
            Some(c) => match new_index[c] {
                Some(n) => {
                    o.class = Some(n);
                    true
                }
                None => false,
            },
        });
        out.images.push(image);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::labels::{LabelObject, LabelledImage};

    fn set() -> LabelSet {
        let mut s = LabelSet::new(vec!["a".into(), "b".into(), "c".into()]);
        for (i, name) in [
            "p1.rf.x.jpg",
            "p1.rf.y.jpg",
            "p2.jpg",
            "p3.rf.z.jpg",
            "p4.jpg",
        ]
        .iter()
        .enumerate()
        {
            let mut image = LabelledImage::new(*name, 10, 10);
            image.objects.push(LabelObject::with_box(
                i % 3,
                [0.0, 0.0, 2.0 + i as f64, 4.0],
            ));
            s.images.push(image);
        }
        s
    }

    #[test]
    fn split_keeps_augmented_copies_together_and_is_seeded() {
        let s = set();
        let parts = [("train".to_string(), 0.6), ("valid".to_string(), 0.4)];
        let a = split(&s, &parts, 7);
        assert_eq!(a, split(&s, &parts, 7), "same seed, same split");
        assert_eq!(a[0].images.len() + a[1].images.len(), 5);
        for part in &a {
            let p1 = part.images.iter().filter(|i| i.source == "p1").count();
            assert!(p1 == 0 || p1 == 2, "p1's copies straddle the split");
        }
        let any_different = (0..20).any(|seed| split(&s, &parts, seed)[0].images != a[0].images);
        assert!(any_different, "the seed changes the split");
    }

    #[test]
    fn map_merges_renames_and_drops() {
        let s = set();
        let map = [
            ("a".to_string(), Some("c".to_string())),
            ("b".to_string(), None),
        ];
        let m = map_classes(&s, &map).unwrap();
        assert_eq!(m.classes, ["c"]);
        let classes: Vec<_> = m.images.iter().map(|i| i.objects.len()).collect();
        assert_eq!(classes, [1, 0, 1, 1, 0]);
        assert!(map_classes(&s, &[("z".into(), None)])
            .unwrap_err()
            .contains("\"z\""));
        let merged = merge(&[s.clone(), m]);
        assert_eq!(merged.classes, ["a", "b", "c"]);
        assert_eq!(merged.images[5].objects[0].class, Some(2));
        let stats = Stats::of(&s);
        assert_eq!(
            (stats.objects, stats.sources, stats.classes[0].instances),
            (5, 4, 2)
        );
        assert_eq!(stats.classes[0].median_box_px, [3.5, 4.0]);
    }
}
