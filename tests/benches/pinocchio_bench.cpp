// Pinocchio's rnea, crba, aba, nonLinearEffects, computeCoriolisMatrix and
// computeFrameJacobian behind the C interface of `lagrange bench --against`
// (cli/src/bench_against.rs), so that `lagrange bench` times them in its own process,
// each batch right after ours of the same algorithm. Built by compare_pinocchio.sh as a
// shared library with Pinocchio's algorithms compiled here from its headers (no template
// instantiation from the wheel's library).
//
// The model is a pinocchio::Model in Pinocchio's text serialization, written by
// compare_pinocchio.sh from pinocchio::urdf::buildModel (see there why). The states are
// drawn as `lagrange bench` draws its own (below), from the same seed but another
// generator.

#ifdef PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION
  #error "the algorithms must be compiled here, not called from libpinocchio_default"
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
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

// What `lagrange_bench_open` returns: the model, its data and the states.
struct Bench
{
  Model model;
  Data data;
  pinocchio::FrameIndex frame;
  States s;
  Data::Matrix6x J;
};

static std::string last_error;

extern "C" {

const char * lagrange_bench_name()
{
  return "Pinocchio " PINOCCHIO_VERSION;
}

void * lagrange_bench_open(const char * model_path, const char * frame_name, uint32_t states, uint64_t seed)
{
  try
  {
    Model model;
    model.loadFromText(model_path);
    if (!model.existFrame(frame_name))
    {
      last_error = std::string("no frame `") + frame_name + "`";
      return nullptr;
    }
    Bench * b = new Bench{model, Data(model), model.getFrameId(frame_name), draw(model, int(states), unsigned(seed)),
                          Data::Matrix6x::Zero(6, model.nv)};
    return b;
  }
  catch (const std::exception & e)
  {
    last_error = e.what();
    return nullptr;
  }
}

const char * lagrange_bench_error()
{
  return last_error.c_str();
}

uint32_t lagrange_bench_nv(void * bench)
{
  return uint32_t(static_cast<Bench *>(bench)->model.nv);
}

// [ns] per call of algorithm k (rnea, crba, aba, bias, coriolis, jacobian, crba_upper)
// in one batch of `rounds` passes over the states.
double lagrange_bench_batch_ns(void * bench, uint32_t k, uint32_t rounds)
{
  Bench & b = *static_cast<Bench *>(bench);
  const Model & model = b.model;
  Data & data = b.data;
  const States & s = b.s;
  const int n = int(s.q.size()), r = int(rounds);
  switch (k)
  {
  case 0: {
    auto call = [&](int i) { black_box(pinocchio::rnea(model, data, s.q[i], s.qd[i], s.qdd[i])[0]); };
    return batch_ns(r, n, call);
  }
  case 1: {
    // Pinocchio's crba fills the upper triangle; ours returns the full symmetric matrix,
    // so the fair figure copies the upper triangle into the lower one.
    auto call = [&](int i) {
      pinocchio::crba(model, data, s.q[i]);
      data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
      black_box(data.M(0, 0));
    };
    return batch_ns(r, n, call);
  }
  case 2: {
    auto call = [&](int i) { black_box(pinocchio::aba(model, data, s.q[i], s.qd[i], s.tau[i])[0]); };
    return batch_ns(r, n, call);
  }
  case 3: {
    auto call = [&](int i) { black_box(pinocchio::nonLinearEffects(model, data, s.q[i], s.qd[i])[0]); };
    return batch_ns(r, n, call);
  }
  case 4: {
    auto call = [&](int i) { black_box(pinocchio::computeCoriolisMatrix(model, data, s.q[i], s.qd[i])(0, 0)); };
    return batch_ns(r, n, call);
  }
  case 5: {
    // Linear velocity of the frame's origin over angular velocity, world axes: our
    // Expressed::World.
    auto call = [&](int i) {
      pinocchio::computeFrameJacobian(model, data, s.q[i], b.frame, pinocchio::LOCAL_WORLD_ALIGNED, b.J);
      black_box(b.J(0, 0));
    };
    return batch_ns(r, n, call);
  }
  case 6: {
    auto call = [&](int i) { black_box(pinocchio::crba(model, data, s.q[i])(0, 0)); };
    return batch_ns(r, n, call);
  }
  default:
    return std::nan("");
  }
}

void lagrange_bench_close(void * bench)
{
  delete static_cast<Bench *>(bench);
}
}
