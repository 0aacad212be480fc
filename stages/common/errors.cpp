#include "stages/common/errors.hpp"

#include <utility>

namespace quadwalk {
namespace {

// ":line" and ":line:column" (each only when known), appended in place: no temporary string is
// concatenated (GCC 12 warns, wrongly, about `":" + std::to_string(line)` at -O3 with -Wrestrict).
void append_position(std::string& out, long line, long column) {
  if (line <= 0) return;
  out += ':';
  out += std::to_string(line);
  if (column <= 0) return;
  out += ':';
  out += std::to_string(column);
}

std::string format_input(const std::string& file, const std::string& message, long line,
                         long column, const std::string& field) {
  std::string out = file;
  append_position(out, line, column);
  out += ": ";
  if (!field.empty()) {
    out += "field '";
    out += field;
    out += "': ";
  }
  out += message;
  return out;
}

std::string format_config(const std::string& file, const std::string& key,
                          const std::string& message, long line, long column) {
  std::string out = file.empty() ? std::string("<command line>") : file;
  append_position(out, line, column);
  out += ": ";
  if (!key.empty()) {
    out += "key '";
    out += key;
    out += "': ";
  }
  out += message;
  return out;
}

}  // namespace

InputError::InputError(std::string file, std::string message, long line, long column,
                       std::string field)
    : std::runtime_error(format_input(file, message, line, column, field)),
      file_(std::move(file)),
      message_(std::move(message)),
      line_(line),
      column_(column),
      field_(std::move(field)) {}

ConfigError::ConfigError(std::string file, std::string key, std::string message, long line,
                         long column)
    : std::runtime_error(format_config(file, key, message, line, column)),
      file_(std::move(file)),
      key_(std::move(key)),
      line_(line) {}

NumericsError::NumericsError(std::string stage, const std::string& message)
    : std::runtime_error(stage + ": " + message), stage_(std::move(stage)) {}

std::string message_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace quadwalk
