//! Random physically valid models: inertias, links, joint tables and robot
//! files.

use crate::Rng;
use core::f64::consts::FRAC_PI_2;
use core::fmt::Write as _;
use robodyn::model::{Convention, Friction, Inertia, Joint, JointType, Link, Motor, Payload};
use robodyn::nalgebra::{Matrix3, Rotation3, Vector3};

/// The principal moments of a body whose mass has the second moments
/// `[sx, sy, sz]` (`sx = ∫ x² dm`, ...) about its centre of mass:
/// `[sy + sz, sx + sz, sx + sy]`. For non-negative second moments they are
/// non-negative and meet the triangle inequalities, as every real body's do.
pub fn principal_moments([sx, sy, sz]: [f64; 3]) -> [f64; 3] {
    [sy + sz, sx + sz, sx + sy]
}

/// The inertia tensor `R diag(principal) Rᵀ`: principal moments turned by
/// `rotation`, so with products of inertia.
pub fn rotated_inertia(principal: [f64; 3], rotation: &Rotation3<f64>) -> Inertia {
    let r = rotation.matrix();
    Inertia::from_upper(&(r * Matrix3::from_diagonal(&Vector3::from(principal)) * r.transpose()))
}

impl Rng {
    /// The inertia about its centre of mass of a solid box of `mass` with
    /// sides of 2 to 40 cm, turned by a random rotation: positive definite,
    /// within the triangle inequalities, with products of inertia.
    pub fn inertia(&mut self, mass: f64) -> Inertia {
        let side = [self.uniform(0.02, 0.4), self.uniform(0.02, 0.4), self.uniform(0.02, 0.4)];
        let second_moments = side.map(|s| mass * s * s / 12.0);
        let rotation = self.rotation();
        rotated_inertia(principal_moments(second_moments), &rotation)
    }

    /// A link of 0.1 to 5 kg, its centre of mass up to 20 cm off the frame
    /// in each axis, with [`Rng::inertia`].
    pub fn link(&mut self) -> Link {
        let mass = self.uniform(0.1, 5.0);
        let com = [self.uniform(-0.2, 0.2), self.uniform(-0.2, 0.2), self.uniform(-0.2, 0.2)];
        Link { mass, com, inertia: self.inertia(mass) }
    }

    /// A payload at the tool: 0.5 to 10 kg, a box of 2 to 20 cm turned
    /// arbitrarily, its centre of mass up to 10 cm off the tool axis and up
    /// to 20 cm out along it.
    pub fn payload(&mut self) -> Payload {
        let mass = self.uniform(0.5, 10.0);
        let side = [self.uniform(0.02, 0.2), self.uniform(0.02, 0.2), self.uniform(0.02, 0.2)];
        let rotation = self.rotation();
        let inertia =
            rotated_inertia(principal_moments(side.map(|s| mass * s * s / 12.0)), &rotation);
        let com = [self.uniform(-0.1, 0.1), self.uniform(-0.1, 0.1), self.uniform(0.0, 0.2)];
        Link { mass, com, inertia }
    }

    /// A random D-H table of `N` joints: lengths up to 0.5 m, twists of 0,
    /// ±pi/2 and 0.4 rad, offsets, motors, friction and [`Rng::link`]s;
    /// joint 3 prismatic when `prismatic`.
    pub fn joints<const N: usize>(&mut self, prismatic: bool) -> [Joint; N] {
        let twists = [0.0, FRAC_PI_2, -FRAC_PI_2, 0.4];
        core::array::from_fn(|i| {
            let slides = prismatic && i == 2;
            Joint {
                joint_type: if slides { JointType::Prismatic } else { JointType::Revolute },
                a: self.uniform(-0.5, 0.5),
                alpha: *self.pick(&twists),
                d: if slides { 0.0 } else { self.uniform(-0.3, 0.3) },
                theta: if slides { self.uniform(-1.0, 1.0) } else { 0.0 },
                offset: self.uniform(-0.5, 0.5),
                motor: Some(Motor { inertia: self.uniform(0.0, 1e-4), gear_ratio: 50.0 }),
                friction: Friction {
                    viscous: self.uniform(0.0, 2.0),
                    coulomb: self.uniform(0.0, 1.0),
                },
                link: self.link(),
                ..Joint::default()
            }
        })
    }

