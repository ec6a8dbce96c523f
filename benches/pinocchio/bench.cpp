// Pinocchio's rnea, crba, computeGeneralizedGravity and nonLinearEffects on a
// robodyn robot file (converted by helper.py), and the pose and Jacobian of a
// frame at the tool, on the same pool of random states as
// benches/dynamics.rs, after checking Pinocchio's results against robodyn's
// generic solver and generic kinematics on a few states.
//
//   bench ROBOT.pin CHECK.txt NAME
//
// CHECK.txt: per state q, qd, qdd, then robodyn's M (row-major), V and G,
// the tool pose (rotation row-major, translation), the tool Jacobian (6 x n,
// row-major) and Jd qd.
// Prints one line per function: "NAME FUNCTION NS_PER_CALL".
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace pin = pinocchio;
using Eigen::VectorXd;

static pin::SE3 read_se3(std::istream &in) {
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) in >> r(i, j);
  in >> t[0] >> t[1] >> t[2];
  return pin::SE3(r, t);
}

static pin::Inertia read_inertia(std::istream &in) {
  double m, xx, yy, zz, xy, xz, yz;
  Eigen::Vector3d com;
  in >> m >> com[0] >> com[1] >> com[2] >> xx >> yy >> zz >> xy >> xz >> yz;
  Eigen::Matrix3d i;
  i << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return pin::Inertia(m, com, i);
}

struct Robot {
  pin::Model model;
  VectorXd offset;
  pin::FrameIndex tool;  // a frame at the tool point, on the last joint
};

static Robot load(const char *path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(std::string("cannot read ") + path);
  int n;
  Eigen::Vector3d g;
  in >> n >> g[0] >> g[1] >> g[2];
  Robot robot;
  robot.model.gravity.linear(g);
  robot.offset = VectorXd::Zero(n);
  std::vector<double> armature(n);
  pin::JointIndex parent = 0;
  for (int i = 0; i < n; ++i) {
    int kind;
    in >> kind >> robot.offset[i];
    pin::SE3 placement = read_se3(in);
    pin::SE3 link = read_se3(in);
    pin::Inertia inertia = read_inertia(in);
    in >> armature[i];
    std::string name = "joint" + std::to_string(i + 1);
    parent = kind == 0 ? robot.model.addJoint(parent, pin::JointModelRZ(), placement, name)
                       : robot.model.addJoint(parent, pin::JointModelPZ(), placement, name);
    robot.model.appendBodyToJoint(parent, inertia, link);
  }
  pin::SE3 tool = read_se3(in);
  pin::Inertia payload = read_inertia(in);
  robot.model.appendBodyToJoint(parent, payload, tool);
  robot.tool = robot.model.addFrame(pin::Frame("tool", parent, tool, pin::OP_FRAME));
  for (int i = 0; i < n; ++i) robot.model.armature[i] = armature[i];
  if (!in) throw std::runtime_error(std::string("malformed ") + path);
  return robot;
}

// The states of benches/common/mod.rs: xorshift64, seeded 0x9E3779B97F4A7C15 ^ seed.
struct Rng {
  uint64_t s;
  double uniform(double lo, double hi) {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return lo + (hi - lo) * (double(s >> 11) / double(uint64_t(1) << 53));
  }
};

struct State {
  VectorXd q, qd, qdd;
};

static std::vector<State> pool(int n, size_t count, const VectorXd &offset) {
  Rng rng{0x9E3779B97F4A7C15ull ^ uint64_t(n)};
  std::vector<State> states(count);
  for (auto &s : states) {
    s.q.resize(n);
    s.qd.resize(n);
    s.qdd.resize(n);
    for (int i = 0; i < n; ++i) s.q[i] = rng.uniform(-M_PI, M_PI);
    for (int i = 0; i < n; ++i) s.qd[i] = rng.uniform(-3.0, 3.0);
    for (int i = 0; i < n; ++i) s.qdd[i] = rng.uniform(-10.0, 10.0);
    s.q += offset;  // robodyn's theta = q + offset is Pinocchio's joint angle
  }
  return states;
}

