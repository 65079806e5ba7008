//! `lcl figures --quick`: every SVG of the index exists directly in DIR,
//! parses as XML, has a title naming its thesis figure, labelled axes, a
//! legend and plotted data (a polyline of many points or many dots). And
//! what the figures must show (issue 26): round-off fields as text, not
//! arrows; arrowheads; equal scales on (θ, φ); an E − E₀ panel on every
//! energy figure; tick labels that tell their ticks apart; the basin's
//! categories by colour and by shape; the training runs' trajectories.
//! And the physics review's points: joint lines broken at the leg swap,
//! returns without a unit and learning bands that stay ≥ 0, kinetic energy
//! on its own axis, and curves drawn finer than a pixel (no false staircases).

#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // a test may start the binary

use std::collections::BTreeSet;
use std::process::Command;
use std::sync::OnceLock;

use roxmltree::{Document, Node};

/// The text a round-off field or torque trace shows instead of its marks.
const NO_TORQUE: &str = "no torque (|τ| < 1e-9 N·m)";

/// Points of an SVG polyline's `points` attribute.
fn points(node: Node) -> usize {
    node.attribute("points")
        .map_or(0, |p| p.split_whitespace().count())
}

/// `lcl figures --quick` run once: the directory and its index.
fn figures() -> &'static (std::path::PathBuf, serde_json::Value) {
    static RUN: OnceLock<(std::path::PathBuf, serde_json::Value)> = OnceLock::new();
    RUN.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("lcl-figures-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let out = Command::new(env!("CARGO_BIN_EXE_lcl"))
            .args(["figures", "--quick", "--out"])
            .arg(&dir)
            .output()
            .expect("run lcl figures");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = std::fs::read_to_string(dir.join("index.json")).expect("index.json");
        let index = serde_json::from_str(&text).expect("index.json is JSON");
        (dir, index)
    })
}

fn entries() -> &'static [serde_json::Value] {
    figures().1["figures"].as_array().expect("figures")
}

fn svg_text(file: &str) -> String {
    std::fs::read_to_string(figures().0.join(file)).expect(file)
}

/// The trimmed contents of every `<text>`.
fn texts(doc: &Document) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or("").trim().to_string())
        .collect()
}

/// Data marks: 2-point polylines not drawn in the axes' black.
fn segments<'a>(doc: &'a Document) -> Vec<Node<'a, 'a>> {
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline") && points(*n) == 2)
        .filter(|n| n.attribute("stroke") != Some("#000000"))
        .collect()
}

fn count(doc: &Document, tag: &str) -> usize {
    doc.descendants().filter(|n| n.has_tag_name(tag)).count()
}

fn attr(n: &Node, name: &str) -> f64 {
    n.attribute(name)
        .and_then(|v| v.parse().ok())
        .unwrap_or(f64::NAN)
}

/// Numeric tick labels as (position px, value, text): the x axis' (centred,
/// sharing a y) and the y axes' (right-aligned, sharing an x), the larger
/// group each; the y labels split by panel (values fall as y grows).
type Ticks = Vec<(f64, f64, String)>;
fn ticks(doc: &Document) -> (Ticks, Vec<Ticks>) {
    let numeric: Vec<Node> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter(|n| n.text().is_some_and(|t| t.trim().parse::<f64>().is_ok()))
        .collect();
    let group = |anchor: &str, key: &str, along: &str| -> Ticks {
        let mut by: std::collections::BTreeMap<String, Ticks> = Default::default();
        for n in numeric
            .iter()
            .filter(|n| n.attribute("text-anchor") == Some(anchor))
        {
            let text = n.text().unwrap_or("").trim().to_string();
            let value = text.parse().unwrap_or(f64::NAN);
            by.entry(n.attribute(key).unwrap_or("").into())
                .or_default()
                .push((attr(n, along), value, text));
        }
        by.into_values().max_by_key(Vec::len).unwrap_or_default()
    };
    let mut y = group("end", "x", "y");
    y.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut panels: Vec<Ticks> = Vec::new();
    for t in y {
        match panels.last_mut() {
            Some(p) if p.last().is_some_and(|l| l.1 > t.1) => p.push(t),
            _ => panels.push(vec![t]),
        }
    }
    (group("middle", "y", "x"), panels)
}

/// |px per axis unit| from the outermost ticks.
fn px_per_unit(t: &Ticks) -> f64 {
    let (a, b) = (t.first().expect("ticks"), t.last().expect("ticks"));
    ((b.0 - a.0) / (b.1 - a.1)).abs()
}

