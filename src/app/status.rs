//! The app's status as JSON for browser tests and scripts (`lcl_status()`).
//!
//! The app writes a [`Status`] at the end of every frame into a thread-local
//! cell; the exported function reads it. wasm32 is single-threaded, so the
//! cell is the one place both sides share.

use std::cell::RefCell;

use serde::Serialize;

/// The walker part of the status.
#[derive(Clone, Debug, Default, Serialize)]
pub struct WalkerStatus {
    /// Completed strides.
    pub steps: usize,
    /// True once the walker fell.
    pub fallen: bool,
    /// The fall reason, if it fell.
    pub fall_reason: Option<String>,
    /// Simulated time, s.
    pub time: f64,
}

/// What the plots drew in the last frame.
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct Drawn {
    /// τ(q) arrows in the phase plot.
    pub phase_arrows: usize,
    /// ψ contour line segments in the phase plot.
    pub contour_lines: usize,
    /// Points of the learning curve (all three series).
    pub curve_points: usize,
    /// Points of the walker's trail in the phase plot.
    pub trail_points: usize,
}

/// Everything `lcl_status()` reports.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Status {
    /// True once the app has drawn a frame.
    pub ready: bool,
    /// The case matching the current slope and foot mass ("custom" otherwise).
    pub case: String,
    /// The walker's controller: "passive", "pf" or "unconstrained".
    pub param: String,
    /// Slope γ, rad.
    pub slope: f64,
    /// Foot mass m_f, kg.
    pub foot_mass: f64,
    /// True while the animation plays.
    pub playing: bool,
    /// True while PoWER runs.
    pub learning: bool,
    /// Completed PoWER iterations.
    pub iteration: usize,
    /// Noise-free return of the last iteration (or the initial policy).
    pub last_return: Option<f64>,
    /// Best noise-free return so far.
    pub best_return: Option<f64>,
    /// Basin-scan progress while fitting: (done, total).
    pub fitting: Option<(usize, usize)>,
    /// The walker.
    pub walker: WalkerStatus,
    /// The last error message, if any.
    pub error: Option<String>,
    /// 95th percentile of the last 120 frame intervals, ms.
    pub frame_ms_p95: Option<f64>,
    /// What the plots drew.
    pub drawn: Drawn,
}

thread_local! {
    static STATUS: RefCell<Status> = RefCell::new(Status::default());
}

/// Replaces the published status.
pub fn publish(status: Status) {
    STATUS.with(|s| *s.borrow_mut() = status);
}

/// The published status as JSON.
pub fn to_json() -> String {
    STATUS.with(|s| {
        serde_json::to_string(&*s.borrow()).unwrap_or_else(|_| {
            r#"{"ready":false,"error":"status serialization failed"}"#.to_owned()
        })
    })
}
