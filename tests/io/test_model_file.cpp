// JSON model files: round trips, hand-written files, every input defect by its
// message; and the DH -> POE conversion the files rely on.
#include "poecal/io/model_file.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/core/lie.hpp"
#include "poecal/core/model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace poecal {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr double kPi = M_PI;
constexpr double kTolerance = 1e-12;

// ---------------------------------------------------------------------------
// Helpers

/// Joint values well beyond the limits, so offsets and signs cannot hide
/// behind a small range.
Eigen::VectorXd random_q(const std::vector<JointType>& types, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-2 * kPi, 2 * kPi), travel(-1.0, 1.0);
  Eigen::VectorXd q(static_cast<Eigen::Index>(types.size()));
  for (std::size_t i = 0; i < types.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = types[i] == JointType::revolute ? angle(rng) : travel(rng);
  return q;
}

std::vector<JointType> joint_types(const Model& model) {
  std::vector<JointType> types;
  for (const Joint& j : model.joints) types.push_back(j.type);
  return types;
}

std::vector<JointType> joint_types(const DhTable& table) {
  std::vector<JointType> types;
  for (const DhJoint& j : table.joints) types.push_back(j.type);
  return types;
}

double pose_difference(const SE3& a, const SE3& b) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff(); }

SE3 pose(const Vec3& rotation_vector, const Vec3& position) { return {exp_so3(rotation_vector), position}; }

void expect_same_forward_kinematics(const Model& expected, const Model& actual, int samples) {
  ASSERT_EQ(expected.dof(), actual.dof());
  std::mt19937_64 rng(20240611);
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd q = random_q(joint_types(expected), rng);
    EXPECT_LE(pose_difference(forward_kinematics(expected, q), forward_kinematics(actual, q)), kTolerance)
        << "q = " << q.transpose();
  }
}

void expect_same_joints_and_home(const Model& expected, const Model& actual) {
  ASSERT_EQ(expected.dof(), actual.dof());
  for (std::size_t i = 0; i < expected.joints.size(); ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    EXPECT_EQ(expected.joints[i].type, actual.joints[i].type);
    EXPECT_LE((expected.joints[i].twist - actual.joints[i].twist).cwiseAbs().maxCoeff(), kTolerance);
    EXPECT_EQ(expected.joints[i].limits.lower, actual.joints[i].limits.lower);
    EXPECT_EQ(expected.joints[i].limits.upper, actual.joints[i].limits.upper);
  }
  EXPECT_LE(pose_difference(expected.home, actual.home), kTolerance);
}

