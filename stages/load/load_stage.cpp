#include "stages/load/load_stage.hpp"

#include "stages/common/param_field.hpp"
#include "stages/common/stage_builder.hpp"
#include "stages/load/load_h5.hpp"
#include "stages/load/trial_folder.hpp"

namespace quadwalk {

const StageDecl& load_stage() {
  static const StageDecl decl =
      StageBuilder<LoadOptions, Raw>("raw", kLoadVersion,
                                     "the trial's force and marker files as read")
          .reads_trial_files()
          .param(choice_param<LoadOptions>(
              "lab_up", [](LoadOptions& o) -> LabUp& { return o.plates.lab_up; }, lab_up_names(),
              [](LabUp u) { return std::string(to_string(u)); },
              [](const std::string& s) { return parse_lab_up(s); },
              "the lab axis pointing up in the files (auto: from the force plates' normals); "
              "force and markers are rotated into a z-up frame"))
          .compute([](const StageContext& c, const StageData&, const LoadOptions& o) {
            return load_trial_folder(c.trial_dir, c.files, o);
          })
          .layout(h5::Layout<Raw>().adapter(write_raw, read_raw, expose_raw,
                                            "written by write_raw (stages/load/load_h5.hpp)"))
          .warnings([](const Raw& raw) { return raw.warnings; })
          .build();
  return decl;
}

}  // namespace quadwalk