#[test]
fn every_figure_is_an_svg_with_plotted_data_and_an_index_entry() {
    let (dir, index) = figures();
    assert!(index["settings"].is_object());
    let figures = entries();
    let svgs = std::fs::read_dir(dir)
        .expect("dir")
        .filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.path().extension().is_some_and(|x| x == "svg"))
        })
        .count();
    assert_eq!(svgs, figures.len(), "one index entry per SVG");
    let files: BTreeSet<&str> = figures.iter().filter_map(|f| f["file"].as_str()).collect();
    assert_eq!(files.len(), figures.len(), "one entry per file");
    let thesis: BTreeSet<&str> = figures
        .iter()
        .filter_map(|f| f["thesis_figure"].as_str())
        .map(|f| f.split('(').next().unwrap_or(f))
        .collect();
    for fig in [
        "Fig. 2", "Fig. 3", "Fig. 4", "Fig. 5", "Fig. 9", "Fig. 13", "Fig. 15", "ours",
    ] {
        assert!(thesis.contains(fig), "{fig} missing from {thesis:?}");
    }
    for f in figures {
        let file = f["file"].as_str().expect("file");
        assert!(!file.contains('/'), "{file} sits directly in DIR");
        let text = svg_text(file);
        let doc = Document::parse(&text).unwrap_or_else(|e| panic!("{file}: {e}"));
        let texts = texts(&doc);
        let title = f["title"].as_str().expect("title");
        assert!(
            texts.iter().any(|t| t == title),
            "{file}: no title {title:?}"
        );
        assert!(
            texts.iter().any(|t| t.contains('(') && t.contains(')')),
            "{file}: axis units"
        );
        let longest = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline"))
            .map(points)
            .max()
            .unwrap_or(0);
        let dots = count(&doc, "circle");
        assert!(
            longest >= 6 || dots >= 20 || segments(&doc).len() >= 50,
            "{file}: no plotted data"
        );
        let (x, y) = ticks(&doc);
        for axis in std::iter::once(&x).chain(&y) {
            let labels: BTreeSet<&str> = axis.iter().map(|t| t.2.as_str()).collect();
            assert!(axis.len() >= 3, "{file}: ticks {axis:?}");
            assert_eq!(
                labels.len(),
                axis.len(),
                "{file}: equal tick labels {axis:?}"
            );
            assert!(
                axis.iter().all(|t| !t.2.starts_with("-0") || t.1 != 0.0),
                "{file}: a negative zero {axis:?}"
            );
        }
    }
}

#[test]
fn round_off_fields_are_text_and_real_fields_have_arrowheads() {
    let fields: Vec<&str> = entries()
        .iter()
        .filter_map(|f| f["file"].as_str())
        .filter(|f| f.ends_with("_field.svg"))
        .collect();
    assert_eq!(
        fields.len(),
        10,
        "Figs. 5, 7, 10, 12, 14 (a, b): {fields:?}"
    );
    for file in fields {
        let text = svg_text(file);
        let doc = Document::parse(&text).expect(file);
        let says_none = texts(&doc).iter().any(|t| t == NO_TORQUE);
        let heads = count(&doc, "polygon");
        if file.starts_with("fig05") {
            assert!(
                says_none,
                "{file}: the reference fits' torques are round-off"
            );
            assert_eq!(heads, 0, "{file}: no arrows");
            assert!(
                segments(&doc).is_empty(),
                "{file}: no arrows, no ψ contours"
            );
            continue;
        }
        assert!(!says_none, "{file}");
        assert!(heads >= 50, "{file}: {heads} arrowheads");
        // Each head's tip is the end of a shaft.
        let ends: BTreeSet<&str> = segments(&doc)
            .iter()
            .filter_map(|n| n.attribute("points"))
            .filter_map(|p| p.split_whitespace().nth(1))
            .collect();
        let tips = doc
            .descendants()
            .filter(|n| n.has_tag_name("polygon"))
            .filter(|n| {
                n.attribute("points")
                    .and_then(|p| p.split_whitespace().next())
                    .is_some_and(|tip| ends.contains(tip))
            })
            .count();
        assert_eq!(tips, heads, "{file}: heads at the shafts' ends");
    }
}

#[test]
fn theta_phi_planes_have_equal_scales() {
    let planes: Vec<&str> = entries()
        .iter()
        .filter_map(|f| f["file"].as_str())
        .filter(|f| f.ends_with("_field.svg") || f.starts_with("fig03"))
        .collect();
    for file in planes {
        let text = svg_text(file);
        let doc = Document::parse(&text).expect(file);
        let (x, y) = ticks(&doc);
        assert_eq!(y.len(), 1, "{file}: one panel");
        let (sx, sy) = (px_per_unit(&x), px_per_unit(&y[0]));
        assert!(
            (sx / sy - 1.0).abs() < 0.02,
            "{file}: {sx:.1} px/rad along θ, {sy:.1} along φ"
        );
    }
}

