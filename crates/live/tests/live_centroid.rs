//! The instance centroid (Eq. L.4, `semcell_live::Instance::update_geometry`) on a
//! synthetic tool with exact truth.

use semcell_core::glam::DVec3;
use semcell_live::{Instance, LeafPoints};
use semcell_map::fusion::{FusedHit, FusedOctree};
use semcell_map::octree::Hit;

const RES: f64 = 0.02;
const TABLE: u16 = 1;
const TOOL: u16 = 2;

/// An axis-aligned box, world frame.
#[derive(Clone, Copy)]
struct Solid {
    min: DVec3,
    max: DVec3,
}

impl Solid {
    fn volume(&self) -> f64 {
        (self.max - self.min).element_product()
    }

    fn contains_strictly(&self, p: DVec3) -> bool {
        p.cmpgt(self.min).all() && p.cmplt(self.max).all()
    }

    /// Points on a 1 mm grid over its top and its four sides (a camera above the
    /// support never sees the bottom), edges included.
    fn visible_surface(&self) -> Vec<DVec3> {
        let step = 0.001;
        let n = ((self.max - self.min) / step).round().as_ivec3();
        let at = |i: i32, k: i32, axis: usize| -> f64 {
            let f = f64::from(i) / f64::from(k.max(1));
            self.min[axis] + f * (self.max[axis] - self.min[axis])
        };
        let mut out = Vec::new();
        for i in 0..=n.x {
            for j in 0..=n.y {
                for k in 0..=n.z {
                    let on_side = i == 0 || i == n.x || j == 0 || j == n.y;
                    if on_side || k == n.z {
                        out.push(DVec3::new(at(i, n.x, 0), at(j, n.y, 1), at(k, n.z, 2)));
                    }
                }
            }
        }
        out
    }
}

/// A screwdriver as seed 1 has it, in boxes: a 28 mm handle and a 7 mm blade, each
/// 10 cm long, end to end along x, the blade on the handle's axis (raised 10.5 mm
/// above the support), resting on a table top at z = `support` inside a leaf.
fn screwdriver(support: f64) -> [Solid; 2] {
    let at = DVec3::new(0.503, 0.307, support);
    [
        Solid {
            min: at + DVec3::new(-0.1, -0.014, 0.0),
            max: at + DVec3::new(0.0, 0.014, 0.028),
        },
        Solid {
            min: at + DVec3::new(0.0, -0.0035, 0.0105),
            max: at + DVec3::new(0.1, 0.0035, 0.0175),
        },
    ]
}

/// Eq. L.4 on a thin blade beside a thick handle, with exact truth: the tool's
/// visible surface (top and sides, 1 mm grid) as the observed points, its cells in a
/// fused map with the tool's class but the leaf straddling the support, which takes
/// the table's class (as the fused map gives it: more of the table's points fall in
/// it); the instance's centroid against the solids' volume centroid. Regression: with
/// every column it touches counted full, up to its highest cell centre (the rule
/// before Eq. L.4), the blade pulled the centroid 25.3 mm (1.27 leaves) towards it,
/// as it did seed 1's screwdriver (1.22 leaves).
#[test]
fn a_thin_blade_weighs_what_it_fills() {
    let support = 0.011;
    let solids = screwdriver(support);
    let volume: f64 = solids.iter().map(Solid::volume).sum();
    let truth = solids
        .iter()
        .map(|s| (s.min + s.max) * 0.5 * s.volume())
        .sum::<DVec3>()
        / volume;

    let mut tree = FusedOctree::new(RES).unwrap();
    let coder = *tree.coder();
    let mut cells = Vec::new();
    let mut hits = Vec::new();
    for (a, s) in solids.iter().enumerate() {
        for p in s.visible_surface() {
            if solids[1 - a].contains_strictly(p) {
                continue;
            }
            let key = coder.key_checked(p.to_array()).unwrap();
            cells.push(LeafPoints::from_point(key.morton(), p));
            let mut hit = FusedHit::default();
            let below_leaf_top = coder.center(key)[2] < support + 0.5 * RES;
            hit.add_point(None, Some(if below_leaf_top { TABLE } else { TOOL }));
            hits.push((key, hit));
        }
    }
    tree.apply_scan(&[], &hits);
    let mut inst = Instance::new(1, "screwdriver", 0, None);
    inst.add_leaves(&cells);
    inst.update_geometry(&tree, &[TOOL]);

    let core = inst.core_leaves.len();
    assert!(
        core >= 15 && core < inst.leaves.len(),
        "core {core} of {} cells: the straddling leaves are the table's",
        inst.leaves.len()
    );
    let error = (inst.centroid_world - truth).length();
    // Tolerance: 0.75 leaf, under the 1 leaf. Eq. L.4 is not exact here: the
    // support is found exactly (the sides are seen down to it), but the raised blade's
    // slabs are filled down to it (1.75 cm high for a 0.7 cm blade) and the column that
    // holds the joint (3 mm of handle, 17 mm of blade) is one 2 x 2 cm box up to the
    // handle's top: measured 11.5 mm (0.57 leaf) towards the blade. The rule before
    // Eq. L.4 gave 25.3 mm (1.27 leaves; seed 1's screwdriver 1.22).
    assert!(
        error <= 0.75 * RES,
        "centroid {:?} vs truth {truth:?}: {:.1} mm off",
        inst.centroid_world,
        1000.0 * error
    );
}
