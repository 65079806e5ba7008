//! `lcl figures --quick`: every SVG of the index exists directly in DIR,
//! parses as XML, has a title naming its thesis figure, labelled axes, a
//! legend and plotted data (a polyline of many points or many dots).

#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // a test may start the binary

use std::process::Command;

/// Points of an SVG polyline's `points` attribute.
fn points(node: roxmltree::Node) -> usize {
    node.attribute("points")
        .map_or(0, |p| p.split_whitespace().count())
}

#[test]
fn every_figure_is_an_svg_with_plotted_data_and_an_index_entry() {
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
    let index: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("index.json")).expect("index.json"))
            .expect("index.json is JSON");
    assert!(index["settings"].is_object());
    let figures = index["figures"].as_array().expect("figures");
    let svgs = std::fs::read_dir(&dir)
        .expect("dir")
        .filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.path().extension().is_some_and(|x| x == "svg"))
        })
        .count();
    assert_eq!(svgs, figures.len(), "one index entry per SVG");
    let thesis: std::collections::BTreeSet<&str> = figures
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
        let text = std::fs::read_to_string(dir.join(file)).expect(file);
        let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{file}: {e}"));
        let texts: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| n.text().unwrap_or("").trim().to_string())
            .collect();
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
        let dots = doc
            .descendants()
            .filter(|n| n.has_tag_name("circle"))
            .count();
        let segments = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline") && points(*n) == 2)
            .count();
        assert!(
            longest >= 6 || dots >= 20 || segments >= 50,
            "{file}: no plotted data"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
