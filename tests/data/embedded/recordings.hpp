#pragma once
// The recordings of tests/data/embedded/*.inc as embedded::Recording values (README.md here).
#include "replay.hpp"

namespace afmpc::embedded::recorded {

namespace do_afmpc_data {
#include "do_afmpc.inc"
}  // namespace do_afmpc_data
namespace px4_cascade_data {
#include "px4_cascade.inc"
}  // namespace px4_cascade_data

inline Recording do_afmpc() {
  return {do_afmpc_data::kRecorded, do_afmpc_data::kReference, do_afmpc_data::kPreview,
          do_afmpc_data::kSampleTime};
}
inline Recording px4_cascade() {
  return {px4_cascade_data::kRecorded, px4_cascade_data::kReference, px4_cascade_data::kPreview,
          px4_cascade_data::kSampleTime};
}

}  // namespace afmpc::embedded::recorded
