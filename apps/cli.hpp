// What the ftk command-line tools share, written once: the exit codes, the robot input
// (`--dh FILE [--convention C]` or `--urdf FILE [--base LINK] [--tip LINK]`, looked up in the
// data folders, and the one line that says which chain a URDF gave), the options both tools have
// (--task, --seed, --limits; ftk_design's --no-limits), enum options mapped by CLI11 transformers,
// the result rows (output_format.hpp), the outputs that must not be the input and must be
// writable (both checked before the work), the SIGINT/SIGTERM handler, and the parse +
// exception → message and exit code wrapper.
//
// A tool built without ftk::urdf (FTK_HAVE_URDF undefined) still offers --urdf, and rejects it
// as a usage error that says so.
#pragma once

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "ftk/error.hpp"
#include "ftk/io/atomic_file.hpp"
#include "ftk/io/dh_csv.hpp"
#include "ftk/io/number_format.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "output_format.hpp"
#ifdef FTK_HAVE_URDF
#include "ftk/urdf/urdf.hpp"
#include "ftk/version.hpp"
#endif

namespace ftk::app {

/// Exit codes of every ftk tool (documented in --help and in README.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,      ///< a bug or an unexpected failure
  kExitUsage = 2,         ///< bad command line: unknown option, no --dh/--urdf, bad --q or --task
  kExitInput = 3,         ///< the input file is missing, unreadable, malformed or not a valid robot
  kExitOutput = 4,        ///< an output could not be written
  kExitInterrupted = 5,   ///< SIGINT or SIGTERM: the run stopped early, the results so far written
  kExitNotRedundant = 6,  ///< ftk_design: the task is not redundant for the robot (n <= m)
  kExitInterruptedTwice = 130,  ///< a second SIGINT or SIGTERM: exited at once, nothing written
};

/// The exit-code footer of a tool's --help; `usage_errors` lists the usage errors that tool can
/// raise (ftk_design has no --q, say), as "a, b, c".
inline std::string exit_code_help(const std::string& usage_errors) {
  return "Exit codes:\n"
         "  0  success\n"
         "  1  internal error\n"
         "  2  usage error (" +
         usage_errors +
         ")\n"
         "  3  input error (an input file missing, unreadable or malformed: the robot, or\n"
         "     ftk_map's --locations; not a valid robot; a URDF whose default tip is ambiguous\n"
         "     or a gripper's finger: give --tip)\n"
         "  4  output error (an output that cannot be written: checked before the work starts,\n"
         "     so a bad output path costs nothing)\n"
         "  5  interrupted (Ctrl-C, SIGTERM): the run stopped early; the results so far were "
         "written\n"
         "  130  interrupted a second time: exited at once, nothing (more) written\n";
}

/// A command-line mistake the parser cannot see (e.g. --q with the wrong number of angles).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An output that could not be written.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
inline std::atomic<bool> g_stop{false};
inline const char* g_tool = "ftk";
inline std::size_t g_tool_length = 3;

inline void write_stderr(const char* text, std::size_t length) {
  if (::write(STDERR_FILENO, text, length) < 0) return;  // nothing to be done in a handler
}

inline void on_stop_signal(int) {
  if (!g_stop.exchange(true)) return;
  // The second one: whoever sent it does not want to wait for the results so far. Only
  // async-signal-safe calls here.
  static constexpr char kText[] = ": interrupted again; exiting without writing the results\n";
  write_stderr(g_tool, g_tool_length);
  write_stderr(kText, sizeof kText - 1);
  ::_exit(kExitInterruptedTwice);
}
}  // namespace detail

/// Installs the handler of SIGINT and SIGTERM for `tool` (a string that outlives the run) and
/// returns the flag it raises: every long loop of a run checks it and ends early, and the tool
/// writes what it has and exits with kExitInterrupted. A second signal exits at once with
/// kExitInterruptedTwice.
inline const std::atomic<bool>& install_stop_handler(const char* tool) {
  static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");
  detail::g_tool = tool;
  detail::g_tool_length = std::strlen(tool);
  struct sigaction action {};
  action.sa_handler = detail::on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return detail::g_stop;
}

