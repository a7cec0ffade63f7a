// The serial chain of a URDF robot between a base link and a tip link (docs/theory.md §5).
//
// URDF conventions: a joint's <origin> is the transform from its parent link's frame to the
// joint frame; the child link's frame is the joint frame turned by q about the joint's <axis>
// (given in the joint frame). So, with the fixed joints folded into their neighbours,
//
//   T_base→tip(q) = Π_i [ origin_i · Rot(axis_i, q_i) ] · tip,
//
// where origin_i runs from the previous revolute joint's child link (or the base link) to joint
// i's frame and `tip` from the last revolute joint's child link to the tip link.
//
// Revolute and continuous joints are the chain's joints; fixed joints fold in; prismatic,
// planar, floating and mimic joints on the chain are errors that name the joint and its line.
// Defaults: the base is the root link; the tip is the single end of the tree below the base
// reached through revolute, continuous and fixed joints (branches beyond other joint types, such
// as prismatic gripper fingers, end where they start; a fixed frame hanging off an inner link
// of the same arm is not an end). A default tip is never a gripper's finger or jaw: when the end
// is reached through a revolute gripper joint (one named like a finger, jaw, gripper or claw,
// or whose child link is, or one that another joint mimics, as a gripper's driven fingers do),
// the tip must be named, and the error lists the links where the arm ends before the gripper
// beside the ends found.
//
// Errors: a file that cannot be read or is not a valid URDF, or a chain ftk cannot model, is a
// ParseError `robot.urdf:LINE:COL: error: ...`, with the position TinyXML gives the element;
// base/tip names that do not fit the file (unknown, not below the base, ambiguous default tip)
// are InvalidArgument `robot.urdf: error: ...`. No input can crash the reader: the text passes
// the limits of ftk/error.hpp and detail/xml_guard.hpp before TinyXML parses it, the joints
// must form a tree (checked on the document and on urdfdom's model), every walk over the tree
// is a loop over each link once, and a chain has at most kMaxJoints joints, each <origin>
// within kMaxLength.
// This header (with the other headers of ftk/urdf/) is the only place that includes urdfdom.
#pragma once

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "ftk/detail/enum_names.hpp"
#include "ftk/error.hpp"
#include "ftk/io/text_file.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/urdf/detail/document.hpp"
#include "ftk/urdf/detail/xml_guard.hpp"

namespace ftk::urdf {

/// One revolute (or continuous) joint of the chain.
struct ChainJoint {
  std::string name;
  int line = 0;  ///< where `<joint name="...">` stands in the file (0 when unknown)
  int column = 0;
  /// Previous joint's child link (or the base link) → this joint's frame, fixed joints folded in.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit axis in the joint frame
  double lower = -kInf;  ///< limits on q [rad]; ±inf for a continuous joint
  double upper = kInf;
  bool continuous = false;
};

/// The serial revolute chain from base_link to tip_link.
struct Chain {
  std::string file;        ///< how errors name the source
  std::string robot_name;  ///< <robot name="...">
  std::string base_link;
  std::string tip_link;
  std::vector<ChainJoint> joints;
  /// Last joint's child link → tip link (the fixed joints beyond the last revolute joint).
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();

  int dof() const { return static_cast<int>(joints.size()); }
};

/// Pose of the tip link in the base link's frame at joint angles q (the URDF's own
/// kinematics; the DH model converted from the chain must agree with it).
inline Eigen::Isometry3d chain_pose(const Chain& chain, const Eigen::VectorXd& q) {
  if (q.size() != chain.dof())
    throw InvalidArgument("ftk::urdf::chain_pose: the chain has " + std::to_string(chain.dof()) +
                          " joints, q has " + std::to_string(q.size()));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < chain.dof(); ++i)
    T = T * chain.joints[i].origin * Eigen::AngleAxisd(q[i], chain.joints[i].axis);
  return T * chain.tip;
}

