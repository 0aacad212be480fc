#include "stages/load/trial_yaml.hpp"

#include <yaml.h>

#include <map>
#include <optional>

#include "stages/common/errors.hpp"

namespace quadwalk {
namespace {

// trial.yaml is read with libyaml's event parser rather than yaml-cpp (which reads the
// configuration files): a study reads one trial.yaml per trial, and the synthetic trials' truth
// block makes most of the file. yaml-cpp's scanner took ~250 us for the bundled 1.3 KB file,
// libyaml's ~35 us (docs/performance.md), and the whole file, truth block included, is still
// parsed as YAML, so a fault anywhere is reported where it is.
class Events {
 public:
  Events(std::string_view text, const std::string& file) : file_(file) {
    if (yaml_parser_initialize(&parser_) == 0) {
      throw InputError(file_, "cannot start the YAML parser (out of memory)");
    }
    yaml_parser_set_input_string(&parser_, reinterpret_cast<const unsigned char*>(text.data()),
                                 text.size());
  }
  ~Events() {
    if (have_) yaml_event_delete(&event_);
    yaml_parser_delete(&parser_);
  }
  Events(const Events&) = delete;
  Events& operator=(const Events&) = delete;

  // The next event (valid until the following call); a YAML fault is an InputError.
  const yaml_event_t& next() {
    if (have_) yaml_event_delete(&event_);
    have_ = false;
    if (yaml_parser_parse(&parser_, &event_) == 0) {
      std::string what = parser_.problem != nullptr ? parser_.problem : "unreadable YAML";
      if (parser_.context != nullptr) what = std::string(parser_.context) + ": " + what;
      throw InputError(file_, "not valid YAML: " + what,
                       static_cast<long>(parser_.problem_mark.line) + 1,
                       static_cast<long>(parser_.problem_mark.column) + 1);
    }
    have_ = true;
    return event_;
  }

