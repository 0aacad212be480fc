// The quadwalk Python module's C++ core (_quadwalk): the same stages, registry and files as the
// CLI, bound once from the stage declarations (StageDecl::expose walks each stage's HDF5 layout
// table, so every stage's output reaches Python under its file names with no per-stage code).
// The Pythonic surface (DataFrames, attribute access, docstrings) is python/quadwalk/.
//
// The GIL is released around the stages and the model commands. HDF5 (Debian's build is not
// thread-safe) is used only by to_hdf5 and load_trial, under one module-wide lock.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/lib/chain.hpp"
#include "pipeline/lib/config.hpp"
#include "pipeline/lib/model_commands.hpp"
#include "pipeline/lib/params.hpp"
#include "pipeline/lib/registry.hpp"
#include "pipeline/lib/trial_runner.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/field_sink.hpp"
#include "stages/common/h5store.hpp"
#include "stages/load/file_cache.hpp"
#include "stages/load/lab_files.hpp"
#include "stages/load/trial_folder.hpp"
#include "stages/model/model_stage.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace quadwalk::python {
namespace {

std::mutex& hdf5_lock() {
  static std::mutex m;
  return m;
}

// ---- values to Python -------------------------------------------------------------------

py::object from_json(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(from_json(v));
      return l;
    }
    default: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = from_json(v);
      return d;
    }
  }
}

py::array read_only(py::array a) {
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// The fields of one stage's output as a dict of Python values; arrays of the output itself
// (stable fields) alias its memory, kept alive by `owner`, and are read-only.
class DictSink : public FieldSink {
 public:
  explicit DictSink(py::object owner) : owner_(std::move(owner)) {}
  py::dict out;

  void number(const std::string& name, const std::string&, double v) override {
    out[py::str(name)] = v;
  }
  void integer(const std::string& name, long v) override { out[py::str(name)] = v; }
  void text(const std::string& name, const std::string& v) override { out[py::str(name)] = v; }
  void texts(const std::string& name, const std::vector<std::string>& v) override {
    out[py::str(name)] = py::cast(v);
  }
  void list(const std::string& name, const std::string&, const std::vector<double>& v,
            bool stable) override {
    out[py::str(name)] = vector_array(v, stable);
  }
  void matrix(const std::string& name, const std::string&, const Eigen::MatrixXd& m,
              bool stable) override {
    const auto rows = static_cast<py::ssize_t>(m.rows());
    const auto cols = static_cast<py::ssize_t>(m.cols());
    const auto d = static_cast<py::ssize_t>(sizeof(double));
    // Eigen is column-major: the strides say so, no copy.
    py::array a(py::dtype::of<double>(), {rows, cols}, {d, d * rows}, m.data(),
                stable ? owner_ : py::object());
    out[py::str(name)] = stable ? read_only(a) : a;
  }
  void array3(const std::string& name, const std::string&,
              const std::vector<Eigen::MatrixXd>& items) override {
    // samples x items x 3, as in the file: one block per item in the output, so a copy.
    const auto k = static_cast<py::ssize_t>(items.size());
    const py::ssize_t n = items.empty() ? 0 : static_cast<py::ssize_t>(items.front().rows());
    py::array_t<double> a({n, k, static_cast<py::ssize_t>(3)});
    auto r = a.mutable_unchecked<3>();
    for (py::ssize_t j = 0; j < k; ++j) {
      const Eigen::MatrixXd& m = items[static_cast<std::size_t>(j)];
      for (py::ssize_t i = 0; i < n; ++i)
        for (py::ssize_t c = 0; c < 3; ++c) r(i, j, c) = m(i, c);
    }
    out[py::str(name)] = a;
  }
  void table(const std::string& name, const std::vector<TableColumn>& columns) override {
    py::dict t;
    for (const auto& c : columns) t[py::str(c.name)] = vector_array(*c.values, true);
    out[py::str(name)] = t;
  }

 private:
  py::array vector_array(const std::vector<double>& v, bool stable) {
    py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(v.size())},
                {static_cast<py::ssize_t>(sizeof(double))}, v.data(),
                stable ? owner_ : py::object());
    return stable ? read_only(a) : a;
  }
  py::object owner_;
};

