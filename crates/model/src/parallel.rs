//! Both cores for a small network: data parallelism over threads that
//! each run libtorch on one thread of their own.
//!
//! At width 128 the networks' operations are small (a few thousand rows),
//! and libtorch's intra-op threads split each of them: on 2 cores the small
//! preset's inference runs 1.5x faster with 2 threads than with 1, NeuForm's
//! blended evaluation 1.45x, training 1.2x (`neuform bench --which model`
//! and `--which blend` with `OMP_NUM_THREADS` 1 and 2, BENCHMARKS.md). Two
//! halves of the work on two threads of one libtorch thread each keep both
//! cores busy without the fork and join of every operation.
//!
//! libtorch tensors may be read from several threads at once: operations
//! that do not write into their inputs leave them untouched, and reference
//! counts are atomic (PyTorch runs inference and backward passes from many
//! threads). `tch::Tensor` is `Send` but not `Sync`, so neither are the
//! networks made of them; [`Shared`] is the promise, made where the work is
//! split, that nothing writes into them meanwhile.

use crate::{precision, profile};

/// A reference that may be read from several threads although its type is
/// not `Sync` (see the module doc).
pub struct Shared<'a, T: ?Sized>(&'a T);

// SAFETY: `Shared::new`'s contract: nothing writes into the tensors behind
// the reference while a `Shared` of it exists.
unsafe impl<T: ?Sized> Sync for Shared<'_, T> {}
unsafe impl<T: ?Sized> Send for Shared<'_, T> {}

impl<'a, T: ?Sized> Shared<'a, T> {
    /// # Safety
    /// While the returned value lives, no thread may run an in-place
    /// operation on a tensor reachable from `value` (reading, and
    /// out-of-place operations that make new tensors, are fine), and
    /// nothing reachable from it may hold state that is unsafe to touch
    /// from two threads (a `Cell`, an `Rc`).
    pub unsafe fn new(value: &'a T) -> Self {
        Self(value)
    }

    /// The reference. A method, not a field, so that closures capture the
    /// `Shared` and not the reference inside it.
    pub fn get(&self) -> &'a T {
        self.0
    }
}

/// How many workers data-parallel work on `device` gets: this thread's
/// libtorch thread count on the CPU (each worker then runs one), one on a
/// GPU, whose kernels already fill it.
pub fn workers(device: tch::Device) -> usize {
    if device.is_cuda() {
        1
    } else {
        tch::get_num_threads().max(1) as usize
    }
}

/// Runs `job(k)` for `k` in `0..n` on `n` threads, each with one libtorch
/// thread and this thread's precision, and returns the results in order
/// (grad mode is a thread's own: a job that needs none says so itself).
/// While this thread records stage timers, the workers' are merged into it
/// ([`profile::merge`]).
/// With `n <= 1` the job runs here, on this thread's libtorch threads.
pub fn run<R: Send>(n: usize, job: impl Fn(usize) -> R + Sync) -> Vec<R> {
    if n <= 1 {
        return vec![job(0)];
    }
    let threads = tch::get_num_threads();
    let mode = precision::current();
    let recording = profile::recording();
    let results: Vec<(R, Vec<profile::Stage>)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..n)
            .map(|k| {
                let job = &job;
                scope.spawn(move || {
                    tch::set_num_threads(1);
                    precision::set(mode);
                    if recording {
                        let (r, _, stages) = profile::record(|| job(k));
                        (r, stages)
                    } else {
                        (job(k), Vec::new())
                    }
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e))).collect()
    });
    // libtorch keeps the last count set by any thread for threads that
    // start later; give it back this thread's.
    tch::set_num_threads(threads);
    results
        .into_iter()
        .map(|(r, stages)| {
            profile::merge(&stages, n as f64);
            r
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::{Device, Kind, Tensor};

    #[test]
    fn jobs_run_in_order_on_one_libtorch_thread_each_and_the_caller_keeps_its_own() {
        let before = tch::get_num_threads();
        let x = Tensor::arange(12, (Kind::Float, Device::Cpu)).view([4, 3]);
        // SAFETY: nothing writes into `x` while the jobs run.
        let shared = unsafe { Shared::new(&x) };
        let out = run(3, |k| {
            let row = shared.get().get(k as i64).sum(Kind::Float).double_value(&[]);
            (row, tch::get_num_threads())
        });
        assert_eq!(out, vec![(3.0, 1), (12.0, 1), (21.0, 1)]);
        assert_eq!(tch::get_num_threads(), before);
        assert_eq!(run(1, |k| k + 10), vec![10]);
    }
}
