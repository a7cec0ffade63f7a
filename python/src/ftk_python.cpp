// _ftk: the compiled core of the Python package `ftk` (python/src/ftk/__init__.py re-exports
// it). It binds the run-time facades — ftk::analyze and ftk::find_singularity
// (ftk/analyze.hpp), ftk::design::run (ftk/design/run.hpp) — and the DH table they take, with
// numpy arrays in and out (radians and metres, as in memory; degrees only where a name says
// `_deg`). The measure itself is not compiled here: the module links ftk::precompiled and sees
// its explicit instantiation declarations (FTK_PRECOMPILED).
//
// Long calls release the GIL and run on a worker thread while the calling thread waits in
// slices of kSignalPoll and calls PyErr_CheckSignals between them, so that Ctrl-C sets the
// library's StopFlag and the call raises KeyboardInterrupt within a fraction of a second.
#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "ftk/analyze.hpp"
#include "ftk/design/run.hpp"
#include "ftk/error.hpp"
#include "ftk/io/atomic_file.hpp"
#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/region/locations.hpp"
#include "ftk/region/map.hpp"
#include "ftk/version.hpp"
#ifdef FTK_PYTHON_HAVE_URDF
#include "ftk/urdf/urdf.hpp"
#endif
#ifdef FTK_PYTHON_HAVE_NLOPT
#include "ftk/design/nlopt/run.hpp"
#endif

namespace nb = nanobind;
using namespace nb::literals;

/// An argument taken as any array-like (list, tuple, numpy array) and converted by numpy
/// (vector_arg, transform_arg); its name in the signatures and stubs is numpy's.
struct ArrayLike {
  nb::handle value;
};

namespace nanobind::detail {
template <>
struct type_caster<ArrayLike> {
  NB_TYPE_CASTER(ArrayLike, const_name("numpy.typing.ArrayLike"))
  template <typename Flags>
  bool from_python(handle src, Flags, cleanup_list*) noexcept {
    value.value = src;
    return !src.is_none();
  }
  static handle from_cpp(const ArrayLike& v, rv_policy, cleanup_list*) noexcept {
    return v.value.inc_ref();
  }
};
}  // namespace nanobind::detail

