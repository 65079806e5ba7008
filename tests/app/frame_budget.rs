//! The app's per-frame learning time (`src/app/jobs/frame_budget.rs`),
//! tested natively like the rest of the app's logic.

use limit_cycle_lab::app::jobs::{
    FAST_BUDGET_MS, FAST_MAX_BUDGET_MS, FRAME_BUDGET_MS, FrameBudget,
};

/// Runs `frames` frames, each learning whole episodes of `per_episode_ms`
/// until its learning time is spent (at least one, as `Job::step` does),
/// with `other_ms` a frame outside learning; returns the budget and the last
/// frame's learning time.
fn simulate(fast: bool, per_episode_ms: f64, other_ms: f64, frames: usize) -> (FrameBudget, f64) {
    let mut b = FrameBudget::default();
    b.fast = fast;
    let mut learning = 0.0;
    for _ in 0..frames {
        b.note_interval(learning + other_ms);
        let episodes = (b.learn_ms() / per_episode_ms).ceil().max(1.0);
        learning = episodes * per_episode_ms;
        b.ran(learning, episodes as usize);
    }
    (b, learning)
}

#[test]
fn normal_mode_learns_three_quarters_of_8_ms() {
    let (b, learning) = simulate(false, 0.13, 5.0, 200);
    assert_eq!(b.budget_ms(), FRAME_BUDGET_MS);
    assert_eq!(b.learn_ms(), 0.75 * FRAME_BUDGET_MS);
    assert!(
        (learning - 0.75 * FRAME_BUDGET_MS).abs() < 0.2,
        "learning per frame {learning} ms"
    );
    assert_eq!(b.last_frame().0, (6.0_f64 / 0.13).ceil() as usize);
}

#[test]
fn fast_mode_takes_most_of_a_slow_frame() {
    // Drawing takes 150 ms a frame (software rendering): the budget rises to its cap.
    let (b, learning) = simulate(true, 0.13, 150.0, 200);
    assert_eq!(b.budget_ms(), FAST_MAX_BUDGET_MS);
    assert!(
        learning > 0.7 * FAST_MAX_BUDGET_MS && learning <= FAST_MAX_BUDGET_MS,
        "learning {learning} ms"
    );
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
fn bad_timings_are_ignored() {
    let mut b = FrameBudget::default();
    b.ran(f64::NAN, 10);
    assert_eq!(b.last_frame(), (10, 0.0));
    b.ran(-3.0, 1);
    assert_eq!(b.last_frame(), (1, 0.0));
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
        learning = b.learn_ms();
        b.ran(learning, 1);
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
