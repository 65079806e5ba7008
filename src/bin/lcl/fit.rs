//! `lcl fit`: the initial policy of a case by inverse dynamics and recursive least squares.

#![allow(clippy::disallowed_methods)] // the CLI may read the clock to report seconds

use std::time::Instant;

use clap::Args;
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::model::{Case, State, SwmParams};
use limit_cycle_lab::synthesis::least_squares::Weighting;
use limit_cycle_lab::synthesis::policy_file::PolicyFile;
use limit_cycle_lab::synthesis::provenance::fit_provenance;
use limit_cycle_lab::synthesis::{FitReport, FitSettings, TrainingData, fit_policy};
use serde_json::json;

use crate::args::{parse_finite, parse_sample_weights};
use crate::error::CliResult;
use crate::out_file::{check_out, write_out};
use crate::output::Out;

/// Arguments of `lcl fit`.
#[derive(Args, Debug)]
pub struct FitArgs {
    /// reference | slope-modified | mass-modified | custom (custom needs --slope and --foot-mass).
    #[arg(long, value_parser = Case::parse)]
    pub case: Case,
    /// Override the case's slope γ (rad, -0.5 to 0.5); the case becomes "custom".
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    pub slope: Option<f64>,
    /// Override the case's foot mass m_f (kg, 1e-9 to 1); the case becomes "custom".
    #[arg(long = "foot-mass", value_parser = parse_finite, allow_hyphen_values = true)]
    pub foot_mass: Option<f64>,
    /// pf | unconstrained.
    #[arg(long, value_parser = PolicyForm::parse)]
    pub param: PolicyForm,
    /// Use the listing's joint and torque-magnitude weights instead of unit weights.
    #[arg(long)]
    pub weighted: bool,
    /// The listing's sample weights λ_p,λ_e: samples of steps that start on
    /// the passive cycle, and the basin's transients (two positive numbers).
    #[arg(long = "sample-weights", value_parser = parse_sample_weights, allow_hyphen_values = true)]
    pub sample_weights: Option<[f64; 2]>,
    /// Write the policy file here (checked before the fit).
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// The target model and the case name to record.
pub fn target_model(
    case: Case,
    slope: Option<f64>,
    foot_mass: Option<f64>,
) -> Result<(Case, SwmParams), String> {
    let base = case.params();
    let (s, m) = match (base, slope, foot_mass) {
        (None, Some(s), Some(m)) => (s, m),
        (None, _, _) => return Err("--case custom needs both --slope and --foot-mass".into()),
        (Some(p), s, m) => (s.unwrap_or(p.slope), m.unwrap_or(p.foot_mass)),
    };
    let params = SwmParams::with_slope_and_foot_mass(s, m);
    params
        .validate()
        .map_err(|e| format!("invalid model: {e}"))?;
    let recorded = if base == Some(params) {
        case
    } else {
        Case::Custom
    };
    Ok((recorded, params))
}

/// The row weights of `--weighted` and `--sample-weights`: unit without either.
pub fn weighting(weighted: bool, samples: Option<[f64; 2]>) -> Option<Weighting> {
    let base = if weighted {
        Weighting::default()
    } else {
        Weighting::samples(1.0, 1.0)
    };
    match samples {
        Some([p, e]) => Some(Weighting {
            cycle_samples: p,
            transient_samples: e,
            ..base
        }),
        None => weighted.then_some(base),
    }
}

/// Runs `lcl fit`.
pub fn run(a: &FitArgs, out: &mut Out) -> CliResult {
    let (case, params) = target_model(a.case, a.slope, a.foot_mass)?;
    check_out(a.out.as_deref())?;
    let settings = FitSettings {
        weighting: weighting(a.weighted, a.sample_weights),
        ..FitSettings::default()
    };
    let t0 = Instant::now();
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    let report: FitReport =
        fit_policy(&data, &params, a.param, &settings).map_err(|e| e.to_string())?;
    let seconds = t0.elapsed().as_secs_f64();
    let q0 = [State::THESIS_X0.theta, State::THESIS_X0.phi];
    let budget = limit_cycle_lab::control::pf_budget::pf_budget(&report.policy, q0, 40);
    if let Some(path) = &a.out {
        let file = PolicyFile::new(
            &report.policy,
            params,
            fit_provenance(case, &settings, &data),
        );
        write_out(path, &file.to_json())?;
    }
    if a.json {
        return Ok(out.json(&json!({
            "case": case.as_str(),
            "param": a.param.as_str(),
            "n_centers": report.policy.basis().len(),
            "n_initial_conditions": data.points.len(),
            "n_converged": data.n_converged(),
            "n_samples": report.n_samples,
            "rms_error": report.rms_error,
            "pf_budget": budget.map(|b| b.0),
            "seconds": seconds,
        }))?);
    }
    writeln!(
        out,
        "case {} (γ = {} rad, m_f = {} kg), {} form, {} centres",
        case.as_str(),
        params.slope,
        params.foot_mass,
        a.param.as_str(),
        report.policy.basis().len()
    )?;
    writeln!(
        out,
        "basin scan: {} initial conditions, {} converged, {} samples",
        data.points.len(),
        data.n_converged(),
        report.n_samples
    )?;
    writeln!(
        out,
        "RMS fit error: ankle {:.3e} N·m, hip {:.3e} N·m",
        report.rms_error[0], report.rms_error[1]
    )?;
    if let Some((b, start)) = budget {
        writeln!(
            out,
            "PF energy budget max ψ − min ψ = {b:.6} J; ψ(q0) − min ψ = {start:.6} J"
        )?;
    }
    writeln!(out, "took {seconds:.3} s")?;
    if let Some(path) = &a.out {
        writeln!(out, "wrote {}", path.display())?;
    }
    Ok(())
}
