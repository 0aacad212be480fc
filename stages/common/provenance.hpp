#pragma once
// Provenance of one stage group in a trial's HDF5 file: which stage wrote
// it, the stage's version, the hash of the configuration it used and the
// hash of its inputs (the upstream group's input_hash chained with this
// stage's configuration and version). A stage is fresh when its recorded
// input_hash equals the one the current inputs would give.

#include <string>
#include "stages/common/h5store.hpp"

namespace quadwalk {

struct Provenance {
  std::string stage;
  long stage_version = 1;
  std::string config_text;  // canonical "key=value" lines of the stage's parameters
  std::string config_hash;  // sha256 of config_text
  std::string input_hash;   // sha256(upstream input_hash, stage, version, config_hash)
};

Provenance make_provenance(const std::string& stage, long stage_version,
                           const std::string& config_text, const std::string& upstream_hash);

void write_provenance(h5::Object& group, const Provenance& p);
Provenance read_provenance(const h5::Object& group);

}  // namespace quadwalk
