//! What the page draws: the walker on its slope, the phase portrait, the
//! return map, the convergence and eigenvalue plots, the (θ, φ) plane with
//! the policy's field, the energy and torque plots, the field's work per
//! step, the learning curve, the basin map and the bifurcation diagram, and
//! the plot area that draws whichever the layout placed. Drawing only: every
//! number comes from the lab.

mod angle_marks;
mod axis_extent;
mod basin_plot;
mod basin_words;
mod bifurcation_plot;
mod convergence_plot;
mod eigen_plot;
mod figure_text;
mod heat_image;
mod help;
pub mod painted;
mod phase_plot;
mod phase_trail;
mod plot_area;
mod plot_cache;
mod plot_key;
mod plot_segments;
mod plot_turns;
pub mod plots;
mod portrait;
mod return_map;
pub mod still;
mod stride_plots;
mod teaching_plot;
pub mod theme;
mod walker_caption;
mod walker_view;
mod work_plot;

pub use basin_plot::basin_plot_ui;
pub use bifurcation_plot::bifurcation_plot_ui;
pub use figure_text::{figure_label_ui, figure_progress_ui};
pub use plot_area::PlotArea;
pub use walker_view::{WalkerViewOptions, walker_ui};
