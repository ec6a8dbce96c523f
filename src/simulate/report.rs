//! The reports of `robodyn simulate`: text tables in `analyze`'s layout
//! (its header, its table renderer), or JSON (`analyze`'s report nested
//! under `analyze`).

use super::{FreeResult, TrackingResult};
use crate::analyze::report::{
    finish_json, fixed, joint_unit, render, write_file_list, Col, Report,
};
use crate::analyze::scenario::SimulationInput;
use crate::analyze::Solver;
use robodyn::analysis::JointStatistics;
use robodyn::simulation::JointTracking;
use robodyn::Robot;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::PathBuf;

/// `1.23e-12`, `0` for zero: for the errors, which are tiny.
fn sci(v: f64) -> String {
    if v == 0.0 {
        "0".to_owned()
    } else {
        format!("{v:.2e}")
    }
}

/// An error if any tracking result is NaN or infinite, naming the scenario
/// file `file`, the joint and the load (`names`, as the scenario has them).
pub fn check_tracking_finite(
    result: &TrackingResult,
    file: &str,
    names: &[String],
) -> Result<(), String> {
    for (k, load) in result.loads.iter().enumerate() {
        for (i, (t, s)) in load.tracking.iter().zip(&load.statistics).enumerate() {
            let values = [
                t.max_error,
                t.rms_error,
                t.max_velocity_error,
                t.max_torque_difference,
                s.max_torque,
                s.rms_torque,
                s.energy,
            ];
            if values.iter().any(|v| !v.is_finite()) {
                return Err(format!(
                    "{file}: the simulated statistics of joint {} under load `{}` are not \
                     finite: the scenario's values are too large for f64",
                    i + 1,
                    names.get(k).map_or("", String::as_str)
                ));
            }
        }
    }
    Ok(())
}

/// Everything a tracking report shows.
pub struct TrackingReport<'a> {
    /// `analyze`'s report of the same scenario
    pub analyze: Report<'a>,
    pub settings: &'a SimulationInput,
    pub result: &'a TrackingResult,
    pub files: &'a [PathBuf],
}

