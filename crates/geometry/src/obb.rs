//! Oriented bounding boxes: the cuboids `C_i` of the parts.
//!
//! The paper fits them with trimesh, whose `oriented_bounds` searches the
//! directions of the convex hull's faces for the smallest volume. We do the
//! same: for each distinct hull face normal, the box is that normal times the
//! minimum-area rectangle of the hull projected onto the face's plane
//! (rotating calipers). A box is flush with a hull face in many optimal
//! cases (O'Rourke), and always in the 2-D sub-problem. PCA is the fallback
//! for flat or tiny inputs where no 3-D hull exists, and it is also tried
//! as a candidate so that the result is never worse than PCA's.

use crate::cuboid::Cuboid;
use glam::{DMat3, DVec2, DVec3};
use parry3d_f64::math::SymmetricEigen3;

/// Minimum-volume oriented box over hull-face directions, never larger
/// than the PCA box. Returns `None` for an empty point set.
pub fn oriented_bounding_box(points: &[DVec3]) -> Option<Cuboid> {
    if points.is_empty() {
        return None;
    }
    let pca = pca_bounding_box(points)?;
    let hull = match parry3d_f64::transformation::try_convex_hull(points) {
        Ok((verts, faces)) if faces.len() >= 4 => (verts, faces),
        _ => return Some(pca),
    };
    let (verts, faces) = hull;
    let mut normals: Vec<DVec3> = Vec::with_capacity(faces.len());
    for f in &faces {
        let n = (verts[f[1] as usize] - verts[f[0] as usize]).cross(verts[f[2] as usize] - verts[f[0] as usize]);
        if n.length() <= 1e-300 {
            continue;
        }
        let n = n.normalize();
        // Opposite and repeated normals give the same box.
        if !normals.iter().any(|m| m.dot(n).abs() > 1.0 - 1e-9) {
            normals.push(n);
        }
    }
    let mut best = pca;
    for n in normals {
        let c = box_flush_with(&verts, n);
        if c.volume() < best.volume() {
            best = c;
        }
    }
    Some(best)
}

/// The box with one axis along `n` and the minimum-area rectangle of the
/// projection in the plane orthogonal to `n`.
fn box_flush_with(points: &[DVec3], n: DVec3) -> Cuboid {
    let u = n.any_orthonormal_vector();
    let v = n.cross(u);
    let projected: Vec<DVec2> = points.iter().map(|p| DVec2::new(p.dot(u), p.dot(v))).collect();
    let (angle, rect_min, rect_max) = min_area_rectangle(&projected);
    let (s, c) = angle.sin_cos();
    // Rectangle axes in the plane.
    let a = u * c + v * s;
    let b = n.cross(a);
    let (mut hmin, mut hmax) = (f64::INFINITY, f64::NEG_INFINITY);
    for p in points {
        let h = p.dot(n);
        hmin = hmin.min(h);
        hmax = hmax.max(h);
    }
    let center_local =
        DVec3::new((rect_min.x + rect_max.x) * 0.5, (rect_min.y + rect_max.y) * 0.5, (hmin + hmax) * 0.5);
    let rotation = DMat3::from_cols(a, b, n);
    Cuboid {
        center: rotation * center_local,
        size: DVec3::new(rect_max.x - rect_min.x, rect_max.y - rect_min.y, hmax - hmin),
        rotation,
    }
}

/// Minimum-area enclosing rectangle of 2-D points by rotating calipers over
/// the hull's edge directions. Returns the angle of the rectangle's first
/// axis and its extents in the rotated frame.
fn min_area_rectangle(points: &[DVec2]) -> (f64, DVec2, DVec2) {
    let hull = convex_hull_2d(points);
    let mut best = (f64::INFINITY, 0.0, DVec2::ZERO, DVec2::ZERO);
    let m = hull.len();
    let candidates = if m < 2 {
        vec![0.0]
    } else {
        (0..m)
            .map(|i| {
                let e = hull[(i + 1) % m] - hull[i];
                e.y.atan2(e.x)
            })
            .collect()
    };
    for angle in candidates {
        let (s, c) = f64::sin_cos(angle);
        let (mut lo, mut hi) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
        for p in &hull {
            let r = DVec2::new(p.x * c + p.y * s, -p.x * s + p.y * c);
            lo = lo.min(r);
            hi = hi.max(r);
        }
        let area = (hi - lo).x * (hi - lo).y;
        if area < best.0 {
            best = (area, angle, lo, hi);
        }
    }
    (best.1, best.2, best.3)
}

