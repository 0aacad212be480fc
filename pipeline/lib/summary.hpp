#pragma once
// One row of trials.csv (docs/spec/interface.md): the interface's columns in their contracted
// order, then quadwalk's extra columns. Every column but dog, trial, status and flags is
// declared by the stage that produces it (StageDecl::columns), so a new stage's columns reach
// the row, the CSV and `trial --json` with no edit here.

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/lib/registry.hpp"

namespace quadwalk {

struct TrialSummary {
  std::string dog;
  std::string trial;
  std::string status = "ok";  // "ok" or "failed: <reason>"
  std::string flags;          // ';'-separated findings that did not fail the trial, e.g. "drift"
  // The stages' columns by name; an absent entry is an empty field. Non-finite numbers are
  // never stored (set_number drops them): one representation of "no value", empty.
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;

  bool ok() const { return status == "ok"; }
  std::optional<double> number(const std::string& column) const;
  std::string text(const std::string& column) const;
  void set_number(const std::string& column, std::optional<double> value);
};

// dog, trial, status, the interface's columns, flags, then the stages' other columns: those
// quadwalk has always written in their established order, then any further ones in the
// registry's stage order.
std::vector<std::string> summary_columns(const Registry& registry = builtin_registry());
// The same columns, each with whether it holds text (dog, trial, status, flags and the stages'
// text columns such as direction) or a number.
struct SummaryField {
  std::string name;
  bool text = false;
};
std::vector<SummaryField> summary_layout(const Registry& registry = builtin_registry());
// The row's fields as CSV text (quoted where needed), in summary_columns() order; numbers with
// 6 significant digits (%.6g).
std::string summary_csv_row(const TrialSummary& s, const Registry& registry = builtin_registry());
// The same with the layout given, for many rows of one registry.
std::string summary_csv_row(const TrialSummary& s, const std::vector<SummaryField>& layout);
std::string summary_csv_header(const Registry& registry = builtin_registry());
// A CSV field: quoted when it holds a comma, a quote or a line break (a line break written as a
// space). For quadwalk's own words (the stages' text columns: direction, flags).
std::string csv_quoted(const std::string& s);
// A CSV field of text from the user's files and folders (dog, trial, breed, sex, a status that
// quotes them): as csv_quoted, after a leading ' for text starting with = + - @, a tab or a
// carriage return, which a spreadsheet would run as a formula (docs/spec/interface.md).
// Numbers never go through it: -0.5 stays -0.5.
std::string csv_text(const std::string& s);
// Keys = summary_columns(); empty fields are null.
nlohmann::ordered_json summary_json(const TrialSummary& s,
                                    const Registry& registry = builtin_registry());
// The same with the layout given (its keys are the layout's names, in its order).
nlohmann::ordered_json summary_json(const TrialSummary& s, const std::vector<SummaryField>& layout);
// Inverse of summary_json (missing keys left empty; numbers and texts by their JSON type).
TrialSummary summary_from_json(const nlohmann::json& j);

}  // namespace quadwalk
