//! Progress bars on a terminal (indicatif, on stderr): a counter for commands that run many
//! cases (`calibrate`, `paper`, `ride-limit`), and a simulated-time bar for a `simulate` run
//! that takes longer than a second. Nothing is drawn when stderr is not a terminal.

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::time::{Duration, Instant};
use trackride_core::{Observer, Sample};

/// Whether bars can be drawn.
pub fn on_terminal() -> bool {
    std::io::stderr().is_terminal()
}

/// A bar counting `len` `units` (e.g. "runs"), or None off a terminal.
pub fn counter(len: u64, units: &str) -> Option<ProgressBar> {
    if !on_terminal() {
        return None;
    }
    let bar = ProgressBar::new(len);
    let template =
        format!("{{bar:40}} {{pos}}/{{len}} {units}  {{elapsed_precise}}  ETA {{eta}}  {{msg}}");
    bar.set_style(
        ProgressStyle::with_template(&template).unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    Some(bar)
}

/// A run's progress in simulated seconds, shown once the run has taken `DELAY`.
pub struct RunProgress {
    total_s: f64,
    started: Instant,
    enabled: bool,
    samples: u32,
    bar: Option<ProgressBar>,
}

/// Runs shorter than this in wall time show no bar.
const DELAY: Duration = Duration::from_secs(1);
/// Samples between looks at the clock.
const EVERY: u32 = 256;

impl RunProgress {
    pub fn new(total_s: f64) -> RunProgress {
        RunProgress {
            total_s,
            started: Instant::now(),
            enabled: on_terminal(),
            samples: 0,
            bar: None,
        }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

impl Observer for RunProgress {
    fn observe(&mut self, s: &Sample<'_>) {
        self.samples = self.samples.wrapping_add(1);
        if !self.enabled || !self.samples.is_multiple_of(EVERY) {
            return;
        }
        let bar = match &self.bar {
            Some(b) => b,
            None if self.started.elapsed() >= DELAY => {
                let b = ProgressBar::new((self.total_s * 10.0).round() as u64);
                b.set_style(
                    ProgressStyle::with_template(
                        "{bar:40} {msg} simulated  {elapsed_precise}  ETA {eta}",
                    )
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
                );
                self.bar.insert(b)
            }
            None => return,
        };
        bar.set_position((s.t_s * 10.0) as u64);
        bar.set_message(format!("{:.1} of {:.1} s", s.t_s, self.total_s));
    }
}
