//! Headless browser tests (wasm32 in Chromium, via wasm-bindgen-test-runner
//! and chromedriver; `scripts/test.sh` runs them):
//! - the core's golden determinism hashes, computed in the browser, equal the
//!   pinned native ones (the same tests as `tests/golden.rs`);
//! - the app starts on a canvas, fits a policy and a PoWER iteration advances;
//! - the learning worker's exports, called in this page as two participants,
//!   give the same run as one `Power`.
//!
//! `CHROMEDRIVER=/usr/bin/chromedriver WASM_BINDGEN_TEST_TIMEOUT=600 \
//!  cargo test --release --target wasm32-unknown-unknown --test browser`
#![cfg(all(target_arch = "wasm32", feature = "app"))]

use serde_json::Value;
use wasm_bindgen::JsCast as _;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

use limit_cycle_lab::app::{App, lcl_command, lcl_status};

wasm_bindgen_test_configure!(run_in_browser);

/// The golden tests of `tests/golden.rs`, compiled into this browser binary.
#[path = "golden.rs"]
mod golden;

/// Resolves after `ms` milliseconds (`setTimeout`), so the page can draw.
async fn sleep_ms(ms: i32) {
    let promise = js_sys::Promise::new(&mut |resolve, _| {
        web_sys::window()
            .expect("window")
            .set_timeout_with_callback_and_timeout_and_arguments_0(&resolve, ms)
            .expect("setTimeout");
    });
    wasm_bindgen_futures::JsFuture::from(promise)
        .await
        .expect("timeout promise");
}

fn status() -> Value {
    serde_json::from_str(&lcl_status()).expect("lcl_status() is JSON")
}

fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// Polls `lcl_status()` every 50 ms until `done` holds; panics with the last
/// status after `limit_ms`.
async fn wait_for(what: &str, limit_ms: f64, done: impl Fn(&Value) -> bool) -> Value {
    let start = now_ms();
    loop {
        let s = status();
        if done(&s) {
            return s;
        }
        assert!(
            now_ms() - start < limit_ms,
            "{what}: not after {limit_ms} ms; last status {s}"
        );
        sleep_ms(50).await;
    }
}

/// A 1280×800 canvas in the page, as `web/index.html` has.
fn make_canvas() -> web_sys::HtmlCanvasElement {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .expect("document");
    let canvas: web_sys::HtmlCanvasElement = document
        .create_element("canvas")
        .expect("canvas")
        .dyn_into()
        .expect("a canvas element");
    canvas
        .set_attribute("style", "width:1280px;height:800px;display:block")
        .expect("style");
    document
        .body()
        .expect("body")
        .append_child(&canvas)
        .expect("append");
    canvas
}

