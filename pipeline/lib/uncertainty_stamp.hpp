#pragma once
// What the study stages need of a trial file's /uncertainty group to know whether their
// summaries are up to date, without reading the draws.

#include <filesystem>
#include <string>

namespace quadwalk::h5 {
class File;
}

namespace quadwalk {

// From two of the group's attributes: its input_hash, "" when the file has no group (the
// analysis was off, the trial failed) or cannot be read; and whether it holds processing
// variations (processing_choices is not empty).
struct UncertaintyStamp {
  std::string input_hash;
  bool processing = false;
  bool operator==(const UncertaintyStamp&) const = default;
};

// The stamp of an open trial file (also one still being built in memory).
UncertaintyStamp uncertainty_stamp(const h5::File& file);
// The same, of the file at h5_file.
UncertaintyStamp read_uncertainty_stamp(const std::filesystem::path& h5_file);

}  // namespace quadwalk
