//! The palettes issue 29 named: the basin, the learning trials, the
//! potential field against the unconstrained form, the stride's energies and
//! torques, the learning curve, and status text.

/// The basin of attraction (Section 4.2, Fig. 2): what the walker did from
/// each scanned start state in 10 steps, and the walker's own start.
pub mod basin {
    use crate::app::palette::{Marker::*, Palette, Pattern::Marker, Swatch, Use, rgb, swatch};

    pub const CONVERGED: Swatch = swatch(
        "reaches the limit cycle",
        rgb(0x56b2e4),
        rgb(0x1c7aba),
        Marker(FilledCircle),
    );
    pub const WALKED: Swatch = swatch(
        "walks, not settled within 10 steps",
        rgb(0xede233),
        rgb(0xbd8000),
        Marker(FilledSquare),
    );
    pub const FELL: Swatch = swatch("falls", rgb(0xd3600a), rgb(0xb02c00), Marker(Cross));
    pub const NOT_SCANNED: Swatch = swatch(
        "not scanned yet",
        rgb(0x7e7f80),
        rgb(0x6d7072),
        Marker(Plus),
    );
    pub const START: Swatch = swatch(
        "the walker's start",
        rgb(0xf1f2f3),
        rgb(0x1f2021),
        Marker(Ring),
    );
    pub const PALETTE: Palette = Palette {
        name: "basin",
        used_for: Use::Plot,
        swatches: &[CONVERGED, WALKED, FELL, NOT_SCANNED, START],
    };
}

/// Learning trials and earlier runs on the learning plot, in turn.
pub mod trials {
    use crate::app::palette::{Dash::*, Palette, Use, line, rgb, swatch};

    pub const PALETTE: Palette = Palette {
        name: "trials",
        used_for: Use::Plot,
        swatches: &[
            swatch("run 1", rgb(0xd9a64b), rgb(0x5e3c1d), line(Solid)),
            swatch("run 2", rgb(0x7ad2ff), rgb(0x8382fd), line(DashedLoose)),
            swatch("run 3", rgb(0x2f7e60), rgb(0x099962), line(DottedLoose)),
            swatch("run 4", rgb(0xefff27), rgb(0x6903ff), line(DashedDense)),
            swatch("run 5", rgb(0x1d81ff), rgb(0x234164), line(DottedDense)),
            swatch("run 6", rgb(0xb44c10), rgb(0xfa310b), line(Solid)),
            swatch("run 7", rgb(0xa56f97), rgb(0xaa7b9d), line(DashedLoose)),
            swatch("run 8", rgb(0xd8f3f0), rgb(0x626466), line(DottedLoose)),
        ],
    };

    /// The colour of run `i` (from 0), in turn.
    pub fn nth(i: usize) -> crate::app::palette::Swatch {
        PALETTE.swatches[i % PALETTE.swatches.len()]
    }
}

/// The potential-field form against the unconstrained one (thesis Figs. 9, 13).
pub mod forms {
    use crate::app::palette::{Dash::*, Palette, Swatch, Use, line, rgb, swatch};

    pub const POTENTIAL_FIELD: Swatch =
        swatch("potential field", rgb(0x56b4e9), rgb(0x0072b2), line(Solid));
    pub const UNCONSTRAINED: Swatch = swatch(
        "unconstrained",
        rgb(0xe69f00),
        rgb(0xd55e00),
        line(DashedLoose),
    );
    pub const PALETTE: Palette = Palette {
        name: "forms",
        used_for: Use::Plot,
        swatches: &[POTENTIAL_FIELD, UNCONSTRAINED],
    };
}

/// The stride's energies (B-20): potential V, kinetic T, total E, E − E₀.
pub mod energy {
    use crate::app::palette::{Dash::*, Palette, Swatch, Use, line, rgb, swatch};

    pub const POTENTIAL: Swatch = swatch("V", rgb(0xebae27), rgb(0xd35400), line(DashedLoose));
    pub const KINETIC: Swatch = swatch("T", rgb(0x18b0ff), rgb(0x0c6cbb), line(DottedLoose));
    pub const TOTAL: Swatch = swatch("E", rgb(0xfcfffc), rgb(0x131715), line(Solid));
    pub const TOTAL_CHANGE: Swatch =
        swatch("E − E₀", rgb(0xbb6f9b), rgb(0xbd7c9c), line(DashedDense));
    /// The walker's clock on the stride's time axis (also on the torque plot).
    pub const CURSOR: Swatch = swatch("now", rgb(0x78785a), rgb(0x695a5a), line(DottedDense));
    pub const PALETTE: Palette = Palette {
        name: "energy",
        used_for: Use::Plot,
        swatches: &[POTENTIAL, KINETIC, TOTAL, TOTAL_CHANGE, CURSOR],
    };
}

/// The joint torques τ_θ (ankle) and τ_φ (hip).
pub mod torques {
    use crate::app::palette::{Dash::*, Palette, Swatch, Use, line, rgb, swatch};

    pub const ANKLE: Swatch = swatch("τ_θ (ankle)", rgb(0xe69f00), rgb(0xd55e00), line(Solid));
    pub const HIP: Swatch = swatch("τ_φ (hip)", rgb(0x56b4e9), rgb(0x0072b2), line(DashedLoose));
    pub const PALETTE: Palette = Palette {
        name: "torques",
        used_for: Use::Plot,
        swatches: &[ANKLE, HIP, super::energy::CURSOR],
    };
}

/// The current run's learning curve: noise-free return, batch mean, best,
/// and the trials' mean ± std band.
pub mod learning_curve {
    use crate::app::palette::{Dash::*, Palette, Swatch, Use, line, rgb, swatch};

    pub const NOISE_FREE: Swatch = swatch(
        "noise-free (trial 0)",
        rgb(0x16c2fa),
        rgb(0x0266a3),
        line(Solid),
    );
    pub const BATCH_MEAN: Swatch = swatch(
        "batch mean",
        rgb(0xdcaa4d),
        rgb(0xc45607),
        line(DashedLoose),
    );
    pub const BEST: Swatch = swatch("best", rgb(0xbc669a), rgb(0xb97ea1), line(DottedDense));
    pub const TRIALS_BAND: Swatch = swatch(
        "trials mean ± std",
        rgb(0xfffe26),
        rgb(0x28a36c),
        line(DashedDense),
    );
    pub const PALETTE: Palette = Palette {
        name: "learning curve",
        used_for: Use::Plot,
        swatches: &[NOISE_FREE, BATCH_MEAN, BEST, TRIALS_BAND],
    };
}

/// Status text: a task done or a model that walks; a task to do or a notice;
/// a problem (a fall, an error).
pub mod status_text {
    use crate::app::palette::{Palette, Pattern::Glyph, Swatch, Use, rgb, swatch};

    pub const DONE: Swatch = swatch("done", rgb(0x04a07a), rgb(0x267c62), Glyph("✔"));
    pub const TO_DO: Swatch = swatch("to do", rgb(0xf0e739), rgb(0xa36407), Glyph("☐"));
    pub const PROBLEM: Swatch = swatch("problem", rgb(0xdf670c), rgb(0x8f0018), Glyph("⚠"));
    pub const PALETTE: Palette = Palette {
        name: "status text",
        used_for: Use::Text,
        swatches: &[DONE, TO_DO, PROBLEM],
    };
}