namespace detail {

/// Collects urdfdom's console_bridge messages while it parses, so that they become the reason
/// of a ParseError instead of lines on stderr. console_bridge's handler is global: one capture
/// at a time.
class LogCapture : public console_bridge::OutputHandler {
 public:
  LogCapture() : lock_(mutex()) { console_bridge::useOutputHandler(this); }
  ~LogCapture() override { console_bridge::restorePreviousOutputHandler(); }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
};

inline Eigen::Isometry3d to_isometry(const ::urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  T.linear() = quat.normalized().toRotationMatrix();
  T.translation() << p.position.x, p.position.y, p.position.z;
  return T;
}

inline const char* joint_type_name(int type) {
  static constexpr ftk::detail::EnumName<int> kNames[] = {
      {::urdf::Joint::REVOLUTE, "revolute"},   {::urdf::Joint::CONTINUOUS, "continuous"},
      {::urdf::Joint::PRISMATIC, "prismatic"}, {::urdf::Joint::FLOATING, "floating"},
      {::urdf::Joint::PLANAR, "planar"},       {::urdf::Joint::FIXED, "fixed"}};
  return ftk::detail::name_of(kNames, type, "unknown");
}

/// A joint ftk models: revolute or continuous and not driven by another joint.
inline bool is_arm_joint(const ::urdf::Joint& j) {
  return (j.type == ::urdf::Joint::REVOLUTE || j.type == ::urdf::Joint::CONTINUOUS) && !j.mimic;
}
/// A joint a chain may pass through: an arm joint or a fixed one.
inline bool is_chain_joint(const ::urdf::Joint& j) {
  return is_arm_joint(j) || (j.type == ::urdf::Joint::FIXED && !j.mimic);
}

/// The text checks before any parser sees it: size, lines, NUL, UTF-8, depth (xml_guard.hpp).
/// Returns the text without a byte order mark.
inline std::string_view checked_urdf_text(std::string_view text, const std::string& file) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark
  io::check_text_limits(text, file, "a URDF file");
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) throw ParseError(file, 0, 0, "the file is empty");
  if (text[first] != '<')
    fail_at(text, first, file,
            "not an XML document (expected '<', found '" +
                printable(text.substr(first, ftk::detail::utf8_sequence_length(text, first))) +
                "')");
  check_xml_text(text, file);
  return text;
}

/// The names that urdfdom's message puts in [brackets] or 'quotes', if any.
inline std::vector<std::string> names_in_message(const std::string& msg) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < msg.size(); ++i) {
    const char open = msg[i];
    const char close = open == '[' ? ']' : open == '\'' ? '\'' : '\0';
    if (!close) continue;
    const std::size_t end = msg.find(close, i + 1);
    if (end == std::string::npos) break;
    names.push_back(msg.substr(i + 1, end - i - 1));
    i = end;
  }
  return names;
}

/// Turns a failed urdfdom parse into a ParseError at the element its message names.
[[noreturn]] inline void fail_parse(const Locator& where, const std::vector<std::string>& log) {
  std::string reason;
  for (const std::string& m : log) reason += (reason.empty() ? "" : "; ") + printable(m, 300);
  if (reason.empty()) reason = "urdfdom rejected the file";
  for (const std::string& m : log)
    for (const std::string& name : names_in_message(m))
      for (const char* tag : {"joint", "link", "material"})
        if (const TiXmlElement* e = where.find(tag, name)) where.fail(e, "invalid URDF: " + reason);
  where.fail(where.robot(), "invalid URDF: " + reason);
}

/// urdfdom's model of `text`, whose document `where` describes (it has a <robot> element and
/// its joints form a tree).
inline ::urdf::ModelInterfaceSharedPtr parse_model(std::string_view text, const Locator& where) {
  ::urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> log;
  {
    LogCapture capture;
    try {
      model = ::urdf::parseURDF(std::string(text));
    } catch (const std::exception& e) {
      capture.errors.push_back(e.what());
      model.reset();
    }
    log = capture.errors;
  }
  if (!model) fail_parse(where, log);
  return model;
}

/// urdfdom's links own their children, so a loop would leak as a shared_ptr cycle; the chain
/// copies out what it needs, and the links are cut apart on leaving.
struct CutLinks {
  ::urdf::ModelInterface& model;
  // A constructor of its own: with the deleted copy, C++20 no longer takes CutLinks{m} as
  // aggregate initialization.
  explicit CutLinks(::urdf::ModelInterface& m) : model(m) {}
  CutLinks(const CutLinks&) = delete;
  CutLinks& operator=(const CutLinks&) = delete;
  ~CutLinks() {
    for (auto& entry : model.links_) {
      entry.second->child_links.clear();
      entry.second->child_joints.clear();
    }
  }
};

/// The tree check of check_tree on urdfdom's own joints (what the chain is built from).
inline void check_model_tree(const ::urdf::ModelInterface& model, const Locator& where) {
  std::vector<JointEdge> edges;
  edges.reserve(model.joints_.size());
  for (const auto& entry : model.joints_) {
    const ::urdf::Joint& j = *entry.second;
    edges.push_back({j.name, j.parent_link_name, j.child_link_name, where.find("joint", j.name)});
  }
  check_tree(edges, where);
}

