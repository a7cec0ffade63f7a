// Chain extraction from URDF (ftk/urdf/chain.hpp): defaults, fixed joints, limits, and every
// malformed or unsupported input with its message, exception type and position.
#include "ftk/urdf/chain.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "urdf/urdf_test_support.hpp"

namespace ftk_test {

using ftk::InvalidArgument;
using ftk::ParseError;
using ftk::urdf::Chain;
using ftk::urdf::parse_chain;
using ftk::urdf::read_chain;

const std::string kAwkward = FTK_TEST_DATA_DIR "/urdf/awkward.urdf";

// Runs f, which must throw ParseError at (line, column) whose message holds every `parts`.
void expect_parse_error(const std::function<void()>& f, int line, int column,
                        const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const ParseError& e) {
    if (line >= 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
    if (column >= 0) {
      EXPECT_EQ(e.column(), column) << e.what();
    }
    for (const std::string& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
          << "'" << p << "' not in: " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ParseError: " << e.what();
  }
}

void expect_invalid_argument(const std::function<void()>& f,
                             const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const InvalidArgument& e) {
    for (const std::string& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
          << "'" << p << "' not in: " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InvalidArgument: " << e.what();
  }
}

// A small URDF: <robot> on line 1, then one element per line.
std::string robot(const std::vector<std::string>& lines) {
  std::string s = "<robot name=\"r\">\n";
  for (const std::string& l : lines) s += l + "\n";
  return s + "</robot>\n";
}
std::string link(const std::string& name) { return "<link name=\"" + name + "\"/>"; }
std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& extra = "") {
  std::string s = "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
                  "\"/><child link=\"" + child + "\"/>" + extra;
  if (type == "revolute" || type == "prismatic")
    s += "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
  return s + "</joint>";
}

TEST(UrdfChain, AwkwardDefaultsToRootAndTcp) {
  const Chain c = read_chain(kAwkward);
  EXPECT_EQ(c.robot_name, "awkward");
  EXPECT_EQ(c.base_link, "world");
  // The prismatic fingers below the tcp end their branches; the camera on l3 is an inner
  // frame of the same arm, not another end.
  EXPECT_EQ(c.tip_link, "tcp");
  ASSERT_EQ(c.dof(), 7);
  const std::vector<std::string> names = {"j1", "j2", "j3", "j4", "j5", "j6", "j7"};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(c.joints[i].name, names[i]);
  // Line of the real <joint name="j1"> (not the comment, not the transmission's <joint>).
  EXPECT_EQ(c.joints[0].line, 21);
  EXPECT_EQ(c.joints[0].column, 3);
  // Limits: revolute as written, continuous unlimited.
  EXPECT_DOUBLE_EQ(c.joints[1].lower, -1.5);
  EXPECT_DOUBLE_EQ(c.joints[1].upper, 2.0);
  EXPECT_TRUE(c.joints[3].continuous);
  EXPECT_EQ(c.joints[3].lower, -ftk::kInf);
  EXPECT_EQ(c.joints[3].upper, ftk::kInf);
  // The unnormalised axis comes out unit; the fixed mount folds into joint 1's origin.
  EXPECT_NEAR(c.joints[4].axis.norm(), 1.0, 1e-15);
  const Eigen::Isometry3d mount_j1 =
      ftk::xyz_rpy(0.1, -0.2, 0.3, 0.3, -0.2, 0.5) * ftk::xyz_rpy(0, 0, 0.2, 0, 0, 0);
  EXPECT_TRUE(ftk_test::near(c.joints[0].origin.matrix(), mount_j1.matrix(), 1e-15));
}

TEST(UrdfChain, PoseMatchesReference) {
  const std::string text = ftk_test::read_text(kAwkward);
  const Chain c = parse_chain(text, "awkward.urdf");
  const ftk_test::ReferenceChain ref(text, "world", "tcp");
  ASSERT_EQ(ref.dof(), c.dof());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-3.2, 3.2);
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = U(rng);
    EXPECT_TRUE(ftk_test::near(ftk::urdf::chain_pose(c, q).matrix(), ref.pose(q), 1e-14));
  }
  EXPECT_THROW(ftk::urdf::chain_pose(c, Eigen::VectorXd::Zero(3)), InvalidArgument);
}

