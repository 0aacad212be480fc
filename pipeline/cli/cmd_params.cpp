// `quadwalk params [--json | --markdown]`: every settable key of every stage (section, key,
// type, unit, default, valid range, meaning), from the stage registry. The same rows are the
// reference tables of docs/configuration.md (--markdown prints them; a test keeps the page
// equal to it).

#include <fmt/core.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/params.hpp"

namespace quadwalk::cli {

void add_params_command(CLI::App& app, int& exit_code) {
  struct Options {
    bool json = false;
    bool markdown = false;
    bool layout = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub =
      app.add_subcommand("params", "Every settable key of every stage, with type, unit, default");
  auto* json = sub->add_flag("--json", opt->json, "one JSON object per key, as a list");
  sub->add_flag("--markdown", opt->markdown, "the reference tables of docs/configuration.md")
      ->excludes(json);
  sub->add_flag("--layout", opt->layout, "every stage group's HDF5 layout (docs/pipeline.md)")
      ->excludes(json);
  sub->callback([opt, &exit_code] {
    const std::vector<ParamRow> rows = param_rows();
    if (opt->layout) {
      std::cout << layout_reference_markdown();
    } else if (opt->markdown) {
      std::cout << param_reference_markdown();
    } else if (opt->json) {
      nlohmann::ordered_json out = nlohmann::ordered_json::array();
      for (const auto& r : rows) {
        out.push_back({{"section", r.section},
                       {"stage", r.stage},
                       {"key", r.key},
                       {"type", r.type},
                       {"unit", r.unit},
                       {"default", r.default_value},
                       {"range", r.range},
                       {"doc", r.doc}});
      }
      std::cout << out.dump(2) << "\n";
    } else {
      std::cout << fmt::format("{:<32} {:<14} {:<8} {:<20} {:<12} {}\n", "key", "type", "unit",
                               "default", "valid", "meaning");
      for (const auto& r : rows) {
        const std::string key = r.section.empty() ? r.key : r.section + "." + r.key;
        const std::string type = r.type.rfind("one of", 0) == 0 ? "choice" : r.type;
        std::cout << fmt::format("{:<32} {:<14} {:<8} {:<20} {:<12} {}{}\n", key, type, r.unit,
                                 r.default_value, r.range, r.doc,
                                 type == "choice" ? " (" + r.type + ")" : "");
      }
    }
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
