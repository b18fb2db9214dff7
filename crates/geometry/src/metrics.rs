//! Shape metrics (paper, "Metrics"): Chamfer distance between point sets
//! (nearest neighbours by a k-d tree, kiddo), Earth Mover's distance (an
//! exact-up-to-epsilon assignment by the auction algorithm) and IoU of
//! occupancy labels.

use glam::DVec3;
use kiddo::{ImmutableKdTree, SquaredEuclidean};

/// Mean squared distance from each point of `from` to its nearest point of `to`.
pub fn mean_squared_nearest(from: &[DVec3], to: &[DVec3]) -> f64 {
    if from.is_empty() || to.is_empty() {
        return f64::NAN;
    }
    squared_nearest(from, to).iter().sum::<f64>() / from.len() as f64
}

/// Each point of `from`'s squared distance to its nearest point of `to`
/// (empty when `to` is).
pub fn squared_nearest(from: &[DVec3], to: &[DVec3]) -> Vec<f64> {
    if to.is_empty() {
        return Vec::new();
    }
    let entries: Vec<[f64; 3]> = to.iter().map(|p| p.to_array()).collect();
    let tree: ImmutableKdTree<f64, 3> = ImmutableKdTree::new_from_slice(&entries).expect("a non-empty point set");
    let queries: Vec<[f64; 3]> = from.iter().map(|p| p.to_array()).collect();
    let nearest = tree.query_batch(&queries).nearest_one::<SquaredEuclidean<f64>>().execute();
    nearest.iter().map(|n| n.distance).collect()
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
    if union == 0 {
        1.0
    } else {
        inter as f64 / union as f64
    }
}

