//! What the page draws: the walker on its slope, the phase plot with the
//! policy's field, the energy and torque plots, the learning curve, and the
//! bottom panel that lays the plots out. Drawing only: every number comes
//! from the lab.

mod angle_marks;
mod help;
mod overlay;
mod phase_plot;
mod plot_key;
pub mod plots;
mod plots_panel;
// The portrait and the return map wait for the shell to place them.
#[allow(dead_code)]
mod portrait;
#[allow(dead_code)]
mod return_map;
mod walker_view;

pub use plots_panel::PlotsPanel;
#[allow(unused_imports)]
pub use portrait::{PortraitInputs, PortraitVar, portrait_ui};
#[allow(unused_imports)]
pub use return_map::{ReturnMapInputs, return_map_ui};
pub use walker_view::{WalkerViewOptions, walker_ui};
