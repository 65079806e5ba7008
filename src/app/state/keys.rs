//! The one table of the words outside input may use: `lcl_command`'s
//! actions and settings, and the share link's keys. The parsers
//! (`command.rs`, `share.rs`) read them from here, their messages list them
//! from here, and the fuzzer draws from [`all`].

use super::action::Action;

/// `{"action": NAME}`: each name and the action it asks for.
pub const COMMAND_ACTIONS: [(&str, Action); 13] = [
    ("learn", Action::Learn),
    ("pause", Action::Pause),
    ("iterate", Action::OneIteration),
    ("fit", Action::Fit),
    ("reset", Action::ResetWalker),
    ("reset_policy", Action::ResetPolicy),
    ("reset_all", Action::ResetAll),
    ("push", Action::Push),
    ("stride", Action::OneStride),
    ("lesson_next", Action::LessonNext),
    ("lesson_prev", Action::LessonPrev),
    ("passive", Action::Passive),
    ("virtual_gravity", Action::VirtualGravity),
];

/// `{"action":"start_from","state":[θ, φ, θ̇, φ̇]}`: the name and its argument's key.
pub const START_FROM: (&str, &str) = ("start_from", "state");
/// `{"action":"predict","choice":i}`.
pub const PREDICT: (&str, &str) = ("predict", "choice");
/// `{"action": NAME, …}` with an argument: the name and its argument's key.
pub const COMMAND_ACTIONS_WITH_ARGUMENT: [(&str, &str); 2] = [START_FROM, PREDICT];

/// The keys of `{"set": {…}}`.
pub const SET_KEYS: [&str; 11] = [
    "slope",
    "foot_mass",
    "variance",
    "param",
    "case",
    "fast",
    "lesson",
    "mode",
    "virtual_slope",
    "push_kind",
    "theme",
];

/// The share link's keys for the screen and the page (not lab settings).
pub const LINK_SCREEN_KEYS: [&str; 3] = ["mode", "lesson", "workers"];

/// The share link's lab settings: the model, the form, the seed and the start.
pub const LINK_LAB_KEYS: [&str; 7] = [
    "case",
    "param",
    "slope",
    "foot_mass",
    "variance",
    "seed",
    "autostart",
];

/// The share link's learning-run keys (`share_learn.rs`).
pub const LINK_LEARN_KEYS: [&str; 12] = [
    "variance_end",
    "reward",
    "r_step",
    "r_change",
    "r_time",
    "r_ankle",
    "r_hip",
    "batch",
    "elite",
    "iterations",
    "horizon",
    "trials",
];

/// The names of the argument-free command actions, for messages.
pub fn command_action_names() -> impl Iterator<Item = &'static str> {
    let plain = COMMAND_ACTIONS.iter().map(|(name, _)| *name);
    plain.chain(COMMAND_ACTIONS_WITH_ARGUMENT.iter().map(|(name, _)| *name))
}

/// The action a plain command name asks for.
pub fn command_action(name: &str) -> Option<Action> {
    (COMMAND_ACTIONS.iter())
        .find(|(n, _)| *n == name)
        .map(|(_, a)| a.clone())
}

/// Whether `key` is a share-link key.
pub fn is_link_key(key: &str) -> bool {
    LINK_SCREEN_KEYS.contains(&key)
        || LINK_LAB_KEYS.contains(&key)
        || LINK_LEARN_KEYS.contains(&key)
}

/// `words` as "a, b, c or d".
pub fn listed<'a>(words: impl IntoIterator<Item = &'a str>) -> String {
    let words: Vec<&str> = words.into_iter().collect();
    match words.split_last() {
        None => String::new(),
        Some((last, [])) => (*last).to_owned(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}

/// Every word the parsers know: the top-level keys, the actions and their
/// argument keys, the settings and the link's keys (the fuzzer's vocabulary).
pub fn all() -> Vec<&'static str> {
    let mut words = vec!["action", "set"];
    words.extend(command_action_names());
    words.extend(COMMAND_ACTIONS_WITH_ARGUMENT.iter().map(|(_, arg)| *arg));
    words.extend(SET_KEYS);
    words.extend(LINK_SCREEN_KEYS);
    words.extend(LINK_LAB_KEYS);
    words.extend(LINK_LEARN_KEYS);
    words.sort_unstable();
    words.dedup();
    words
}