impl TrackingReport<'_> {
    fn simulation_text(&self) -> String {
        let s = self.settings;
        let r = self.result;
        let w = s.natural_frequency;
        let asked = if (r.step - s.step).abs() > 1e-12 * s.step {
            format!(" (asked for {:.3} ms)", s.step * 1e3)
        } else {
            String::new()
        };
        format!(
            "RK4, {} steps of {:.3} ms{asked} from the path's start state; computed torque\n           \
             on the loaded model (the plant's own), natural frequency {} rad/s, damping {}\n           \
             (Kp {} 1/s², Kd {} 1/s)",
            r.steps,
            r.step * 1e3,
            w,
            s.damping,
            w * w,
            2.0 * s.damping * w
        )
    }

    /// Per load, two columns under the load's name.
    fn pairs(&self, heads: [&str; 2], cells: &dyn Fn(usize, usize) -> [String; 2]) -> Vec<Col> {
        let mut cols = vec![Col {
            group: String::new(),
            head: "joint".to_owned(),
            cells: self.analyze.joint_labels(),
        }];
        let joints = self.analyze.robot.dof();
        for (k, name) in self.analyze.names.iter().enumerate() {
            for (c, head) in heads.iter().enumerate() {
                cols.push(Col {
                    group: name.clone(),
                    head: (*head).to_owned(),
                    cells: (0..joints).map(|j| cells(k, j)[c].clone()).collect(),
                });
            }
        }
        cols
    }

    fn tracking(&self, k: usize, j: usize) -> JointTracking {
        self.result.loads.get(k).and_then(|l| l.tracking.get(j)).copied().unwrap_or_default()
    }

    fn simulated(&self, k: usize, j: usize) -> JointStatistics {
        self.result.loads.get(k).and_then(|l| l.statistics.get(j)).copied().unwrap_or_default()
    }

    fn analyzed(&self, k: usize, j: usize) -> JointStatistics {
        self.analyze.results.get(k).and_then(|l| l.joints.get(j)).copied().unwrap_or_default()
    }

    /// The text report.
    pub fn text(&self) -> String {
        let robot = self.analyze.robot;
        let unit = |revolute, prismatic| joint_unit(robot, revolute, prismatic);
        let torque = unit("N·m", "N");
        let mut out = self.analyze.header();
        let _ = writeln!(out, "simulation: {}", self.simulation_text());
        out.push('\n');

        let _ = writeln!(
            out,
            "Tracking error q_ref − q per load: largest |error| and RMS over the {} step times ({})",
            self.result.steps + 1,
            unit("rad", "m")
        );
        out.push_str(&render(&self.pairs(["max", "RMS"], &|k, j| {
            let t = self.tracking(k, j);
            [sci(t.max_error), sci(t.rms_error)]
        })));
        out.push('\n');

        let _ = writeln!(
            out,
            "Torque per load: largest |τ|, simulated (the controller's) and analyze's (inverse \
             dynamics of the path, {} samples) ({torque})",
            self.analyze.scenario.samples
        );
        out.push_str(&render(&self.pairs(["simulated", "analyze"], &|k, j| {
            [fixed(self.simulated(k, j).max_torque, 2), fixed(self.analyzed(k, j).max_torque, 2)]
        })));
        out.push('\n');

        let _ = writeln!(out, "RMS torque per load, simulated and analyze's ({torque})");
        out.push_str(&render(&self.pairs(["simulated", "analyze"], &|k, j| {
            [fixed(self.simulated(k, j).rms_torque, 2), fixed(self.analyzed(k, j).rms_torque, 2)]
        })));
        out.push('\n');

        let _ = writeln!(
            out,
            "Torque difference per load: largest |τ − τ_ref| over the step times, τ_ref the \
             inverse dynamics of the path there"
        );
        let mut cols = vec![Col {
            group: String::new(),
            head: "joint".to_owned(),
            cells: self.analyze.joint_labels(),
        }];
        for (k, name) in self.analyze.names.iter().enumerate() {
            cols.push(Col {
                group: format!("max |τ − τ_ref| ({torque})"),
                head: name.clone(),
                cells: (0..robot.dof())
                    .map(|j| sci(self.tracking(k, j).max_torque_difference))
                    .collect(),
            });
        }
        out.push_str(&render(&cols));
        if robot.joints.iter().any(|j| j.friction.coulomb != 0.0) {
            let _ = writeln!(
                out,
                "(Coulomb friction jumps at zero speed: where the path is at rest its speed is \
                 exactly zero, the\n simulated joint's a tiny error of either sign, so its \
                 torque there carries the full Coulomb term.)"
            );
        }

        let violations: Vec<String> = self
            .analyze
            .names
            .iter()
            .zip(&self.result.loads)
            .flat_map(|(n, l)| {
                l.violations.iter().map(move |v| format!("  {n}: {v} (by {:.4})", v.excess()))
            })
            .collect();
        let has_limits = robot.joints.iter().any(|j| {
            let l = &j.limits;
            l.position.is_some()
                || l.velocity.is_some()
                || l.acceleration.is_some()
                || l.effort.is_some()
        });
        out.push('\n');
        if !has_limits {
            let _ = writeln!(out, "Limits: none checked (the robot file gives no joint limits)");
        } else if violations.is_empty() {
            let _ = writeln!(out, "Limits: none exceeded by the simulated motion");
        } else {
            let _ =
                writeln!(out, "Limit violations of the simulated motion ({}):", violations.len());
            for v in violations {
                let _ = writeln!(out, "{v}");
            }
        }
        write_file_list(&mut out, self.files);
        out
    }

    /// The JSON report.
    pub fn json(&self) -> Result<String, String> {
        let robot = self.analyze.robot;
        let s = self.settings;
        let w = s.natural_frequency;
        let loads: Vec<Value> = self
            .analyze
            .names
            .iter()
            .enumerate()
            .map(|(k, name)| {
                let joints: Vec<Value> = robot
                    .joint_names
                    .iter()
                    .enumerate()
                    .map(|(j, joint)| {
                        let t = self.tracking(k, j);
                        let sim = self.simulated(k, j);
                        let ana = self.analyzed(k, j);
                        json!({
                            "name": joint,
                            "max_error": t.max_error,
                            "rms_error": t.rms_error,
                            "max_velocity_error": t.max_velocity_error,
                            "max_torque": sim.max_torque,
                            "rms_torque": sim.rms_torque,
                            "energy": sim.energy,
                            "analyze_max_torque": ana.max_torque,
                            "analyze_rms_torque": ana.rms_torque,
                            "max_torque_difference": t.max_torque_difference,
                        })
                    })
                    .collect();
                let violations = self.result.loads.get(k).map_or(0, |l| l.violations.len());
                json!({"name": name, "joints": joints, "limit_violations": violations})
            })
            .collect();
        let a = &self.analyze;
        let value = json!({
            "scenario": a.scenario.file,
            "robot": robot.name,
            "robot_file": a.robot_file,
            "dof": robot.dof(),
            "dynamics": a.solver.name(),
            "dynamics_detail": a.solver.describe(robot.dof()),
            "simulation": {
                "integrator": "rk4",
                "controller": "computed_torque",
                "duration": a.motion.duration(),
                "steps": self.result.steps,
                "step": self.result.step,
                "requested_step": s.step,
                "natural_frequency": w,
                "damping": s.damping,
                "kp": w * w,
                "kd": 2.0 * s.damping * w,
            },
            "loads": loads,
            "analyze": a.value(),
            "files": self.files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>(),
        });
        finish_json(value)
    }
}

