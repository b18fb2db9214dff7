//! Area-weighted sampling of points on a mesh surface.

use crate::mesh::TriMesh;
use glam::DVec3;
use rand::RngExt;

/// A point on a surface with the face it lies on and that face's unit normal.
#[derive(Clone, Copy, Debug)]
pub struct SurfaceSample {
    pub point: DVec3,
    pub normal: DVec3,
    pub face: u32,
}

/// Samples `count` points uniformly by area (each face is chosen with
/// probability proportional to its area, then a uniform point in it).
/// Returns an empty list for a mesh without area.
pub fn sample_surface(mesh: &TriMesh, count: usize, rng: &mut impl rand::Rng) -> Vec<SurfaceSample> {
    let mut cumulative = Vec::with_capacity(mesh.faces.len());
    let mut total = 0.0;
    for f in 0..mesh.faces.len() {
        total += mesh.face_area(f);
        cumulative.push(total);
    }
    if total.is_nan() || total <= 0.0 {
        return Vec::new();
    }
    (0..count)
        .map(|_| {
            let r = rng.random::<f64>() * total;
            let f = cumulative.partition_point(|&c| c <= r).min(mesh.faces.len() - 1);
            let [a, b, c] = mesh.triangle(f);
            // Uniform barycentrics by reflecting the unit square's upper half.
            let (mut u, mut v) = (rng.random::<f64>(), rng.random::<f64>());
            if u + v > 1.0 {
                u = 1.0 - u;
                v = 1.0 - v;
            }
            SurfaceSample {
                point: a + (b - a) * u + (c - a) * v,
                normal: mesh.face_area_normal(f).normalize_or_zero(),
                face: f as u32,
            }
        })
        .collect()
}

/// A standard normal variate (Box-Muller), to avoid a dependency for one line.
pub fn standard_normal(rng: &mut impl rand::Rng) -> f64 {
    let u1 = rng.random::<f64>().max(f64::MIN_POSITIVE);
    let u2 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// A uniform point in the axis-aligned box `[min, max]`.
pub fn uniform_in_box(min: DVec3, max: DVec3, rng: &mut impl rand::Rng) -> DVec3 {
    DVec3::new(
        min.x + (max.x - min.x) * rng.random::<f64>(),
        min.y + (max.y - min.y) * rng.random::<f64>(),
        min.z + (max.z - min.z) * rng.random::<f64>(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::box_mesh;
    use rand::SeedableRng;

    #[test]
    fn samples_follow_area() {
        // A 4x1x1 box: the four long faces have 16 of the 18 units of area.
        let m = box_mesh(DVec3::ZERO, DVec3::new(4.0, 1.0, 1.0), 0);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let s = sample_surface(&m, 20_000, &mut rng);
        let on_ends = s.iter().filter(|s| s.point.x < 1e-9 || s.point.x > 4.0 - 1e-9).count();
        let frac = on_ends as f64 / s.len() as f64;
        assert!((frac - 2.0 / 18.0).abs() < 0.01, "end-face fraction {frac}");
        for p in &s {
            assert!(p.normal.length() > 0.99);
        }
        let n: Vec<f64> = (0..20_000).map(|_| standard_normal(&mut rng)).collect();
        let mean = n.iter().sum::<f64>() / n.len() as f64;
        let var = n.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n.len() as f64;
        assert!(mean.abs() < 0.03 && (var - 1.0).abs() < 0.05, "mean {mean} var {var}");
    }
}
