//! The phase portrait, (θ, θ̇) or (φ, φ̇): the picture that defines a limit
//! cycle. Each stride is a curve; each heel strike a jump (impact B-18 changes
//! the rates at once and the legs swap, θ⁺ = θ⁻ − φ⁻), drawn dashed from the
//! core's pre-impact state to its post-impact one; the period-one cycle is
//! the closed loop of one stride and its jump (Garcia et al. 1998).

use egui::{Color32, Ui};
use egui_plot::{Line, LineStyle, MarkerShape, PlotPoints, PlotUi, Points};

use super::plots::{KeyEntry, Mark, key_row_ui};
use super::teaching_plot::teaching_plot;
use super::theme::color;
use crate::app::jobs::Cycle;
use crate::app::palette::portrait as ink;
use crate::app::walker::WalkerSim;
use crate::model::State;

/// Which leg's angle and rate the portrait shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PortraitVar {
    /// The stance leg: (θ, θ̇).
    #[default]
    Stance,
    /// The inter-leg (hip) angle: (φ, φ̇).
    Swing,
}

impl PortraitVar {
    /// The plotted point of `s`: (angle in rad, rate in rad/s).
    fn of(self, s: &State) -> [f64; 2] {
        match self {
            Self::Stance => [s.theta, s.theta_dot],
            Self::Swing => [s.phi, s.phi_dot],
        }
    }

    /// Title and axis labels.
    fn labels(self) -> (&'static str, &'static str, &'static str) {
        match self {
            Self::Stance => ("phase portrait (θ, dθ/dt)", "θ (rad)", "dθ/dt (rad/s)"),
            Self::Swing => ("phase portrait (φ, dφ/dt)", "φ (rad)", "dφ/dt (rad/s)"),
        }
    }
}

/// What the portrait shows.
#[derive(Clone, Copy, Debug)]
pub struct PortraitInputs<'a> {
    /// The walker, with its last strides.
    pub sim: &'a WalkerSim,
    /// The period-one cycle of its model, if there is one.
    pub cycle: Option<&'a Cycle>,
    /// Stance (θ, θ̇) or swing (φ, φ̇).
    pub var: PortraitVar,
    /// Height of the plot and its key beyond one row, px (as the other plots).
    pub height: f32,
}

/// The portrait's colours in one theme: walker, heel strike, cycle, now.
#[derive(Clone, Copy)]
struct Inks([Color32; 4]);

impl Inks {
    fn of(ui: &Ui) -> Self {
        Self([ink::WALKER, ink::HEEL_STRIKE, ink::CYCLE, ink::NOW].map(|s| color(ui, &s)))
    }
}

/// The portrait's hover text.
const HELP: &str = "The state of one leg, angle against rate. A limit cycle is a closed loop \
    here: every stride traces the same curve, and the heel strike (dashed) jumps from its end \
    back to its start, as the impact changes the rates at once and the legs swap (Garcia et \
    al. 1998; thesis Section 1-1-1, impact B-18).";

/// The period-one cycle: its orbit and its jump, pre-impact → x*.
struct CycleLayer {
    orbit: Vec<[f64; 2]>,
    jump: [[f64; 2]; 2],
}

/// What one frame draws, in plot coordinates.
struct Layers {
    /// The last strides, oldest first, with their opacity; the current one up to now.
    strides: Vec<(Vec<[f64; 2]>, u8)>,
    /// Heel strikes: pre-impact → post-impact.
    jumps: Vec<([[f64; 2]; 2], u8)>,
    /// The period-one cycle.
    cycle: Option<CycleLayer>,
    /// The state now.
    now: [f64; 2],
    inks: Inks,
}