/// The message of the InputError that parsing `text` as "robot.json" raises.
std::string parse_error_of(const std::string& text) {
  try {
    parse_model_json(text, "robot.json");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return {};
}

/// A standard-DH file with the given joints (a JSON array body).
std::string dh_file(const std::string& joints) { return R"({"convention": "dh", "joints": [)" + joints + "]}"; }

/// A POE file with the given joints and an identity home pose.
std::string poe_file(const std::string& joints) {
  return R"({"convention": "poe", "joints": [)" + joints +
         R"(], "home": {"position": [0, 0, 0], "quaternion": [1, 0, 0, 0]}})";
}

constexpr const char* kRevoluteDh = R"({"type": "revolute", "a": 0.1, "alpha": 0, "d": 0.2})";

/// A POE model with no DH table: axes not through the origin, a non-unit
/// prismatic direction, an axis along -z and a rotated home pose.
Model hand_made_poe_model() {
  Model m;
  m.name = "poe-arm";
  m.joints.push_back(revolute_joint({1, 2, 3}, {0.1, -0.2, 0.3}, {-2.5, 2.5}));
  m.joints.push_back(prismatic_joint({0, 1, 1}, {0.0, 0.4}));
  m.joints.push_back(revolute_joint({0, 0, -1}, {0.5, 0, 0}, {-kPi, kPi}));
  m.joints.push_back(revolute_joint({1, 0, 0}, {0, 0, 0.7}, {-1, 1}));
  m.home = pose({0.3, -2.0, 1.1}, {0.4, 0.5, 0.6});
  return m;
}

/// The MDH table of HandWrittenMdhFileMatchesTheDhChain, with prismatic joints,
/// signs -1, offsets and a base and tool pose.
DhTable hand_made_mdh_table() {
  DhTable t;
  t.convention = DhConvention::modified;
  t.joints = {{JointType::revolute, 0, 0, 0.3, 0.2, -1, {-kPi, kPi}},
              {JointType::prismatic, 0.1, -kPi / 2, 0.05, kPi / 2, -1, {0.0, 0.3}},
              {JointType::revolute, 0.4, kPi / 2, 0, -0.3, 1, {-2, 2}},
              {JointType::prismatic, 0, kPi / 2, 0.2, 0, 1, default_limits(JointType::prismatic)},
              {JointType::revolute, 0.02, -kPi / 2, 0.1, kPi, -1, default_limits(JointType::revolute)}};
  t.base = {rotation_from_quaternion(0.5, 0.5, 0.5, 0.5), {0.1, -0.2, 0.05}};
  t.tool = {rotation_from_quaternion(0.6, 0, 0.8, 0), {0, 0, 0.12}};
  return t;
}

/// A standard-DH table with a prismatic joint of sign -1 and base and tool poses.
DhTable hand_made_dh_table() {
  DhTable t;
  t.joints = {{JointType::revolute, 0.2, kPi / 2, 0.5, 0.1, -1, default_limits(JointType::revolute)},
              {JointType::prismatic, 0.05, -kPi / 2, 0.3, -kPi / 2, -1, {0.0, 0.5}},
              {JointType::revolute, 0.3, 0, 0, 0.7, 1, default_limits(JointType::revolute)},
              {JointType::revolute, 0, kPi, 0.15, 0, -1, default_limits(JointType::revolute)}};
  t.base = pose({0.1, 0.2, -0.3}, {1, 2, 0.5});
  t.tool = pose({-0.4, 0, 0.2}, {0.01, 0.02, 0.2});
  return t;
}

/// The first element of the array after `"key": [` in pretty-printed JSON.
double first_element_after(const std::string& text, const std::string& key) {
  const auto at = text.find("\"" + key + "\": [");
  if (at == std::string::npos) throw std::runtime_error("no key " + key);
  return std::stod(text.substr(text.find('[', at) + 1));
}

/// A directory of its own per test: ctest runs the cases in parallel.
class ModelFileOnDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("poecal_model_file_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  std::filesystem::path dir_;
};

// ---------------------------------------------------------------------------
// The DH -> POE conversion

TEST(ModelFromDh, DhChainEqualsPoeConversion) {
  std::vector<std::pair<std::string, DhTable>> cases;
  for (const std::string& name : builtin_robot_names()) cases.emplace_back(name, *builtin_robot(name)->dh);
  cases.emplace_back("hand-made mdh (prismatic, signs -1, offsets, base, tool)", hand_made_mdh_table());
  cases.emplace_back("hand-made dh (prismatic sign -1, offsets, base, tool)", hand_made_dh_table());

  std::mt19937_64 rng(7);
  for (const auto& [name, table] : cases) {
    SCOPED_TRACE(name);
    const Model model = model_from_dh(name, table);
    for (int k = 0; k < 100; ++k) {
      const Eigen::VectorXd q = random_q(joint_types(table), rng);
      EXPECT_LE(pose_difference(forward_kinematics(model, q), dh_forward_kinematics(table, q)), kTolerance)
          << "q = " << q.transpose();
    }
  }
}

// ---------------------------------------------------------------------------
// Round trips

class BuiltinRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinRoundTrip, ModelToJsonThenParseGivesTheSameRobot) {
  const Model original = *builtin_robot(GetParam());
  const Model read = parse_model_json(model_to_json(original), "written.json");
  EXPECT_EQ(read.name, original.name);
  ASSERT_TRUE(read.dh.has_value());
  EXPECT_EQ(read.dh->convention, original.dh->convention);
  expect_same_joints_and_home(original, read);
  expect_same_forward_kinematics(original, read, 20);
}

INSTANTIATE_TEST_SUITE_P(ModelFile, BuiltinRoundTrip, ::testing::ValuesIn(builtin_robot_names()));

TEST(ModelFile, BuiltinRobotsAreWrittenAsTheirDhTable) {
  const std::string text = model_to_json(*builtin_robot("kr500"));
  EXPECT_THAT(text, HasSubstr(R"("schema": "poecal.model/1")"));
  EXPECT_THAT(text, HasSubstr(R"("name": "kr500")"));
  EXPECT_THAT(text, HasSubstr(R"("convention": "dh")"));
  EXPECT_THAT(text, HasSubstr(R"("offset": -1.5707963267948966)"));
  EXPECT_THAT(text, HasSubstr(R"("sign": -1.0)"));
  EXPECT_THAT(text, HasSubstr("\n  \"joints\": [\n"));  // indent 2
  EXPECT_THAT(text, HasSubstr(R"("tool": {)"));
}

TEST(ModelFile, PoeModelRoundTrips) {
  const Model original = hand_made_poe_model();
  const std::string text = model_to_json(original);
  EXPECT_THAT(text, HasSubstr(R"("convention": "poe")"));
  const Model read = parse_model_json(text, "written.json");
  EXPECT_EQ(read.name, "poe-arm");
  EXPECT_FALSE(read.dh.has_value());
  expect_same_joints_and_home(original, read);
  expect_same_forward_kinematics(original, read, 20);
}

