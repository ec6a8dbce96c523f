// What bench.cpp and codegen.cpp share: the robot (ROBOT.pin, written by
// helper.py model) as a Pinocchio model, the state pool of
// benches/common/mod.rs, robodyn's friction, and the timing loop.
#pragma once

#include <pinocchio/multibody.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pin = pinocchio;
using Eigen::MatrixXd;
using Eigen::VectorXd;

inline pin::SE3 read_se3(std::istream &in) {
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) in >> r(i, j);
  in >> t[0] >> t[1] >> t[2];
  return pin::SE3(r, t);
}

inline pin::Inertia read_inertia(std::istream &in) {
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
  // robodyn's joint friction, viscous * qd + coulomb * sign(qd), which
  // Pinocchio's algorithms leave out: the checks add it to Pinocchio's side.
  VectorXd viscous, coulomb;
  pin::FrameIndex tool;  // a frame at the tool point, on the last joint

  VectorXd friction(const VectorXd &qd) const {
    VectorXd f(qd.size());
    for (int i = 0; i < qd.size(); ++i) {
      double sign = qd[i] > 0.0 ? 1.0 : (qd[i] < 0.0 ? -1.0 : 0.0);
      f[i] = viscous[i] * qd[i] + coulomb[i] * sign;
    }
    return f;
  }
};

inline Robot load(const char *path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(std::string("cannot read ") + path);
  int n;
  Eigen::Vector3d g;
  in >> n >> g[0] >> g[1] >> g[2];
  Robot robot;
  robot.model.gravity.linear(g);
  robot.offset = VectorXd::Zero(n);
  robot.viscous = VectorXd::Zero(n);
  robot.coulomb = VectorXd::Zero(n);
  std::vector<double> armature(n);
  pin::JointIndex parent = 0;
  for (int i = 0; i < n; ++i) {
    int kind;
    in >> kind >> robot.offset[i];
    pin::SE3 placement = read_se3(in);
    pin::SE3 link = read_se3(in);
    pin::Inertia inertia = read_inertia(in);
    in >> armature[i] >> robot.viscous[i] >> robot.coulomb[i];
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

// robodyn_testkit::Rng: the seed through SplitMix64's finaliser, then
// xorshift64.
struct Rng {
  uint64_t s;
  explicit Rng(uint64_t seed) {
    uint64_t z = seed + 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    s = z == 0 ? 0x2545F4914F6CDD1Dull : z;
  }
  double uniform(double lo, double hi) {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return lo + (hi - lo) * (double(s >> 11) / double(uint64_t(1) << 53));
  }
};

struct State {
  VectorXd q, qd, qdd, tau;
};

// The states of benches/common/mod.rs (seed n): per state q, qd, qdd, then
// the torques of every state.
inline std::vector<State> pool(int n, size_t count, const VectorXd &offset) {
  Rng rng{uint64_t(n)};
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
  for (auto &s : states) {
    s.tau.resize(n);
    for (int i = 0; i < n; ++i) s.tau[i] = rng.uniform(-10.0, 10.0);
  }
  return states;
}

// One state of CHECK.txt (helper.py check): the inputs and what robodyn
// computed.
struct Expected {
  VectorXd q, qd, qdd, tau, v, g, bias, forward;
  MatrixXd m, jacobian, m_inverse, dtau_dq, dtau_dqd;
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
};

inline void read_values(std::istream &in, VectorXd &v, int n) {
  v.resize(n);
  for (int i = 0; i < n; ++i) in >> v[i];
}

inline void read_values(std::istream &in, MatrixXd &m, int rows, int cols) {
  m.resize(rows, cols);
  for (int i = 0; i < rows * cols; ++i) in >> m(i / cols, i % cols);
}

// CHECK.txt: the number of states, then per state q, qd, qdd, tau, robodyn's
// M (row-major), V and G, the tool pose (rotation row-major, translation),
// the tool Jacobian (6 x n, row-major), Jd qd, the forward dynamics of tau,
// M^-1 (row-major), d tau / d q and d tau / d qd (row-major).
inline std::vector<Expected> read_check(const char *path, int n) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(std::string("cannot read ") + path);
  int count;
  in >> count;
  std::vector<Expected> states(count > 0 ? count : 0);
  for (Expected &e : states) {
    read_values(in, e.q, n);
    read_values(in, e.qd, n);
    read_values(in, e.qdd, n);
    read_values(in, e.tau, n);
    read_values(in, e.m, n, n);
    read_values(in, e.v, n);
    read_values(in, e.g, n);
    for (int i = 0; i < 9; ++i) in >> e.rotation(i / 3, i % 3);
    for (int i = 0; i < 3; ++i) in >> e.translation[i];
    read_values(in, e.jacobian, 6, n);
    read_values(in, e.bias, 6);
    read_values(in, e.forward, n);
    read_values(in, e.m_inverse, n, n);
    read_values(in, e.dtau_dq, n, n);
    read_values(in, e.dtau_dqd, n, n);
  }
  if (!in || states.empty()) throw std::runtime_error(std::string("malformed ") + path);
  return states;
}

// The largest difference between a and b relative to their largest entry
// (at least 1).
inline double relative_error(const MatrixXd &a, const MatrixXd &b) {
  double scale = std::max(1.0, std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()));
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

// An upper triangle (Pinocchio's crba, computeMinverse) made symmetric.
inline MatrixXd symmetric(const MatrixXd &upper) {
  MatrixXd full = upper;
  full.triangularView<Eigen::StrictlyLower>() = upper.transpose().triangularView<Eigen::StrictlyLower>();
  return full;
}

inline volatile double sink;

// Median over rounds of the mean ns per call of one pass over the pool.
template <class F>
double time_ns(const std::vector<State> &states, F f) {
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

// The rate at which this thread retires a chain of dependent integer adds,
// one per cycle: the clock it actually gets (benches/dynamics.rs prints the
// same), to read a run's figures against another's.
inline double effective_clock_ghz() {
  const uint64_t adds = 100000000;
  uint64_t x = 0;
  auto start = std::chrono::steady_clock::now();
  for (uint64_t i = 0; i < adds; ++i) asm volatile("add $1, %0" : "+r"(x));
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sink = double(x);
  return double(adds) / seconds / 1e9;
}
