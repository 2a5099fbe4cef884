//! Progress of long runs on stderr: a bar on a terminal, lines otherwise.

/// A progress bar on stderr (drawn only when stderr is a terminal).
pub fn progress(len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    if let Ok(style) = indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} eta {eta}") {
        bar.set_style(style);
    }
    bar.set_message(what.to_string());
    bar
}

/// Seconds between two progress lines of a long run when stderr is not a terminal; the
/// environment variable `TRACKRIDE_PROGRESS_INTERVAL_S` changes it (for tests).
pub const PROGRESS_LINE_INTERVAL_S: f64 = 5.0;

/// Progress of one long integration on stderr: on a terminal the indicatif bar (after the
/// first second); otherwise a line every [`PROGRESS_LINE_INTERVAL_S`] seconds, e.g.
/// `transient: t = 2.31 of 6.00 s simulated, 1.2e6 steps, 12 s elapsed` (a run shorter than
/// that prints none). Feed it the library's [`trackride::transient::integrate::Progress`].
pub struct RunProgress {
    what: &'static str,
    terminal: bool,
    interval_s: f64,
    bar: indicatif::ProgressBar,
    shown: bool,
    next_line_s: f64,
}

impl RunProgress {
    /// Progress of the run called `what` (the line's prefix).
    pub fn new(what: &'static str) -> Self {
        use std::io::IsTerminal;
        let interval_s = std::env::var("TRACKRIDE_PROGRESS_INTERVAL_S")
            .ok()
            .and_then(|v| v.parse::<f64>().ok())
            .filter(|v| v.is_finite() && *v >= 0.0)
            .unwrap_or(PROGRESS_LINE_INTERVAL_S);
        let bar = indicatif::ProgressBar::hidden();
        bar.set_length(1000);
        RunProgress {
            what,
            terminal: std::io::stderr().is_terminal(),
            interval_s,
            bar,
            shown: false,
            next_line_s: interval_s,
        }
    }

    /// Reports `p`.
    pub fn update(&mut self, p: &trackride::transient::integrate::Progress) {
        if self.terminal {
            // Only runs longer than a second get a bar.
            if !self.shown && p.elapsed_s > 1.0 {
                self.bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
                self.shown = true;
            }
            self.bar.set_position((1000.0 * p.time_s / p.end_s.max(f64::MIN_POSITIVE)) as u64);
        } else if p.elapsed_s >= self.next_line_s {
            eprintln!(
                "{}: t = {:.2} of {:.2} s simulated, {} steps, {:.1} s elapsed",
                self.what,
                p.time_s,
                p.end_s,
                trackride::transient::stiffness::short(p.steps as f64),
                p.elapsed_s
            );
            while self.next_line_s <= p.elapsed_s {
                self.next_line_s += self.interval_s.max(1e-3);
            }
        }
    }

    /// Clears the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
