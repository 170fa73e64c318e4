// The commands as library calls, as a C++ user makes them: simulate, then
// calibrate the files, then re-draw the report; demo; a small method study;
// compensation, planning and export; and their messages through the Log.
#include "poecal/core/error.hpp"
#include "poecal/pipeline/calibrate.hpp"
#include "poecal/pipeline/compare.hpp"
#include "poecal/pipeline/compare_record.hpp"
#include "poecal/pipeline/compensate.hpp"
#include "poecal/pipeline/demo.hpp"
#include "poecal/pipeline/export_model.hpp"
#include "poecal/pipeline/option_values.hpp"
#include "poecal/pipeline/plan.hpp"
#include "poecal/pipeline/report.hpp"
#include "poecal/pipeline/simulate.hpp"
#include "poecal/record/compare_json.hpp"
#include "poecal/record/result_json.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace poecal::pipeline {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A fresh folder per test, removed after it.
class Workflow : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("poecal-workflow-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// 40 noisy ur5 pose measurements of an actual robot from seed 4.
  std::string simulate(const std::string& name, int poses, std::uint64_t seed) {
    SimulateOptions o;
    o.robot.robot = "ur5";
    o.poses = poses;
    o.noise = parse_noise("gauss:1e-5,1e-4");
    o.seed = seed;
    o.actual_seed = 4;
    o.out = path(name);
    run_simulation(o);
    return o.out;
  }

  fs::path dir_;
};

TEST_F(Workflow, CalibratesFilesAndWritesTheRecordItReturns) {
  CalibrateOptions o;
  o.robot.robot = "ur5";
  o.calibration = simulate("cal.csv", 40, 1);
  o.verification = simulate("ver.csv", 15, 2);
  o.output.render = false;
  o.output.report = false;
  o.out = path("out");
  const CalibrationRun run = run_calibration(o);
  EXPECT_TRUE(run.result.identification.converged);
  EXPECT_LT(run.result.verification->after_stats.position.rms, 1e-4);
  EXPECT_EQ(record::parse_result(read(run.folder / "result.json")), run.record);
  EXPECT_TRUE(fs::exists(run.folder / "calibrated.json"));
  EXPECT_FALSE(fs::exists(run.folder / "report.pdf"));
  EXPECT_THAT(run.result.full_report(), HasSubstr("ur5: 30 parameters, method ml, converged"));
}

TEST_F(Workflow, ReportIsRedrawnFromTheResultAlone) {
  CalibrateOptions o;
  o.robot.robot = "ur5";
  o.calibration = simulate("cal.csv", 40, 1);
  o.output.render = false;
  o.output.report = false;
  o.out = path("out");
  run_calibration(o);
  ReportCommandOptions r;
  r.result = path("out/result.json");
  r.out = path("report");
  r.report.png = false;
  r.references = std::vector<record::Reference>{{"published", 1e-3}};
  const ReportRun report = run_report(r);
  EXPECT_EQ(report.files, 1u);  // the PDF alone
  EXPECT_TRUE(fs::exists(report.folder / "report.pdf"));
  EXPECT_EQ(record::parse_result(read(report.folder / "result.json")).references, r.references);
}

TEST_F(Workflow, DemoWritesTheReportAndSaysWhatItCalibrated) {
  DemoOptions o;
  o.output.render = false;
  o.out = path("demo");
  const DemoRun demo = run_demo(o);
  EXPECT_THAT(demo.description, HasSubstr("poecal demo: UR5, assets/demo/ur5_calibration.csv"));
  EXPECT_TRUE(fs::exists(demo.run.folder / "report.pdf"));
  EXPECT_EQ(demo.run.record.calibration.poses, 30);
  EXPECT_TRUE(demo.run.record.renders.empty());
}

TEST_F(Workflow, WarningsGoToTheLog) {
  std::vector<std::string> warnings;
  const Log log{[&warnings](std::string_view w) { warnings.emplace_back(w); }, {}};
  std::ofstream(path("far.csv")) << "q1,q2,q3,q4,q5,q6,x,y,z\n9,0,0,0,0,0,0.1,0.2,0.3\n";
  CalibrateOptions o;
  o.robot.robot = "ur5";
  o.calibration = path("far.csv");
  o.out = path("out");
  EXPECT_THROW(run_calibration(o, log), NotIdentifiableError);  // one pose cannot determine 27 parameters
  ASSERT_FALSE(warnings.empty());
  EXPECT_THAT(warnings.front(), HasSubstr("far.csv:2: column 'q1': 9 is far outside the limits"));
}

TEST_F(Workflow, BadRobotIsAnInputError) {
  CalibrateOptions o;
  o.robot.robot = "no-such-robot";
  o.calibration = simulate("cal.csv", 40, 1);
  o.out = path("out");
  EXPECT_THROW(run_calibration(o), InputError);
  o.robot = {"ur5", {"base", "", {}, false}};
  EXPECT_THROW(run_calibration(o), InputError);  // URDF options for a built-in robot
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(Workflow, StudyWritesItsRecordsAndReportsProgress) {
  CompareOptions o;
  o.settings.trials = 3;
  o.settings.calibration_poses = 20;
  o.settings.verification_poses = 5;
  o.settings.methods = parse_method_list("tim,ml");
  o.report = false;
  o.out = path("compare");
  int calls = 0;
  const CompareRun run = run_compare(o, {{}, [&calls](int, int total) { calls += total == 3; }});
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(record::parse_compare(read(run.folder / "compare.json")), compare_record(run.study));
  EXPECT_THAT(run.study.full_report(), HasSubstr("kr500: 3 trials, pose data"));
  o.settings.calibration_poses = 2;
  EXPECT_THROW(run_compare(o), UsageError);
}

TEST_F(Workflow, CompensationPlanningAndExport) {
  ExportCommandOptions e{{"ur5", {}}, ExportFormat::dh, path("ur5_dh.json"), {}};
  EXPECT_LT(run_export(e).residual.position, 1e-9);
  PlanCommandOptions p;
  p.robot.robot = "ur5";
  p.candidates = 200;
  p.select = 12;
  p.out = path("plan.csv");
  const PlanRun plan = run_plan(p);
  EXPECT_EQ(plan.selected.selected.size(), 12u);
  EXPECT_GE(plan.selected.observability.o1, plan.random.o1);
  std::ofstream(path("targets.csv")) << "x,y,z,qw,qx,qy,qz\n0.3,0.2,0.4,0,1,0,0\n";
  CompensateOptions c{{"ur5", {}}, path("ur5_dh.json"), path("targets.csv"), "", path("commands.csv"), {}};
  const CompensationRun comp = run_compensation(c);
  EXPECT_EQ(comp.targets, 1u);
  EXPECT_EQ(comp.reached, 1u);
  EXPECT_LT(comp.worst_position, 1e-9);
}

}  // namespace
}  // namespace poecal::pipeline