namespace {

using Matrix4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
using MatrixR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// ---- errors -------------------------------------------------------------------------------

PyObject* g_parse_error = nullptr;       // ftk.ParseError(ValueError)
PyObject* g_invalid_argument = nullptr;  // ftk.InvalidArgument(ValueError)

void translate_exception(const std::exception_ptr& p, void*) {
  try {
    std::rethrow_exception(p);
  } catch (const ftk::ParseError& e) {
    nb::object error = nb::borrow(g_parse_error)(e.what());
    error.attr("file") = e.file();
    error.attr("line") = e.line();
    error.attr("column") = e.column();
    error.attr("reason") = e.reason();
    PyErr_SetObject(g_parse_error, error.ptr());
  } catch (const ftk::InvalidArgument& e) {
    PyErr_SetString(g_invalid_argument, e.what());
  }
}

[[noreturn]] void invalid(const std::string& message) { throw ftk::InvalidArgument(message); }

// ---- interruptible calls -----------------------------------------------------------------

constexpr auto kSignalPoll = std::chrono::milliseconds(20);

/// f(stop) on a worker thread with the GIL released; the calling thread checks for signals
/// every kSignalPoll. A signal handler that raises (Ctrl-C: KeyboardInterrupt) sets the flag,
/// waits for f to return, and the exception propagates; f's own exceptions are rethrown here.
template <typename F>
auto interruptible(F&& f) {
  using Result = decltype(f(ftk::StopFlag{}));
  std::atomic<bool> stop{false};
  std::optional<Result> result;
  std::exception_ptr error;
  std::mutex lock;
  std::condition_variable finished;
  bool done = false;
  std::thread worker([&] {
    try {
      result.emplace(f(&stop));
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard<std::mutex> guard(lock);
    done = true;
    finished.notify_all();
  });
  const auto wait_slice = [&] {
    nb::gil_scoped_release release;
    std::unique_lock<std::mutex> guard(lock);
    return finished.wait_for(guard, kSignalPoll, [&] { return done; });
  };
  bool raised = false;
  while (!wait_slice()) {
    if (PyErr_CheckSignals() != 0) {
      raised = true;
      stop.store(true);
      break;
    }
  }
  {
    nb::gil_scoped_release release;
    worker.join();
  }
  if (raised) throw nb::python_error();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

// ---- arguments ----------------------------------------------------------------------------

using OptionalArray = std::optional<ArrayLike>;

nb::object numpy() { return nb::module_::import_("numpy"); }

/// A 1-D float64 vector from any array-like (list, tuple, numpy array).
Eigen::VectorXd vector_arg(nb::handle value, const char* name) {
  nb::object a = numpy().attr("asarray")(value, "dtype"_a = "float64");
  if (nb::cast<int>(a.attr("ndim")) != 1)
    invalid(std::string(name) + " must be a 1-D sequence of numbers, got an array of shape " +
            nb::cast<std::string>(nb::repr(a.attr("shape"))));
  return nb::cast<Eigen::VectorXd>(numpy().attr("ascontiguousarray")(a));
}

/// A 4x4 homogeneous transform from an array-like, checked to be a rigid motion.
Eigen::Isometry3d transform_arg(nb::handle value, const char* name) {
  nb::object a = numpy().attr("asarray")(value, "dtype"_a = "float64");
  if (nb::cast<std::string>(nb::repr(a.attr("shape"))) != "(4, 4)")
    invalid(std::string(name) + " must be a 4x4 homogeneous transform, got shape " +
            nb::cast<std::string>(nb::repr(a.attr("shape"))));
  const Matrix4 m = nb::cast<MatrixR>(numpy().attr("ascontiguousarray")(a));
  if (!m.allFinite()) invalid(std::string(name) + " has a non-finite entry");
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  if (!(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-9) || R.determinant() < 0 ||
      !m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 0) ||
      m.row(3).head<3>().cwiseAbs().maxCoeff() != 0)
    invalid(std::string(name) +
            " must be a rigid transform: an orthonormal rotation (det +1) and last row 0 0 0 1");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = m.topRightCorner<3, 1>();
  return T;
}

std::optional<ftk::Task> task_arg(const std::optional<std::string>& name) {
  if (!name) return std::nullopt;
  const std::optional<ftk::Task> t = ftk::parse_task(*name);
  if (!t) invalid("unknown task '" + *name + "' (expected position, pose, orientation or planar)");
  return t;
}

std::optional<ftk::Convention> convention_arg(const std::optional<std::string>& name) {
  if (!name) return std::nullopt;
  if (*name == "standard") return ftk::Convention::standard;
  if (*name == "modified") return ftk::Convention::modified;
  invalid("unknown convention '" + *name + "' (expected standard or modified)");
}

/// q, or the table's configuration when q is None; checked against the joint count.
Eigen::VectorXd configuration_arg(const ftk::DhTable& table, const OptionalArray& q) {
  if (!q) return table.configuration();
  Eigen::VectorXd v = vector_arg(q->value, "q");
  if (v.size() != table.dof())
    invalid("q has " + std::to_string(v.size()) + " angles for " + std::to_string(table.dof()) +
            " joints");
  if (!v.allFinite()) invalid("q has a non-finite angle");
  return v;
}

// ---- conversions out ----------------------------------------------------------------------

Matrix4 matrix_of(const Eigen::Isometry3d& T) { return T.matrix(); }

/// The arcs of a set as (lo, hi) pairs [rad], lo in [−π, π), hi − lo the arc's length; the two
/// pieces ArcSet keeps of an arc through ±π are joined into one arc with hi > π. Arcs of
/// rounding-error length (≤ 1e-9 rad, the measures' "single angle") are left out.
std::vector<std::pair<double, double>> arcs_of(const ftk::ArcSet& set) {
  std::vector<std::pair<double, double>> arcs;
  if (set.is_full()) return {{-ftk::kPi, ftk::kPi}};
  for (const auto& arc : set.arcs())
    if (arc.second - arc.first > 1e-9) arcs.push_back(arc);
  if (arcs.size() >= 2 && arcs.front().first == -ftk::kPi && arcs.back().second == ftk::kPi) {
    arcs.back().second = arcs.front().second + ftk::kTwoPi;
    arcs.erase(arcs.begin());
  }
  return arcs;
}

std::optional<double> finite_or_none(double x) {
  return std::isfinite(x) ? std::optional(x) : std::nullopt;
}

// ---- Robot ---------------------------------------------------------------------------------

ftk::DhTable checked(ftk::DhTable table) {
  const ftk::Model<> model(table);  // validates: at least one joint, finite values, limits
  static_cast<void>(model);
  return table;
}

ftk::DhTable from_table(const ArrayLike& alpha_deg, const ArrayLike& a, const ArrayLike& d,
                        const OptionalArray& theta_deg, const OptionalArray& offset_deg,
                        const OptionalArray& min_deg, const OptionalArray& max_deg,
                        const std::optional<std::string>& task, const std::string& convention,
                        const OptionalArray& base, const OptionalArray& tool) {
  const Eigen::VectorXd alpha = vector_arg(alpha_deg.value, "alpha_deg");
  const auto column = [&](const OptionalArray& v, const char* name, double fill) {
    if (!v) return Eigen::VectorXd::Constant(alpha.size(), fill).eval();
    Eigen::VectorXd c = vector_arg(v->value, name);
    if (c.size() != alpha.size())
      invalid(std::string(name) + " has " + std::to_string(c.size()) + " entries, alpha_deg " +
              std::to_string(alpha.size()));
    return c;
  };
  if (alpha.size() == 0) invalid("a robot needs at least one joint (alpha_deg is empty)");
  if (alpha.size() > ftk::kMaxJoints)
    invalid("ftk models at most " + std::to_string(ftk::kMaxJoints) + " joints");
  if (min_deg.has_value() != max_deg.has_value())
    invalid("min_deg and max_deg must be given together");
  const Eigen::VectorXd av = column(a, "a", 0), dv = column(d, "d", 0);  // never None
  const Eigen::VectorXd theta = column(theta_deg, "theta_deg", 0);
  const Eigen::VectorXd offset = column(offset_deg, "offset_deg", 0);
  const Eigen::VectorXd lo = column(min_deg, "min_deg", -ftk::kInf);
  const Eigen::VectorXd hi = column(max_deg, "max_deg", ftk::kInf);
  ftk::DhTable table;
  table.task = task_arg(task);
  table.convention = *convention_arg(convention);
  if (base) table.base = transform_arg(base->value, "base");
  if (tool) table.tool = transform_arg(tool->value, "tool");
  for (Eigen::Index i = 0; i < alpha.size(); ++i) {
    const std::string joint = "joint " + std::to_string(i + 1);
    for (double x : {alpha[i], av[i], dv[i], theta[i], offset[i]})
      if (!std::isfinite(x)) invalid(joint + " has a non-finite DH value");
    if (std::abs(av[i]) > ftk::kMaxLength || std::abs(dv[i]) > ftk::kMaxLength)
      invalid(joint + ": |a| and |d| must be at most 1e6 m");
    // A limit of NaN or ±inf leaves that side unlimited; a joint gives both or neither.
    const bool has_lo = std::isfinite(lo[i]), has_hi = std::isfinite(hi[i]);
    if (has_lo != has_hi) invalid(joint + " has one finite limit; give both or neither");
    if (has_lo && lo[i] > hi[i]) invalid(joint + ": min_deg is greater than max_deg");
    ftk::DhRow row;
    row.alpha = ftk::deg_to_rad(alpha[i]);
    row.a = av[i];
    row.d = dv[i];
    row.theta = ftk::deg_to_rad(theta[i]);
    row.offset = ftk::deg_to_rad(offset[i]);
    row.lower = has_lo ? ftk::deg_to_rad(lo[i]) : -ftk::kInf;
    row.upper = has_hi ? ftk::deg_to_rad(hi[i]) : ftk::kInf;
    table.rows.push_back(row);
  }
  return checked(std::move(table));
}

template <typename Get>
Eigen::VectorXd row_column(const ftk::DhTable& t, Get get) {
  Eigen::VectorXd v(t.dof());
  for (int i = 0; i < t.dof(); ++i) v[i] = get(t.rows[i]);
  return v;
}

/// Kinematics at q: the frames, axes and Jacobian (Data of the dynamic model).
struct Kinematics {
  explicit Kinematics(const ftk::DhTable& table, const Eigen::VectorXd& q)
      : model(table), data(model) {
    ftk::compute_kinematics(model, data, q);
  }
  ftk::Model<> model;
  ftk::Data<> data;
};

nb::ndarray<nb::numpy, double> frames_of(const ftk::DhTable& table, const Eigen::VectorXd& q) {
  const Kinematics k(table, q);
  const std::size_t n = k.data.frames.size();
  auto* buffer = new double[n * 16];
  for (std::size_t f = 0; f < n; ++f) {
    const Matrix4 m = k.data.frames[f].matrix();
    std::copy(m.data(), m.data() + 16, buffer + 16 * f);
  }
  nb::capsule owner(buffer, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  return nb::ndarray<nb::numpy, double>(buffer, {n, 4, 4}, owner);
}

std::string robot_repr(const ftk::DhTable& t) {
  std::string s = "Robot(dof=" + std::to_string(t.dof());
  if (t.task) s += ", task='" + std::string(ftk::to_string(*t.task)) + "'";
  if (t.convention != ftk::Convention::standard) s += ", convention='modified'";
  return s + ")";
}

// ---- measure -------------------------------------------------------------------------------

struct MeasureArgs {
  std::optional<std::string> task;
  bool limits = false;
  int ik_starts = 32;
  std::uint64_t seed = 1;
  double locked_step_deg = 1.0;
  double cond_threshold = 10;
  bool verify_locked = false;
  int find_max = 0;
  bool kinematics_only = false;
  bool record = false;
};

ftk::AnalyzeOptions analyze_options(const MeasureArgs& a) {
  if (a.ik_starts < 0) invalid("ik_starts must be >= 0");
  if (!(a.locked_step_deg >= 0.01 && a.locked_step_deg <= 45))
    invalid("locked_step_deg must lie in [0.01, 45]");
  if (!(a.cond_threshold > 0)) invalid("cond_threshold must be positive");
  if (a.find_max < 0) invalid("find_max must be >= 0 (0: measure at q)");
  ftk::AnalyzeOptions o;  // as ftk_analyze's Cli::options
  o.task = task_arg(a.task);
  o.measure = !a.kinematics_only;
  o.seed = a.seed;
  o.find_max = a.find_max;
  o.size.verify_locked = a.verify_locked;
  o.size.limits = a.limits;
  o.size.manifolds.ik_starts = a.ik_starts;
  o.size.manifolds.seed = a.seed;
  o.size.manifolds.trace.cond_threshold = a.cond_threshold;
  o.size.manifolds.trace.record_samples = a.record;
  o.size.locked.step = ftk::deg_to_rad(a.locked_step_deg);
  o.size.locked.seed = a.seed;
  o.size.eq7.seed = a.seed;
  return o;
}

ftk::AnalyzeResult run_analyze(const ftk::DhTable& table, const OptionalArray& q,
                               const MeasureArgs& args) {
  const Eigen::VectorXd qv = configuration_arg(table, q);
  ftk::AnalyzeOptions options = analyze_options(args);
  return interruptible([&](ftk::StopFlag stop) {
    options.stop = stop;
    return ftk::analyze(table, qv, options);
  });
}

// The traced samples and the visited configurations as arrays (ftk_analyze --trace's rows).
struct Trace {
  ftk::AnalyzeResult report;
  MatrixR theta;
  Eigen::VectorXi manifold, branch, joint;
  Eigen::VectorXd s, cond;
  std::vector<std::string> source;
};

Trace make_trace(ftk::AnalyzeResult report) {
  Trace t;
  const int n = report.dof;
  const ftk::SizeResult* size = report.size ? &*report.size : nullptr;
  const std::size_t k = size == nullptr
                            ? 0
                            : size->traced.samples.size() + size->visited_locked.samples.size() +
                                  size->visited_eq7.samples.size();
  t.theta.resize(static_cast<Eigen::Index>(k), n);
  t.manifold = Eigen::VectorXi::Zero(static_cast<Eigen::Index>(k));
  t.branch = t.manifold;
  t.joint = t.manifold;
  t.s = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(k), std::nan(""));
  t.cond = t.s;
  Eigen::Index r = 0;
  const auto angles = [&](const Eigen::VectorXd& theta) {
    for (int i = 0; i < n; ++i) t.theta(r, i) = ftk::wrap_angle(theta[i]);
  };
  if (size != nullptr) {
    for (const ftk::TraceSample& x : size->traced.samples) {
      angles(x.theta);
      t.manifold[r] = x.manifold + 1;
      t.branch[r] = x.branch + 1;
      t.s[r] = x.s;
      t.cond[r] = x.cond;
      t.source.emplace_back("traced");
      ++r;
    }
    const auto visits = [&](const ftk::Visits& v, const char* source) {
      for (const ftk::Visit& x : v.samples) {
        angles(x.theta);
        t.cond[r] = x.cond;
        t.joint[r] = x.joint + 1;
        t.source.emplace_back(source);
        ++r;
      }
    };
    visits(size->visited_locked, "locked");
    visits(size->visited_eq7, "eq7");
  }
  t.report = std::move(report);
  return t;
}

// ---- design --------------------------------------------------------------------------------

/// A design run's history as arrays (DesignResult::history): one entry per evaluation.
struct History {
  Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1> evaluation;
  Eigen::VectorXd value, best;  ///< NaN: no figure (no singularity reached; no best yet)
  std::vector<bool> improved;   ///< the evaluation became the best

  explicit History(const std::vector<ftk::design::HistoryEntry>& h) {
    const auto k = static_cast<Eigen::Index>(h.size());
    evaluation.resize(k);
    value.resize(k);
    best.resize(k);
    improved.resize(h.size());
    for (Eigen::Index i = 0; i < k; ++i) {
      const ftk::design::HistoryEntry& e = h[static_cast<std::size_t>(i)];
      evaluation[i] = e.evaluation;
      value[i] = e.value.value_or(std::nan(""));
      best[i] = e.best.value_or(std::nan(""));
      const bool had = i > 0 && h[static_cast<std::size_t>(i - 1)].best.has_value();
      improved[static_cast<std::size_t>(i)] =
          e.best && (!had || *e.best > *h[static_cast<std::size_t>(i - 1)].best);
    }
  }
  History() = default;
};

struct Design {
  ftk::design::BatchDesign batch;
  std::string backend;
  ftk::AnalyzeResult report;  // kinematics at the design's configuration, and its size
  History history;
};

std::string default_backend(const ftk::DhTable& table, const std::optional<ftk::Task>& task) {
#ifdef FTK_PYTHON_HAVE_NLOPT
  const int r = table.dof() - ftk::task_dim(ftk::detail::resolve_task(table, task));
  if (r >= 2) return "nlopt:neldermead";  // as ftk_design (README, "Benchmarks")
#else
  static_cast<void>(table);
  static_cast<void>(task);
#endif
  return "coordinate";
}

ftk::design::DesignBackend backend_of(const std::string& name) {
  if (name == "coordinate") return ftk::design::coordinate_backend();
#ifdef FTK_PYTHON_HAVE_NLOPT
  if (name.rfind("nlopt:", 0) == 0)
    return ftk::design::make_backend(ftk::design::parse_backend(name));
  invalid("unknown backend '" + name +
          "' (expected auto, coordinate or nlopt:bobyqa|cobyla|neldermead|sbplx|direct|crs2)");
#else
  if (name.rfind("nlopt:", 0) == 0)
    invalid("backend '" + name +
            "': this ftk package was built without NLopt (FTK_PYTHON_WITH_NLOPT=ON)");
  invalid("unknown backend '" + name + "' (expected auto or coordinate)");
#endif
}

std::vector<Design> run_design(const ftk::DhTable& baseline, const std::optional<std::string>& task,
                               int restarts, std::optional<int> restart, std::uint64_t seed,
                               int threads, long max_evaluations, int max_sweeps, double time_limit,
                               double tolerance, double beta, double max_length,
                               const std::vector<std::string>& free,
                               const std::vector<std::string>& fix, const std::string& measure,
                               int ik_starts, double snap, bool limits, std::string backend,
                               bool pattern_move) {
  if (restarts < 1) invalid("restarts must be >= 1");
  if (restart && (*restart < 1 || *restart > restarts)) invalid("restart must lie in 1..restarts");
  if (threads < 1) invalid("threads must be >= 1");
  if (max_evaluations < 1 || max_sweeps < 1) invalid("max_evaluations and max_sweeps must be >= 1");
  if (!(time_limit >= 0)) invalid("time_limit must be >= 0 (0: none)");
  if (!(tolerance >= 0 && tolerance <= 0.5)) invalid("tolerance must lie in [0, 0.5]");
  if (!(beta >= 1e-6 && beta <= 10)) invalid("beta must lie in [1e-6, 10]");
  if (ik_starts < 0) invalid("ik_starts must be >= 0");
  if (!(snap >= 0)) invalid("snap must be >= 0 (0: full precision)");
  ftk::design::RunOptions r;  // as ftk_design's Cli::run_options
  r.task = task_arg(task);
  ftk::design::DesignSpace space(baseline.dof(), max_length);
  bool a = false, d = false, alpha = false;
  for (const std::string& k : free) {
    if (k == "a")
      a = true;
    else if (k == "d")
      d = true;
    else if (k == "alpha")
      alpha = true;
    else
      invalid("free: unknown kind '" + k + "' (expected a, d or alpha)");
  }
  space.set_free_kinds(a, d, alpha);
  for (const std::string& f : fix) space.fix(f);
  if (space.free_count() == 0) invalid("free/fix leave no parameter to change");
  r.space = space;
  ftk::design::DesignOptions& o = r.design;
  o.seed = seed;
  o.time_limit = time_limit;
  o.max_evaluations = max_evaluations;
  o.max_sweeps = max_sweeps;
  o.tolerance = tolerance;
  o.beta_initial = beta;
  o.snap = snap;
  o.pattern_move = pattern_move;
  if (measure == "eq7")
    o.measure.method = ftk::SizeMethod::eq7;
  else if (measure == "locked")
    o.measure.method = ftk::SizeMethod::locked;
  else if (measure == "union")
    o.measure.method = ftk::SizeMethod::standard;
  else
    invalid("measure: unknown '" + measure + "' (expected eq7, locked or union)");
  o.measure.manifolds.ik_starts = ik_starts;
  o.measure.manifolds.seed = seed;
  o.measure.limits = limits;
  r.batch.restarts = restart ? 1 : restarts;
  r.batch.first = restart ? *restart - 1 : 0;
  r.batch.threads = threads;
  if (backend == "auto") backend = default_backend(baseline, r.task);
  r.backend = backend_of(backend);
  std::vector<ftk::design::BatchDesign> designs = interruptible([&](ftk::StopFlag stop) {
    r.design.stop = stop;
    return ftk::design::run(baseline, r);
  });
  std::vector<Design> out;
  for (ftk::design::BatchDesign& b : designs) {
    Design x;
    x.backend = backend;
    const ftk::DhTable& t = b.result.table;
    if (t.dof() == baseline.dof()) {
      ftk::AnalyzeOptions kin;
      kin.task = t.task;
      kin.measure = false;
      x.report = ftk::analyze(t, t.configuration(), kin);
      if (b.result.measured) x.report.size = b.result.report;
    }
    x.history = History(b.result.history);
    x.batch = std::move(b);
    out.push_back(std::move(x));
  }
  return out;
}

// ---- map -----------------------------------------------------------------------------------

/// map()'s result: MapResult with its locations as arrays (ftk_map's rows) and the grid the
/// region was laid on, if any.
struct Map {
  ftk::MapResult result;
  double tolerance = 0;
  std::string region;  ///< how ftk_map's summary names it
  std::optional<std::vector<std::tuple<double, double, int>>> grid;  ///< (lo, hi, count) per axis
  MatrixR positions, quaternions, ranges, q;
  Eigen::VectorXd size, fraction, min_cond;
  Eigen::VectorXi manifolds;
  std::vector<bool> reachable, fault_tolerant, complete, warm;
  std::vector<std::vector<bool>> joint_fault_tolerant;
};

/// The unit quaternion (w, x, y, z) of R with qw >= 0 (at qw = 0 the first non-zero entry
/// positive), as ftk_map writes it (apps/cli.hpp, canonical_quaternion).
Eigen::Vector4d canonical_quaternion(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  Eigen::Vector4d c(q.w(), q.x(), q.y(), q.z());
  for (int k = 0; k < 4; ++k) {
    if (c[k] == 0) continue;
    if (c[k] < 0) c = -c;
    break;
  }
  return c;
}

Map make_map(ftk::MapResult result, double tolerance) {
  Map m;
  const auto k = static_cast<Eigen::Index>(result.locations.size());
  const int n = result.dof;
  const double nan = std::nan("");
  m.positions.resize(k, 3);
  m.quaternions.resize(k, 4);
  m.ranges = MatrixR::Constant(k, n, nan);
  m.q = MatrixR::Constant(k, n, nan);
  m.size = Eigen::VectorXd::Constant(k, nan);
  m.fraction = m.size;
  m.min_cond = m.size;
  m.manifolds = Eigen::VectorXi::Zero(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const ftk::LocationResult& r = result.locations[static_cast<std::size_t>(i)];
    m.positions.row(i) = r.location.translation().transpose();
    m.quaternions.row(i) = canonical_quaternion(r.location.linear()).transpose();
    m.reachable.push_back(r.reachable);
    m.fault_tolerant.push_back(r.fault_tolerant);
    m.warm.push_back(r.warm);
    m.complete.push_back(!r.reachable || r.size.complete);
    std::vector<bool> joints(static_cast<std::size_t>(n), false);
    if (r.reachable) {
      m.size[i] = r.size.size;
      m.fraction[i] = r.fraction();
      m.min_cond[i] = r.size.min_cond;  // inf where no point was regular: made NaN below
      if (!std::isfinite(m.min_cond[i])) m.min_cond[i] = nan;
      m.manifolds[i] = r.size.manifolds;
      for (int j = 0; j < n; ++j) {
        m.ranges(i, j) = r.size.ranges[j];
        m.q(i, j) = r.q[j];
        joints[static_cast<std::size_t>(j)] = r.joint_fault_tolerant[static_cast<std::size_t>(j)];
      }
    }
    m.joint_fault_tolerant.push_back(std::move(joints));
  }
  m.tolerance = tolerance;
  m.result = std::move(result);
  return m;
}

/// A numpy bool array of flags, shape (k,) or (k, n).
nb::object bool_array(const std::vector<bool>& flags) {
  return numpy().attr("array")(std::vector<int>(flags.begin(), flags.end()), "dtype"_a = "bool");
}
nb::object bool_matrix(const std::vector<std::vector<bool>>& rows, int n) {
  std::vector<int> flat;
  for (const std::vector<bool>& r : rows) flat.insert(flat.end(), r.begin(), r.end());
  return numpy()
      .attr("array")(flat, "dtype"_a = "bool")
      .attr("reshape")(static_cast<int>(rows.size()), n);
}

/// The grid of map(grid=...): ftk_map's text X0:X1:NX,Y0:Y1:NY[,Z0:Z1:NZ], or a sequence of
/// (lo, hi, count) per axis, which is written as that text (round-trip precision) and parsed
/// the same way, so that both are checked alike.
ftk::Grid grid_arg(nb::handle grid) {
  std::string text;
  if (nb::isinstance<nb::str>(grid)) {
    text = nb::cast<std::string>(grid);
  } else {
    for (nb::handle axis : grid) {
      if (nb::len(axis) != 3) invalid("grid: each axis is (lo, hi, count)");
      const double lo = nb::cast<double>(axis[0]), hi = nb::cast<double>(axis[1]);
      const int count = nb::cast<int>(axis[2]);
      text += (text.empty() ? "" : ",") + ftk::io::format_double(lo) + ":" +
              ftk::io::format_double(hi) + ":" + std::to_string(count);
    }
  }
  try {
    return ftk::parse_grid(text);
  } catch (const ftk::InvalidArgument& e) {
    invalid(std::string("grid: ") + e.what());
  }
}

/// The locations of map(locations=...): a path to a locations CSV (as ftk_map --locations), or
/// an array of rows x, y, z [m] or x, y, z, qw, qx, qy, qz, written as that CSV and parsed
/// (ParseError lines are the rows, 1-based).
ftk::Region locations_arg(nb::handle locations, const Eigen::Matrix3d& R) {
  if (nb::isinstance<nb::str>(locations) ||
      nb::hasattr(locations, "__fspath__"))  // str or os.PathLike
    return ftk::read_locations_csv(
        nb::cast<std::string>(nb::str(nb::module_::import_("os").attr("fspath")(locations))), R);
  nb::object a = numpy().attr("asarray")(locations, "dtype"_a = "float64");
  const int ndim = nb::cast<int>(a.attr("ndim"));
  if (ndim != 2)
    invalid("locations must be a file or an array of shape (k, 3) or (k, 7), got ndim " +
            std::to_string(ndim));
  const MatrixR rows = nb::cast<MatrixR>(numpy().attr("ascontiguousarray")(a));
  if (rows.cols() != 3 && rows.cols() != 7)
    invalid("locations must have 3 (x, y, z) or 7 (x, y, z, qw, qx, qy, qz) columns, got " +
            std::to_string(rows.cols()));
  std::string text;
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    for (Eigen::Index c = 0; c < rows.cols(); ++c)
      text += (c ? "," : "") +
              (std::isfinite(rows(i, c)) ? ftk::io::format_double(rows(i, c)) : std::string("nan"));
    text += "\n";
  }
  return ftk::parse_locations_csv(text, "<locations>", R);
}

Map run_map(const ftk::DhTable& table, const OptionalArray& q, nb::handle grid,
            nb::handle locations, std::optional<int> around, double radius, double angle_deg,
            std::optional<int> sample, const OptionalArray& orientation_deg,
            const std::optional<std::string>& task, bool limits, double tolerance, int ik_starts,
            int warm_starts, bool warm, std::uint64_t seed, int threads) {
  const int given =
      !grid.is_none() + !locations.is_none() + around.has_value() + sample.has_value();
  if (given != 1) invalid("map needs exactly one of grid, locations, around, sample");
  if (!(tolerance >= 0 && tolerance <= 0.5)) invalid("tolerance must lie in [0, 0.5]");
  if (ik_starts < 0 || warm_starts < 0) invalid("ik_starts and warm_starts must be >= 0");
  if (threads < 1) invalid("threads must be >= 1");
  if (!(radius >= 0) || !std::isfinite(radius)) invalid("radius must be finite and >= 0");
  if (!(angle_deg >= 0 && angle_deg <= 180)) invalid("angle_deg must lie in [0, 180]");
  if (around && (*around < 1 || *around > ftk::kMaxLocations))
    invalid("around must lie in 1..1000000");
  if (sample && (*sample < 1 || *sample > ftk::kMaxLocations))
    invalid("sample must lie in 1..1000000");
  if (!around && (radius != 0 || angle_deg != 0)) invalid("radius and angle_deg go with around");
  const Eigen::VectorXd reference = configuration_arg(table, q);
  const ftk::Task t = ftk::detail::resolve_task(table, task_arg(task));
  // As ftk_map's Cli::region and Cli::options.
  const Eigen::Isometry3d at = ftk::tool_location(table, reference);
  Eigen::Matrix3d R = at.linear();
  if (orientation_deg) {
    const Eigen::VectorXd rpy = vector_arg(orientation_deg->value, "orientation_deg");
    if (rpy.size() != 3 || !rpy.allFinite())
      invalid("orientation_deg takes 3 finite angles (roll, pitch, yaw)");
    R = ftk::xyz_rpy(0, 0, 0, ftk::deg_to_rad(rpy[0]), ftk::deg_to_rad(rpy[1]),
                     ftk::deg_to_rad(rpy[2]))
            .linear();
  }
  Map out;
  ftk::Region region;
  if (!grid.is_none()) {
    const ftk::Grid g = grid_arg(grid);
    try {
      region = ftk::grid_locations(g, t, R);
    } catch (const ftk::InvalidArgument& e) {
      invalid(std::string("grid: ") + e.what());
    }
    std::vector<std::tuple<double, double, int>> axes;
    for (const ftk::GridAxis& a : g.axes) axes.emplace_back(a.lo, a.hi, a.count);
    out.grid = std::move(axes);
    out.region = "grid (" + std::to_string(g.count()) + " locations)";
  } else if (!locations.is_none()) {
    region = locations_arg(locations, R);
    out.region = std::to_string(region.size()) + " locations";
  } else if (sample) {
    region = ftk::sample_locations(table, *sample, seed, limits);
    out.region = "the tool locations of " + std::to_string(*sample) + " random configurations";
  } else {
    region = ftk::around_locations(at, t, *around, radius, ftk::deg_to_rad(angle_deg), seed);
    out.region = std::to_string(*around) + " locations around the reference location";
  }
  ftk::MapOptions o;
  o.task = t;
  o.reference = reference;
  o.tolerance = tolerance;
  o.seed = seed;
  o.threads = threads;
  o.warm_start = warm;
  o.warm_ik_starts = warm_starts;
  o.size.limits = limits;
  o.size.manifolds.ik_starts = ik_starts;
  o.size.manifolds.seed = o.size.locked.seed = o.size.eq7.seed = seed;
  ftk::MapResult result = interruptible([&](ftk::StopFlag stop) {
    o.stop = stop;
    return ftk::map_region(table, region, o);
  });
  Map m = make_map(std::move(result), tolerance);
  m.grid = std::move(out.grid);
  m.region = std::move(out.region);
  return m;
}

// ---- docs ----------------------------------------------------------------------------------

constexpr const char* kModuleDoc =
    "The compiled core of ftk: design of optimally fault-tolerant redundant manipulators.\n\n"
    "Use the package `ftk` (which re-exports this module): angles are radians and lengths\n"
    "metres in every array, degrees only in arguments named `..._deg`.";

constexpr const char* kMeasureDoc =
    "Measures the robot at the configuration q [rad] (default: the table's theta column): the\n"
    "tool pose, the singular values of the task Jacobian and the size of the self-motion\n"
    "manifolds of that location (docs/theory.md §1, §3), as `ftk_analyze --dh FILE` does.\n\n"
    "task: 'position', 'pose', 'orientation' or 'planar' (default: the table's '# task:' line,\n"
    "else pose). limits: apply the joint limits (the optimum becomes the sum of the limit\n"
    "widths). ik_starts: random IK starts looking for further manifolds of the location.\n"
    "seed: of every random choice (same input and seed: same result). locked_step_deg: grid of\n"
    "the locked-joint sweep. cond_threshold: for frac_cond_below. verify_locked: redundancy 1,\n"
    "also run the locked-joint measure (size_locked). find_max > 0: measure instead the largest\n"
    "location reached by driving that many seeded random configurations to a singularity.\n"
    "kinematics_only: the pose and singular values only (the size figures are None).\n\n"
    "Releases the GIL; Ctrl-C stops it and raises KeyboardInterrupt. Returns a Report.";

constexpr const char* kTraceDoc =
    "Measures like measure() and keeps the configurations the measure visited, as\n"
    "`ftk_analyze --trace FILE` writes them: the tracer's samples (redundancy 1) and the\n"
    "locked-joint sweep's and eq. 7's configurations (redundancy >= 2). Returns a Trace, whose\n"
    "arrays have one entry per row and whose `report` is the measure's Report.";

constexpr const char* kDesignDoc =
    "Designs fault-tolerant variants of the baseline (docs/theory.md §3.7), as\n"
    "`ftk_design --dh FILE` does: `restarts` seeded runs (restart 1 from the table's\n"
    "configuration, the others from random ones), each driving the arm to a singularity and\n"
    "changing its DH parameters a, d, alpha until the size reaches n*2*pi or a budget ends.\n\n"
    "restart=K: run only restart K of the batch. threads: worker threads (the designs do not\n"
    "depend on it). max_evaluations, max_sweeps, time_limit [s per restart, 0: none]: budgets.\n"
    "tolerance: optimal when size >= (1 - tolerance) * optimum. beta: initial relative step.\n"
    "max_length: bound on |a|, |d| [m]. free: which kinds may change (a, d, alpha); fix: entries\n"
    "kept, e.g. ['alpha_1', 'd_4']. measure: the objective for redundancy >= 2 (eq7, locked,\n"
    "union). ik_starts: per evaluation (redundancy 1). snap: grid of the written a, d [m] and\n"
    "alpha [deg] (0: full precision). limits: apply the joint limits. backend: 'auto' (as\n"
    "ftk_design: Nelder-Mead for redundancy >= 2 where built with NLopt, else coordinate),\n"
    "'coordinate' (Algorithm 1) or 'nlopt:NAME'. pattern_move: ftk's pattern move after a\n"
    "sweep that gained.\n\n"
    "Releases the GIL; Ctrl-C stops it and raises KeyboardInterrupt. Returns a list of Design,\n"
    "one per restart that ran (near-duplicates once), ordered by restart.";

constexpr const char* kMapDoc =
    "Maps fault tolerance over a task region (docs/theory.md §6, \"Regions\"), as `ftk_map\n"
    "--dh FILE` does: at every location an IK start reaches it (else it is unreachable), the\n"
    "size of its self-motion manifolds is measured there, and it is fault tolerant when the\n"
    "size reaches (1 - tolerance) * optimum.\n\n"
    "The region, exactly one of: grid: ftk_map's 'X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ' [m] (planar: two\n"
    "axes) or a sequence of (lo, hi, count) per axis, location ix + NX*(iy + NY*iz); locations:\n"
    "a locations CSV file (rows x,y,z[,qw,qx,qy,qz]) or an array of such rows, shape (k, 3) or\n"
    "(k, 7); around=K: K seeded locations within radius [m] (and angle_deg) of the tool location\n"
    "at q; sample=K: the tool locations of K seeded random configurations.\n\n"
    "q: the reference configuration [rad] (default: the table's), the first IK start at every\n"
    "location, the centre of around and the orientation of the grid and of 3-column locations\n"
    "unless orientation_deg (roll, pitch, yaw; URDF's fixed axes) is given. task, limits, seed:\n"
    "as measure(). tolerance: tau. ik_starts: random IK starts looking for further manifolds at\n"
    "a location; warm_starts: at a location measured from its predecessor's solutions "
    "(warm=False:\n"
    "every location cold, as measure() there). threads: worker threads (the result does not\n"
    "depend on it).\n\n"
    "Releases the GIL; Ctrl-C stops it and raises KeyboardInterrupt. Returns a Map.";

}  // namespace

