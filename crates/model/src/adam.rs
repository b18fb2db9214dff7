//! Adam (Kingma and Ba), written here (a few lines over tch tensors) rather
//! than taken from `tch::nn::Optimizer`, whose moment estimates cannot be
//! saved: a resumed run must continue exactly where the interrupted one
//! stopped.

use tch::{nn, Tensor};

/// Adam (Kingma and Ba) with bias correction, over named variables.
pub struct Adam {
    pub names: Vec<String>,
    vars: Vec<Tensor>,
    pub m: Vec<Tensor>,
    pub v: Vec<Tensor>,
    pub step: i64,
    beta1: f64,
    beta2: f64,
    eps: f64,
}

impl Adam {
    /// Over every trainable variable of `vs` whose name starts with one of
    /// `prefixes` (all of them when empty), in name order.
    pub fn new(vs: &nn::VarStore, prefixes: &[&str]) -> Self {
        let mut named: Vec<(String, Tensor)> = vs
            .variables()
            .into_iter()
            .filter(|(n, t)| t.requires_grad() && (prefixes.is_empty() || prefixes.iter().any(|p| n.starts_with(p))))
            .collect();
        named.sort_by(|a, b| a.0.cmp(&b.0));
        let m = named.iter().map(|(_, t)| t.zeros_like()).collect();
        let v = named.iter().map(|(_, t)| t.zeros_like()).collect();
        let (names, vars) = named.into_iter().unzip();
        Self { names, vars, m, v, step: 0, beta1: 0.9, beta2: 0.999, eps: 1e-8 }
    }

    pub fn zero_grad(&mut self) {
        for v in &mut self.vars {
            let mut g = v.grad();
            if g.defined() {
                let _ = g.zero_();
            }
        }
    }

    pub fn step(&mut self, lr: f64) {
        self.step += 1;
        let (b1, b2) = (self.beta1, self.beta2);
        let c1 = 1.0 - b1.powi(self.step as i32);
        let c2 = 1.0 - b2.powi(self.step as i32);
        tch::no_grad(|| {
            for ((p, m), v) in self.vars.iter_mut().zip(&mut self.m).zip(&mut self.v) {
                let g = p.grad();
                if !g.defined() {
                    continue;
                }
                let _ = m.g_mul_scalar_(b1).g_add_(&(&g * (1.0 - b1)));
                let _ = v.g_mul_scalar_(b2).g_add_(&(&g * &g * (1.0 - b2)));
                let update = (&*m / c1) / ((&*v / c2).sqrt() + self.eps) * lr;
                let _ = p.g_sub_(&update);
            }
        });
    }
}