TEST(ModelFile, MdhTableRoundTripsAsMdh) {
  const Model original = model_from_dh("mdh-arm", hand_made_mdh_table());
  const std::string text = model_to_json(original);
  EXPECT_THAT(text, HasSubstr(R"("convention": "mdh")"));
  const Model read = parse_model_json(text, "written.json");
  expect_same_joints_and_home(original, read);
  expect_same_forward_kinematics(original, read, 20);
}

TEST(ModelFile, ModelWhoseTwistsLeftItsDhTableIsWrittenAsPoe) {
  Model changed = *builtin_robot("ur5");
  changed.joints[1] = revolute_joint({0.001, 1, 0}, {0, 0, 0.0892}, changed.joints[1].limits);
  const std::string text = model_to_json(changed);
  EXPECT_THAT(text, HasSubstr(R"("convention": "poe")"));
  const Model read = parse_model_json(text, "calibrated.json");
  expect_same_joints_and_home(changed, read);
  expect_same_forward_kinematics(changed, read, 20);
}

TEST(ModelFile, QuaternionsAreWrittenWithNonNegativeW) {
  Model m = hand_made_poe_model();
  m.home.R = Eigen::AngleAxisd(3.0, Vec3(-1, 0.2, 0.1).normalized()).toRotationMatrix();
  ASSERT_LT(Eigen::Quaterniond(m.home.R).w(), 0) << "the case should be one Eigen gives with w < 0";
  EXPECT_GE(first_element_after(model_to_json(m), "quaternion"), 0.0);
}

TEST(ModelFile, NonFiniteModelIsNotWritten) {
  Model m = hand_made_poe_model();
  m.joints[0].twist[3] = std::nan("");
  EXPECT_THROW(model_to_json(m), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Hand-written files

TEST(ModelFile, HandWrittenMdhFileMatchesTheDhChain) {
  // hand_made_mdh_table() as a user would write it; joint 4 relies on the defaults.
  const std::string text = R"({
    "schema": "poecal.model/1",
    "name": "mdh-arm",
    "convention": "mdh",
    "joints": [
      {"type": "revolute", "a": 0, "alpha": 0, "d": 0.3, "offset": 0.2, "sign": -1, "limits": [-3.141592653589793, 3.141592653589793]},
      {"type": "prismatic", "a": 0.1, "alpha": -1.5707963267948966, "d": 0.05, "offset": 1.5707963267948966, "sign": -1, "limits": [0, 0.3]},
      {"type": "revolute", "a": 0.4, "alpha": 1.5707963267948966, "d": 0, "offset": -0.3, "limits": [-2, 2]},
      {"type": "prismatic", "a": 0, "alpha": 1.5707963267948966, "d": 0.2},
      {"type": "revolute", "a": 0.02, "alpha": -1.5707963267948966, "d": 0.1, "offset": 3.141592653589793, "sign": -1}
    ],
    "base": {"position": [0.1, -0.2, 0.05], "quaternion": [0.5, 0.5, 0.5, 0.5]},
    "tool": {"position": [0, 0, 0.12], "quaternion": [0.6, 0, 0.8, 0]}
  })";
  const DhTable table = hand_made_mdh_table();
  const Model model = parse_model_json(text, "mdh-arm.json");
  ASSERT_EQ(model.dof(), 5);
  EXPECT_EQ(model.revolute_count(), 3);
  expect_same_joints_and_home(model_from_dh("mdh-arm", table), model);
  std::mt19937_64 rng(11);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = random_q(joint_types(table), rng);
    EXPECT_LE(pose_difference(forward_kinematics(model, q), dh_forward_kinematics(table, q)), kTolerance);
  }
}

TEST(ModelFile, OptionalFieldsTakeTheirDefaults) {
  const Model m =
      parse_model_json(dh_file(R"({"type": "prismatic", "a": 0, "alpha": 0, "d": 0.1})"), "some/dir/gantry.json");
  EXPECT_EQ(m.name, "gantry");
  ASSERT_TRUE(m.dh.has_value());
  const DhJoint& j = m.dh->joints[0];
  EXPECT_EQ(j.offset, 0);
  EXPECT_EQ(j.sign, 1);
  EXPECT_EQ(j.limits.lower, default_limits(JointType::prismatic).lower);
  EXPECT_EQ(j.limits.upper, default_limits(JointType::prismatic).upper);
  EXPECT_EQ(pose_difference(m.dh->base, SE3::identity()), 0);
  EXPECT_EQ(pose_difference(m.dh->tool, SE3::identity()), 0);
}

