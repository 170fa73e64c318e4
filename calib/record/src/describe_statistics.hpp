// Internal: the keys of the statistics that result.json and compare.json
// share, in file order (json_reader.hpp and json_writer.hpp list the kinds).
#pragma once

#include "poecal/record/error_statistics.hpp"

namespace poecal::record {

template <class Io>
void describe(Io& io, ErrorSummary& s) {
  io.field("mean", s.mean);
  io.field("max", s.max);
  io.field("rms", s.rms);
}

template <class Io>
void describe(Io& io, SetStatistics& s) {
  io.field("position_m", s.position_m);
  io.optional("orientation_rad", s.orientation_rad);
}

template <class Io>
void describe(Io& io, IterationRecord& r) {
  io.field("index", r.index);
  io.field("position_rms_m", r.position_rms_m);
  io.optional("orientation_rms_rad", r.orientation_rms_rad);
}

template <class Io>
void describe(Io& io, RmsPair& r) {
  io.field("position_rms_m", r.position_rms_m);
  io.optional("orientation_rms_rad", r.orientation_rms_rad);
}

}  // namespace poecal::record
