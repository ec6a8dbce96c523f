// Pinocchio's generated code (CppADCodeGen, pinocchio/codegen/cppadcg-algo.hpp):
// rnea, aba, Minv and the rnea derivatives of a robodyn robot file, each
// traced by CppAD, written as C source, compiled at run time by gcc into a
// shared library and loaded with dlopen, as Pinocchio's CodeGen* classes do;
// then checked against robodyn's generic solver on a few states, and timed on
// the pool of benches/dynamics.rs.
//
//   codegen ROBOT.pin CHECK.txt NAME WORKDIR
//
// WORKDIR gets the generated sources and libraries (WORKDIR/cg_*_NAME.so,
// reused when there: delete them to regenerate). Two figures per function:
// "cg_FUNCTION" is Pinocchio's evalFunction (the API: copies q, v, tau into
// the input vector, calls the library through CppADCodeGen's GenericModel,
// copies the output out); "cg_FUNCTION_raw" calls the compiled function
// itself (its forward_zero, found with dlsym) on the input already packed:
// the generated code alone.
// Prints one line per function: "NAME FUNCTION NS_PER_CALL".
#include <pinocchio/codegen/cppadcg-algo.hpp>

#include <dlfcn.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "common.hpp"

// The compiled function's C signature (CppADCodeGen's forward_zero).
using ForwardZero = void (*)(const double *const *, double *const *, LangCAtomicFun);

// A CodeGen* class with what the benchmark needs of its protected members:
// the library built with our flags, the output vector and the compiled
// function.
template <class Algorithm>
struct Generated : Algorithm {
  using Algorithm::Algorithm;

  // initLib, then compile (unless the library exists) with gcc at Pinocchio's
  // default -Ofast, for this CPU as bench.cpp and the robodyn build are, and
  // load it.
  void build(const std::string &work) {
    this->initLib();
    if (!this->existLib()) {
      CppAD::cg::GccCompiler<double> compiler("/usr/bin/gcc");
      std::vector<std::string> flags = compiler.getCompileFlags();
      flags[0] = "-Ofast";
      compiler.setCompileFlags(flags);
      compiler.addCompileFlag("-march=native");
      compiler.setTemporaryFolder(work + "/cppadcg_tmp");
      compiler.setSourcesFolder(work + "/cppadcg_src");
      compiler.setSaveToDiskFirst(true);
      this->dynamicLibManager_ptr->createDynamicLibrary(compiler, false);
    }
    this->loadLib(false);
    const std::string library =
        this->dynamicLibManager_ptr->getLibraryName() + CppAD::cg::system::SystemInfo<>::DYNAMIC_LIB_EXTENSION;
    // The library is open already: this returns its handle.
    void *handle = dlopen(library.c_str(), RTLD_NOW | RTLD_NOLOAD);
    if (handle == nullptr) throw std::runtime_error("dlopen " + library + ": " + dlerror());
    std::string symbol = this->function_name + "_forward_zero";
    raw = reinterpret_cast<ForwardZero>(dlsym(handle, symbol.c_str()));
    if (raw == nullptr) throw std::runtime_error("no " + symbol + " in " + library);
  }

  const VectorXd &output() const { return this->y; }

  ForwardZero raw = nullptr;
};

// The input vector of a CodeGen* function: the arguments one after the other.
static VectorXd packed(std::initializer_list<const VectorXd *> parts) {
  Eigen::Index size = 0;
  for (const VectorXd *p : parts) size += p->size();
  VectorXd x(size);
  Eigen::Index at = 0;
  for (const VectorXd *p : parts) {
    x.segment(at, p->size()) = *p;
    at += p->size();
  }
  return x;
}

// An upper triangle, row by row (the output of CodeGenMinv), as a full
// symmetric matrix.
static MatrixXd from_upper(const VectorXd &y, int n) {
  MatrixXd m(n, n);
  Eigen::Index at = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) m(i, j) = m(j, i) = y[at++];
  return m;
}

// Row-major n x n block `block` of y (CodeGenRNEADerivatives: d tau / d q,
// d tau / d v, d tau / d a).
static MatrixXd block(const VectorXd &y, int n, int index) {
  MatrixXd m(n, n);
  for (int i = 0; i < n * n; ++i) m(i / n, i % n) = y[index * n * n + i];
  return m;
}

// Times the raw compiled function on inputs packed outside the loop.
static double time_raw(const std::vector<State> &states, ForwardZero f,
                       const std::vector<VectorXd> &inputs, Eigen::Index outputs) {
  std::vector<double> out(outputs);
  LangCAtomicFun atomic{};
  size_t next = 0;
  return time_ns(states, [&](const State &) {
    const double *in = inputs[next].data();
    double *o = out.data();
    next = next + 1 == inputs.size() ? 0 : next + 1;
    f(&in, &o, atomic);
    return out[0];
  });
}