TEST(ModelFile, PoeAxisIsNormalisedAndPointSetsTheMoment) {
  const Model m = parse_model_json(poe_file(R"({"type": "revolute", "axis": [0, 0, 2], "point": [1, 0, 0]},
                  {"type": "prismatic", "axis": [3, 0, 0]})"),
                                   "robot.json");
  Vec6 revolute, prismatic;
  revolute << 0, 0, 1, 0, -1, 0;  // -w x p
  prismatic << 0, 0, 0, 1, 0, 0;
  EXPECT_LE((m.joints[0].twist - revolute).cwiseAbs().maxCoeff(), kTolerance);
  EXPECT_LE((m.joints[1].twist - prismatic).cwiseAbs().maxCoeff(), kTolerance);
  EXPECT_EQ(m.joints[1].limits.upper, default_limits(JointType::prismatic).upper);
}

TEST(ModelFile, NearlyUnitQuaternionIsNormalised) {
  const Model m = parse_model_json(
      R"({"convention": "poe", "joints": [{"type": "prismatic", "axis": [0, 0, 1]}],
          "home": {"position": [0, 0, 0], "quaternion": [1.0005, 0, 0, 0]}})",
      "robot.json");
  EXPECT_LE(pose_difference(m.home, SE3::identity()), kTolerance);
}

// ---------------------------------------------------------------------------
// Files and robot names

TEST_F(ModelFileOnDisk, LoadModelFileReadsTheFileAndNamesTheRobotByItsStem) {
  const std::string path = write("my_arm.json", dh_file(kRevoluteDh));
  const Model m = load_model_file(path);
  EXPECT_EQ(m.name, "my_arm");
  EXPECT_EQ(m.dof(), 1);
}

TEST_F(ModelFileOnDisk, ErrorsNameThePathGiven) {
  const std::string path = write("broken.json", dh_file(R"({"type": "revolute", "a": 0, "d": 0})"));
  try {
    load_model_file(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ": joints[0]: missing key 'alpha'"));
  }
}

TEST_F(ModelFileOnDisk, MissingFile) {
  const std::string path = (dir_ / "nope.json").string();
  try {
    load_model_file(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ": no such model file"));
  }
}

TEST_F(ModelFileOnDisk, DirectoryIsNotAModelFile) {
  try {
    load_model_file(dir_.string());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is a directory, expected a JSON model file"));
  }
}

TEST_F(ModelFileOnDisk, LoadRobotTakesBuiltinNamesAndFiles) {
  EXPECT_EQ(load_robot("scara").dof(), 4);
  EXPECT_EQ(load_robot("kr500").name, "kr500");
  const std::string path = write("cell.json", model_to_json(hand_made_poe_model()));
  const Model m = load_robot(path);
  EXPECT_EQ(m.name, "poe-arm");
  expect_same_forward_kinematics(hand_made_poe_model(), m, 5);
}

TEST(ModelFile, LoadRobotRejectsAnUnknownName) {
  try {
    load_robot("ur10");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown robot 'ur10': not a built-in robot (ur5, kr500, scara) and no such file"));
  }
}

TEST(ModelFile, LoadRobotReadsUrdfFiles) {
  try {
    load_robot("/somewhere/robot.URDF");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/somewhere/robot.URDF: cannot open the URDF file"));
  }
}

// ---------------------------------------------------------------------------
// Defects, each by its message

TEST(ModelFileErrors, SyntaxErrorGivesLineAndColumn) {
  const std::string text = "{\n  \"convention\": \"dh\",\n  \"joints\": [1,}\n}";
  const std::string message = parse_error_of(text);
  EXPECT_THAT(message, HasSubstr("robot.json:3: column 16: invalid JSON"));
  EXPECT_THAT(message, HasSubstr("unexpected '}'"));
  EXPECT_THAT(message, Not(HasSubstr("json.exception")));
}

TEST(ModelFileErrors, SyntaxErrorColumnCountsCharactersNotBytes) {
  EXPECT_THAT(parse_error_of("{\"name\": \"Gr\xC3\xBC\xC3\x9F\" x}"), HasSubstr("robot.json:1: column 17:"));
}

TEST(ModelFileErrors, EmptyFile) { EXPECT_THAT(parse_error_of(""), HasSubstr("robot.json:1: column 1: invalid JSON")); }

TEST(ModelFileErrors, NonFiniteNumber) {
  EXPECT_THAT(parse_error_of("{\"convention\": \"dh\",\n \"joints\": [{\"a\": -1e400}]}"),
              HasSubstr("robot.json:2: column 19: the number -1e400 is not finite"));
}

TEST(ModelFileErrors, TopLevelNotAnObject) {
  EXPECT_THAT(parse_error_of("[1, 2]"),
              HasSubstr("robot.json: expected a JSON object at the top level, found an array of 2 elements"));
}

TEST(ModelFileErrors, MissingConvention) {
  EXPECT_THAT(parse_error_of(R"({"joints": []})"), HasSubstr("robot.json: missing key 'convention'"));
}

TEST(ModelFileErrors, MissingJointKey) {
  EXPECT_THAT(parse_error_of(dh_file(std::string(kRevoluteDh) + "," + kRevoluteDh +
                                     R"(, {"type": "revolute", "a": 0, "d": 0})")),
              HasSubstr("robot.json: joints[2]: missing key 'alpha'"));
}