/// The links below a base (through joints of every type), parents before children, with what
/// lies below each.
struct SubTree {
  struct Node {
    const ::urdf::Link* link;
    std::size_t first_child = 0;   ///< index of the child of child_joints[0]
    bool arm_below = false;        ///< an arm joint somewhere below (any joints on the way)
    bool arm_below_chain = false;  ///< an arm joint below through arm and fixed joints only
  };
  std::vector<Node> nodes;
};

/// Each link below `base` once (a breadth-first pass), then what lies below each (a pass
/// back). The node count is bounded by the model's links even if the tree check were wrong.
inline SubTree subtree(const ::urdf::ModelInterface& model, const ::urdf::Link& base,
                       const Locator& where) {
  SubTree t;
  t.nodes.push_back({&base});
  for (std::size_t i = 0; i < t.nodes.size(); ++i) {
    t.nodes[i].first_child = t.nodes.size();
    for (const auto& j : t.nodes[i].link->child_joints) {
      const ::urdf::LinkConstSharedPtr c = model.getLink(j->child_link_name);
      if (!c || t.nodes.size() > model.links_.size())
        where.fail_joint(j->name, "joint '" + printable(j->name) +
                                      "' does not lead to a link of the tree (is it a cycle?)");
      t.nodes.push_back({c.get()});
    }
  }
  for (std::size_t i = t.nodes.size(); i-- > 0;) {
    SubTree::Node& n = t.nodes[i];
    for (std::size_t k = 0; k < n.link->child_joints.size(); ++k) {
      const ::urdf::Joint& j = *n.link->child_joints[k];
      const SubTree::Node& c = t.nodes[n.first_child + k];
      n.arm_below = n.arm_below || is_arm_joint(j) || c.arm_below;
      if (is_chain_joint(j))
        n.arm_below_chain = n.arm_below_chain || is_arm_joint(j) || c.arm_below_chain;
    }
  }
  return t;
}

/// An end of the arm below the base: a link with no arm or fixed joint below it, reached
/// through arm and fixed joints, with at least one arm joint on the way.
struct ArmEnd {
  std::size_t node;
  int arm_joints;
  std::size_t anchor;  ///< the node below the last arm joint on the way
};

/// The ends below node 0, depth first in the order of the URDF's joints (as a recursive walk
/// would meet them). A joint of another type with arm joints below it is an error.
inline std::vector<ArmEnd> arm_ends(const SubTree& t, const Locator& where) {
  struct Frame {
    std::size_t node, next;
    int arms;
    std::size_t anchor;
    bool leaf;
  };
  std::vector<ArmEnd> ends;
  std::vector<Frame> stack{{0, 0, 0, 0, true}};
  while (!stack.empty()) {
    Frame& f = stack.back();
    const ::urdf::Link& l = *t.nodes[f.node].link;
    if (f.next == l.child_joints.size()) {
      if (f.leaf && f.arms > 0) ends.push_back({f.node, f.arms, f.anchor});
      stack.pop_back();
      continue;
    }
    const ::urdf::Joint& j = *l.child_joints[f.next];
    const std::size_t c = t.nodes[f.node].first_child + f.next++;
    if (!is_chain_joint(j)) {
      if (t.nodes[c].arm_below)
        where.fail_joint(j.name, "joint '" + printable(j.name) + "' is " +
                                     (j.mimic ? "a mimic joint" : joint_type_name(j.type)) +
                                     " and the chain below link '" +
                                     printable(t.nodes[0].link->name) +
                                     "' continues through it; ftk models revolute, continuous "
                                     "and fixed joints only (choose a base link below it)");
      continue;
    }
    f.leaf = false;
    const bool arm = is_arm_joint(j);
    const Frame next{c, 0, f.arms + (arm ? 1 : 0), arm ? c : f.anchor, true};
    stack.push_back(next);
  }
  return ends;
}

/// True when `name` holds, ignoring case, a word that names a gripper's part.
inline bool named_like_gripper(const std::string& name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* word : {"finger", "jaw", "gripper", "claw"})
    if (lower.find(word) != std::string::npos) return true;
  return false;
}

