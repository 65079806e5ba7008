//! A PoWER run split among participants (the page's web workers) gives the
//! same curves and policies as one `Power` per trial, whatever the number of
//! participants and the order in which their messages arrive; the observer
//! (the page) adopts participant 0's completed iterations and can go on alone
//! from any of them with the same result; bad shares and completions are errors.
#![cfg(not(target_arch = "wasm32"))]

use std::collections::VecDeque;

use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::learn::split::{Collector, Completed, Share, SplitError, share_range};
use limit_cycle_lab::learn::split_run::{SplitRun, new_trials};
use limit_cycle_lab::learn::{IterReport, Power, PowerSettings};
use limit_cycle_lab::model::{Case, Swm};
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

fn setup() -> (Swm, Policy, PowerSettings) {
    static DATA: std::sync::OnceLock<TrainingData> = std::sync::OnceLock::new();
    let data = DATA.get_or_init(|| TrainingData::generate().expect("data"));
    let target = Case::SlopeModified.params().expect("case");
    let initial = fit_policy(
        data,
        &target,
        PolicyForm::Unconstrained,
        &FitSettings::default(),
    )
    .expect("fit")
    .policy;
    let settings = PowerSettings {
        batch: 7,
        elite: 3,
        iterations: 3,
        variance_start: 1e-8,
        variance_end: 1e-13,
        ..PowerSettings::paper()
    };
    (Swm::new(target).expect("model"), initial, settings)
}

/// `Collector::receive` with the completed iterations as the result.
fn collect(
    c: &mut Collector,
    trials: &mut [Power],
    share: Share,
) -> Result<Vec<(usize, IterReport)>, SplitError> {
    let mut done = Vec::new();
    c.receive(trials, share, &mut done).map(|()| done)
}

/// A PF policy of 5 centres on the reference slope (where the passive walker
/// walks, so every perturbation counts), batch 7: 35 normals a batch, so the
/// Box–Muller spare carries across iterations.
fn setup_pf() -> Setup {
    use limit_cycle_lab::control::rbf::RbfBasis;
    let centers = vec![
        [0.15, 0.3],
        [0.1, 0.2],
        [0.0, 0.0],
        [-0.1, -0.2],
        [-0.15, -0.3],
    ];
    let basis = RbfBasis::new(centers, 1.0 / 0.1745).expect("basis");
    let initial =
        Policy::new(PolicyForm::Pf, basis, vec![1e-5, -2e-5, 0.0, 2e-5, -1e-5]).expect("policy");
    let model = Swm::reference();
    let settings = PowerSettings {
        batch: 7,
        elite: 3,
        iterations: 3,
        variance_start: 1e-9,
        variance_end: 1e-10,
        ..PowerSettings::paper()
    };
    (model, initial, settings)
}

type Setup = (Swm, Policy, PowerSettings);

/// A trial's noise-free returns, final weights, best return and policy and
/// the best updated one with their iterations, as bits.
type Bits = (Vec<u64>, Vec<u64>, Vec<u64>);

fn bits(p: &Power) -> Bits {
    let f = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let (best, j) = p.best();
    let mut extra = f(best.weights());
    extra.extend([j.to_bits(), p.best_iteration() as u64]);
    if let Some((b, j, i)) = p.best_updated() {
        extra.extend(f(b.weights()));
        extra.extend([j.to_bits(), i as u64]);
    }
    (f(p.returns()), f(p.policy().weights()), extra)
}