/// True once SIGINT or SIGTERM arrived (install_stop_handler).
inline bool stop_requested() { return detail::g_stop.load(); }

/// The exit code of a run that wrote its results: 5 when a signal cut it short, else 0.
inline int finished_exit_code() { return stop_requested() ? kExitInterrupted : kExitOk; }

/// The folder of the running executable: /proc/self/exe where there is one, else argv[0].
inline std::filesystem::path executable_dir(const char* argv0) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) exe = fs::absolute(argv0 ? argv0 : "", ec);
  return exe.parent_path();
}

/// The data folders a relative file name is looked up in when it does not exist where the user
/// is: the installed one (<exe dir>/FTK_DATA_DIR_FROM_BIN, e.g. <prefix>/share/ftk), then the
/// source tree's data/ (FTK_SOURCE_DATA_DIR), for tools run from the build tree.
inline std::vector<std::filesystem::path> data_dirs(const char* argv0) {
  std::vector<std::filesystem::path> dirs;
#ifdef FTK_DATA_DIR_FROM_BIN
  dirs.push_back((executable_dir(argv0) / FTK_DATA_DIR_FROM_BIN).lexically_normal());
#endif
#ifdef FTK_SOURCE_DATA_DIR
  dirs.emplace_back(FTK_SOURCE_DATA_DIR);
#endif
  static_cast<void>(argv0);
  return dirs;
}

/// The file a user means by `path`: the path itself if it exists; otherwise, for a relative
/// path, the first of <data dir>/<path>, <data dir>/baselines/<path> and <data dir>/robots/<path>
/// that exists, so that `--dh baselines/4dof.csv`, `--dh 4dof.csv` and `--urdf
/// robots/kuka_iiwa7.urdf` find the shipped files from anywhere. A path that starts with data/
/// (as the source tree names the files, e.g. data/baselines/pa10.csv) is looked up without it
/// too, since the installed folder holds what the source tree's data/ does.
/// Throws ParseError "no such file" naming every place it looked.
inline std::string resolve_data_file(const std::string& path, const char* argv0) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path, ec) || path.empty()) return path;
  const fs::path p(path);
  if (p.is_absolute()) return path;  // the reader reports it
  const fs::path normal = p.lexically_normal();
  const bool in_data = normal.begin() != normal.end() && *normal.begin() == "data";
  const fs::path below_data = in_data ? normal.lexically_relative("data") : fs::path();
  std::string tried;
  for (const fs::path& dir : data_dirs(argv0)) {
    std::vector<fs::path> candidates{dir / p, dir / "baselines" / p, dir / "robots" / p};
    if (in_data && !below_data.empty() && below_data != ".")
      candidates.insert(candidates.begin(), dir / below_data);
    for (const fs::path& candidate : candidates) {
      if (fs::is_regular_file(candidate, ec)) return candidate.string();
      tried += (tried.empty() ? "" : ", ") + candidate.string();
    }
  }
  throw ParseError(path, 0, 0, "no such file" + (tried.empty() ? "" : " (nor " + tried + ")"));
}

/// `--name VALUE` with VALUE one of the choices' names, stored as the choice's value (an enum,
/// or an optional one that stays empty unless given). Unknown names fail as "--name: X not in
/// {names}".
template <typename Value, typename Enum>
CLI::Option* add_choice(CLI::App& app, const std::string& name, Value& value,
                        const std::vector<std::pair<std::string, Enum>>& choices,
                        const std::string& help) {
  // Transforms run last-added first: the membership check, then the mapping to the value.
  return app.add_option(name, value, help)
      ->transform(CLI::CheckedTransformer(choices).description(""))
      ->transform(CLI::IsMember(choices));
}

/// `--name VALUE` checked by `check` (a range, PositiveNumber, ...), its default in the help.
template <typename Value, typename Check>
CLI::Option* add_checked(CLI::App& app, const std::string& name, Value& value,
                         const std::string& help, Check&& check) {
  return app.add_option(name, value, help)
      ->check(std::forward<Check>(check))
      ->capture_default_str();
}