// ---- values from Python ------------------------------------------------------------------

YAML::Node to_yaml(const py::handle& v) {
  if (v.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(v)) return YAML::Node(v.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(v)) return YAML::Node(std::to_string(v.cast<long long>()));
  if (py::isinstance<py::float_>(v)) {
    // Round-trip text: the YAML binding parses it back to the same double.
    return YAML::Node(py::repr(v).cast<std::string>());
  }
  if (py::isinstance<py::str>(v)) return YAML::Node(v.cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& [k, x] : v.cast<py::dict>()) n[py::str(k).cast<std::string>()] = to_yaml(x);
    return n;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& x : v) n.push_back(to_yaml(x));
    return n;
  }
  if (py::hasattr(v, "__fspath__")) return YAML::Node(py::str(v).cast<std::string>());
  throw ConfigError("", "",
                    "cannot use a value of Python type '" +
                        py::type::of(v).attr("__name__").cast<std::string>() + "'");
}

fs::path to_path(const py::handle& p) {
  return fs::path(py::module_::import("os").attr("fspath")(p).cast<std::string>());
}

// ---- objects -------------------------------------------------------------------------------

struct Trial {
  // The load stage's output (a Raw), held as the std::any the stage declarations take.
  std::shared_ptr<const std::any> raw;
  fs::path path;  // the folder or the (first) file read
  std::string name;
  // The bytes and digests read, for the provenance of to_hdf5 (the files as they were read).
  std::shared_ptr<FileCache> files;
};

struct Dog {
  std::shared_ptr<const DogConfig> config;
};

struct Result {
  std::shared_ptr<const StageData> data;
  std::shared_ptr<const DogConfig> dog;
  std::string trial;
  fs::path trial_dir;
  TrialSummary summary;
  std::vector<std::string> warnings;
  // The trial's files as read, for the provenance to_hdf5 writes (computed then: process() does
  // not pay for hashing); a file read back by load_trial carries its stored provenance.
  std::shared_ptr<FileCache> files;
  std::optional<std::vector<Provenance>> provenance;
  std::string run_hash;  // with `provenance`: the file's
};

Trial read_trial(const py::object& where, const std::string& lab_up) {
  LoadOptions options;
  const auto parsed = parse_lab_up(lab_up);
  if (!parsed)
    throw ConfigError("", "lab_up", "expected one of: auto, x, y, z (got '" + lab_up + "')");
  options.plates.lab_up = *parsed;
  std::vector<fs::path> files;
  if (py::isinstance<py::list>(where) || py::isinstance<py::tuple>(where)) {
    for (const auto& p : where) files.push_back(to_path(p));
  } else {
    files.push_back(to_path(where));
  }
  if (files.empty()) throw ConfigError("", "path", "expected a trial folder or lab files");
  Trial t;
  t.path = files.front();
  std::error_code ec;
  const bool folder = files.size() == 1 && fs::is_directory(files.front(), ec);
  t.name = folder ? trial_name(files.front()) : files.front().stem().string();
  t.files = std::make_shared<FileCache>();
  py::gil_scoped_release release;
  t.raw = std::make_shared<const std::any>(
      folder ? load_trial_folder(files.front(), t.files.get(), options)
             : load_lab_files(files, options, t.files.get()));
  return t;
}

Dog load_dog(const py::object& dog) {
  if (py::isinstance<py::dict>(dog)) {
    return {std::make_shared<const DogConfig>(parse_dog(to_yaml(dog), "<dog dict>", ParamSet()))};
  }
  return {std::make_shared<const DogConfig>(load_dog_file(to_path(dog)))};
}