/// Where a default end passes through a gripper: the gripper joint nearest the arm (of the
/// revolute gripper joints that end the path) and why it is one; `before` is the link where
/// the arm ends before the gripper (that joint's parent) and `arm_joints` the joints up to it.
struct GripperPart {
  std::string joint, why, before;
  int arm_joints = 0;
  explicit operator bool() const { return !joint.empty(); }
};

/// Why arm joint j is a gripper's, or "" when it is not.
inline std::string gripper_joint_reason(const ::urdf::Joint& j,
                                        const std::map<std::string, std::string>& mimicked_by) {
  if (named_like_gripper(j.name)) return "is named like a finger, jaw, gripper or claw";
  if (named_like_gripper(j.child_link_name))
    return "leads to link '" + printable(j.child_link_name) +
           "', named like a finger, jaw, gripper or claw";
  if (const auto m = mimicked_by.find(j.name); m != mimicked_by.end())
    return "drives the mimic joint '" + printable(m->second) + "', as a gripper's fingers do";
  return "";
}

/// Each joint that another joint mimics → that other joint.
inline std::map<std::string, std::string> mimicked_joints(const ::urdf::ModelInterface& model) {
  std::map<std::string, std::string> mimicked_by;
  for (const auto& entry : model.joints_)
    if (entry.second->mimic) mimicked_by.emplace(entry.second->mimic->joint_name, entry.first);
  return mimicked_by;
}

/// The gripper part at the end of the path from `base` to `tip` (`joints` arm joints on it), or
/// an empty one: the trailing revolute joints that are gripper joints, fixed joints between
/// them passed over.
inline GripperPart gripper_part(const ::urdf::ModelInterface& model, const ::urdf::Link& base,
                                const ::urdf::Link& tip, int joints,
                                const std::map<std::string, std::string>& mimicked_by) {
  GripperPart part;
  int arm = joints;
  std::size_t steps = 0;
  for (const ::urdf::Link* l = &tip; l != &base && l->parent_joint && steps <= model.links_.size();
       l = l->getParent().get(), ++steps) {
    const ::urdf::Joint& j = *l->parent_joint;
    if (!is_arm_joint(j)) continue;
    const std::string why = gripper_joint_reason(j, mimicked_by);
    if (why.empty()) break;
    --arm;
    part.joint = j.name;
    part.why = why;
    part.before = j.parent_link_name;
    part.arm_joints = arm;
  }
  return part;
}

/// The default tip: the single end of the arm below `base` that is not an inner frame of it (a
/// camera on link 3 ends a branch, but the arm goes on below link 3) and not a gripper's.
inline ::urdf::LinkConstSharedPtr default_tip(const ::urdf::ModelInterface& model,
                                              const ::urdf::Link& base, const Locator& where) {
  const SubTree t = subtree(model, base, where);
  std::vector<ArmEnd> tips;
  for (const ArmEnd& e : arm_ends(t, where))
    if (!t.nodes[e.anchor].arm_below_chain) tips.push_back(e);
  if (tips.empty())
    where.fail(where.find("link", base.name),
               "no revolute or continuous joint below link '" + printable(base.name) + "'");
  // Only the ends a message lists are looked at (each a walk up its path), so that a tree of
  // many ends costs no more than the ends' list.
  const std::map<std::string, std::string> mimicked_by = mimicked_joints(model);
  std::vector<GripperPart> grippers;
  bool any_gripper = false;
  for (std::size_t k = 0; k < tips.size() && k < 20; ++k) {
    const ArmEnd& e = tips[k];
    grippers.push_back(gripper_part(model, base, *t.nodes[e.node].link, e.arm_joints, mimicked_by));
    any_gripper = any_gripper || grippers.back();
  }
  if (tips.size() == 1 && !any_gripper) return model.getLink(t.nodes[tips.front().node].link->name);
  // The candidates: the links where the arm ends before a gripper, then the ends themselves.
  std::vector<std::string> before;
  std::string list;
  for (const GripperPart& g : grippers)
    if (g && g.arm_joints > 0 &&
        std::find(before.begin(), before.end(), g.before) == before.end()) {
      before.push_back(g.before);
      list += std::string(list.empty() ? "" : ", ") + "'" + printable(g.before) + "' (" +
              std::to_string(g.arm_joints) + " joints, where the arm ends before the gripper)";
    }
  for (std::size_t k = 0; k < tips.size() && k < 20; ++k)
    list += std::string(list.empty() ? "" : ", ") + "'" +
            printable(t.nodes[tips[k].node].link->name) + "' (" +
            std::to_string(tips[k].arm_joints) + " joints" +
            (grippers[k] ? ", through the gripper joint '" + printable(grippers[k].joint) + "'"
                         : std::string()) +
            ")";
  if (tips.size() > 20) list += ", ...";
  if (tips.size() > 1)
    where.fail_argument("the tip link is ambiguous: the tree below '" + printable(base.name) +
                        "' has " + std::to_string(tips.size()) + " ends: " + list +
                        "; name the tip link");
  where.fail_argument("the default tip '" + printable(t.nodes[tips.front().node].link->name) +
                      "' is a gripper's: joint '" + printable(grippers.front().joint) + "' " +
                      grippers.front().why +
                      ", and a gripper's finger is not an arm's tip; candidate ends: " + list +
                      "; name the tip link");
  return nullptr;
}