/// `--name A,B,...` as a list: one argument, split at commas, blanks around each item dropped.
inline CLI::Option* add_list(CLI::App& app, const std::string& name,
                             std::vector<std::string>& items, const std::string& help) {
  return app.add_option(name, items, help)
      ->delimiter(',')
      ->allow_extra_args(false)
      ->transform([](std::string s) {
        s.erase(0, s.find_first_not_of(' '));
        s.erase(s.find_last_not_of(' ') + 1);
        return s;
      });
}

/// `text`, comma-separated angles in degrees, in radians. Throws UsageError "OPTION: angle k 'x'
/// is not a finite number of degrees". CLI11's own splitter keeps empty items (its list options
/// drop them, and an angle dropped from `--q 10,,20` would shift the ones after it to the wrong
/// joints).
inline Eigen::VectorXd parse_degrees(const std::string& option, const std::string& text) {
  std::vector<std::string> angles = CLI::detail::split(text, ',');
  Eigen::VectorXd q(static_cast<Eigen::Index>(angles.size()));
  for (std::size_t i = 0; i < angles.size(); ++i) {
    CLI::detail::trim(angles[i]);
    const std::optional<double> x = io::parse_double(angles[i]);
    if (!x || !std::isfinite(*x))
      throw UsageError(option + ": angle " + std::to_string(i + 1) + " '" + angles[i] +
                       "' is not a finite number of degrees");
    q[static_cast<Eigen::Index>(i)] = deg_to_rad(*x);
  }
  return q;
}

/// The unit quaternion of R with the sign fixed (qw ≥ 0; at qw = 0 the first non-zero of
/// qx, qy, qz positive) so that the output is unique.
inline Eigen::Quaterniond canonical_quaternion(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  const Eigen::Vector4d c(q.w(), q.x(), q.y(), q.z());
  for (int k = 0; k < 4; ++k) {
    if (c[k] == 0) continue;
    if (c[k] < 0) q.coeffs() = -q.coeffs();
    break;
  }
  return q;
}

/// The robot as read: its DH table (and its convention), the file it came from (resolved) and,
/// for the comment of a written table, which part of that file it is; for a URDF, the robot's
/// name and the chain's end links, which the summary echoes.
struct Robot {
  DhTable table;
  std::string file;
  std::string description;
  /// For a URDF: the robot's name and the chain's first and last links (empty for a DH table).
  std::string robot_name, base_link, tip_link;
  bool from_urdf() const { return !base_link.empty(); }
};

/// The chain a URDF robot was cut to, in one line: "chain 'base' -> 'tip' of robot 'r' (FILE),
/// n joints". The first line of what a tool says about its robot; empty for a DH table.
inline std::string chain_line(const Robot& robot) {
  if (!robot.from_urdf()) return "";
  return "chain '" + robot.base_link + "' -> '" + robot.tip_link + "' of robot '" +
         robot.robot_name + "' (" + robot.file + "), " + std::to_string(robot.table.dof()) +
         " joints";
}

/// The options every tool has: the robot (--dh/--urdf/--base/--tip), --task, --seed, --limits.
struct CommonOptions {
  std::string dh_path, urdf_path, base_link, tip_link;
  std::optional<Convention> convention;  ///< --convention: overrides the file's '# convention:'
  std::optional<Task> task;
  std::uint64_t seed = 1;
  bool limits = false;
  bool no_limits = false;
  /// ftk_design: a URDF's limits apply unless --no-limits (add_no_limits); ftk_analyze applies
  /// limits only with --limits.
  bool urdf_limits_by_default = false;

  /// Whether the run applies the joint limits: --limits, or a URDF's by default where the tool
  /// says so (and --no-limits was not given).
  bool limits_on() const {
    return limits || (urdf_limits_by_default && !urdf_path.empty() && !no_limits);
  }

  /// The robot as the '#' metadata of an --out file names it: the file, and the chain and
  /// convention options that change what the file means.
  std::string robot_metadata() const {
    std::string robot = urdf_path.empty() ? "dh " + dh_path : "urdf " + urdf_path;
    if (!base_link.empty()) robot += " base " + base_link;
    if (!tip_link.empty()) robot += " tip " + tip_link;
    if (convention) robot += std::string(" convention ") + to_string(*convention);
    return robot;
  }