#[test]
fn every_energy_figure_has_an_e_minus_e0_panel() {
    let energy: Vec<&str> = entries()
        .iter()
        .filter_map(|f| f["file"].as_str())
        .filter(|f| f.ends_with("_energy.svg"))
        .collect();
    assert_eq!(energy.len(), 11, "Fig. 4 and every policy's: {energy:?}");
    for file in energy {
        let text = svg_text(file);
        let doc = Document::parse(&text).expect(file);
        let texts = texts(&doc);
        assert!(
            texts.iter().any(|t| t == "E − E₀ (mJ)"),
            "{file}: no E − E₀ axis in {texts:?}"
        );
        assert!(
            texts.iter().any(|t| t.starts_with("E − E₀, max ")),
            "{file}"
        );
    }
}

#[test]
fn reference_torques_say_there_is_none() {
    for f in entries() {
        let file = f["file"].as_str().expect("file");
        if !file.ends_with("_torques.svg") {
            continue;
        }
        let text = svg_text(file);
        let doc = Document::parse(&text).expect(file);
        let says_none = texts(&doc).iter().any(|t| t == NO_TORQUE);
        assert_eq!(says_none, file.starts_with("fig06"), "{file}");
    }
}

#[test]
fn the_basin_tells_its_categories_apart_by_colour_and_shape() {
    let text = svg_text("fig02_basin.svg");
    let doc = Document::parse(&text).expect("basin");
    // The page's basin colours (its light theme, `app::palette::basin`):
    // converged circles in blue #1C7ABA, not converged triangles in ochre
    // #BD8000, fell crosses in red-orange #B02C00.
    let fills: BTreeSet<&str> = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .filter_map(|n| n.attribute("fill"))
        .collect();
    let rgb = |hex: &str| -> [u8; 3] {
        let v = u32::from_str_radix(hex.trim_start_matches('#'), 16).unwrap_or(0);
        [(v >> 16) as u8, (v >> 8) as u8, v as u8]
    };
    assert_eq!(fills.len(), 1, "one colour of circles: {fills:?}");
    let [r, g, b] = rgb(fills.first().expect("circles"));
    assert_eq!(
        [r, g, b],
        [0x1c, 0x7a, 0xba],
        "converged as on the page: {fills:?}"
    );
    assert!(count(&doc, "polygon") >= 5, "triangles for not converged");
    let crosses: Vec<[u8; 3]> = doc
        .descendants()
        .filter(|n| n.has_tag_name("line") && n.attribute("opacity") == Some("1"))
        .filter_map(|n| n.attribute("stroke").map(rgb))
        .collect();
    assert!(crosses.len() >= 200, "{} cross strokes", crosses.len());
    assert!(
        crosses.iter().all(|c| *c == [0xb0, 0x2c, 0x00]),
        "fell as on the page (#B02C00)"
    );
}

#[test]
fn the_training_runs_are_drawn() {
    let f = entries()
        .iter()
        .find(|f| f["file"] == "fig02_training.svg")
        .expect("fig02_training.svg in the index");
    assert_eq!(f["thesis_figure"], "Fig. 2");
    let text = svg_text("fig02_training.svg");
    let doc = Document::parse(&text).expect("training");
    let runs = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline") && points(*n) >= 50)
        .count();
    // θ and φ of each of the 82 converged runs, one polyline each.
    assert!(runs >= 2 * 80, "{runs} long polylines");
}

/// The data polylines (not the axes' black) of ≥ 3 points, as (x, y) px.
fn data_lines(doc: &Document) -> Vec<Vec<(f64, f64)>> {
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline") && points(*n) >= 3)
        .filter(|n| n.attribute("stroke") != Some("#000000"))
        .map(|n| {
            n.attribute("points")
                .unwrap_or("")
                .split_whitespace()
                .filter_map(|p| p.split_once(','))
                .map(|(x, y)| (x.parse().unwrap_or(f64::NAN), y.parse().unwrap_or(f64::NAN)))
                .collect()
        })
        .collect()
}