TEST(UrdfChain, ExplicitBaseAndTip) {
  const Chain c = read_chain(kAwkward, "l2", "l6");
  EXPECT_EQ(c.dof(), 4);  // j3 … j6
  EXPECT_EQ(c.joints.front().name, "j3");
  EXPECT_EQ(c.joints.back().name, "j6");
  EXPECT_TRUE(c.tip.isApprox(Eigen::Isometry3d::Identity()));
  // A tip inside the tool frames keeps the fixed joints up to it.
  const Chain f = read_chain(kAwkward, "", "flange");
  EXPECT_EQ(f.dof(), 7);
  EXPECT_NEAR(f.tip.translation().z(), 0.08, 1e-15);
}

// Positions are TinyXML's: a commented-out joint, a joint inside CDATA and a transmission's
// <joint> are not the joint; a tab counts as one column.
TEST(UrdfChain, PositionsComeFromTheParsedDocument) {
  const std::string text =
      "<?xml version='1.0'?>\n<!-- <joint name='j' type='fixed'> -->\n<robot name='a&amp;b'>\n"
      "<link name='x'/><link name='y'/><![CDATA[<joint name='j'/>]]>\n"
      "<transmission name='t'><joint name='j'/></transmission>\n"
      "\t<joint name=\"j\" type='continuous'><parent link='x'/><child link='y'/></joint>\n"
      "</robot>";
  const Chain c = parse_chain(text, "pos.urdf");
  EXPECT_EQ(c.robot_name, "a&b");
  ASSERT_EQ(c.dof(), 1);
  EXPECT_EQ(c.joints[0].line, 6);
  EXPECT_EQ(c.joints[0].column, 2);
}

// ---- malformed and unsupported input --------------------------------------------------------

TEST(UrdfChainErrors, MissingFileOrDirectory) {
  expect_parse_error([] { read_chain("/nonexistent/robot.urdf"); }, 0, 0,
                     {"/nonexistent/robot.urdf: error: no such file"});
  expect_parse_error([] { read_chain(FTK_TEST_DATA_DIR "/urdf"); }, 0, 0,
                     {"/urdf: error: is a directory, not a URDF file"});
}

TEST(UrdfChainErrors, EmptyFile) {
  expect_parse_error([] { parse_chain(" \n\t\n", "e.urdf"); }, 0, 0,
                     {"e.urdf: error: the file is empty"});
}

TEST(UrdfChainErrors, NotXml) {
  expect_parse_error([] { parse_chain("\n  alpha_deg,a_m,d_m,theta_deg\n", "x.urdf"); }, 2, 3,
                     {"x.urdf:2:3: error: not an XML document", "found 'a'"});
  expect_parse_error([] { parse_chain(std::string("<robot\0>", 8), "b.urdf"); }, 1, 7,
                     {"b.urdf:1:7: error: binary data"});
}

TEST(UrdfChainErrors, MalformedXml) {
  expect_parse_error(
      [] {
        parse_chain("<robot name=\"r\">\n  <link name=\"a\">\n  </lnk>\n</robot>\n", "m.urdf");
      },
      3, -1, {"m.urdf:3:", "malformed XML"});
}

