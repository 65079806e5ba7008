//! The app's per-frame learning budget (`src/app/jobs/frame_budget.rs`),
//! tested natively like the rest of the app's logic.
#![cfg(all(feature = "app", not(target_arch = "wasm32")))]

use limit_cycle_lab::app::jobs::{
    FAST_BUDGET_MS, FAST_MAX_BUDGET_MS, FRAME_BUDGET_MS, FrameBudget,
};

/// Runs `frames` frames with a fixed cost per episode and a fixed time per frame
/// outside learning; returns the budget and the last frame's learning time.
fn simulate(fast: bool, per_episode_ms: f64, other_ms: f64, frames: usize) -> (FrameBudget, f64) {
    let mut b = FrameBudget::default();
    b.fast = fast;
    let mut learning = 0.0;
    for _ in 0..frames {
        b.note_interval(learning + other_ms);
        let k = b.episodes();
        learning = k as f64 * per_episode_ms;
        b.ran(learning, k);
    }
    (b, learning)
}

#[test]
fn normal_mode_settles_at_three_quarters_of_8_ms() {
    let (b, learning) = simulate(false, 0.13, 5.0, 200);
    assert_eq!(b.budget_ms(), FRAME_BUDGET_MS);
    assert!(
        (learning - 0.75 * FRAME_BUDGET_MS).abs() < 0.2,
        "learning per frame {learning} ms"
    );
}

#[test]
fn growth_is_capped_per_frame() {
    // From 5 episodes, cheap episodes would ask for thousands at once.
    let mut normal = FrameBudget::default();
    normal.ran(0.05, 5);
    assert_eq!(normal.episodes(), 7, "normal mode grows by a quarter (+1)");
    let mut fast = FrameBudget::default();
    fast.fast = true;
    fast.ran(0.05, 5);
    assert_eq!(fast.episodes(), 11, "fast mode at most doubles (+1)");
}

#[test]
fn over_budget_halves_at_most() {
    let mut b = FrameBudget::default();
    for _ in 0..40 {
        let k = b.episodes();
        b.ran(k as f64 * 0.1, k);
    }
    let k = b.episodes();
    // One very slow frame (e.g. a stiff model): 10 ms per episode.
    b.ran(k as f64 * 10.0, k);
    assert_eq!(b.episodes(), k / 2);
}

#[test]
fn fast_mode_takes_most_of_a_slow_frame() {
    // Drawing takes 150 ms a frame (software rendering): the budget rises to its cap.
    let (b, learning) = simulate(true, 0.13, 150.0, 200);
    assert_eq!(b.budget_ms(), FAST_MAX_BUDGET_MS);
    assert!(
        learning > 0.7 * FAST_MAX_BUDGET_MS,
        "learning {learning} ms"
    );
    assert!(learning <= FAST_MAX_BUDGET_MS, "learning {learning} ms");
    // Drawing takes 30 ms: a 3 × 30 = 90 ms budget, of which learning takes about ¾.
    let (b, learning) = simulate(true, 0.13, 30.0, 200);
    assert!(
        (b.budget_ms() - 90.0).abs() < 1.0,
        "budget {}",
        b.budget_ms()
    );
    assert!(
        learning > 0.5 * 90.0 && learning <= 90.0,
        "learning {learning} ms"
    );
    // A fast GPU frame (4 ms): the 45 ms floor.
    let (b, _) = simulate(true, 0.13, 4.0, 200);
    assert_eq!(b.budget_ms(), FAST_BUDGET_MS);
}

#[test]
fn bad_timings_keep_the_count() {
    let mut b = FrameBudget::default();
    b.ran(3.0, 10);
    let k = b.episodes();
    b.ran(f64::NAN, 10);
    assert_eq!(b.episodes(), k);
    b.ran(1.0, 0);
    assert_eq!(b.episodes(), k);
    assert!(b.episodes() >= 1);
    let mut fast = FrameBudget::default();
    fast.fast = true;
    fast.note_interval(f64::INFINITY);
    fast.note_interval(f64::NAN);
    fast.note_interval(-5.0);
    assert_eq!(
        fast.budget_ms(),
        FAST_BUDGET_MS,
        "bad intervals are ignored"
    );
}

#[test]
fn a_long_gap_does_not_hold_the_fast_budget() {
    // Fast mode on a quick GPU frame (4 ms besides learning), then the tab is
    // hidden for 10 s: the budget is back at its floor within a few frames.
    let mut b = FrameBudget::default();
    b.fast = true;
    let mut learning = 0.0;
    let mut frame = |b: &mut FrameBudget, other_ms: f64| {
        b.note_interval(learning + other_ms);
        let k = b.episodes();
        learning = k as f64 * 0.13;
        b.ran(learning, k);
    };
    for _ in 0..100 {
        frame(&mut b, 4.0);
    }
    assert_eq!(b.budget_ms(), FAST_BUDGET_MS);
    frame(&mut b, 10_000.0);
    let mut frames = 0;
    while b.budget_ms() > FAST_BUDGET_MS {
        frame(&mut b, 4.0);
        frames += 1;
        assert!(
            frames <= 10,
            "budget {} ms after {frames} frames",
            b.budget_ms()
        );
    }
}
