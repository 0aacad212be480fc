#include "pipeline/lib/uncertainty_stamp.hpp"

#include "pipeline/lib/uncertainty_stage.hpp"
#include "stages/common/h5store.hpp"

namespace quadwalk {

UncertaintyStamp uncertainty_stamp(const h5::File& file) {
  const std::string& name = uncertainty_stage().name;
  try {
    if (!file.has(name)) return {};
    const h5::Group g = file.open_group(name);
    if (!h5::has_attr(g, "input_hash")) return {};
    return {
        h5::attr_string(g, "input_hash"),
        h5::has_attr(g, "processing_choices") && !h5::attr_string(g, "processing_choices").empty()};
  } catch (const h5::Error&) {
    return {};
  }
}

UncertaintyStamp read_uncertainty_stamp(const std::filesystem::path& h5_file) {
  try {
    return uncertainty_stamp(h5::open_read(h5_file.string()));
  } catch (const h5::Error&) {
    return {};
  }
}

}  // namespace quadwalk
