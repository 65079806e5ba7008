//! The app's palettes stay distinguishable for colour-blind students and
//! readable on both themes (issue 29): within every palette, every pair of
//! colours differs by CIEDE2000 ΔE₀₀ ≥ 15 for normal vision and under
//! simulated deuteranopia, protanopia and tritanopia (Machado et al. 2009,
//! severity 1.0, in linear RGB); every colour has a WCAG contrast of at least
//! 3 : 1 (plots) or 4.5 : 1 (text) against each background of its variant.
//! The measuring tools are checked against published values first, and the
//! basin's colours before issue 29 (green / yellow / red) must fail.

#[path = "palette/colour_science.rs"]
mod colour_science;

use colour_science::{
    VISIONS, Vision, ciede2000, contrast, difference, lab, linear_rgb, machado, seen,
};
use limit_cycle_lab::app::palette::{self, ALL, Palette, Pattern, Srgb, Swatch, Use, Variant};
use limit_cycle_lab::app::palette_lessons;

/// The least ΔE₀₀ between two colours of one palette, for every vision.
const MIN_DIFFERENCE: f64 = 15.0;

/// Sharma, Wu & Dalal (2005), Table 1: all 34 pairs (L*, a*, b*) and ΔE₀₀.
const SHARMA_PAIRS: [([f64; 3], [f64; 3], f64); 34] = [
    (
        [50.0000, 2.6772, -79.7751],
        [50.0000, 0.0000, -82.7485],
        2.0425,
    ),
    (
        [50.0000, 3.1571, -77.2803],
        [50.0000, 0.0000, -82.7485],
        2.8615,
    ),
    (
        [50.0000, 2.8361, -74.0200],
        [50.0000, 0.0000, -82.7485],
        3.4412,
    ),
    (
        [50.0000, -1.3802, -84.2814],
        [50.0000, 0.0000, -82.7485],
        1.0000,
    ),
    (
        [50.0000, -1.1848, -84.8006],
        [50.0000, 0.0000, -82.7485],
        1.0000,
    ),
    (
        [50.0000, -0.9009, -85.5211],
        [50.0000, 0.0000, -82.7485],
        1.0000,
    ),
    (
        [50.0000, 0.0000, 0.0000],
        [50.0000, -1.0000, 2.0000],
        2.3669,
    ),
    (
        [50.0000, -1.0000, 2.0000],
        [50.0000, 0.0000, 0.0000],
        2.3669,
    ),
    (
        [50.0000, 2.4900, -0.0010],
        [50.0000, -2.4900, 0.0009],
        7.1792,
    ),
    (
        [50.0000, 2.4900, -0.0010],
        [50.0000, -2.4900, 0.0010],
        7.1792,
    ),
    (
        [50.0000, 2.4900, -0.0010],
        [50.0000, -2.4900, 0.0011],
        7.2195,
    ),
    (
        [50.0000, 2.4900, -0.0010],
        [50.0000, -2.4900, 0.0012],
        7.2195,
    ),
    (
        [50.0000, -0.0010, 2.4900],
        [50.0000, 0.0009, -2.4900],
        4.8045,
    ),
    (
        [50.0000, -0.0010, 2.4900],
        [50.0000, 0.0010, -2.4900],
        4.8045,
    ),
    (
        [50.0000, -0.0010, 2.4900],
        [50.0000, 0.0011, -2.4900],
        4.7461,
    ),
    (
        [50.0000, 2.5000, 0.0000],
        [50.0000, 0.0000, -2.5000],
        4.3065,
    ),
    (
        [50.0000, 2.5000, 0.0000],
        [73.0000, 25.0000, -18.0000],
        27.1492,
    ),
    (
        [50.0000, 2.5000, 0.0000],
        [61.0000, -5.0000, 29.0000],
        22.8977,
    ),
    (
        [50.0000, 2.5000, 0.0000],
        [56.0000, -27.0000, -3.0000],
        31.9030,
    ),
    (
        [50.0000, 2.5000, 0.0000],
        [58.0000, 24.0000, 15.0000],
        19.4535,
    ),
    ([50.0000, 2.5000, 0.0000], [50.0000, 3.1736, 0.5854], 1.0000),
    ([50.0000, 2.5000, 0.0000], [50.0000, 3.2972, 0.0000], 1.0000),
    ([50.0000, 2.5000, 0.0000], [50.0000, 1.8634, 0.5757], 1.0000),
    ([50.0000, 2.5000, 0.0000], [50.0000, 3.2592, 0.3350], 1.0000),
    (
        [60.2574, -34.0099, 36.2677],
        [60.4626, -34.1751, 39.4387],
        1.2644,
    ),
    (
        [63.0109, -31.0961, -5.8663],
        [62.8187, -29.7946, -4.0864],
        1.2630,
    ),
    (
        [61.2901, 3.7196, -5.3901],
        [61.4292, 2.2480, -4.9620],
        1.8731,
    ),
    (
        [35.0831, -44.1164, 3.7933],
        [35.0232, -40.0716, 1.5901],
        1.8645,
    ),
    (
        [22.7233, 20.0904, -46.6940],
        [23.0331, 14.9730, -42.5619],
        2.0373,
    ),
    (
        [36.4612, 47.8580, 18.3852],
        [36.2715, 50.5065, 21.2231],
        1.4146,
    ),
    (
        [90.8027, -2.0831, 1.4410],
        [91.1528, -1.6435, 0.0447],
        1.4441,
    ),
    (
        [90.9257, -0.5406, -0.9208],
        [88.6381, -0.8985, -0.7239],
        1.5381,
    ),
    (
        [6.7747, -0.2908, -2.4247],
        [5.8714, -0.0985, -2.2286],
        0.6377,
    ),
    (
        [2.0776, 0.0795, -1.1350],
        [0.9033, -0.0636, -0.5514],
        0.9082,
    ),
];