  /// Adds --dh, --urdf, --base and --tip to `app`; `what` names the robot in the help, e.g.
  /// "Baseline robot".
  void add_robot(CLI::App& app, const std::string& what) {
    CLI::Option* dh =
        app.add_option("--dh", dh_path,
                       what +
                           " as DH CSV (alpha_deg,a_m,d_m,theta_deg[,...]); a relative path "
                           "that does not exist here is looked up in the installed data "
                           "folder, e.g. baselines/pa10.csv")
            ->type_name("FILE");
    CLI::Option* urdf =
        app.add_option("--urdf", urdf_path,
                       what +
                           " as URDF: the chain from --base to --tip, converted exactly to "
                           "standard DH (looked up like --dh, e.g. robots/kuka_iiwa7.urdf)")
            ->type_name("FILE");
    dh->excludes(urdf);
    add_choice(app, "--convention", convention,
               std::vector<std::pair<std::string, Convention>>{{"standard", Convention::standard},
                                                               {"modified", Convention::modified}},
               "--dh: read the table as standard or modified (Craig) DH, whatever its "
               "'# convention:' line says (default: that line, else standard). Not with --urdf, "
               "whose chain is always converted to standard DH")
        ->type_name("standard|modified")
        ->excludes(urdf);
    app.add_option("--base", base_link, "URDF: first link of the chain (default: the root)")
        ->needs(urdf)
        ->type_name("LINK");
    app.add_option("--tip", tip_link,
                   "URDF: last link of the chain (default: the one end of the arm; when there "
                   "are several, or the end lies behind a gripper's finger or jaw joint, the "
                   "error lists the candidates)")
        ->needs(urdf)
        ->type_name("LINK");
  }

  /// Adds --task, --seed and --limits to `app`.
  void add_run(CLI::App& app, const std::string& seed_help, const std::string& limits_help) {
    std::vector<std::pair<std::string, Task>> tasks;
    for (Task t : kAllTasks) tasks.emplace_back(to_string(t), t);
    add_choice(app, "--task", task, tasks,
               "Task space: position (m=3), pose (m=6), orientation (m=3) or planar (m=2); "
               "default: the file's '# task:' line, else pose")
        ->type_name("TASK");
    app.add_option("--seed", seed, seed_help)->capture_default_str();
    app.add_flag("--limits", limits,
                 "Apply the joint limits (min_deg,max_deg columns; a URDF's limits)" + limits_help +
                     " (column limits: on)");
  }

  /// Adds --no-limits (ftk_design) and makes a URDF's limits apply by default.
  void add_no_limits(CLI::App& app) {
    urdf_limits_by_default = true;
    CLI::Option* off = app.add_flag(
        "--no-limits", no_limits,
        "--urdf: design without the URDF's joint limits (by default ftk_design applies them)");
    if (CLI::Option* on = app.get_option_no_throw("--limits")) off->excludes(on);
  }

  /// Says on stderr, for a URDF robot, which chain was taken and (for a tool that applies a
  /// URDF's limits by default) whether the limits are on. Nothing for a DH table.
  void describe_robot(const std::string& tool, const Robot& robot) const {
    if (!robot.from_urdf()) return;
    std::cerr << tool << ": " << chain_line(robot) << '\n';
    if (!urdf_limits_by_default) return;
    if (!limits_on())
      std::cerr << tool << ": limits off (--no-limits)\n";
    else if (robot.table.has_limits())
      std::cerr << tool << ": limits on (from the URDF; --no-limits to ignore them)\n";
  }

  /// The path as the user gave it, for messages.
  const std::string& given() const { return urdf_path.empty() ? dh_path : urdf_path; }

