#pragma once
// The three error types of quadwalk, one per boundary (docs/spec/architecture.md).
// Thrown where the fault is found, with enough context that the user can fix
// the input without reading the code; caught once per trial by the pipeline.

#include <stdexcept>
#include <string>

namespace quadwalk {

// A fault in an input file: names the file and, where there is one, the line
// (1-based), the column (1-based) and the field or key.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string message, long line = 0, long column = 0,
             std::string field = {});
  const std::string& file() const { return file_; }
  long line() const { return line_; }
  long column() const { return column_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::string message_;
  long line_;
  long column_;
  std::string field_;
};

// A fault in configuration (YAML file or command-line options): names the
// file, the line and the key.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, std::string key, std::string message, long line = 0,
              long column = 0);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  long line() const { return line_; }

 private:
  std::string file_;
  std::string key_;
  long line_;
};

// A numerical method that could not produce a trustworthy answer for this
// trial (a solver that did not converge, a step the data do not cover, a
// physical check that failed). Names the stage.
class NumericsError : public std::runtime_error {
 public:
  NumericsError(std::string stage, const std::string& message);
  const std::string& stage() const { return stage_; }

 private:
  std::string stage_;
};

// A number as the messages show it: printf's %g (six significant digits, "nan", "inf").
std::string message_number(double v);

}  // namespace quadwalk