constexpr const char* kOverrides = "<keyword arguments>";

// The dog's settings with the keyword arguments applied exactly as YAML sections would be.
ParamSet with_overrides(const DogConfig& dog, const py::dict& overrides) {
  ParamSet params = dog.params;
  const auto sections = params.registry().sections();
  for (const auto& [k, v] : overrides) {
    const std::string key = py::str(k).cast<std::string>();
    const YAML::Node node = to_yaml(v);
    if (std::find(sections.begin(), sections.end(), key) != sections.end()) {
      if (!node.IsMap()) {
        throw ConfigError(kOverrides, key, "expected a dict of the section's keys");
      }
      params.apply_section(key, node, kOverrides);
    } else if (!params.apply_top_level(key, node, kOverrides, key)) {
      std::vector<std::string> known = sections;
      for (const auto& t : params.top_level_keys()) known.push_back(t);
      throw ConfigError(kOverrides, key,
                        "unknown setting; did you mean '" + closest_key(key, known) + "'?");
    }
  }
  for (const auto& problem : params.validate()) throw ConfigError(kOverrides, "", problem);
  return params;
}

Result process(const py::object& trial, const Dog& dog_in, const py::dict& overrides) {
  auto dog = std::make_shared<DogConfig>(*dog_in.config);
  dog->params = with_overrides(*dog_in.config, overrides);
  Result r;
  auto data = std::make_shared<StageData>();
  StageContext context;
  context.dog = dog.get();
  context.config_file = dog->file.string();
  const Registry& registry = dog->params.registry();
  if (py::isinstance<Trial>(trial)) {
    const Trial& t = trial.cast<const Trial&>();
    if (overrides.contains("raw")) {
      throw ConfigError(kOverrides, "raw",
                        "the trial was already read: pass lab_up to read_trial() instead");
    }
    data->put(registry.stages().front()->name, *t.raw);
    r.trial = t.name;
    r.trial_dir = t.path;
    r.files = t.files;
  } else {
    r.trial_dir = to_path(trial);
    r.trial = trial_name(r.trial_dir);
    r.files = std::make_shared<FileCache>();
  }
  context.trial_dir = r.trial_dir;
  r.summary.dog = dog->id;
  r.summary.trial = r.trial;
  {
    py::gil_scoped_release release;
    context.files = r.files.get();
    run_chain(registry, dog->params, context, *data);
    fill_summary(r.summary, registry, *data);
    r.warnings = chain_warnings(registry, *data);
  }
  r.data = std::move(data);
  r.dog = std::move(dog);
  return r;
}

// The summary row as trials.csv has it: numbers as floats (NaN when empty), texts as str.
py::dict summary_dict(const TrialSummary& s) {
  const std::vector<SummaryField> layout = summary_layout();
  py::dict d;
  const nlohmann::ordered_json row = summary_json(s, layout);
  for (const SummaryField& f : layout) {
    const nlohmann::ordered_json& v = row.at(f.name);
    if (!v.is_null()) {
      d[py::str(f.name)] = from_json(v);
    } else if (f.text) {
      d[py::str(f.name)] = py::str("");
    } else {
      d[py::str(f.name)] = py::float_(std::nan(""));
    }
  }
  return d;
}

void to_hdf5(const Result& r, const py::object& path) {
  const fs::path file = to_path(path);
  py::gil_scoped_release release;
  const std::lock_guard<std::mutex> lock(hdf5_lock());
  // The provenance the CLI's file carries: the trial's files start the chain.
  const std::vector<Provenance> provenance =
      r.provenance ? *r.provenance : expected_provenance(r.trial_dir, *r.dog, *r.files);
  write_trial_file(file, *r.dog, r.trial, r.trial_dir, provenance,
                   r.provenance ? r.run_hash : run_hash_of(provenance), *r.data, r.summary);
}

