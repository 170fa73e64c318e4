// Locale-independent number reading (numbers.hpp) and its use by the model
// file reader and the option parsers.
#include "poecal/io/numbers.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/model.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/pipeline/option_values.hpp"

#include "locale_guard.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <clocale>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

namespace poecal {
using pipeline::parse_noise;
namespace {

TEST(ParseNumber, ReadsTheWholeField) {
  EXPECT_EQ(parse_number("0.5").value, 0.5);
  EXPECT_EQ(parse_number("+2.5e-3").value, 2.5e-3);
  EXPECT_EQ(parse_number("-1E2").value, -100.0);
  EXPECT_EQ(parse_number("7").value, 7.0);
  // Shortest round-trip text of a double reads back the same bits.
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(parse_number(fmt::format("{}", third)).value),
            std::bit_cast<std::uint64_t>(third));
}

TEST(ParseNumber, NamesWhatIsWrong) {
  EXPECT_EQ(parse_number("").error, NumberError::empty);
  EXPECT_EQ(parse_number("0,5").error, NumberError::not_a_number);
  EXPECT_EQ(parse_number(" 1").error, NumberError::not_a_number);
  EXPECT_EQ(parse_number("1 ").error, NumberError::not_a_number);
  EXPECT_EQ(parse_number("++1").error, NumberError::not_a_number);
  EXPECT_EQ(parse_number("+-1").error, NumberError::not_a_number);
  EXPECT_EQ(parse_number("+").error, NumberError::not_a_number);
  EXPECT_EQ(parse_number("0x10").error, NumberError::not_a_number);
  EXPECT_EQ(parse_number("1e999").error, NumberError::out_of_range);
  EXPECT_EQ(parse_number("inf").error, NumberError::not_finite);
  EXPECT_EQ(parse_number("nan").error, NumberError::not_finite);
  EXPECT_EQ(parse_number("-infinity").error, NumberError::not_finite);
}

TEST(ParseNumber, DecimalCommaPairs) {
  EXPECT_TRUE(looks_like_decimal_comma("0", "25"));
  EXPECT_TRUE(looks_like_decimal_comma("-12", "5"));
  EXPECT_FALSE(looks_like_decimal_comma("0.5", "25"));
  EXPECT_FALSE(looks_like_decimal_comma("1", "2e3"));
  EXPECT_FALSE(looks_like_decimal_comma("", "5"));
  EXPECT_FALSE(looks_like_decimal_comma("-", "5"));
}

std::string joint_list_error(std::string_view text) {
  try {
    parse_joint_list(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(JointList, ReadsValuesInOrder) {
  EXPECT_EQ(parse_joint_list("0.1,-0.2, 3 ,+4e-1"), (std::vector<double>{0.1, -0.2, 3, 0.4}));
  EXPECT_EQ(parse_joint_list("1"), (std::vector<double>{1}));
}

TEST(JointList, BadValuesAreNamedByPosition) {
  EXPECT_EQ(joint_list_error("0.1,abc"),
            "joint value 2: expected a number, got 'abc' (radians, or metres for prismatic joints)");
  EXPECT_EQ(joint_list_error("0.1,,3"),
            "joint value 2: expected a number, got an empty field (radians, or metres for prismatic joints)");
  EXPECT_EQ(joint_list_error("nan"),
            "joint value 1: expected a finite number, got 'nan' (radians, or metres for prismatic joints)");
  std::string many = "0";
  for (int i = 0; i < 100; ++i) many += ",0";
  EXPECT_EQ(joint_list_error(many), "more than 64 joint values; expected one per joint");
}

TEST(NoiseSpec, TooManyValuesAreRejected) {
  EXPECT_THROW(parse_noise("gauss:0.1,0.2,0.3"), InputError);
  EXPECT_THROW(parse_noise("gauss:0,1;0,2"), InputError);
  EXPECT_NO_THROW(parse_noise("gauss:0.1,0.2"));
}

// The model reader (nlohmann::json) and writer under a decimal-comma locale
// give the bytes and the bits they give under C.
TEST(NumbersLocale, ModelFilesIgnoreAGermanLocale) {
  const Model ur5 = *builtin_robot("ur5");
  const std::string text = model_to_json(ur5);
  const Model expected = parse_model_json(text, "ur5.json");
  const std::optional<std::locale> german = test::german_locale();
  if (!german) GTEST_SKIP() << "locale de_DE.UTF-8 is not installed";
  const test::GlobalLocale guard(*german);
  ASSERT_EQ(std::string(std::localeconv()->decimal_point), ",");
  const Model actual = parse_model_json(text, "ur5.json");
  EXPECT_EQ(model_to_json(actual), text);
  ASSERT_EQ(actual.dof(), expected.dof());
  for (int i = 0; i < actual.dof(); ++i) EXPECT_EQ(actual.joints[i].twist, expected.joints[i].twist);
  EXPECT_EQ(actual.home.R, expected.home.R);
  EXPECT_EQ(actual.home.p, expected.home.p);
  EXPECT_EQ(parse_joint_list("0.5,1.25"), (std::vector<double>{0.5, 1.25}));
  const NoiseModel noise = parse_noise("gauss:0.5,0.25");
  EXPECT_EQ(noise.position, 0.5);
  EXPECT_EQ(noise.orientation, 0.25);
}

TEST(ModelFileLimits, HugeFileIsRefusedBeforeReading) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      fmt::format("poecal-huge-model-{}.json", ::testing::UnitTest::GetInstance()->random_seed());
  {
    std::ofstream out(path, std::ios::binary);
    out << "{";
  }
  std::filesystem::resize_file(path, 17u * 1024 * 1024);  // sparse: no disk used
  std::string message;
  try {
    load_model_file(path.string());
  } catch (const InputError& e) {
    message = e.what();
  }
  std::filesystem::remove(path);
  EXPECT_EQ(message, path.string() + ": 17825792 bytes: larger than the 16777216 bytes a model file may have");
}

}  // namespace
}  // namespace poecal
