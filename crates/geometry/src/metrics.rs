//! Shape metrics (paper, "Metrics"): Chamfer distance between point sets
//! (nearest neighbours by a k-d tree, kiddo) and IoU of occupancy labels.

use glam::DVec3;
use kiddo::{ImmutableKdTree, SquaredEuclidean};

/// Mean squared distance from each point of `from` to its nearest point of `to`.
pub fn mean_squared_nearest(from: &[DVec3], to: &[DVec3]) -> f64 {
    if from.is_empty() || to.is_empty() {
        return f64::NAN;
    }
    let entries: Vec<[f64; 3]> = to.iter().map(|p| p.to_array()).collect();
    let tree: ImmutableKdTree<f64, 3> = ImmutableKdTree::new_from_slice(&entries).expect("a non-empty point set");
    let queries: Vec<[f64; 3]> = from.iter().map(|p| p.to_array()).collect();
    let nearest = tree.query_batch(&queries).nearest_one::<SquaredEuclidean<f64>>().execute();
    nearest.iter().map(|n| n.distance).sum::<f64>() / from.len() as f64
}

/// Symmetric Chamfer distance: the mean squared nearest-neighbour distance
/// from `a` to `b` plus that from `b` to `a`. NaN when either set is empty.
pub fn chamfer(a: &[DVec3], b: &[DVec3]) -> f64 {
    mean_squared_nearest(a, b) + mean_squared_nearest(b, a)
}

/// Intersection over union of two labelings; 1 when both are empty.
pub fn iou(predicted: &[bool], truth: &[bool]) -> f64 {
    assert_eq!(predicted.len(), truth.len(), "one label each");
    let inter = predicted.iter().zip(truth).filter(|(p, t)| **p && **t).count();
    let union = predicted.iter().zip(truth).filter(|(p, t)| **p || **t).count();
    if union == 0 { 1.0 } else { inter as f64 / union as f64 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    fn cloud(n: usize, seed: u64) -> Vec<DVec3> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        (0..n).map(|_| DVec3::new(rng.random(), rng.random(), rng.random())).collect()
    }

    #[test]
    fn chamfer_is_zero_for_identical_sets_and_grows_with_an_offset_as_its_square() {
        let a = cloud(2000, 1);
        assert_eq!(chamfer(&a, &a), 0.0);
        // A set moved by t, far beyond its spacing, is t^2 away each way.
        let t = DVec3::new(3.0, 0.0, 0.0);
        let b: Vec<DVec3> = a.iter().map(|p| *p + t).collect();
        let far = chamfer(&a, &b);
        assert!(far > 2.0 * 2.0 * 2.0 && far < 2.0 * 3.0 * 3.0, "{far}");
        // A small offset along a plane's normal adds exactly t^2 each way.
        let plane: Vec<DVec3> = (0..60).flat_map(|i| (0..60).map(move |j| DVec3::new(i as f64 / 59.0, j as f64 / 59.0, 0.0))).collect();
        let lifted: Vec<DVec3> = plane.iter().map(|p| *p + DVec3::new(0.0, 0.0, 0.01)).collect();
        assert!((chamfer(&plane, &lifted) - 2.0 * 1e-4).abs() < 1e-12);
        // Brute force agrees on random sets.
        let c = cloud(300, 2);
        let brute = |x: &[DVec3], y: &[DVec3]| x.iter().map(|p| y.iter().map(|q| p.distance_squared(*q)).fold(f64::INFINITY, f64::min)).sum::<f64>() / x.len() as f64;
        assert!((chamfer(&a[..500], &c) - (brute(&a[..500], &c) + brute(&c, &a[..500]))).abs() < 1e-12);
        assert!(chamfer(&a, &[]).is_nan());
    }

    #[test]
    fn iou_counts_overlap() {
        assert_eq!(iou(&[true, true, false, false], &[true, false, true, false]), 1.0 / 3.0);
        assert_eq!(iou(&[false], &[false]), 1.0);
    }
}
