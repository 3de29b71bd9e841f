// Times Pinocchio's rnea, crba, aba, nonLinearEffects, computeCoriolisMatrix and
// computeFrameJacobian the way `lagrange bench` times ours: median ns per call of
// BATCHES timed batches (after one untimed warm-up round), each ROUNDS passes over
// STATES random states within the joint limits, the algorithms' batches taken in turn. Built by compare_pinocchio.sh with
// Pinocchio's algorithms compiled here from its headers (no template instantiation
// from the wheel's library); prints one JSON object.
//
//   pinocchio_bench MODEL.txt FRAME STATES BATCHES ROUNDS SEED
//
// MODEL.txt is a pinocchio::Model in Pinocchio's text serialization, written by
// compare_pinocchio.sh from pinocchio::urdf::buildModel (see there why).

#ifdef PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION
  #error "the algorithms must be compiled here, not called from libpinocchio_default"
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "pinocchio/multibody.hpp"
#include "pinocchio/serialization.hpp"
#include "pinocchio/algorithm/aba.hpp"
#include "pinocchio/algorithm/crba.hpp"
#include "pinocchio/algorithm/frames.hpp"
#include "pinocchio/algorithm/joint-configuration.hpp"
#include "pinocchio/algorithm/rnea.hpp"

using pinocchio::Data;
using pinocchio::Model;
using Vector = Eigen::VectorXd;

// Keeps the compiler from dropping a result it could prove unused.
template<typename T>
inline void black_box(const T & value)
{
  asm volatile("" : : "g"(&value) : "memory");
}

struct States
{
  std::vector<Vector> q, qd, qdd, tau;
};

// As `lagrange bench`'s: each one-coordinate joint uniform within its limits ([-pi, pi]
// without finite ones), others the neutral pose moved by a uniform tangent in [-1, 1];
// qd, qdd and tau uniform in [-1, 1].
States draw(const Model & model, int count, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto uniform = [&](int n) {
    Vector v(n);
    for (int i = 0; i < n; ++i)
      v[i] = unit(rng);
    return v;
  };
  const Vector neutral = pinocchio::neutral(model);
  States states;
  for (int s = 0; s < count; ++s)
  {
    Vector tangent = Vector::Zero(model.nv);
    std::vector<std::pair<int, double>> scalar;
    for (pinocchio::JointIndex j = 1; j < (pinocchio::JointIndex)model.njoints; ++j)
    {
      const int iq = model.idx_qs[j], iv = model.idx_vs[j];
      if (model.nqs[j] == 1 && model.nvs[j] == 1)
      {
        double lo = model.lowerPositionLimit[iq], hi = model.upperPositionLimit[iq];
        if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
          lo = -M_PI, hi = M_PI;
        scalar.emplace_back(iq, std::uniform_real_distribution<double>(lo, hi)(rng));
      }
      else
        for (int c = 0; c < model.nvs[j]; ++c)
          tangent[iv + c] = unit(rng);
    }
    Vector q = pinocchio::integrate(model, neutral, tangent);
    for (auto [iq, value] : scalar)
      q[iq] = value;
    states.q.push_back(q);
    states.qd.push_back(uniform(model.nv));
    states.qdd.push_back(uniform(model.nv));
    states.tau.push_back(uniform(model.nv));
  }
  return states;
}

// [ns] time per call of call(i) in one batch of `rounds` passes over `n` states.
template<typename Call>
double batch_ns(int rounds, int n, Call & call)
{
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < rounds; ++r)
    for (int i = 0; i < n; ++i)
      call(i);
  const std::chrono::duration<double, std::nano> elapsed = std::chrono::steady_clock::now() - start;
  return elapsed.count() / (double(rounds) * n);
}

