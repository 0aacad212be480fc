#pragma once
// Small helpers over HDF5's C API for the trial files: every numeric dataset carries a `units`
// attribute, every scalar result is a group attribute whose name ends with its units; strings
// are variable-length UTF-8. HDF5 is not thread-safe in Debian's build: callers serialise all
// use. The C API rather than HDF5's C++ one: a program linked with the C++ library builds its
// predefined objects, and so starts the whole C library, before main() and tears them down at
// exit, whether it opens a file or not (CHANGELOG.md, session 16); and its exceptions are not
// std::exceptions, which let an HDF5 failure escape two catch blocks (CHANGELOG.md).

#include <hdf5.h>

#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace quadwalk::h5 {

// An HDF5 call failed: the message says what was being done and on which file and object.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One open HDF5 object (file, group, dataset), owned: HDF5 counts the references, so copies
// share it and the last one closes it.
class Object {
 public:
  Object() noexcept = default;
  explicit Object(hid_t id) noexcept : id_(id) {}  // takes over the reference
  Object(const Object& o) noexcept;
  Object& operator=(const Object& o) noexcept;
  Object(Object&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Object& operator=(Object&& o) noexcept;
  ~Object();

  hid_t id() const noexcept { return id_; }
  // "FILE:/group/name", for messages.
  std::string where() const;

 protected:
  void release() noexcept;
  hid_t id_ = H5I_INVALID_HID;
};

// A group; a file is its root group.
class Group : public Object {
 public:
  using Object::Object;
  Group open_group(const std::string& name) const;  // h5::Error when there is none
  Group create_group(const std::string& name);
  Object open_dataset(const std::string& name) const;
  bool has(const std::string& name) const;  // a link of that name
};

class File : public Group {
 public:
  using Group::Group;
  void flush();
  void close();  // h5::Error when HDF5 cannot finish the file
};

// Opens an existing file to read; h5::Error naming the file when it is no HDF5 file.
File open_read(const std::string& path);

// Sets HDF5 up the way quadwalk uses it: no automatic error-stack printing (errors become
// exceptions with context), free lists bounded to what a stream of trial files reuses. Cheap and
// idempotent. open_read, create_file and create_in_memory call it, so only HDF5 calls that start
// elsewhere need it.
void configure_library();

// Creates (truncates) a trial file in the layout all writers share.
File create_file(const std::string& path);

// The same, built in memory (HDF5's core driver, no backing store): nothing reaches the disk,
// so a full disk cannot fail the library half-way through a file (or its clean-up); the caller
// writes close_to_image() out whole, with every write checked. `name` only names it in messages.
File create_in_memory(const std::string& name);
// Closes an in-memory file and returns its bytes as a file on disk would hold them. The view
// stays valid until the thread's next create_in_memory or close_to_image.
std::string_view close_to_image(File& file);

Group create_group(Group& parent, const std::string& name);

void write_vector(Group& g, const std::string& name, const std::vector<double>& v,
                  const std::string& units);
// Rows = samples. Stored row-major (samples x columns) as h5py expects.
void write_matrix(Group& g, const std::string& name, const Eigen::MatrixXd& m,
                  const std::string& units);
// A samples x items x 3 array (e.g. markers: M samples x K markers x xyz),
// given as one M x 3 matrix per item.
void write_array3(Group& g, const std::string& name, const std::vector<Eigen::MatrixXd>& items,
                  const std::string& units);
std::vector<Eigen::MatrixXd> read_array3(const Group& g, const std::string& name);
// A scalar result, stored as a double attribute of the group whose name ends with its units'
// suffix (V_mps, T_s, phase_pct; none for "1", dimensionless); std::logic_error when the name
// and `units` disagree (a programming error, caught by the tests).
void write_scalar(Group& g, const std::string& name, double value, const std::string& units);
// A short list of per-event values (a foot's contact times, the model's contacts), stored as a
// 1-D double attribute of the group under the same naming rule as write_scalar; an empty list
// has a null dataspace and reads back empty.
void write_list(Group& g, const std::string& name, const std::vector<double>& v,
                const std::string& units);
std::vector<double> read_list(const Group& g, const std::string& name);
// True when `name` ends with the suffix quadwalk writes `units` with (see write_scalar).
bool name_carries_units(const std::string& name, const std::string& units);
void write_strings(Group& g, const std::string& name, const std::vector<std::string>& v);

// One column of a table: a series named with its units' suffix (as write_scalar), e.g.
// {"vx_mps", &c.vx_mps, "m/s"}.
struct Column {
  std::string name;
  const std::vector<double>* values = nullptr;
  std::string units;
};
// Equal-length series of one stage as one table: a compound dataset with one float64 field per
// column, in order, and a `units` attribute listing each field's units. One HDF5 object
// instead of one dataset (and one attribute) per series: the series were half of a trial
// file's objects (docs/performance.md). h5py: f["com/series"]["vx_mps"]; MATLAB's h5read gives
// a struct with one field per column. std::logic_error for a programming error (unequal
// lengths, a repeated name, a name without its units' suffix).
void write_table(Group& g, const std::string& name, const std::vector<Column>& columns);

// A table read back whole: columns by name, with their units.
struct Table {
  std::string dataset;  // group path and name, for messages
  std::vector<std::string> names;
  std::vector<std::string> units;
  std::vector<std::vector<double>> columns;
  // The column called `name`; h5::Error naming the table when it has none.
  const std::vector<double>& column(std::string_view name) const;
};
Table read_table(const Group& g, const std::string& name);

void set_attr(Object& obj, const std::string& name, const std::string& value);
void set_attr(Object& obj, const std::string& name, double value);
void set_attr(Object& obj, const std::string& name, long value);

std::vector<double> read_vector(const Group& g, const std::string& name);
Eigen::MatrixXd read_matrix(const Group& g, const std::string& name);
double read_scalar(const Group& g, const std::string& name);
std::vector<std::string> read_strings(const Group& g, const std::string& name);
std::string read_units(const Group& g, const std::string& dataset);

std::string attr_string(const Object& obj, const std::string& name);
double attr_double(const Object& obj, const std::string& name);
long attr_long(const Object& obj, const std::string& name);
bool has_attr(const Object& obj, const std::string& name);

}  // namespace quadwalk::h5