/// Runs `count` participants and an observer to the end; `pick` chooses which
/// queued message to deliver next (a stand-in for message timing). The
/// observer adopts participant 0's completions, which arrive in the order
/// sent (one worker's messages to the page keep their order).
fn run_split(count: usize, trials: usize, mut pick: impl FnMut(usize) -> usize) -> Vec<Vec<Bits>> {
    let setup = setup();
    let (model, initial, settings) = setup.clone();
    let mut parts = participants(&setup, count, trials, settings.iterations);
    let mut observer = new_trials(model, &initial, settings, 11, trials).expect("trials");
    // (recipient, share) between participants; participant 0's completions for the observer.
    let mut queue: VecDeque<(usize, Share)> = VecDeque::new();
    let mut to_observer: VecDeque<Completed> = VecDeque::new();
    loop {
        let mut progressed = false;
        for (k, p) in parts.iter_mut().enumerate() {
            if let Some(share) = p.compute_next().expect("compute") {
                for r in (0..count).filter(|&r| r != k) {
                    queue.push_back((r, share.clone()));
                }
                progressed = true;
            }
        }
        to_observer.extend(parts[0].take_completed());
        let n = queue.len() + usize::from(!to_observer.is_empty());
        if n > 0 {
            let i = pick(n) % n;
            if i == queue.len() {
                let c = to_observer.pop_front().expect("completion");
                c.adopt_into(&mut observer).expect("observer");
            } else {
                let (to, share) = queue.remove(i).expect("message");
                parts[to].receive(share).expect("participant");
            }
            progressed = true;
        }
        if !progressed {
            break;
        }
    }
    std::iter::once(&observer[..])
        .chain(parts.iter().map(SplitRun::trials))
        .map(|holder| {
            assert!(
                holder.iter().all(Power::is_finished),
                "{count} participants"
            );
            holder.iter().map(bits).collect()
        })
        .collect()
}

/// `count` participants holding `trials` trials (seed 11), to run up to
/// `target`; participant 0 keeps its completions for an observer.
fn participants(setup: &Setup, count: usize, trials: usize, target: usize) -> Vec<SplitRun> {
    let (model, initial, settings) = setup.clone();
    let mut parts: Vec<SplitRun> = (0..count)
        .map(|k| {
            let held = new_trials(model, &initial, settings, 11, trials).expect("trials");
            SplitRun::new(held, k, count).expect("participant")
        })
        .collect();
    parts[0].report_completions();
    for p in &mut parts {
        p.set_target(target);
    }
    parts
}

/// Each trial run by itself to the end.
fn reference(setup: &Setup, trials: usize) -> Vec<Bits> {
    let (model, initial, settings) = setup.clone();
    new_trials(model, &initial, settings, 11, trials)
        .expect("trials")
        .into_iter()
        .map(|mut p| {
            while p.next_iter().is_some() {}
            bits(&p)
        })
        .collect()
}

/// Participant 0 of `count`, run by itself with its peers' shares fed
/// straight back, up to `stop` iterations of every trial; its completions.
fn completions(setup: &Setup, count: usize, trials: usize, stop: usize) -> Vec<Completed> {
    let mut parts = participants(setup, count, trials, stop);
    let mut out = Vec::new();
    loop {
        let shares: Vec<(usize, Share)> = parts
            .iter_mut()
            .enumerate()
            .filter_map(|(k, p)| p.compute_next().expect("compute").map(|s| (k, s)))
            .collect();
        if shares.is_empty() {
            break;
        }
        for (k, share) in shares {
            for (r, p) in parts.iter_mut().enumerate().filter(|(r, _)| *r != k) {
                p.receive(share.clone())
                    .unwrap_or_else(|e| panic!("{r}: {e}"));
            }
        }
        out.extend(parts[0].take_completed());
    }
    out
}

#[test]
fn shares_cover_the_batch_in_order() {
    for batch in [1, 7, 100] {
        for count in 1..=5 {
            let all: Vec<usize> = (0..count)
                .flat_map(|k| share_range(batch, k, count))
                .collect();
            assert_eq!(all, (0..batch).collect::<Vec<_>>(), "{batch}/{count}");
        }
    }
}

#[test]
fn a_split_run_equals_one_power_per_trial() {
    let reference = reference(&setup(), 2);
    // In order, last-first, and a scrambled order; 1, 2 and 3 participants.
    let mut seed = 7u64;
    let mut scramble = move |n: usize| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 33) as usize % n
    };
    for count in 1..=3 {
        for order in 0..3 {
            let holders = match order {
                0 => run_split(count, 2, |_| 0),
                1 => run_split(count, 2, |n| n - 1),
                _ => run_split(count, 2, &mut scramble),
            };
            assert_eq!(holders.len(), count + 1);
            for got in holders {
                assert_eq!(got, reference, "{count} participants, order {order}");
            }
        }
    }
}

