//! The page's layout at every screen the issue names (phone 390 × 844,
//! tablet 1024 × 768, laptop 1280 × 720, and 1400 × 1000), in both modes,
//! for every lesson and the lab, with the controls sheet open and closed:
//! every region inside the viewport, no two overlapping, every plot at
//! least 250 px wide, and the walker given real room; and at 200 % zoom of a
//! laptop (640 × 360 CSS px), on a 320 px wide phone and on a phone on its
//! side, plots still at least 120 px tall and the lesson's text room.

use limit_cycle_lab::app::layout::{self, MIN_PLOT_WIDTH, Plan, Rect, Want, plan};
use limit_cycle_lab::app::lessons::{LAB_PLOTS, LESSONS, Mode, Plot};

const SCREENS: [(f32, f32); 5] = [
    (390.0, 844.0),
    (1024.0, 768.0),
    (1280.0, 720.0),
    (1400.0, 1000.0),
    (1024.0, 618.0),
];

fn regions(p: &Plan) -> Vec<(String, Rect)> {
    let mut out = vec![
        ("top bar".to_owned(), p.top_bar),
        ("playback bar".to_owned(), p.bottom_bar),
        ("walker".to_owned(), p.walker),
    ];
    out.extend(p.lesson.map(|r| ("lesson".to_owned(), r)));
    out.extend(p.controls.map(|r| ("controls".to_owned(), r)));
    out.extend(p.tabs.map(|r| ("tabs".to_owned(), r)));
    out.extend(
        p.plots
            .iter()
            .map(|(k, r)| (k.layout_name().to_owned(), *r)),
    );
    out
}

/// Every region inside the screen and none overlapping; the plan.
fn fits(want: &Want<'_>) -> Plan {
    let p = plan(want);
    let screen = Rect::new(0.0, 0.0, want.width, want.height);
    let all = regions(&p);
    let what = format!(
        "{}×{} {:?} {:?}",
        want.width, want.height, want.mode, want.plots
    );
    for (name, r) in &all {
        assert!(
            r.inside(&screen),
            "{name} {r:?} leaves the screen at {what}"
        );
        assert!(r.w > 0.0 && r.h > 0.0, "{name} is empty at {what}");
    }
    for (i, (a, ra)) in all.iter().enumerate() {
        for (b, rb) in &all[i + 1..] {
            assert!(!ra.overlaps(rb), "{a} {ra:?} overlaps {b} {rb:?} at {what}");
        }
    }
    for (k, r) in &p.plots {
        assert!(r.w >= MIN_PLOT_WIDTH, "{k:?} is {} px wide at {what}", r.w);
    }
    // Tabs exactly when some plot does not fit (none while the sheet covers the plots).
    assert!(p.plots.is_empty() || (p.plots.len() == want.plots.len()) == p.tabs.is_none());
    p
}

fn check(want: &Want<'_>) -> Plan {
    let p = fits(want);
    let what = format!("{}×{} {:?}", want.width, want.height, want.mode);
    for (k, r) in &p.plots {
        assert!(r.h >= 150.0, "{k:?} is {} px tall at {what}", r.h);
    }
    assert!(
        p.walker.h >= 150.0 && p.walker.w >= 300.0,
        "walker {:?} at {what}",
        p.walker
    );
    p
}

#[test]
fn every_screen_every_lesson_and_the_lab_fit_without_overlap() {
    for (w, h) in SCREENS {
        for lesson in &LESSONS {
            for first in 0..lesson.plots.len() {
                check(&Want {
                    width: w,
                    height: h,
                    mode: Mode::Lessons,
                    plots: lesson.plots,
                    first_plot: first,
                    sheet_open: false,
                });
            }
        }
        for sheet_open in [false, true] {
            let p = check(&Want {
                width: w,
                height: h,
                mode: Mode::Lab,
                plots: &LAB_PLOTS,
                first_plot: 0,
                sheet_open,
            });
            assert!(p.controls.is_some() || !sheet_open || !p.narrow || p.plots.is_empty());
        }
    }
}

