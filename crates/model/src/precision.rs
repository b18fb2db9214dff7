//! Mixed precision: the networks' large matrix products in bfloat16 on the
//! CPU's matrix units (AMX, AVX-512 BF16 through oneDNN), everything else in
//! float32.
//!
//! Like PyTorch's autocast, the precision is a per-thread mode, not a
//! property of a network: the same weights serve both, and a caller picks
//! the mode for the work it runs ([`scoped`]). Under `Bf16`, [`linear`]
//! casts its input and weight to bfloat16 for the product (oneDNN
//! accumulates in float32) and returns float32 with the bias added in
//! float32; weights stay float32 (the master copy that Adam updates, its
//! moments too), and norms, softmax, residual sums, the positional
//! encoding's sine and the aggregation stay float32. Gradients flow through
//! the casts to the float32 weights.
//!
//! Measured here (2 threads, libtorch 2.11): a (2270 x 128) · (128 x 256)
//! product takes 946 us in float32, 160 us in bfloat16, 494 us with the two
//! casts; see BENCHMARKS.md for what it does to whole evaluations.

use std::cell::Cell;
use tch::nn;
use tch::{Kind, Tensor};

/// The precision of the networks' matrix products.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Precision {
    #[default]
    F32,
    Bf16,
}

impl Precision {
    pub const ALL: [Precision; 2] = [Precision::F32, Precision::Bf16];

    pub fn name(self) -> &'static str {
        match self {
            Precision::F32 => "f32",
            Precision::Bf16 => "bf16",
        }
    }

    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == s)
    }
}

thread_local! {
    static CURRENT: Cell<Precision> = const { Cell::new(Precision::F32) };
}

/// This thread's precision.
pub fn current() -> Precision {
    CURRENT.with(Cell::get)
}

/// Sets this thread's precision until further notice (a command's
/// `--precision`, the Studio's engine thread).
pub fn set(p: Precision) {
    CURRENT.with(|c| c.set(p));
}

/// Restores the previous precision when dropped.
pub struct Scope(Precision);

/// Sets this thread's precision for as long as the returned guard lives.
pub fn scoped(p: Precision) -> Scope {
    let previous = current();
    set(p);
    Scope(previous)
}

impl Drop for Scope {
    fn drop(&mut self) {
        set(self.0);
    }
}

/// Whether this CPU multiplies bfloat16 natively (x86's AVX-512 BF16,
/// which every CPU with AMX also has; Arm's BF16). Without it oneDNN
/// emulates the products: on an AVX-512 CPU without BF16, (4096 x 128) ·
/// (128 x 1024) ran at 51-57 GFLOP/s in bf16 against 150-250 in f32 (2
/// threads, libtorch 2.11), so bf16 makes everything slower there.
pub fn native_bf16() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx512bf16")
    }
    #[cfg(target_arch = "aarch64")]
    {
        std::arch::is_aarch64_feature_detected!("bf16")
    }
    #[cfg(not(any(target_arch = "x86_64", target_arch = "aarch64")))]
    {
        false
    }
}

/// `x W^T + b` in this thread's precision (float32 in and out).
pub fn linear(l: &nn::Linear, x: &Tensor) -> Tensor {
    match current() {
        Precision::F32 => x.linear(&l.ws, l.bs.as_ref()),
        Precision::Bf16 => {
            let y = x.to_kind(Kind::BFloat16).matmul(&l.ws.to_kind(Kind::BFloat16).tr()).to_kind(Kind::Float);
            match &l.bs {
                Some(b) => y + b,
                None => y,
            }
        }
    }
}

/// `bias + a · b` in this thread's precision (float32 in and out).
pub fn addmm(bias: &Tensor, a: &Tensor, b: &Tensor) -> Tensor {
    match current() {
        Precision::F32 => bias.addmm(a, b),
        Precision::Bf16 => a.to_kind(Kind::BFloat16).matmul(&b.to_kind(Kind::BFloat16)).to_kind(Kind::Float) + bias,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The detection agrees with what the kernel reports of the CPU.
    #[cfg(all(target_arch = "x86_64", target_os = "linux"))]
    #[test]
    fn native_bf16_matches_the_cpu_flags() {
        let info = std::fs::read_to_string("/proc/cpuinfo").unwrap();
        let flags = info.lines().find(|l| l.starts_with("flags")).unwrap_or("");
        let listed = flags.split_whitespace().any(|f| f == "avx512_bf16");
        assert_eq!(native_bf16(), listed, "avx512_bf16 in /proc/cpuinfo: {listed}");
    }

    #[test]
    fn scopes_nest_and_restore() {
        assert_eq!(current(), Precision::F32);
        {
            let _a = scoped(Precision::Bf16);
            assert_eq!(current(), Precision::Bf16);
            {
                let _b = scoped(Precision::F32);
                assert_eq!(current(), Precision::F32);
            }
            assert_eq!(current(), Precision::Bf16);
        }
        assert_eq!(current(), Precision::F32);
        assert_eq!(Precision::parse("bf16"), Some(Precision::Bf16));
        assert_eq!(Precision::parse("f16"), None);
    }

    #[test]
    fn bf16_products_stay_close_and_carry_gradients() {
        tch::manual_seed(0);
        let vs = nn::VarStore::new(tch::Device::Cpu);
        let l = nn::linear(vs.root() / "l", 64, 32, Default::default());
        let x = Tensor::randn([100, 64], (Kind::Float, tch::Device::Cpu));
        let exact = linear(&l, &x);
        let half = {
            let _p = scoped(Precision::Bf16);
            linear(&l, &x)
        };
        assert_eq!(half.kind(), Kind::Float);
        let rel = (&half - &exact).abs().max().double_value(&[]) / exact.abs().max().double_value(&[]);
        assert!(rel > 0.0 && rel < 2e-2, "relative error {rel}");
        let _p = scoped(Precision::Bf16);
        linear(&l, &x).sum(Kind::Float).backward();
        assert!(l.ws.grad().defined() && l.ws.grad().abs().sum(Kind::Float).double_value(&[]) > 0.0);
    }
}
