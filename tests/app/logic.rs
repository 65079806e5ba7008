//! The browser app's logic, natively: one state, one way to change it.
//! Actions from every source are checked in one place; "reset all" is a
//! fresh state; the URL, stored settings and commands become the same
//! actions as the panel's; fitting, learning, model changes and files work
//! frame by frame without a browser.

use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::startup;
use limit_cycle_lab::app::state::persist::Saved;
use limit_cycle_lab::app::state::{Action, AppState, Effect, FilePurpose, Resources, command};
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::model::Case;

use super::page::still as clock;

/// A lab in lab mode (the full dashboard).
fn lab() -> Lab {
    let (res, error) = Resources::new(clock);
    assert_eq!(error, None);
    let mut lab = Lab::new(res, error);
    startup::start(&mut lab, None, "?mode=lab");
    lab
}

/// Runs frames until `done` holds (at most `limit` frames).
fn frames_until(lab: &mut Lab, limit: usize, done: impl Fn(&Lab) -> bool) -> usize {
    for n in 0..limit {
        if done(lab) {
            return n;
        }
        lab.frame(1.0 / 60.0);
    }
    panic!("not done after {limit} frames");
}

/// The settings a fresh page shows.
fn settings_of(s: &AppState) -> Saved {
    Saved::of(s)
}

#[test]
fn an_out_of_range_value_is_refused_from_any_source_and_nothing_changes() {
    let mut lab = lab();
    let before = settings_of(&lab.state);
    lab.apply(Action::SetModel {
        slope: Some(5.0),
        foot_mass: None,
    });
    let error = lab.state.notes.error.clone().unwrap_or_default();
    assert!(
        error.contains("slope 5 rad is outside [-0.5, 0.5] rad"),
        "the core's range: {error}"
    );
    lab.apply(Action::SetModel {
        slope: Some(0.05),
        foot_mass: None,
    });
    let error = lab.state.notes.error.clone().unwrap_or_default();
    assert!(
        error.contains("slope") && error.contains("0.02"),
        "the slider's range: {error}"
    );
    lab.apply(Action::SetPush(0.5));
    assert!(
        lab.state
            .notes
            .error
            .as_deref()
            .unwrap_or("")
            .contains("push")
    );
    lab.apply(Action::SetVariance(f64::NAN));
    assert_eq!(settings_of(&lab.state), before);
    // Stored settings go through the same checks: a push of 0.5 (the slider
    // allows ±0.3) is skipped, the valid values are restored, and no error shows.
    let mut saved = before;
    saved.push = 0.5;
    saved.slope = 0.001;
    let mut other = self::lab();
    startup::restore(&mut other, &saved);
    assert_eq!(other.state.push, -0.05);
    assert_eq!(other.state.walker.params().slope, 0.001);
    assert_eq!(other.state.notes.error, None);
}

#[test]
fn reset_all_is_a_fresh_state() {
    let mut lab = lab();
    let fresh = settings_of(&lab.state);
    lab.apply_all([
        Action::Preset(Case::SlopeModified),
        Action::SetPush(0.1),
        Action::SetForm(PolicyForm::Unconstrained),
        Action::SetVariance(1e-6),
        Action::SetSeed(7),
        Action::TogglePlay,
        Action::Fit,
    ]);
    frames_until(&mut lab, 2000, |l| l.state.policy.fit.is_none());
    assert!(lab.state.walker.policy().is_some());
    assert_ne!(settings_of(&lab.state), fresh);
    lab.apply(Action::ResetAll);
    assert_eq!(settings_of(&lab.state), fresh);
    assert!(lab.state.walker.policy().is_none());
    assert!(lab.state.playback.playing);
    assert!(lab.state.learning.runs.list().is_empty());
    // The training data is a cache and survives: the next fit skips the scan.
    assert!(lab.res.training.is_some());
}

#[test]
fn learn_fits_first_then_learns_and_a_model_change_keeps_the_run() {
    let mut lab = lab();
    lab.apply_all([Action::Preset(Case::SlopeModified), Action::Learn]);
    assert!(
        lab.state.policy.fit.is_some(),
        "learn without a policy fits first"
    );
    frames_until(&mut lab, 4000, |l| {
        l.state
            .learning
            .job
            .as_ref()
            .is_some_and(|j| j.iteration().0 >= 2)
    });
    assert_eq!(
        lab.state.walker.policy(),
        lab.state.learning.job.as_ref().map(|j| j.policy())
    );
    lab.apply(Action::SetModel {
        slope: Some(0.002),
        foot_mass: None,
    });
    assert!(
        lab.state.learning.job.is_none(),
        "the run ends with the model"
    );
    assert_eq!(lab.state.learning.runs.list().len(), 1, "and is kept");
    lab.frame(1.0 / 60.0);
    let verdict = lab
        .state
        .notes
        .model_change
        .as_ref()
        .map(|c| c.verdict.as_str());
    assert!(matches!(verdict, Some("walks" | "falls")), "{verdict:?}");
    lab.apply(Action::Refit);
    assert!(lab.state.notes.model_change.is_none() && lab.state.policy.fit.is_some());
}

