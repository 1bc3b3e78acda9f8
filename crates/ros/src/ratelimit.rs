//! One log line per problem, rate-limited: a flood of bad samples costs a line per
//! reason every few seconds, with the count dropped since the last line.

use std::collections::HashMap;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Per-reason counters of dropped samples and when each was last logged.
#[derive(Debug)]
pub(crate) struct DropLog {
    every: Duration,
    state: Mutex<HashMap<&'static str, Entry>>,
}

#[derive(Debug)]
struct Entry {
    total: u64,
    unlogged: u64,
    last: Option<Instant>,
}

impl DropLog {
    /// At most one line per reason per `every`.
    pub(crate) fn new(every: Duration) -> Self {
        Self {
            every,
            state: Mutex::new(HashMap::new()),
        }
    }

    /// Counts one dropped sample for `reason`; logs `detail` (a warning) when this reason
    /// was not logged within the period. Returns whether it logged.
    pub(crate) fn drop(&self, reason: &'static str, detail: impl FnOnce() -> String) -> bool {
        let mut state = self.state.lock().unwrap_or_else(|e| e.into_inner());
        let e = state.entry(reason).or_insert(Entry {
            total: 0,
            unlogged: 0,
            last: None,
        });
        e.total += 1;
        e.unlogged += 1;
        let now = Instant::now();
        if e.last.is_some_and(|t| now.duration_since(t) < self.every) {
            return false;
        }
        tracing::warn!(
            reason,
            dropped = e.unlogged,
            total = e.total,
            "dropped a sample: {}",
            detail()
        );
        e.unlogged = 0;
        e.last = Some(now);
        true
    }

    /// Samples dropped so far, by reason, sorted.
    pub(crate) fn totals(&self) -> Vec<(&'static str, u64)> {
        let state = self.state.lock().unwrap_or_else(|e| e.into_inner());
        let mut v: Vec<_> = state.iter().map(|(k, e)| (*k, e.total)).collect();
        v.sort();
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flood_logs_once_per_period() {
        let log = DropLog::new(Duration::from_secs(60));
        let logged = (0..1000)
            .filter(|_| log.drop("bad cdr", String::new))
            .count();
        assert_eq!(logged, 1);
        assert!(log.drop("wrong encoding", String::new));
        assert_eq!(log.totals(), [("bad cdr", 1000), ("wrong encoding", 1)]);
    }
}