TEST(UrdfChainErrors, NoRobotElement) {
  expect_parse_error(
      [] { parse_chain("<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"/>\n", "s.urdf"); }, 2, 1,
      {"s.urdf:2:1: error: the document element is <sdf>, expected <robot>"});
}

TEST(UrdfChainErrors, InvalidUrdfPointsAtTheElement) {
  // urdfdom's own complaint (revolute without <limit>), placed at the joint.
  const std::string text = robot({link("a"), link("b"),
                                  "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
                                  "<child link=\"b\"/></joint>"});
  expect_parse_error([&] { parse_chain(text, "l.urdf"); }, 4, 1,
                     {"l.urdf:4:1: error: invalid URDF", "[j]", "does not specify limits"});
  // Two roots: no joint to point at, so the <robot> element.
  // Two roots: the first one urdfdom names.
  expect_parse_error(
      [&] {
        parse_chain(robot({link("a"), link("b")}), "t.urdf");
      },
      2, 1, {"t.urdf:2:1: error: invalid URDF", "Two root links found"});
}

TEST(UrdfChainErrors, UnknownLinks) {
  expect_invalid_argument([] { read_chain(kAwkward, "nope"); },
                          {"awkward.urdf: error: no link named 'nope' for the base", "'l1'"});
  expect_invalid_argument([] { read_chain(kAwkward, "", "hand"); },
                          {"no link named 'hand' for the tip", "'tcp'"});
}

TEST(UrdfChainErrors, BranchWithoutUniqueTip) {
  const std::string text =
      robot({link("base"), link("l"), link("r"), link("l2"), link("r2"),
             joint("jl", "continuous", "base", "l"), joint("jl2", "continuous", "l", "l2"),
             joint("jr", "continuous", "base", "r"), joint("jr2", "continuous", "r", "r2")});
  expect_invalid_argument([&] { parse_chain(text, "y.urdf"); },
                          {"y.urdf: error: the tip link is ambiguous", "'l2' (2 joints)",
                           "'r2' (2 joints)", "name the tip link"});
  EXPECT_EQ(parse_chain(text, "y.urdf", "", "r2").dof(), 2);
  // Two tool frames after the same last joint are two ends as well.
  const std::string tools =
      robot({link("base"), link("l"), link("t1"), link("t2"), joint("j", "continuous", "base", "l"),
             joint("f1", "fixed", "l", "t1"), joint("f2", "fixed", "l", "t2")});
  expect_invalid_argument([&] { parse_chain(tools, "t.urdf"); }, {"'t1' (1 joints)", "'t2'"});
}

TEST(UrdfChainErrors, PrismaticJointInTheChain) {
  // Named with its line, whether the tip is given or found.
  const std::string text =
      robot({link("a"), link("b"), link("c"), joint("j1", "continuous", "a", "b"),
             joint("slide", "prismatic", "b", "c", "<axis xyz=\"0 0 1\"/>")});
  expect_parse_error([&] { parse_chain(text, "p.urdf", "", "c"); }, 6, 1,
                     {"p.urdf:6:1: error: joint 'slide' is prismatic",
                      "revolute, continuous and fixed joints only"});
  // Default tip: the chain ends before it (a gripper's fingers), so this is a 1-joint arm...
  EXPECT_EQ(parse_chain(text, "p.urdf").tip_link, "b");
  // ...unless revolute joints follow it: then it lies inside the arm.
  const std::string rail =
      robot({link("a"), link("b"), link("c"), joint("rail", "prismatic", "a", "b"),
             joint("j1", "continuous", "b", "c")});
  expect_parse_error([&] { parse_chain(rail, "rail.urdf"); }, 5, 1,
                     {"joint 'rail' is prismatic", "continues through it", "base link below"});
  EXPECT_EQ(parse_chain(rail, "rail.urdf", "b").dof(), 1);
}

TEST(UrdfChainErrors, FloatingPlanarAndMimicJoints) {
  for (const std::string type : {"floating", "planar"}) {
    const std::string text = robot({link("a"), link("b"), link("c"), joint("free", type, "a", "b"),
                                    joint("j1", "continuous", "b", "c")});
    expect_parse_error([&] { parse_chain(text, "f.urdf", "", "c"); }, 5, 1,
                       {"joint 'free' is " + type});
  }
  const std::string mimic =
      robot({link("a"), link("b"), link("c"), joint("j1", "continuous", "a", "b"),
             joint("j2", "continuous", "b", "c", "<mimic joint=\"j1\" multiplier=\"2\"/>")});
  expect_parse_error([&] { parse_chain(mimic, "mimic.urdf", "", "c"); }, 6, 1,
                     {"mimic.urdf:6:1: error: joint 'j2' mimics joint 'j1'"});
}

TEST(UrdfChainErrors, ZeroAxis) {
  const std::string text =
      "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/>\n"
      "<joint name=\"j\" type=\"continuous\">\n  <parent link=\"a\"/><child link=\"b\"/>\n"
      "  <axis xyz=\"0 0 0\"/>\n</joint>\n</robot>\n";
  expect_parse_error([&] { parse_chain(text, "z.urdf"); }, 5, 3,
                     {"z.urdf:5:3: error: joint 'j' has a zero or non-finite <axis>"});
}

TEST(UrdfChainErrors, BadLimits) {
  const std::string text =
      robot({link("a"), link("b"),
             "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
             "<limit lower=\"2\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"});
  expect_parse_error([&] { parse_chain(text, "lim.urdf"); }, 4, -1,
                     {"joint 'j' has the limits lower 2", "lower <= upper"});
}

TEST(UrdfChainErrors, TipNotBelowBase) {
  expect_invalid_argument([] { read_chain(kAwkward, "l5", "l2"); },
                          {"the tip link 'l2' is above the base link 'l5'"});
  expect_invalid_argument([] { read_chain(kAwkward, "camera", "l7"); },
                          {"the tip link 'l7' is not below the base link 'camera'"});
  expect_invalid_argument([] { read_chain(kAwkward, "l3", "l3"); },
                          {"the base and the tip are the same link 'l3'"});
}

TEST(UrdfChainErrors, NoRevoluteJoint) {
  expect_parse_error([] { read_chain(kAwkward, "l4", "l4b"); }, 52, 3,
                     {"no revolute or continuous joint between link 'l4' and link 'l4b'"});
  const std::string text = robot({link("a"), link("b"), joint("f", "fixed", "a", "b")});
  expect_parse_error([&] { parse_chain(text, "fixed.urdf"); }, 2, 1,
                     {"no revolute or continuous joint below link 'a'"});
}

TEST(UrdfChainErrors, Cycles) {
  // urdfdom accepts a link with two parents (keeping the last) and loops away from the root.
  const std::string two_parents =
      robot({link("a"), link("b"), link("c"), joint("j1", "continuous", "a", "b"),
             joint("j2", "continuous", "b", "c"), joint("j3", "continuous", "c", "b")});
  expect_parse_error([&] { parse_chain(two_parents, "c.urdf"); }, 7, 1,
                     {"link 'b' is the child of joint 'j1' and of joint 'j3'", "tree"});
  const std::string self_loop = robot({link("r"), link("a"), joint("j0", "continuous", "r", "a"),
                                       joint("j", "continuous", "a", "a")});
  expect_parse_error([&] { parse_chain(self_loop, "s.urdf"); }, 5, 1,
                     {"joint 'j' connects link 'a' to itself"});
  // Also where no root is left (which urdfdom refuses, leaking the loop).
  expect_parse_error(
      [&] {
        parse_chain(robot({link("a"), joint("j", "continuous", "a", "a")}), "n.urdf");
      },
      3, 1, {"n.urdf:3:1: error: joint 'j' connects link 'a' to itself"});
  const std::string ring = robot({link("a"), link("b"), joint("j1", "continuous", "a", "b"),
                                  joint("j2", "continuous", "b", "a")});
  expect_parse_error([&] { parse_chain(ring, "ring.urdf"); }, -1, 1,
                     {"form a cycle", "'j1'", "'j2'"});
  const std::string detached =
      robot({link("a"), link("b"), link("c"), joint("j2", "continuous", "b", "c"),
             joint("j3", "continuous", "c", "b")});
  expect_parse_error([&] { parse_chain(detached, "d.urdf", "b", "c"); }, -1, 1,
                     {"form a cycle", "'j2'", "'j3'"});
}

// ---- default tips that would be a gripper's finger or jaw ---------------------------------------

TEST(UrdfChainGripper, PandaLikeDefaultsToTheHand) {
  // panda_like.urdf: 7 revolute joints, fixed link8 and hand, two prismatic fingers (one a
  // mimic). The fingers end their branches, so the hand is the one end; the limits are the
  // file's <limit> values.
  const Chain c = read_chain(FTK_TEST_DATA_DIR "/urdf/panda_like.urdf");
  EXPECT_EQ(c.base_link, "panda_link0");
  EXPECT_EQ(c.tip_link, "panda_hand");
  ASSERT_EQ(c.dof(), 7);
  EXPECT_EQ(c.joints[6].name, "panda_joint7");
  EXPECT_DOUBLE_EQ(c.joints[3].lower, -3.0718);
  EXPECT_DOUBLE_EQ(c.joints[3].upper, -0.0698);
  EXPECT_DOUBLE_EQ(c.joints[5].lower, -0.0175);
  EXPECT_DOUBLE_EQ(c.joints[5].upper, 3.7525);
}

TEST(UrdfChainGripper, JawJointIsNeverTheDefaultTip) {
  // z1_like.urdf: 6 arm joints, a fixed gripperStator, then the revolute jointGripper to the
  // jaw gripperMover, the tree's only end.
  const std::string file = FTK_TEST_DATA_DIR "/urdf/z1_like.urdf";
  expect_invalid_argument(
      [&] { read_chain(file); },
      {"z1_like.urdf: error: the default tip 'gripperMover' is a gripper's: joint 'jointGripper' "
       "is named like a finger, jaw, gripper or claw",
       "candidate ends: 'gripperStator' (6 joints, where the arm ends before the gripper), "
       "'gripperMover' (7 joints, through the gripper joint 'jointGripper'); name the tip link"});
  // Named, either one is taken as asked.
  EXPECT_EQ(read_chain(file, "", "gripperStator").dof(), 6);
  EXPECT_EQ(read_chain(file, "", "link06").dof(), 6);
  EXPECT_EQ(read_chain(file, "", "gripperMover").dof(), 7);
}

TEST(UrdfChainGripper, JointNamedByItsChildLinkOrDrivingAMimic) {
  // The gripper joint's child is a jaw.
  const std::string jaw =
      robot({link("a"), link("b"), link("left_jaw"), joint("j1", "continuous", "a", "b"),
             joint("j2", "revolute", "b", "left_jaw")});
  expect_invalid_argument([&] { parse_chain(jaw, "jaw.urdf"); },
                          {"joint 'j2' leads to link 'left_jaw', named like a finger",
                           "'b' (1 joints, where the arm ends before the gripper)",
                           "'left_jaw' (2 joints, through the gripper joint 'j2')"});
  // No gripper word anywhere: the knuckle drives a mimic joint, as a linkage gripper's does.
  const std::string linkage = robot(
      {link("a"), link("b"), link("c"), link("k1"), link("k2"), joint("j1", "continuous", "a", "b"),
       joint("j2", "continuous", "b", "c"), joint("knuckle", "revolute", "c", "k1"),
       joint("knuckle_m", "revolute", "c", "k2", "<mimic joint=\"knuckle\"/>")});
  expect_invalid_argument([&] { parse_chain(linkage, "k.urdf"); },
                          {"the default tip 'k1' is a gripper's: joint 'knuckle' drives the "
                           "mimic joint 'knuckle_m'",
                           "'c' (2 joints, where the arm ends before the gripper)"});
  EXPECT_EQ(parse_chain(linkage, "k.urdf", "", "c").dof(), 2);
}

TEST(UrdfChainGripper, FramesNamedLikeAGripperAfterTheArmAreATip) {
  // Only joints count: a fixed tool frame named gripper_tcp adds none, so it is the tip (as the
  // iiwa's gripper_base and tcp are).
  const std::string text =
      robot({link("a"), link("b"), link("gripper_tcp"), joint("j1", "continuous", "a", "b"),
             joint("mount", "fixed", "b", "gripper_tcp")});
  const Chain c = parse_chain(text, "t.urdf");
  EXPECT_EQ(c.tip_link, "gripper_tcp");
  EXPECT_EQ(c.dof(), 1);
}

TEST(UrdfChainGripper, SeveralFingersListTheArmEndFirst) {
  const std::string text =
      robot({link("a"), link("b"), link("f1"), link("f2"), joint("j1", "continuous", "a", "b"),
             joint("finger_1", "revolute", "b", "f1"), joint("finger_2", "revolute", "b", "f2")});
  expect_invalid_argument(
      [&] { parse_chain(text, "f.urdf"); },
      {"the tip link is ambiguous: the tree below 'a' has 2 ends: 'b' (1 joints, where the arm "
       "ends before the gripper), 'f1' (2 joints, through the gripper joint 'finger_1'), 'f2' "
       "(2 joints, through the gripper joint 'finger_2'); name the tip link"});
}

}  // namespace ftk_test