Result load_trial(const py::object& path) {
  const fs::path file = to_path(path);
  py::gil_scoped_release release;
  const std::lock_guard<std::mutex> lock(hdf5_lock());
  try {
    const h5::File f = h5::open_read(file.string());
    const h5::Group& root = f;
    auto dog = std::make_shared<DogConfig>();
    dog->id = h5::attr_string(root, "dog");
    dog->file = h5::attr_string(root, "dog_file");
    dog->breed = h5::attr_string(root, "breed");
    dog->sex = h5::attr_string(root, "sex");
    dog->exclude_from_fig4 = h5::attr_long(root, "exclude_from_fig4") != 0;
    dog->mass_kg = h5::attr_double(root, "mass_kg");
    dog->hindlimb_m = h5::attr_double(root, "hindlimb_m");
    dog->back_m = h5::attr_double(root, "back_m");
    dog->forelimb_m = h5::attr_double(root, "forelimb_m");
    Result r;
    r.trial = h5::attr_string(root, "trial");
    r.trial_dir = h5::attr_string(root, "trial_dir");
    r.run_hash = h5::attr_string(root, "run_hash");
    r.summary = summary_from_json(nlohmann::json::parse(h5::attr_string(root, "summary_json")));
    auto data = std::make_shared<StageData>();
    r.provenance.emplace();
    for (const StageDecl* st : builtin_registry().stages()) {
      if (!f.has(st->name)) continue;
      const h5::Group g = f.open_group(st->name);
      data->put(st->name, st->read(g));
      r.provenance->push_back(read_provenance(g));
    }
    r.warnings = chain_warnings(builtin_registry(), *data);
    r.data = std::move(data);
    r.dog = std::move(dog);
    return r;
  } catch (const h5::Error& e) {
    throw InputError(file.string(), std::string("not a quadwalk trial file: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), std::string("summary_json: ") + e.what(), 0, 0, "summary_json");
  }
}

py::dict stage_fields(const py::object& self, const std::string& stage) {
  const Result& r = self.cast<const Result&>();
  const StageDecl* decl = builtin_registry().find(stage);
  if (!decl) throw py::key_error("no stage '" + stage + "'");
  if (!r.data->has(stage)) throw py::key_error("stage '" + stage + "' has no output");
  DictSink sink(self);
  decl->expose(sink, r.data->at(stage));
  return sink.out;
}

std::vector<std::string> result_stages(const Result& r) {
  std::vector<std::string> out;
  for (const auto& n : builtin_registry().names())
    if (r.data->has(n)) out.push_back(n);
  return out;
}

py::dict trial_fields(const py::object& self) {
  const Trial& t = self.cast<const Trial&>();
  DictSink sink(self);
  builtin_registry().stages().front()->expose(sink, *t.raw);
  return sink.out;
}

// ---- the model commands --------------------------------------------------------------------

std::string python_name(const std::string& key) {
  return key;
}

template <class T>
void take(const py::dict& kw, const char* key, T& field, std::vector<std::string>& used) {
  if (!kw.contains(key)) return;
  used.emplace_back(key);
  try {
    field = kw[key].cast<T>();
  } catch (const py::cast_error&) {
    throw ConfigError(
        "", key, "expected a " + std::string(std::is_same_v<T, std::string> ? "str" : "number"));
  }
}

void refuse_unknown(const py::dict& kw, const std::vector<std::string>& used,
                    const std::vector<std::string>& known) {
  for (const auto& [k, v] : kw) {
    const std::string key = py::str(k).cast<std::string>();
    if (std::find(used.begin(), used.end(), key) == used.end()) {
      throw ConfigError("", key, "unknown option; did you mean '" + closest_key(key, known) + "'?");
    }
  }
}

template <class R>
void take_morphology(const py::dict& kw, R& m, std::vector<std::string>& used) {
  take(kw, "hind_m", m.hindlimb_m, used);
  take(kw, "fore_m", m.forelimb_m, used);
  take(kw, "back_m", m.back_m, used);
  take(kw, "mass_kg", m.mass_kg, used);
  take(kw, "p", m.p, used);
}

void require(const py::dict& kw, const std::vector<std::string>& keys) {
  for (const auto& k : keys)
    if (!kw.contains(k.c_str())) throw ConfigError("", k, "is required");
}

py::dict model_command(const py::kwargs& kw) {
  require(kw, {"hind_m", "fore_m", "back_m", "mass_kg", "speed_mps", "period_s", "phase_pct"});
  ModelRequest r;
  std::vector<std::string> used;
  take_morphology(kw, r.in.morph, used);
  take(kw, "speed_mps", r.in.V_mps, used);
  take(kw, "period_s", r.in.T_s, used);
  take(kw, "phase_pct", r.in.phase_pct, used);
  take(kw, "strategy", r.strategy, used);
  take(kw, "integrator", r.integrator, used);
  take(kw, "phase_input", r.phase_input, used);
  take(kw, "steps", r.steps, used);
  refuse_unknown(kw, used,
                 {"hind_m", "fore_m", "back_m", "mass_kg", "p", "speed_mps", "period_s",
                  "phase_pct", "strategy", "integrator", "phase_input", "steps"});
  auto out = std::make_shared<model::ModelOutput>();
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    *out = run_model_request(r, python_name);
    j = model_json(*out);
  }
  py::dict d = from_json(j).cast<py::dict>();
  // The series, as the model group's table (`quadwalk model -o`): held by a capsule.
  auto matched = std::make_shared<const std::any>(matched_model(*out, out->series));
  py::capsule owner(new std::shared_ptr<const std::any>(matched),
                    [](void* p) { delete static_cast<std::shared_ptr<const std::any>*>(p); });
  DictSink sink(owner);
  model_stage().expose(sink, *matched);
  d["series"] = sink.out["series"];
  return d;
}

py::dict limit_command(const py::kwargs& kw) {
  require(kw, {"hind_m", "fore_m", "back_m", "mass_kg", "theta_hind_deg", "phase_pct"});
  LimitRequest r;
  std::vector<std::string> used;
  take_morphology(kw, r.morph, used);
  take(kw, "theta_hind_deg", r.theta_hind_deg, used);
  take(kw, "phase_pct", r.phase_pct, used);
  take(kw, "steps", r.steps, used);
  take(kw, "integrator", r.integrator, used);
  refuse_unknown(kw, used,
                 {"hind_m", "fore_m", "back_m", "mass_kg", "p", "theta_hind_deg", "phase_pct",
                  "steps", "integrator"});
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    j = limit_json(run_limit_request(r, python_name));
  }
  return from_json(j).cast<py::dict>();
}