static double check(const Robot &robot, const char *path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(std::string("cannot read ") + path);
  const pin::Model &model = robot.model;
  pin::Data data(model);
  int n = model.nv, count;
  in >> count;
  double worst = 0.0;
  for (int k = 0; k < count; ++k) {
    VectorXd q(n), qd(n), qdd(n), v(n), g(n);
    Eigen::MatrixXd m(n, n), jacobian(6, n);
    Eigen::Matrix3d rotation;
    Eigen::Vector3d translation;
    pin::Motion::Vector6 bias;
    for (int i = 0; i < n; ++i) in >> q[i];
    for (int i = 0; i < n; ++i) in >> qd[i];
    for (int i = 0; i < n; ++i) in >> qdd[i];
    for (int i = 0; i < n * n; ++i) in >> m(i / n, i % n);
    for (int i = 0; i < n; ++i) in >> v[i];
    for (int i = 0; i < n; ++i) in >> g[i];
    for (int i = 0; i < 9; ++i) in >> rotation(i / 3, i % 3);
    for (int i = 0; i < 3; ++i) in >> translation[i];
    for (int i = 0; i < 6 * n; ++i) in >> jacobian(i / n, i % n);
    for (int i = 0; i < 6; ++i) in >> bias[i];
    q += robot.offset;
    auto err = [&](const Eigen::MatrixXd &a, const Eigen::MatrixXd &b) {
      double scale = std::max(1.0, std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()));
      return (a - b).cwiseAbs().maxCoeff() / scale;
    };
    VectorXd tau = pin::rnea(model, data, q, qd, qdd);
    worst = std::max(worst, err(tau, m * qdd + v + g));
    pin::crba(model, data, q);
    data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
    worst = std::max(worst, err(data.M, m));
    worst = std::max(worst, err(pin::computeGeneralizedGravity(model, data, q), g));
    worst = std::max(worst, err(pin::nonLinearEffects(model, data, q, qd), v + g));
    pin::forwardKinematics(model, data, q);
    const pin::SE3 &pose = pin::updateFramePlacement(model, data, robot.tool);
    worst = std::max(worst, err(pose.rotation(), rotation));
    worst = std::max(worst, err(pose.translation(), translation));
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(6, n);
    pin::computeFrameJacobian(model, data, q, robot.tool, pin::LOCAL_WORLD_ALIGNED, j);
    worst = std::max(worst, err(j, jacobian));
    // Jd qd: the classical acceleration (of the tool point) at qdd = 0.
    pin::forwardKinematics(model, data, q, qd, VectorXd::Zero(n));
    pin::Motion a = pin::getFrameClassicalAcceleration(model, data, robot.tool, pin::LOCAL_WORLD_ALIGNED);
    worst = std::max(worst, err(a.toVector(), bias));
  }
  if (!in) throw std::runtime_error(std::string("malformed ") + path);
  return worst;
}

static volatile double sink;

// Median over rounds of the mean ns per call of one pass over the pool.
template <class F>
static double time_ns(const std::vector<State> &states, F f) {
  const int rounds = 15;
  std::vector<double> per_call;
  double acc = 0.0;
  for (size_t i = 0; i < states.size(); ++i) acc += f(states[i]);  // warm up
  for (int r = 0; r < rounds; ++r) {
    auto start = std::chrono::steady_clock::now();
    for (size_t i = 0; i < states.size(); ++i) acc += f(states[i]);
    auto stop = std::chrono::steady_clock::now();
    per_call.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / states.size());
  }
  sink = acc;
  std::sort(per_call.begin(), per_call.end());
  return per_call[rounds / 2];
}

int main(int argc, char **argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: bench ROBOT.pin CHECK.txt NAME\n");
    return 2;
  }
  try {
    Robot robot = load(argv[1]);
    const char *name = argv[3];
    double error = check(robot, argv[2]);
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
    std::printf("%s rnea %.1f\n%s crba %.1f\n%s nonLinearEffects %.1f\n%s computeGeneralizedGravity %.1f\n",
                name, rnea, name, crba, name, nle, name, gravity);
    std::printf("%s forwardKinematics+updateFramePlacement %.1f\n%s computeFrameJacobian %.1f\n"
                "%s forwardKinematics+computeJointJacobians+getFrameJacobian %.1f\n",
                name, pose, name, frame_jacobian, name, joint_jacobians);
  } catch (const std::exception &e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
