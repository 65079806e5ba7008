//! The basin of attraction (thesis Section 4.2, Figure 2): the scanned start
//! states (θ₀, θ̇₀) with φ = 2θ₀, φ̇ = 0, each drawn as a cell as big as the
//! scan's grid step, coloured by what the reference walker did in 10 steps,
//! as the scan fills in, with each outcome's word on its region. A click on
//! a cell, or the keyboard cursor (arrow keys, then Enter), asks to start
//! the walker from that state; the lab snaps it to the scanned cell.

use egui::{Key, Rect, RichText, Role, Sense, Stroke, StrokeKind, Ui, WidgetInfo};
use egui_plot::{PlotPoint, PlotTransform};

use super::basin_words::{Cell, OutcomeGrid, WORDS, paint_words};
use super::plot_key::{KeyEntry, Mark};
use super::plots::key_row_ui;
use super::teaching_plot::teaching_plot;
use super::theme;
use crate::app::palette::{Swatch, basin};
use crate::app::record::UiOut;
use crate::model::State;
use crate::synthesis::training::{BasinOutcome, BasinPoint, ScanGrid};

/// The map's hover text.
const HELP: &str = "Start states with φ = 2θ₀, dφ/dt = 0, a 2-D slice of the 3-D section of \
    heel-strike states. The key, and the words on the map, name the cells: “converge” are \
    within 0.001 rad and 0.01 rad/s of the limit cycle after 10 steps, “walk” still walk but \
    have not converged within 10 steps, “fall” fall (thesis Section 4.2, Figure 2). Click a \
    cell, or move the cursor with the arrow keys and press Enter, to start the walker from \
    that cell's scanned state.";

fn counts(grid: &ScanGrid) -> Cell {
    let n = |r: [f64; 3]| ((r[1] - r[0]) / r[2]).round() as usize + 1;
    [n(grid.theta), n(grid.theta_dot)]
}

/// The cell nearest to `x` on the grid.
fn cell_of(grid: &ScanGrid, theta: f64, theta_dot: f64) -> Cell {
    let [nt, nd] = counts(grid);
    let at = |v: f64, r: [f64; 3], n: usize| ((v - r[0]) / r[2]).round().clamp(0.0, (n - 1) as f64);
    [
        at(theta, grid.theta, nt) as usize,
        at(theta_dot, grid.theta_dot, nd) as usize,
    ]
}

/// The start state of grid cell `c`.
fn cell_state(grid: &ScanGrid, c: Cell) -> State {
    let theta = grid.theta[0] + c[0] as f64 * grid.theta[2];
    let theta_dot = grid.theta_dot[0] + c[1] as f64 * grid.theta_dot[2];
    State::on_section(theta, theta_dot, 0.0)
}

fn swatch_of(o: BasinOutcome) -> &'static Swatch {
    match o {
        BasinOutcome::Converged => &basin::CONVERGED,
        BasinOutcome::Walked => &basin::WALKED,
        BasinOutcome::Fell => &basin::FELL,
    }
}

fn outcome_words(o: Option<BasinOutcome>) -> &'static str {
    match o {
        Some(BasinOutcome::Converged) => "reaches the cycle within 10 steps",
        Some(BasinOutcome::Walked) => "walks, not settled within 10 steps",
        Some(BasinOutcome::Fell) => "falls",
        None => "not scanned yet",
    }
}

/// The screen rectangle of the cell around (θ, θ̇).
fn cell_rect(t: &PlotTransform, grid: &ScanGrid, theta: f64, theta_dot: f64) -> Rect {
    let (h, v) = (0.5 * grid.theta[2], 0.5 * grid.theta_dot[2]);
    t.rect_from_values(
        &PlotPoint::new(theta - h, theta_dot - v),
        &PlotPoint::new(theta + h, theta_dot + v),
    )
}

/// Paints the cells, the walker's start and the cursor over the plot area.
fn paint_cells(
    ui: &Ui,
    t: &PlotTransform,
    points: &[BasinPoint],
    start: State,
    cursor: (Cell, bool),
) {
    let grid = ScanGrid::default();
    let painter = ui.painter().with_clip_rect(*t.frame());
    for p in points {
        let r = cell_rect(t, &grid, p.theta, p.theta_dot);
        painter.rect_filled(r, 0.0, theme::color(ui, swatch_of(p.outcome)));
    }
    let words = OutcomeGrid::new(
        counts(&grid),
        (points.iter()).map(|p| (cell_of(&grid, p.theta, p.theta_dot), p.outcome)),
    );
    let [dx, dy] = t.dpos_dvalue().map(f64::abs);
    let cell_px = [(grid.theta[2] * dx) as f32, (grid.theta_dot[2] * dy) as f32];
    let clear = [cell_of(&grid, start.theta, start.theta_dot), cursor.0];
    paint_words(ui, &painter, &words, cell_px, &clear, |c| {
        t.position_from_point(&PlotPoint::new(
            grid.theta[0] + c[0] * grid.theta[2],
            grid.theta_dot[0] + c[1] * grid.theta_dot[2],
        ))
    });
    let ring = theme::color(ui, &basin::START);
    let c = t.position_from_point(&PlotPoint::new(start.theta, start.theta_dot));
    painter.circle_stroke(c, 6.0, Stroke::new(2.0, ring));
    let (cell, focused) = cursor;
    let s = cell_state(&grid, cell);
    let r = cell_rect(t, &grid, s.theta, s.theta_dot).expand(2.0);
    let width = if focused { 2.5 } else { 1.5 };
    painter.rect_stroke(r, 1.0, Stroke::new(width, ring), StrokeKind::Outside);
}