/// Everything a free-motion report shows.
pub struct FreeReport<'a> {
    pub robot: &'a Robot,
    pub robot_file: &'a str,
    pub solver: &'a Solver,
    pub start: &'a [f64],
    pub duration: f64,
    pub result: &'a FreeResult,
    pub files: &'a [PathBuf],
}

impl FreeReport<'_> {
    /// The text report.
    pub fn text(&self) -> String {
        let r = self.robot;
        let d = &self.result.drift;
        let mut out = String::new();
        let _ = writeln!(
            out,
            "robot:     {}, {} joints, {:.3} kg, from {}",
            r.name,
            r.dof(),
            r.total_mass(),
            self.robot_file
        );
        let _ = writeln!(out, "dynamics:  {}", self.solver.describe(r.dof()));
        let start: Vec<String> = self.start.iter().map(|q| format!("{q}")).collect();
        let _ = writeln!(
            out,
            "motion:    free: zero joint torque, friction off, from rest at q = [{}] ({})",
            start.join(", "),
            joint_unit(r, "rad", "m")
        );
        let _ = writeln!(
            out,
            "simulation: RK4, {} steps of {:.4} ms over {} s",
            d.steps,
            self.result.step * 1e3,
            self.duration
        );
        out.push('\n');
        let _ = writeln!(
            out,
            "Energy (J): kinetic ½ q̇ᵀ M q̇ (reflected motor inertia included), potential from \
             forward kinematics"
        );
        let row = |label: &str, e: &robodyn::simulation::Energy| {
            format!(
                "  {label:<8} kinetic {:>12.6}  potential {:>12.6}  total {:>12.6}\n",
                e.kinetic,
                e.potential,
                e.total()
            )
        };
        out.push_str(&row("start", &d.initial));
        out.push_str(&row("end", &d.last));
        let _ = writeln!(
            out,
            "  largest kinetic energy {:.6} J, largest joint speed {:.4} {}",
            d.max_kinetic,
            d.max_speed,
            joint_unit(r, "rad/s", "m/s")
        );
        let relative = match d.relative() {
            Some(x) => format!("{} of the largest kinetic energy", sci(x)),
            None => "the robot did not move (it starts at rest in an equilibrium)".to_owned(),
        };
        let _ = writeln!(
            out,
            "  largest |drift| of kinetic + potential: {} J at t = {:.4} s, {relative}",
            sci(d.max_drift),
            d.max_drift_time
        );
        write_file_list(&mut out, self.files);
        out
    }

    /// The JSON report.
    pub fn json(&self) -> Result<String, String> {
        let r = self.robot;
        let d = &self.result.drift;
        let energy = |e: &robodyn::simulation::Energy| json!({"kinetic": e.kinetic, "potential": e.potential, "total": e.total()});
        let mut value = json!({
            "robot": r.name,
            "robot_file": self.robot_file,
            "dof": r.dof(),
            "dynamics": self.solver.name(),
            "dynamics_detail": self.solver.describe(r.dof()),
            "start": self.start,
            "duration": self.duration,
            "steps": d.steps,
            "step": self.result.step,
            "initial_energy": energy(&d.initial),
            "final_energy": energy(&d.last),
            "max_kinetic_energy": d.max_kinetic,
            "max_speed": d.max_speed,
            "max_drift": d.max_drift,
            "max_drift_time": d.max_drift_time,
            "moved": d.relative().is_some(),
            "files": self.files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>(),
        });
        if let (Some(x), Some(map)) = (d.relative(), value.as_object_mut()) {
            map.insert("relative_drift".to_owned(), json!(x));
        }
        finish_json(value)
    }
}