// The median of `times` (the upper one of an even count).
double median(std::vector<double> times)
{
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// [ns] per call of each of `calls`: the median over `batches` batches, the batches taken
// in turn (one of each, then the next of each, after one untimed round), as `lagrange
// bench` does, so that each figure samples the whole run.
template<typename... Calls>
std::vector<double> round_robin_medians(int batches, int rounds, int n, Calls &... calls)
{
  (batch_ns(rounds, n, calls), ...);
  std::vector<std::vector<double>> times(sizeof...(Calls));
  for (int b = 0; b < batches; ++b)
  {
    std::size_t k = 0;
    ((times[k++].push_back(batch_ns(rounds, n, calls))), ...);
  }
  std::vector<double> medians;
  for (const auto & t : times)
    medians.push_back(median(t));
  return medians;
}

int main(int argc, char ** argv)
{
  if (argc != 7)
  {
    std::fprintf(stderr, "usage: %s MODEL.txt FRAME STATES BATCHES ROUNDS SEED\n", argv[0]);
    return 2;
  }
  Model model;
  model.loadFromText(argv[1]);
  const std::string frame_name = argv[2];
  if (!model.existFrame(frame_name))
  {
    std::fprintf(stderr, "error: %s has no frame `%s`\n", argv[1], frame_name.c_str());
    return 1;
  }
  const pinocchio::FrameIndex frame = model.getFrameId(frame_name);
  const int n = std::atoi(argv[3]), batches = std::atoi(argv[4]), rounds = std::atoi(argv[5]);
  const States s = draw(model, n, unsigned(std::atoi(argv[6])));
  Data data(model);
  Data::Matrix6x J = Data::Matrix6x::Zero(6, model.nv);

  auto rnea_call = [&](int i) { black_box(pinocchio::rnea(model, data, s.q[i], s.qd[i], s.qdd[i])[0]); };
  // Pinocchio's crba fills the upper triangle; ours returns the full symmetric matrix,
  // so the fair figure copies the upper triangle into the lower one.
  auto crba_call = [&](int i) {
    pinocchio::crba(model, data, s.q[i]);
    data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
    black_box(data.M(0, 0));
  };
  auto crba_upper_call = [&](int i) { black_box(pinocchio::crba(model, data, s.q[i])(0, 0)); };
  auto aba_call = [&](int i) { black_box(pinocchio::aba(model, data, s.q[i], s.qd[i], s.tau[i])[0]); };
  auto bias_call = [&](int i) { black_box(pinocchio::nonLinearEffects(model, data, s.q[i], s.qd[i])[0]); };
  auto coriolis_call = [&](int i) {
    black_box(pinocchio::computeCoriolisMatrix(model, data, s.q[i], s.qd[i])(0, 0));
  };
  // Linear velocity of the frame's origin over angular velocity, world axes: our
  // Expressed::World.
  auto jacobian_call = [&](int i) {
    pinocchio::computeFrameJacobian(model, data, s.q[i], frame, pinocchio::LOCAL_WORLD_ALIGNED, J);
    black_box(J(0, 0));
  };
  const std::vector<double> t = round_robin_medians(
    batches, rounds, n, rnea_call, crba_call, crba_upper_call, aba_call, bias_call, coriolis_call, jacobian_call);
  const double rnea = t[0], crba = t[1], crba_upper = t[2], aba = t[3], bias = t[4], coriolis = t[5],
               jacobian = t[6];
  std::printf(
    "{\"nq\": %d, \"nv\": %d, \"frame\": \"%s\", \"states\": %d, \"batches\": %d, \"rounds\": %d, "
    "\"rnea_ns\": %.1f, \"crba_ns\": %.1f, \"crba_upper_ns\": %.1f, \"aba_ns\": %.1f, \"bias_ns\": %.1f, "
    "\"coriolis_ns\": %.1f, \"jacobian_ns\": %.1f}\n",
    model.nq, model.nv, frame_name.c_str(), n, batches, rounds, rnea, crba, crba_upper, aba, bias, coriolis,
    jacobian);
  return 0;
}
