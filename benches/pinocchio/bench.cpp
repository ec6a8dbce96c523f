// Pinocchio's rnea, crba, computeGeneralizedGravity, nonLinearEffects, aba,
// computeMinverse and computeRNEADerivatives on a robodyn robot file
// (converted by helper.py), and the pose and Jacobian of a frame at the tool,
// on the same pool of random states as benches/dynamics.rs, after checking
// Pinocchio's results against robodyn's generic solver and generic
// kinematics on a few states.
//
//   bench ROBOT.pin CHECK.txt NAME
//
// CHECK.txt (helper.py check): robodyn's results on a few states
// (read_check in common.hpp).
// Prints one line per function: "NAME FUNCTION NS_PER_CALL".
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>

#include <cstdio>
#include <iostream>

#include "common.hpp"

static double check(const Robot &robot, const std::vector<Expected> &expected) {
  const pin::Model &model = robot.model;
  pin::Data data(model);
  int n = model.nv;
  double worst = 0.0;
  for (const Expected &e : expected) {
    VectorXd q = e.q + robot.offset;
    auto update = [&](const MatrixXd &a, const MatrixXd &b) { worst = std::max(worst, relative_error(a, b)); };
    update(pin::rnea(model, data, q, e.qd, e.qdd), e.m * e.qdd + e.v + e.g);
    pin::crba(model, data, q);
    update(symmetric(data.M), e.m);
    update(pin::computeGeneralizedGravity(model, data, q), e.g);
    update(pin::nonLinearEffects(model, data, q, e.qd), e.v + e.g);
    // robodyn's forward dynamics subtracts its friction from tau.
    update(pin::aba(model, data, q, e.qd, e.tau - robot.friction(e.qd)), e.forward);
    pin::computeMinverse(model, data, q);
    update(symmetric(data.Minv), e.m_inverse);
    // robodyn's d tau / d qd includes the viscous friction.
    pin::computeRNEADerivatives(model, data, q, e.qd, e.qdd);
    update(data.dtau_dq, e.dtau_dq);
    update(MatrixXd(data.dtau_dv) + MatrixXd(robot.viscous.asDiagonal()), e.dtau_dqd);
    pin::forwardKinematics(model, data, q);
    const pin::SE3 &pose = pin::updateFramePlacement(model, data, robot.tool);
    update(pose.rotation(), e.rotation);
    update(pose.translation(), e.translation);
    MatrixXd j = MatrixXd::Zero(6, n);
    pin::computeFrameJacobian(model, data, q, robot.tool, pin::LOCAL_WORLD_ALIGNED, j);
    update(j, e.jacobian);
    // Jd qd: the classical acceleration (of the tool point) at qdd = 0.
    pin::forwardKinematics(model, data, q, e.qd, VectorXd::Zero(n));
    pin::Motion a = pin::getFrameClassicalAcceleration(model, data, robot.tool, pin::LOCAL_WORLD_ALIGNED);
    update(a.toVector(), e.bias);
  }
  return worst;
}

int main(int argc, char **argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: bench ROBOT.pin CHECK.txt NAME\n");
    return 2;
  }
  try {
    Robot robot = load(argv[1]);
    const char *name = argv[3];
    double error = check(robot, read_check(argv[2], robot.model.nv));
    std::fprintf(stderr,
                 "%s: Pinocchio vs robodyn's generic solver and kinematics, worst relative difference %.2e\n", name,
                 error);
    if (!(error < 1e-9)) {
      std::fprintf(stderr, "%s: Pinocchio's model does not match robodyn's\n", name);
      return 1;
    }
    const pin::Model &model = robot.model;
    pin::Data data(model);
    std::vector<State> states = pool(model.nv, 16384, robot.offset);
    double clock_before = effective_clock_ghz();
    double rnea = time_ns(states, [&](const State &s) {
      pin::rnea(model, data, s.q, s.qd, s.qdd);
      return data.tau[0];
    });
    double crba = time_ns(states, [&](const State &s) {
      pin::crba(model, data, s.q);
      return data.M(0, 0);
    });
    double nle = time_ns(states, [&](const State &s) {
      pin::nonLinearEffects(model, data, s.q, s.qd);
      return data.nle[0];
    });
    double gravity = time_ns(states, [&](const State &s) {
      pin::computeGeneralizedGravity(model, data, s.q);
      return data.g[0];
    });
    // The tool pose: the joint placements, then the tool frame's.
    double pose = time_ns(states, [&](const State &s) {
      pin::forwardKinematics(model, data, s.q);
      return pin::updateFramePlacement(model, data, robot.tool).translation()[0];
    });
    // The tool Jacobian in one call, and as the three calls of the usual
    // pattern (joint placements, all joint Jacobians, the frame's from them).
    Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian = Eigen::MatrixXd::Zero(6, model.nv);
    double frame_jacobian = time_ns(states, [&](const State &s) {
      pin::computeFrameJacobian(model, data, s.q, robot.tool, pin::LOCAL_WORLD_ALIGNED, jacobian);
      return jacobian(0, 0);
    });
    double joint_jacobians = time_ns(states, [&](const State &s) {
      pin::forwardKinematics(model, data, s.q);
      pin::computeJointJacobians(model, data);
      pin::getFrameJacobian(model, data, robot.tool, pin::LOCAL_WORLD_ALIGNED, jacobian);
      return jacobian(0, 0);
    });
    // Forward dynamics (Pinocchio's default convention), M^-1 (the upper
    // triangle, as Pinocchio fills it) and the derivatives (d tau / d q,
    // d tau / d v, and M in data.M).
    double aba = time_ns(states, [&](const State &s) {
      pin::aba(model, data, s.q, s.qd, s.tau);
      return data.ddq[0];
    });
    double minverse = time_ns(states, [&](const State &s) {
      pin::computeMinverse(model, data, s.q);
      return data.Minv(0, 0);
    });
    double derivatives = time_ns(states, [&](const State &s) {
      pin::computeRNEADerivatives(model, data, s.q, s.qd, s.qdd);
      return data.dtau_dq(0, 0) + data.dtau_dv(0, 0);
    });
    std::printf("%s rnea %.1f\n%s crba %.1f\n%s nonLinearEffects %.1f\n%s computeGeneralizedGravity %.1f\n",
                name, rnea, name, crba, name, nle, name, gravity);
    std::printf("%s aba %.1f\n%s computeMinverse %.1f\n%s computeRNEADerivatives %.1f\n", name, aba, name,
                minverse, name, derivatives);
    std::printf("%s forwardKinematics+updateFramePlacement %.1f\n%s computeFrameJacobian %.1f\n"
                "%s forwardKinematics+computeJointJacobians+getFrameJacobian %.1f\n",
                name, pose, name, frame_jacobian, name, joint_jacobians);
    std::fprintf(stderr, "%s: effective clock (one dependent add per cycle) %.2f GHz before, %.2f GHz after\n", name,
                 clock_before, effective_clock_ghz());
  } catch (const std::exception &e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