/// The cursor moved by this frame's arrow keys (while the map has the focus).
fn moved(ui: &Ui, c: Cell, n: Cell) -> Cell {
    let step = |k: Key| ui.input(|i| i.key_pressed(k));
    let mut c = c;
    if step(Key::ArrowRight) {
        c[0] = (c[0] + 1).min(n[0] - 1);
    }
    if step(Key::ArrowLeft) {
        c[0] = c[0].saturating_sub(1);
    }
    if step(Key::ArrowUp) {
        c[1] = (c[1] + 1).min(n[1] - 1);
    }
    if step(Key::ArrowDown) {
        c[1] = c[1].saturating_sub(1);
    }
    c
}

/// The basin map of `points` in `height` px, with the walker's start marked;
/// returns the cells drawn and the start the user chose (a click or Enter), if any.
pub fn basin_plot_ui(
    ui: &mut Ui,
    points: &[BasinPoint],
    start: State,
    height: f32,
    out: &mut UiOut,
) -> (usize, Option<State>) {
    let grid = ScanGrid::default();
    let count = |o| points.iter().filter(|p| p.outcome == o).count();
    // Each cell is a filled rectangle: a band, with the word the map shows.
    let key = WORDS.map(|(o, word)| {
        let name = format!("{} {word}", count(o));
        KeyEntry::new(Mark::Band, theme::color(ui, swatch_of(o)), name)
    });
    let (key_h, _) = key_row_ui(
        ui,
        |ui| {
            ui.label("basin (θ₀, dθ₀/dt)").on_hover_text(HELP);
        },
        &key,
    );
    let id = egui::Id::unique("basin_cursor");
    let n = counts(&grid);
    let cursor = ui
        .data(|d| d.get_temp::<Cell>(id))
        .unwrap_or_else(|| cell_of(&grid, start.theta, start.theta_dot));
    let line = ui.text_style_height(&egui::TextStyle::Small) + ui.spacing().item_spacing.y;
    let (h, v) = (0.5 * grid.theta[2], 0.5 * grid.theta_dot[2]);
    let shown = teaching_plot("basin", height - key_h - line, "θ₀ (rad)", "dθ₀/dt (rad/s)")
        .include_x(grid.theta[0] - h)
        .include_x(grid.theta[1] + h)
        .include_y(grid.theta_dot[0] - v)
        .include_y(grid.theta_dot[1] + v)
        .show(ui, |_| {});
    out.rec.plot("basin_plot", &shown.transform);
    let t = shown.transform;
    let r = ui.interact(*t.frame(), id, Sense::click());
    let (cursor, chosen) = choose(ui, &r, &t, cursor, n);
    ui.data_mut(|d| d.insert_temp(id, cursor));
    let here = cell_state(&grid, cursor);
    let outcome = points
        .iter()
        .find(|p| cell_of(&grid, p.theta, p.theta_dot) == cursor)
        .map(|p| p.outcome);
    let said = format!(
        "cursor θ₀ = {:.3} rad, dθ₀/dt = {:.3} rad/s: {}",
        here.theta,
        here.theta_dot,
        outcome_words(outcome)
    );
    r.widget_info(|| {
        WidgetInfo::labeled(
            Role::Canvas,
            true,
            format!("basin map, {said}; arrow keys move, Enter starts"),
        )
    });
    paint_cells(ui, &t, points, start, (cursor, r.has_focus()));
    let hint = if r.has_focus() {
        " · Enter starts here"
    } else {
        " · click a cell, or Tab here and use the arrow keys"
    };
    ui.add(egui::Label::new(RichText::new(format!("{said}{hint}")).small()).truncate())
        .on_hover_text(HELP);
    (points.len(), chosen)
}

/// The cursor after this frame's click or keys, and the start chosen by a
/// click (at the pointer, snapped by the lab) or by Enter (the cursor's cell).
fn choose(
    ui: &Ui,
    r: &egui::Response,
    t: &PlotTransform,
    cursor: Cell,
    n: Cell,
) -> (Cell, Option<State>) {
    let grid = ScanGrid::default();
    // A click moves the cursor but leaves the keys to the page (no focus).
    if r.clicked()
        && let Some(p) = r.interact_pointer_pos()
    {
        let v = t.value_from_position(p);
        return (
            cell_of(&grid, v.x, v.y),
            Some(State::on_section(v.x, v.y, 0.0)),
        );
    }
    if !r.has_focus() {
        return (cursor, None);
    }
    let filter = egui::EventFilter {
        horizontal_arrows: true,
        vertical_arrows: true,
        ..Default::default()
    };
    ui.memory_mut(|m| m.set_focus_lock_filter(r.id, filter));
    let cursor = moved(ui, cursor, n);
    let enter = ui.input(|i| i.key_pressed(Key::Enter));
    (cursor, enter.then(|| cell_state(&grid, cursor)))
}
