//! The colour science the palette test measures with: sRGB ↔ linear RGB and
//! CIELAB (IEC 61966-2-1, D65), colour-vision-deficiency simulation (Machado,
//! Oliveira & Fernandes 2009), CIEDE2000 (Sharma, Wu & Dalal 2005) and the
//! WCAG 2.1 contrast ratio.

use limit_cycle_lab::app::palette::Srgb;

/// How a colour is seen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Vision {
    Normal,
    Deuteranopia,
    Protanopia,
    Tritanopia,
}

pub const VISIONS: [Vision; 4] = [
    Vision::Normal,
    Vision::Deuteranopia,
    Vision::Protanopia,
    Vision::Tritanopia,
];

/// Machado et al. (2009), Table 1 (their supplement), severity 1.0, for
/// linear RGB: deuteranopia, protanopia, tritanopia.
const DEUTERANOPIA: [[f64; 3]; 3] = [
    [0.367322, 0.860646, -0.227968],
    [0.280085, 0.672501, 0.047413],
    [-0.011820, 0.042940, 0.968881],
];
const PROTANOPIA: [[f64; 3]; 3] = [
    [0.152286, 1.052583, -0.204868],
    [0.114503, 0.786281, 0.099216],
    [-0.003882, -0.048116, 1.051998],
];
const TRITANOPIA: [[f64; 3]; 3] = [
    [1.255528, -0.076749, -0.178779],
    [-0.078411, 0.930809, 0.147602],
    [0.004733, 0.691367, 0.303900],
];

/// The simulation matrix of `vision` (none for normal vision).
pub fn machado(vision: Vision) -> Option<[[f64; 3]; 3]> {
    match vision {
        Vision::Normal => None,
        Vision::Deuteranopia => Some(DEUTERANOPIA),
        Vision::Protanopia => Some(PROTANOPIA),
        Vision::Tritanopia => Some(TRITANOPIA),
    }
}

/// One sRGB channel (0–255) to linear light (IEC 61966-2-1).
pub fn linear(channel: u8) -> f64 {
    let c = f64::from(channel) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

pub fn linear_rgb(c: Srgb) -> [f64; 3] {
    c.map(linear)
}

/// `rgb` (linear) as seen with `vision`, clipped to the display's gamut.
pub fn simulate(rgb: [f64; 3], vision: Vision) -> [f64; 3] {
    let Some(m) = machado(vision) else {
        return rgb;
    };
    std::array::from_fn(|i| {
        (0..3)
            .map(|j| m[i][j] * rgb[j])
            .sum::<f64>()
            .clamp(0.0, 1.0)
    })
}

/// CIELAB (D65) of linear sRGB.
pub fn lab(rgb: [f64; 3]) -> [f64; 3] {
    const TO_XYZ: [[f64; 3]; 3] = [
        [0.4124564, 0.3575761, 0.1804375],
        [0.2126729, 0.7151522, 0.0721750],
        [0.0193339, 0.1191920, 0.9503041],
    ];
    const WHITE: [f64; 3] = [0.95047, 1.0, 1.08883];
    let f = |t: f64| {
        if t > 216.0 / 24389.0 {
            t.cbrt()
        } else {
            (24389.0 / 27.0 * t + 16.0) / 116.0
        }
    };
    let [fx, fy, fz]: [f64; 3] =
        std::array::from_fn(|i| f((0..3).map(|j| TO_XYZ[i][j] * rgb[j]).sum::<f64>() / WHITE[i]));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// CIELAB of `c` as seen with `vision`.
pub fn seen(c: Srgb, vision: Vision) -> [f64; 3] {
    lab(simulate(linear_rgb(c), vision))
}

/// Hue angle in degrees, [0, 360); 0 for a neutral colour (Sharma et al., eq. 4).
fn hue_degrees(b: f64, a: f64) -> f64 {
    if a == 0.0 && b == 0.0 {
        0.0
    } else {
        b.atan2(a).to_degrees().rem_euclid(360.0)
    }
}

/// CIEDE2000 colour difference ΔE₀₀ with k_L = k_C = k_H = 1 (Sharma, Wu &
/// Dalal 2005, eqs. 1–21).
pub fn ciede2000(lab1: [f64; 3], lab2: [f64; 3]) -> f64 {
    let ([l1, a1, b1], [l2, a2, b2]) = (lab1, lab2);
    let c_mean = (a1.hypot(b1) + a2.hypot(b2)) / 2.0;
    let g = 0.5 * (1.0 - (c_mean.powi(7) / (c_mean.powi(7) + 25f64.powi(7))).sqrt());
    let (a1p, a2p) = ((1.0 + g) * a1, (1.0 + g) * a2);
    let (c1p, c2p) = (a1p.hypot(b1), a2p.hypot(b2));
    let (h1p, h2p) = (hue_degrees(b1, a1p), hue_degrees(b2, a2p));
    let neutral = c1p * c2p == 0.0;
    let dhp = match h2p - h1p {
        _ if neutral => 0.0,
        d if d > 180.0 => d - 360.0,
        d if d < -180.0 => d + 360.0,
        d => d,
    };
    let d_l = l2 - l1;
    let d_c = c2p - c1p;
    let d_h = 2.0 * (c1p * c2p).sqrt() * (dhp / 2.0).to_radians().sin();
    let l_mean = (l1 + l2) / 2.0;
    let cp_mean = (c1p + c2p) / 2.0;
    let h_mean = if neutral {
        h1p + h2p
    } else if (h1p - h2p).abs() <= 180.0 {
        (h1p + h2p) / 2.0
    } else if h1p + h2p < 360.0 {
        (h1p + h2p + 360.0) / 2.0
    } else {
        (h1p + h2p - 360.0) / 2.0
    };
    let cos_deg = |x: f64| x.to_radians().cos();
    let t = 1.0 - 0.17 * cos_deg(h_mean - 30.0)
        + 0.24 * cos_deg(2.0 * h_mean)
        + 0.32 * cos_deg(3.0 * h_mean + 6.0)
        - 0.20 * cos_deg(4.0 * h_mean - 63.0);
    let d_theta = 30.0 * (-((h_mean - 275.0) / 25.0).powi(2)).exp();
    let r_c = 2.0 * (cp_mean.powi(7) / (cp_mean.powi(7) + 25f64.powi(7))).sqrt();
    let s_l = 1.0 + 0.015 * (l_mean - 50.0).powi(2) / (20.0 + (l_mean - 50.0).powi(2)).sqrt();
    let s_c = 1.0 + 0.045 * cp_mean;
    let s_h = 1.0 + 0.015 * cp_mean * t;
    let r_t = -(2.0 * d_theta).to_radians().sin() * r_c;
    let (tl, tc, th) = (d_l / s_l, d_c / s_c, d_h / s_h);
    (tl * tl + tc * tc + th * th + r_t * tc * th).sqrt()
}

/// ΔE₀₀ between two sRGB colours as seen with `vision`.
pub fn difference(a: Srgb, b: Srgb, vision: Vision) -> f64 {
    ciede2000(seen(a, vision), seen(b, vision))
}

/// WCAG 2.1 relative luminance.
pub fn relative_luminance(c: Srgb) -> f64 {
    let [r, g, b] = linear_rgb(c);
    0.2126 * r + 0.7152 * g + 0.0722 * b
}

/// WCAG 2.1 contrast ratio, from 1 to 21.
pub fn contrast(a: Srgb, b: Srgb) -> f64 {
    let (ya, yb) = (relative_luminance(a), relative_luminance(b));
    (ya.max(yb) + 0.05) / (ya.min(yb) + 0.05)
}
