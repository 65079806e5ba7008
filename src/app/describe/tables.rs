//! Each plot's data as a CSV table, for its "data (CSV)" button: a header
//! row with units, then one row per point the plot draws, numbers written
//! in full (Rust's shortest round-trip form). The learning curve has its own
//! file (`learn::CurveFile`).

use crate::app::lessons::convergence::convergence_points;
use crate::app::lessons::{LessonState, Plot};
use crate::app::state::{AppState, Resources};
use crate::synthesis::training::{BasinOutcome, BasinPoint};

/// A table ready to download.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub file_name: String,
    pub text: String,
}

/// CSV text: `header`, then `rows`.
fn csv<R: AsRef<[String]>>(header: &[&str], rows: impl IntoIterator<Item = R>) -> String {
    let mut out = header.join(",");
    out.push('\n');
    for row in rows {
        out += &row.as_ref().join(",");
        out.push('\n');
    }
    out
}

/// Numbers as CSV fields (an unknown one, NaN, empty).
fn fields<const N: usize>(xs: [f64; N]) -> Vec<String> {
    xs.iter()
        .map(|x| {
            if x.is_nan() {
                String::new()
            } else {
                x.to_string()
            }
        })
        .collect()
}

/// The basin outcome's name in the table.
fn outcome(p: &BasinPoint) -> &'static str {
    match p.outcome {
        BasinOutcome::Converged => "converged",
        BasinOutcome::Walked => "walked",
        BasinOutcome::Fell => "fell",
    }
}

/// A header and data rows (none: nothing drawn yet), or why there are none.
type Rows = Result<(Vec<&'static str>, Vec<Vec<String>>), String>;

/// The rows of `plot`.
fn rows(plot: Plot, s: &AppState, res: &Resources, lessons: &LessonState) -> Rows {
    match plot {
        Plot::Portrait | Plot::ReturnMap | Plot::Convergence | Plot::Eigenvalues => {
            gait_rows(plot, s)
        }
        Plot::Bifurcation | Plot::Basin => scan_rows(plot, s, res),
        Plot::Field | Plot::Energy | Plot::Torque | Plot::StepWork => {
            control_rows(plot, s, res, lessons)
        }
        Plot::Learning => Err("the learning curve is saved as its own file".to_owned()),
    }
}

/// The rows of the walker's gait plots.
fn gait_rows(plot: Plot, s: &AppState) -> Rows {
    let sim = &s.walker;
    let cycle = s.cycle.last();
    Ok(match plot {
        Plot::Portrait => (
            vec![
                "stride",
                "t_s",
                "theta_rad",
                "phi_rad",
                "theta_dot_rad_s",
                "phi_dot_rad_s",
            ],
            (sim.history())
                .flat_map(|r| r.samples.iter().map(move |p| (r.index, p)))
                .map(|(k, p)| {
                    let x = p.state;
                    fields([k as f64, p.t, x.theta, x.phi, x.theta_dot, x.phi_dot])
                })
                .collect(),
        ),
        Plot::ReturnMap => (
            vec!["k", "theta_k_rad", "theta_k1_rad"],
            (sim.heel_strikes().windows(2).enumerate())
                .map(|(i, w)| {
                    let k = sim.first_heel_strike_index() + i;
                    fields([k as f64, w[0].theta, w[1].theta])
                })
                .collect(),
        ),
        Plot::Convergence => {
            let fixed = cycle.map(|c| c.fixed_point.state).ok_or("no fixed point")?;
            let first = sim.first_heel_strike_index();
            (
                vec!["k", "distance_to_fixed_point"],
                (convergence_points(sim.heel_strikes(), first, fixed).iter())
                    .map(|p| fields([p[0], 10f64.powf(p[1])]))
                    .collect(),
            )
        }
        _ => (
            vec!["re", "im", "abs"],
            (cycle.iter().flat_map(|c| c.fixed_point.eigenvalues))
                .map(|z| fields([z.re, z.im, z.abs()]))
                .collect(),
        ),
    })
}

/// The rows of the scans over slopes and start states.
fn scan_rows(plot: Plot, s: &AppState, res: &Resources) -> Rows {
    if plot == Plot::Bifurcation {
        return Ok((
            vec!["slope_rad", "theta_at_heel_strike_rad"],
            (s.gait.bifurcation.iter().flat_map(|b| b.points.iter()))
                .map(|p| fields(*p))
                .collect(),
        ));
    }
    let scanned = s.scan.as_ref().map(|j| j.scanned());
    let points = scanned.or(res.training.as_ref().map(|t| t.points.as_slice()));
    Ok((
        vec!["theta0_rad", "theta_dot0_rad_s", "outcome"],
        (points.unwrap_or(&[]).iter())
            .map(|p| {
                let mut row = fields([p.theta, p.theta_dot]);
                row.push(outcome(p).to_owned());
                row
            })
            .collect(),
    ))
}

/// The rows of the controller's plots.
fn control_rows(plot: Plot, s: &AppState, res: &Resources, lessons: &LessonState) -> Rows {
    let sim = &s.walker;
    let samples = sim.stride().map_or(&[][..], |st| st.samples.as_slice());
    Ok(match plot {
        Plot::Field => {
            let reference = res.reference_path.iter().map(|p| (-1.0, p));
            let strides = (sim.phase_history().enumerate())
                .flat_map(|(i, st)| st.iter().map(move |p| (i as f64, p)));
            (
                vec!["stride (-1: passive reference)", "theta_rad", "phi_rad"],
                (reference.chain(strides))
                    .map(|(k, p)| fields([k, p[0], p[1]]))
                    .collect(),
            )
        }
        Plot::Energy => (
            vec!["t_s", "V_J", "T_J", "E_J"],
            (samples.iter())
                .map(|p| fields([p.t, p.potential, p.kinetic, p.potential + p.kinetic]))
                .collect(),
        ),
        Plot::Torque => (
            vec!["t_s", "tau_theta_N_m", "tau_phi_N_m"],
            (samples.iter())
                .map(|p| fields([p.t, p.torque[0], p.torque[1]]))
                .collect(),
        ),
        _ => (
            vec!["step", "work_J", "bound_J"],
            (lessons.progress.work_log.steps())
                .map(|w| fields([w.index as f64, w.work, w.bound.unwrap_or(f64::NAN)]))
                .collect(),
        ),
    })
}

/// `plot`'s data as a table, or why there is nothing to save.
pub fn table(
    plot: Plot,
    s: &AppState,
    res: &Resources,
    lessons: &LessonState,
) -> Result<Table, String> {
    let what = plot.label();
    let (header, rows) = rows(plot, s, res, lessons)
        .map_err(|why| format!("nothing to save from the {what} plot: {why}"))?;
    if rows.is_empty() {
        return Err(format!("nothing to save from the {what} plot yet"));
    }
    let stem = plot.layout_name().trim_end_matches("_plot");
    Ok(Table {
        file_name: format!("{stem}.csv"),
        text: csv(&header, rows),
    })
}
