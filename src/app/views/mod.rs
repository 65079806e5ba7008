//! What the page draws: the walker on its slope, the phase plot with the
//! policy's field, the energy and torque plots, the learning curve, and the
//! bottom panel that lays the plots out. Drawing only: every number comes
//! from the lab.

mod basin_plot;
mod bifurcation_plot;
mod help;
mod overlay;
mod phase_plot;
mod plot_area;
mod plot_key;
pub mod plots;
mod portrait;
mod return_map;
mod walker_view;

pub use basin_plot::basin_plot_ui;
pub use bifurcation_plot::bifurcation_plot_ui;
pub use plot_area::PlotArea;
pub use walker_view::walker_ui;
