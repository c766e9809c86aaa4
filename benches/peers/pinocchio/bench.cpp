// Pinocchio's C++ timed on the Panda URDF, the same way benches/peers/src/main.rs times
// faultline and k: warm-up, an iteration count calibrated so that one sample takes about
// the target time, then samples of that many calls cycling through the same configurations;
// per-call median, min and max over the samples. Prints one JSON object on stdout.
//
// Built by benches/peers/run.sh against the headers and libraries of the `pin` wheel
// (and its cmeel-* dependencies), header-only algorithms (no
// PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION), so they are compiled with this file's flags;
// only the URDF parser comes from libpinocchio_parsers.
//
// usage: bench URDF CONFIGS SAMPLE_NS SAMPLES WARMUP_NS
//   CONFIGS: one configuration per line, 7 numbers (rad).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

namespace pin = pinocchio;
using Clock = std::chrono::steady_clock;

// Keeps a value alive without a side effect (Google Benchmark's DoNotOptimize).
template <typename T>
inline void keep(const T &value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

struct Stats {
  double median_ns, min_ns, max_ns;
  long iters;
  int samples;
};

static double elapsed_ns(Clock::time_point t0) {
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
}

// `call(k)` runs the case once on configuration k.
static Stats time_case(const std::function<void(std::size_t)> &call, std::size_t nq, double sample_ns,
                       int samples, double warmup_ns) {
  std::size_t k = 0;
  auto run = [&](long iters) {
    auto t0 = Clock::now();
    for (long it = 0; it < iters; ++it) {
      call(k);
      if (++k == nq) k = 0;
    }
    return elapsed_ns(t0);
  };
  // Warm-up.
  auto w0 = Clock::now();
  while (elapsed_ns(w0) < warmup_ns) run(64);
  // Calibrate: double until a run takes a tenth of the target, then scale by the
  // fastest of three runs of that length (a preempted run must not shrink the count).
  long iters = 1;
  while (run(iters) < sample_ns / 10) iters *= 2;
  double t = std::min({run(iters), run(iters), run(iters)});
  iters = std::max(1L, (long)(iters * sample_ns / t));
  std::vector<double> per_call;
  per_call.reserve(samples);
  for (int s = 0; s < samples; ++s) per_call.push_back(run(iters) / iters);
  std::sort(per_call.begin(), per_call.end());
  return Stats{per_call[per_call.size() / 2], per_call.front(), per_call.back(), iters, samples};
}

static void json_stats(std::ostream &o, const char *name, const Stats &s) {
  o << "\"" << name << "\":{\"median_ns\":" << s.median_ns << ",\"min_ns\":" << s.min_ns
    << ",\"max_ns\":" << s.max_ns << ",\"iters\":" << s.iters << ",\"samples\":" << s.samples << "}";
}

int main(int argc, char **argv) {
  if (argc != 6) {
    std::cerr << "usage: " << argv[0] << " URDF CONFIGS SAMPLE_NS SAMPLES WARMUP_NS\n";
    return 2;
  }
  const std::string urdf = argv[1];
  const double sample_ns = std::atof(argv[3]);
  const int samples = std::atoi(argv[4]);
  const double warmup_ns = std::atof(argv[5]);

  // The full model (7 arm joints + 2 finger joints), then the fingers locked at 0 clamped
  // into their limits and merged: the 7-joint chain panda_link0 -> panda_hand, as in
  // fixtures/reference/pinocchio_reference.py.
  pin::Model full;
  pin::urdf::buildModel(urdf, full);
  Eigen::VectorXd q_full = pin::neutral(full);
  std::vector<pin::JointIndex> locked;
  for (pin::JointIndex j = 1; j < (pin::JointIndex)full.njoints; ++j) {
    if (full.names[j].rfind("panda_finger_joint", 0) == 0) {
      locked.push_back(j);
      const int iq = full.joints[j].idx_q();
      q_full[iq] = std::min(std::max(0.0, full.lowerPositionLimit[iq]), full.upperPositionLimit[iq]);
    }
  }
  pin::Model model;
  pin::buildReducedModel(full, locked, q_full, model);
  pin::Data data(model);
  if (model.nq != 7 || model.nv != 7) {
    std::cerr << "expected 7 joints after locking the fingers, got nq = " << model.nq << "\n";
    return 1;
  }
  const pin::FrameIndex hand = model.getFrameId("panda_hand", pin::BODY);

  std::vector<Eigen::VectorXd> qs;
  {
    std::ifstream in(argv[2]);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      Eigen::VectorXd q(7);
      int got = 0;
      while (got < 7 && ls >> q[got]) ++got;
      if (got == 7) qs.push_back(q);
    }
  }
  if (qs.empty()) {
    std::cerr << "no configurations in " << argv[2] << "\n";
    return 1;
  }
  const std::size_t nq = qs.size();

  pin::Data::Matrix6x J(6, model.nv);
  J.setZero();

  // The cases.
  Stats fk = time_case(
      [&](std::size_t k) {
        pin::forwardKinematics(model, data, qs[k]);
        pin::updateFramePlacement(model, data, hand);
        keep(data.oMf[hand].translation()[0]);
      },
      nq, sample_ns, samples, warmup_ns);
  Stats fk_joints = time_case(
      [&](std::size_t k) {
        pin::forwardKinematics(model, data, qs[k]);
        keep(data.oMi[7].translation()[0]);
      },
      nq, sample_ns, samples, warmup_ns);
  Stats fk_jacobian = time_case(
      [&](std::size_t k) {
        pin::computeFrameJacobian(model, data, qs[k], hand, pin::LOCAL_WORLD_ALIGNED, J);
        keep(J(0, 0));
      },
      nq, sample_ns, samples, warmup_ns);
  Stats joint_jacobians = time_case(
      [&](std::size_t k) {
        pin::computeJointJacobians(model, data, qs[k]);
        keep(data.J(0, 0));
      },
      nq, sample_ns, samples, warmup_ns);
  Stats joint_jacobians_hand = time_case(
      [&](std::size_t k) {
        pin::computeJointJacobians(model, data, qs[k]);
        pin::updateFramePlacement(model, data, hand);
        pin::getFrameJacobian(model, data, hand, pin::LOCAL_WORLD_ALIGNED, J);
        keep(J(0, 0));
      },
      nq, sample_ns, samples, warmup_ns);
  Stats crba = time_case(
      [&](std::size_t k) {
        pin::crba(model, data, qs[k]);
        keep(data.M(0, 0));
      },
      nq, sample_ns, samples, warmup_ns);

  // Values at every configuration, for the cross-checks in main.rs: the hand pose and
  // Jacobian, and M's diagonal.
  std::ostringstream values;
  values.precision(17);
  values << "[";
  for (std::size_t k = 0; k < nq; ++k) {
    pin::computeFrameJacobian(model, data, qs[k], hand, pin::LOCAL_WORLD_ALIGNED, J);
    pin::updateFramePlacement(model, data, hand);
    const Eigen::Vector3d p = data.oMf[hand].translation();
    pin::crba(model, data, qs[k]);
    values << (k ? "," : "") << "{\"hand_position\":[" << p[0] << "," << p[1] << "," << p[2] << "],\"jacobian\":[";
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 7; ++c) values << ((r || c) ? "," : "") << J(r, c);
    values << "],\"crba_diagonal\":[";
    for (int i = 0; i < 7; ++i) values << (i ? "," : "") << data.M(i, i);
    values << "]}";
  }
  values << "]";

  std::cout.precision(6);
  std::cout << std::fixed;
  std::cout << "{\"library\":\"pinocchio\",\"version\":\"" << PINOCCHIO_VERSION << "\",\"eigen\":\""
            << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION
            << "\",\"compiler\":\"g++ " << __VERSION__ << "\",\"nq\":" << model.nq
            << ",\"configurations\":" << nq << ",\"cases\":{";
  json_stats(std::cout, "fk", fk);
  std::cout << ",";
  json_stats(std::cout, "fk_joints", fk_joints);
  std::cout << ",";
  json_stats(std::cout, "fk_jacobian", fk_jacobian);
  std::cout << ",";
  json_stats(std::cout, "joint_jacobians", joint_jacobians);
  std::cout << ",";
  json_stats(std::cout, "joint_jacobians_hand", joint_jacobians_hand);
  std::cout << ",";
  json_stats(std::cout, "crba", crba);
  std::cout << "},\"values\":" << values.str() << "}\n";
  return 0;
}
