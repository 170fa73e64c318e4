// result.json's text from a ResultRecord and back. The writer gives the bytes
// `poecal calibrate` has always written (two-space indent, keys in the
// schema's order, a final newline); the reader accepts older files, which
// lack keys added later, and names the key's path when a document is not a
// result.json it can use.
#pragma once

#include "poecal/record/record_error.hpp"
#include "poecal/record/result_record.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace poecal::record {

inline constexpr std::string_view kResultSchema = "poecal.result/1";

/// The keys of the error-field figure's data in a set (newer than the rest),
/// also for messages about files that lack them.
inline constexpr std::string_view kMeasuredPositionKey = "measured_position_m";  // in "per_pose"
inline constexpr std::string_view kRepresentativePoseKey = "representative_pose";
/// Newer still: in "per_pose.before" and "per_pose.after", the error vectors.
inline constexpr std::string_view kPositionVectorKey = "position_vector_m";

std::string to_json(const ResultRecord& result);

/// Throws RecordFormatError; `source` names the file in messages.
ResultRecord parse_result(std::string_view text, std::string_view source = "result.json");

/// The result.json `text` with its references replaced by `references` (none:
/// the key removed): read, set, written, so the bytes are those `poecal
/// calibrate` writes for that result. Throws RecordFormatError.
std::string with_references(std::string_view text, const std::vector<Reference>& references,
                            std::string_view source = "result.json");

}  // namespace poecal::record
