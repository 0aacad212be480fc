#pragma once
// A worker's report of one trial run to the batch's parent (pipeline/lib/batch.cpp): the
// TrialRun as length-prefixed bytes. It only ever travels between a parent and the workers it
// forked, so both sides are the same binary and machine: numbers are their 8 bytes as they are
// in memory, and come back bit for bit. It is never stored.

#include <string>
#include <string_view>

#include "pipeline/lib/trial_runner.hpp"

namespace quadwalk {

std::string encode_report(const TrialRun& run);
// The run encode_report was given. std::runtime_error naming the field when the bytes end early
// or hold more than one report.
TrialRun decode_report(std::string_view bytes);

}  // namespace quadwalk