    /// The text of a random robot file named `name` with `dof` joints, in
    /// the file format a user writes: lengths in mm with units, twists as
    /// expressions (`pi/2`, `-90 deg`) and odd angles, every third joint
    /// prismatic, offsets, motors and friction on every other joint, a
    /// rotated base, gravity off the vertical, a tool and a payload.
    pub fn robot_yaml(&mut self, name: &str, convention: Convention, dof: usize) -> String {
        // A robot file is a D-H table; placed joints come from URDF files.
        let convention = match convention {
            Convention::Modified => "modified",
            Convention::Standard | Convention::Placed => "standard",
        };
        let mut yaml = format!(
            "name: {name}\nconvention: {convention}\ngravity: [{:.3}, {:.3}, -9.81]\n\
             base: {{xyz: [0.1, 0, 0.3], rpy: [{:.3}, {:.3}, {:.3}]}}\njoints:\n",
            self.uniform(-1.0, 1.0),
            self.uniform(-1.0, 1.0),
            self.uniform(-0.5, 0.5),
            self.uniform(-0.5, 0.5),
            self.uniform(-3.0, 3.0),
        );
        for j in 0..dof {
            let prismatic = j % 3 == 2;
            let alpha = *self.pick(&["0", "pi/2", "-pi/2", "pi", "0.3", "-90 deg"]);
            let _ = writeln!(
                yaml,
                "  - type: {}\n    a: \"{:.1} mm\"\n    alpha: {alpha}",
                if prismatic { "prismatic" } else { "revolute" },
                self.uniform(-400.0, 400.0)
            );
            if prismatic {
                let _ = writeln!(
                    yaml,
                    "    theta: {:.3}\n    offset: {:.3}",
                    self.uniform(-1.0, 1.0),
                    self.uniform(0.0, 0.2)
                );
            } else {
                let _ = writeln!(
                    yaml,
                    "    d: {:.3}\n    offset: {:.3}",
                    self.uniform(-0.3, 0.3),
                    self.uniform(-1.0, 1.0)
                );
            }
            if j % 2 == 0 {
                let _ = writeln!(
                    yaml,
                    "    friction: {{viscous: {:.3}, coulomb: {:.3}}}\n    \
                     motor: {{inertia: 1.0e-4, gear_ratio: {:.1}}}",
                    self.uniform(0.0, 2.0),
                    self.uniform(0.0, 1.0),
                    self.uniform(-100.0, 100.0)
                );
            }
            // Written with every digit (`{}` round-trips an f64), so the file
            // holds exactly the valid inertia drawn.
            let Link { mass, com, inertia: i } = self.link();
            let _ = writeln!(
                yaml,
                "    link:\n      mass: {mass}\n      com: [{}, {}, {}]\n      \
                 inertia: {{xx: {}, yy: {}, zz: {}, xy: {}, xz: {}, yz: {}}}",
                com[0], com[1], com[2], i.xx, i.yy, i.zz, i.xy, i.xz, i.yz
            );
        }
        yaml.push_str("tool: {xyz: [0, 0.02, 0.1], rpy: [0, 0.2, 0]}\n");
        yaml.push_str(
            "payload: {mass: 1.2, com: [0, 0, 0.03], inertia: {xx: 0.002, yy: 0.002, zz: 0.001}}\n",
        );
        yaml
    }
}

#[cfg(test)]
mod tests {
    use crate::Rng;
    use robodyn::model::Convention;
    use robodyn::nalgebra::{Matrix3, SymmetricEigen};

    #[test]
    fn random_inertias_are_physical() {
        let mut rng = Rng::new(3);
        for _ in 0..1000 {
            let mass = rng.uniform(0.1, 5.0);
            let i = rng.inertia(mass);
            let m = Matrix3::new(i.xx, i.xy, i.xz, i.xy, i.yy, i.yz, i.xz, i.yz, i.zz);
            let mut e = SymmetricEigen::new(m).eigenvalues;
            e.as_mut_slice().sort_by(f64::total_cmp);
            assert!(e[0] > 0.0, "not positive definite: {m}");
            assert!(e[0] + e[1] >= e[2] * (1.0 - 1e-12), "triangle inequality: {e}");
            assert!(i.xy.abs() + i.xz.abs() + i.yz.abs() > 0.0, "no products of inertia");
        }
    }

    #[test]
    fn random_robot_files_load() {
        let mut rng = Rng::new(4);
        for dof in 1..=8 {
            for convention in [Convention::Standard, Convention::Modified] {
                let yaml = rng.robot_yaml("random", convention, dof);
                let robot = robodyn::Robot::from_yaml_str(&yaml, "random.yaml")
                    .unwrap_or_else(|e| panic!("{e}\n{yaml}"));
                assert_eq!(robot.dof(), dof);
                assert_eq!(robot.convention, convention);
            }
        }
    }
}