TEST(ModelFileErrors, MissingJointType) {
  EXPECT_THAT(parse_error_of(dh_file(R"({"a": 0, "alpha": 0, "d": 0})")),
              HasSubstr("robot.json: joints[0]: missing key 'type'"));
}

TEST(ModelFileErrors, RevolutePoeJointNeedsAPoint) {
  EXPECT_THAT(parse_error_of(poe_file(R"({"type": "revolute", "axis": [0, 0, 1]})")),
              HasSubstr("robot.json: joints[0]: missing key 'point'"));
}

TEST(ModelFileErrors, PoeModelNeedsAHomePose) {
  EXPECT_THAT(parse_error_of(R"({"convention": "poe", "joints": [{"type": "prismatic", "axis": [0, 0, 1]}]})"),
              HasSubstr("robot.json: missing key 'home'"));
}

TEST(ModelFileErrors, PoseNeedsPositionAndQuaternion) {
  EXPECT_THAT(parse_error_of(R"({"convention": "dh", "joints": [)" + std::string(kRevoluteDh) +
                             R"(], "tool": {"position": [0, 0, 0.1]}})"),
              HasSubstr("robot.json: tool: missing key 'quaternion'"));
}

TEST(ModelFileErrors, UnknownConvention) {
  EXPECT_THAT(parse_error_of(R"({"convention": "DH", "joints": []})"),
              HasSubstr(R"(robot.json: convention: expected "dh", "mdh" or "poe", found the string "DH")"));
}

TEST(ModelFileErrors, UnknownJointType) {
  EXPECT_THAT(
      parse_error_of(dh_file(R"({"type": "rotary", "a": 0, "alpha": 0, "d": 0})")),
      HasSubstr(R"(robot.json: joints[0].type: expected "revolute" or "prismatic", found the string "rotary")"));
}

TEST(ModelFileErrors, UnsupportedSchema) {
  EXPECT_THAT(parse_error_of(R"({"schema": "poecal.model/2", "convention": "dh", "joints": []})"),
              HasSubstr(R"(robot.json: schema: expected "poecal.model/1", found the string "poecal.model/2")"));
}

TEST(ModelFileErrors, EmptyJointsArray) {
  EXPECT_THAT(parse_error_of(dh_file("")),
              HasSubstr("robot.json: joints: expected at least one joint, found an empty array"));
}

TEST(ModelFileErrors, JointsNotAnArray) {
  EXPECT_THAT(parse_error_of(R"({"convention": "dh", "joints": {"type": "revolute"}})"),
              HasSubstr("robot.json: joints: expected an array of joints, found an object"));
}

TEST(ModelFileErrors, JointNotAnObject) {
  EXPECT_THAT(parse_error_of(dh_file(std::string(kRevoluteDh) + ", 5")),
              HasSubstr("robot.json: joints[1]: expected an object, found the number 5"));
}

TEST(ModelFileErrors, NumberOfTheWrongType) {
  EXPECT_THAT(parse_error_of(dh_file(R"({"type": "revolute", "a": "0.5", "alpha": 0, "d": 0})")),
              HasSubstr(R"(robot.json: joints[0].a: expected a number, found the string "0.5")"));
}

TEST(ModelFileErrors, ArrayElementOfTheWrongType) {
  EXPECT_THAT(parse_error_of(poe_file(R"({"type": "revolute", "axis": [0, true, 1], "point": [0, 0, 0]})")),
              HasSubstr("robot.json: joints[0].axis[1]: expected a number, found true"));
}

TEST(ModelFileErrors, NameOfTheWrongType) {
  EXPECT_THAT(parse_error_of(R"({"name": 5, "convention": "dh", "joints": []})"),
              HasSubstr("robot.json: name: expected a string, found the number 5"));
}

TEST(ModelFileErrors, AxisOfTheWrongLength) {
  EXPECT_THAT(parse_error_of(poe_file(R"({"type": "prismatic", "axis": [0, 1]})")),
              HasSubstr("robot.json: joints[0].axis: expected an array of 3 numbers, found an array of 2 elements"));
}

TEST(ModelFileErrors, QuaternionOfTheWrongLength) {
  EXPECT_THAT(parse_error_of(R"({"convention": "poe", "joints": [{"type": "prismatic", "axis": [0, 0, 1]}],
                                 "home": {"position": [0, 0, 0], "quaternion": [1, 0, 0]}})"),
              HasSubstr("robot.json: home.quaternion: expected an array of 4 numbers, found an array of 3 elements"));
}

TEST(ModelFileErrors, LimitsOfTheWrongLength) {
  EXPECT_THAT(parse_error_of(dh_file(R"({"type": "revolute", "a": 0, "alpha": 0, "d": 0, "limits": 1})")),
              HasSubstr("robot.json: joints[0].limits: expected an array of 2 numbers, found the number 1"));
}