NB_MODULE(_ftk, m) {
  m.doc() = kModuleDoc;
  m.attr("__version__") = FTK_VERSION_STRING;
#ifdef FTK_PYTHON_HAVE_URDF
  m.attr("HAVE_URDF") = true;
#else
  m.attr("HAVE_URDF") = false;
#endif
#ifdef FTK_PYTHON_HAVE_NLOPT
  m.attr("HAVE_NLOPT") = true;
#else
  m.attr("HAVE_NLOPT") = false;
#endif

  g_parse_error = PyErr_NewExceptionWithDoc(
      "ftk.ParseError",
      "A file could not be read or is malformed. str() reads like a compiler diagnostic,\n"
      "'arm.csv:5:6: error: ...'; the attributes file, line (1-based; 0: the whole file),\n"
      "column (1-based; 0: unknown) and reason carry its parts.",
      PyExc_ValueError, nullptr);
  g_invalid_argument = PyErr_NewExceptionWithDoc(
      "ftk.InvalidArgument",
      "An argument that can never be valid (wrong size, non-finite value, unknown name).",
      PyExc_ValueError, nullptr);
  m.attr("ParseError") = nb::handle(g_parse_error);
  m.attr("InvalidArgument") = nb::handle(g_invalid_argument);
  nb::register_exception_translator(translate_exception);

  nb::class_<ftk::DhTable>(m, "Robot",
                           "A serial arm of revolute joints as standard (or modified) DH rows\n"
                           "(docs/theory.md §2): immutable; make one with from_dh, from_urdf or\n"
                           "from_table. Angles in the arrays are radians, lengths metres.")
      .def_static(
          "from_dh",
          [](const std::filesystem::path& path, const std::optional<std::string>& convention) {
            ftk::DhTable t = ftk::io::read_dh_csv(path.string());
            if (const auto c = convention_arg(convention)) t.convention = *c;
            return checked(std::move(t));
          },
          "path"_a, "convention"_a = nb::none(),
          "Reads a DH CSV file (docs/theory.md §5). convention ('standard' or 'modified')\n"
          "overrides the file's '# convention:' line. Raises ParseError (file, line, column)\n"
          "for a malformed file.")
      .def_static(
          "from_dh_text",
          [](const std::string& text, const std::string& file) {
            return checked(ftk::io::parse_dh_csv(text, file));
          },
          "text"_a, "file"_a = "<text>", "Parses DH CSV text; `file` names it in a ParseError.")
      .def_static(
          "from_urdf",
          [](const std::filesystem::path& path, const std::optional<std::string>& base,
             const std::optional<std::string>& tip) -> ftk::DhTable {
#ifdef FTK_PYTHON_HAVE_URDF
            return checked(
                ftk::urdf::load_dh_table(path.string(), base.value_or(""), tip.value_or("")));
#else
            static_cast<void>(path);
            static_cast<void>(base);
            static_cast<void>(tip);
            throw std::runtime_error(
                "Robot.from_urdf: this ftk package was built without urdfdom "
                "(Debian: liburdfdom-dev)");
#endif
          },
          "path"_a, "base"_a = nb::none(), "tip"_a = nb::none(),
          "The exact standard-DH table of the chain from link `base` (default: the root) to\n"
          "link `tip` (default: the one end of the arm) of a URDF file; its configuration is\n"
          "the URDF zero, its limits the URDF's. Needs a build with urdfdom (HAVE_URDF).")
      .def_static("from_table", &from_table, "alpha_deg"_a, "a"_a, "d"_a,
                  "theta_deg"_a = nb::none(), nb::kw_only(), "offset_deg"_a = nb::none(),
                  "min_deg"_a = nb::none(), "max_deg"_a = nb::none(), "task"_a = nb::none(),
                  "convention"_a = "standard", "base"_a = nb::none(), "tool"_a = nb::none(),
                  "A robot from its DH columns, one entry per joint: twist alpha [deg], length\n"
                  "a [m], offset d [m], the configuration theta [deg] (default 0), and optionally\n"
                  "angle offsets (DH angle = q + offset), joint limits min/max [deg] (NaN: that\n"
                  "joint unlimited), the task, the convention and base/tool 4x4 transforms.")
      .def_prop_ro("dof", &ftk::DhTable::dof, "The number of joints n.")
      .def_prop_ro("configuration", &ftk::DhTable::configuration,
                   "The table's theta column: the configuration it stands at [rad], shape (n,).")
      .def_prop_ro(
          "alpha",
          [](const ftk::DhTable& t) { return row_column(t, [](auto& r) { return r.alpha; }); },
          "DH twists [rad], shape (n,).")
      .def_prop_ro(
          "a", [](const ftk::DhTable& t) { return row_column(t, [](auto& r) { return r.a; }); },
          "DH lengths [m], shape (n,).")
      .def_prop_ro(
          "d", [](const ftk::DhTable& t) { return row_column(t, [](auto& r) { return r.d; }); },
          "DH offsets along z [m], shape (n,).")
      .def_prop_ro(
          "offset",
          [](const ftk::DhTable& t) { return row_column(t, [](auto& r) { return r.offset; }); },
          "Angle offsets [rad] (DH angle = q + offset), shape (n,).")
      .def_prop_ro(
          "lower",
          [](const ftk::DhTable& t) { return row_column(t, [](auto& r) { return r.lower; }); },
          "Lower joint limits [rad] (-inf: unlimited), shape (n,).")
      .def_prop_ro(
          "upper",
          [](const ftk::DhTable& t) { return row_column(t, [](auto& r) { return r.upper; }); },
          "Upper joint limits [rad] (inf: unlimited), shape (n,).")
      .def_prop_ro("has_limits", &ftk::DhTable::has_limits, "Whether any joint is limited.")
      .def_prop_ro(
          "task",
          [](const ftk::DhTable& t) -> std::optional<std::string> {
            if (!t.task) return std::nullopt;
            return std::string(ftk::to_string(*t.task));
          },
          "The file's '# task:' (None: not given; the measures then use pose).")
      .def_prop_ro(
          "convention",
          [](const ftk::DhTable& t) { return std::string(ftk::to_string(t.convention)); },
          "'standard' or 'modified' DH.")
      .def_prop_ro(
          "base", [](const ftk::DhTable& t) { return matrix_of(t.base); },
          "The base placement, a 4x4 transform.")
      .def_prop_ro(
          "tool", [](const ftk::DhTable& t) { return matrix_of(t.tool); },
          "The tool placement on the last frame, a 4x4 transform.")
      .def(
          "fk",
          [](const ftk::DhTable& t, const OptionalArray& q) {
            return matrix_of(Kinematics(t, configuration_arg(t, q)).data.tool);
          },
          "q"_a = nb::none(),
          "The tool pose at q [rad] (default: the configuration), a 4x4 transform in the base\n"
          "frame: base * T_1 ... T_n * tool.")
      .def(
          "frames",
          [](const ftk::DhTable& t, const OptionalArray& q) {
            return frames_of(t, configuration_arg(t, q));
          },
          "q"_a = nb::none(),
          "The frames base, base*T_1, ..., base*T_1...T_n at q (without the tool), shape\n"
          "(n+1, 4, 4).")
      .def(
          "joint_axes",
          [](const ftk::DhTable& t, const OptionalArray& q) {
            const Kinematics k(t, configuration_arg(t, q));
            return std::make_pair(MatrixR(k.data.axes.transpose()),
                                  MatrixR(k.data.origins.transpose()));
          },
          "q"_a = nb::none(),
          "(axes, origins) at q: row i of each, shape (n, 3), is joint i's unit axis and a\n"
          "point on it, in the base frame.")
      .def(
          "jacobian",
          [](const ftk::DhTable& t, const OptionalArray& q,
             const std::optional<std::string>& task) {
            const Kinematics k(t, configuration_arg(t, q));
            const ftk::Task tk = ftk::detail::resolve_task(t, task_arg(task));
            const ftk::TaskShape& s = ftk::task_shape(tk);
            return MatrixR(k.data.J.middleRows(s.first_row, s.m));
          },
          "q"_a = nb::none(), "task"_a = nb::none(),
          "The task rows of the geometric Jacobian at q in the base frame (docs/theory.md\n"
          "(2.5)), shape (m, n): position rows 0-2 (linear), pose 0-5 (linear then angular),\n"
          "orientation the angular rows, planar linear x, y. task default: the table's, else\n"
          "pose.")
      .def(
          "with_configuration",
          [](const ftk::DhTable& t, const ArrayLike& q) {
            ftk::DhTable c = t;
            const Eigen::VectorXd v = configuration_arg(t, q);  // required: not None
            for (int i = 0; i < c.dof(); ++i) c.rows[i].theta = v[i];
            return c;
          },
          "q"_a, "The same robot standing at q [rad].")
      .def(
          "to_dh_csv",
          [](const ftk::DhTable& t, const std::string& comment) {
            return ftk::io::format_dh_csv(t, comment);
          },
          "comment"_a = "",
          "The robot as DH CSV text (round-trip precision: from_dh_text reads it back to the\n"
          "same doubles), with `comment` as leading '#' lines.")
      .def(
          "write_dh",
          [](const ftk::DhTable& t, const std::filesystem::path& path, const std::string& comment) {
            ftk::io::write_file_atomically(path.string(), ftk::io::format_dh_csv(t, comment));
          },
          "path"_a, "comment"_a = "",
          "Writes to_dh_csv(comment) to path atomically (all or nothing).")
      .def("__getstate__", [](const ftk::DhTable& t) { return ftk::io::format_dh_csv(t); })
      .def("__setstate__",
           [](ftk::DhTable& t, const std::string& csv) {
             new (&t) ftk::DhTable(ftk::io::parse_dh_csv(csv, "<pickle>"));
           })
      .def("__repr__", &robot_repr);

  nb::class_<ftk::AnalyzeResult>(
      m, "Report",
      "What measure() found at one configuration: the kinematics (always) and the size of the\n"
      "self-motion manifolds (None where not measured: kinematics_only). Sizes and ranges in\n"
      "radians, the optimum n*2*pi (or the sum of the limit widths with limits).")
      .def_prop_ro(
          "task", [](const ftk::AnalyzeResult& r) { return std::string(ftk::to_string(r.task)); },
          "The task space measured.")
      .def_ro("dof", &ftk::AnalyzeResult::dof, "The number of joints n.")
      .def_ro("redundancy", &ftk::AnalyzeResult::redundancy,
              "n - m; at most 0 the manifolds are isolated points.")
      .def_ro("q", &ftk::AnalyzeResult::q, "The configuration measured [rad], shape (n,).")
      .def_prop_ro(
          "tool", [](const ftk::AnalyzeResult& r) { return matrix_of(r.tool); },
          "The tool pose at q, 4x4.")
      .def_ro("sigma", &ftk::AnalyzeResult::sigma,
              "Singular values of the task Jacobian at q, descending, shape (min(m, n),).")
      .def_prop_ro(
          "measured", [](const ftk::AnalyzeResult& r) { return r.size.has_value(); },
          "Whether the size was measured (False: kinematics_only).")
      .def_prop_ro(
          "size",
          [](const ftk::AnalyzeResult& r) {
            return r.size ? std::optional(r.size->size) : std::nullopt;
          },
          "The size: the sum of the ranges [rad].")
      .def_prop_ro(
          "ranges",
          [](const ftk::AnalyzeResult& r) {
            return r.size ? std::optional(r.size->ranges) : std::nullopt;
          },
          "|A_i| per joint [rad], the part of joint i's circle the manifolds cover, shape (n,).")
      .def_prop_ro(
          "arcs",
          [](const ftk::AnalyzeResult& r) {
            std::optional<std::vector<std::vector<std::pair<double, double>>>> out;
            if (!r.size) return out;
            out.emplace();
            for (const ftk::ArcSet& s : r.size->sets) out->push_back(arcs_of(s));
            return out;
          },
          "Per joint, the covered arcs A_i as (lo, hi) pairs [rad], sorted: lo in [-pi, pi),\n"
          "hi - lo the arc's length (hi > pi for an arc through +-pi; (-pi, pi) the full\n"
          "circle). Their lengths add up to ranges[i]; arcs shorter than 1e-9 rad are left out.")
      .def_prop_ro(
          "optimal_size",
          [](const ftk::AnalyzeResult& r) {
            return r.size ? std::optional(r.size->optimal_size) : std::nullopt;
          },
          "The optimum: n*2*pi, or the sum of the limit widths with limits.")
      .def_prop_ro(
          "optimal",
          [](const ftk::AnalyzeResult& r) {
            return r.size ? std::optional(r.size->optimal_size) : std::nullopt;
          },
          "The same as optimal_size.")
      .def_prop_ro(
          "fraction",
          [](const ftk::AnalyzeResult& r) {
            return r.size ? std::optional(r.size->fraction()) : std::nullopt;
          },
          "size / optimal_size.")
      .def_prop_ro(
          "limits", [](const ftk::AnalyzeResult& r) { return r.size ? r.size->limits : false; },
          "Whether the joint limits were applied.")
      .def_prop_ro(
          "manifolds",
          [](const ftk::AnalyzeResult& r) {
            return r.size ? std::optional(r.size->manifolds) : std::nullopt;
          },
          "Self-motion manifolds found through the location.")
      .def_prop_ro(
          "singular_points",
          [](const ftk::AnalyzeResult& r) {
            return r.size ? std::optional(r.size->singular_points) : std::nullopt;
          },
          "Singular points met on them (redundancy 1).")
      .def_prop_ro(
          "singular_configurations",
          [](const ftk::AnalyzeResult& r) {
            const auto& points =
                r.size ? r.size->traced.singular_points : std::vector<ftk::SingularPoint>{};
            MatrixR m(static_cast<Eigen::Index>(points.size()), r.dof);
            for (std::size_t k = 0; k < points.size(); ++k)
              for (int i = 0; i < r.dof; ++i)
                m(static_cast<Eigen::Index>(k), i) = ftk::wrap_angle(points[k].theta[i]);
            return m;
          },
          "The singular points the tracer met [rad, wrapped to (-pi, pi]], shape (k, n).")
      .def_prop_ro(
          "min_cond",
          [](const ftk::AnalyzeResult& r) {
            return r.size ? finite_or_none(r.size->min_cond) : std::nullopt;
          },
          "The smallest condition number met on the manifolds (None: no regular point).")
      .def_prop_ro(
          "min_cond_theta",
          [](const ftk::AnalyzeResult& r) -> std::optional<Eigen::VectorXd> {
            if (!r.size || !std::isfinite(r.size->min_cond)) return std::nullopt;
            return r.size->min_cond_theta;
          },
          "Where min_cond was met [rad], shape (n,).")
      .def_prop_ro(
          "frac_cond_below",
          [](const ftk::AnalyzeResult& r) {
            return r.size ? r.size->frac_cond_below : std::nullopt;
          },
          "Redundancy 1: the share of traced arc length with cond < cond_threshold; >= 2: the\n"
          "share of the regular configurations visited (None: nothing regular visited).")
      .def_prop_ro(
          "complete", [](const ftk::AnalyzeResult& r) { return r.size ? r.size->complete : true; },
          "False when a budget cut the measure short (the size is then a lower bound).")
      .def_ro("interrupted", &ftk::AnalyzeResult::interrupted,
              "A stop ended the work early (never True for a result returned to Python: Ctrl-C\n"
              "raises KeyboardInterrupt instead).")
      .def_ro("outside_limits", &ftk::AnalyzeResult::outside_limits,
              "The limits apply and q lies outside them.")
      .def_prop_ro(
          "size_locked",
          [](const ftk::AnalyzeResult& r) { return r.size ? r.size->size_locked : std::nullopt; },
          "The locked-joint measure (redundancy >= 2, or verify_locked; else None).")
      .def_prop_ro(
          "ranges_locked",
          [](const ftk::AnalyzeResult& r) -> std::optional<Eigen::VectorXd> {
            if (!r.size || !r.size->size_locked) return std::nullopt;
            return r.size->ranges_locked;
          },
          "Its per-joint ranges [rad], shape (n,).")
      .def_prop_ro(
          "size_eq7",
          [](const ftk::AnalyzeResult& r) { return r.size ? r.size->size_eq7 : std::nullopt; },
          "The eq. 7 estimate (redundancy >= 2; else None).")
      .def_prop_ro(
          "ranges_eq7",
          [](const ftk::AnalyzeResult& r) -> std::optional<Eigen::VectorXd> {
            if (!r.size || !r.size->size_eq7) return std::nullopt;
            return r.size->ranges_eq7;
          },
          "Its per-joint ranges [rad], shape (n,).")
      .def("__repr__", [](const ftk::AnalyzeResult& r) {
        std::string s = "Report(task='" + std::string(ftk::to_string(r.task)) +
                        "', dof=" + std::to_string(r.dof);
        if (r.size)
          s += ", size=" + ftk::io::format_double(r.size->size) +
               ", optimal_size=" + ftk::io::format_double(r.size->optimal_size) +
               ", manifolds=" + std::to_string(r.size->manifolds);
        return s + ")";
      });

  nb::class_<Trace>(m, "Trace",
                    "The configurations a measure visited, one row each (ftk_analyze --trace):\n"
                    "first the tracer's samples in the order traced, then the locked-joint\n"
                    "sweep's, then eq. 7's.")
      .def_ro("report", &Trace::report, "The measure's Report.")
      .def_ro("theta", &Trace::theta,
              "Configurations [rad, each angle wrapped to (-pi, pi]], shape (k, n), float64.")
      .def_ro("manifold", &Trace::manifold,
              "Traced rows: the manifold, 1..report.manifolds; 0 on other rows. (k,) int32.")
      .def_ro("branch", &Trace::branch,
              "Traced rows: the branch, 1..; 0 on other rows. (k,) int32.")
      .def_ro("s", &Trace::s,
              "Traced rows: arc length along the branch in joint space [rad]; NaN on other\n"
              "rows. (k,) float64.")
      .def_ro("cond", &Trace::cond,
              "The condition number of the task Jacobian there; inf where it is singular.\n"
              "(k,) float64.")
      .def_ro("joint", &Trace::joint,
              "locked rows: the joint held; eq7 rows: the joint walked (1-based; 0: a start or\n"
              "a traced row). (k,) int32.")
      .def_prop_ro(
          "source",
          [](const Trace& t) { return numpy().attr("array")(t.source, "dtype"_a = "<U6"); },
          "'traced', 'locked' or 'eq7' per row, (k,) str.")
      .def("__len__", [](const Trace& t) { return static_cast<std::size_t>(t.theta.rows()); });

  nb::class_<ftk::FindSingularityResult>(
      m, "Singularity", "Where find_singularity() drove the arm, and how the drive ended.")
      .def_ro("q", &ftk::FindSingularityResult::q,
              "The configuration reached [rad, wrapped to (-pi, pi]], shape (n,).")
      .def_prop_ro("converged", &ftk::FindSingularityResult::converged,
                   "Whether sigma fell below the tolerance.")
      .def_prop_ro(
          "status",
          [](const ftk::FindSingularityResult& r) {
            switch (r.drive.status) {
              case ftk::SingularityStatus::converged:
                return "converged";
              case ftk::SingularityStatus::max_iterations:
                return "max-iterations";
              case ftk::SingularityStatus::stalled:
                return "stalled";
              case ftk::SingularityStatus::invalid:
                break;
            }
            return "invalid";
          },
          "'converged', 'max-iterations', 'stalled' or 'invalid'.")
      .def_prop_ro("iterations",
                   [](const ftk::FindSingularityResult& r) { return r.drive.iterations; })
      .def_prop_ro(
          "rank_deficiency",
          [](const ftk::FindSingularityResult& r) { return r.drive.rank_deficiency; },
          "How many sigma are <= tolerance * sigma_1 at q.")
      .def_prop_ro(
          "sigma_ratio", [](const ftk::FindSingularityResult& r) { return r.drive.sigma_ratio; },
          "The rank-th smallest sigma over sigma_1 at q.");

  nb::class_<History>(m, "History",
                      "A design run's history (docs/theory.md §3.7, \"History\"): one entry per\n"
                      "evaluation of the objective, in the order the backend made them.")
      .def_ro("evaluation", &History::evaluation, "1..evaluations, (k,) int64.")
      .def_ro("value", &History::value,
              "The objective the evaluation measured (the size [rad]; eq. 7's estimate for\n"
              "redundancy >= 2 by default); NaN where no singularity was reached. (k,) float64.")
      .def_ro("best", &History::best,
              "The run's best objective after the evaluation; NaN before the first measured\n"
              "design. Non-decreasing. (k,) float64.")
      .def_prop_ro(
          "improved", [](const History& h) { return bool_array(h.improved); },
          "Where the evaluation became the best (best rose), (k,) bool.")
      .def("__len__", [](const History& h) { return static_cast<std::size_t>(h.value.size()); });

  nb::class_<Design>(m, "Design",
                     "One design of design(): the robot found (standing at the singular\n"
                     "configuration measured) and its figures, as a row of ftk_design.")
      .def_prop_ro(
          "design", [](const Design& d) { return d.batch.restart + 1; },
          "Its number: restart K of the batch (1-based).")
      .def_prop_ro(
          "seed", [](const Design& d) { return d.batch.seed; }, "The restart's seed.")
      .def_ro("backend", &Design::backend, "'coordinate' or 'nlopt:NAME'.")
      .def_prop_ro(
          "status",
          [](const Design& d) {
            return std::string(ftk::design::to_string(d.batch.result.status));
          },
          "'optimal', 'budget', 'no-improvement', 'interrupted', 'failed' or 'not-redundant'.")
      .def_prop_ro(
          "robot",
          [](const Design& d) -> std::optional<ftk::DhTable> {
            if (d.batch.result.table.dof() == 0) return std::nullopt;
            return d.batch.result.table;
          },
          "The design (its configuration: the singular configuration measured; None when\n"
          "not-redundant).")
      .def_prop_ro(
          "size",
          [](const Design& d) {
            return d.batch.result.measured ? std::optional(d.batch.result.size) : std::nullopt;
          },
          "Its size [rad], as measure() gives it for robot (None: no design was measured).")
      .def_prop_ro(
          "optimal_size", [](const Design& d) { return d.batch.result.optimal_size; },
          "n*2*pi, or the sum of the limit widths with limits.")
      .def_prop_ro(
          "fraction",
          [](const Design& d) {
            return d.batch.result.measured ? std::optional(d.batch.result.fraction())
                                           : std::nullopt;
          },
          "size / optimal_size.")
      .def_prop_ro(
          "objective",
          [](const Design& d) {
            return d.batch.result.measured ? std::optional(d.batch.result.objective) : std::nullopt;
          },
          "What the backend maximized (redundancy >= 2 by default: the eq. 7 estimate).")
      .def_prop_ro("evaluations", [](const Design& d) { return d.batch.result.evaluations; })
      .def_prop_ro("sweeps", [](const Design& d) { return d.batch.result.sweeps; })
      .def_prop_ro(
          "seconds", [](const Design& d) { return d.batch.result.seconds; },
          "Wall time of the restart [s].")
      .def_prop_ro(
          "confirmed", [](const Design& d) { return d.batch.result.confirmed; },
          "The locked-joint measure agreed with an optimal size.")
      .def_prop_ro(
          "measured", [](const Design& d) { return d.batch.result.measured; },
          "Some design was measured (False: size and report are no figures).")
      .def_prop_ro(
          "report",
          [](const Design& d) -> std::optional<ftk::AnalyzeResult> {
            if (d.batch.result.table.dof() == 0) return std::nullopt;
            return d.report;
          },
          "The design's Report at its configuration: kinematics, ranges, arcs (None when\n"
          "not-redundant).")
      .def_ro("history", &Design::history,
              "Every evaluation of the restart: its History (len == evaluations).")
      .def("__repr__", [](const Design& d) {
        return "Design(design=" + std::to_string(d.batch.restart + 1) + ", status='" +
               ftk::design::to_string(d.batch.result.status) + "', size=" +
               (d.batch.result.measured ? ftk::io::format_double(d.batch.result.size) : "None") +
               ", optimal_size=" + ftk::io::format_double(d.batch.result.optimal_size) + ")";
      });

  nb::class_<ftk::RegionSummary>(
      m, "RegionSummary",
      "The region's figures over its measured locations (ftk_map --summary); a share of\n"
      "nothing is None.")
      .def_ro("locations", &ftk::RegionSummary::locations, "Locations in the region.")
      .def_ro("measured", &ftk::RegionSummary::measured, "Measured whole (all of them).")
      .def_ro("reachable", &ftk::RegionSummary::reachable, "Reachable locations.")
      .def_ro("fault_tolerant", &ftk::RegionSummary::fault_tolerant,
              "Reachable locations that are fault tolerant.")
      .def_ro("reachability", &ftk::RegionSummary::reachability, "reachable / measured.")
      .def_ro("fault_tolerant_fraction", &ftk::RegionSummary::fault_tolerant_fraction,
              "fault_tolerant / reachable.")
      .def_prop_ro(
          "joint_fractions",
          [](const ftk::RegionSummary& s) -> std::optional<Eigen::VectorXd> {
            if (s.joint_fractions.empty()) return std::nullopt;
            return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(
                s.joint_fractions.data(), static_cast<Eigen::Index>(s.joint_fractions.size())));
          },
          "Per joint, the share of the reachable locations where it is fault tolerant, (n,).")
      .def_ro("mean_fraction", &ftk::RegionSummary::mean_fraction,
              "Mean of size / optimum over the reachable locations.")
      .def_prop_ro(
          "worst",
          [](const ftk::RegionSummary& s) {
            return s.worst >= 0 ? std::optional(s.worst) : std::nullopt;
          },
          "The index of the reachable location of smallest fraction (lowest of a tie).")
      .def_ro("fault_tolerant_measure", &ftk::RegionSummary::fault_tolerant_measure,
              "A grid's fault-tolerant volume, area or length: fault_tolerant * cell measure\n"
              "[m^cell_dimension]; None for other regions.")
      .def_ro("cell_dimension", &ftk::RegionSummary::cell_dimension,
              "A grid's axes of more than one point (0: not a grid).");

  nb::class_<Map>(m, "Map",
                  "What map() found: one entry per location of the region, in its order (a\n"
                  "grid's location ix + NX*(iy + NY*iz)), as ftk_map's rows, and the region's\n"
                  "figures. Figures of an unreachable location are NaN (nothing was measured).")
      .def_prop_ro(
          "task", [](const Map& x) { return std::string(ftk::to_string(x.result.task)); },
          "The task space measured.")
      .def_prop_ro(
          "dof", [](const Map& x) { return x.result.dof; }, "The number of joints n.")
      .def_prop_ro(
          "redundancy", [](const Map& x) { return x.result.redundancy; }, "n - m.")
      .def_prop_ro(
          "optimal_size", [](const Map& x) { return x.result.optimal_size; },
          "n*2*pi, or the sum of the limit widths with limits [rad].")
      .def_prop_ro(
          "limits", [](const Map& x) { return x.result.limits; },
          "Whether the joint limits were applied.")
      .def_ro("tolerance", &Map::tolerance,
              "tau: fault tolerant where size >= (1 - tau) * optimal_size.")
      .def_ro("region", &Map::region, "How the region was made, in words.")
      .def_ro("grid", &Map::grid,
              "A grid region's axes as (lo, hi, count) [m] (x, y[, z]); None for other regions.")
      .def_prop_ro(
          "grid_shape",
          [](const Map& x) -> std::optional<std::vector<int>> {
            if (!x.grid) return std::nullopt;
            std::vector<int> shape;
            for (const auto& a : *x.grid) shape.push_back(std::get<2>(a));
            return shape;
          },
          "A grid's counts (NX, NY[, NZ]); None for other regions.")
      .def_ro("positions", &Map::positions, "The locations' positions [m], (k, 3) float64.")
      .def_ro("quaternions", &Map::quaternions,
              "Their orientations as unit quaternions (qw, qx, qy, qz), qw >= 0, (k, 4).")
      .def_prop_ro(
          "reachable", [](const Map& x) { return bool_array(x.reachable); },
          "Whether an IK start reached the location (within the limits when applied), (k,) bool.")
      .def_ro("size", &Map::size, "The size there [rad]; NaN where unreachable. (k,) float64.")
      .def_ro("fraction", &Map::fraction,
              "size / optimal_size; NaN where unreachable. (k,) float64.")
      .def_prop_ro(
          "fault_tolerant", [](const Map& x) { return bool_array(x.fault_tolerant); },
          "size >= (1 - tolerance) * optimal_size (False where unreachable), (k,) bool.")
      .def_prop_ro(
          "joint_fault_tolerant",
          [](const Map& x) { return bool_matrix(x.joint_fault_tolerant, x.result.dof); },
          "Per joint, range_i >= (1 - tolerance) * (2 pi or its limit width), (k, n) bool.")
      .def_ro("ranges", &Map::ranges,
              "Per joint, the part of its circle the manifolds cover [rad]; NaN rows where\n"
              "unreachable. (k, n) float64.")
      .def_ro("manifolds", &Map::manifolds,
              "Self-motion manifolds found there (0 where unreachable), (k,) int32.")
      .def_prop_ro(
          "complete", [](const Map& x) { return bool_array(x.complete); },
          "False where a budget cut the measure short (the size a lower bound), (k,) bool.")
      .def_ro("min_cond", &Map::min_cond,
              "The smallest condition number met on the manifolds; NaN where unreachable or no\n"
              "point was regular. (k,) float64.")
      .def_ro("q", &Map::q,
              "The configuration each location was reached and measured at [rad]; NaN rows\n"
              "where unreachable. (k, n) float64.")
      .def_prop_ro(
          "warm", [](const Map& x) { return bool_array(x.warm); },
          "Measured from its predecessor's solutions (ftk/region/map.hpp), (k,) bool.")
      .def_prop_ro(
          "summary", [](const Map& x) { return x.result.summary; },
          "The region's figures: a RegionSummary.")
      .def("__len__", [](const Map& x) { return x.result.locations.size(); })
      .def("__repr__", [](const Map& x) {
        const ftk::RegionSummary& s = x.result.summary;
        return "Map(locations=" + std::to_string(s.locations) +
               ", reachable=" + std::to_string(s.reachable) +
               ", fault_tolerant=" + std::to_string(s.fault_tolerant) + ")";
      });

  m.def("map", &run_map, "robot"_a, "q"_a = nb::none(), nb::kw_only(), "grid"_a = nb::none(),
        "locations"_a = nb::none(), "around"_a = nb::none(), "radius"_a = 0.0, "angle_deg"_a = 0.0,
        "sample"_a = nb::none(), "orientation_deg"_a = nb::none(), "task"_a = nb::none(),
        "limits"_a = false, "tolerance"_a = 0.01, "ik_starts"_a = 32, "warm_starts"_a = 8,
        "warm"_a = true, "seed"_a = 1, "threads"_a = 1, kMapDoc);

  m.def(
      "measure",
      [](const ftk::DhTable& robot, const OptionalArray& q, const std::optional<std::string>& task,
         bool limits, int ik_starts, std::uint64_t seed, double locked_step_deg,
         double cond_threshold, bool verify_locked, int find_max, bool kinematics_only) {
        return run_analyze(robot, q,
                           {task, limits, ik_starts, seed, locked_step_deg, cond_threshold,
                            verify_locked, find_max, kinematics_only, false});
      },
      "robot"_a, "q"_a = nb::none(), nb::kw_only(), "task"_a = nb::none(), "limits"_a = false,
      "ik_starts"_a = 32, "seed"_a = 1, "locked_step_deg"_a = 1.0, "cond_threshold"_a = 10.0,
      "verify_locked"_a = false, "find_max"_a = 0, "kinematics_only"_a = false, kMeasureDoc);

  m.def(
      "trace",
      [](const ftk::DhTable& robot, const OptionalArray& q, const std::optional<std::string>& task,
         bool limits, int ik_starts, std::uint64_t seed, double locked_step_deg,
         double cond_threshold, bool verify_locked) {
        return make_trace(run_analyze(robot, q,
                                      {task, limits, ik_starts, seed, locked_step_deg,
                                       cond_threshold, verify_locked, 0, false, true}));
      },
      "robot"_a, "q"_a = nb::none(), nb::kw_only(), "task"_a = nb::none(), "limits"_a = false,
      "ik_starts"_a = 32, "seed"_a = 1, "locked_step_deg"_a = 1.0, "cond_threshold"_a = 10.0,
      "verify_locked"_a = false, kTraceDoc);

  m.def(
      "find_singularity",
      [](const ftk::DhTable& robot, const OptionalArray& q, const std::optional<std::string>& task,
         int rank, double tolerance, int max_iterations, double max_step) {
        const Eigen::VectorXd qv = configuration_arg(robot, q);
        if (rank < 1) invalid("rank must be >= 1");
        if (!(tolerance > 0)) invalid("tolerance must be positive");
        if (max_iterations < 1) invalid("max_iterations must be >= 1");
        if (!(max_step > 0)) invalid("max_step must be positive");
        ftk::AnalyzeOptions o;
        o.task = task_arg(task);
        o.singular.rank = rank;
        o.singular.tolerance = tolerance;
        o.singular.max_iterations = max_iterations;
        o.singular.max_step = max_step;
        return interruptible([&](ftk::StopFlag) { return ftk::find_singularity(robot, qv, o); });
      },
      "robot"_a, "q"_a = nb::none(), nb::kw_only(), "task"_a = nb::none(), "rank"_a = 1,
      "tolerance"_a = 1e-10, "max_iterations"_a = 200, "max_step"_a = 0.5,
      "Drives the arm from q [rad] (default: the configuration) to a singular configuration of\n"
      "its task Jacobian (docs/theory.md §3.1): `rank` singular values below tolerance *\n"
      "sigma_1. Returns a Singularity; robot.with_configuration(result.q) stands there.");

  m.def("design", &run_design, "robot"_a, nb::kw_only(), "task"_a = nb::none(), "restarts"_a = 1,
        "restart"_a = nb::none(), "seed"_a = 1, "threads"_a = 1, "max_evaluations"_a = 20000,
        "max_sweeps"_a = 400, "time_limit"_a = 0.0, "tolerance"_a = 1e-3, "beta"_a = 0.2,
        "max_length"_a = 2.0, "free"_a = std::vector<std::string>{"a", "d", "alpha"},
        "fix"_a = std::vector<std::string>{}, "measure"_a = "eq7", "ik_starts"_a = 16,
        "snap"_a = 1e-9, "limits"_a = false, "backend"_a = "auto", "pattern_move"_a = false,
        kDesignDoc);
}
