//! The server's state machine: which job runs, and which requests are valid now.
//!
//! | from | event | to |
//! |---|---|---|
//! | `idle` | survey requested | `surveying` |
//! | `ready` | survey requested | `surveying` |
//! | `ready` | reconstruction requested | `reconstructing` |
//! | `error` | survey requested | `surveying` |
//! | `error`, a survey exists | reconstruction requested | `reconstructing` |
//! | `surveying` | survey done | `ready` |
//! | `reconstructing` | reconstruction done | `ready` |
//! | `surveying`, `reconstructing` | job failed | `error` (message kept) |
//! | `surveying`, `reconstructing` | any job requested | refused: 409 busy |
//! | `idle`, `error` without survey | reconstruction requested | refused: 409 no survey |
//!
//! A failed survey keeps the previous survey (the cell store writes atomically), so a
//! reconstruction stays possible after it when one existed. The server starts in `ready`
//! when the cell store already holds a survey, else in `idle`.

use serde::Serialize;

use crate::error::{ApiError, ServiceError};

/// The phase the server is in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// No survey yet; only a survey can start.
    Idle,
    /// An offline survey runs.
    Surveying,
    /// A survey exists and nothing runs.
    Ready,
    /// An online reconstruction runs.
    Reconstructing,
    /// The last job failed; see the message.
    Error,
}

impl std::fmt::Display for Phase {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Phase::Idle => "idle",
            Phase::Surveying => "surveying",
            Phase::Ready => "ready",
            Phase::Reconstructing => "reconstructing",
            Phase::Error => "error",
        })
    }
}

/// The two kinds of job.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum JobKind {
    /// Offline survey of the static objects.
    Survey,
    /// Online reconstruction (optionally for one object).
    Reconstruct,
}

/// The state machine. Pure: no I/O, so every transition is unit-tested.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Machine {
    phase: Phase,
    survey_available: bool,
    message: Option<String>,
    /// Number of jobs started so far (lets clients tell one job's end from the next).
    jobs_started: u64,
}

impl Machine {
    /// A machine in `ready` when a survey exists, else in `idle`.
    pub fn new(survey_available: bool) -> Self {
        Self {
            phase: if survey_available {
                Phase::Ready
            } else {
                Phase::Idle
            },
            survey_available,
            message: None,
            jobs_started: 0,
        }
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// True when a survey exists (from this run or the cell store).
    pub fn survey_available(&self) -> bool {
        self.survey_available
    }

    /// The last failure's message, while in `error`.
    pub fn message(&self) -> Option<&str> {
        self.message.as_deref()
    }

    /// Jobs started so far.
    pub fn jobs_started(&self) -> u64 {
        self.jobs_started
    }

    /// True when a job is running.
    pub fn busy(&self) -> bool {
        matches!(self.phase, Phase::Surveying | Phase::Reconstructing)
    }

    /// Whether `kind` may start now (what the page enables its buttons by).
    pub fn allows(&self, kind: JobKind) -> bool {
        self.check(kind).is_ok()
    }

    fn check(&self, kind: JobKind) -> Result<(), ApiError> {
        if self.busy() {
            return Err(ApiError::Busy { phase: self.phase });
        }
        if kind == JobKind::Reconstruct && !self.survey_available {
            return Err(ServiceError::NoSurvey.into());
        }
        Ok(())
    }

    /// Starts a job of `kind`, or says why not (409 busy, 409 no survey).
    pub fn start(&mut self, kind: JobKind) -> Result<(), ApiError> {
        self.check(kind)?;
        self.phase = match kind {
            JobKind::Survey => Phase::Surveying,
            JobKind::Reconstruct => Phase::Reconstructing,
        };
        self.message = None;
        self.jobs_started += 1;
        Ok(())
    }

    /// The running job finished well: back to `ready` (a survey now exists).
    /// Ignored when no job runs (a broken invariant is logged, not a panic).
    pub fn finish_ok(&mut self) {
        match self.phase {
            Phase::Surveying => self.survey_available = true,
            Phase::Reconstructing => {}
            other => {
                tracing::warn!("job finished while {other}; ignored");
                return;
            }
        }
        self.phase = Phase::Ready;
    }

    /// The running job failed with `message`: to `error`.
    pub fn finish_err(&mut self, message: impl Into<String>) {
        if !self.busy() {
            tracing::warn!("job failed while {}; ignored", self.phase);
            return;
        }
        self.phase = Phase::Error;
        self.message = Some(message.into());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refused(m: &mut Machine, kind: JobKind) -> ApiError {
        let before = m.clone();
        let err = m.start(kind).unwrap_err();
        assert_eq!(*m, before, "a refused start must not change the machine");
        err
    }

    #[test]
    fn idle_allows_only_survey() {
        let mut m = Machine::new(false);
        assert_eq!(m.phase(), Phase::Idle);
        assert!(m.allows(JobKind::Survey));
        assert!(!m.allows(JobKind::Reconstruct));
        assert_eq!(
            refused(&mut m, JobKind::Reconstruct),
            ApiError::Service(ServiceError::NoSurvey)
        );
    }

    #[test]
    fn survey_then_reconstruct_then_ready() {
        let mut m = Machine::new(false);
        m.start(JobKind::Survey).unwrap();
        assert_eq!(m.phase(), Phase::Surveying);
        assert!(!m.allows(JobKind::Survey) && !m.allows(JobKind::Reconstruct));
        m.finish_ok();
        assert_eq!(m.phase(), Phase::Ready);
        assert!(m.survey_available());
        m.start(JobKind::Reconstruct).unwrap();
        assert_eq!(m.phase(), Phase::Reconstructing);
        m.finish_ok();
        assert_eq!(m.phase(), Phase::Ready);
        assert_eq!(m.jobs_started(), 2);
    }

    #[test]
    fn busy_refuses_both_jobs_with_409() {
        let mut m = Machine::new(true);
        m.start(JobKind::Reconstruct).unwrap();
        for kind in [JobKind::Survey, JobKind::Reconstruct] {
            let err = refused(&mut m, kind);
            assert_eq!(
                err,
                ApiError::Busy {
                    phase: Phase::Reconstructing
                }
            );
            assert_eq!(err.status(), axum::http::StatusCode::CONFLICT);
        }
    }

    #[test]
    fn failure_keeps_message_and_previous_survey() {
        // Failed first survey: error, and still no reconstruction.
        let mut m = Machine::new(false);
        m.start(JobKind::Survey).unwrap();
        m.finish_err("frame unreadable");
        assert_eq!(m.phase(), Phase::Error);
        assert_eq!(m.message(), Some("frame unreadable"));
        assert!(!m.allows(JobKind::Reconstruct));
        assert!(m.allows(JobKind::Survey));
        // Failed reconstruction after a good survey: reconstruction still allowed.
        let mut m = Machine::new(true);
        m.start(JobKind::Reconstruct).unwrap();
        m.finish_err("no depth");
        assert_eq!(m.phase(), Phase::Error);
        assert!(m.allows(JobKind::Reconstruct));
        m.start(JobKind::Reconstruct).unwrap();
        assert_eq!(m.message(), None, "a new job clears the old message");
    }

    #[test]
    fn finish_without_job_is_ignored() {
        let mut m = Machine::new(false);
        m.finish_ok();
        m.finish_err("x");
        assert_eq!(m, Machine::new(false));
    }
}
