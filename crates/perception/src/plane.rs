//! Plane fitting over 3D points: RANSAC with a least-squares refit, and sequential
//! extraction of several planes.
//!
//! Used by depth-based box segmentation (remove the support under an object) and by the
//! offline survey (find work surfaces). The API is over plain `&[DVec3]`, so it works
//! on any cloud, in any frame.
//!
//! ```
//! use semcell_core::glam::DVec3;
//! use semcell_perception::plane::{fit_plane, RansacConfig};
//! // A 1 m x 1 m floor at z = 2 plus two outliers.
//! let mut points: Vec<DVec3> = (0..100)
//!     .map(|i| DVec3::new((i % 10) as f64 * 0.1, (i / 10) as f64 * 0.1, 2.0))
//!     .collect();
//! points.push(DVec3::new(0.5, 0.5, 1.0));
//! points.push(DVec3::new(0.2, 0.7, 1.5));
//! let fit = fit_plane(&points, &RansacConfig::default()).unwrap();
//! assert_eq!(fit.inliers.len(), 100);
//! assert!((fit.plane.normal.z.abs() - 1.0).abs() < 1e-9);
//! assert!(fit.plane.signed_distance(DVec3::new(0.0, 0.0, 2.0)).abs() < 1e-9);
//! ```
//!
//! # Coordinate system
//! Whatever frame the points are in; planes are returned in the same frame.
//!
//! # Units
//! Distances in the points' unit (metres throughout semcell).

use semcell_core::glam::{DMat3, DVec3};
use serde::{Deserialize, Serialize};

/// An oriented plane `normal . p + offset = 0` with a unit normal.
///
/// # Coordinate system
/// The frame of the points it was fitted to. The normal's sign is meaningful:
/// [`Plane::signed_distance`] is positive on the side the normal points to.
///
/// # Units
/// `offset` in the points' unit (metres).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Plane {
    /// Unit normal.
    pub normal: DVec3,
    /// Offset: `-normal . p` for any point `p` on the plane.
    pub offset: f64,
}

impl Plane {
    /// The plane through a point with a normal (normalised here); `None` for a zero or
    /// non-finite normal.
    pub fn from_point_normal(point: DVec3, normal: DVec3) -> Option<Self> {
        let n = normal.try_normalize()?;
        Some(Self {
            normal: n,
            offset: -n.dot(point),
        })
    }

    /// The plane through three points (normal by the right-hand rule `(b - a) x (c - a)`);
    /// `None` when they are (nearly) collinear.
    pub fn from_points(a: DVec3, b: DVec3, c: DVec3) -> Option<Self> {
        let n = (b - a).cross(c - a);
        // Relative collinearity test: |n| = |ab| |ac| sin(angle).
        let scale = (b - a).length() * (c - a).length();
        // `scale` is NaN for non-finite input: reject that too.
        if scale.is_nan() || scale <= 0.0 || n.length() <= 1e-9 * scale {
            return None;
        }
        Self::from_point_normal(a, n)
    }

    /// Total least-squares plane through `points`: through their centroid, normal along
    /// the smallest eigenvector of their covariance. `None` for fewer than 3 points or
    /// points on a line.
    pub fn fit_least_squares(points: &[DVec3]) -> Option<Self> {
        if points.len() < 3 {
            return None;
        }
        let n = points.len() as f64;
        let centroid = points.iter().copied().sum::<DVec3>() / n;
        let mut cov = [[0.0f64; 3]; 3];
        for p in points {
            let d = (*p - centroid).to_array();
            for (r, row) in cov.iter_mut().enumerate() {
                for (c, v) in row.iter_mut().enumerate() {
                    *v += d[r] * d[c];
                }
            }
        }
        let (values, vectors) = symmetric_eigen(cov);
        // Two vanishing eigenvalues mean a line (or a point), not a plane.
        let largest = values[2].max(0.0);
        if largest.is_nan() || largest <= 0.0 || values[1] <= 1e-12 * largest {
            return None;
        }
        Self::from_point_normal(centroid, vectors.x_axis)
    }

    /// Signed distance of `p`: positive on the normal's side.
    #[inline]
    pub fn signed_distance(&self, p: DVec3) -> f64 {
        self.normal.dot(p) + self.offset
    }

    /// The same plane with its normal flipped, if needed, so that `viewpoint` (e.g. the
    /// camera centre, the origin of the camera frame) is on the positive side.
    pub fn oriented_towards(self, viewpoint: DVec3) -> Self {
        if self.signed_distance(viewpoint) < 0.0 {
            Self {
                normal: -self.normal,
                offset: -self.offset,
            }
        } else {
            self
        }
    }

