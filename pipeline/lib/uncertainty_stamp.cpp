#include "pipeline/lib/uncertainty_stamp.hpp"

#include <H5Cpp.h>

#include "pipeline/lib/uncertainty_stage.hpp"
#include "stages/common/h5store.hpp"

namespace quadwalk {

UncertaintyStamp uncertainty_stamp(const H5::H5File& file) {
  const std::string& name = uncertainty_stage().name;
  try {
    if (!file.nameExists(name)) return {};
    const H5::Group g = file.openGroup(name);
    if (!h5::has_attr(g, "input_hash")) return {};
    return {
        h5::attr_string(g, "input_hash"),
        h5::has_attr(g, "processing_choices") && !h5::attr_string(g, "processing_choices").empty()};
  } catch (const H5::Exception&) {
    return {};
  }
}

UncertaintyStamp read_uncertainty_stamp(const std::filesystem::path& h5_file) {
  try {
    h5::configure_library();
    return uncertainty_stamp(H5::H5File(h5_file.string(), H5F_ACC_RDONLY));
  } catch (const H5::Exception&) {
    return {};
  }
}

}  // namespace quadwalk
