//! The Dormand–Prince 5(4) pair (Dormand & Prince 1980; Hairer, Nørsett &
//! Wanner, Table II.5.2): its tableau, the stages of one step, `ode45`'s
//! error norm, and the weights of Hairer's dense output (`dopri5.f`, CONTD5).

pub(super) const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
pub(super) const A2: [f64; 1] = [1.0 / 5.0];
pub(super) const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
pub(super) const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
pub(super) const A5: [f64; 4] = [
    19372.0 / 6561.0,
    -25360.0 / 2187.0,
    64448.0 / 6561.0,
    -212.0 / 729.0,
];
pub(super) const A6: [f64; 5] = [
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
];
/// 5th-order weights (row 7 of the tableau, FSAL); b2 = 0.
pub(super) const B: [f64; 6] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
/// Error weights b − b̂ for stages 1..7.
pub(super) const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
/// Dense-output weights d1..d7 (d2 = 0).
pub(super) const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// Stages k2..k6 (index 1..5 of the returned array; index 0 is k1).
#[inline(always)]
pub(super) fn stages<const N: usize>(
    rhs: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
) -> [[f64; N]; 6] {
    let mut k = [[0.0; N]; 6];
    k[0] = *k1;
    k[1] = rhs(t + C[1] * h, &combine(y, h, &k, &A2));
    k[2] = rhs(t + C[2] * h, &combine(y, h, &k, &A3));
    k[3] = rhs(t + C[3] * h, &combine(y, h, &k, &A4));
    k[4] = rhs(t + C[4] * h, &combine(y, h, &k, &A5));
    k[5] = rhs(t + C[5] * h, &combine(y, h, &k, &A6));
    k
}

/// y + h Σ_j a_j k_j over the first `a.len()` stages.
#[inline(always)]
pub(super) fn combine<const N: usize, const M: usize>(
    y: &[f64; N],
    h: f64,
    k: &[[f64; N]; 6],
    a: &[f64; M],
) -> [f64; N] {
    // A plain loop: `array::from_fn` is not always inlined, and this runs six times per step.
    let mut out = [0.0; N];
    for (i, o) in out.iter_mut().enumerate() {
        let mut s = 0.0;
        for (j, &aj) in a.iter().enumerate() {
            // The tableau's zeros (b2) are skipped: adding 0·k changes nothing.
            if aj != 0.0 {
                s += aj * k[j][i];
            }
        }
        *o = y[i] + h * s;
    }
    out
}

/// `ode45`'s error: h‖Σ e_j k_j / max(|y|, |y_new|, atol/rtol)‖_∞ over the controlled components.
#[inline]
pub(super) fn error_norm<const N: usize>(
    y: &[f64; N],
    y_new: &[f64; N],
    k: &[[f64; N]; 6],
    k7: &[f64; N],
    h: f64,
    threshold: f64,
    n_err: usize,
) -> f64 {
    let mut err = 0.0_f64;
    for i in 0..n_err {
        let mut e = E[6] * k7[i];
        for j in 0..6 {
            if E[j] != 0.0 {
                e += E[j] * k[j][i];
            }
        }
        let scale = y[i].abs().max(y_new[i].abs()).max(threshold);
        err = err.max((e / scale).abs());
    }
    h.abs() * err
}
