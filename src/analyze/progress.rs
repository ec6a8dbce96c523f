//! A progress bar on stderr for long runs, only when stderr is a terminal.
//!
//! Nothing is drawn for the first half second, nor when the run looks like
//! finishing within about a second; then the bar is redrawn at most ten
//! times a second and erased at the end, so piped output never sees it.

use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

/// Time checks happen every this many samples.
const CHECK_EVERY: usize = 1024;
/// Nothing before this.
const GRACE: Duration = Duration::from_millis(500);
/// Not for runs expected to be shorter.
const LONG_RUN: Duration = Duration::from_secs(1);
const REDRAW: Duration = Duration::from_millis(100);
const WIDTH: usize = 30;

/// Progress over `total` samples.
pub struct Progress {
    enabled: bool,
    total: usize,
    start: Instant,
    last_draw: Option<Instant>,
    label: String,
    /// what is counted, plural
    unit: &'static str,
}

impl Progress {
    /// A bar that draws only if stderr is a terminal.
    pub fn new(total: usize, label: &str) -> Self {
        Self::with_terminal(total, label, std::io::stderr().is_terminal())
    }

    /// A bar that draws if `terminal`.
    pub fn with_terminal(total: usize, label: &str, terminal: bool) -> Self {
        Progress {
            enabled: terminal && total > 0,
            total,
            start: Instant::now(),
            last_draw: None,
            label: label.to_owned(),
            unit: "samples",
        }
    }

    /// Counting `unit` (plural) rather than samples.
    pub fn counting(mut self, unit: &'static str) -> Self {
        self.unit = unit;
        self
    }

    /// `done` samples are finished.
    pub fn tick(&mut self, done: usize) {
        if !self.enabled || !done.is_multiple_of(CHECK_EVERY) || done >= self.total {
            return;
        }
        let now = Instant::now();
        let elapsed = now.duration_since(self.start);
        if self.last_draw.is_none() {
            if elapsed < GRACE {
                return;
            }
            let expected = elapsed.mul_f64(self.total as f64 / done as f64);
            if expected < LONG_RUN {
                return;
            }
        } else if self.last_draw.is_some_and(|t| now.duration_since(t) < REDRAW) {
            return;
        }
        self.last_draw = Some(now);
        let fraction = done as f64 / self.total as f64;
        let filled = ((fraction * WIDTH as f64) as usize).min(WIDTH);
        let remaining = elapsed.mul_f64((1.0 - fraction) / fraction.max(1e-9));
        let bar: String = "#".repeat(filled) + &"-".repeat(WIDTH - filled);
        let mut err = std::io::stderr().lock();
        let _ = write!(
            err,
            "\r\x1b[2K{} [{bar}] {:>3}% {done}/{} {}, {:.0} s left",
            self.label,
            (fraction * 100.0) as u32,
            self.total,
            self.unit,
            remaining.as_secs_f64().ceil()
        );
        let _ = err.flush();
    }

    /// Erases the bar, if it was drawn.
    pub fn finish(&mut self) {
        if self.last_draw.take().is_some() {
            let mut err = std::io::stderr().lock();
            let _ = write!(err, "\r\x1b[2K");
            let _ = err.flush();
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}