/// The panel (by its y ticks) whose ticks' span is nearest the line's mean y px.
fn panel_of<'a>(line: &[(f64, f64)], panels: &'a [Ticks]) -> &'a Ticks {
    let y = line.iter().map(|p| p.1).sum::<f64>() / line.len().max(1) as f64;
    let mid = |t: &Ticks| 0.5 * (t[0].0 + t[t.len() - 1].0);
    panels
        .iter()
        .min_by(|a, b| (mid(a) - y).abs().total_cmp(&(mid(b) - y).abs()))
        .expect("a panel")
}

/// The axis value at `y` px on a panel, from its outermost ticks (linear).
fn value_at(y: f64, t: &Ticks) -> f64 {
    let (a, b) = (&t[0], &t[t.len() - 1]);
    a.1 + (y - a.0) * (b.1 - a.1) / (b.0 - a.0)
}

fn files_ending(suffix: &str) -> Vec<&'static str> {
    entries()
        .iter()
        .filter_map(|f| f["file"].as_str())
        .filter(|f| f.ends_with(suffix))
        .collect()
}

#[test]
fn joint_lines_break_at_the_leg_swap() {
    for file in ["fig02_joints.svg", "fig02_training.svg"] {
        let text = svg_text(file);
        let doc = Document::parse(&text).expect(file);
        let (_, panels) = ticks(&doc);
        let lines = data_lines(&doc);
        assert!(
            lines.len() >= 20,
            "{file}: one line a step, {} lines",
            lines.len()
        );
        let mut worst = 0.0f64;
        for line in &lines {
            let rad_per_px = 1.0 / px_per_unit(panel_of(line, &panels));
            for ab in line.windows(2) {
                worst = worst.max((ab[1].1 - ab[0].1).abs() * rad_per_px);
            }
        }
        // 0.02 s at under 2.5 rad/s moves an angle < 0.05 rad; the swap jumps ~0.3–0.6 rad.
        assert!(
            worst < 0.1,
            "{file}: a line jumps {worst:.3} rad between samples"
        );
    }
}

#[test]
fn returns_are_dimensionless_and_the_learning_bands_stay_non_negative() {
    for file in [
        "fig09_learning.svg",
        "fig13_learning.svg",
        "sigma_sweep.svg",
    ] {
        let text = svg_text(file);
        let doc = Document::parse(&text).expect(file);
        let texts = texts(&doc);
        assert!(
            texts
                .iter()
                .any(|t| t.contains("return") && t.ends_with("(dimensionless)")),
            "{file}: the return's axis says it has no unit: {texts:?}"
        );
        assert!(!texts.iter().any(|t| t.ends_with("return J")), "{file}");
        if file == "sigma_sweep.svg" {
            continue;
        }
        assert!(
            texts.iter().any(|t| t.contains("min and max over")),
            "{file}: the band is the trials' min and max: {texts:?}"
        );
        assert!(!texts.iter().any(|t| t.contains("std")), "{file}");
        let (_, panels) = ticks(&doc);
        let lowest = data_lines(&doc)
            .iter()
            .flat_map(|l| l.iter().map(|p| value_at(p.1, &panels[0])))
            .fold(f64::INFINITY, f64::min);
        // Returns are ≥ 0; a pixel of the axis is ~1e-2.
        assert!(lowest > -0.02, "{file}: a curve reaches {lowest:.3}");
    }
}

#[test]
fn energy_curves_are_drawn_finer_than_a_pixel_with_t_on_its_own_axis() {
    let energy = files_ending("_energy.svg");
    assert_eq!(energy.len(), 11, "{energy:?}");
    for file in energy {
        let text = svg_text(file);
        let doc = Document::parse(&text).expect(file);
        let root = doc.root_element();
        let shown = attr(&root, "width");
        let backing: f64 = root
            .attribute("viewBox")
            .and_then(|v| v.split_whitespace().nth(2))
            .and_then(|w| w.parse().ok())
            .unwrap_or(f64::NAN);
        // plotters rounds to whole backing pixels: 4 of them a shown pixel.
        assert!(
            backing >= 4.0 * shown,
            "{file}: drawn at {backing} px, shown at {shown}"
        );
        assert!(
            texts(&doc).iter().any(|t| t == "T (J)"),
            "{file}: no T axis"
        );
        for line in data_lines(&doc) {
            let ys: BTreeSet<u64> = line.iter().map(|p| p.1.to_bits()).collect();
            let (lo, hi) = line
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                    (a.min(p.1), b.max(p.1))
                });
            // Flat to within a shown pixel, or on average ≤ 3 samples a level.
            assert!(
                (hi - lo) * shown / backing < 1.0 || 3 * ys.len() >= line.len(),
                "{file}: {} samples on {} levels over {:.1} shown px",
                line.len(),
                ys.len(),
                (hi - lo) * shown / backing
            );
        }
    }
}
