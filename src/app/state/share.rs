//! The share link: settings read from the page URL's query at start-up
//! (`?case=…&param=…&seed=…&slope=…&foot_mass=…&variance=…&autostart=learn`,
//! and the learning keys of [`super::share_learn`])
//! and the URL of the current settings. A bad value is skipped with a notice;
//! the app starts with the default instead.

use super::app_state::AppState;
use super::command::SetRequest;
use super::keys;
use super::settings::{self, MAX_WORKERS, SEED_MAX};
use super::share_learn::{self, LearnPatch};
use crate::app::lessons::{LessonState, Mode};

/// Settings from the URL.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Query {
    /// Case, form, slope, foot mass and variance.
    pub set: SetRequest,
    /// Seed of the learning noise.
    pub seed: Option<u64>,
    /// `autostart=learn`: fit, then learn.
    pub autostart_learn: bool,
    /// σ²_end, reward, batch, elite, iterations, horizon, trials.
    pub learn: LearnPatch,
    /// `workers=N`: web workers for learning (0: learn in the page itself).
    pub workers: Option<usize>,
    /// `mode=lessons|lab`.
    pub mode: Option<Mode>,
    /// `lesson=i` (0-based): open lesson i in lessons mode.
    pub lesson: Option<usize>,
    /// Some lab setting (case, slope, learning…) was given: the link opens the lab.
    pub lab_settings: bool,
    /// What was wrong with the query, one line per problem.
    pub notices: Vec<String>,
}

/// Decodes `%XX` escapes and `+` (space) of a query component.
fn decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        match bytes[i] {
            b'+' => out.push(b' '),
            b'%' if i + 2 < bytes.len() => match (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                (Some(h), Some(l)) => {
                    out.push((h * 16 + l) as u8);
                    i += 2;
                }
                _ => out.push(b'%'),
            },
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Longest query read, bytes; the rest is ignored with a notice.
pub const MAX_QUERY_BYTES: usize = 16 * 1024;

/// Parses `search` (with or without the leading `?`); never fails.
pub fn parse(search: &str) -> Query {
    let mut q = Query::default();
    let search = if search.len() > MAX_QUERY_BYTES {
        q.notices.push(format!(
            "the link's query of {} bytes was cut to its first {MAX_QUERY_BYTES}",
            search.len()
        ));
        let mut end = MAX_QUERY_BYTES;
        while !search.is_char_boundary(end) {
            end -= 1;
        }
        &search[..end]
    } else {
        search
    };
    let search = search.strip_prefix('?').unwrap_or(search);
    for pair in search.split('&').filter(|p| !p.is_empty()) {
        let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
        let (k, v) = (decode(k), decode(v));
        if let Err(e) = parse_pair(&mut q, &k, &v) {
            q.notices.push(e);
        }
    }
    q
}

/// Reads one `key=value` into `q`.
fn parse_pair(q: &mut Query, k: &str, v: &str) -> Result<(), String> {
    if !keys::is_link_key(k) {
        return Err(format!("unknown URL setting {:?}", settings::short(k)));
    }
    let lab_key = !keys::LINK_SCREEN_KEYS.contains(&k);
    let result = match k {
        "case" => settings::case(v).map(|c| q.set.case = Some(c)),
        "param" => settings::form(v).map(|p| q.set.param = Some(p)),
        "slope" => {
            settings::number_text("slope", v, settings::slope).map(|x| q.set.slope = Some(x))
        }
        "foot_mass" => settings::number_text("foot_mass", v, settings::foot_mass)
            .map(|x| q.set.foot_mass = Some(x)),
        "variance" => settings::number_text("variance", v, settings::variance)
            .map(|x| q.set.variance = Some(x)),
        "seed" => match v.trim().parse::<u64>() {
            Ok(s) if s <= SEED_MAX => {
                q.seed = Some(s);
                Ok(())
            }
            _ => Err(format!(
                "seed {:?} is not a whole number in 0..={SEED_MAX}",
                settings::short(v)
            )),
        },
        "autostart" if v == "learn" => {
            q.autostart_learn = true;
            Ok(())
        }
        "autostart" => Err(format!(
            "autostart {:?}: only autostart=learn is known",
            settings::short(v)
        )),
        "workers" => {
            settings::whole_text("workers", v, 0, MAX_WORKERS).map(|n| q.workers = Some(n))
        }
        "mode" => Mode::parse(v).map(|m| q.mode = Some(m)),
        "lesson" => v
            .trim()
            .parse::<usize>()
            .map_err(|_| format!("lesson {:?} is not a lesson number", settings::short(v)))
            .and_then(LessonState::check_index)
            .map(|i| q.lesson = Some(i)),
        other => q
            .learn
            .parse_pair(other, v)
            .unwrap_or_else(|| Err(format!("unknown URL setting {:?}", settings::short(other)))),
    };
    if result.is_ok() && lab_key {
        q.lab_settings = true;
    }
    result
}

/// The settings a share link carries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shared<'a> {
    /// Case name (left out when "custom").
    pub case: &'a str,
    /// "pf" or "unconstrained".
    pub param: &'a str,
    /// Slope, rad.
    pub slope: f64,
    /// Foot mass, kg.
    pub foot_mass: f64,
    /// σ²_start.
    pub variance: f64,
    /// Learning seed.
    pub seed: u64,
    /// Learning runs now: the link starts learning too (`autostart=learn`).
    pub autostart_learn: bool,
}

/// The query string for `s`, starting with `?`. Slope and foot mass always
/// go in (they override the case), so a custom model round-trips too.
pub fn query(s: &Shared<'_>) -> String {
    let mut out = String::from("?");
    if s.case != "custom" {
        out.push_str(&format!("case={}&", s.case));
    }
    out.push_str(&format!(
        "param={}&seed={}&slope={}&foot_mass={}&variance={:e}",
        s.param, s.seed, s.slope, s.foot_mass, s.variance
    ));
    if s.autostart_learn {
        out.push_str("&autostart=learn");
    }
    out
}

/// The share link of `s`'s settings, on the page at `base`.
pub fn share_url(s: &AppState, base: &str) -> String {
    let p = s.walker.params();
    let learning = &s.learning;
    let shared = Shared {
        case: super::case_of(p).as_str(),
        param: s.policy.form.as_str(),
        slope: p.slope,
        foot_mass: p.foot_mass,
        variance: learning.settings.variance(),
        seed: learning.settings.seed,
        autostart_learn: learning.job.as_ref().is_some_and(|l| l.is_running()),
    };
    format!(
        "{base}{}{}",
        query(&shared),
        share_learn::query(&learning.settings)
    )
}