int main(int argc, char **argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: codegen ROBOT.pin CHECK.txt NAME WORKDIR\n");
    return 2;
  }
  try {
    Robot robot = load(argv[1]);
    const char *name = argv[3];
    const std::string work = argv[4];
    robot.model.name = name;
    const pin::Model &model = robot.model;
    const int n = model.nv;
    std::vector<Expected> expected = read_check(argv[2], n);

    using Clock = std::chrono::steady_clock;
    auto built = [&](auto &generated, const char *what) {
      auto start = Clock::now();
      generated.build(work);
      double seconds = std::chrono::duration<double>(Clock::now() - start).count();
      std::fprintf(stderr, "%s: %s generated, compiled (or reused) and loaded in %.1f s\n", name, what, seconds);
    };
    Generated<pin::CodeGenRNEA<double>> rnea(model, "rnea", work + "/cg_rnea");
    Generated<pin::CodeGenABA<double>> aba(model, "aba", work + "/cg_aba");
    Generated<pin::CodeGenMinv<double>> minv(model, "minv", work + "/cg_minv");
    Generated<pin::CodeGenRNEADerivatives<double>> derivatives(model, "partial_rnea", work + "/cg_partial_rnea");
    built(rnea, "rnea");
    built(aba, "aba");
    built(minv, "Minv");
    built(derivatives, "rnea derivatives");

    // Against robodyn, as bench.cpp checks the library's algorithms
    // (friction added on Pinocchio's side).
    double worst = 0.0;
    auto update = [&](const MatrixXd &a, const MatrixXd &b) { worst = std::max(worst, relative_error(a, b)); };
    for (const Expected &e : expected) {
      VectorXd q = e.q + robot.offset;
      rnea.evalFunction(q, e.qd, e.qdd);
      update(rnea.output(), e.m * e.qdd + e.v + e.g);
      VectorXd tau = e.tau - robot.friction(e.qd);
      aba.evalFunction(q, e.qd, tau);
      update(aba.output(), e.forward);
      minv.evalFunction(q);
      update(symmetric(minv.Minv), e.m_inverse);
      derivatives.evalFunction(q, e.qd, e.qdd);
      update(block(derivatives.output(), n, 0), e.dtau_dq);
      update(block(derivatives.output(), n, 1) + MatrixXd(robot.viscous.asDiagonal()), e.dtau_dqd);
      update(symmetric(block(derivatives.output(), n, 2)), e.m);
      // The raw functions compute the same.
      std::vector<double> out(derivatives.output().size());
      LangCAtomicFun atomic{};
      auto raw = [&](ForwardZero f, const VectorXd &x, Eigen::Index size) {
        const double *in = x.data();
        double *o = out.data();
        f(&in, &o, atomic);
        return VectorXd(Eigen::Map<const VectorXd>(out.data(), size));
      };
      update(raw(aba.raw, packed({&q, &e.qd, &tau}), n), e.forward);
      update(from_upper(raw(minv.raw, q, n * (n + 1) / 2), n), e.m_inverse);
      update(raw(rnea.raw, packed({&q, &e.qd, &e.qdd}), n), e.m * e.qdd + e.v + e.g);
      update(block(raw(derivatives.raw, packed({&q, &e.qd, &e.qdd}), 3 * n * n), n, 0), e.dtau_dq);
    }
    std::fprintf(stderr, "%s: Pinocchio's generated code vs robodyn's generic solver, worst relative difference %.2e\n",
                 name, worst);
    if (!(worst < 1e-9)) {
      std::fprintf(stderr, "%s: Pinocchio's generated code does not match robodyn\n", name);
      return 1;
    }

    std::vector<State> states = pool(n, 16384, robot.offset);
    double clock_before = effective_clock_ghz();
    std::vector<VectorXd> q_qd_qdd, q_qd_tau, q_only;
    for (const State &s : states) {
      q_qd_qdd.push_back(packed({&s.q, &s.qd, &s.qdd}));
      q_qd_tau.push_back(packed({&s.q, &s.qd, &s.tau}));
      q_only.push_back(s.q);
    }
    double t_rnea = time_ns(states, [&](const State &s) {
      rnea.evalFunction(s.q, s.qd, s.qdd);
      return rnea.output()[0];
    });
    double t_aba = time_ns(states, [&](const State &s) {
      aba.evalFunction(s.q, s.qd, s.tau);
      return aba.output()[0];
    });
    double t_minv = time_ns(states, [&](const State &s) {
      minv.evalFunction(s.q);
      return minv.Minv(0, 0);
    });
    double t_derivatives = time_ns(states, [&](const State &s) {
      derivatives.evalFunction(s.q, s.qd, s.qdd);
      return derivatives.output()[0];
    });
    double raw_rnea = time_raw(states, rnea.raw, q_qd_qdd, n);
    double raw_aba = time_raw(states, aba.raw, q_qd_tau, n);
    double raw_minv = time_raw(states, minv.raw, q_only, n * (n + 1) / 2);
    double raw_derivatives = time_raw(states, derivatives.raw, q_qd_qdd, 3 * n * n);
    std::printf("%s cg_rnea %.1f\n%s cg_aba %.1f\n%s cg_Minv %.1f\n%s cg_computeRNEADerivatives %.1f\n", name,
                t_rnea, name, t_aba, name, t_minv, name, t_derivatives);
    std::printf("%s cg_rnea_raw %.1f\n%s cg_aba_raw %.1f\n%s cg_Minv_raw %.1f\n%s cg_computeRNEADerivatives_raw %.1f\n",
                name, raw_rnea, name, raw_aba, name, raw_minv, name, raw_derivatives);
    std::fprintf(stderr, "%s: effective clock (one dependent add per cycle) %.2f GHz before, %.2f GHz after\n", name,
                 clock_before, effective_clock_ghz());
  } catch (const std::exception &e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
