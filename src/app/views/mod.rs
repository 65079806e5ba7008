//! What the page draws: the walker on its slope, the phase plot with the
//! policy's field, the energy and torque plots, the learning curve, and the
//! bottom panel that lays the plots out. Drawing only: every number comes
//! from the lab.

mod help;
mod overlay;
mod phase_plot;
mod plot_key;
pub mod plots;
mod plots_panel;
mod walker_view;

pub use plots_panel::PlotsPanel;
pub use walker_view::walker_ui;