/// Andrew's monotone chain; small enough to keep here rather than convert
/// types for parry's 2-D hull.
fn convex_hull_2d(points: &[DVec2]) -> Vec<DVec2> {
    let mut p: Vec<DVec2> = points.to_vec();
    p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    let mut hull: Vec<DVec2> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &DVec2>> =
            if pass == 0 { Box::new(p.iter()) } else { Box::new(p.iter().rev()) };
        for &q in iter {
            while hull.len() >= start + 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0 {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

/// The box along the principal axes of the points' covariance.
pub fn pca_bounding_box(points: &[DVec3]) -> Option<Cuboid> {
    if points.is_empty() {
        return None;
    }
    let mean = points.iter().copied().sum::<DVec3>() / points.len() as f64;
    let mut cov = DMat3::ZERO;
    for p in points {
        let d = *p - mean;
        cov += DMat3::from_cols(d * d.x, d * d.y, d * d.z);
    }
    let eig = SymmetricEigen3::new(cov * (1.0 / points.len() as f64));
    let mut a = eig.eigenvectors.x_axis.normalize_or(DVec3::X);
    let mut b = eig.eigenvectors.y_axis;
    b = (b - a * a.dot(b)).normalize_or(a.any_orthonormal_vector());
    if !a.is_finite() || !b.is_finite() {
        a = DVec3::X;
        b = DVec3::Y;
    }
    let rotation = DMat3::from_cols(a, b, a.cross(b));
    let (mut lo, mut hi) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
    for p in points {
        let l = rotation.transpose() * *p;
        lo = lo.min(l);
        hi = hi.max(l);
    }
    Some(Cuboid { center: rotation * ((lo + hi) * 0.5), size: hi - lo, rotation })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    fn contains_all(c: &Cuboid, pts: &[DVec3]) -> bool {
        pts.iter().all(|p| c.signed_distance(*p) <= 1e-9)
    }

    #[test]
    fn recovers_a_rotated_box_and_beats_pca() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let truth = Cuboid {
            center: DVec3::new(0.2, -0.1, 0.3),
            size: DVec3::new(1.0, 0.3, 0.1),
            rotation: DMat3::from_axis_angle(DVec3::new(1.0, 2.0, 0.5).normalize(), 0.7),
        };
        // Points on the surface corners plus interior noise, biased so that
        // PCA's axes do not line up with the box.
        let mut pts: Vec<DVec3> = truth.corners().to_vec();
        for _ in 0..400 {
            let l =
                DVec3::new(rng.random_range(-0.5..0.5), rng.random_range(-0.15..0.15), rng.random_range(-0.05..0.05));
            let l = l * DVec3::new(1.0, 1.0, 1.0);
            pts.push(truth.local_to_world(l * DVec3::new(if l.x > 0.2 { 1.0 } else { 0.3 }, 1.0, 1.0)));
        }
        let obb = oriented_bounding_box(&pts).unwrap();
        let pca = pca_bounding_box(&pts).unwrap();
        assert!(contains_all(&obb, &pts) && contains_all(&pca, &pts));
        assert!(
            (obb.volume() - truth.volume()).abs() < 1e-6 * truth.volume() + 1e-9,
            "obb {} truth {}",
            obb.volume(),
            truth.volume()
        );
        assert!(obb.volume() <= pca.volume() + 1e-12);
    }

    #[test]
    fn random_clouds_never_worse_than_pca() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut strictly_better = 0;
        for _ in 0..20 {
            let r = DMat3::from_axis_angle(
                DVec3::new(rng.random(), rng.random(), rng.random::<f64>() + 0.1).normalize(),
                rng.random_range(0.0..3.0),
            );
            let pts: Vec<DVec3> = (0..200)
                .map(|_| {
                    r * DVec3::new(
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-0.4..0.4) * rng.random::<f64>(),
                        rng.random_range(-0.2..0.2),
                    )
                })
                .collect();
            let obb = oriented_bounding_box(&pts).unwrap();
            let pca = pca_bounding_box(&pts).unwrap();
            assert!(contains_all(&obb, &pts));
            assert!(obb.volume() <= pca.volume() + 1e-12);
            if obb.volume() < 0.99 * pca.volume() {
                strictly_better += 1;
            }
        }
        assert!(strictly_better > 0, "the hull search should beat PCA on some clouds");
    }

    #[test]
    fn flat_input_falls_back_to_pca() {
        let pts: Vec<DVec3> = (0..50).map(|i| DVec3::new(i as f64 * 0.1, (i % 7) as f64 * 0.05, 0.0)).collect();
        let obb = oriented_bounding_box(&pts).unwrap();
        assert!(contains_all(&obb, &pts));
        assert!(obb.size.min_element() < 1e-9);
    }
}
