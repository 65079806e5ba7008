//! The share link: settings read from the page URL's query at start-up
//! (`?case=…&param=…&seed=…&slope=…&foot_mass=…&variance=…&autostart=learn`,
//! and the learning keys of [`super::share_learn`])
//! and the URL of the current settings. A bad value is skipped with a notice;
//! the app starts with the default instead.

use super::checks;
use super::command::SetRequest;
use super::learn_settings::SEED_MAX;
use super::share_learn::LearnPatch;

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

/// Parses `search` (with or without the leading `?`); never fails.
pub fn parse(search: &str) -> Query {
    let mut q = Query::default();
    let search = search.strip_prefix('?').unwrap_or(search);
    for pair in search.split('&').filter(|p| !p.is_empty()) {
        let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
        let (k, v) = (decode(k), decode(v));
        let result = match k.as_str() {
            "case" => checks::case(&v).map(|c| q.set.case = Some(c)),
            "param" => checks::param(&v).map(|p| q.set.param = Some(p)),
            "slope" => {
                checks::number_text("slope", &v, checks::slope).map(|x| q.set.slope = Some(x))
            }
            "foot_mass" => checks::number_text("foot_mass", &v, checks::foot_mass)
                .map(|x| q.set.foot_mass = Some(x)),
            "variance" => checks::number_text("variance", &v, checks::variance)
                .map(|x| q.set.variance = Some(x)),
            "seed" => match v.trim().parse::<u64>() {
                Ok(s) if s <= SEED_MAX => {
                    q.seed = Some(s);
                    Ok(())
                }
                _ => Err(format!(
                    "seed {v:?} is not a whole number in 0..={SEED_MAX}"
                )),
            },
            "autostart" if v == "learn" => {
                q.autostart_learn = true;
                Ok(())
            }
            "autostart" => Err(format!("autostart {v:?}: only autostart=learn is known")),
            "workers" => match v.trim().parse::<usize>() {
                Ok(n) if n <= super::worker_pool::MAX_WORKERS => {
                    q.workers = Some(n);
                    Ok(())
                }
                _ => Err(format!(
                    "workers {v:?}: expected 0 to {} (0 learns in the page itself)",
                    super::worker_pool::MAX_WORKERS
                )),
            },
            other => q
                .learn
                .parse_pair(other, &v)
                .unwrap_or_else(|| Err(format!("unknown URL setting {other:?}"))),
        };
        if let Err(e) = result {
            q.notices.push(e);
        }
    }
    q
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

/// The "copy share link" button; `url` builds the link, `shown` keeps the
/// last one on screen (selectable, in case the clipboard is blocked).
pub fn share_ui(ui: &mut egui::Ui, url: impl FnOnce() -> String, shown: &mut Option<String>) {
    if ui
        .button("copy share link")
        .on_hover_text(
            "Copies a link to this page with the current case, form, slope, foot mass, \
             learning settings and seed; opening it starts the app with these settings (and \
             starts learning if it runs now).",
        )
        .clicked()
    {
        let link = url();
        ui.ctx().copy_text(link.clone());
        *shown = Some(link);
    }
    if let Some(link) = shown {
        ui.add(egui::TextEdit::singleline(link).desired_width(f32::INFINITY))
            .on_hover_text(
                "The share link (also copied to the clipboard); select it to copy by hand.",
            );
    }
}

/// The notice banner about a bad URL; returns false once dismissed.
pub fn notice_ui(ui: &mut egui::Ui, notice: &str) -> bool {
    let mut keep = true;
    ui.horizontal_wrapped(|ui| {
        ui.colored_label(
            egui::Color32::from_rgb(255, 200, 90),
            format!("Some link settings were ignored, defaults used instead: {notice}"),
        );
        if ui
            .small_button("dismiss")
            .on_hover_text("Hide this notice.")
            .clicked()
        {
            keep = false;
        }
    });
    keep
}
