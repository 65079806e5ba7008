//! The settings of one `lcl figures` run, and the writer that draws each
//! figure (in memory, written as one folder at the end) and records it for
//! index.json.

use serde_json::{Value, json};

use super::plot::{self, Chart, Panel, Series};

/// The work of one run.
#[derive(Clone, Copy, Debug)]
pub struct Settings {
    /// Learning trials of Figs. 9 and 13 and of the learned policies.
    pub trials: usize,
    /// Their iterations.
    pub iterations: usize,
    /// Trials per point of the σ² sweep figure.
    pub sweep_trials: usize,
    /// Slope step of the bifurcation diagram, rad.
    pub slope_step: f64,
}

/// The figures drawn so far: each file's SVG text, and the index entries.
#[derive(Default)]
pub struct Writer {
    files: Vec<(String, String)>,
    index: Vec<Value>,
}

impl Writer {
    /// The files (name, SVG text) and the index entries, in drawing order.
    pub fn finish(self) -> (Vec<(String, String)>, Vec<Value>) {
        (self.files, self.index)
    }

    /// Draws `series` as `file` in one panel and records it in the index.
    pub fn figure(
        &mut self,
        file: &str,
        thesis: &str,
        title: &str,
        axes: [&str; 2],
        series: Vec<Series>,
    ) -> Result<(), String> {
        let chart = Chart {
            title: title.into(),
            x: axes[0].into(),
            panels: vec![Panel::new(axes[1], series)],
            equal_scale: false,
        };
        self.chart(file, thesis, &chart)
    }

    /// Draws `chart` as `file` and records it in the index.
    pub fn chart(&mut self, file: &str, thesis: &str, chart: &Chart) -> Result<(), String> {
        self.files.push((file.to_owned(), plot::draw(chart)?));
        self.index
            .push(json!({"file": file, "thesis_figure": thesis, "title": chart.title}));
        Ok(())
    }
}