#[test]
fn a_paused_participant_holds_the_others_back() {
    let (model, initial, settings) = setup();
    let make = || new_trials(model, &initial, settings, 2, 1).expect("trials");
    let mut a = SplitRun::new(make(), 0, 2).expect("a");
    let mut b = SplitRun::new(make(), 1, 2).expect("b");
    assert!(
        a.compute_next().expect("paused").is_none(),
        "target 0 pauses"
    );
    a.set_target(1);
    b.set_target(1);
    let sa = a.compute_next().expect("a").expect("a's share");
    assert_eq!((sa.trial, sa.iteration, sa.from), (0, 1, 0));
    assert_eq!(sa.returns.len(), share_range(settings.batch, 0, 2).len());
    assert!(a.compute_next().expect("a").is_none(), "a waits for b");
    let sb = b.compute_next().expect("b").expect("b's share");
    let done_a = a.receive(sb).expect("a gets b");
    let done_b = b.receive(sa).expect("b gets a");
    assert_eq!(done_a.len(), 1);
    assert_eq!(done_a, done_b);
    assert!(a.compute_next().expect("a").is_none(), "target reached");
}

#[test]
fn bad_shares_are_errors() {
    let (model, initial, settings) = setup();
    let mut trials = new_trials(model, &initial, settings, 4, 1).expect("trials");
    let mut c = Collector::new(2);
    let good = Share {
        trial: 0,
        iteration: 1,
        from: 1,
        returns: vec![1.0; share_range(settings.batch, 1, 2).len()],
        prior_return: trials[0].noise_free_return(),
    };
    let bad = [
        Share {
            trial: 3,
            ..good.clone()
        },
        Share {
            from: 2,
            ..good.clone()
        },
        Share {
            returns: vec![1.0],
            ..good.clone()
        },
        Share {
            iteration: 0,
            ..good.clone()
        },
    ];
    for share in bad {
        let e = collect(&mut c, &mut trials, share.clone()).expect_err("bad share");
        assert!(!e.to_string().is_empty(), "{share:?}");
    }
    assert_eq!(
        collect(&mut c, &mut trials, good.clone()).expect("good"),
        vec![]
    );
    assert_eq!(trials[0].iteration(), 0, "half a batch completes nothing");
    // A sender that started from another return: found when the batch is full.
    let off = Share {
        from: 0,
        returns: vec![1.0; share_range(settings.batch, 0, 2).len()],
        prior_return: good.prior_return + 1e-12,
        ..good.clone()
    };
    let e = collect(&mut c, &mut trials, off).expect_err("disagreeing prior return");
    assert!(e.to_string().contains("disagrees"), "{e}");
    assert_eq!(trials[0].iteration(), 0);

    // The same for a share that arrived early, for the iteration after next.
    let mut trials = new_trials(model, &initial, settings, 4, 1).expect("trials");
    let mut c = Collector::new(1);
    let whole = |iteration: usize, prior_return: f64| Share {
        trial: 0,
        iteration,
        from: 0,
        returns: vec![1.0; settings.batch],
        prior_return,
    };
    let j0 = trials[0].noise_free_return();
    assert_eq!(
        collect(&mut c, &mut trials, whole(2, j0)).expect("early"),
        vec![]
    );
    let mut done = Vec::new();
    let e = c
        .receive(&mut trials, whole(1, j0), &mut done)
        .expect_err("early share from j0");
    assert!(e.to_string().contains("before iteration 2"), "{e}");
    assert_eq!(trials[0].iteration(), 1, "iteration 1 itself was fine");
    assert_eq!(done.len(), 1, "and is reported despite the error");
    assert_eq!(done[0].1.iteration, 1);
}

