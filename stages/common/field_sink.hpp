#pragma once
// A stage's output as named fields, for bindings (the Python module, python/): the same walk of
// the stage's h5::Layout table as the HDF5 write, so every field reaches Python under the name,
// units and shape it has in the trial file, with no binding written per stage.
//
// References passed with `stable = true` point into the stage's output itself and stay valid
// as long as it does (a binding may alias them without a copy); `stable = false` marks a value
// made for the call (record fields gathered into a list, a gap table), to be copied.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace quadwalk {

class FieldSink {
 public:
  struct TableColumn {
    std::string name, unit;
    const std::vector<double>* values = nullptr;  // stable: inside the output
  };

  virtual ~FieldSink() = default;
  virtual void number(const std::string& name, const std::string& unit, double value) = 0;
  virtual void integer(const std::string& name, long value) = 0;
  virtual void text(const std::string& name, const std::string& value) = 0;
  virtual void texts(const std::string& name, const std::vector<std::string>& values) = 0;
  virtual void list(const std::string& name, const std::string& unit,
                    const std::vector<double>& values, bool stable) = 0;
  // Rows = samples (column-major Eigen storage).
  virtual void matrix(const std::string& name, const std::string& unit, const Eigen::MatrixXd& m,
                      bool stable) = 0;
  // One samples x 3 matrix per item: samples x items x 3 in the file.
  virtual void array3(const std::string& name, const std::string& unit,
                      const std::vector<Eigen::MatrixXd>& items) = 0;
  virtual void table(const std::string& name, const std::vector<TableColumn>& columns) = 0;
};

}  // namespace quadwalk
