//! The walker on screen: one walker on one model, stepped one stride at a time
//! by the core ([`WalkerSim`]), and the clock that plays its strides back.

mod fall_words;
mod footprints;
mod history;
mod playback;
mod sim;
mod stepping;
mod stride;

pub use fall_words::fall_words;
pub use footprints::{Footprints, MAX_FOOTPRINTS};
pub use history::{HISTORY_STRIDES, MAX_HEEL_STRIKES, PHASE_HISTORY, StrideRecord};
pub use playback::{MAX_SPEED, MIN_SPEED, Playback};
pub use sim::WalkerSim;
pub use stride::{SAMPLE_DT, Stride};
