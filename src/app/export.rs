//! Export and import of the walker's policy and of learning curves
//! (`limit-cycle-lab/policy` and `limit-cycle-lab/learning-curve` files),
//! with provenance: seed, every setting, tolerance, RBF convention and crate
//! version. Earlier runs are kept in [`super::runs`].

use serde_json::{Map, Value, json};

use super::files::{self, Picked, Purpose};
use super::files_panel::FileAction;
use super::learn_job::LearnJob;
use super::runs::{self, Run};
use super::{App, checks};
use crate::learn::CurveFile;
use crate::synthesis::policy_file::PolicyFile;

/// A file to save: name, MIME type, text.
pub struct Export {
    pub file_name: String,
    pub mime: &'static str,
    pub text: String,
}

impl App {
    /// The learning settings and state of `job`, for provenance.
    fn learning_provenance(&self, job: &LearnJob) -> Value {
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

    fn provenance_now(&self) -> Map<String, Value> {
        let mut p = self.policy_provenance.clone();
        p.insert("exported_from".into(), json!("Limit Cycle Lab (browser)"));
        p.entry("tolerance").or_insert(json!("thesis"));
        if let Some(job) = &self.learn {
            p.insert("learning".into(), self.learning_provenance(job));
        }
        p
    }

    /// The walker's policy as a policy file, if it has one.
    pub(super) fn policy_export(&self) -> Option<Export> {
        let policy = self.sim.policy()?;
        let file = PolicyFile::new(policy, *self.sim.params(), self.provenance_now());
        Some(Export {
            file_name: format!(
                "policy-{}-{}.json",
                policy.form().as_str(),
                self.case().as_str()
            ),
            mime: "application/json",
            text: file.to_json(),
        })
    }

    /// The current learning run as a curve file, if there is one.
    pub(super) fn curve_file(&self) -> Option<CurveFile> {
        let job = self.learn.as_ref()?;
        Some(CurveFile::new(
            super::case_of(job.model().params()).as_str(),
            job.policy().form(),
            *job.model().params(),
            *job.settings(),
            job.trial_curves(),
            self.provenance_now(),
        ))
    }

    /// A curve file as JSON or CSV.
    pub(super) fn curve_export(curve: &CurveFile, csv: bool) -> Export {
        let stem = format!("learning-curve-{}-{}", curve.param.as_str(), curve.case);
        if csv {
            Export {
                file_name: format!("{stem}.csv"),
                mime: "text/csv",
                text: curve.to_csv(),
            }
        } else {
            Export {
                file_name: format!("{stem}.json"),
                mime: "application/json",
                text: curve.to_json(),
            }
        }
    }

    /// Saves `export` as a download and says so.
    pub(super) fn save(&mut self, export: Option<Export>) {
        let Some(e) = export else {
            self.file_note = Some("nothing to export yet".into());
            return;
        };
        self.file_note = Some(match files::download(&e.file_name, e.mime, &e.text) {
            Ok(()) => format!("saved {} ({} bytes)", e.file_name, e.text.len()),
            Err(err) => format!("could not save {}: {err}", e.file_name),
        });
    }

    /// Opens the file dialog.
    pub(super) fn pick(&mut self, purpose: Purpose) {
        let ctx = self.ctx.clone();
        if let Err(e) = files::pick_json(purpose, move || ctx.request_repaint()) {
            self.file_note = Some(format!("could not open the file dialog: {e}"));
        }
    }

    /// Keeps the current learning run (if it did any iteration) among the
    /// earlier runs, and ends it; true if it was kept. A walker policy that
    /// came from the run keeps the run's learning record in its provenance.
    pub(super) fn retire_learning(&mut self) -> bool {
        let Some(job) = &self.learn else {
            return false;
        };
        let mut kept = false;
        if job.iteration().0 > 0
            && let Some(curve) = self.curve_file()
        {
            let best = PolicyFile::new(job.best().0, *job.model().params(), self.provenance_now());
            self.runs.push(Run {
                label: runs::label(&curve, ""),
                curve,
                best: Some(best),
            });
            kept = true;
        }
        if self.sim.policy() == Some(job.policy()) {
            let record = self.learning_provenance(job);
            self.policy_provenance.insert("learning".into(), record);
        }
        self.learn = None;
        kept
    }

    /// Applies a picked file: a policy goes on the walker (with its model), a
    /// curve joins the earlier runs. Errors name the file and the field.
    pub(super) fn take_picked_file(&mut self) {
        let Some(Picked {
            purpose,
            name,
            text,
        }) = files::take_picked()
        else {
            return;
        };
        let result = text.and_then(|t| match purpose {
            Purpose::Policy => self.import_policy(&t),
            Purpose::Curve => self.import_curve(&name, &t),
        });
        self.file_note = Some(match result {
            Ok(what) => format!("loaded {name}: {what}"),
            Err(e) => format!("could not load {name}: {e}"),
        });
    }

    /// Runs a file action from the panel.
    pub(super) fn apply_file_action(&mut self, a: FileAction) {
        match a {
            FileAction::ExportPolicy => {
                let e = self.policy_export();
                self.save(e);
            }
            FileAction::ExportCurve(csv) => {
                let e = self.curve_file().map(|c| Self::curve_export(&c, csv));
                self.save(e);
            }
            FileAction::ImportPolicy => self.pick(Purpose::Policy),
            FileAction::ImportCurve => self.pick(Purpose::Curve),
            FileAction::ExportRunCurve(i, csv) => {
                let e = self.runs.get(i).map(|r| Self::curve_export(&r.curve, csv));
                self.save(e);
            }
            FileAction::ExportRunPolicy(i) => {
                let e = self
                    .runs
                    .get(i)
                    .and_then(|r| r.best.as_ref())
                    .map(|f| Export {
                        file_name: format!(
                            "best-policy-{}-{}.json",
                            f.param.as_str(),
                            policy_case(f)
                        ),
                        mime: "application/json",
                        text: f.to_json(),
                    });
                self.save(e);
            }
            FileAction::UseRunPolicy(i) => {
                if let Some(file) = self.runs.get(i).and_then(|r| r.best.clone()) {
                    self.file_note = Some(match self.use_policy_file(file) {
                        Ok(what) => format!("walking the earlier run's best policy: {what}"),
                        Err(e) => format!("could not use that policy: {e}"),
                    });
                }
            }
            FileAction::RemoveRun(i) => self.runs.remove(i),
        }
    }

    fn import_policy(&mut self, text: &str) -> Result<String, String> {
        self.use_policy_file(PolicyFile::from_json(text)?)
    }

    /// Puts a checked policy file on the walker, with its model.
    fn use_policy_file(&mut self, file: PolicyFile) -> Result<String, String> {
        let policy = file.policy()?;
        checks::slope(file.model.slope).map_err(|e| format!("field \"model.slope\": {e}"))?;
        checks::foot_mass(file.model.foot_mass)
            .map_err(|e| format!("field \"model.foot_mass\": {e}"))?;
        // The file replaces whatever was fitting or waiting to learn.
        self.fit = None;
        self.autostart_learn = false;
        self.model_change = None;
        self.retire_learning();
        self.set_params(file.model);
        let what = format!(
            "{} policy with {} centres for slope {} rad, foot mass {} kg",
            policy.form().as_str(),
            policy.basis().centers().len(),
            file.model.slope,
            file.model.foot_mass
        );
        self.settings.param = policy.form();
        self.sim.set_policy(Some(policy));
        self.sim.reset();
        self.policy_provenance = file.provenance;
        self.keep_base_policy();
        Ok(what)
    }

    fn import_curve(&mut self, name: &str, text: &str) -> Result<String, String> {
        let curve = CurveFile::from_json(text)?;
        let label = runs::label(&curve, "imported ");
        let what = format!("{label} (shown with the earlier runs)");
        self.runs.push(Run {
            label: format!("{label} ({name})"),
            curve,
            best: None,
        });
        Ok(what)
    }
}

/// The case named in a policy file's provenance, or "custom".
fn policy_case(f: &PolicyFile) -> &str {
    f.provenance
        .get("case")
        .and_then(Value::as_str)
        .unwrap_or("custom")
}