#[test]
fn ciede2000_reproduces_all_34_published_pairs() {
    for (i, (a, b, published)) in SHARMA_PAIRS.iter().enumerate() {
        let got = ciede2000(*a, *b);
        // The table is rounded to 4 decimals.
        assert!(
            (got - published).abs() <= 5e-5 + 1e-12,
            "pair {}: ΔE₀₀ {got:.6}, published {published}",
            i + 1
        );
        let back = ciede2000(*b, *a);
        assert!((got - back).abs() < 1e-12, "pair {}: not symmetric", i + 1);
    }
    assert_eq!(ciede2000([50.0, 10.0, -20.0], [50.0, 10.0, -20.0]), 0.0);
}

/// CIELAB of the sRGB primaries and white (D65), as published for
/// IEC 61966-2-1 with the CIE 1931 observer, to 0.01.
#[test]
fn lab_of_the_srgb_primaries() {
    let cases: [(Srgb, [f64; 3]); 5] = [
        ([255, 0, 0], [53.2408, 80.0925, 67.2032]),
        ([0, 255, 0], [87.7347, -86.1827, 83.1793]),
        ([0, 0, 255], [32.2970, 79.1875, -107.8602]),
        ([255, 255, 255], [100.0, 0.0, 0.0]),
        ([0, 0, 0], [0.0, 0.0, 0.0]),
    ];
    for (c, want) in cases {
        let got = lab(linear_rgb(c));
        for k in 0..3 {
            assert!(
                (got[k] - want[k]).abs() < 0.01,
                "{c:?}: {got:?}, want {want:?}"
            );
        }
    }
}

/// Each simulation keeps greys grey (its rows sum to 1, as Machado et al.
/// normalise them) and takes red and green, which the dichromats among
/// them confuse, to nearly one colour.
#[test]
fn the_simulations_keep_greys_and_merge_red_and_green() {
    for vision in [Vision::Deuteranopia, Vision::Protanopia, Vision::Tritanopia] {
        let m = machado(vision).expect("a matrix");
        for row in m {
            assert!(
                (row.iter().sum::<f64>() - 1.0).abs() < 1e-5,
                "{vision:?}: {row:?}"
            );
        }
        let grey = seen([128, 128, 128], vision);
        assert!(
            grey[1].abs() < 1e-3 && grey[2].abs() < 1e-3,
            "{vision:?}: {grey:?}"
        );
    }
    // Pure red and a green of the same lightness: far apart for normal
    // vision, close for both red-green dichromacies, and far for tritanopes.
    let (red, green) = ([230, 0, 0], [0, 140, 0]);
    let d = |v| difference(red, green, v);
    assert!(d(Vision::Normal) > 60.0, "{}", d(Vision::Normal));
    assert!(
        d(Vision::Deuteranopia) < 10.0,
        "{}",
        d(Vision::Deuteranopia)
    );
    assert!(d(Vision::Protanopia) < 20.0, "{}", d(Vision::Protanopia));
    assert!(d(Vision::Tritanopia) > 40.0, "{}", d(Vision::Tritanopia));
}