TEST(ModelFileErrors, ZeroAxis) {
  EXPECT_THAT(parse_error_of(poe_file(R"({"type": "revolute", "axis": [0, 0, 1e-13], "point": [0, 0, 0]})")),
              HasSubstr("robot.json: joints[0].axis: the axis [0, 0, 1e-13] has zero length"));
}

TEST(ModelFileErrors, QuaternionFarFromUnit) {
  EXPECT_THAT(parse_error_of(R"({"convention": "dh", "joints": [)" + std::string(kRevoluteDh) +
                             R"(], "base": {"position": [0, 0, 0], "quaternion": [2, 0, 0, 0]}})"),
              HasSubstr("robot.json: base.quaternion: not a unit quaternion [w, x, y, z]: its norm is 2"));
}

TEST(ModelFileErrors, SignNotPlusOrMinusOne) {
  EXPECT_THAT(parse_error_of(dh_file(std::string(kRevoluteDh) +
                                     R"(, {"type": "revolute", "a": 0, "alpha": 0, "d": 0, "sign": 0.5})")),
              HasSubstr("robot.json: joints[1].sign: expected +1 or -1, found 0.5"));
}

TEST(ModelFileErrors, LimitsReversed) {
  EXPECT_THAT(parse_error_of(dh_file(R"({"type": "revolute", "a": 0, "alpha": 0, "d": 0, "limits": [1, -1]})")),
              HasSubstr("robot.json: joints[0].limits: the lower limit 1 is above the upper limit -1"));
}

TEST(ModelFileErrors, MisspelledKey) {
  EXPECT_THAT(
      parse_error_of(dh_file(R"({"type": "revolute", "a": 0, "alpha": 0, "d": 0, "ofset": 0.1})")),
      HasSubstr("robot.json: joints[0]: unknown key 'ofset' (expected type, a, alpha, d, offset, sign, limits)"));
}

TEST(ModelFileErrors, KeyOfAnotherConvention) {
  EXPECT_THAT(parse_error_of(R"({"convention": "dh", "joints": [)" + std::string(kRevoluteDh) +
                             R"(], "home": {"position": [0, 0, 0], "quaternion": [1, 0, 0, 0]}})"),
              HasSubstr("robot.json: unknown key 'home'"));
}

TEST(ModelFileErrors, PrismaticPoeJointHasNoPoint) {
  EXPECT_THAT(parse_error_of(poe_file(R"({"type": "prismatic", "axis": [0, 0, 1], "point": [0, 0, 0]})")),
              HasSubstr("robot.json: joints[0]: unknown key 'point' (expected type, axis, limits)"));
}

// ---------------------------------------------------------------------------
// Link visuals

/// A one-joint DH file with the given "visuals" array.
std::string file_with_visuals(const std::string& visuals) {
  return R"({"convention": "dh", "joints": [)" + std::string(kRevoluteDh) + R"(], "visuals": )" + visuals + "}";
}

TEST(ModelFileVisuals, BuiltinRobotsHaveOneMeshPerLink) {
  for (const std::string& name : builtin_robot_names()) {
    const Model m = *builtin_robot(name);
    ASSERT_EQ(m.visuals.size(), static_cast<std::size_t>(m.dof() + 1)) << name;
    EXPECT_EQ(m.visuals.front().mesh, "assets://meshes/" + name + "/link0.ply");
    // the last link's mesh is authored in the tool frame (identity DH tool)
    EXPECT_LE(pose_difference(m.visuals.back().origin, m.home), kTolerance) << name;
  }
}

TEST(ModelFileVisuals, RoundTripKeepsEveryField) {
  Model original = hand_made_poe_model();
  LinkVisual v;
  v.link = original.dof();
  v.mesh = "/meshes/tool.stl";
  v.origin = pose(Vec3(0.1, -0.2, 0.3), Vec3(0.01, 0.02, 0.03));
  v.scale = Vec3(0.001, 0.001, 0.002);
  v.color = Vec4(0.1, 0.2, 0.3, 0.5);
  original.visuals = {LinkVisual{0, "assets://meshes/ur5/link0.obj", SE3::identity(), Vec3::Ones(), std::nullopt}, v};
  const Model read = parse_model_json(model_to_json(original), "written.json");
  ASSERT_EQ(read.visuals.size(), 2u);
  EXPECT_EQ(read.visuals[0].mesh, "assets://meshes/ur5/link0.obj");
  EXPECT_FALSE(read.visuals[0].color.has_value());
  const LinkVisual& r = read.visuals[1];
  EXPECT_EQ(r.link, original.dof());
  EXPECT_EQ(r.mesh, "/meshes/tool.stl");
  EXPECT_LE(pose_difference(r.origin, v.origin), kTolerance);
  EXPECT_EQ(r.scale, v.scale);
  ASSERT_TRUE(r.color.has_value());
  EXPECT_EQ(*r.color, *v.color);
}

