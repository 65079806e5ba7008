//! Export and import of the walker's policy and of learning curves
//! (`limit-cycle-lab/policy` and `limit-cycle-lab/learning-curve` files),
//! with provenance: seed, every setting, tolerance, RBF convention and crate
//! version. Exports become downloads ([`Effect::Download`]); an imported
//! policy goes on the walker with its model, a curve joins the earlier runs.
//! Picked files are decoded by the same rules as the CLI's (`file_text`).

use serde_json::Value;

use super::fit::keep_base_policy;
use super::runs::{curve_file, provenance_now, retire_learning};
use crate::app::state::{AppState, Effect, FilePurpose, Run, case_of, label, settings};
use crate::learn::CurveFile;
use crate::synthesis::file_text;
use crate::synthesis::policy_file::PolicyFile;

/// A download of `text`.
fn download(file_name: String, mime: &'static str, text: String) -> Effect {
    Effect::Download {
        file_name,
        mime,
        text,
    }
}

/// The walker's policy as a policy file download, if it has one.
pub fn export_policy(s: &mut AppState) -> Option<Effect> {
    let Some(policy) = s.walker.policy() else {
        s.notes.file_note = Some("nothing to export yet".into());
        return None;
    };
    let file = PolicyFile::new(policy, *s.walker.params(), provenance_now(s));
    let name = format!(
        "policy-{}-{}.json",
        policy.form().as_str(),
        case_of(s.walker.params()).as_str()
    );
    Some(saved(s, download(name, "application/json", file.to_json())))
}

/// A curve file as a JSON or CSV download.
fn curve_download(curve: &CurveFile, csv: bool) -> Effect {
    let stem = format!("learning-curve-{}-{}", curve.param.as_str(), curve.case);
    if csv {
        download(format!("{stem}.csv"), "text/csv", curve.to_csv())
    } else {
        download(format!("{stem}.json"), "application/json", curve.to_json())
    }
}

/// The current learning curve as a download, if there is a run.
pub fn export_curve(s: &mut AppState, csv: bool) -> Option<Effect> {
    match curve_file(s) {
        Some(c) => Some(saved(s, curve_download(&c, csv))),
        None => {
            s.notes.file_note = Some("nothing to export yet".into());
            None
        }
    }
}

/// Earlier run `i`'s curve as a download.
pub fn export_run_curve(s: &mut AppState, i: usize, csv: bool) -> Option<Effect> {
    let e = s
        .learning
        .runs
        .get(i)
        .map(|r| curve_download(&r.curve, csv))?;
    Some(saved(s, e))
}

/// Earlier run `i`'s best policy as a download.
pub fn export_run_policy(s: &mut AppState, i: usize) -> Option<Effect> {
    let f = s.learning.runs.get(i).and_then(|r| r.best.as_ref())?;
    let case = f
        .provenance
        .get("case")
        .and_then(Value::as_str)
        .unwrap_or("custom");
    let name = format!("best-policy-{}-{case}.json", f.param.as_str());
    let e = download(name, "application/json", f.to_json());
    Some(saved(s, e))
}

/// Notes that `e` was offered as a download.
fn saved(s: &mut AppState, e: Effect) -> Effect {
    if let Effect::Download {
        file_name, text, ..
    } = &e
    {
        s.notes.file_note = Some(format!("saved {file_name} ({} bytes)", text.len()));
    }
    e
}

/// Applies a picked file; the note names the file and, on error, the field.
pub fn file_opened(
    s: &mut AppState,
    purpose: FilePurpose,
    name: &str,
    bytes: &Result<Vec<u8>, String>,
) {
    let result = bytes
        .as_ref()
        .map_err(Clone::clone)
        .and_then(|b| {
            file_text::decode(b)
                .map(str::to_owned)
                .map_err(|e| e.to_string())
        })
        .and_then(|text| match purpose {
            FilePurpose::Policy => PolicyFile::from_json(&text)
                .map_err(|e| e.to_string())
                .and_then(|f| use_policy_file(s, f)),
            FilePurpose::Curve => import_curve(s, name, &text),
        });
    let name = settings::short(name);
    s.notes.file_note = Some(match result {
        Ok(what) => format!("loaded {name}: {what}"),
        Err(e) => format!("could not load {name}: {e}"),
    });
}

/// Puts earlier run `i`'s best policy on the walker.
pub fn use_run_policy(s: &mut AppState, i: usize) {
    if let Some(file) = s.learning.runs.get(i).and_then(|r| r.best.clone()) {
        s.notes.file_note = Some(match use_policy_file(s, file) {
            Ok(what) => format!("walking the earlier run's best policy: {what}"),
            Err(e) => format!("could not use that policy: {e}"),
        });
    }
}

/// Puts a checked policy file on the walker, with its model.
fn use_policy_file(s: &mut AppState, file: PolicyFile) -> Result<String, String> {
    let policy = file.policy().map_err(|e| e.to_string())?;
    settings::slope(file.model.slope).map_err(|e| format!("field \"model.slope\": {e}"))?;
    settings::foot_mass(file.model.foot_mass)
        .map_err(|e| format!("field \"model.foot_mass\": {e}"))?;
    // The file replaces whatever was fitting or waiting to learn.
    s.policy.fit = None;
    s.learning.autostart = false;
    s.notes.model_change = None;
    retire_learning(s);
    s.walker.set_params(file.model)?;
    let what = format!(
        "{} policy with {} centres for slope {} rad, foot mass {} kg",
        policy.form().as_str(),
        policy.basis().centers().len(),
        file.model.slope,
        file.model.foot_mass
    );
    s.policy.form = policy.form();
    s.walker.set_policy(Some(policy));
    s.walker.reset();
    s.policy.provenance = file.provenance;
    keep_base_policy(s);
    Ok(what)
}

fn import_curve(s: &mut AppState, name: &str, text: &str) -> Result<String, String> {
    let curve = CurveFile::from_json(text).map_err(|e| e.to_string())?;
    let label = label(&curve, "imported ");
    let what = format!("{label} (shown with the earlier runs)");
    s.learning.runs.push(Run {
        label: format!("{label} ({})", settings::short(name)),
        curve,
        best: None,
    });
    Ok(what)
}