/// What is wrong with `palette`'s `variant`: pairs too alike for some vision,
/// colours too faint on some background. Also returns the least ΔE₀₀ and
/// the least contrast found.
fn problems(palette: &Palette, variant: Variant) -> (Vec<String>, f64, f64) {
    let mut out = Vec::new();
    let (mut least_difference, mut least_contrast) = (f64::INFINITY, f64::INFINITY);
    let swatches = palette.swatches;
    for (i, a) in swatches.iter().enumerate() {
        for b in &swatches[i + 1..] {
            for vision in VISIONS {
                let d = difference(a.on(variant), b.on(variant), vision);
                least_difference = least_difference.min(d);
                if d < MIN_DIFFERENCE {
                    out.push(format!(
                        "{} {variant:?}: \"{}\" and \"{}\" differ by ΔE₀₀ {d:.1} for {vision:?}",
                        palette.name, a.name, b.name
                    ));
                }
            }
        }
        for bg in variant.backgrounds() {
            let c = contrast(a.on(variant), *bg);
            least_contrast = least_contrast.min(c);
            if c < palette.used_for.min_contrast() {
                out.push(format!(
                    "{} {variant:?}: \"{}\" {:?} has contrast {c:.2} on {bg:?}",
                    palette.name,
                    a.name,
                    a.on(variant)
                ));
            }
        }
    }
    (out, least_difference, least_contrast)
}

#[test]
fn every_palette_is_distinct_for_every_vision_and_readable_on_its_backgrounds() {
    let mut all = Vec::new();
    for p in ALL.iter().chain(&palette_lessons::ALL) {
        for variant in [Variant::Dark, Variant::Light] {
            let (found, d, c) = problems(p, variant);
            println!(
                "{:15} {variant:?}: least ΔE₀₀ {d:.1}, least contrast {c:.2}",
                p.name
            );
            all.extend(found);
        }
    }
    assert!(all.is_empty(), "{}", all.join("\n"));
}

/// The basin's colours before issue 29 (`src/app/views/basin_plot.rs`):
/// green, yellow and red, on the dark theme.
const PRE_ISSUE_29_BASIN: [Swatch; 3] = [
    Swatch {
        name: "converged",
        dark: [90, 200, 120],
        light: [90, 200, 120],
        pattern: Pattern::Glyph("•"),
    },
    Swatch {
        name: "walked",
        dark: [230, 190, 80],
        light: [230, 190, 80],
        pattern: Pattern::Glyph("•"),
    },
    Swatch {
        name: "fell",
        dark: [200, 80, 70],
        light: [200, 80, 70],
        pattern: Pattern::Glyph("•"),
    },
];

/// The same check fails the old basin: its green and yellow merge for
/// protanopes and deuteranopes, and on white they are too faint.
#[test]
fn the_pre_issue_29_basin_fails_the_check() {
    let old = Palette {
        name: "old basin",
        used_for: Use::Plot,
        swatches: &PRE_ISSUE_29_BASIN,
    };
    let (dark, d, _) = problems(&old, Variant::Dark);
    println!("old basin: least ΔE₀₀ {d:.1}; {}", dark.join("; "));
    for vision in ["Protanopia", "Deuteranopia"] {
        assert!(
            dark.iter()
                .any(|p| p.contains("\"converged\" and \"walked\"") && p.contains(vision)),
            "{dark:?}"
        );
    }
    assert!(d < MIN_DIFFERENCE);
    let (light, _, c) = problems(&old, Variant::Light);
    assert!(
        c < 3.0 && light.iter().any(|p| p.contains("contrast")),
        "{light:?}"
    );
}

