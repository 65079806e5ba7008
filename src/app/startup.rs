//! Opening the page: the student's preferences (theme, reduced motion),
//! stored settings and progress, then the URL's query, all through the same
//! actions and checks as the panel.

use crate::app::lab::Lab;
use crate::app::lessons::{LESSON_COUNT, LessonState, Mode};
use crate::app::state::persist::{Saved, SavedPrefs};
use crate::app::state::{self, Action, LearnPatch, Theme, settings, share};

/// What the page URL asked for besides state changes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Startup {
    /// `workers=N`: web workers for learning (`None`: the page's default).
    pub workers: Option<usize>,
}

/// What the browser says about the student (CSS media queries).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BrowserPrefs {
    /// `prefers-color-scheme: light`.
    pub light: bool,
    /// `prefers-reduced-motion: reduce`.
    pub reduced_motion: bool,
}

/// Applies the student's preferences, before [`restore`] and [`start`] (so
/// that the lesson they open keeps still with reduced motion): the stored
/// theme, else the browser's colour scheme (a first visit); reduced motion
/// as the browser says.
pub fn prefer(lab: &mut Lab, stored: Option<SavedPrefs>, browser: BrowserPrefs) {
    let first_visit = SavedPrefs {
        theme: if browser.light {
            Theme::Light
        } else {
            Theme::Dark
        },
    };
    lab.apply_all(stored.unwrap_or(first_visit).actions());
    lab.apply(Action::SetReducedMotion(browser.reduced_motion));
}

/// Restores stored settings into `lab`; a value that fails its check is skipped quietly.
pub fn restore(lab: &mut Lab, saved: &Saved) {
    for a in saved.actions() {
        if state::check(&a).is_ok() {
            lab.apply(a);
        }
    }
}

/// Opens the page: the stored progress (`None` on a first visit) and
/// the URL's query (after stored settings, which it overrides). The screen
/// comes first, so that a lesson's scenario never undoes the link's
/// settings: a link's `mode`, else its `lesson`, else the lab when it
/// carries lab settings, else the stored screen (lessons on a first visit).
/// What was wrong with the query becomes the notice.
pub fn start(lab: &mut Lab, stored: Option<LessonState>, search: &str) -> Startup {
    let q = share::parse(search);
    let mut notices = q.notices;
    lab.lessons = stored.unwrap_or_default();
    lab.lessons.index = q.lesson.unwrap_or(lab.lessons.index).min(LESSON_COUNT - 1);
    lab.lessons.mode = match (q.mode, q.lesson) {
        (Some(m), _) => m,
        (None, Some(_)) => Mode::Lessons,
        (None, None) if q.lab_settings => Mode::Lab,
        (None, None) => lab.lessons.mode,
    };
    if lab.lessons.mode == Mode::Lessons {
        lab.apply(Action::SetLesson(lab.lessons.index));
    }
    for a in q.set.actions() {
        lab.apply(a);
    }
    if let Some(seed) = q.seed {
        lab.apply(Action::SetSeed(seed));
    }
    apply_learn_patch(lab, &q.learn, &mut notices);
    if q.autostart_learn {
        lab.apply(Action::Learn);
    }
    lab.state.notes.notice = settings::notice_line(&notices);
    Startup { workers: q.workers }
}

fn apply_learn_patch(lab: &mut Lab, patch: &LearnPatch, notices: &mut Vec<String>) {
    if *patch == LearnPatch::default() {
        return;
    }
    match patch.patched(&lab.state.learning.settings) {
        Ok(s) => {
            lab.apply(Action::SetLearnSettings(s));
        }
        Err(e) => notices.push(e),
    }
}

/// Applies a query to a running page (tests and scripts); see [`start`].
pub fn apply_query(lab: &mut Lab, search: &str) -> Startup {
    let lessons = std::mem::take(&mut lab.lessons);
    start(lab, Some(lessons), search)
}
