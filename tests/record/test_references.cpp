// with_references: the references of a result.json's text replaced, added
// or removed, the rest of the file as it was; not JSON is an error.
#include "sample_records.hpp"

#include "poecal/record/result_json.hpp"

#include <gtest/gtest.h>

namespace poecal::record {
namespace {

const std::vector<Reference> kTwo = {{"FIGAROH joint offsets", 4.23e-3}, {"other", 2.6e-3}};

TEST(WithReferences, ReplacesTheFilesReferences) {
  const std::string text = test::data_file("pose_references/result.json");
  ResultRecord expected = parse_result(text);
  ASSERT_EQ(expected.references.size(), 3u);
  const std::string replaced = with_references(text, kTwo);
  expected.references = kTwo;
  EXPECT_EQ(replaced, to_json(expected));
  EXPECT_NE(replaced.find("\"label\": \"FIGAROH joint offsets\""), std::string::npos);
}

TEST(WithReferences, AddsToAFileWithoutAndRemovesAgain) {
  const std::string text = test::data_file("pose_dh/result.json");
  const std::string with = with_references(text, kTwo);
  EXPECT_EQ(parse_result(with).references, kTwo);
  EXPECT_EQ(with_references(with, {}), text);  // the bytes calibrate wrote without references
  EXPECT_EQ(with_references(text, {}), text);
}

TEST(WithReferences, RemovingGivesTheFileCalibrateWritesWithout) {
  const std::string text = test::data_file("pose_references/result.json");
  const std::string removed = with_references(text, {});
  EXPECT_EQ(removed.find("\"references\""), std::string::npos);
  EXPECT_EQ(with_references(removed, parse_result(text).references), text);
}

/// Where a result has renders, the references stay before them, where
/// calibrate writes them (an earlier with_references appended them after).
TEST(WithReferences, KeepsTheSchemasKeyOrderWithRenders) {
  const std::string text = test::data_file("golden/demo/result.json");
  const std::string with = with_references(text, kTwo);
  EXPECT_LT(with.find("\"references\""), with.find("\"renders\""));
}

TEST(WithReferences, NotJsonOrNotAResultIsAnError) {
  EXPECT_THROW(with_references("{not json", {}), RecordFormatError);
  try {
    with_references("{not json", kTwo, "in/result.json");
    ADD_FAILURE() << "no error";
  } catch (const RecordFormatError& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with("in/result.json: not valid JSON (")) << e.what();
  }
  EXPECT_THROW(with_references(R"({"schema": "poecal.compare/1"})", kTwo), RecordFormatError);
}

}  // namespace
}  // namespace poecal::record