#[test]
fn narrow_screens_stack_and_wide_ones_sit_side_by_side() {
    let want = |w, h, mode, sheet_open| Want {
        width: w,
        height: h,
        mode,
        plots: &LAB_PLOTS,
        first_plot: 0,
        sheet_open,
    };
    let phone = plan(&want(390.0, 844.0, Mode::Lab, false));
    assert!(
        phone.narrow && phone.controls.is_none(),
        "the sheet starts closed"
    );
    assert_eq!(phone.plots.len(), 1, "one plot at a time, with tabs");
    // The lab's six tabs do not fit one row at 390 px: the strip has two.
    let tabs = phone.tabs.expect("tabs");
    assert!(tabs.h >= 2.0 * layout::TABS, "tab strip {} px high", tabs.h);
    let laptop_tabs = plan(&want(1400.0, 1000.0, Mode::Lab, false)).tabs;
    assert!(laptop_tabs.is_none_or(|t| t.h == layout::TABS));
    let open = plan(&want(390.0, 844.0, Mode::Lab, true));
    assert!(open.controls.is_some() && open.plots.is_empty());
    let laptop = plan(&want(1400.0, 1000.0, Mode::Lab, false));
    assert!(!laptop.narrow && laptop.controls.is_some());
    assert_eq!(laptop.plots.len(), 4);
    assert_eq!(laptop.plots[0].0, Plot::Field);
}

#[test]
fn the_speed_slider_is_in_the_bar_where_it_has_room() {
    let at = |width, mode| {
        plan(&Want {
            width,
            height: 1024.0,
            mode,
            plots: &LAB_PLOTS,
            first_plot: 0,
            sheet_open: true,
        })
    };
    for mode in [Mode::Lab, Mode::Lessons] {
        // The phone: no room in the bar, so the controls (or the lesson) carry it.
        assert!(!at(390.0, mode).speed_in_bar);
        // A portrait tablet stacks its regions, yet its bar has room.
        let tablet = at(768.0, mode);
        assert!(tablet.narrow && tablet.speed_in_bar);
        assert!(at(1024.0, mode).speed_in_bar && at(1400.0, mode).speed_in_bar);
    }
}

/// Zoomed and small screens in CSS px: 200 % of 1280 × 720, 200 % of
/// 1024 × 768, a 320 px wide phone, a phone on its side.
const SMALL: [(f32, f32); 4] = [
    (640.0, 360.0),
    (512.0, 384.0),
    (320.0, 568.0),
    (844.0, 390.0),
];
/// The least plot height there (the zoom e2e's), and the lesson's.
const SMALL_PLOT_HEIGHT: f32 = 120.0;
const SMALL_LESSON_HEIGHT: f32 = 150.0;

#[test]
fn zoomed_and_small_screens_keep_plots_readable_and_the_lesson_room() {
    let mut lessons = Vec::new();
    for (w, h) in SMALL {
        for (i, lesson) in LESSONS.iter().enumerate() {
            let p = fits(&Want {
                width: w,
                height: h,
                mode: Mode::Lessons,
                plots: lesson.plots,
                first_plot: 0,
                sheet_open: false,
            });
            let lesson_h = p.lesson.expect("a lesson region").h;
            lessons.push(format!("{w}×{h} lesson {}: {lesson_h:.0} px", i + 1));
            assert!(
                lesson_h >= SMALL_LESSON_HEIGHT,
                "lesson {} is {lesson_h} px tall at {w}×{h}",
                i + 1
            );
            for (k, r) in &p.plots {
                assert!(r.h >= SMALL_PLOT_HEIGHT, "{k:?} {} px at {w}×{h}", r.h);
            }
        }
        for sheet_open in [false, true] {
            let p = fits(&Want {
                width: w,
                height: h,
                mode: Mode::Lab,
                plots: &LAB_PLOTS,
                first_plot: 0,
                sheet_open,
            });
            for (k, r) in &p.plots {
                assert!(r.h >= SMALL_PLOT_HEIGHT, "lab {k:?} {} px at {w}×{h}", r.h);
            }
            assert!(sheet_open == p.controls.is_some(), "{w}×{h}");
        }
    }
    println!("{}", lessons.join("\n"));
}

#[test]
fn a_phone_gives_the_lesson_more_room_than_the_plot() {
    for lesson in &LESSONS {
        let p = plan(&Want {
            width: 390.0,
            height: 844.0,
            mode: Mode::Lessons,
            plots: lesson.plots,
            first_plot: 0,
            sheet_open: false,
        });
        let (lesson_h, plots_h) = (p.lesson.expect("lesson").h, p.plots[0].1.h);
        assert!(
            lesson_h >= 280.0 && lesson_h > plots_h,
            "{}: {lesson_h} {plots_h}",
            lesson.id
        );
    }
}