/// The sorted names of the model's links (for messages).
inline std::vector<std::string> link_names(const ::urdf::ModelInterface& model) {
  std::vector<std::string> names;
  for (const auto& entry : model.links_) names.push_back(entry.first);
  return names;
}

/// The joints from `base` down to `tip`, in that order.
inline std::vector<::urdf::JointConstSharedPtr> joint_path(const ::urdf::ModelInterface& model,
                                                           const ::urdf::LinkConstSharedPtr& base,
                                                           const ::urdf::LinkConstSharedPtr& tip,
                                                           const Locator& where) {
  const std::size_t max_steps = model.links_.size();
  std::vector<::urdf::JointConstSharedPtr> path;
  for (::urdf::LinkConstSharedPtr l = tip; l != base; l = l->getParent()) {
    if (!l->parent_joint || path.size() > max_steps) {
      std::size_t steps = 0;
      for (::urdf::LinkConstSharedPtr b = base; b && steps <= max_steps;
           b = b->getParent(), ++steps)
        if (b == tip)
          where.fail_argument("the tip link '" + printable(tip->name) +
                              "' is above the base link '" + printable(base->name) +
                              "', not below it (swap them?)");
      where.fail_argument("the tip link '" + printable(tip->name) +
                          "' is not below the base link '" + printable(base->name) +
                          "' (their tree's root is '" + printable(l->name) + "')");
    }
    path.push_back(l->parent_joint);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

/// Why joint j cannot be on a chain, or "" when it can.
inline std::string unsupported_joint(const ::urdf::Joint& j, const Chain& chain) {
  if (is_chain_joint(j)) return "";
  const std::string where = " (it lies on the chain from '" + printable(chain.base_link) +
                            "' to '" + printable(chain.tip_link) +
                            "'; choose base and tip links that leave it out)";
  if (j.mimic)
    return "joint '" + printable(j.name) + "' mimics joint '" + printable(j.mimic->joint_name) +
           "'; ftk models independent revolute joints only" + where;
  return "joint '" + printable(j.name) + "' is " + joint_type_name(j.type) +
         "; ftk models revolute, continuous and fixed joints only" + where;
}

/// The revolute or continuous joint j of the chain, `origin` from the previous joint's child
/// link to j's frame.
inline ChainJoint chain_joint(const ::urdf::Joint& j, const Eigen::Isometry3d& origin,
                              const Locator& where) {
  const std::string joint = "joint '" + printable(j.name) + "'";
  ChainJoint cj;
  cj.name = j.name;
  if (const TiXmlElement* e = where.find("joint", j.name)) {
    cj.line = e->Row();
    cj.column = e->Column();
  }
  cj.origin = origin;
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (!axis.allFinite() || axis.norm() < 1e-12)
    where.fail_joint(j.name,
                     joint + " has a zero or non-finite <axis> (" + std::to_string(axis.x()) + " " +
                         std::to_string(axis.y()) + " " + std::to_string(axis.z()) + ")",
                     "axis");
  cj.axis = axis.normalized();
  cj.continuous = j.type == ::urdf::Joint::CONTINUOUS;
  if (cj.continuous) return cj;
  if (!j.limits) where.fail_joint(j.name, joint + " is revolute but has no <limit>");
  cj.lower = j.limits->lower;
  cj.upper = j.limits->upper;
  if (!std::isfinite(cj.lower) || !std::isfinite(cj.upper) || cj.lower > cj.upper)
    where.fail_joint(j.name,
                     joint + " has the limits lower " + std::to_string(cj.lower) + ", upper " +
                         std::to_string(cj.upper) + " (they must be finite with lower <= upper)",
                     "limit");
  return cj;
}

/// Fills chain.joints and chain.tip from the path: fixed joints fold into the next origin.
inline void fold_path(const std::vector<::urdf::JointConstSharedPtr>& path, Chain& chain,
                      const Locator& where) {
  Eigen::Isometry3d acc = Eigen::Isometry3d::Identity();
  for (const ::urdf::JointConstSharedPtr& j : path) {
    if (const std::string why = unsupported_joint(*j, chain); !why.empty())
      where.fail_joint(j->name, why);
    const ::urdf::Vector3& xyz = j->parent_to_joint_origin_transform.position;
    const Eigen::Isometry3d origin = to_isometry(j->parent_to_joint_origin_transform);
    if (!origin.matrix().allFinite())
      where.fail_joint(j->name, "joint '" + printable(j->name) + "' has a non-finite <origin>",
                       "origin");
    if (std::max({std::abs(xyz.x), std::abs(xyz.y), std::abs(xyz.z)}) > kMaxLength)
      where.fail_joint(j->name,
                       "joint '" + printable(j->name) + "' has an <origin> xyz beyond " +
                           std::to_string(static_cast<long>(kMaxLength)) +
                           " m; ftk accepts lengths up to that (larger ones overflow the "
                           "kinematics)",
                       "origin");
    acc = acc * origin;
    if (j->type == ::urdf::Joint::FIXED) continue;
    if (chain.dof() == kMaxJoints)
      where.fail_joint(
          j->name, "the chain from '" + printable(chain.base_link) + "' to '" +
                       printable(chain.tip_link) + "' has more than " + std::to_string(kMaxJoints) +
                       " revolute joints; ftk models at most " + std::to_string(kMaxJoints));
    chain.joints.push_back(chain_joint(*j, acc, where));
    acc.setIdentity();
  }
  chain.tip = acc;
}

}  // namespace detail

/// The chain from base_link to tip_link of the URDF `text` (empty names: the defaults described
/// at the top of this header). `file` names the source in errors.
inline Chain parse_chain(std::string_view text, const std::string& file,
                         const std::string& base_link = "", const std::string& tip_link = "") {
  text = detail::checked_urdf_text(text, file);
  const std::string owned(text);
  const std::unique_ptr<TiXmlDocument> doc = detail::parse_document(owned, file);
  const detail::Locator where(*doc, file);
  if (!where.robot()) {
    const TiXmlElement* root = where.document_element();
    where.fail(root, root ? "the document element is <" + printable(root->ValueStr()) +
                                ">, expected <robot>"
                          : "no <robot> element");
  }
  detail::check_tree(where.edges(), where);
  const ::urdf::ModelInterfaceSharedPtr model = detail::parse_model(owned, where);
  const detail::CutLinks cut_links{*model};
  detail::check_model_tree(*model, where);

  Chain chain;
  chain.file = file;
  chain.robot_name = model->getName();
  const ::urdf::LinkConstSharedPtr base =
      base_link.empty() ? model->getRoot() : model->getLink(base_link);
  if (!base)
    where.fail_argument("no link named '" + printable(base_link) + "' for the base (links: " +
                        detail::quoted_list(detail::link_names(*model)) + ")");
  ::urdf::LinkConstSharedPtr tip;
  if (!tip_link.empty()) {
    tip = model->getLink(tip_link);
    if (!tip)
      where.fail_argument("no link named '" + printable(tip_link) + "' for the tip (links: " +
                          detail::quoted_list(detail::link_names(*model)) + ")");
  } else {
    tip = detail::default_tip(*model, *base, where);
  }
  if (tip == base)
    where.fail_argument("the base and the tip are the same link '" + printable(base->name) + "'");
  const std::vector<::urdf::JointConstSharedPtr> path =
      detail::joint_path(*model, base, tip, where);
  chain.base_link = base->name;
  chain.tip_link = tip->name;
  detail::fold_path(path, chain, where);
  if (chain.joints.empty())
    where.fail(where.find("link", chain.tip_link),
               "no revolute or continuous joint between link '" + printable(chain.base_link) +
                   "' and link '" + printable(chain.tip_link) + "'");
  return chain;
}

/// Reads a URDF file and extracts its chain (see parse_chain).
inline Chain read_chain(const std::string& path, const std::string& base_link = "",
                        const std::string& tip_link = "") {
  return parse_chain(io::read_text_file(path, "a URDF file"), path, base_link, tip_link);
}

}  // namespace ftk::urdf
