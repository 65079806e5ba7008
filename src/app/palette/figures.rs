//! The teaching figures' palettes: the phase portrait, the return map, the
//! (θ, φ) plane, the walker and its angle marks, the bifurcation diagram,
//! the eigenvalues;
//! and the neutral inks (backgrounds, ground, captions) with the contrasts
//! they must keep. Searched on a 15-step sRGB grid, from the colours they
//! replace, for ΔE₀₀ ≥ 17 within each palette for every vision.

/// The phase portrait (θ, dθ/dt): the walker's strides, its heel-strike
/// jumps, the period-one cycle with x*, and the state now.
pub mod portrait {
    use crate::app::palette::{
        Dash::*, Marker::*, Palette, Pattern, Swatch, Use, line, rgb, swatch,
    };

    pub const WALKER: Swatch = swatch("walker", rgb(0x6eaaff), rgb(0x1e64c8), line(Solid));
    pub const HEEL_STRIKE: Swatch = swatch(
        "heel strike",
        rgb(0xd2875a),
        rgb(0x782d0f),
        line(DashedDense),
    );
    pub const CYCLE: Swatch = swatch(
        "limit cycle",
        rgb(0x969696),
        rgb(0x6e6e6e),
        Pattern::Shape("thick loop, ◆ at x*"),
    );
    pub const NOW: Swatch = swatch(
        "now",
        rgb(0xffdc78),
        rgb(0x966e00),
        Pattern::Marker(FilledCircle),
    );
    pub const PALETTE: Palette = Palette {
        name: "portrait",
        used_for: Use::Plot,
        swatches: &[WALKER, HEEL_STRIKE, CYCLE, NOW],
    };
}

/// The return map: strides, their order, the slope-one line, θ* (stable or
/// not) and the attractor's points.
pub mod return_map {
    use crate::app::palette::{
        Dash::*, Marker::*, Palette, Pattern, Swatch, Use, line, rgb, swatch,
    };

    pub const STRIDES: Swatch = swatch(
        "strides",
        rgb(0x69ffff),
        rgb(0x2d96e1),
        Pattern::Marker(FilledCircle),
    );
    pub const ORDER: Swatch = swatch("stride order", rgb(0xfff0d2), rgb(0xd2780f), line(Solid));
    pub const DIAGONAL: Swatch = swatch(
        "θ_k+1 = θ_k",
        rgb(0x875a96),
        rgb(0x6e6e6e),
        line(DashedLoose),
    );
    pub const STABLE: Swatch = swatch(
        "θ* (stable)",
        rgb(0xa0d25a),
        rgb(0x2d3c3c),
        Pattern::Marker(FilledDiamond),
    );
    pub const UNSTABLE: Swatch = swatch(
        "θ* (unstable)",
        rgb(0xe65a78),
        rgb(0xb41e1e),
        Pattern::Marker(Cross),
    );
    pub const ATTRACTOR: Swatch = swatch(
        "attractor",
        rgb(0xc88cf0),
        rgb(0x823caa),
        Pattern::Marker(Ring),
    );
    pub const PALETTE: Palette = Palette {
        name: "return map",
        used_for: Use::Plot,
        swatches: &[STRIDES, ORDER, DIAGONAL, STABLE, UNSTABLE, ATTRACTOR],
    };
}

/// The (θ, φ) plane: the passive reference, the walker's strides, the
/// policy's τ(q) arrows, ψ contours and RBF centres.
pub mod phase {
    use crate::app::palette::{
        Dash::*, Marker::*, Palette, Pattern, Swatch, Use, line, rgb, swatch,
    };

    pub const REFERENCE: Swatch = swatch(
        "passive reference",
        rgb(0x8c8c8c),
        rgb(0x787878),
        Pattern::Shape("thick line"),
    );
    pub const WALKER: Swatch = swatch("walker", rgb(0x694bff), rgb(0x2d96e1), line(Solid));
    pub const FIELD: Swatch = swatch(
        "τ(q)",
        rgb(0x78e1c3),
        rgb(0x2d4b3c),
        Pattern::Shape("arrows"),
    );
    pub const CONTOUR: Swatch = swatch(
        "ψ contours",
        rgb(0xc896ff),
        rgb(0x823caa),
        Pattern::Shape("closed level curves"),
    );
    pub const CENTRE: Swatch = swatch(
        "RBF centres",
        rgb(0xe6b450),
        rgb(0xa06400),
        Pattern::Marker(Cross),
    );
    pub const PALETTE: Palette = Palette {
        name: "phase",
        used_for: Use::Plot,
        swatches: &[REFERENCE, WALKER, FIELD, CONTOUR, CENTRE],
    };
}

/// The walker: its stance and swing legs and the hip mass.
pub mod walker {
    use crate::app::palette::{Palette, Pattern, Swatch, Use, rgb, swatch};