/// Earth Mover's distance between two equally large point sets: the
/// smallest sum of Euclidean distances over one-to-one matchings (the
/// paper's EMD values fit a sum over 1024 points, not a mean). Bertsekas'
/// auction algorithm with epsilon scaling, written here because no crate
/// on crates.io solves dense assignment at this size without a heavy
/// solver; the result is within `n * eps_final` (1e-9 of the largest
/// distance, per point) of the optimum. Returns the sum and the matching
/// (`matching[i]` = the point of `b` matched to `a[i]`).
pub fn earth_movers(a: &[DVec3], b: &[DVec3]) -> (f64, Vec<usize>) {
    assert_eq!(a.len(), b.len(), "EMD needs sets of one size");
    let n = a.len();
    if n == 0 {
        return (0.0, Vec::new());
    }
    let cost: Vec<f64> = a.iter().flat_map(|p| b.iter().map(move |q| p.distance(*q))).collect();
    let max_cost = cost.iter().copied().fold(0.0, f64::max).max(1e-12);
    let mut price = vec![0.0f64; n];
    let mut owner: Vec<Option<usize>> = vec![None; n];
    let mut assigned: Vec<Option<usize>> = vec![None; n];
    let eps_final = max_cost * 1e-9 / n as f64;
    let mut eps = max_cost / 4.0;
    loop {
        owner.iter_mut().for_each(|o| *o = None);
        assigned.iter_mut().for_each(|a| *a = None);
        let mut unassigned: Vec<usize> = (0..n).rev().collect();
        while let Some(i) = unassigned.pop() {
            // Best and second-best value (benefit = -cost - price).
            let row = &cost[i * n..(i + 1) * n];
            let (mut best, mut v1, mut v2) = (0, f64::NEG_INFINITY, f64::NEG_INFINITY);
            for (j, (&c, &p)) in row.iter().zip(&price).enumerate() {
                let v = -c - p;
                if v > v1 {
                    v2 = v1;
                    v1 = v;
                    best = j;
                } else if v > v2 {
                    v2 = v;
                }
            }
            let bid = if v2.is_finite() { v1 - v2 + eps } else { eps };
            price[best] += bid;
            if let Some(previous) = owner[best].replace(i) {
                assigned[previous] = None;
                unassigned.push(previous);
            }
            assigned[i] = Some(best);
        }
        if eps <= eps_final {
            break;
        }
        eps = (eps / 5.0).max(eps_final);
    }
    let matching: Vec<usize> = assigned.into_iter().map(|j| j.expect("every point is assigned")).collect();
    let total = matching.iter().enumerate().map(|(i, &j)| cost[i * n + j]).sum();
    (total, matching)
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
        let plane: Vec<DVec3> =
            (0..60).flat_map(|i| (0..60).map(move |j| DVec3::new(i as f64 / 59.0, j as f64 / 59.0, 0.0))).collect();
        let lifted: Vec<DVec3> = plane.iter().map(|p| *p + DVec3::new(0.0, 0.0, 0.01)).collect();
        assert!((chamfer(&plane, &lifted) - 2.0 * 1e-4).abs() < 1e-12);
        // Brute force agrees on random sets.
        let c = cloud(300, 2);
        let brute = |x: &[DVec3], y: &[DVec3]| {
            x.iter().map(|p| y.iter().map(|q| p.distance_squared(*q)).fold(f64::INFINITY, f64::min)).sum::<f64>()
                / x.len() as f64
        };
        assert!((chamfer(&a[..500], &c) - (brute(&a[..500], &c) + brute(&c, &a[..500]))).abs() < 1e-12);
        assert!(chamfer(&a, &[]).is_nan());
    }

    /// The Hungarian algorithm (Kuhn-Munkres, O(n^3)), as the exact reference.
    fn hungarian(cost: &[Vec<f64>]) -> f64 {
        let n = cost.len();
        let (mut u, mut v) = (vec![0.0; n + 1], vec![0.0; n + 1]);
        let (mut p, mut way) = (vec![0usize; n + 1], vec![0usize; n + 1]);
        for i in 1..=n {
            p[0] = i;
            let mut j0 = 0;
            let mut minv = vec![f64::INFINITY; n + 1];
            let mut used = vec![false; n + 1];
            loop {
                used[j0] = true;
                let (i0, mut delta, mut j1) = (p[j0], f64::INFINITY, 0);
                for j in 1..=n {
                    if !used[j] {
                        let cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
                        if cur < minv[j] {
                            minv[j] = cur;
                            way[j] = j0;
                        }
                        if minv[j] < delta {
                            delta = minv[j];
                            j1 = j;
                        }
                    }
                }
                for j in 0..=n {
                    if used[j] {
                        u[p[j]] += delta;
                        v[j] -= delta;
                    } else {
                        minv[j] -= delta;
                    }
                }
                j0 = j1;
                if p[j0] == 0 {
                    break;
                }
            }
            loop {
                let j1 = way[j0];
                p[j0] = p[j1];
                j0 = j1;
                if j0 == 0 {
                    break;
                }
            }
        }
        (1..=n).map(|j| cost[p[j] - 1][j - 1]).sum()
    }

    #[test]
    fn earth_movers_matches_the_exact_assignment() {
        for (n, seed) in [(1, 3), (5, 4), (17, 5), (40, 6)] {
            let (a, b) = (cloud(n, seed), cloud(n, seed + 100));
            let cost: Vec<Vec<f64>> = a.iter().map(|p| b.iter().map(|q| p.distance(*q)).collect()).collect();
            let (emd, matching) = earth_movers(&a, &b);
            let exact = hungarian(&cost);
            assert!((emd - exact).abs() < 1e-7, "n = {n}: auction {emd} vs Hungarian {exact}");
            let mut seen = matching.clone();
            seen.sort_unstable();
            assert_eq!(seen, (0..n).collect::<Vec<_>>(), "a one-to-one matching");
        }
        // A set and itself shifted: the shift, for every point.
        let a = cloud(64, 9);
        let b: Vec<DVec3> = a.iter().map(|p| *p + DVec3::new(0.0, 5.0, 0.0)).collect();
        assert!((earth_movers(&a, &b).0 - 64.0 * 5.0).abs() < 1e-6);
        assert_eq!(earth_movers(&a, &a).0, 0.0);
    }

    #[test]
    fn iou_counts_overlap() {
        assert_eq!(iou(&[true, true, false, false], &[true, false, true, false]), 1.0 / 3.0);
        assert_eq!(iou(&[false], &[false]), 1.0);
    }
}