#[test]
fn a_participant_built_from_its_json_setup_runs_the_same_trials() {
    use limit_cycle_lab::learn::split_setup::{RunStart, SplitSetup};
    let (model, initial, settings) = setup();
    let mut reference = new_trials(model, &initial, settings, 5, 1).expect("trials");
    while reference[0].next_iter().is_some() {}
    let start = RunStart {
        model: &model,
        initial: &initial,
        settings,
        seed: 5,
        trials: 1,
    };
    let json = SplitSetup::new(3, 0, 1, &start).to_json();
    let (parsed, mut run) = SplitSetup::build(&json).expect("setup");
    assert_eq!((parsed.generation, parsed.index, parsed.count), (3, 0, 1));
    run.set_target(settings.iterations);
    while run.compute_next().expect("share").is_some() {}
    assert_eq!(bits(&run.trials()[0]), bits(&reference[0]));
    for bad in ["", "{}", &json.replace("\"count\":1", "\"count\":\"one\"")] {
        assert!(SplitSetup::build(bad).is_err(), "{bad:.40}");
    }
    let wrong_index = json.replace("\"index\":0", "\"index\":4");
    assert!(SplitSetup::build(&wrong_index).is_err());
}

#[test]
fn an_observer_goes_on_alone_from_any_adopted_iteration() {
    // The page's fall-back: the workers stop after `stop` iterations and the
    // page learns the rest by itself, from its adopted copy. Unconstrained,
    // and PF with an odd number of normals a batch.
    for setup in [setup(), setup_pf()] {
        let (model, initial, settings) = setup.clone();
        let expected = reference(&setup, 2);
        for count in [1, 2] {
            for stop in 0..=settings.iterations {
                let mut observer = new_trials(model, &initial, settings, 11, 2).expect("trials");
                let sent = completions(&setup, count, 2, stop);
                assert_eq!(sent.len(), 2 * stop, "{count} participants, stop {stop}");
                for c in sent {
                    let json = serde_json::to_string(&c).expect("json");
                    let c: Completed = serde_json::from_str(&json).expect("parsed");
                    c.adopt_into(&mut observer).expect("adopt");
                }
                for p in &mut observer {
                    while p.next_iter().is_some() {}
                }
                let got: Vec<Bits> = observer.iter().map(bits).collect();
                let form = initial.form().as_str();
                assert_eq!(
                    got, expected,
                    "{form}, {count} participants, alone after {stop}"
                );
            }
        }
    }
}

#[test]
fn completions_that_do_not_fit_are_errors_and_change_nothing() {
    let setup = setup_pf();
    let (model, initial, settings) = setup.clone();
    let sent = completions(&setup, 1, 1, 2);
    let (first, second) = (sent[0].clone(), sent[1].clone());
    let fresh = || new_trials(model, &initial, settings, 11, 1).expect("trials");
    let mut report = first.report.clone();
    report.variance *= 2.0;
    let bad = [
        ("out of order", second.clone()),
        (
            "unknown trial",
            Completed {
                trial: 1,
                ..first.clone()
            },
        ),
        (
            "other prior return",
            Completed {
                prior_return: first.prior_return + 1e-12,
                ..first.clone()
            },
        ),
        (
            "NaN weight",
            Completed {
                weights: vec![f64::NAN; first.weights.len()],
                ..first.clone()
            },
        ),
        (
            "too few weights",
            Completed {
                weights: vec![0.0],
                ..first.clone()
            },
        ),
        (
            "other variance",
            Completed {
                report,
                ..first.clone()
            },
        ),
    ];
    let expected = reference(&setup, 1);
    for (what, c) in bad {
        let mut trials = fresh();
        let before = bits(&trials[0]);
        let e = c.adopt_into(&mut trials).expect_err(what);
        assert!(!e.to_string().is_empty());
        assert_eq!(bits(&trials[0]), before, "{what} changed the trial");
        // Nothing else changed either (the noise stream): the good ones still
        // fit, and the run ends as if the bad one never came.
        first.clone().adopt_into(&mut trials).expect(what);
        second.clone().adopt_into(&mut trials).expect(what);
        while trials[0].next_iter().is_some() {}
        assert_eq!(vec![bits(&trials[0])], expected, "after {what}");
    }
    let mut trials = fresh();
    first.adopt_into(&mut trials).expect("in order");
    second
        .clone()
        .adopt_into(&mut trials)
        .expect("then the next");
    assert!(second.adopt_into(&mut trials).is_err(), "twice");
}
