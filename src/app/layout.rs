//! Where everything goes on screen, from the viewport's size alone: plain
//! arithmetic, tested natively for the phone (390 × 844), the tablet
//! (1024 × 768), the laptop (1280 × 720) and larger, so that no two regions
//! overlap, all lie inside the viewport and no plot is narrower than
//! [`MIN_PLOT_WIDTH`]. Wide screens put the lesson or the controls beside the
//! walker; narrow ones stack walker, lesson and plots, with the lab's
//! controls in a bottom sheet, and short landscape ones (a phone on its
//! side, 200 % zoom of a laptop) use two columns, so that a plot keeps
//! [`MIN_PLOT_HEIGHT`] and the lesson's text room. Plots that do not fit
//! side by side get tabs.

use crate::app::lessons::{Mode, Plot};

/// A rectangle in CSS px: x, y, width, height.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rect {
    /// Left edge.
    pub x: f32,
    /// Top edge.
    pub y: f32,
    /// Width.
    pub w: f32,
    /// Height.
    pub h: f32,
}

impl Rect {
    /// A rectangle from its left, top, width and height.
    pub fn new(x: f32, y: f32, w: f32, h: f32) -> Self {
        Self {
            x,
            y,
            w: w.max(0.0),
            h: h.max(0.0),
        }
    }

    /// Right edge.
    pub fn right(&self) -> f32 {
        self.x + self.w
    }

    /// Bottom edge.
    pub fn bottom(&self) -> f32 {
        self.y + self.h
    }

    /// Whether the interiors of `self` and `o` meet.
    pub fn overlaps(&self, o: &Rect) -> bool {
        self.x < o.right() && o.x < self.right() && self.y < o.bottom() && o.y < self.bottom()
    }

    /// Whether `self` lies inside `o` (edges may touch).
    pub fn inside(&self, o: &Rect) -> bool {
        self.x >= o.x && self.y >= o.y && self.right() <= o.right() && self.bottom() <= o.bottom()
    }

    /// The top `h` px, and the rest below.
    fn split_top(&self, h: f32) -> (Rect, Rect) {
        let h = h.clamp(0.0, self.h);
        (
            Rect::new(self.x, self.y, self.w, h),
            Rect::new(self.x, self.y + h, self.w, self.h - h),
        )
    }

    /// The left `w` px, and the rest to the right.
    fn split_left(&self, w: f32) -> (Rect, Rect) {
        let w = w.clamp(0.0, self.w);
        (
            Rect::new(self.x, self.y, w, self.h),
            Rect::new(self.x + w, self.y, self.w - w, self.h),
        )
    }
}

/// Narrowest plot, px.
pub const MIN_PLOT_WIDTH: f32 = 250.0;
/// Below this width the page stacks its regions (phone, narrow tablet), px.
pub const NARROW_BELOW: f32 = 900.0;
/// The playback bar carries the speed slider from this width on (else the
/// lab's controls carry it), px.
pub const SPEED_IN_BAR_FROM: f32 = 600.0;
/// Height of the top bar (title, mode, lessons, help), px.
pub const TOP_BAR: f32 = 44.0;
/// Height of the playback bar at the bottom centre, px.
pub const BOTTOM_BAR: f32 = 48.0;
/// Height of one row of the plots' tab strip, px.
pub const TABS: f32 = 36.0;
/// A tab's width estimate: px per character of its label, plus its padding
/// and the gap to the next tab (egui's default font at the touch size).
const TAB_PX_PER_CHAR: f32 = 7.0;
const TAB_PAD_PX: f32 = 12.0;
/// Width of the lab's controls panel on wide screens, px.
pub const CONTROLS_WIDTH: f32 = 300.0;
/// The least height of a plot's region on a narrow screen, px: its title
/// and key, its x axis and some 60 px of data.
pub const MIN_PLOT_HEIGHT: f32 = 130.0;
/// Below this height of the page between its bars a wide enough narrow
/// screen uses two columns, px.
pub const COMPACT_BELOW: f32 = 480.0;
/// The narrowest left column of two (the lesson, or the walker in the lab), px.
const MIN_COLUMN_WIDTH: f32 = 240.0;
/// The walker's share of the height between the bars on a narrow screen,
/// and its least and most height there, px.
const WALKER_SHARE: f32 = 0.26;
const MIN_WALKER_HEIGHT: f32 = 100.0;
const MAX_WALKER_HEIGHT: f32 = 300.0;
/// The plots' share below the walker in a narrow lesson (the lesson's text
/// gets the rest), and beside the lesson in two columns.
const PLOTS_SHARE: f32 = 0.42;
const COMPACT_PLOTS_SHARE: f32 = 0.55;

