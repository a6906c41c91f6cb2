//! A progress line for long refinements: on a terminal only, unless `-Q`,
//! and only once a run has taken a second (a quick run prints nothing).

use std::time::{Duration, Instant};

use petal_refine::{RefineError, Refiner, Report};

/// How often (in steps) the clock is read and the line redrawn: a step
/// takes about a microsecond, so this is about every millisecond.
const STEPS_PER_LOOK: u64 = 1024;

/// Whether a run should show progress: not under `-Q`, and only on a
/// terminal (a pipe or a file gets none).
pub(super) fn wanted(quiet: bool, stderr_is_terminal: bool) -> bool {
    !quiet && stderr_is_terminal
}

/// Runs `refiner` to the end; with `show`, a progress line on stderr once
/// a second has passed (cleared when the run ends).
pub(super) fn run(refiner: &mut Refiner, show: bool) -> Result<Report, RefineError> {
    let start = Instant::now();
    let mut line = Line::default();
    let mut steps = 0u64;
    while refiner.step()?.is_some() {
        steps += 1;
        if show && steps % STEPS_PER_LOOK == 0 && start.elapsed() > Duration::from_secs(1) {
            line.draw(refiner.steiner_count(), refiner.queued(), start.elapsed());
        }
    }
    line.clear();
    Ok(refiner.report())
}

#[cfg(feature = "progress")]
#[derive(Default)]
struct Line(Option<indicatif::ProgressBar>);

#[cfg(feature = "progress")]
impl Line {
    fn draw(&mut self, steiner: usize, queued: usize, elapsed: Duration) {
        let bar = self.0.get_or_insert_with(|| {
            let bar = indicatif::ProgressBar::new_spinner().with_elapsed(elapsed);
            if let Ok(style) = indicatif::ProgressStyle::with_template(
                "{spinner} refining: {pos} Steiner points, {msg} [{elapsed}]",
            ) {
                bar.set_style(style);
            }
            bar.enable_steady_tick(Duration::from_millis(120));
            bar
        });
        bar.set_position(steiner as u64);
        bar.set_message(format!("{queued} queued"));
    }

    fn clear(&mut self) {
        if let Some(bar) = self.0.take() {
            bar.finish_and_clear();
        }
    }
}

/// Without the `progress` feature: no line.
#[cfg(not(feature = "progress"))]
#[derive(Default)]
struct Line;

#[cfg(not(feature = "progress"))]
impl Line {
    fn draw(&mut self, _steiner: usize, _queued: usize, _elapsed: Duration) {}
    fn clear(&mut self) {}
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn progress_only_on_a_terminal_and_not_when_quiet() {
        assert!(wanted(false, true));
        assert!(!wanted(true, true));
        assert!(!wanted(false, false));
        assert!(!wanted(true, false));
    }

    #[test]
    fn a_run_with_progress_reports_as_a_plain_run() {
        use petal_mesh::{DVec2, Mesh};
        let square =
            [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(|(x, y)| DVec2::new(x, y));
        let options = petal_refine::Options {
            min_angle: Some(30.0),
            max_area: Some(1e-3),
            ..Default::default()
        };
        let refine = |show| {
            let mesh = Mesh::delaunay(&square).unwrap().mesh;
            let mut refiner = Refiner::new(mesh, options).unwrap();
            run(&mut refiner, show).unwrap()
        };
        assert_eq!(refine(true), refine(false));
    }
}