#[test]
fn a_share_link_reproduces_the_settings() {
    let mut lab = lab();
    lab.res.base_url = "http://x/".into();
    lab.apply_all([
        Action::Preset(Case::MassModified),
        Action::SetForm(PolicyForm::Unconstrained),
        Action::SetVariance(1e-9),
        Action::SetSeed(3),
    ]);
    let link = lab.share_url();
    let query = link.strip_prefix("http://x/").expect("base");
    let mut other = self::lab();
    startup::apply_query(&mut other, query);
    assert_eq!(other.state.notes.notice, None, "{link}");
    assert_eq!(settings_of(&other.state), settings_of(&lab.state));
}

#[test]
fn a_bad_link_gives_one_short_notice() {
    let mut lab = lab();
    startup::apply_query(
        &mut lab,
        "?slope=banana&case=nope&seed=99999999999&r_step=1e9&param=pf",
    );
    let notice = lab.state.notes.notice.clone().expect("a notice");
    for word in ["slope", "case", "seed", "r_step"] {
        assert!(notice.contains(word), "{notice}");
    }
    // 12,500 unknown keys, or one key of 1 MB: the notice stays short.
    let many: String = (0..12_500).map(|i| format!("k{i}=1&")).collect();
    startup::apply_query(&mut lab, &many);
    let notice = lab.state.notes.notice.clone().expect("a notice");
    assert!(
        notice.chars().count() < 700 && notice.contains("more"),
        "{}",
        notice.len()
    );
    startup::apply_query(&mut lab, &format!("?{}=1", "x".repeat(1 << 20)));
    let notice = lab.state.notes.notice.clone().expect("a notice");
    assert!(notice.chars().count() < 700, "{}", notice.len());
}

#[test]
fn commands_become_the_panel_actions() {
    assert_eq!(
        command::parse(r#"{"action":"learn"}"#),
        Ok(vec![Action::Learn])
    );
    assert_eq!(
        command::parse(r#"{"set":{"case":"slope-modified","slope":0.001}}"#),
        Ok(vec![
            Action::Preset(Case::SlopeModified),
            Action::SetModel {
                slope: Some(0.001),
                foot_mass: None
            }
        ])
    );
    for bad in [
        r#"{"set":{"slope":5}}"#,
        "123",
        "true",
        r#"{"action":7}"#,
        "{",
        r#"{"set":{}}"#,
    ] {
        assert!(command::parse(bad).is_err(), "{bad}");
    }
    let huge = format!(r#"{{"action":"{}"}}"#, "a".repeat(1 << 20));
    let e = command::parse(&huge).expect_err("a 1 MB command");
    assert!(e.len() < 200, "{e}");
}

#[test]
fn files_load_by_the_same_rules_as_the_cli() {
    let mut lab = lab();
    lab.apply_all([Action::Preset(Case::SlopeModified), Action::Fit]);
    frames_until(&mut lab, 2000, |l| l.state.policy.fit.is_none());
    let effects = lab.apply(Action::ExportPolicy);
    let Some(Effect::Download { text, .. }) = effects.first() else {
        panic!("no download: {effects:?}");
    };
    let open = |lab: &mut Lab, name: &str, bytes: Vec<u8>| {
        lab.apply(Action::FileOpened {
            purpose: FilePurpose::Policy,
            name: name.into(),
            bytes: Ok(bytes),
        });
        lab.state.notes.file_note.clone().unwrap_or_default()
    };
    let mut bom = b"\xEF\xBB\xBF".to_vec();
    bom.extend_from_slice(text.as_bytes());
    let note = open(&mut lab, "bom.json", bom);
    assert!(note.starts_with("loaded bom.json"), "{note}");
    let mut bad = text.as_bytes().to_vec();
    bad.insert(10, 0xFF);
    let note = open(&mut lab, "bad.json", bad);
    assert!(
        note.starts_with("could not load bad.json") && note.contains("UTF-8"),
        "{note}"
    );
    let wrong = text.replace("\"radius_scale\":", "\"radius_scale\": -1, \"x\":");
    let note = open(&mut lab, "wrong.json", wrong.into_bytes());
    assert!(note.starts_with("could not load wrong.json"), "{note}");
}