TEST(ModelFileVisuals, BuiltinRobotKeepsItsVisualsThroughAFile) {
  const Model original = *builtin_robot("scara");
  const Model read = parse_model_json(model_to_json(original), "somewhere/scara.json");
  ASSERT_EQ(read.visuals.size(), original.visuals.size());
  for (std::size_t i = 0; i < read.visuals.size(); ++i) {
    EXPECT_EQ(read.visuals[i].mesh, original.visuals[i].mesh);  // "assets://" is not resolved
    EXPECT_LE(pose_difference(read.visuals[i].origin, original.visuals[i].origin), kTolerance);
  }
}

TEST_F(ModelFileOnDisk, RelativeMeshPathsAreResolvedAgainstTheModelFilesFolder) {
  const std::string path = write("arm.json", file_with_visuals(R"([{"link": 1, "mesh": "meshes/upper.stl"}])"));
  const Model m = load_model_file(path);
  ASSERT_EQ(m.visuals.size(), 1u);
  EXPECT_EQ(m.visuals[0].mesh, (dir_ / "meshes/upper.stl").string());
  EXPECT_LE(pose_difference(m.visuals[0].origin, SE3::identity()), kTolerance);  // origin defaults to identity
  EXPECT_EQ(m.visuals[0].scale, Vec3::Ones());
}

TEST(ModelFileVisuals, PoeModelsTakeVisualsToo) {
  const Model m = parse_model_json(poe_file(R"({"type": "revolute", "axis": [0, 0, 1], "point": [0, 0, 0]})")
                                       .insert(1, R"("visuals": [{"link": 0, "mesh": "/b.obj"}], )"),
                                   "robot.json");
  ASSERT_EQ(m.visuals.size(), 1u);
  EXPECT_EQ(m.visuals[0].mesh, "/b.obj");
}

TEST(ModelFileVisuals, LinkBeyondTheLastJoint) {
  EXPECT_THAT(
      parse_error_of(file_with_visuals(R"([{"link": 2, "mesh": "a.stl"}])")),
      HasSubstr("robot.json: visuals[0].link: expected a link index from 0 (the base) to 1 (the last joint), found 2"));
}

TEST(ModelFileVisuals, MisspelledKey) {
  EXPECT_THAT(
      parse_error_of(file_with_visuals(R"([{"link": 0, "mesh": "a.stl", "colour": [1, 0, 0, 1]}])")),
      HasSubstr("robot.json: visuals[0]: unknown key 'colour' (expected link, mesh, box, cylinder, sphere, origin, "
                "scale, color, uri)"));
}

TEST(ModelFileVisuals, EmptyMeshPath) {
  EXPECT_THAT(parse_error_of(file_with_visuals(R"([{"link": 0, "mesh": ""}])")),
              HasSubstr("robot.json: visuals[0].mesh: expected a mesh file path, found an empty string"));
}

TEST(ModelFileVisuals, NonPositiveScale) {
  EXPECT_THAT(parse_error_of(file_with_visuals(R"([{"link": 0, "mesh": "a.stl", "scale": [1, 0, 1]}])")),
              HasSubstr("robot.json: visuals[0].scale: expected three positive scale factors, found [1, 0, 1]"));
}

TEST(ModelFileVisuals, ColorOutOfRange) {
  EXPECT_THAT(parse_error_of(file_with_visuals(R"([{"link": 0, "mesh": "a.stl", "color": [1, 2, 0, 1]}])")),
              HasSubstr("robot.json: visuals[0].color: expected RGBA values in [0, 1], found [1, 2, 0, 1]"));
}

TEST(ModelFileVisuals, NotAnArray) {
  EXPECT_THAT(parse_error_of(file_with_visuals(R"({"link": 0})")),
              HasSubstr("robot.json: visuals: expected an array of link visuals, found an object"));
}

// ---------------------------------------------------------------------------
// Primitive visuals: box, cylinder, sphere