  /// The configuration of `--q q_degrees` [rad], or the table's when it is blank. Throws
  /// UsageError for a bad angle or the wrong count.
  Eigen::VectorXd configuration(const std::string& q_degrees, const DhTable& table) const {
    if (CLI::detail::trim_copy(q_degrees).empty()) return table.configuration();
    const Eigen::VectorXd q = parse_degrees("--q", q_degrees);
    if (q.size() != table.dof())
      throw UsageError("--q has " + std::to_string(q.size()) + " angles, but " + given() + " has " +
                       std::to_string(table.dof()) + " joints");
    return q;
  }

#ifdef FTK_HAVE_URDF
  /// The chain of --base/--tip; a default tip the reader cannot choose (several ends, or a
  /// gripper's) says which option names it.
  urdf::Chain read_urdf_chain(const std::string& file) const {
    try {
      return urdf::read_chain(file, base_link, tip_link);
    } catch (const InvalidArgument& e) {
      static constexpr std::string_view kAsk = "name the tip link";
      const std::string_view what = e.what();
      if (tip_link.empty() && what.size() >= kAsk.size() &&
          what.substr(what.size() - kAsk.size()) == kAsk)
        throw InvalidArgument(std::string(what) + " with --tip");
      throw;
    }
  }
#endif

  /// Reads the robot. Throws UsageError when neither --dh nor --urdf was given (or --urdf in a
  /// build without URDF support), ParseError/InvalidArgument for a bad file (file:line:col).
  Robot load(const char* argv0, [[maybe_unused]] const std::string& tool) const {
    if (dh_path.empty() && urdf_path.empty())
      throw UsageError("give the robot with --dh FILE or --urdf FILE");
    Robot robot;
    if (!dh_path.empty()) {
      robot.file = resolve_data_file(dh_path, argv0);
      robot.table = io::read_dh_csv(robot.file);
      if (convention) robot.table.convention = *convention;
      robot.description = robot.file;
      return robot;
    }
#ifdef FTK_HAVE_URDF
    robot.file = resolve_data_file(urdf_path, argv0);
    const urdf::Chain chain = read_urdf_chain(robot.file);
    robot.table = urdf::to_dh_table(chain);
    robot.description = "the chain from link '" + chain.base_link + "' to link '" + chain.tip_link +
                        "' of " + robot.file + " (robot '" + chain.robot_name + "')";
    robot.robot_name = chain.robot_name;
    robot.base_link = chain.base_link;
    robot.tip_link = chain.tip_link;
    return robot;
#else
    throw UsageError("--urdf: this " + tool + " was built without URDF support");
#endif
  }

  /// --limits on a table that has none measures it unlimited; says so.
  void warn_unlimited(const std::string& tool, const DhTable& table) const {
    if (limits_on() && !table.has_limits())
      std::cerr << tool << ": " << (limits ? "--limits: " : "limits: ") << given()
                << " gives no joint limits; every joint is unlimited\n";
  }
};

/// Whether `x` and `y` name the same file, existing or not (the same path once made absolute
/// and normal, or the same file by another name: a symbolic or hard link).
inline bool same_file(const std::string& x, const std::string& y) {
  namespace fs = std::filesystem;
  std::error_code ec_x, ec_y, ec_same;
  const fs::path px = fs::weakly_canonical(fs::absolute(x, ec_x), ec_x);
  const fs::path py = fs::weakly_canonical(fs::absolute(y, ec_y), ec_y);
  return (!ec_x && !ec_y && px == py) || fs::equivalent(x, y, ec_same);
}

