//! How the pictures are drawn, besides their data: the phase plot's optional
//! layers, the walker's marks, the portrait's variable, and the theme.

/// The phase plot's optional layers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PhaseLayers {
    /// RBF centres and supports.
    pub basis: bool,
    /// ψ as a heatmap (PF form).
    pub heatmap: bool,
}

/// How the walker is drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct WalkerView {
    /// Mark θ and φ on the walker.
    pub mark_angles: bool,
    /// Draw the slope steeper than it is (real slopes of 0.004 rad are invisible).
    pub exaggerate_slope: bool,
}

/// The page's colours: egui's dark or light visuals with the palettes'
/// matching variant. A first visit follows the browser's
/// `prefers-color-scheme`; a choice is kept in the stored settings.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Theme {
    #[default]
    Dark,
    Light,
}

impl Theme {
    /// The name in `lcl_status().theme` and in commands: "dark" or "light".
    pub fn as_str(self) -> &'static str {
        match self {
            Theme::Dark => "dark",
            Theme::Light => "light",
        }
    }

    /// The theme named `name` ("dark" or "light").
    pub fn parse(name: &str) -> Result<Self, String> {
        match name {
            "dark" => Ok(Theme::Dark),
            "light" => Ok(Theme::Light),
            other => Err(format!(
                "theme: expected \"dark\" or \"light\", got {:?}",
                super::settings::short(other)
            )),
        }
    }

    /// The other theme (the top bar's toggle).
    pub fn toggled(self) -> Self {
        match self {
            Theme::Dark => Theme::Light,
            Theme::Light => Theme::Dark,
        }
    }
}