impl Layers {
    fn of(input: &PortraitInputs<'_>, inks: Inks) -> Self {
        let (sim, var) = (input.sim, input.var);
        let n = sim.history().count().max(1);
        let clock = sim.clock();
        let now = var.of(&sim.current_state());
        let mut strides = Vec::with_capacity(n);
        let mut jumps = Vec::with_capacity(n);
        for (i, r) in sim.history().enumerate() {
            let alpha = (70 + 185 * (i + 1) / n) as u8;
            let current = i + 1 == n;
            let shown = r.samples.iter().take_while(|s| !current || s.t <= clock);
            let mut pts: Vec<[f64; 2]> = shown.map(|s| var.of(&s.state)).collect();
            if current {
                pts.push(now);
            }
            strides.push((pts, alpha));
            if let (Some(end), Some(next)) = (r.end, r.next) {
                jumps.push(([var.of(&end), var.of(&next)], alpha));
            }
        }
        let cycle = input.cycle.map(|c| {
            let orbit = match var {
                PortraitVar::Stance => c.stance.clone(),
                PortraitVar::Swing => c.swing.clone(),
            };
            let jump = [var.of(&c.pre_impact), var.of(&c.fixed_point.state)];
            CycleLayer { orbit, jump }
        });
        Self {
            strides,
            jumps,
            cycle,
            now,
            inks,
        }
    }

    /// Points drawn: trajectories, jump ends, the cycle with its jump and x*, the dot.
    fn count(&self) -> usize {
        let strides: usize = self.strides.iter().map(|s| s.0.len()).sum();
        let cycle = self.cycle.as_ref().map_or(0, |c| c.orbit.len() + 3);
        strides + 2 * self.jumps.len() + cycle + 1
    }

    fn draw(self, plot: &mut PlotUi<'_>) {
        let faded = |c: Color32, a: u8| Color32::from_rgba_unmultiplied(c.r(), c.g(), c.b(), a);
        let Inks([walker, jump_ink, cycle_ink, now_ink]) = self.inks;
        if let Some(CycleLayer { orbit, jump }) = self.cycle {
            let x_star = jump[1];
            plot.line(
                Line::new("limit cycle", PlotPoints::from(orbit))
                    .color(cycle_ink)
                    .width(4.0),
            );
            plot.line(
                Line::new("limit cycle", PlotPoints::from(jump.to_vec()))
                    .color(cycle_ink)
                    .width(2.5)
                    .style(LineStyle::dashed_loose()),
            );
            plot.points(
                Points::new("x* (fixed point)", PlotPoints::from(x_star))
                    .shape(MarkerShape::Diamond)
                    .radius(5.0)
                    .color(cycle_ink),
            );
        }
        for (pts, alpha) in self.strides {
            let line = Line::new("walker", PlotPoints::from(pts));
            plot.line(line.color(faded(walker, alpha)).width(1.5));
        }
        for (jump, alpha) in self.jumps {
            let line = Line::new("heel strike", PlotPoints::from(jump.to_vec()));
            plot.line(
                line.color(faded(jump_ink, alpha))
                    .width(1.5)
                    .style(LineStyle::dashed_dense()),
            );
        }
        plot.points(
            Points::new("now", PlotPoints::from(self.now))
                .shape(MarkerShape::Circle)
                .filled(true)
                .radius(4.5)
                .color(now_ink),
        );
    }
}

/// The portrait with its key; returns the points drawn.
pub fn portrait_ui(ui: &mut Ui, input: PortraitInputs<'_>) -> usize {
    let (title, x_label, y_label) = input.var.labels();
    let inks = Inks::of(ui);
    let Inks([walker, jump, cycle, now]) = inks;
    let mut key = vec![
        KeyEntry::new(Mark::Line, walker, "walker"),
        KeyEntry::new(Mark::DashedDense, jump, "heel strike"),
    ];
    if let Some(c) = input.cycle {
        let name = if c.fixed_point.stable() {
            "limit cycle (thick, ◆ x*)"
        } else {
            "unstable cycle (thick, ◆ x*)"
        };
        key.push(KeyEntry::new(Mark::Thick, cycle, name));
    }
    key.push(KeyEntry::new(Mark::Dot, now, "now"));
    let (extra, _) = key_row_ui(
        ui,
        |ui| {
            ui.label(title).on_hover_text(HELP);
        },
        &key,
    );
    let layers = Layers::of(&input, inks);
    let drawn = layers.count();
    let id = match input.var {
        PortraitVar::Stance => "portrait_stance",
        PortraitVar::Swing => "portrait_swing",
    };
    teaching_plot(id, input.height - extra, x_label, y_label)
        .show(ui, move |plot| layers.draw(plot));
    drawn
}
