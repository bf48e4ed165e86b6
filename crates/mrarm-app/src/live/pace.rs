//! How the live run keeps to the wall clock: the simulated time each frame wanted (the frame's
//! interval times the speed) against what it advanced, both smoothed over about a second, so
//! that the page can say when the computer cannot keep up, and why.

/// Longest frame interval [s] the run keeps to the wall clock through (4 frames per second).
/// A longer frame (a slower machine, or a page that was hidden) advances this much and falls
/// behind.
pub const MAX_FRAME_DT: f64 = 0.25;

/// Share of a frame's interval the simulation may compute for [-]; the rest is the UI's.
pub const CPU_SHARE: f64 = 0.6;

/// Below this ratio of advanced to wanted simulated time the run counts as behind [-].
pub const KEEPING_UP: f64 = 0.95;

/// Time constant of the smoothing [s of wall-clock time].
const SMOOTHING: f64 = 1.0;

/// Why a frame advanced less than it wanted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Limit {
    /// It did not: the run keeps up.
    #[default]
    None,
    /// The frame interval exceeded [`MAX_FRAME_DT`]: the frame rate is too low.
    FrameRate,
    /// The simulation spent its share of the frame ([`CPU_SHARE`]): the computer is too slow for
    /// this model at this speed.
    Cpu,
}

/// The smoothed pace of the live run.
#[derive(Clone, Copy, Debug, Default)]
pub struct Pace {
    wanted: f64,
    done: f64,
    fps: f64,
    /// What limited the latest frame that fell behind.
    pub limit: Limit,
    /// The interval of the latest frame that fell behind for its length [s].
    long_frame: f64,
}

impl Pace {
    /// Records one running frame: `interval` [s] of wall-clock time since the last one, `wanted`
    /// and `done` [s] of simulated time.
    pub fn add(&mut self, interval: f64, wanted: f64, done: f64, limit: Limit) {
        let keep = (-interval.max(0.0) / SMOOTHING).exp();
        self.wanted = self.wanted * keep + wanted;
        self.done = self.done * keep + done;
        if interval > 0.0 {
            let fps = 1.0 / interval;
            self.fps = if self.fps > 0.0 {
                self.fps * keep + fps * (1.0 - keep)
            } else {
                fps
            };
        }
        if done < wanted * KEEPING_UP {
            self.limit = limit;
            if limit == Limit::FrameRate {
                self.long_frame = interval;
            }
        }
    }

    /// Forgets the past (after a pause, a reset or a change of speed).
    pub fn clear(&mut self) {
        *self = Pace::default();
    }

    /// Simulated time advanced per simulated time wanted, smoothed [-] (1 when nothing is
    /// recorded).
    pub fn ratio(&self) -> f64 {
        if self.wanted > 1e-12 {
            (self.done / self.wanted).min(1.0)
        } else {
            1.0
        }
    }

    /// Frames per second, smoothed [1/s] (0 when nothing is recorded).
    pub fn fps(&self) -> f64 {
        self.fps
    }

    /// The note the page shows while the run is behind the wall clock, or `None` while it keeps
    /// up.
    pub fn behind(&self) -> Option<String> {
        let r = self.ratio();
        if r >= KEEPING_UP {
            return None;
        }
        let why = match self.limit {
            // a low frame rate, or one long pause between frames at an otherwise good rate
            Limit::FrameRate if self.fps < 1.0 / MAX_FRAME_DT => format!(
                "{:.1} frames per second is below the {:.0} the simulation keeps up with",
                self.fps,
                1.0 / MAX_FRAME_DT
            ),
            Limit::FrameRate => format!(
                "a pause of {:.2} s between two frames, longer than the {:.2} s a frame makes up",
                self.long_frame, MAX_FRAME_DT
            ),
            Limit::Cpu | Limit::None => format!(
                "the simulation needs more than {:.0} % of each frame on this computer",
                CPU_SHARE * 100.0
            ),
        };
        Some(format!(
            "behind the wall clock: {r:.2}× the chosen speed ({why})"
        ))
    }
}
