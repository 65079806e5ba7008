//! Work that spans many frames: the basin scan and least-squares fit in slices
//! ([`FitJob`]), PoWER learning in slices or in web workers ([`LearnJob`]),
//! how much of a frame learning may take ([`FrameBudget`]), the passive gait
//! analysis with its bifurcation diagram ([`GaitJob`]), and the policy's
//! overlay for the plots ([`OverlayBuild`], cached by [`OverlayCache`]).

mod attractor;
mod attractor_cache;
mod attractor_search;
mod control;
mod cycle;
mod fit_job;
mod frame_budget;
mod gait_job;
mod learn_job;
mod overlay;
mod overlay_cache;
mod period_one;
mod refresh;
mod remote;
mod scan_job;
mod sliced_cache;
mod trial;
mod trials;
mod worker_link;

pub use crate::job::Budget;
pub use attractor::{Attractor, MAX_TRANSIENT, PERIOD_TOLERANCE, PERIODS, period_of};
pub use attractor_cache::AttractorCache;
pub use attractor_search::AttractorSearch;
pub use control::{Control, ControlRef};
pub use cycle::{Cycle, CycleCache, CycleJob, ORBIT_SAMPLE_DT};
pub use fit_job::{FitJob, PROGRESS_TOTAL};
pub use frame_budget::{FAST_BUDGET_MS, FAST_MAX_BUDGET_MS, FRAME_BUDGET_MS, FrameBudget};
pub use gait_job::{
    BIFURCATION_RECORDED, BIFURCATION_TRANSIENT, Bifurcation, GaitAnalysis, GaitJob, slope_count,
};
pub use learn_job::LearnJob;
pub use overlay::{ARROW_NODES, CONTOUR_LEVELS, CONTOUR_NODES, Overlay, OverlayBuild, overlay_box};
pub use overlay_cache::{OverlayCache, PfBudget};
pub use period_one::{PeriodOneSearch, period_one};
pub use refresh::{REFRESH_CALLS, SETTLE_CALLS};
pub use scan_job::ScanJob;
pub use sliced_cache::{CacheJob, SlicedCache};
pub use trial::CurvePoint;
pub use worker_link::{Incoming, MAX_WORKERS, WorkerLink, WorkerMessage};
