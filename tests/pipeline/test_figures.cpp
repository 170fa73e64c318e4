// The calibration's figures: the comparison scene's caption, PNG figures with
// the factor in their captions, and a renderer prepared on another thread.
#include "poecal/io/model_file.hpp"
#include "poecal/pipeline/comparison.hpp"
#include "poecal/pipeline/figures.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <thread>

namespace poecal::pipeline {
namespace {

using ::testing::HasSubstr;

const std::string kDemoActual = std::string(POECAL_SOURCE_DIR) + "/assets/demo/ur5_actual.json";

TEST(Figures, CaptionNamesColoursAndTheMagnification) {
  const Model nominal = *builtin_robot("ur5");
  const Model actual = load_model_file(kDemoActual);
  Comparison c;
  c.actual = &actual;
  c.calibrated = &nominal;
  const std::string caption = comparison_caption(nominal, c, Eigen::VectorXd::Zero(6), 200);
  EXPECT_NE(caption.find("nominal (grey), actual (vermilion) and calibrated (blue)"), std::string::npos) << caption;
  EXPECT_NE(caption.find("200 times larger"), std::string::npos) << caption;
}

TEST(Figures, CalibrationFiguresArePngsWithTheFactorInTheCaption) {
  const Model nominal = *builtin_robot("ur5");
  const Model actual = load_model_file(kDemoActual);
  FigureOptions o;
  o.width = 160;
  o.height = 120;
  const auto figures = render_calibration_figures(nominal, &actual, actual, Eigen::VectorXd::Constant(6, 0.5), 50, o);
  ASSERT_GE(figures.size(), 2u);
  EXPECT_EQ(figures[0].name, "robot_overlay_iso");
  EXPECT_EQ(figures[1].name, "robot_overlay_tool");
  for (const auto& f : figures) {
    EXPECT_EQ(f.png.substr(1, 3), "PNG");
    EXPECT_THAT(f.caption, HasSubstr("50 times larger"));
    EXPECT_EQ(f.magnification, 50);
  }
}

// prepared on one thread, drawn on another: the same figures, byte for byte
TEST(Figures, PreparedRendererDrawsTheSameFigures) {
  const Model nominal = *builtin_robot("ur5");
  const Model actual = load_model_file(kDemoActual);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.5);
  FigureOptions o;
  o.width = 160;
  o.height = 300;  // two bands
  const auto fresh = render_calibration_figures(nominal, &actual, actual, q, 50, o);
  render::Renderer prepared;
  std::thread([&] { prepare_calibration_figures(prepared, nominal, o); }).join();
  o.renderer = &prepared;
  const auto figures = render_calibration_figures(nominal, &actual, actual, q, 50, o);
  ASSERT_EQ(figures.size(), fresh.size());
  for (std::size_t i = 0; i < figures.size(); ++i) EXPECT_EQ(figures[i].png, fresh[i].png) << figures[i].name;
}

}  // namespace
}  // namespace poecal::pipeline
