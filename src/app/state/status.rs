//! The app's status as JSON for browser tests and scripts (`lcl_status()`):
//! what it shows, how it runs, and where it drew its panels.

use std::collections::BTreeMap;

use serde::Serialize;

/// The period-one cycle the page shows (the return map's verdict): its
/// period from where the walker settles, its stability and largest |λ| from
/// the stride map's fixed point, as `lcl gait` and `lcl reproduce` find them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CycleStatus {
    /// Where the walker settles: 1, 2, 4 or 8 heel strikes; null if none of those.
    pub period: Option<usize>,
    /// Every eigenvalue of the stride map's Jacobian at x* inside the unit circle.
    pub stable: bool,
    /// The largest |λ|.
    pub max_abs_eigenvalue: f64,
}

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
    /// Tiles of the ψ heatmap (0 when it is off).
    pub heatmap_tiles: usize,
    /// Points the phase portrait drew (trajectory, jumps, cycle, current state).
    pub portrait_points: usize,
    /// Points the return map drew (the strides' points, the slope-one line's ends, θ*, the attractor's).
    pub return_map_points: usize,
    /// Points of the convergence plot: one per stride since the walker's last reset or push.
    pub convergence_points: usize,
    /// Stance phases the work plot drew (lesson 6).
    pub work_steps: usize,
}

/// The open lesson (lessons mode).
#[derive(Clone, Debug, Default, Serialize)]
pub struct LessonStatus {
    /// 0-based index.
    pub index: usize,
    /// Lessons in the track.
    pub count: usize,
    /// A stable name.
    pub id: String,
    /// The title.
    pub title: String,
    /// Whether its task is done.
    pub task_done: bool,
    /// Its question: `{question, choices, chosen, revealed}` (`chosen` null
    /// or an index; `revealed` true once the run has shown the answer, with
    /// `answer` and `why` then).
    pub prediction: crate::app::lessons::PredictionView,
}

/// Everything `lcl_status()` reports.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Status {
    /// True once the app has drawn a frame.
    pub ready: bool,
    /// "lessons" or "lab".
    pub mode: String,
    /// The open lesson in lessons mode, null in the lab.
    pub lesson: Option<LessonStatus>,
    /// When the first frame was done, ms after navigation start (`performance.now()`).
    pub first_frame_ms: Option<f64>,
    /// The case matching the current slope and foot mass ("custom" otherwise).
    pub case: String,
    /// The walker's controller: "passive", "pf" or "unconstrained".
    pub param: String,
    /// Slope γ, rad.
    pub slope: f64,
    /// Foot mass m_f, kg.
    pub foot_mass: f64,
    /// σ²_start of the next learning run (the variance slider).
    pub variance: f64,
    /// The share link of the current settings.
    pub share_link: String,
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
    /// Progress of a fit (basin scan, then least squares): (done, total) per mille.
    pub fitting: Option<(usize, usize)>,
    /// Progress of a basin scan on its own: (scanned, total) start states.
    pub basin_scan: Option<(usize, usize)>,
    /// The walker.
    pub walker: WalkerStatus,
    /// The last error message, if any.
    pub error: Option<String>,
    /// Frames drawn since the page opened.
    pub frames: u64,
    /// 95th percentile of the last 120 frame intervals, ms.
    pub frame_ms_p95: Option<f64>,
    /// 95th percentile of the app's own work per frame (`App::ui`), ms.
    pub work_ms_p95: Option<f64>,
    /// The longest of the app's own work per frame over the last 120 frames, ms.
    pub work_ms_max: Option<f64>,
    /// The wasm module's linear memory, bytes (0 natively).
    pub wasm_memory_bytes: usize,
    /// The wasm heap's bytes in use at the end of the app's frame: allocated
    /// and not yet freed (0 natively).
    pub wasm_heap_bytes: usize,
    /// The learning web worker 0's wasm heap in use when it last sent
    /// iterations, bytes (none without workers).
    pub learn_worker_heap_bytes: Option<usize>,
    /// How long each region took to draw in the last frame, ms (what the
    /// app's own work per frame is spent on).
    pub work_parts_ms: BTreeMap<String, f64>,
    /// What the plots drew.
    pub drawn: Drawn,
    /// The visible notice (ignored URL settings), if any.
    pub notice: Option<String>,
    /// The last export/import message.
    pub file_note: Option<String>,
    /// After a slope/foot-mass change with a policy: "pending", "walks",
    /// "falls" or "error"; null without such a notice.
    pub model_change: Option<String>,
    /// Earlier learning runs kept (replaced or imported).
    pub earlier_runs: usize,
    /// Trials of the current learning run (0 without one).
    pub trials: usize,
    /// Median time of one PoWER iteration in the page, ms: the sum of its
    /// slices, or with web workers the wall time between iterations.
    pub power_iteration_ms: Option<f64>,
    /// Web workers running the current run's episodes (0: the page itself).
    pub workers: usize,
    /// Why the workers stopped, if they did.
    pub workers_note: Option<String>,
    /// Learning episodes the last frame ran (adapted to the frame budget;
    /// more than a batch + 1 means the frame spanned an iteration end); with
    /// web workers, the episodes of the iterations it completed from their shares.
    pub episodes_last_frame: Option<usize>,
    /// Where panels and some controls were drawn in the last frame, as
    /// `[x, y, width, height]` in CSS px from the canvas' top left (browser
    /// tests click by these positions).
    pub layout: BTreeMap<String, [f32; 4]>,
    /// The data bounds of some plots, `[x_min, x_max, y_min, y_max]`, drawn in
    /// the plot area `layout[NAME + "_area"]` (browser tests click data points).
    pub plot_bounds: BTreeMap<String, [f64; 4]>,
    /// The cycle and its verdict as the page shows them; null while they are
    /// computed (or the walker's model has none).
    pub cycle: Option<CycleStatus>,
    /// "dark" or "light".
    pub theme: String,
    /// The browser asked for reduced motion: the walker moves only after Play.
    pub reduced_motion: bool,
    /// egui's zoom factor on top of the browser's (a pinch on a touch
    /// screen changes it; the browser's own zoom does not), 1 natively.
    pub zoom_factor: f32,
}
