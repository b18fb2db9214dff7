//! Opt-in stage timers for `neuform bench --which profile`: where the
//! network's time goes (matrix products, attention, gathers, ...), measured
//! on the real forward pass rather than on a copy of it.
//!
//! libtorch's CPU operations return when their result is computed (their
//! intra-op threads are joined), so wall-clock spans around them are the
//! operations' own time. Spans are off unless [`record`] runs the closure;
//! off, a span costs one thread-local read.

use std::cell::RefCell;
use std::time::{Duration, Instant};

/// Per stage: its name, total time and number of spans.
type Totals = Vec<(&'static str, Duration, u64)>;

thread_local! {
    static STAGES: RefCell<Option<Totals>> = const { RefCell::new(None) };
}

/// A running stage; its time is added to the stage's total when dropped.
pub struct Span {
    name: &'static str,
    start: Option<Instant>,
}

/// Starts timing `name` (a no-op unless recording). Spans must not overlap
/// in one thread, or their times are counted twice.
pub fn span(name: &'static str) -> Span {
    let on = STAGES.with(|s| s.borrow().is_some());
    Span { name, start: on.then(Instant::now) }
}

impl Drop for Span {
    fn drop(&mut self) {
        if let Some(start) = self.start {
            let elapsed = start.elapsed();
            STAGES.with(|s| {
                if let Some(stages) = s.borrow_mut().as_mut() {
                    match stages.iter_mut().find(|(n, _, _)| *n == self.name) {
                        Some(entry) => {
                            entry.1 += elapsed;
                            entry.2 += 1;
                        }
                        None => stages.push((self.name, elapsed, 1)),
                    }
                }
            });
        }
    }
}

/// One stage's total: its name, seconds and number of spans.
#[derive(Clone, Debug, PartialEq)]
pub struct Stage {
    pub name: &'static str,
    pub seconds: f64,
    pub calls: u64,
}

/// Runs `f` with the stage timers on and returns its result, the wall time
/// of the whole call and the stages in the order they first ran.
pub fn record<T>(f: impl FnOnce() -> T) -> (T, f64, Vec<Stage>) {
    STAGES.with(|s| *s.borrow_mut() = Some(Vec::new()));
    let t = Instant::now();
    let out = f();
    let total = t.elapsed().as_secs_f64();
    let stages = STAGES.with(|s| s.borrow_mut().take()).unwrap_or_default();
    let stages = stages.into_iter().map(|(name, d, calls)| Stage { name, seconds: d.as_secs_f64(), calls }).collect();
    (out, total, stages)
}

/// Whether this thread is recording ([`record`]).
pub fn recording() -> bool {
    STAGES.with(|s| s.borrow().is_some())
}

/// Adds `stages` (a worker's, [`crate::parallel::run`]), their times
/// divided by `divisor`, to what this thread is recording: split over `n`
/// workers, a stage counts the mean of their times, which is its share of
/// the wall time when the workers are balanced.
pub fn merge(stages: &[Stage], divisor: f64) {
    STAGES.with(|s| {
        if let Some(totals) = s.borrow_mut().as_mut() {
            for st in stages {
                let d = Duration::from_secs_f64(st.seconds / divisor);
                match totals.iter_mut().find(|(n, _, _)| *n == st.name) {
                    Some(entry) => {
                        entry.1 += d;
                        entry.2 += st.calls;
                    }
                    None => totals.push((st.name, d, st.calls)),
                }
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spans_count_only_while_recording() {
        drop(span("outside"));
        let ((), total, stages) = record(|| {
            for _ in 0..3 {
                let _s = span("sleep");
                std::thread::sleep(Duration::from_millis(2));
            }
        });
        assert_eq!(stages.len(), 1);
        assert_eq!(stages[0].name, "sleep");
        assert_eq!(stages[0].calls, 3);
        assert!(stages[0].seconds >= 0.006 && stages[0].seconds <= total);
        // Off again afterwards.
        drop(span("after"));
        let ((), _, stages) = record(|| ());
        assert!(stages.is_empty());
    }
}
