//! The triweight kernel of NeuForm's aggregation weights (paper, Eq. 4) and
//! blending field (Eq. 6).

/// The paper's kernel radius `rho` (Section "Generalizable Shape Representation").
pub const RHO: f64 = 0.35;

/// `kappa(a) = (1 - (a / rho)^2)^3` with `a = min(max(d, 0), rho)`: 1 inside
/// the cuboid (`d <= 0`), a smooth fall-off to exactly 0 at distance `rho`.
pub fn triweight(signed_distance: f64, rho: f64) -> f64 {
    let a = signed_distance.clamp(0.0, rho);
    let t = a / rho;
    let u = 1.0 - t * t;
    u * u * u
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triweight_support_and_values() {
        assert_eq!(triweight(-0.3, RHO), 1.0);
        assert_eq!(triweight(0.0, RHO), 1.0);
        assert_eq!(triweight(RHO, RHO), 0.0);
        assert_eq!(triweight(2.0, RHO), 0.0);
        let half = triweight(RHO / 2.0, RHO);
        assert!((half - 0.421875).abs() < 1e-12, "(1 - 1/4)^3 = 27/64");
        // Monotone fall-off.
        let mut last = 1.0;
        for i in 1..=100 {
            let w = triweight(RHO * i as f64 / 100.0, RHO);
            assert!(w <= last);
            last = w;
        }
    }
}