#[wasm_bindgen_test]
async fn app_starts_on_a_canvas_and_a_learning_iteration_advances() {
    let runner = eframe::WebRunner::new();
    runner
        .start(
            make_canvas(),
            eframe::WebOptions::default(),
            Box::new(|cc| Ok(Box::new(App::new(cc)))),
        )
        .await
        .expect("eframe starts on the canvas");

    let ready = wait_for("first frame", 10_000.0, |s| s["ready"] == true).await;
    assert_eq!(ready["error"], Value::Null, "status {ready}");
    let steps0 = {
        let app = runner.app_mut::<App>().expect("the runner holds our App");
        app.lab().state.walker.steps()
    };

    // The layout's names, joined only when the status is read: a fresh page
    // opens on the lessons, with a button per lesson.
    let has = |s: &Value, name: &str| s["layout"].get(name).is_some_and(Value::is_array);
    let lessons = wait_for("the lesson buttons", 10_000.0, |s| has(s, "lesson_dot_0")).await;
    for name in ["lesson_dot_6", "mode_lessons", "mode_lab", "top_bar"] {
        assert!(has(&lessons, name), "no {name} in {}", lessons["layout"]);
    }

    // `learn` fits a policy first (there is none yet), then runs PoWER.
    // Learning is a lab task.
    assert_eq!(lcl_command(r#"{"set":{"mode":"lab"}}"#.into()), "ok");
    let lab = wait_for("the lab's plot tabs", 10_000.0, |s| {
        has(s, "tab_learning_plot")
    })
    .await;
    assert!(
        has(&lab, "controls") && !has(&lab, "lesson_dot_0"),
        "layout {}",
        lab["layout"]
    );
    assert_eq!(lcl_command(r#"{"action":"learn"}"#.into()), "ok");
    let learning = wait_for("learning starts", 60_000.0, |s| s["learning"] == true).await;
    assert_ne!(learning["param"], "passive", "status {learning}");
    let advanced = wait_for("one PoWER iteration", 120_000.0, |s| {
        s["iteration"].as_u64().is_some_and(|i| i >= 1)
    })
    .await;
    let last = advanced["last_return"].as_f64().expect("a return");
    assert!(last.is_finite() && last >= 0.0, "status {advanced}");
    assert_eq!(advanced["error"], Value::Null, "status {advanced}");
    assert!(
        advanced["frame_ms_p95"].as_f64().is_some(),
        "status {advanced}"
    );

    // The walker animation runs meanwhile (a fit that ends resets the walker
    // to x0, and with web workers the iteration can follow within a frame).
    wait_for("the walker moves", 10_000.0, |s| {
        s["walker"]["time"].as_f64().is_some_and(|t| t > 0.0)
            || s["walker"]["steps"]
                .as_u64()
                .is_some_and(|n| n as usize > steps0)
    })
    .await;
    let app = runner.app_mut::<App>().expect("the runner holds our App");
    assert!(
        app.lab().state.walker.steps() > steps0 || app.lab().state.walker.time() > 0.0,
        "the walker did not move"
    );
    drop(app);
    assert_eq!(lcl_command(r#"{"action":"pause"}"#.into()), "ok");
    runner.destroy();
}

#[wasm_bindgen_test]
fn the_worker_exports_run_a_split_batch_like_one_power() {
    use limit_cycle_lab::app::jobs::WorkerMessage;
    use limit_cycle_lab::app::{
        lcl_worker_completed, lcl_worker_compute, lcl_worker_receive, lcl_worker_setup,
        lcl_worker_target,
    };
    use limit_cycle_lab::control::rbf::RbfBasis;
    use limit_cycle_lab::control::{Policy, PolicyForm};
    use limit_cycle_lab::learn::split_setup::{RunStart, SplitSetup};
    use limit_cycle_lab::learn::{Power, PowerSettings};
    use limit_cycle_lab::model::Swm;

    // A small PF policy with all-zero weights: a passive walker plus noise.
    let centers = vec![[-0.2, -0.4], [0.0, 0.0], [0.2, 0.4]];
    let basis = RbfBasis::new(centers, 2.0).expect("basis");
    let policy = Policy::new(PolicyForm::Pf, basis, vec![0.0; 3]).expect("policy");
    let model = Swm::reference();
    let settings = PowerSettings {
        batch: 6,
        elite: 2,
        iterations: 2,
        variance_start: 1e-8,
        variance_end: 1e-10,
        ..PowerSettings::paper()
    };
    let mut reference = Power::new(model, policy.clone(), settings, 21).expect("power");
    while reference.next_iter().is_some() {}

    // This page's one instance plays both participants: it holds one setup at
    // a time, so each share is computed by a fresh participant of the right index
    // that is first given the shares the other already sent.
    let start = RunStart {
        model: &model,
        initial: &policy,
        settings,
        seed: 21,
        trials: 1,
    };
    let setup = |k: usize| SplitSetup::new(1, k, 2, &start).to_json();
    let mut sent: Vec<String> = Vec::new();
    for iteration in 1..=settings.iterations {
        for k in 0..2 {
            assert_eq!(lcl_worker_setup(&setup(k)), "");
            for m in &sent {
                assert_eq!(lcl_worker_receive(m), "");
            }
            lcl_worker_target(2, iteration);
            assert_eq!(
                lcl_worker_compute(),
                "",
                "a target for another run is ignored"
            );
            lcl_worker_target(1, iteration);
            let out = lcl_worker_compute();
            let msg: WorkerMessage = serde_json::from_str(&out).expect("a share");
            let share = msg.share.expect("share");
            assert_eq!((share.iteration, share.from), (iteration, k));
            sent.push(out);
        }
    }
    assert!(lcl_worker_setup("{").starts_with("bad worker setup"));
    assert_eq!(
        lcl_worker_compute(),
        "",
        "a failed setup leaves nothing to run"
    );
    // Worker 0 keeps what it completes for the page: set up again and given
    // every share, it has completed both iterations; the page's own copy adopts them.
    assert_eq!(lcl_worker_setup(&setup(0)), "");
    for m in &sent {
        assert_eq!(lcl_worker_receive(m), "");
    }
    let out = lcl_worker_completed();
    let msg: WorkerMessage = serde_json::from_str(&out).expect("completed iterations");
    assert_eq!(msg.completed.len(), settings.iterations);
    assert!(
        msg.heap_bytes.is_some_and(|b| b > 0),
        "with its heap in use"
    );
    assert_eq!(lcl_worker_completed(), "", "each is sent once");
    let mut trials = vec![Power::new(model, policy.clone(), settings, 21).expect("power")];
    for c in msg.completed {
        c.adopt_into(&mut trials).expect("adopt");
    }
    let bits = |p: &Power| p.returns().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&trials[0]), bits(&reference));
    assert_eq!(trials[0].policy().weights(), reference.policy().weights());

    // A peer that started from another return: worker 0 finds it when its own
    // share completes the batch, and tells the page (not only the peers).
    let theirs: WorkerMessage = serde_json::from_str(&sent[1]).expect("worker 1's share");
    let mut share = theirs.share.expect("share");
    share.prior_return += 1e-9;
    let off = serde_json::to_string(&WorkerMessage {
        share: Some(share),
        ..theirs
    })
    .expect("json");
    assert_eq!(lcl_worker_setup(&setup(0)), "");
    assert_eq!(lcl_worker_receive(&off), "", "held until the batch is full");
    lcl_worker_target(1, 1);
    assert_eq!(lcl_worker_compute(), "", "nothing for the peers");
    let why: WorkerMessage = serde_json::from_str(&lcl_worker_completed()).expect("for the page");
    assert!(
        why.error.is_some_and(|e| e.contains("disagrees")),
        "the page hears why"
    );
    assert_eq!(lcl_worker_completed(), "", "once");
}