    /// The orthogonal projection of `p` onto the plane.
    pub fn project(&self, p: DVec3) -> DVec3 {
        p - self.signed_distance(p) * self.normal
    }

    /// Angle between the two planes' normals in radians, ignoring orientation
    /// (`0..=pi/2`).
    pub fn angle_to(&self, other: &Plane) -> f64 {
        self.normal.dot(other.normal).abs().clamp(0.0, 1.0).acos()
    }
}

/// RANSAC parameters. The defaults suit a Kinect-class sensor at 0.5-3 m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RansacConfig {
    /// A point is an inlier when its distance to the plane is at most this, metres.
    pub distance_m: f64,
    /// Upper bound on the number of sampled triples.
    pub max_iterations: usize,
    /// Stop early once a sample of 3 inliers has been drawn with this probability
    /// (the standard adaptive bound `N = log(1 - p) / log(1 - w^3)`, w the inlier ratio).
    pub confidence: f64,
    /// Seed of the random number generator; the same seed gives the same plane.
    pub seed: u64,
    /// Refit the best plane by least squares on its inliers, then recount them.
    pub refine: bool,
}

impl Default for RansacConfig {
    fn default() -> Self {
        Self {
            distance_m: 0.01,
            max_iterations: 1000,
            confidence: 0.999,
            seed: 0x5eed,
            refine: true,
        }
    }
}

/// A fitted plane with its support.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneFit {
    /// The plane (normal sign arbitrary; orient it with [`Plane::oriented_towards`]).
    pub plane: Plane,
    /// Indices into the input slice of the points within `distance_m`, ascending.
    pub inliers: Vec<usize>,
    /// Root mean square distance of the inliers to the plane, metres.
    pub rmse_m: f64,
}

/// The plane with the most inliers among `points`, by RANSAC (seeded, deterministic).
/// `None` for fewer than 3 points or when every sample is degenerate.
pub fn fit_plane(points: &[DVec3], config: &RansacConfig) -> Option<PlaneFit> {
    let n = points.len();
    if n < 3 {
        return None;
    }
    let mut rng = SplitMix64::new(config.seed);
    let mut best: Option<(Plane, usize, f64)> = None;
    let mut needed = config.max_iterations;
    let mut iteration = 0;
    while iteration < needed.min(config.max_iterations) {
        iteration += 1;
        let (i, j, k) = rng.distinct_triple(n);
        let Some(plane) = Plane::from_points(points[i], points[j], points[k]) else {
            continue;
        };
        let (count, sum_sq) = score(points, &plane, config.distance_m);
        let better = match best {
            None => true,
            Some((_, c, s)) => count > c || (count == c && sum_sq < s),
        };
        if better {
            best = Some((plane, count, sum_sq));
            needed = adaptive_iterations(count as f64 / n as f64, config.confidence);
        }
    }
    let (mut plane, _, _) = best?;
    if config.refine {
        let inliers: Vec<DVec3> = points
            .iter()
            .copied()
            .filter(|p| plane.signed_distance(*p).abs() <= config.distance_m)
            .collect();
        if let Some(refit) = Plane::fit_least_squares(&inliers) {
            // Keep the refit only if it does not lose support (it can, on noisy data).
            if score(points, &refit, config.distance_m).0 >= inliers.len() {
                plane = refit;
            }
        }
    }
    Some(fit_from_plane(points, plane, config.distance_m))
}

/// Up to `max_planes` planes, largest first, by sequential RANSAC: fit, remove the
/// inliers, repeat. Stops when the next plane has fewer than `min_inliers` points.
/// Inlier indices refer to the original slice; each point belongs to at most one plane.
pub fn extract_planes(
    points: &[DVec3],
    config: &RansacConfig,
    max_planes: usize,
    min_inliers: usize,
) -> Vec<PlaneFit> {
    let mut remaining: Vec<usize> = (0..points.len()).collect();
    let mut planes = Vec::new();
    let mut config = config.clone();
    while planes.len() < max_planes && remaining.len() >= min_inliers.max(3) {
        let subset: Vec<DVec3> = remaining.iter().map(|&i| points[i]).collect();
        let Some(fit) = fit_plane(&subset, &config) else {
            break;
        };
        if fit.inliers.len() < min_inliers {
            break;
        }
        let inliers: Vec<usize> = fit.inliers.iter().map(|&i| remaining[i]).collect();
        let mut is_inlier = vec![false; subset.len()];
        for &i in &fit.inliers {
            is_inlier[i] = true;
        }
        remaining = remaining
            .iter()
            .zip(&is_inlier)
            .filter(|(_, &inl)| !inl)
            .map(|(&i, _)| i)
            .collect();
        planes.push(PlaneFit { inliers, ..fit });
        config.seed = config.seed.wrapping_add(1);
    }
    planes
}