TEST(ModelFileVisuals, EachPrimitiveReadsWritesAndReadsBackEqual) {
  Model original = hand_made_poe_model();
  const SE3 at = pose(Vec3(0.1, -0.2, 0.3), Vec3(0.01, 0.02, 0.03));
  original.visuals = {primitive_visual(0, VisualShape::box, Vec3(0.1, 0.2, 0.3), at),
                      primitive_visual(1, VisualShape::cylinder, Vec3(0.05, 0.4, 0), SE3::identity()),
                      primitive_visual(1, VisualShape::sphere, Vec3(0.025, 0, 0), at)};
  original.visuals[1].color = Vec4(0.2, 0.4, 0.6, 1);
  const std::string text = model_to_json(original);
  EXPECT_THAT(text, HasSubstr("\"box\": [\n        0.1,\n        0.2,\n        0.3\n      ]"));
  EXPECT_THAT(text, HasSubstr("\"cylinder\": {\n        \"radius\": 0.05,\n        \"length\": 0.4\n      }"));
  EXPECT_THAT(text, HasSubstr("\"sphere\": {\n        \"radius\": 0.025\n      }"));
  EXPECT_THAT(text, Not(HasSubstr("\"scale\"")));  // meshes only
  const Model read = parse_model_json(text, "written.json");
  ASSERT_EQ(read.visuals.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const LinkVisual &a = original.visuals[i], &b = read.visuals[i];
    EXPECT_EQ(b.shape, a.shape) << i;
    EXPECT_EQ(b.size, a.size) << i;
    EXPECT_EQ(b.link, a.link) << i;
    EXPECT_LE(pose_difference(b.origin, a.origin), kTolerance) << i;
    EXPECT_EQ(b.color, a.color) << i;
    EXPECT_TRUE(b.mesh.empty()) << i;
  }
}

TEST(ModelFileVisuals, HandWrittenPrimitives) {
  const Model m = parse_model_json(file_with_visuals(R"([{"link": 0, "box": [0.1, 0.2, 0.3]},
      {"link": 1, "cylinder": {"length": 0.4, "radius": 0.05}}, {"link": 1, "sphere": {"radius": 0.02}}])"),
                                   "robot.json");
  ASSERT_EQ(m.visuals.size(), 3u);
  EXPECT_EQ(m.visuals[0].shape, VisualShape::box);
  EXPECT_EQ(m.visuals[0].size, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(m.visuals[1].shape, VisualShape::cylinder);
  EXPECT_EQ(m.visuals[1].size, Vec3(0.05, 0.4, 0));
  EXPECT_EQ(m.visuals[2].shape, VisualShape::sphere);
  EXPECT_EQ(m.visuals[2].size, Vec3(0.02, 0, 0));
}

TEST(ModelFileVisuals, BadPrimitivesAreNamedByTheirKeyPath) {
  const auto error_of = [](const std::string& visual) { return parse_error_of(file_with_visuals("[" + visual + "]")); };
  EXPECT_THAT(error_of(R"({"link": 0})"),
              HasSubstr("robot.json: visuals[0]: expected exactly one of the keys mesh, box, cylinder, sphere, found "
                        "none"));
  EXPECT_THAT(error_of(R"({"link": 0, "mesh": "a.stl", "sphere": {"radius": 1}})"),
              HasSubstr("robot.json: visuals[0]: expected exactly one of the keys mesh, box, cylinder, sphere, found "
                        "mesh and sphere"));
  EXPECT_THAT(error_of(R"({"link": 0, "box": [0.1, 0, 0.3]})"),
              HasSubstr("robot.json: visuals[0].box: expected three positive lengths [x, y, z] in metres, found [0.1, "
                        "0, 0.3]"));
  EXPECT_THAT(error_of(R"({"link": 0, "box": 0.1})"),
              HasSubstr("robot.json: visuals[0].box: expected an array of 3 numbers, found the number 0.1"));
  EXPECT_THAT(error_of(R"({"link": 0, "cylinder": {"radius": -0.1, "length": 1}})"),
              HasSubstr("robot.json: visuals[0].cylinder.radius: expected a positive length in metres, found -0.1"));
  EXPECT_THAT(error_of(R"({"link": 0, "cylinder": {"radius": 0.1}})"),
              HasSubstr("robot.json: visuals[0].cylinder: missing key 'length'"));
  EXPECT_THAT(error_of(R"({"link": 0, "cylinder": {"radius": 0.1, "length": 1, "height": 2}})"),
              HasSubstr("robot.json: visuals[0].cylinder: unknown key 'height' (expected radius, length)"));
  EXPECT_THAT(error_of(R"({"link": 0, "sphere": 0.05})"),
              HasSubstr("robot.json: visuals[0].sphere: expected an object, found the number 0.05"));
  EXPECT_THAT(error_of(R"({"link": 0, "sphere": {"radius": 0}})"),
              HasSubstr("robot.json: visuals[0].sphere.radius: expected a positive length in metres, found 0"));
  EXPECT_THAT(error_of(R"({"link": 0, "sphere": {"radius": 1}, "scale": [1, 1, 1]})"),
              HasSubstr("robot.json: visuals[0].scale: belongs to a mesh; a box, cylinder or sphere has its size"));
  EXPECT_THAT(error_of(R"({"link": 0, "box": [1, 1, 1], "uri": "package://a/b.stl"})"),
              HasSubstr("robot.json: visuals[0].uri: belongs to a mesh; a box, cylinder or sphere has its size"));
}

}  // namespace
}  // namespace poecal
