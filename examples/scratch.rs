use limit_cycle_lab::{control::Passive, model::*, sim::*, integrate::Tolerances};
fn main() {
    let m = Swm::reference();
    for tight in [false, true] {
        let o = StepOptions::with_tolerances(Tolerances::select(tight));
        let w = walk(&m, &Passive, State::THESIS_X0, 30, 0.0, &o).unwrap();
        println!("tight={tight} walked={} n={}", w.walked(), w.steps.len());
        for (i, s) in w.steps.iter().enumerate().filter(|(i,_)| *i < 3 || *i > 26) {
            println!("{i} t={:.6} E0={:.7} Emax={:.7} Emin={:.7} loss={:.6} next={:?} evals={}", s.step_time, s.energy_start, s.energy_max, s.energy_min, s.impact_loss, s.next, s.stats.rhs_evals);
        }
        if let Some(f) = &w.fall { println!("fall {:?} {:?} t={}", f.reason, f.state, f.time); }
    }
}