 private:
  const std::string& file_;
  yaml_parser_t parser_{};
  yaml_event_t event_{};
  bool have_ = false;
};

long line_of(const yaml_event_t& e) {
  return static_cast<long>(e.start_mark.line) + 1;
}
long column_of(const yaml_event_t& e) {
  return static_cast<long>(e.start_mark.column) + 1;
}

std::optional<std::string> anchor_of(const yaml_event_t& e) {
  const yaml_char_t* a = nullptr;
  if (e.type == YAML_SCALAR_EVENT) a = e.data.scalar.anchor;
  if (e.type == YAML_SEQUENCE_START_EVENT) a = e.data.sequence_start.anchor;
  if (e.type == YAML_MAPPING_START_EVENT) a = e.data.mapping_start.anchor;
  if (a == nullptr) return std::nullopt;
  return std::string(reinterpret_cast<const char*>(a));
}

// A plain scalar that YAML reads as null (`~`, `null`, nothing) is no text.
bool is_null_scalar(const yaml_event_t& e) {
  if (e.data.scalar.style != YAML_PLAIN_SCALAR_STYLE) return false;
  const std::string v(reinterpret_cast<const char*>(e.data.scalar.value), e.data.scalar.length);
  return v.empty() || v == "~" || v == "null" || v == "Null" || v == "NULL";
}

std::string scalar_text(const yaml_event_t& e) {
  return {reinterpret_cast<const char*>(e.data.scalar.value), e.data.scalar.length};
}

// One value of the document: a scalar's text, or nullopt for null, a sequence or a mapping
// (anything that is not text). Nested content is read to its end, so faults inside it are
// found. Anchors are remembered so that an alias resolves to what it names.
using Anchors = std::map<std::string, std::optional<std::string>>;

std::optional<std::string> read_value(Events& ev, const yaml_event_t& first, Anchors& anchors,
                                      const std::string& file) {
  std::optional<std::string> text;
  switch (first.type) {
    case YAML_SCALAR_EVENT:
      if (!is_null_scalar(first)) text = scalar_text(first);
      break;
    case YAML_ALIAS_EVENT: {
      const std::string name(reinterpret_cast<const char*>(first.data.alias.anchor));
      const auto it = anchors.find(name);
      if (it == anchors.end()) {
        throw InputError(file, "not valid YAML: unknown anchor '" + name + "'", line_of(first),
                         column_of(first));
      }
      return it->second;
    }
    case YAML_SEQUENCE_START_EVENT:
    case YAML_MAPPING_START_EVENT: {
      const std::optional<std::string> anchor = anchor_of(first);
      for (int depth = 1; depth > 0;) {
        const yaml_event_t& e = ev.next();
        if (e.type == YAML_SEQUENCE_START_EVENT || e.type == YAML_MAPPING_START_EVENT) {
          ++depth;
        } else if (e.type == YAML_SEQUENCE_END_EVENT || e.type == YAML_MAPPING_END_EVENT) {
          --depth;
        } else if (e.type == YAML_ALIAS_EVENT) {
          const std::string name(reinterpret_cast<const char*>(e.data.alias.anchor));
          if (!anchors.count(name)) {
            throw InputError(file, "not valid YAML: unknown anchor '" + name + "'", line_of(e),
                             column_of(e));
          }
        }
        // Anchors inside: a scalar's names its text, a sequence's or mapping's no text.
        if (const auto a = anchor_of(e)) {
          anchors[*a] = e.type == YAML_SCALAR_EVENT && !is_null_scalar(e)
                            ? std::optional<std::string>(scalar_text(e))
                            : std::nullopt;
        }
      }
      if (anchor) anchors[*anchor] = std::nullopt;
      return std::nullopt;
    }
    default:
      break;
  }
  if (const auto a = anchor_of(first)) anchors[*a] = text;
  return text;
}

}  // namespace

TrialMeta parse_trial_yaml(std::string_view text, const std::string& file,
                           std::vector<std::string>& warnings) {
  Events ev(text, file);
  TrialMeta meta;
  ev.next();  // stream start
  const yaml_event_t* e = &ev.next();
  if (e->type == YAML_STREAM_END_EVENT) return meta;  // an empty file
  e = &ev.next();                                     // after the document start: the root
  Anchors anchors;
  if (e->type == YAML_SCALAR_EVENT && is_null_scalar(*e)) return meta;
  if (e->type != YAML_MAPPING_START_EVENT) {
    throw InputError(file, "expected a mapping of keys (dog, speed_label, notes, truth)",
                     line_of(*e));
  }
  if (const auto a = anchor_of(*e)) anchors[*a] = std::nullopt;
  while (true) {
    const yaml_event_t& key = ev.next();
    if (key.type == YAML_MAPPING_END_EVENT) break;
    const long line = line_of(key);
    const long column = column_of(key);
    // A complex or empty key (`? [a, b]`, `: x`) is no key of ours.
    if (key.type != YAML_SCALAR_EVENT || is_null_scalar(key)) {
      throw InputError(file, "expected a plain text key (dog, speed_label, notes, truth)", line,
                       column);
    }
    const std::string name = scalar_text(key);
    if (const auto a = anchor_of(key)) anchors[*a] = name;
    const std::optional<std::string> value = read_value(ev, ev.next(), anchors, file);
    auto scalar = [&](std::string& out) {
      if (!value) throw InputError(file, "expected a text value", line, column, name);
      out = *value;
    };
    if (name == "dog") {
      scalar(meta.dog);
    } else if (name == "speed_label") {
      scalar(meta.speed_label);
    } else if (name == "notes") {
      scalar(meta.notes);
    } else if (name == "truth") {
      // Written by synthetic generators for tests; processing never reads it.
    } else {
      warnings.push_back(file + ":" + std::to_string(line) + ": unknown key '" + name +
                         "' ignored (known: dog, speed_label, notes, truth)");
    }
  }
  // The rest of the document must be valid too (its end, and nothing but further documents).
  for (const yaml_event_t* rest = &ev.next(); rest->type != YAML_STREAM_END_EVENT;
       rest = &ev.next()) {
    if (rest->type == YAML_DOCUMENT_END_EVENT) break;
  }
  return meta;
}

}  // namespace quadwalk
