#include "stages/common/provenance.hpp"

#include "stages/common/h5store.hpp"
#include "stages/common/sha256.hpp"

namespace quadwalk {

Provenance make_provenance(const std::string& stage, long stage_version,
                           const std::string& config_text, const std::string& upstream_hash) {
  Provenance p;
  p.stage = stage;
  p.stage_version = stage_version;
  p.config_text = config_text;
  p.config_hash = sha256_hex(config_text);
  p.input_hash = sha256_hex(upstream_hash + "\n" + stage + "\n" + std::to_string(stage_version) +
                            "\n" + p.config_hash);
  return p;
}

void write_provenance(h5::Object& group, const Provenance& p) {
  h5::set_attr(group, "stage", p.stage);
  h5::set_attr(group, "stage_version", p.stage_version);
  h5::set_attr(group, "config", p.config_text);
  h5::set_attr(group, "config_hash", p.config_hash);
  h5::set_attr(group, "input_hash", p.input_hash);
}

Provenance read_provenance(const h5::Object& group) {
  Provenance p;
  p.stage = h5::attr_string(group, "stage");
  p.stage_version = h5::attr_long(group, "stage_version");
  p.config_text = h5::attr_string(group, "config");
  p.config_hash = h5::attr_string(group, "config_hash");
  p.input_hash = h5::attr_string(group, "input_hash");
  return p;
}

}  // namespace quadwalk
