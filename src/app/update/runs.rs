//! A learning run's record: its provenance, its curve file, and retiring it
//! into the earlier runs (a new fit, a model change, an import or going
//! passive ends a run, and it is kept there rather than dropped).

use serde_json::{Value, json};

use crate::app::jobs::LearnJob;
use crate::app::state::{AppState, Provenance, Run, case_of, label};
use crate::learn::CurveFile;
use crate::synthesis::policy_file::PolicyFile;

/// The learning settings and state of `job`, for provenance.
pub fn learning_provenance(job: &LearnJob) -> Value {
    json!({
        "algorithm": "PoWER",
        "seed": job.seed(),
        "trials": job.trial_count(),
        "settings": job.settings(),
        "iterations_done": job.iteration().0,
        "noise_free_return": job.returns().0,
        "best_return": job.returns().1,
    })
}

/// The walker policy's provenance now: where it came from, and the learning
/// run if there is one.
pub fn provenance_now(s: &AppState) -> Provenance {
    let mut p = s.policy.provenance.clone();
    p.insert("exported_from".into(), json!("Limit Cycle Lab (browser)"));
    p.entry("tolerance").or_insert(json!("thesis"));
    if let Some(job) = &s.learning.job {
        p.insert("learning".into(), learning_provenance(job));
    }
    p
}

/// The current learning run as a curve file, if there is one.
pub fn curve_file(s: &AppState) -> Option<CurveFile> {
    let job = s.learning.job.as_ref()?;
    Some(CurveFile::new(
        case_of(job.model().params()).as_str(),
        job.policy().form(),
        *job.model().params(),
        *job.settings(),
        job.trial_curves(),
        provenance_now(s),
    ))
}

/// Keeps the current learning run (if it did any iteration) among the
/// earlier runs, and ends it; true if it was kept. A walker policy that came
/// from the run keeps the run's learning record in its provenance.
pub fn retire_learning(s: &mut AppState) -> bool {
    let Some(job) = &s.learning.job else {
        return false;
    };
    let mut kept = false;
    if job.iteration().0 > 0
        && let Some(curve) = curve_file(s)
    {
        let best = PolicyFile::new(job.best().0, *job.model().params(), provenance_now(s));
        s.learning.runs.push(Run {
            label: label(&curve, ""),
            curve,
            best: Some(best),
        });
        kept = true;
    }
    if s.walker.policy() == Some(job.policy()) {
        let record = learning_provenance(job);
        s.policy.provenance.insert("learning".into(), record);
    }
    s.learning.job = None;
    kept
}