/// What to lay out.
#[derive(Clone, Debug, PartialEq)]
pub struct Want<'a> {
    /// The viewport, px.
    pub width: f32,
    /// The viewport, px.
    pub height: f32,
    /// Lessons or lab.
    pub mode: Mode,
    /// The pictures to show, most important first.
    pub plots: &'a [Plot],
    /// The plot the tabs start at.
    pub first_plot: usize,
    /// On a narrow screen, the lab's controls sheet is open.
    pub sheet_open: bool,
}

/// Where everything goes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Plan {
    /// The page is narrow: stacked regions, touch-sized controls.
    pub narrow: bool,
    /// Title, mode switch, lessons, help.
    pub top_bar: Rect,
    /// Play, stride, reset, speed; bottom centre.
    pub bottom_bar: Rect,
    /// The playback bar has room for the speed slider; the lab's controls
    /// carry it only when it does not (one place for each control).
    pub speed_in_bar: bool,
    /// The lesson (lessons mode).
    pub lesson: Option<Rect>,
    /// The lab's controls (a side panel, or the open sheet on narrow screens).
    pub controls: Option<Rect>,
    /// The walker.
    pub walker: Rect,
    /// The plot tabs, when not every plot fits.
    pub tabs: Option<Rect>,
    /// The plots shown, left to right.
    pub plots: Vec<(Plot, Rect)>,
}

/// The plan for `want`.
pub fn plan(want: &Want<'_>) -> Plan {
    let screen = Rect::new(0.0, 0.0, want.width, want.height);
    let (top_bar, rest) = screen.split_top(TOP_BAR);
    let (middle, bottom) = rest.split_top(rest.h - BOTTOM_BAR);
    let narrow = want.width < NARROW_BELOW;
    let mut plan = Plan {
        narrow,
        top_bar,
        bottom_bar: bottom,
        speed_in_bar: bottom.w >= SPEED_IN_BAR_FROM,
        ..Plan::default()
    };
    let content = if narrow {
        narrow_regions(want, middle, &mut plan)
    } else {
        wide_regions(want, middle, &mut plan)
    };
    let Some(area) = content else {
        return plan;
    };
    place_plots(want, area, &mut plan);
    plan
}

/// Wide: the lesson or the controls on the left; walker above the plots on
/// the right. Returns the plots' area.
fn wide_regions(want: &Want<'_>, middle: Rect, plan: &mut Plan) -> Option<Rect> {
    let side_w = match want.mode {
        Mode::Lessons => (0.3 * want.width).clamp(320.0, 420.0),
        Mode::Lab => CONTROLS_WIDTH,
    };
    let (side, right) = middle.split_left(side_w);
    match want.mode {
        Mode::Lessons => plan.lesson = Some(side),
        Mode::Lab => plan.controls = Some(side),
    }
    let plots_h = (0.42 * right.h).clamp(230.0, 440.0);
    let (walker, plots) = right.split_top(right.h - plots_h);
    plan.walker = walker;
    Some(plots)
}

