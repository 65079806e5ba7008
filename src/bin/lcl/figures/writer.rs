//! The settings of one `lcl figures` run, and the writer that draws each
//! figure into the directory and records it for index.json.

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

/// The figures written so far and where.
pub struct Writer {
    dir: std::path::PathBuf,
    index: Vec<Value>,
}

impl Writer {
    /// A writer into `dir`.
    pub fn new(dir: std::path::PathBuf) -> Self {
        Self {
            dir,
            index: Vec::new(),
        }
    }

    /// The index entries, in drawing order.
    pub fn into_index(self) -> Vec<Value> {
        self.index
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

    /// Draws `chart` as `file` in the directory and records it in the index.
    pub fn chart(&mut self, file: &str, thesis: &str, chart: &Chart) -> Result<(), String> {
        plot::draw(&self.dir.join(file), chart)?;
        self.index
            .push(json!({"file": file, "thesis_figure": thesis, "title": chart.title}));
        Ok(())
    }
}