    pub const STANCE: Swatch = swatch(
        "stance leg",
        rgb(0xe6e6e6),
        rgb(0x1e1e1e),
        Pattern::Shape("the leg on the ground"),
    );
    pub const SWING: Swatch = swatch(
        "swing leg",
        rgb(0x6eaaff),
        rgb(0x1e64c8),
        Pattern::Shape("the leg in the air"),
    );
    pub const HIP: Swatch = swatch(
        "hip mass",
        rgb(0xffb446),
        rgb(0xc86e00),
        Pattern::Shape("the big disc"),
    );
    pub const PALETTE: Palette = Palette {
        name: "walker",
        used_for: Use::Plot,
        swatches: &[STANCE, SWING, HIP],
    };
}

/// The angles marked on the walker, as arcs with their names.
pub mod angle_marks {
    use crate::app::palette::{Palette, Pattern::Glyph, Swatch, Use, rgb, swatch};

    pub const THETA: Swatch = swatch("θ", rgb(0xfff069), rgb(0x964b00), Glyph("θ"));
    pub const PHI: Swatch = swatch("φ", rgb(0xc896ff), rgb(0x783caa), Glyph("φ"));
    pub const PALETTE: Palette = Palette {
        name: "angle marks",
        used_for: Use::Text,
        swatches: &[THETA, PHI],
    };
}

/// The bifurcation diagram: θ at the heel strikes and the walker's slope.
pub mod bifurcation {
    use crate::app::palette::{
        Dash::*, Marker::*, Palette, Pattern, Swatch, Use, line, rgb, swatch,
    };

    pub const POINTS: Swatch = swatch(
        "θ at heel strike",
        rgb(0xe66e64),
        rgb(0xb41e1e),
        Pattern::Marker(FilledCircle),
    );
    pub const SLOPE: Swatch = swatch(
        "the walker's slope",
        rgb(0x78b4ff),
        rgb(0x1e64c8),
        line(Solid),
    );
    pub const PALETTE: Palette = Palette {
        name: "bifurcation",
        used_for: Use::Plot,
        swatches: &[POINTS, SLOPE],
    };
}

/// The stride map's eigenvalues in the complex plane, with the unit circle.
pub mod eigenvalues {
    use crate::app::palette::{
        Dash::*, Marker::*, Palette, Pattern, Swatch, Use, line, rgb, swatch,
    };

    pub const EIGENVALUES: Swatch = swatch(
        "eigenvalues",
        rgb(0x78b4ff),
        rgb(0x1e64c8),
        Pattern::Marker(FilledCircle),
    );
    pub const UNIT_CIRCLE: Swatch =
        swatch("unit circle", rgb(0xe66e64), rgb(0xb41e1e), line(Solid));
    pub const PALETTE: Palette = Palette {
        name: "eigenvalues",
        used_for: Use::Plot,
        swatches: &[EIGENVALUES, UNIT_CIRCLE],
    };
}

/// Neutral inks: not categories, but each must stand out from what it is
/// drawn on ([`READABLE`]).
pub mod ink {
    use crate::app::palette::{Pattern::Shape, Swatch, Use, rgb, swatch};

    /// The walker view's background (the light one equals egui's light panel).
    pub const WALKER_BACKGROUND: Swatch = swatch(
        "walker background",
        rgb(0x181a1e),
        rgb(0xf8f8f8),
        Shape("fill"),
    );
    pub const EARTH: Swatch = swatch("earth", rgb(0x342e26), rgb(0xe2d6be), Shape("fill"));
    pub const GROUND: Swatch = swatch("ground line", rgb(0x96876a), rgb(0x786446), Shape("line"));
    pub const FOOTPRINT: Swatch =
        swatch("footprints", rgb(0xbeaa7d), rgb(0x5a462a), Shape("marks"));
    pub const FLASH: Swatch = swatch(
        "heel-strike ring",
        rgb(0xfff0c8),
        rgb(0x966400),
        Shape("ring"),
    );
    /// The walker view's status lines.
    pub const CAPTION: Swatch = swatch("caption", rgb(0xdcdcdc), rgb(0x282828), Shape("text"));
    /// Its second line and the gravity arrow.
    pub const CAPTION_WEAK: Swatch = swatch(
        "caption, second line",
        rgb(0xa0a0a0),
        rgb(0x5a5a5a),
        Shape("text"),
    );
    /// The dashed slope normal θ is measured from.
    pub const NORMAL: Swatch = swatch(
        "slope normal",
        rgb(0xa0a0a0),
        rgb(0x6e6e6e),
        Shape("dashes"),
    );

    /// Foreground, background and the contrast the pair needs.
    pub const READABLE: [(Swatch, Swatch, Use); 7] = [
        (CAPTION, WALKER_BACKGROUND, Use::Text),
        (CAPTION_WEAK, WALKER_BACKGROUND, Use::Text),
        (GROUND, WALKER_BACKGROUND, Use::Plot),
        (FOOTPRINT, EARTH, Use::Plot),
        (FLASH, WALKER_BACKGROUND, Use::Plot),
        (NORMAL, WALKER_BACKGROUND, Use::Plot),
        (GROUND, EARTH, Use::Plot),
    ];
}