/// Throws UsageError when the output `path` of `option` is the input file `input` (`what`
/// names it: the robot file, ftk_map's locations file): the same path, or the same file by
/// another name (a symbolic or hard link). With `replaced_directory` (--out-dir, which replaces
/// the directory as a whole) a directory that holds `input`, or that exists and holds anything
/// but a tool's design_K.csv and design_K.urdf files, is refused too. Called before any work,
/// so that a mistake costs nothing.
inline void check_output_path(const std::string& option, const std::string& path,
                              const std::string& input, bool replaced_directory = false,
                              const std::string& what = "the robot file") {
  namespace fs = std::filesystem;
  if (path.empty() || input.empty()) return;
  std::error_code ec_in, ec_out, ec_same;
  const fs::path in = fs::weakly_canonical(fs::absolute(input, ec_in), ec_in);
  const fs::path out = fs::weakly_canonical(fs::absolute(path, ec_out), ec_out);
  const bool same = (!ec_in && !ec_out && in == out) || fs::equivalent(path, input, ec_same);
  if (same)
    throw UsageError(option + ": " + path + " is " + what + " " + input +
                     "; writing there would replace the input");
  if (!replaced_directory || ec_in || ec_out) return;
  if (std::mismatch(out.begin(), out.end(), in.begin(), in.end()).first == out.end())
    throw UsageError(option + ": " + path + " holds the robot file " + input +
                     "; the directory is replaced as a whole");
  std::error_code ec;
  if (!fs::is_directory(out, ec)) return;
  for (const fs::directory_entry& e : fs::directory_iterator(out, ec)) {
    const std::string name = e.path().filename().string();
    const std::size_t digits = name.find_first_not_of("0123456789", 7);
    const bool design_file = name.rfind("design_", 0) == 0 && digits != 7 &&
                             digits != std::string::npos &&
                             (name.compare(digits, std::string::npos, ".csv") == 0 ||
                              name.compare(digits, std::string::npos, ".urdf") == 0);
    if (!design_file)
      throw UsageError(option + ": " + path + " exists and holds " + name +
                       ", which is not a design file; the directory is replaced as a whole: "
                       "name a new one, or one that holds earlier designs only");
  }
}

/// Throws OutputError unless the output `path` of `option` could be written now (for --out-dir,
/// `directory`: the directory replaced as a whole): io::check_writable. Called before any work,
/// so that a run never ends in results it cannot keep.
inline void check_output_writable(const std::string& option, const std::string& path,
                                  bool directory = false) {
  if (path.empty()) return;
  try {
    io::check_writable(path, directory);
  } catch (const ParseError& e) {
    throw OutputError(option + ": " + e.what());
  }
}

/// Writes `text` to `path` atomically, or to standard output when path is empty.
/// Throws OutputError when it cannot.
inline void write_output(const std::string& path, const std::string& text) {
  try {
    if (!path.empty()) {
      io::write_file_atomically(path, text);
      return;
    }
  } catch (const ParseError& e) {
    throw OutputError(e.what());
  }
  std::cout << text << std::flush;
  if (!std::cout) throw OutputError("cannot write to standard output");
}

/// The exit code of a failure other than a usage error: a bad input file or robot, an output
/// that could not be written, else a bug.
inline int exit_code(const std::exception& e) {
  if (dynamic_cast<const ParseError*>(&e) || dynamic_cast<const InvalidArgument*>(&e))
    return kExitInput;
  if (dynamic_cast<const OutputError*>(&e)) return kExitOutput;
  return kExitInternal;
}

/// Parses the command line into `app` and runs `body`: --help and --version print and exit 0;
/// what the parser or the body throws becomes `<tool>: <what>` on stderr and an exit code.
template <typename Body>
int run_tool(const char* tool, CLI::App& app, int argc, char** argv, Body&& body) {
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
      throw UsageError(e.what());
    }
    return body();
  } catch (const UsageError& e) {
    std::cerr << tool << ": " << e.what() << "\nRun with --help for more information.\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    const int code = exit_code(e);
    std::cerr << tool << ": " << (code == kExitInternal ? "internal error: " : "") << e.what()
              << '\n';
    return code;
  } catch (...) {
    std::cerr << tool << ": internal error\n";
    return kExitInternal;
  }
}

/// A tool's whole main(): its CLI11 app with the description, --version and the exit-code
/// footer, the options of `Options` (a type with add_options(CLI::App&) and kUsageErrors, the
/// usage errors its tool can raise, for the footer), and run(options, argv0) under run_tool.
template <typename Options, typename Run>
int tool_main(const char* tool, const char* description, int argc, char** argv, Run&& run) {
  CLI::App app{description, tool};
  app.set_version_flag("--version", std::string(tool) + " " + FTK_VERSION_STRING);
  Options options;
  options.add_options(app);
  app.footer(exit_code_help(Options::kUsageErrors));
  return run_tool(tool, app, argc, argv, [&] { return run(options, argv[0]); });
}

}  // namespace ftk::app
