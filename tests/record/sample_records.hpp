// Records made in process for the round-trip and older-file tests: one with
// every member and every optional part set, each number distinct so that a
// key read into the wrong member shows, and one with every optional part absent.
#pragma once

#include "poecal/record/compare_record.hpp"
#include "poecal/record/result_record.hpp"

#include <string>
#include <string_view>

namespace poecal::record::test {

ResultRecord full_result();
ResultRecord minimal_result();  // point data, no optional part
CompareRecord full_compare();
CompareRecord minimal_compare();  // point data, nulls, no trials
RunLog full_run_log();

/// The text of a file under tests/data ("point/result.json").
std::string data_file(std::string_view relative);

}  // namespace poecal::record::test