/// Where a palette has no more entries than there are patterns of its
/// kind, no two entries share one; names are unique; trials go round.
#[test]
fn patterns_tell_the_entries_apart_too() {
    for p in ALL.iter().chain(&palette_lessons::ALL) {
        let s = p.swatches;
        for (i, a) in s.iter().enumerate() {
            for b in &s[i + 1..] {
                assert_ne!(a.name, b.name, "{}", p.name);
                if s.len() <= 5 {
                    assert_ne!(
                        a.pattern, b.pattern,
                        "{}: {} and {}",
                        p.name, a.name, b.name
                    );
                }
            }
            let next = s[(i + 1) % s.len()];
            assert!(
                s.len() == 1 || next.pattern != a.pattern,
                "{}: {}",
                p.name,
                a.name
            );
        }
    }
    let n = palette::trials::PALETTE.swatches.len();
    assert_eq!(palette::trials::nth(n + 1), palette::trials::nth(1));
}

/// The neutral inks (walker background, ground, captions) keep their
/// contrast against what they are drawn on, in both themes.
#[test]
fn the_inks_stand_out_from_what_they_are_drawn_on() {
    let mut low = Vec::new();
    for (fg, bg, used) in palette::ink::READABLE {
        for variant in [Variant::Dark, Variant::Light] {
            let c = contrast(fg.on(variant), bg.on(variant));
            println!("{:22} on {:18} {variant:?}: {c:.2}", fg.name, bg.name);
            if c < used.min_contrast() {
                low.push(format!("{} on {} {variant:?}: {c:.2}", fg.name, bg.name));
            }
        }
    }
    assert!(low.is_empty(), "{}", low.join("\n"));
}

/// An egui colour (premultiplied, maybe translucent) over an opaque `bg`.
fn over(c: egui::Color32, bg: egui::Color32) -> Srgb {
    let a = f64::from(c.a()) / 255.0;
    let mix = |fg: u8, bg: u8| {
        (f64::from(fg) + f64::from(bg) * (1.0 - a))
            .round()
            .min(255.0) as u8
    };
    [mix(c.r(), bg.r()), mix(c.g(), bg.g()), mix(c.b(), bg.b())]
}

/// The text colours of `v` too faint on its backgrounds (panels, windows,
/// plots, striped rows), with the least contrast found.
fn faint_text(v: &egui::Visuals) -> (Vec<String>, f64) {
    let panel = v.panel_fill;
    let backgrounds = [
        ("panel", panel),
        ("window", v.window_fill),
        ("plot", v.extreme_bg_color),
        ("striped row", over(v.faint_bg_color, panel).map_color()),
    ];
    let texts = [
        ("text", v.text_color()),
        ("weak text", v.weak_text_color()),
        ("warning", v.warn_fg_color),
        ("error", v.error_fg_color),
        ("link", v.hyperlink_color),
    ];
    let (mut out, mut least) = (Vec::new(), f64::INFINITY);
    for (bg_name, bg) in backgrounds {
        for (name, fg) in texts {
            let c = contrast(over(fg, bg), over(bg, egui::Color32::BLACK));
            least = least.min(c);
            if c < Use::Text.min_contrast() {
                out.push(format!("{name} on {bg_name}: {c:.2}"));
            }
        }
    }
    (out, least)
}

trait MapColor {
    fn map_color(self) -> egui::Color32;
}

impl MapColor for Srgb {
    fn map_color(self) -> egui::Color32 {
        egui::Color32::from_rgb(self[0], self[1], self[2])
    }
}

/// The page's visuals (`views::theme::visuals`) give every text 4.5 : 1 in
/// both themes; egui's own do not (its weak text and its light theme's
/// warnings and links), so the check can fail.
#[test]
fn the_page_s_text_is_readable_in_both_themes_and_egui_s_defaults_are_not() {
    use limit_cycle_lab::app::state::Theme;
    use limit_cycle_lab::app::views::theme::visuals;
    for theme in [Theme::Dark, Theme::Light] {
        let (faint, least) = faint_text(&visuals(theme));
        println!("{theme:?}: least text contrast {least:.2}");
        assert!(faint.is_empty(), "{theme:?}: {}", faint.join("; "));
    }
    let (dark, _) = faint_text(&egui::Visuals::dark());
    assert!(dark.iter().any(|f| f.starts_with("weak text")), "{dark:?}");
    let (light, _) = faint_text(&egui::Visuals::light());
    assert!(
        light.iter().any(|f| f.starts_with("warning on panel")),
        "{light:?}"
    );
    assert!(light.iter().any(|f| f.starts_with("link")), "{light:?}");
}
