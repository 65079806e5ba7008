//! The app's background jobs: starting a fit or a learning run, and the
//! per-frame slice of each, handing every new policy to the walker.

use super::controls::LearnView;
use super::fit_job::{FitJob, FitStep};
use super::learn_job::LearnJob;
use super::{App, web};
use crate::control::PolicyForm;
use crate::synthesis::FitSettings;
use crate::synthesis::provenance::fit_provenance;

impl App {
    /// Starts the learning workers (`workers=0` in the URL: none). Without
    /// them, the page learns in slices of its own frames.
    pub(super) fn start_workers(&mut self) {
        let count = self
            .worker_count
            .unwrap_or_else(super::worker_pool::default_count);
        if count == 0 {
            return;
        }
        let ctx = self.ctx.clone();
        match super::worker_pool::WorkerPool::spawn(count, move || ctx.request_repaint()) {
            Ok(pool) => self.workers = Some(std::rc::Rc::new(pool)),
            Err(e) => log::info!("learning runs in the page: {e}"),
        }
    }

    pub(super) fn start_fit(&mut self, param: PolicyForm) {
        self.retire_learning();
        self.model_change = None;
        match FitJob::start(*self.sim.params(), param, self.training.is_some()) {
            Ok(job) => {
                self.fit = Some(job);
                self.fit_note = None;
            }
            Err(e) => self.error = Some(format!("fit: {e}")),
        }
    }

    /// Creates the learner from the walker's policy if there is none; false without a policy.
    pub(super) fn ensure_learner(&mut self) -> bool {
        if self.learn.is_some() {
            return true;
        }
        // A fit ends any run (`start_fit`) and is about to replace the policy.
        if self.fit.is_some() {
            return false;
        }
        let Some(policy) = self.sim.policy().cloned() else {
            return false;
        };
        let s = self.learn_settings;
        // A pool that failed to load stays unused; the page learns itself.
        if self.workers.as_ref().is_some_and(|p| p.failure().is_some()) {
            self.workers = None;
        }
        let workers = self.workers.clone();
        match LearnJob::new(
            *self.sim.model(),
            policy,
            s.power,
            s.seed,
            s.trials,
            workers,
        ) {
            Ok(job) => {
                self.learn = Some(job);
                true
            }
            Err(e) => {
                self.error = Some(format!("learning: {e}"));
                false
            }
        }
    }

    pub(super) fn toggle_learn(&mut self) {
        match &mut self.learn {
            Some(job) if job.is_running() => job.set_running(false),
            _ => self.start_learning(),
        }
    }

    /// One frame of background work: a fit slice or a learning slice.
    pub(super) fn work(&mut self) {
        if let Some(job) = &mut self.fit {
            match job.step(self.training.as_ref(), web::now_ms) {
                FitStep::Working => {}
                FitStep::Done(result, data) => {
                    if data.is_some() {
                        self.training = data;
                    }
                    match result {
                        Ok(report) => {
                            self.fit_note = Some(format!(
                                "fitted {} on {} samples, rms error {:.2e} / {:.2e} N·m",
                                report.policy.form().as_str(),
                                report.n_samples,
                                report.rms_error[0],
                                report.rms_error[1]
                            ));
                            self.sim.set_policy(Some(report.policy));
                            self.sim.reset();
                            if let Some(data) = &self.training {
                                self.policy_provenance =
                                    fit_provenance(self.case(), &FitSettings::default(), data);
                            }
                            self.keep_base_policy();
                        }
                        Err(e) => self.error = Some(format!("fit: {e}")),
                    }
                    self.fit = None;
                }
            }
        }
        if let Some(job) = &mut self.learn {
            // The checkbox applies at once, also to a running job.
            job.budget.fast = self.learn_settings.fast;
        }
        let interval = self.frames.last_interval();
        if let Some(job) = &mut self.learn
            && job.frame(web::now_ms, interval).is_some()
        {
            self.sim.set_policy(Some(job.policy().clone()));
        }
    }

    pub(super) fn learn_view(&self) -> Option<LearnView> {
        self.learn.as_ref().map(|l| LearnView {
            running: l.is_running(),
            finished: l.is_finished(),
            iteration: l.iteration(),
            progress: l.iteration_progress(),
            returns: l.returns(),
            variance: l.variance(),
            pace: l.pace(),
            note: l.note().map(str::to_owned),
            batch_earned_nothing: l.curve().last().and_then(|p| p.batch_mean) == Some(0.0),
        })
    }

    /// Finishes one PoWER iteration now.
    pub(super) fn one_iteration(&mut self) {
        if self.ensure_learner()
            && let Some(job) = &mut self.learn
            && job.one_iteration(web::now_ms).is_some()
        {
            self.sim.set_policy(Some(job.policy().clone()));
        }
    }
}
