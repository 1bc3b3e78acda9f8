//! Which planes around a box are the object's support or background (desk, floor,
//! wall), to be removed with everything behind them, and which are not (the object's
//! own faces, the tops of other things at its height).

use semcell_core::glam::DVec3;

use super::{CropWindow, DepthSegConfig, DepthView};
use crate::plane::{fit_plane, Plane};

/// Up to `max_planes` support or background planes for the box `window` inside its
/// `context`, oriented towards the camera.
///
/// Planes are fitted one after another by RANSAC on a regular subsample of the
/// context's valid pixels, each from the points the previous ones left and holding at
/// least `min_plane_frac` of them. A plane is support or background when both
/// 1. it reaches beyond the box: at least `support_ring_frac` of the valid samples of
///    the ring (the context minus the box) lie on it, since the detection box bounds
///    the object and its own faces stay inside; and
/// 2. something stands in front of it: at least `min_front_frac` of the box samples
///    still standing (not on or behind an earlier support plane) lie in front of it.
///    A plane through the object (the tilted plane RANSAC finds across a keyboard and
///    a strip of desk) or the top of another thing at the object's height has nothing
///    in front of it.
///
/// Nothing here asks which plane covers the box centre: a box twice as wide as its
/// object, centred on the desk beside it, still has the desk as support.
pub(super) fn support_planes(
    view: &DepthView,
    context: &CropWindow,
    window: &CropWindow,
    config: &DepthSegConfig,
) -> Vec<Plane> {
    let stride = sample_stride(context.area(), config.max_plane_points);
    let mut pool = Vec::new();
    let mut in_ring = Vec::new();
    for y in (context.y0..context.y0 + context.height).step_by(stride) {
        for x in (context.x0..context.x0 + context.width).step_by(stride) {
            if let Some(z) = view.z(x, y) {
                pool.push(view.point(x, y, z));
                in_ring.push(!window.contains(x, y));
            }
        }
    }
    let ring_total = in_ring.iter().filter(|&&r| r).count();
    let mut standing: Vec<DVec3> = (0..pool.len())
        .filter(|&i| !in_ring[i])
        .map(|i| pool[i])
        .collect();
    let context_points = pool.clone();
    let min_inliers = ((pool.len() as f32 * config.min_plane_frac).ceil() as usize).max(3);
    let tau = config.ransac.distance_m;
    let mut ransac = config.ransac.clone();
    let mut removed = Vec::new();
    for _ in 0..config.max_planes + 2 {
        if removed.len() >= config.max_planes || pool.len() < min_inliers {
            break;
        }
        let Some(fit) = fit_plane(&pool, &ransac) else {
            break;
        };
        if fit.inliers.len() < min_inliers {
            break;
        }
        let plane = fit.plane.oriented_towards(DVec3::ZERO);
        let on_ring = fit.inliers.iter().filter(|&&i| in_ring[i]).count();
        let front = standing
            .iter()
            .filter(|p| plane.signed_distance(**p) > tau)
            .count();
        let support = on_ring as f32 >= config.support_ring_frac * ring_total as f32
            && front as f32 >= config.min_front_frac * standing.len() as f32;
        tracing::trace!(
            inliers = fit.inliers.len(),
            on_ring,
            ring_total,
            front,
            standing = standing.len(),
            support,
            "plane around a box"
        );
        if support {
            let plane = refit_on(&plane, &context_points, tau);
            standing.retain(|p| plane.signed_distance(*p) > tau);
            removed.push(plane);
        }
        // Drop the inliers from the pool.
        let mut is_inlier = vec![false; pool.len()];
        for &i in &fit.inliers {
            is_inlier[i] = true;
        }
        drop_marked(&mut pool, &is_inlier);
        drop_marked(&mut in_ring, &is_inlier);
        ransac.seed = ransac.seed.wrapping_add(1);
    }
    removed
}

/// Removes the items whose index is marked, keeping the order of the others.
fn drop_marked<T>(items: &mut Vec<T>, marked: &[bool]) {
    let mut i = 0;
    items.retain(|_| {
        i += 1;
        !marked[i - 1]
    });
}

/// `plane` refitted by least squares on the `points` near it: from `3 tau` behind it to
/// `tau` in front. The band is asymmetric because nothing of the object lies behind
/// its support, while the object's lowest parts stand just in front of it; so the
/// refit follows the support where it bends away from the first fit (Kinect depth
/// curving towards the image corners) without climbing onto the object. Two rounds; a
/// round is kept only when it does not reduce the number of points within `tau`.
fn refit_on(plane: &Plane, points: &[DVec3], tau: f64) -> Plane {
    let within = |pl: &Plane| {
        points
            .iter()
            .filter(|p| pl.signed_distance(**p).abs() <= tau)
            .count()
    };
    let mut best = *plane;
    let mut best_count = within(&best);
    for _ in 0..2 {
        let near: Vec<DVec3> = points
            .iter()
            .copied()
            .filter(|p| (-3.0 * tau..=tau).contains(&best.signed_distance(*p)))
            .collect();
        let Some(refit) = Plane::fit_least_squares(&near) else {
            break;
        };
        let refit = refit.oriented_towards(DVec3::ZERO);
        let count = within(&refit);
        if count < best_count {
            break;
        }
        (best, best_count) = (refit, count);
    }
    best
}

/// The pixel stride that leaves at most `max_points` samples of an `area`-pixel region.
fn sample_stride(area: usize, max_points: usize) -> usize {
    ((area as f64 / max_points.max(1) as f64).sqrt().ceil() as usize).max(1)
}
