// --reference LABEL=RMS_MM and result.json's "references".
#include "poecal/core/error.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/pipeline/option_values.hpp"
#include "poecal/pipeline/result_record.hpp"
#include "poecal/record/result_json.hpp"

#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace poecal::pipeline {
namespace {

using record::Reference;
using record::with_references;

using ::testing::HasSubstr;

TEST(Reference, ParsesLabelAndMillimetres) {
  const Reference r = parse_reference("FIGAROH joint offsets=4.23");
  EXPECT_EQ(r.label, "FIGAROH joint offsets");
  EXPECT_DOUBLE_EQ(r.position_rms_m, 4.23e-3);
  EXPECT_EQ(parse_reference("a=b=0.5").label, "a=b");  // the last '=' splits
}

TEST(Reference, BadSpecsNameTheOption) {
  for (const char* spec : {"4.23", "=4.23", "label=", "label=abc", "label=-1", "label=inf"}) {
    try {
      parse_reference(spec);
      ADD_FAILURE() << spec;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("--reference")) << spec;
    }
  }
}

TEST(Reference, StoredInResultJsonAndReplacedInPlace) {
  const CalibrationResult base = test::calibrate_noise_free({"ur5", MeasurementKind::pose, Method::ml});
  const std::vector<Reference> references{{"FIGAROH", 4.23e-3}, {"other", 2.6e-3}};
  const std::string with = result_json(base, {}, references);
  EXPECT_THAT(with,
              HasSubstr("\"references\": [\n    {\n      \"label\": \"FIGAROH\",\n      \"position_rms_m\": 0.00423"));
  // Replacing them in the text gives the file calibrate would have written.
  EXPECT_EQ(with_references(result_json(base), references), with);
  EXPECT_EQ(with_references(with, {}), result_json(base));
  EXPECT_THROW(with_references("{not json", {}), record::RecordFormatError);
}

}  // namespace
}  // namespace poecal::pipeline