// The sweep's CSV text and settings (the DataFrame is made in Python from the same text).
py::tuple sweep_command(const py::kwargs& kw) {
  SweepRequest r;
  std::vector<std::string> used;
  take(kw, "panel", r.panel, used);
  take(kw, "theta_hind_deg", r.theta_hind_deg, used);
  take(kw, "froude", r.froude, used);
  take(kw, "step_pct", r.step_pct, used);
  take(kw, "steps", r.steps, used);
  refuse_unknown(kw, used, {"panel", "theta_hind_deg", "froude", "step_pct", "steps"});
  SweepResult s;
  {
    py::gil_scoped_release release;
    s = run_sweep_request(r, python_name);
  }
  return py::make_tuple(s.csv, from_json(s.settings));
}

py::list params_rows() {
  py::list out;
  for (const auto& r : param_rows()) {
    py::dict d;
    d["section"] = r.section;
    d["stage"] = r.stage;
    d["key"] = r.key;
    d["type"] = r.type;
    d["unit"] = r.unit;
    d["default"] = r.default_value;
    d["range"] = r.range;
    d["doc"] = r.doc;
    out.append(d);
  }
  return out;
}

// The C++ chain alone, n times on the same in-memory trial (for the benchmark against
// process(): python/bench_process.py).
double chain_seconds(const Trial& t, const Dog& dog, int n) {
  py::gil_scoped_release release;
  const Registry& registry = dog.config->params.registry();
  StageContext context;
  context.dog = dog.config.get();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    StageData data;
    data.put(registry.stages().front()->name, *t.raw);
    run_chain(registry, dog.config->params, context, data);
    TrialSummary s;
    fill_summary(s, registry, data);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace
}  // namespace quadwalk::python

