//! The SWM against truth: the 4-DOF matrices, conservation laws, Garcia's limit, and Newton's law.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::{State, Swm, SwmParams, dynamics, energy, impact, kinematics};
use limit_cycle_lab::sim::{Passive, StepOptions, StepOutcome, step};

fn model(slope: f64, foot_mass: f64) -> Swm {
    Swm::new(SwmParams::with_slope_and_foot_mass(slope, foot_mass)).expect("valid")
}

fn heel_strike(m: &Swm, x: State, options: &StepOptions) -> limit_cycle_lab::sim::HeelStrike {
    match step(m, &Passive, x, options).expect("valid input") {
        StepOutcome::HeelStrike(hs) => hs,
        StepOutcome::Fall(f) => panic!("fell: {:?}", f.reason),
    }
}

#[test]
fn reduced_mass_matrix_is_the_lower_block_of_the_4dof_matrix() {
    let m = model(0.01, 0.05);
    for &(theta, phi) in &[(0.1, 0.2), (-0.3, 0.7), (0.05, -0.4)] {
        let full = kinematics::mass_matrix_4dof(m.params(), theta, phi);
        let reduced = dynamics::stance_terms(&m, [theta, phi, 0.0, 0.0]).mass;
        for i in 0..2 {
            for j in 0..2 {
                assert!((full[2 + i][2 + j] - reduced[i][j]).abs() < 1e-15);
            }
        }
    }
}

#[test]
fn energy_matches_the_point_masses() {
    let m = model(0.004, 0.3);
    let x = [0.2, -0.5, 0.7, -1.3];
    let p = m.params();
    let pos = kinematics::positions(p, x[0], x[1]);
    let vel = kinematics::velocities(p, x[0], x[1], [0.0, 0.0, x[2], x[3]]);
    let masses = kinematics::masses(p);
    let (sg, cg) = (p.slope.sin(), p.slope.cos());
    let v: f64 = (0..3)
        .map(|k| masses[k] * p.gravity * (cg * pos[k][1] - sg * pos[k][0]))
        .sum();
    let t: f64 = (0..3)
        .map(|k| 0.5 * masses[k] * (vel[k][0].powi(2) + vel[k][1].powi(2)))
        .sum();
    assert!((energy::potential(&m, x[0], x[1]) - v).abs() < 1e-13);
    assert!((energy::kinetic(&m, x) - t).abs() < 1e-13);
}

#[test]
fn thesis_x0_step_time_and_energy() {
    let m = Swm::reference();
    let hs = heel_strike(&m, State::THESIS_X0, &StepOptions::default());
    assert!(
        (hs.step_time - State::THESIS_STEP_TIME).abs() < 5e-4,
        "step time {}",
        hs.step_time
    );
    // The thesis prints 10.0107 and 10.0108 J.
    assert!(
        (hs.energy_start - 10.01075).abs() < 1e-4,
        "E = {}",
        hs.energy_start
    );
    assert!(hs.impact_loss > 0.0);
    assert_eq!(hs.work, 0.0);
}

#[test]
fn energy_is_conserved_in_passive_swing_tight() {
    for (slope, foot_mass) in [(0.004, 0.001), (0.0, 0.1), (0.01, 0.2)] {
        let m = model(slope, foot_mass);
        let options = StepOptions {
            sample_dt: Some(0.01),
            ..StepOptions::with_tolerances(Tolerances::TIGHT)
        };
        let start = State::on_section(0.2, -0.7, 0.0);
        let traj = match step(&m, &Passive, start, &options).expect("valid") {
            StepOutcome::HeelStrike(hs) => hs.trajectory,
            StepOutcome::Fall(f) => f.trajectory,
        }
        .expect("sampled");
        assert!(traj.len() > 20);
        let e0 = traj[0].potential + traj[0].kinetic;
        let drift = traj
            .iter()
            .map(|s| (s.potential + s.kinetic - e0).abs())
            .fold(0.0, f64::max);
        assert!(
            drift < 1e-9,
            "energy drift {drift} J at slope {slope}, m_f {foot_mass}"
        );
        // And the drift is not trivially zero at thesis tolerances: the check can fail.
    }
}

