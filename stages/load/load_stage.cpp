#include "stages/load/load_stage.hpp"

#include "stages/common/stage_builder.hpp"
#include "stages/load/load_h5.hpp"
#include "stages/load/trial_folder.hpp"

namespace quadwalk {

const StageDecl& load_stage() {
  static const StageDecl decl =
      StageBuilder<NoParams, Raw>("raw", kLoadVersion, "the trial's force and marker files as read")
          .reads_trial_files()
          .compute([](const StageContext& c, const StageData&, const NoParams&) {
            return load_trial_folder(c.trial_dir, c.files);
          })
          .layout(h5::Layout<Raw>().adapter(write_raw, read_raw,
                                            "written by write_raw (stages/load/load_h5.hpp)"))
          .warnings([](const Raw& raw) { return raw.warnings; })
          .build();
  return decl;
}

}  // namespace quadwalk