PYBIND11_MODULE(_quadwalk, m) {
  using namespace quadwalk;
  using namespace quadwalk::python;
  m.doc() = "quadwalk's C++ core; use the `quadwalk` package (python/quadwalk/__init__.py).";

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  static py::exception<NumericsError> numerics_error(m, "NumericsError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise = [](py::handle cls, const char* what, const py::dict& attrs) {
      py::object e = cls(what);
      for (const auto& [k, v] : attrs) py::setattr(e, k, v);
      PyErr_SetObject(cls.ptr(), e.ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::dict a;
      a["file"] = e.file();
      a["line"] = e.line();
      a["column"] = e.column();
      a["field"] = e.field();
      raise(input_error, e.what(), a);
    } catch (const ConfigError& e) {
      py::dict a;
      a["file"] = e.file();
      a["key"] = e.key();
      a["line"] = e.line();
      raise(config_error, e.what(), a);
    } catch (const NumericsError& e) {
      py::dict a;
      a["stage"] = e.stage();
      raise(numerics_error, e.what(), a);
    }
  });

  py::class_<Trial>(m, "Trial")
      .def_property_readonly("name", [](const Trial& t) { return t.name; })
      .def_property_readonly("path", [](const Trial& t) { return t.path.string(); })
      .def("fields", &trial_fields);
  py::class_<Dog>(m, "Dog")
      .def_property_readonly("id", [](const Dog& d) { return d.config->id; })
      .def_property_readonly("file", [](const Dog& d) { return d.config->file.string(); })
      .def_property_readonly("mass_kg", [](const Dog& d) { return d.config->mass_kg; })
      .def_property_readonly("hindlimb_m", [](const Dog& d) { return d.config->hindlimb_m; })
      .def_property_readonly("forelimb_m", [](const Dog& d) { return d.config->forelimb_m; })
      .def_property_readonly("back_m", [](const Dog& d) { return d.config->back_m; });
  py::class_<Result>(m, "Result")
      .def_property_readonly("dog", [](const Result& r) { return r.dog->id; })
      .def_property_readonly("trial", [](const Result& r) { return r.trial; })
      .def_property_readonly("summary", [](const Result& r) { return summary_dict(r.summary); })
      .def_property_readonly("warnings", [](const Result& r) { return r.warnings; })
      .def("stages", &result_stages)
      .def("stage", &stage_fields)
      .def("to_hdf5", &to_hdf5);

  m.def("read_trial", &read_trial, py::arg("path"), py::arg("lab_up") = "auto");
  m.def("load_dog", &load_dog, py::arg("dog"));
  m.def("process", &process, py::arg("trial"), py::arg("dog"), py::arg("overrides"));
  m.def("load_trial", &load_trial, py::arg("path"));
  m.def("model", &model_command);
  m.def("limit", &limit_command);
  m.def("sweep", &sweep_command);
  m.def("params", &params_rows);
  m.def("stage_names", [] { return builtin_registry().names(); });
  m.def("summary_columns", [] {
    std::vector<std::pair<std::string, bool>> out;  // (column, is text)
    for (auto& f : summary_layout()) out.emplace_back(std::move(f.name), f.text);
    return out;
  });
  m.def("chain_seconds", &chain_seconds);
}