#[test]
fn impact_conserves_angular_momentum_about_the_new_contact() {
    let m = model(0.004, 0.05);
    let pre = State {
        theta: -0.16,
        phi: -0.32,
        theta_dot: -0.45,
        phi_dot: 0.3,
    };
    let imp = impact::heel_strike(&m, pre).expect("regular");
    let p = m.params();
    let pos = kinematics::positions(p, pre.theta, pre.phi);
    let contact = pos[kinematics::SWING_FOOT];
    let masses = kinematics::masses(p);
    let momentum = |qd: [f64; 4]| -> f64 {
        let vel = kinematics::velocities(p, pre.theta, pre.phi, qd);
        (0..3)
            .map(|k| {
                masses[k]
                    * ((pos[k][0] - contact[0]) * vel[k][1] - (pos[k][1] - contact[1]) * vel[k][0])
            })
            .sum()
    };
    let before = momentum([0.0, 0.0, pre.theta_dot, pre.phi_dot]);
    let after = momentum(imp.rates_after);
    assert!(
        (before - after).abs() < 1e-14 * before.abs().max(1.0),
        "{before} vs {after}"
    );
    // The new contact point is at rest after impact, and energy is lost.
    let v_contact =
        kinematics::velocities(p, pre.theta, pre.phi, imp.rates_after)[kinematics::SWING_FOOT];
    assert!(v_contact[0].abs() < 1e-14 && v_contact[1].abs() < 1e-14);
    assert!(imp.loss() > 0.0);
    // T⁺ in the swapped, reduced coordinates equals the 4-DOF T⁺.
    let t_next = energy::kinetic(&m, imp.next.to_array());
    assert!(
        (t_next - imp.kinetic_after).abs() < 1e-13,
        "{t_next} vs {}",
        imp.kinetic_after
    );
}

/// Garcia et al. (1998), eq. B-19 for β → 0: θ̇⁺ = cos 2θ · θ̇⁻, φ̇⁺ = cos 2θ (1 − cos 2θ) θ̇⁻.
#[test]
fn leg_swap_tends_to_garcias_rule_as_foot_mass_vanishes() {
    let theta = -0.18;
    let pre = State {
        theta,
        phi: 2.0 * theta,
        theta_dot: -0.5,
        phi_dot: 0.1,
    };
    let c = (2.0 * theta).cos();
    let mut last_error = f64::INFINITY;
    for foot_mass in [1e-2, 1e-4, 1e-6, 1e-8] {
        let next = impact::heel_strike(&model(0.004, foot_mass), pre)
            .expect("regular")
            .next;
        assert!((next.theta + theta).abs() < 1e-15 && (next.phi + 2.0 * theta).abs() < 1e-15);
        let error = (next.theta_dot - c * pre.theta_dot).abs()
            + (next.phi_dot - c * (1.0 - c) * pre.theta_dot).abs();
        assert!(
            error < last_error,
            "error must shrink with m_f: {error} at {foot_mass}"
        );
        last_error = error;
    }
    assert!(last_error < 1e-7, "{last_error}");
}

/// Q_yc from the 4-DOF equations equals Σ m p̈_y + M g cos γ with p̈ from finite differences.
#[test]
fn normal_force_matches_newtons_law_on_the_trajectory() {
    let m = model(0.004, 0.2);
    let dt = 1e-3;
    let options = StepOptions {
        sample_dt: Some(dt),
        ..StepOptions::with_tolerances(Tolerances::TIGHT)
    };
    let traj =
        match step(&m, &Passive, State::on_section(0.17, -0.55, 0.0), &options).expect("valid") {
            StepOutcome::HeelStrike(hs) => hs.trajectory,
            StepOutcome::Fall(f) => f.trajectory,
        }
        .expect("sampled");
    assert!(traj.len() > 400, "{} samples", traj.len());
    let p = m.params();
    let masses = kinematics::masses(p);
    for k in [50, 150, 250, 350] {
        let pos = |s: &State| kinematics::positions(p, s.theta, s.phi);
        let (a, b, c) = (
            pos(&traj[k - 1].state),
            pos(&traj[k].state),
            pos(&traj[k + 1].state),
        );
        let fd_force: [f64; 2] = std::array::from_fn(|axis| {
            (0..3)
                .map(|i| masses[i] * (a[i][axis] - 2.0 * b[i][axis] + c[i][axis]) / (dt * dt))
                .sum()
        });
        let x = traj[k].state.to_array();
        let terms = dynamics::stance_terms(&m, x);
        let qdd = terms.accelerations([0.0, 0.0]);
        let q = terms.contact_force(&m, x, qdd);
        let weight = p.total_mass() * p.gravity;
        let expected = [
            fd_force[0] - weight * p.slope.sin(),
            fd_force[1] + weight * p.slope.cos(),
        ];
        for axis in 0..2 {
            assert!(
                (q[axis] - expected[axis]).abs() < 1e-4,
                "sample {k} axis {axis}: {} vs {}",
                q[axis],
                expected[axis]
            );
        }
        assert!(q[1] > 0.0, "stance foot is loaded early in the step");
    }
}

#[test]
fn inverse_dynamics_inverts_forward_dynamics() {
    let m = model(0.0, 0.01);
    let x = [0.12, 0.3, -0.4, 0.9];
    let terms = dynamics::stance_terms(&m, x);
    let tau = [0.03, -0.002];
    let back = terms.inverse_dynamics(terms.accelerations(tau));
    assert!(
        (back[0] - tau[0]).abs() < 1e-14 && (back[1] - tau[1]).abs() < 1e-14,
        "{back:?}"
    );
}