/// Narrow: walker on top; then the lesson and the plots, or in the lab the
/// plots (or the open controls sheet in their place); a short landscape
/// screen (a phone on its side, a zoomed page) puts two columns side by
/// side instead ([`compact_regions`]). Returns the plots' area.
fn narrow_regions(want: &Want<'_>, middle: Rect, plan: &mut Plan) -> Option<Rect> {
    if middle.h < COMPACT_BELOW && middle.w >= MIN_PLOT_WIDTH + 8.0 + MIN_COLUMN_WIDTH {
        return compact_regions(want, middle, plan);
    }
    let walker_h = (WALKER_SHARE * middle.h).clamp(MIN_WALKER_HEIGHT, MAX_WALKER_HEIGHT);
    let (walker, below) = middle.split_top(walker_h);
    plan.walker = walker;
    match want.mode {
        Mode::Lessons => {
            let plots_h = plots_height(want.plots, below, PLOTS_SHARE);
            let (lesson, plots) = below.split_top(below.h - plots_h);
            plan.lesson = Some(lesson);
            Some(plots)
        }
        Mode::Lab if want.sheet_open => {
            plan.controls = Some(below);
            None
        }
        Mode::Lab => Some(below),
    }
}

/// Short and wide enough for two columns: in the lessons the lesson on the
/// left, the walker above the plots on the right; in the lab the walker on
/// the left, the plots (or the open controls sheet) on the right.
fn compact_regions(want: &Want<'_>, middle: Rect, plan: &mut Plan) -> Option<Rect> {
    let right_w = (0.5 * middle.w).max(MIN_PLOT_WIDTH + 8.0);
    let (left, right) = middle.split_left(middle.w - right_w);
    match want.mode {
        Mode::Lessons => {
            plan.lesson = Some(left);
            let plots_h = plots_height(want.plots, right, COMPACT_PLOTS_SHARE);
            let (walker, plots) = right.split_top(right.h - plots_h);
            plan.walker = walker;
            Some(plots)
        }
        Mode::Lab => {
            plan.walker = left;
            if want.sheet_open {
                plan.controls = Some(right);
                None
            } else {
                Some(right)
            }
        }
    }
}

/// The height of the plots' area in `area`: `share` of it, but at least
/// one plot of [`MIN_PLOT_HEIGHT`] with the tab strip it needs.
fn plots_height(plots: &[Plot], area: Rect, share: f32) -> f32 {
    let fit = ((area.w / MIN_PLOT_WIDTH).floor() as usize).clamp(1, plots.len().max(1));
    let tabs = if fit < plots.len() {
        TABS * tab_rows(plots, area.w)
    } else {
        0.0
    };
    (share * area.h).max(MIN_PLOT_HEIGHT + tabs).min(area.h)
}

/// Rows the tab strip needs at `width` px, so a wrapped tab is not cut off.
fn tab_rows(plots: &[Plot], width: f32) -> f32 {
    let chars = |p: &Plot| p.label().chars().count() as f32;
    let total: f32 = plots
        .iter()
        .map(|p| chars(p) * TAB_PX_PER_CHAR + TAB_PAD_PX)
        .sum();
    (total / (width - 8.0).max(1.0)).ceil().max(1.0)
}

/// As many plots side by side as fit at [`MIN_PLOT_WIDTH`]; tabs for the rest.
fn place_plots(want: &Want<'_>, area: Rect, plan: &mut Plan) {
    let n = want.plots.len();
    if n == 0 {
        return;
    }
    let fit = ((area.w / MIN_PLOT_WIDTH).floor() as usize).clamp(1, n);
    let row = if fit < n {
        let (tabs, row) = area.split_top(TABS * tab_rows(want.plots, area.w));
        plan.tabs = Some(tabs);
        row
    } else {
        area
    };
    let w = row.w / fit as f32;
    let first = want.first_plot % n;
    plan.plots = (0..fit)
        .map(|k| {
            let plot = want.plots[(first + k) % n];
            (plot, Rect::new(row.x + k as f32 * w, row.y, w, row.h))
        })
        .collect();
}
