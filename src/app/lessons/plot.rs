//! The pictures a lesson or the lab shows, with their names in
//! `lcl_status().layout` and their tab labels.

/// A picture a lesson (or the lab) shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Plot {
    /// The phase portrait (θ, θ̇) with its heel-strike jumps.
    Portrait,
    /// θ at one heel strike against the next, as points, with the slope-one line.
    ReturnMap,
    /// log |x_k − x*| against the stride k ([`super::convergence`]): slope log |λ|max.
    Convergence,
    /// The stride map's eigenvalues in the complex plane, with the unit circle.
    Eigenvalues,
    /// The bifurcation diagram over the slope.
    Bifurcation,
    /// The basin of attraction (Fig. 2); clicking starts the walker there.
    Basin,
    /// The (θ, φ) plane with the policy's τ(q) arrows and ψ contours.
    Field,
    /// V, T and E over the current stride.
    Energy,
    /// The field's work in each stance phase beside its bound ψ(q₀) − min ψ,
    /// and the running total ([`super::step_work`]).
    StepWork,
    /// τ_θ and τ_φ over the current stride.
    Torque,
    /// The learning curve.
    Learning,
}

impl Plot {
    /// The name in `lcl_status().layout`.
    pub fn layout_name(self) -> &'static str {
        match self {
            Self::Portrait => "portrait_plot",
            Self::ReturnMap => "return_map_plot",
            Self::Convergence => "convergence_plot",
            Self::Eigenvalues => "eigen_plot",
            Self::Bifurcation => "bifurcation_plot",
            Self::Basin => "basin_plot",
            Self::Field => "phase_plot",
            Self::Energy => "energy_plot",
            Self::StepWork => "work_plot",
            Self::Torque => "torque_plot",
            Self::Learning => "learning_plot",
        }
    }

    /// Whether it draws the period-one cycle or the attractor (kept up to date while shown).
    pub fn needs_cycle(self) -> bool {
        matches!(
            self,
            Self::Portrait | Self::ReturnMap | Self::Convergence | Self::Eigenvalues
        )
    }

    /// A short tab label.
    pub fn label(self) -> &'static str {
        match self {
            Self::Portrait => "phase portrait",
            Self::ReturnMap => "return map",
            Self::Convergence => "convergence",
            Self::Eigenvalues => "eigenvalues",
            Self::Bifurcation => "bifurcation",
            Self::Basin => "basin",
            Self::Field => "τ(q) field",
            Self::Energy => "energy",
            Self::StepWork => "work per step",
            Self::Torque => "torques",
            Self::Learning => "learning",
        }
    }
}

/// The pictures of the lab, in order.
pub const LAB_PLOTS: [Plot; 6] = [
    Plot::Field,
    Plot::Energy,
    Plot::Torque,
    Plot::Learning,
    Plot::Portrait,
    Plot::ReturnMap,
];
