// The body of ftk::map_locations (ftk/region/map.hpp): reach, measure and classify each
// location, chunk by chunk on a pool of threads.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "ftk/error.hpp"
#include "ftk/kinematics/ik.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/local.hpp"
#include "ftk/measure/size.hpp"
#include "ftk/random.hpp"
#include "ftk/region/map.hpp"

namespace ftk::detail {

/// What a location hands on to the next one of its chunk: where it is and its solutions.
struct WarmStart {
  Eigen::Isometry3d location = Eigen::Isometry3d::Identity();
  std::vector<Eigen::VectorXd> solutions;  ///< empty: the next location starts cold
};

/// One thread's worker: reaches and measures one location at a time.
template <Task T, int N>
class LocationMapper {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;

  LocationMapper(const Model<N>& model, const Eigen::VectorXd& reference, const MapOptions& options)
      : model_(model),
        options_(options),
        limits_(model, options.size.limits),
        ik_(model),
        reference_(reference),
        optimal_(limits_.optimum(model.dof())) {}

  /// Location `i` of `region`, warm from `warm` where it is near enough; `warm` becomes this
  /// location's solutions when it is reachable.
  LocationResult measure(const Region& region, std::size_t i, WarmStart& warm) {
    LocationResult r;
    r.location = region.locations[i];
    const bool near = options_.warm_start && !warm.solutions.empty() &&
                      task_distance<T>(warm.location, r.location) <= options_.warm_distance;
    const Eigen::VectorXd* given =
        region.configurations.empty() ? nullptr : &region.configurations[i];
    JointVector q;
    r.warm = near;
    r.reachable = reach(r.location, given, near ? &warm.solutions : nullptr, q);
    if (!r.reachable) {
      r.measured = !stop_requested(options_.stop);
      r.size.optimal_size = optimal_;
      r.size.limits = options_.size.limits;
      r.size.redundancy = model_.dof() - TaskTraits<T>::m;
      return r;
    }
    SizeOptions size = options_.size;
    size.stop = options_.stop;
    if (near && model_.dof() - TaskTraits<T>::m == 1) {  // r ≥ 2 reuses them to reach x_d only
      size.manifolds.starts = warm.solutions;
      size.manifolds.ik_starts = std::min(size.manifolds.ik_starts, options_.warm_ik_starts);
    }
    r.size = measure_size<T, N>(model_, q, size);
    if (r.size.interrupted) return r;  // not measured whole
    r.measured = true;
    r.q = q;
    const double keep = 1 - options_.tolerance;
    r.fault_tolerant = r.size.size >= keep * r.size.optimal_size;
    r.joint_fault_tolerant.resize(model_.dof());
    for (int j = 0; j < model_.dof(); ++j)
      r.joint_fault_tolerant[j] = r.size.ranges[j] >= keep * limits_.width(j);
    warm.location = r.location;
    warm.solutions = std::move(r.size.traced.starts);
    if (warm.solutions.empty()) warm.solutions.emplace_back(q);  // r ≠ 1: nothing traced
    if (!size.manifolds.trace.record_samples) r.size.traced = TraceResult();
    return r;
  }

 private:
  /// Whether IK from the seeds reaches x_d (inside the limits when they apply), q the solution:
  /// the region's configuration for the location, the predecessor's solutions, the reference,
  /// then options.reach_starts seeded random configurations — the same ones at every location.
  bool reach(const Eigen::Isometry3d& x_d, const Eigen::VectorXd* given,
             const std::vector<Eigen::VectorXd>* warm, JointVector& q) {
    const auto solves = [&](const Eigen::VectorXd& seed) {
      q = seed;
      return ik_.solve(x_d, q).converged() && limits_.inside(q);
    };
    if (given != nullptr && solves(*given)) return true;
    if (warm != nullptr)
      for (const Eigen::VectorXd& s : *warm)
        if (solves(s)) return true;
    if (solves(reference_)) return true;
    Random rng(Random::derive(options_.seed, 0x4EAC));
    for (int k = 0; k < options_.reach_starts && !stop_requested(options_.stop); ++k)
      if (solves(limits_.random_configuration<N>(rng, model_.dof()))) return true;
    return false;
  }

  const Model<N>& model_;
  const MapOptions& options_;
  JointLimits limits_;
  IkSolver<T, N> ik_;
  Eigen::VectorXd reference_;
  double optimal_;
};

}  // namespace ftk::detail

namespace ftk {

template <Task T, int N>
MapResult map_locations(const Model<N>& model, const Eigen::VectorXd& reference,
                        const Region& region, const MapOptions& options) {
  const int n = model.dof();
  const std::size_t count = region.locations.size();
  if (reference.size() != n)
    throw InvalidArgument("map_locations: the reference has " + std::to_string(reference.size()) +
                          " angles for " + std::to_string(n) + " joints");
  if (!region.configurations.empty() && region.configurations.size() != count)
    throw InvalidArgument("map_locations: " + std::to_string(region.configurations.size()) +
                          " configurations for " + std::to_string(count) + " locations");
  for (std::size_t i = 0; i < count; ++i) {
    if (!region.locations[i].matrix().allFinite())
      throw InvalidArgument("map_locations: location " + std::to_string(i) + " is not finite");
    if (!region.configurations.empty() && region.configurations[i].size() != n)
      throw InvalidArgument("map_locations: configuration " + std::to_string(i) + " has " +
                            std::to_string(region.configurations[i].size()) + " angles for " +
                            std::to_string(n) + " joints");
  }
  MapResult out;
  out.task = T;
  out.dof = n;
  out.redundancy = n - TaskTraits<T>::m;
  out.optimal_size = JointLimits(model, options.size.limits).optimum(n);
  out.limits = options.size.limits;
  out.locations.resize(count);
  const std::size_t chunk = static_cast<std::size_t>(std::max(1, options.chunk));
  const std::size_t chunks = (count + chunk - 1) / chunk;
  Progress* const progress = options.progress;
  if (progress != nullptr) progress->total.store(static_cast<long>(count));
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    detail::LocationMapper<T, N> mapper(model, reference, options);
    for (std::size_t c = next++; c < chunks; c = next++) {
      detail::WarmStart warm;  // every chunk starts cold
      for (std::size_t i = c * chunk; i < std::min(count, (c + 1) * chunk); ++i) {
        if (stop_requested(options.stop)) return;
        out.locations[i] = mapper.measure(region, i, warm);
        if (progress == nullptr || !out.locations[i].measured) continue;
        progress->done.fetch_add(1, std::memory_order_relaxed);
        if (out.locations[i].reachable) progress->offer_best(out.locations[i].size.size);
      }
    }
  };
  const int threads = static_cast<int>(std::clamp<std::size_t>(
      static_cast<std::size_t>(std::max(1, options.threads)), 1, std::max<std::size_t>(1, chunks)));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (LocationResult& r : out.locations)
    if (!r.measured) {
      r = LocationResult();
      out.interrupted = true;
    }
  for (std::size_t i = 0; i < count; ++i) out.locations[i].location = region.locations[i];
  out.summary = summarize_region(out.locations, n, region, TaskTraits<T>::m);
  return out;
}

}  // namespace ftk
