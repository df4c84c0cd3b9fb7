//! Progress: a bar on a terminal; without one (a Slurm task, a CI log, a pipe) a line to stderr
//! every few seconds with units done / total, rate and ETA; nothing with `--quiet`.
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Seconds between two progress lines without a terminal.
pub const LINE_INTERVAL: Duration = Duration::from_secs(5);

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Hidden,
    Bar,
    Lines,
}

/// Progress reporting policy of a run.
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    mode: Mode,
}

impl Progress {
    /// Bars when stderr is a terminal, lines every [`LINE_INTERVAL`] otherwise; nothing when
    /// `quiet`.
    pub fn new(quiet: bool) -> Progress {
        let mode = match (quiet, std::io::stderr().is_terminal()) {
            (true, _) => Mode::Hidden,
            (false, true) => Mode::Bar,
            (false, false) => Mode::Lines,
        };
        Progress { mode }
    }

    /// No progress at all.
    pub fn hidden() -> Progress {
        Progress { mode: Mode::Hidden }
    }

    /// The progress of `len` units of stage `name`.
    pub fn bar(&self, name: &str, len: usize) -> StageProgress {
        let bar = match self.mode {
            Mode::Bar => {
                let bar = ProgressBar::new(len as u64);
                if let Ok(style) = ProgressStyle::with_template("{prefix:>10} [{bar:40}] {pos}/{len} {elapsed}") {
                    bar.set_style(style.progress_chars("=> "));
                }
                bar.set_prefix(name.to_owned());
                bar
            }
            _ => ProgressBar::with_draw_target(Some(len as u64), ProgressDrawTarget::hidden()),
        };
        let now = Instant::now();
        StageProgress { bar, lines: self.mode == Mode::Lines, name: name.to_owned(), len: len as u64, done: AtomicU64::new(0), started: now, last_line: Mutex::new(None) }
    }
}

/// Progress of one stage's units (thread-safe).
#[derive(Debug)]
pub struct StageProgress {
    bar: ProgressBar,
    lines: bool,
    name: String,
    len: u64,
    done: AtomicU64,
    started: Instant,
    /// When the last line was printed (`None`: none yet).
    last_line: Mutex<Option<Instant>>,
}

/// A duration for people: `0.42 s`, `12.3 s`, `2 min 05 s`, `1 h 02 min`.
pub fn duration_text(seconds: f64) -> String {
    if !seconds.is_finite() || seconds < 0.0 {
        return "unknown".to_owned();
    }
    if seconds < 10.0 {
        return format!("{seconds:.2} s");
    }
    if seconds < 60.0 {
        return format!("{seconds:.1} s");
    }
    let whole = seconds.round() as u64;
    if whole < 3600 {
        return format!("{} min {:02} s", whole / 60, whole % 60);
    }
    format!("{} h {:02} min", whole / 3600, (whole % 3600) / 60)
}

/// `37/128 units (29 %), 1.90 units/s, ETA 48 s` after `elapsed`.
pub fn line_text(done: u64, len: u64, elapsed: Duration) -> String {
    let secs = elapsed.as_secs_f64();
    let rate = if secs > 0.0 { done as f64 / secs } else { 0.0 };
    let percent = if len > 0 { 100.0 * done as f64 / len as f64 } else { 100.0 };
    let eta = if rate > 0.0 { format!("{:.0} s", (len.saturating_sub(done)) as f64 / rate) } else { "unknown".to_owned() };
    format!("{done}/{len} units ({percent:.0} %), {rate:.2} units/s, ETA {eta}")
}

impl StageProgress {
    /// `n` more units done.
    pub fn inc(&self, n: u64) {
        self.bar.inc(n);
        let done = self.done.fetch_add(n, Ordering::Relaxed) + n;
        if !self.lines {
            return;
        }
        let now = Instant::now();
        let Ok(mut last) = self.last_line.lock() else { return };
        let since = now.duration_since(last.unwrap_or(self.started));
        if since >= LINE_INTERVAL {
            *last = Some(now);
            eprintln!("rockfrag: {}: {}", self.name, line_text(done, self.len, now.duration_since(self.started)));
        }
    }

    /// The stage is done: the bar is cleared; without a terminal a last line says how many
    /// units were done in how long (every stage with units leaves one line in a batch log).
    pub fn finish_and_clear(&self) {
        self.bar.finish_and_clear();
        if self.lines && self.len > 0 {
            let done = self.done.load(Ordering::Relaxed);
            eprintln!("rockfrag: {}: done, {}", self.name, line_text(done, self.len, self.started.elapsed()));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // rate = done / elapsed; ETA = remaining / rate (closed forms).
    #[test]
    fn duration_text_units() {
        // hand-computed: 125 s = 2 min 5 s; 3720 s = 1 h 2 min
        assert_eq!(duration_text(0.4167), "0.42 s");
        assert_eq!(duration_text(12.34), "12.3 s");
        assert_eq!(duration_text(125.0), "2 min 05 s");
        assert_eq!(duration_text(3720.0), "1 h 02 min");
        assert_eq!(duration_text(f64::NAN), "unknown");
    }

    #[test]
    fn line_rate_and_eta() {
        assert_eq!(line_text(37, 128, Duration::from_secs(20)), "37/128 units (29 %), 1.85 units/s, ETA 49 s");
        assert_eq!(line_text(0, 10, Duration::from_secs(3)), "0/10 units (0 %), 0.00 units/s, ETA unknown");
    }
}
