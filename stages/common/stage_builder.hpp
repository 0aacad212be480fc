#pragma once
// StageBuilder<Params, Output>: declares a stage with its types checked at compile time and
// erases them into a StageDecl (stage.hpp). A stage's declaration reads, top to bottom, as the
// stage's whole contract: name and version, what it reads, its parameters, its compute (the
// pure core), its HDF5 layout and its summary columns. See stages/com/com_stage.cpp.

#include <any>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stages/common/h5layout.hpp"
#include "stages/common/stage.hpp"

namespace quadwalk {

// The Params of a stage without settings.
struct NoParams {
  std::vector<std::string> validate() const { return {}; }
};

template <class P, class Out>
class StageBuilder {
 public:
  using Compute = std::function<Out(const StageContext&, const StageData&, const P&)>;

  StageBuilder(std::string name, long version, std::string doc) {
    d_.name = std::move(name);
    d_.version = version;
    d_.doc = std::move(doc);
    d_.default_params = [] { return std::any(P{}); };
    d_.validate = [](const std::any& p) { return std::any_cast<const P&>(p).validate(); };
  }
  StageBuilder& reads(std::vector<std::string> stages) {
    d_.reads = std::move(stages);
    return *this;
  }
  StageBuilder& reads_dog(std::vector<std::string> fields) {
    d_.reads_dog = std::move(fields);
    return *this;
  }
  StageBuilder& reads_trial_files() {
    d_.reads_trial_files = true;
    return *this;
  }
  // A parameter made with number_param<P>, integer_param<P>, ... (param_field.hpp).
  StageBuilder& param(ParamField f) {
    d_.params.push_back(std::move(f));
    return *this;
  }
  // An optional stage (StageDecl::enabled), and what its section's presence sets.
  StageBuilder& enabled_when(std::function<bool(const P&)> fn) {
    d_.enabled = [fn = std::move(fn)](const std::any& p) { return fn(std::any_cast<const P&>(p)); };
    return *this;
  }
  StageBuilder& on_section(std::function<void(P&)> fn) {
    d_.on_section = [fn = std::move(fn)](std::any& p) { fn(std::any_cast<P&>(p)); };
    return *this;
  }
  StageBuilder& compute(Compute fn) {
    d_.compute = [fn = std::move(fn)](const StageContext& c, const StageData& in,
                                      const std::any& p) {
      return std::any(fn(c, in, std::any_cast<const P&>(p)));
    };
    return *this;
  }
  StageBuilder& layout(h5::Layout<Out> l) {
    d_.layout = l.items();
    auto shared = std::make_shared<const h5::Layout<Out>>(std::move(l));
    d_.write = [shared](h5::Group& g, const std::any& o) {
      shared->write(g, std::any_cast<const Out&>(o));
    };
    d_.read = [shared](const h5::Group& g) { return std::any(shared->read(g)); };
    d_.expose = [shared](FieldSink& s, const std::any& o) {
      shared->expose(s, std::any_cast<const Out&>(o));
    };
    return *this;
  }
  StageBuilder& column(std::string name, std::string unit, std::string doc,
                       std::function<std::optional<double>(const Out&)> value) {
    SummaryColumn c;
    c.name = std::move(name);
    c.unit = std::move(unit);
    c.doc = std::move(doc);
    c.number = [value = std::move(value)](const std::any& o) {
      return value(std::any_cast<const Out&>(o));
    };
    d_.columns.push_back(std::move(c));
    return *this;
  }
  StageBuilder& text_column(std::string name, std::string doc,
                            std::function<std::string(const Out&)> value) {
    SummaryColumn c;
    c.name = std::move(name);
    c.doc = std::move(doc);
    c.text = true;
    c.text_value = [value = std::move(value)](const std::any& o) {
      return value(std::any_cast<const Out&>(o));
    };
    d_.columns.push_back(std::move(c));
    return *this;
  }
  StageBuilder& flags(std::function<std::vector<std::string>(const Out&)> fn) {
    d_.flags = [fn = std::move(fn)](const std::any& o) { return fn(std::any_cast<const Out&>(o)); };
    return *this;
  }
  StageBuilder& warnings(std::function<std::vector<std::string>(const Out&)> fn) {
    d_.warnings = [fn = std::move(fn)](const std::any& o) {
      return fn(std::any_cast<const Out&>(o));
    };
    return *this;
  }
  StageDecl build() const { return d_; }

 private:
  StageDecl d_;
};

}  // namespace quadwalk
