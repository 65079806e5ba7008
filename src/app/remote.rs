//! Applying checked commands and settings from outside the panel
//! ([`super::command`] and the page URL) to the app, and the share link of
//! the current settings.

use super::command::{self, Command, SetRequest};
use super::{App, share, share_learn, web};
use crate::model::SwmParams;

impl App {
    /// Applies every command queued since the last frame.
    pub(super) fn drain_commands(&mut self) {
        for c in command::drain() {
            self.run_command(c);
        }
    }

    fn run_command(&mut self, c: Command) {
        match c {
            Command::Learn => self.start_learning(),
            Command::Pause => {
                if let Some(job) = &mut self.learn {
                    job.set_running(false);
                }
            }
            Command::Iterate => self.one_iteration(),
            Command::Fit => {
                if self.fit.is_none() {
                    self.start_fit(self.settings.param);
                }
            }
            Command::Reset => self.sim.reset(),
            Command::ResetPolicy => self.reset_policy(),
            Command::ResetAll => self.reset_all(),
            Command::Push => self.sim.push(self.settings.push),
            Command::Stride => self.sim.one_stride(),
            Command::Set(r) => self.apply_set(r),
        }
    }

    /// Starts learning unless it runs already. Without a policy it fits one of
    /// the selected form first; during a fit, it starts once the fit is done.
    pub(super) fn start_learning(&mut self) {
        if self.learn.as_ref().is_some_and(|l| l.is_running()) {
            return;
        }
        if self.learn.as_ref().is_some_and(|l| l.is_finished()) {
            // A finished run is kept; a new one starts from the walker's policy.
            self.retire_learning();
        }
        if self.fit.is_none() && self.sim.policy().is_none() && self.learn.is_none() {
            self.start_fit(self.settings.param);
        }
        if self.fit.is_some() {
            self.autostart_learn = true;
            return;
        }
        if !self.ensure_learner() {
            return;
        }
        if let Some(job) = &mut self.learn {
            job.set_running(true);
        }
    }

    /// Applies checked settings: the case first, then slope and foot mass.
    pub(super) fn apply_set(&mut self, r: SetRequest) {
        if let Some(case) = r.case
            && let Some(p) = case.params()
        {
            self.change_model(p);
            self.sim.reset();
        }
        if r.slope.is_some() || r.foot_mass.is_some() {
            let p = *self.sim.params();
            self.change_model(SwmParams::with_slope_and_foot_mass(
                r.slope.unwrap_or(p.slope),
                r.foot_mass.unwrap_or(p.foot_mass),
            ));
        }
        if let Some(v) = r.variance {
            self.learn_settings.set_variance(v);
        }
        if let Some(param) = r.param {
            self.settings.param = param;
        }
        if let Some(fast) = r.fast {
            self.learn_settings.fast = fast;
        }
    }

    /// Applies the page URL's settings; bad ones become the notice.
    pub(super) fn apply_query(&mut self, search: &str) {
        let q = share::parse(search);
        self.apply_set(q.set);
        if let Some(seed) = q.seed {
            self.learn_settings.seed = seed;
        }
        self.worker_count = q.workers;
        let mut notices = q.notices;
        if let Err(e) = q.learn.apply(&mut self.learn_settings) {
            notices.push(e);
        }
        if q.autostart_learn {
            self.autostart_learn = true;
            self.start_fit(self.settings.param);
        }
        if !notices.is_empty() {
            self.notice = Some(notices.join("; "));
        }
    }

    pub(super) fn share_url(&self) -> String {
        let p = self.sim.params();
        let shared = share::Shared {
            case: self.case().as_str(),
            param: self.settings.param.as_str(),
            slope: p.slope,
            foot_mass: p.foot_mass,
            variance: self.learn_settings.variance(),
            seed: self.learn_settings.seed,
            autostart_learn: self.learn.as_ref().is_some_and(|l| l.is_running()),
        };
        format!(
            "{}{}{}",
            web::location_base(),
            share::query(&shared),
            share_learn::query(&self.learn_settings)
        )
    }
}