fn fit_from_plane(points: &[DVec3], plane: Plane, distance_m: f64) -> PlaneFit {
    let mut inliers = Vec::new();
    let mut sum_sq = 0.0;
    for (i, p) in points.iter().enumerate() {
        let d = plane.signed_distance(*p);
        if d.abs() <= distance_m {
            inliers.push(i);
            sum_sq += d * d;
        }
    }
    let rmse_m = if inliers.is_empty() {
        0.0
    } else {
        (sum_sq / inliers.len() as f64).sqrt()
    };
    PlaneFit {
        plane,
        inliers,
        rmse_m,
    }
}

/// Inlier count and sum of squared inlier distances.
fn score(points: &[DVec3], plane: &Plane, distance_m: f64) -> (usize, f64) {
    let mut count = 0;
    let mut sum_sq = 0.0;
    for p in points {
        let d = plane.signed_distance(*p);
        if d.abs() <= distance_m {
            count += 1;
            sum_sq += d * d;
        }
    }
    (count, sum_sq)
}

/// `log(1 - p) / log(1 - w^3)` samples draw one all-inlier triple with probability `p`.
fn adaptive_iterations(inlier_ratio: f64, confidence: f64) -> usize {
    let w3 = inlier_ratio.powi(3);
    if w3 >= 1.0 {
        return 1;
    }
    if w3 <= 0.0 {
        return usize::MAX;
    }
    let n = (1.0 - confidence).ln() / (1.0 - w3).ln();
    if n.is_finite() {
        n.ceil().max(1.0) as usize
    } else {
        usize::MAX
    }
}

/// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations.
/// Returns the eigenvalues ascending and the eigenvectors as the matching columns.
fn symmetric_eigen(m: [[f64; 3]; 3]) -> ([f64; 3], DMat3) {
    let mut a = m;
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _sweep in 0..32 {
        let off = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
        let diag = a[0][0].powi(2) + a[1][1].powi(2) + a[2][2].powi(2);
        if off <= 1e-30 * diag.max(1e-300) {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // A <- J^T A J with the rotation J in the (p, q) plane.
            for row in &mut a {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            a[p] = std::array::from_fn(|k| c * rp[k] - s * rq[k]);
            a[q] = std::array::from_fn(|k| s * rp[k] + c * rq[k]);
            for row in &mut v {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| a[i][i].total_cmp(&a[j][j]));
    let col = |i: usize| DVec3::new(v[0][i], v[1][i], v[2][i]);
    (
        [
            a[order[0]][order[0]],
            a[order[1]][order[1]],
            a[order[2]][order[2]],
        ],
        DMat3::from_cols(col(order[0]), col(order[1]), col(order[2])),
    )
}

/// SplitMix64 (Steele, Lea, Flood 2014): small, fast, seedable; plenty for sampling.
struct SplitMix64(u64);

impl SplitMix64 {
    fn new(seed: u64) -> Self {
        Self(seed)
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (Lemire's multiply-shift; bias below 2^-32 for our sizes).
    fn below(&mut self, n: usize) -> usize {
        (((self.next_u64() >> 32) * n as u64) >> 32) as usize
    }

    /// Three distinct indices in `0..n`, `n >= 3`.
    fn distinct_triple(&mut self, n: usize) -> (usize, usize, usize) {
        let i = self.below(n);
        let mut j = self.below(n - 1);
        if j >= i {
            j += 1;
        }
        let mut k = self.below(n - 2);
        for m in [i.min(j), i.max(j)] {
            if k >= m {
                k += 1;
            }
        }
        (i, j, k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Points on the plane z = 0.5 x + 1 over a grid, plus seeded outliers.
    fn tilted_plane_with_outliers() -> (Vec<DVec3>, usize) {
        let mut pts = Vec::new();
        for i in 0..30 {
            for j in 0..30 {
                let (x, y) = (i as f64 * 0.02, j as f64 * 0.02);
                pts.push(DVec3::new(x, y, 0.5 * x + 1.0));
            }
        }
        let n_plane = pts.len();
        let mut rng = SplitMix64::new(7);
        for _ in 0..300 {
            let r = |rng: &mut SplitMix64| (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            let (x, y) = (r(&mut rng) * 0.6, r(&mut rng) * 0.6);
            // At least 5 cm above the plane, so never within the 1 cm threshold.
            pts.push(DVec3::new(x, y, 0.5 * x + 1.05 + 0.5 * r(&mut rng)));
        }
        (pts, n_plane)
    }

    #[test]
    fn ransac_recovers_exact_plane() {
        let (pts, n_plane) = tilted_plane_with_outliers();
        let fit = fit_plane(&pts, &RansacConfig::default()).unwrap();
        let truth = Plane::from_point_normal(DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.5, 0.0, -1.0))
            .unwrap();
        // Noise-free inliers: the refit is exact up to rounding. acos near 1 turns a
        // rounding error of 1e-16 in the dot product into ~1.5e-8 rad, hence 1e-7 rad;
        // distances are well conditioned, hence 1e-9 m.
        assert!(fit.plane.angle_to(&truth) < 1e-7, "{:?}", fit.plane);
        assert!(fit.plane.signed_distance(DVec3::new(0.2, 0.3, 1.1)).abs() < 1e-9);
        // Exactly the plane points are inliers.
        assert_eq!(fit.inliers, (0..n_plane).collect::<Vec<_>>());
        assert!(fit.rmse_m < 1e-9);
    }

    #[test]
    fn same_seed_same_answer() {
        let (pts, _) = tilted_plane_with_outliers();
        let cfg = RansacConfig {
            refine: false,
            ..Default::default()
        };
        assert_eq!(fit_plane(&pts, &cfg), fit_plane(&pts, &cfg));
    }

    #[test]
    fn extract_two_planes_floor_and_wall() {
        let mut pts = Vec::new();
        for i in 0..40 {
            for j in 0..40 {
                // Floor y = 1 (camera frame: y down) and wall z = 3.
                pts.push(DVec3::new(
                    i as f64 * 0.05 - 1.0,
                    1.0,
                    1.0 + j as f64 * 0.05,
                ));
                if j < 20 {
                    pts.push(DVec3::new(
                        i as f64 * 0.05 - 1.0,
                        j as f64 * 0.05 - 0.5,
                        3.0,
                    ));
                }
            }
        }
        let planes = extract_planes(&pts, &RansacConfig::default(), 5, 100);
        assert_eq!(planes.len(), 2);
        assert_eq!(planes[0].inliers.len(), 1600);
        // The two sets are at least 5 cm apart (> 1 cm threshold), so counts are exact.
        assert_eq!(planes[1].inliers.len(), 800);
        assert!(planes[0].plane.normal.y.abs() > 1.0 - 1e-9);
        assert!(planes[1].plane.normal.z.abs() > 1.0 - 1e-9);
    }

    #[test]
    fn degenerate_inputs() {
        let line: Vec<DVec3> = (0..10).map(|i| DVec3::new(i as f64, 0.0, 0.0)).collect();
        assert_eq!(fit_plane(&line[..2], &RansacConfig::default()), None);
        assert_eq!(fit_plane(&line, &RansacConfig::default()), None);
        assert_eq!(Plane::fit_least_squares(&line), None);
    }

    #[test]
    fn orientation_and_eigen() {
        let p = Plane::from_point_normal(DVec3::new(0.0, 0.0, 2.0), DVec3::Z).unwrap();
        let q = p.oriented_towards(DVec3::ZERO);
        assert_eq!(q.normal, -DVec3::Z);
        assert!(q.signed_distance(DVec3::ZERO) > 0.0);
        assert_eq!(
            q.project(DVec3::new(1.0, 2.0, 5.0)),
            DVec3::new(1.0, 2.0, 2.0)
        );
        let (vals, vecs) = symmetric_eigen([[2.0, 1.0, 0.0], [1.0, 2.0, 0.0], [0.0, 0.0, 5.0]]);
        // Eigenvalues 1, 3, 5 exactly; Jacobi converges to rounding, so 1e-12.
        for (v, want) in vals.iter().zip([1.0, 3.0, 5.0]) {
            assert!((v - want).abs() < 1e-12, "{vals:?}");
        }
        let e0 = vecs.x_axis;
        assert!((e0.x + e0.y).abs() < 1e-12 && e0.z.abs() < 1e-12);
    }

    #[test]
    fn distinct_triples_are_distinct() {
        let mut rng = SplitMix64::new(1);
        for _ in 0..10_000 {
            let (i, j, k) = rng.distinct_triple(4);
            assert!(i != j && j != k && i != k && i < 4 && j < 4 && k < 4);
        }
    }
}
