#pragma once
// One settable parameter of a stage, declared once with its YAML key, type, unit, default, doc
// and valid range. The same declaration binds the YAML value (with the file, line and key in
// every error), prints the canonical "key=value" text that is hashed into the stage's
// provenance, and writes the row of docs/configuration.md and of `quadwalk params`.
// Plain data and std::function: no YAML or HDF5 here (pipeline/lib/params.cpp binds YAML).

#include <algorithm>
#include <any>
#include <charconv>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stages/common/errors.hpp"

namespace quadwalk {

// A scalar value from a configuration file, with where it stands.
struct ParamValue {
  std::string text;  // the scalar as written
  std::string file;  // the YAML file
  std::string key;   // "section.key" as the user would write it
  long line = 0;     // 1-based, 0 = unknown
  long column = 0;
};

// Shortest text that reads back to the same double: canonical for hashing.
inline std::string canonical_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A closed/open interval on a numeric parameter; either side may be absent.
struct Range {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;

  static Range above(double lo) { return {lo, std::nullopt, true, false}; }      // > lo
  static Range at_least(double lo) { return {lo, std::nullopt, false, false}; }  // >= lo
  static Range between(double lo, double hi) { return {lo, hi, false, false}; }  // [lo, hi]
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }       // (lo, hi)

  bool contains(double v) const {
    if (std::isnan(v)) return false;
    if (lo && (lo_open ? !(v > *lo) : !(v >= *lo))) return false;
    if (hi && (hi_open ? !(v < *hi) : !(v <= *hi))) return false;
    return true;
  }
  // "> 0", ">= 1", "[0, 100]", "(0, 1)", "" when unbounded.
  std::string text() const {
    if (lo && hi) {
      return std::string(lo_open ? "(" : "[") + canonical_number(*lo) + ", " +
             canonical_number(*hi) + (hi_open ? ")" : "]");
    }
    if (lo) return std::string(lo_open ? "> " : ">= ") + canonical_number(*lo);
    if (hi) return std::string(hi_open ? "< " : "<= ") + canonical_number(*hi);
    return "";
  }
};

struct ParamField {
  std::string key;         // YAML key inside the stage's section (or at the top, see top_level)
  std::string type;        // "number", "integer", "boolean", "one of: a, b"
  std::string unit;        // "Hz", "s", "m", "1" (dimensionless), "" (not a quantity)
  std::string doc;         // one line
  Range range;             // numbers and integers; the binding refuses values outside it
  bool top_level = false;  // set at the top of a dog file or of `defaults:` (mass_bias_p)
  // Sets the field of the stage's Params (held in the std::any) from a YAML scalar; throws
  // ConfigError naming value.file, value.line and value.key.
  std::function<void(std::any&, const ParamValue&)> set;
  // The field's value as canonical text (hash input, docs' default column).
  std::function<std::string(const std::any&)> get;
};

namespace param_detail {

[[noreturn]] inline void fail(const ParamValue& v, const std::string& what) {
  throw ConfigError(v.file, v.key, what, v.line, v.column);
}

inline double parse_number(const ParamValue& v) {
  const std::string& s = v.text;
  double x = 0.0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  const auto r = std::from_chars(begin, end, x);
  if (s.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(x)) {
    fail(v, "expected a number, got '" + s + "'");
  }
  return x;
}

inline void check_range(const ParamValue& v, const Range& r, double x) {
  if (!r.contains(x)) fail(v, "must be " + r.text() + ", got " + v.text);
}

template <class P>
P& params_of(std::any& a) {
  return std::any_cast<P&>(a);
}
// For the getters: the accessor (a member pointer or a lambda taking P&) is the same one the
// setter uses, applied to a Params it only reads.
template <class P>
P& params_of(const std::any& a) {
  return const_cast<P&>(std::any_cast<const P&>(a));
}

}  // namespace param_detail

// A real-valued parameter; `at` gives the field of the Params (a member pointer or a lambda).
template <class P, class At>
ParamField number_param(std::string key, At at, std::string unit, std::string doc,
                        Range range = {}) {
  ParamField f{std::move(key), "number", std::move(unit), std::move(doc), range, false, {}, {}};
  f.set = [at, range](std::any& a, const ParamValue& v) {
    const double x = param_detail::parse_number(v);
    param_detail::check_range(v, range, x);
    std::invoke(at, param_detail::params_of<P>(a)) = x;
  };
  f.get = [at](const std::any& a) {
    return canonical_number(std::invoke(at, param_detail::params_of<P>(a)));
  };
  return f;
}

template <class P, class At>
ParamField integer_param(std::string key, At at, std::string unit, std::string doc,
                         Range range = {}) {
  ParamField f{std::move(key), "integer", std::move(unit), std::move(doc), range, false, {}, {}};
  f.set = [at, range](std::any& a, const ParamValue& v) {
    const double x = param_detail::parse_number(v);
    if (x != std::floor(x) || std::fabs(x) > 1e9) {
      param_detail::fail(v, "expected an integer, got '" + v.text + "'");
    }
    param_detail::check_range(v, range, x);
    auto& field = std::invoke(at, param_detail::params_of<P>(a));
    field = static_cast<std::remove_reference_t<decltype(field)>>(x);
  };
  f.get = [at](const std::any& a) {
    return std::to_string(std::invoke(at, param_detail::params_of<P>(a)));
  };
  return f;
}

template <class P, class At>
ParamField boolean_param(std::string key, At at, std::string doc) {
  ParamField f{std::move(key), "boolean", "", std::move(doc), {}, false, {}, {}};
  f.set = [at](std::any& a, const ParamValue& v) {
    // YAML 1.2 core schema booleans, as yaml-cpp's as<bool> accepts them.
    static const std::vector<std::string> yes = {"true", "True", "TRUE", "yes", "Yes", "YES",
                                                 "on",   "On",   "ON",   "y",   "Y"};
    static const std::vector<std::string> no = {"false", "False", "FALSE", "no", "No", "NO",
                                                "off",   "Off",   "OFF",   "n",  "N"};
    bool value = false;
    if (std::find(yes.begin(), yes.end(), v.text) != yes.end()) {
      value = true;
    } else if (std::find(no.begin(), no.end(), v.text) == no.end()) {
      param_detail::fail(v, "expected true or false, got '" + v.text + "'");
    }
    std::invoke(at, param_detail::params_of<P>(a)) = value;
  };
  f.get = [at](const std::any& a) {
    return std::string(std::invoke(at, param_detail::params_of<P>(a)) ? "true" : "false");
  };
  return f;
}

// An enumerated parameter: `names` are the allowed spellings, `to_text`/`from_text` convert
// (from_text returns nullopt for anything else).
template <class P, class At, class ToText, class FromText>
ParamField choice_param(std::string key, At at, std::vector<std::string> names, ToText to_text,
                        FromText from_text, std::string doc) {
  std::string allowed;
  for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
  ParamField f{std::move(key), "one of: " + allowed, "", std::move(doc), {}, false, {}, {}};
  f.set = [at, allowed, from_text](std::any& a, const ParamValue& v) {
    const auto parsed = from_text(v.text);
    if (!parsed) param_detail::fail(v, "expected one of " + allowed + ", got '" + v.text + "'");
    std::invoke(at, param_detail::params_of<P>(a)) = *parsed;
  };
  f.get = [at, to_text](const std::any& a) {
    return std::string(to_text(std::invoke(at, param_detail::params_of<P>(a))));
  };
  return f;
}

}  // namespace quadwalk
