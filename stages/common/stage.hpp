#pragma once
// A stage's declaration: everything the pipeline needs to know about one stage, written once,
// in the stage's own folder (stages/<x>/<x>_stage.cpp). The pipeline's trial runner, the
// configuration binding and its validation, the config hash, the HDF5 layout, the trials.csv
// row, `quadwalk params` and docs/configuration.md are all derived from these declarations
// (pipeline/lib/registry.hpp holds the ordered list). DEVELOPERS.md, "Adding a stage".
//
// A declaration is built with the typed StageBuilder<Params, Output> (stage_builder.hpp), which
// checks the types at compile time and erases them into this plain struct.

#include <any>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "stages/common/param_field.hpp"
#include "stages/common/subject.hpp"

namespace quadwalk::h5 {
class Group;
}

namespace quadwalk {

class FieldSink;
class FileCache;
class ParamSet;

// What a stage's compute may use besides the outputs of earlier stages.
struct StageContext {
  const Subject* dog = nullptr;     // the dog's morphology and marker names
  std::filesystem::path trial_dir;  // the trial folder (the load stage reads it)
  std::string config_file;          // where the parameters came from, for ConfigError
  FileCache* files = nullptr;       // each input file read and hashed once
  // Every stage's settings, set by the pipeline's run_chain (pipeline/lib/chain.hpp). Opaque to
  // stages/: only a stage declared in pipeline/lib that re-runs the chain (the uncertainty
  // draws, pipeline/lib/uncertainty_stage.cpp) uses it.
  const ParamSet* params = nullptr;
  // Only the summary row's values are wanted (the uncertainty draws, which keep nothing else):
  // a stage may then leave out outputs that none of its summary columns, flags or warnings nor
  // any later stage reads (the model stage skips its series). Off for every stored result.
  bool summary_only = false;
};

// The outputs of the stages computed (or read back) so far, by stage name.
class StageData {
 public:
  template <class T>
  const T& get(const std::string& stage) const {
    const auto it = outputs_.find(stage);
    if (it == outputs_.end()) throw std::logic_error("stage '" + stage + "' has no output yet");
    const T* p = std::any_cast<T>(&it->second);
    if (!p) throw std::logic_error("stage '" + stage + "' has an output of another type");
    return *p;
  }
  bool has(const std::string& stage) const { return outputs_.count(stage) != 0; }
  const std::any& at(const std::string& stage) const { return outputs_.at(stage); }
  void put(const std::string& stage, std::any output) { outputs_[stage] = std::move(output); }
  // Moves a stage's output out (the uncertainty draws hand their perturbed Raw back to the
  // draw loop, which refills the same buffers for the next draw).
  template <class T>
  T take(const std::string& stage) {
    const auto it = outputs_.find(stage);
    if (it == outputs_.end()) throw std::logic_error("stage '" + stage + "' has no output yet");
    T* p = std::any_cast<T>(&it->second);
    if (!p) throw std::logic_error("stage '" + stage + "' has an output of another type");
    T out = std::move(*p);
    outputs_.erase(it);
    return out;
  }

 private:
  std::map<std::string, std::any> outputs_;
};

// One entry of a stage group's HDF5 layout, for the docs (h5layout.hpp builds them).
struct LayoutItem {
  std::string name;
  std::string kind;  // "attribute", "list attribute", "dataset", "table", "table column"
  std::string unit;
  std::string doc;
};

// One column a stage adds to the trial's summary row (trials.csv, `trial --json`).
struct SummaryColumn {
  std::string name;  // the column, with its units' suffix (V_mps, ER, theta_hind_deg)
  std::string unit;  // "1" for dimensionless, "" for text
  std::string doc;
  bool text = false;  // a text column (direction) rather than a number
  // The value from the stage's output (std::any holding the Output type); nullopt = empty.
  std::function<std::optional<double>(const std::any&)> number;
  std::function<std::string(const std::any&)> text_value;
};

struct StageDecl {
  std::string name;  // HDF5 group, YAML section, provenance "stage"
  long version = 1;  // bump when the numerics or the group's layout change
  std::string doc;   // one line: what the stage does (with the paper's equations)
  // Earlier stages whose outputs compute reads (their input hashes chain into this one's).
  std::vector<std::string> reads;
  // Dog facts compute reads (Subject field names, see subject.hpp); part of the config hash.
  std::vector<std::string> reads_dog;
  // True for the stage that reads the trial folder's files (their hashes start the chain).
  bool reads_trial_files = false;

  std::vector<ParamField> params;            // the keys of this stage's YAML section
  std::function<std::any()> default_params;  // a Params with every default
  std::function<std::vector<std::string>(const std::any&)> validate;  // Params::validate
  // An optional stage: computed only when this says so for its Params (empty = always). When
  // off it costs nothing: not computed, no HDF5 group, not part of the trial file's run hash.
  // It must be one that no other stage reads.
  std::function<bool(const std::any&)> enabled;
  // Called on the Params when a configuration file has the stage's section, before its keys are
  // applied: an optional stage that the section's presence turns on.
  std::function<void(std::any&)> on_section;

  // The stage's pure core, wrapped: (context, earlier outputs, params) -> Output.
  std::function<std::any(const StageContext&, const StageData&, const std::any&)> compute;
  // The HDF5 adapter: one table-driven layout, so read(write(x)) == x by construction.
  std::function<void(h5::Group&, const std::any&)> write;
  std::function<std::any(const h5::Group&)> read;
  std::vector<LayoutItem> layout;  // what write() writes, for the docs
  // The same fields, by the same names, to a FieldSink (field_sink.hpp): the Python module.
  std::function<void(FieldSink&, const std::any&)> expose;

  std::vector<SummaryColumn> columns;  // this stage's summary columns
  // Flags the output raises without failing the trial (trials.csv `flags`), e.g. "drift".
  std::function<std::vector<std::string>(const std::any&)> flags;
  // Non-fatal findings for the log; the same whether the output was computed or read back.
  std::function<std::vector<std::string>(const std::any&)> warnings;

  bool is_enabled(const std::any& settings) const { return !enabled || enabled(settings); }

  const ParamField* param(const std::string& key) const {
    for (const auto& p : params) {
      if (p.key == key) return &p;
    }
    return nullptr;
  }
};

}  // namespace quadwalk
