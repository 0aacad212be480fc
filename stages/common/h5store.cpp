#include "stages/common/h5store.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <utility>

namespace quadwalk::h5 {

Object::Object(const Object& o) noexcept : id_(o.id_) {
  if (id_ >= 0) H5Iinc_ref(id_);
}

Object& Object::operator=(const Object& o) noexcept {
  if (this != &o) {
    if (o.id_ >= 0) H5Iinc_ref(o.id_);
    release();
    id_ = o.id_;
  }
  return *this;
}

Object& Object::operator=(Object&& o) noexcept {
  if (this != &o) {
    release();
    id_ = o.id_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

Object::~Object() {
  release();
}

void Object::release() noexcept {
  // A failure to close is reported where it matters, by File::close(); a destructor cannot.
  if (id_ >= 0) (void)H5Idec_ref(id_);
  id_ = H5I_INVALID_HID;
}

namespace {

// A name HDF5 hands out by the two-call convention (the length first, then the text).
std::string name_from(ssize_t (*get)(hid_t, char*, size_t), hid_t id) {
  const ssize_t n = get(id, nullptr, 0);
  if (n <= 0) return "?";
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  get(id, s.data(), s.size());
  s.resize(static_cast<std::size_t>(n));
  return s;
}

std::string file_name_of(hid_t id) {
  return name_from(H5Fget_name, id);
}

std::string object_path_of(hid_t id) {
  return name_from(H5Iget_name, id);
}

// "FILE:/group/name" for a member `name` of the object `loc`.
std::string where(hid_t loc, const std::string& name) {
  std::string path = object_path_of(loc);
  if (!name.empty()) path += (path.empty() || path.back() != '/' ? "/" : "") + name;
  return file_name_of(loc) + ":" + path;
}

[[noreturn]] void fail(const std::string& what, hid_t loc, const std::string& name) {
  throw Error(what + " " + where(loc, name));
}

// Datasets whose raw data fits in the object header are stored compact: no separate raw-data
// block, no sieve-buffer flush at close (one write syscall per dataset otherwise). HDF5 limits
// compact data to 64 KiB; readers see no difference. Time stamps are not recorded, so the
// same inputs and configuration give byte-identical files.
constexpr hsize_t kCompactMaxBytes = 16 * 1024;

hid_t creation_plist(hsize_t bytes) {
  static const hid_t compact = [] {
    const hid_t p = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_layout(p, H5D_COMPACT);
    H5Pset_obj_track_times(p, false);
    return p;
  }();
  static const hid_t contiguous = [] {
    const hid_t p = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_obj_track_times(p, false);
    return p;
  }();
  return bytes <= kCompactMaxBytes ? compact : contiguous;
}

// The attribute writers run ~150 times per trial file: one cached string type and one scalar
// dataspace instead of building both per call.
hid_t vlen_utf8_type() {
  static const hid_t t = [] {
    const hid_t id = H5Tcopy(H5T_C_S1);
    H5Tset_size(id, H5T_VARIABLE);
    H5Tset_cset(id, H5T_CSET_UTF8);
    return id;
  }();
  return t;
}

hid_t scalar_space() {
  static const hid_t s = H5Screate(H5S_SCALAR);
  return s;
}

// A dataspace of `rank` dimensions, owned.
Object simple_space(int rank, const hsize_t* dims) {
  const hid_t s = H5Screate_simple(rank, dims, nullptr);
  if (s < 0) throw Error("h5: cannot make a dataspace");
  return Object(s);
}

Object create_dataset(Group& g, const std::string& name, hid_t type, const Object& space,
                      hsize_t bytes) {
  const hid_t ds = H5Dcreate2(g.id(), name.c_str(), type, space.id(), H5P_DEFAULT,
                              creation_plist(bytes), H5P_DEFAULT);
  if (ds < 0) fail("cannot create the dataset", g.id(), name);
  return Object(ds);
}

void write_doubles(const Object& ds, const double* data) {
  if (H5Dwrite(ds.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    fail("cannot write", ds.id(), "");
  }
}

// The extent of a dataset or attribute: its dimensions (empty for a scalar or null space).
struct Extent {
  std::vector<hsize_t> dims;
  bool null = false;
  hsize_t points() const {
    if (null) return 0;
    hsize_t n = 1;
    for (hsize_t d : dims) n *= d;
    return n;
  }
};

// `space_id`: a dataspace just obtained for `owner` (taken over and closed here).
Extent extent_of_space(hid_t space_id, hid_t owner) {
  const Object space(space_id);
  const int rank = space_id < 0 ? -1 : H5Sget_simple_extent_ndims(space_id);
  if (rank < 0) fail("cannot read the dataspace of", owner, "");
  Extent e;
  e.null = H5Sget_simple_extent_type(space_id) == H5S_NULL;
  e.dims.assign(static_cast<std::size_t>(rank), 0);
  if (rank > 0) H5Sget_simple_extent_dims(space_id, e.dims.data(), nullptr);
  return e;
}

Extent dataset_extent(const Object& ds) {
  return extent_of_space(H5Dget_space(ds.id()), ds.id());
}

void read_doubles(const Object& ds, double* data) {
  if (H5Dread(ds.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    fail("cannot read", ds.id(), "");
  }
}

// An attribute of `obj`, open; h5::Error naming it when there is none.
Object open_attribute(const Object& obj, const std::string& name) {
  const hid_t a = H5Aopen(obj.id(), name.c_str(), H5P_DEFAULT);
  if (a < 0) fail("no attribute '" + name + "' on", obj.id(), "");
  return Object(a);
}

void read_attribute(const Object& a, hid_t type, void* out) {
  if (H5Aread(a.id(), type, out) < 0) fail("cannot read an attribute of", a.id(), "");
}

void set_units(Object& ds, const std::string& units) {
  set_attr(ds, "units", units);
}

}  // namespace

std::string Object::where() const {
  return quadwalk::h5::where(id_, "");
}

Group Group::open_group(const std::string& name) const {
  const hid_t g = H5Gopen2(id_, name.c_str(), H5P_DEFAULT);
  if (g < 0) fail("no group", id_, name);
  return Group(g);
}

Group Group::create_group(const std::string& name) {
  const hid_t g = H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) fail("cannot create the group", id_, name);
  return Group(g);
}

Object Group::open_dataset(const std::string& name) const {
  const hid_t d = H5Dopen2(id_, name.c_str(), H5P_DEFAULT);
  if (d < 0) fail("no dataset", id_, name);
  return Object(d);
}

bool Group::has(const std::string& name) const {
  return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0;
}

void File::flush() {
  if (H5Fflush(id_, H5F_SCOPE_GLOBAL) < 0) fail("cannot flush", id_, "");
}

void File::close() {
  if (id_ < 0) return;
  const std::string name = file_name_of(id_);
  const herr_t closed = H5Fclose(id_);
  id_ = H5I_INVALID_HID;
  if (closed < 0) throw Error("cannot close " + name);
}

File open_read(const std::string& path) {
  configure_library();
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw Error("cannot open " + path + " as an HDF5 file");
  return File(f);
}

bool name_carries_units(const std::string& name, const std::string& units) {
  // The suffix each unit is written with in quadwalk's names (V_mps, T_s, phase_pct, ...).
  static const std::pair<const char*, const char*> kSuffix[] = {
      {"s", "_s"},     {"m", "_m"},   {"m/s", "_mps"},    {"m/s^2", "_mps2"}, {"J", "_J"},
      {"W", "_W"},     {"N", "_N"},   {"kg", "_kg"},      {"Hz", "_hz"},      {"rad", "_rad"},
      {"deg", "_deg"}, {"%", "_pct"}, {"kg m^2", "_kgm2"}};
  if (units == "1") return true;  // dimensionless: froude, energy_recovery, *_duty_factor
  for (const auto& [u, suffix] : kSuffix) {
    if (units != u) continue;
    const std::string sfx(suffix);
    return name.size() > sfx.size() && name.compare(name.size() - sfx.size(), sfx.size(), sfx) == 0;
  }
  return false;
}

namespace {

// Attributes have no attributes, so a scalar's or a list's units live in its name.
void require_units_in_name(const char* writer, const std::string& name, const std::string& units) {
  if (!name_carries_units(name, units)) {
    throw std::logic_error(std::string(writer) + ": name '" + name +
                           "' does not end with the suffix of its units '" + units + "'");
  }
}

}  // namespace

void configure_library() {
  // No automatic printing of HDF5's error stack: every failure becomes an h5::Error with context.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  // HDF5 keeps the blocks it frees on free lists of its own and reuses a block only for one of
  // the same size. Its default limits keep up to 16 MiB of odd-sized blocks that trials of other
  // lengths never reuse, yet drop the one big block every file open needs (the metadata cache,
  // over the 64 KiB a regular list may keep), so each open took it from fresh pages. These limits
  // keep that block and little else (a study's page faults, docs/performance.md).
  static const bool limited = [] {
    constexpr int kMiB = 1 << 20, kKiB = 1 << 10;
    return H5set_free_list_limits(8 * kMiB, 2 * kMiB,          // regular lists: all, each
                                  4 * kMiB, 256 * kKiB,        // array lists
                                  1 * kMiB, 256 * kKiB) >= 0;  // block lists
  }();
  (void)limited;  // a refusal only costs speed
}

File create_file(const std::string& path) {
  configure_library();
  // No data-sieve buffer: sieving gathers small partial reads and writes of one dataset, but
  // quadwalk writes every dataset whole, once. With it HDF5 allocated and zeroed a buffer of
  // each dataset's size for every write, only to copy the data through it (a sixth of a
  // study's page faults, docs/performance.md). The file's bytes are the same.
  const Object access(H5Pcreate(H5P_FILE_ACCESS));
  if (access.id() < 0 || H5Pset_sieve_buf_size(access.id(), 0) < 0) {
    throw Error("cannot make the access properties of " + path);
  }
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id());
  if (f < 0) throw Error("cannot create " + path);
  return File(f);
}

namespace {

// The memory in-memory files are built in: one buffer per thread, handed to HDF5's core driver
// through its file-image callbacks and kept from one file to the next. Without it every trial
// file took fresh pages from the system (the driver's buffer, then the image's copy), which was
// more than half of a study's page faults (docs/performance.md). One file per thread at a time
// uses it; a second one open at the same time gets the driver's own allocation.
struct ImageBuffer {
  struct Free {
    void operator()(void* p) const noexcept { std::free(p); }
  };
  std::unique_ptr<unsigned char, Free> bytes;
  std::size_t capacity = 0;  // bytes allocated
  std::size_t size = 0;      // the driver's end of file: [0, size) is the file's content
  bool in_use = false;
  // The file built in it. Its access property list cannot tell: HDF5 does not keep the file-image
  // callbacks in the list H5Fget_access_plist returns.
  hid_t file = H5I_INVALID_HID;
};
thread_local ImageBuffer t_buffer;

void* image_realloc(void*, size_t size, H5FD_file_image_op_t, void* udata) noexcept {
  auto* b = static_cast<ImageBuffer*>(udata);
  if (size > b->capacity) {
    // realloc grows in place or remaps where it can, so a file touches about its own size.
    void* grown = std::realloc(b->bytes.get(), size);
    if (grown == nullptr) return nullptr;  // HDF5 reports the failed allocation
    (void)b->bytes.release();
    b->bytes.reset(static_cast<unsigned char*>(grown));
    b->capacity = size;
  }
  b->size = size;
  return b->bytes.get();
}
void* image_malloc(size_t size, H5FD_file_image_op_t op, void* udata) noexcept {
  return image_realloc(nullptr, size, op, udata);
}
void* image_memcpy(void* dest, const void* src, size_t size, H5FD_file_image_op_t, void*) noexcept {
  return std::memcpy(dest, src, size);
}
// HDF5 copies its property lists, and with them the callbacks' data: here a pointer to the
// thread's buffer, shared by every copy.
void* udata_copy(void* udata) noexcept {
  return udata;
}
herr_t udata_free(void*) noexcept {
  return 0;
}
herr_t image_free(void*, H5FD_file_image_op_t, void* udata) noexcept {
  auto* b = static_cast<ImageBuffer*>(udata);
  b->in_use = false;  // the memory stays for the next file
  b->size = 0;
  b->file = H5I_INVALID_HID;
  return 0;
}

// The thread's buffer when `file` is built in it, else nullptr.
ImageBuffer* buffer_of(const File& file) {
  return t_buffer.in_use && t_buffer.file == file.id() ? &t_buffer : nullptr;
}

}  // namespace

File create_in_memory(const std::string& name) {
  configure_library();
  const Object fapl(H5Pcreate(H5P_FILE_ACCESS));
  // Small steps: with the kept buffer a step costs no copy, and the driver zeroes each new step,
  // so a large one would touch memory the file never uses.
  if (fapl.id() < 0 || H5Pset_fapl_core(fapl.id(), 64 * 1024, false) < 0 ||  // no backing store
      H5Pset_sieve_buf_size(fapl.id(), 0) < 0) {  // as create_file: no zeroed copy per write
    throw Error("cannot make the access properties of the in-memory file " + name);
  }
  const bool in_buffer = !t_buffer.in_use;
  if (in_buffer) {
    H5FD_file_image_callbacks_t callbacks = {image_malloc, image_memcpy, image_realloc, image_free,
                                             udata_copy,   udata_free,   &t_buffer};
    if (H5Pset_file_image_callbacks(fapl.id(), &callbacks) < 0) {
      throw Error("cannot give HDF5 the image buffer of the in-memory file " + name);
    }
    t_buffer.in_use = true;
  }
  const hid_t f = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id());
  if (f < 0) {
    if (in_buffer) t_buffer.in_use = false;
    throw Error("cannot create the in-memory file " + name);
  }
  if (in_buffer) t_buffer.file = f;
  return File(f);
}

std::string_view close_to_image(File& file) {
  file.flush();
  const ssize_t n = H5Fget_file_image(file.id(), nullptr, 0);
  if (n < 0) fail("cannot read the in-memory file", file.id(), "");
  const auto bytes = static_cast<std::size_t>(n);
  // Built in the thread's buffer, with nothing else of it open: closing it really closes it, and
  // leaves in the buffer the file's last bytes, the superblock marked closed (which is what
  // HDF5's copy of an open file's image is made to look like). So the bytes are taken from
  // there, not copied.
  if (ImageBuffer* b = buffer_of(file);
      b != nullptr && bytes <= b->size && H5Fget_obj_count(file.id(), H5F_OBJ_ALL) == 1) {
    file.close();
    if (b->in_use) throw std::logic_error("close_to_image: the in-memory file is still open");
    return {reinterpret_cast<const char*>(b->bytes.get()), bytes};
  }
  thread_local std::string copy;  // another file's image (the driver's own memory)
  copy.resize(bytes);
  if (H5Fget_file_image(file.id(), copy.data(), copy.size()) != n) {
    fail("cannot read the in-memory file", file.id(), "");
  }
  file.close();
  return copy;
}

Group create_group(Group& parent, const std::string& name) {
  return parent.create_group(name);
}

void write_vector(Group& g, const std::string& name, const std::vector<double>& v,
                  const std::string& units) {
  const hsize_t dims[1] = {v.size()};
  Object ds =
      create_dataset(g, name, H5T_NATIVE_DOUBLE, simple_space(1, dims), v.size() * sizeof(double));
  if (!v.empty()) write_doubles(ds, v.data());
  set_units(ds, units);
}

void write_matrix(Group& g, const std::string& name, const Eigen::MatrixXd& m,
                  const std::string& units) {
  const hsize_t dims[2] = {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())};
  Object ds = create_dataset(g, name, H5T_NATIVE_DOUBLE, simple_space(2, dims),
                             static_cast<hsize_t>(m.size()) * sizeof(double));
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = m;
  if (rm.size() > 0) write_doubles(ds, rm.data());
  set_units(ds, units);
}

void write_array3(Group& g, const std::string& name, const std::vector<Eigen::MatrixXd>& items,
                  const std::string& units) {
  const hsize_t m = items.empty() ? 0 : static_cast<hsize_t>(items.front().rows());
  const hsize_t k = items.size();
  const hsize_t dims[3] = {m, k, 3};
  std::vector<double> buf(static_cast<std::size_t>(m * k * 3));
  for (hsize_t j = 0; j < k; ++j) {
    for (hsize_t i = 0; i < m; ++i) {
      for (hsize_t a = 0; a < 3; ++a) {
        buf[static_cast<std::size_t>((i * k + j) * 3 + a)] =
            items[j](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(a));
      }
    }
  }
  Object ds = create_dataset(g, name, H5T_NATIVE_DOUBLE, simple_space(3, dims),
                             buf.size() * sizeof(double));
  if (!buf.empty()) write_doubles(ds, buf.data());
  set_units(ds, units);
}

std::vector<Eigen::MatrixXd> read_array3(const Group& g, const std::string& name) {
  const Object ds = g.open_dataset(name);
  const Extent e = dataset_extent(ds);
  if (e.dims.size() != 3) fail("not a three-dimensional dataset:", g.id(), name);
  const hsize_t* dims = e.dims.data();
  std::vector<double> buf(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  if (!buf.empty()) read_doubles(ds, buf.data());
  std::vector<Eigen::MatrixXd> items(static_cast<std::size_t>(dims[1]),
                                     Eigen::MatrixXd(static_cast<Eigen::Index>(dims[0]), 3));
  for (hsize_t j = 0; j < dims[1]; ++j) {
    for (hsize_t i = 0; i < dims[0]; ++i) {
      for (hsize_t a = 0; a < 3; ++a) {
        items[j](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(a)) =
            buf[static_cast<std::size_t>((i * dims[1] + j) * dims[2] + a)];
      }
    }
  }
  return items;
}

void write_scalar(Group& g, const std::string& name, double value, const std::string& units) {
  // A scalar result is an attribute of its stage group, not a dataset: an HDF5 dataset costs
  // an object header, a link and its own `units` attribute for one number (CHANGELOG.md, the
  // performance work of 0.1.0). The name carries the units instead.
  require_units_in_name("h5::write_scalar", name, units);
  set_attr(g, name, value);
}

void write_strings(Group& g, const std::string& name, const std::vector<std::string>& v) {
  const hsize_t dims[1] = {v.size()};
  const Object ds = create_dataset(g, name, vlen_utf8_type(), simple_space(1, dims), 16 * v.size());
  std::vector<const char*> ptrs;
  for (const auto& s : v) ptrs.push_back(s.c_str());
  if (ptrs.empty()) return;
  // A variable-length write goes through HDF5's type conversion, whose buffers default to
  // 1 MiB each and are calloc'ed on every write: 2 MiB zeroed per string dataset, ~40% of a
  // trial's run time. A buffer sized to the strings' pointers/descriptors is enough.
  const Object xfer(H5Pcreate(H5P_DATASET_XFER));
  if (xfer.id() < 0 || H5Pset_buffer(xfer.id(), 64 * ptrs.size(), nullptr, nullptr) < 0 ||
      H5Dwrite(ds.id(), vlen_utf8_type(), H5S_ALL, H5S_ALL, xfer.id(), ptrs.data()) < 0) {
    fail("cannot write the strings", g.id(), name);
  }
}

namespace {

// An attribute `name` of `obj` with `value` over `space` (a scalar by default); a null `value`
// leaves it without data (an empty list's null dataspace).
void write_attr(const Object& obj, const std::string& name, hid_t type, const void* value,
                hid_t space = scalar_space()) {
  const hid_t a = H5Acreate2(obj.id(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) fail("cannot create the attribute '" + name + "' of", obj.id(), "");
  const herr_t written = value == nullptr ? 0 : H5Awrite(a, type, value);
  const herr_t closed = H5Aclose(a);
  if (written < 0 || closed < 0) fail("cannot write the attribute '" + name + "' of", obj.id(), "");
}

}  // namespace

void write_table(Group& g, const std::string& name, const std::vector<Column>& columns) {
  if (columns.empty()) throw std::logic_error("h5::write_table: " + name + " has no columns");
  const std::size_t rows = columns.front().values->size();
  const std::size_t k = columns.size();
  for (std::size_t j = 0; j < k; ++j) {
    const Column& c = columns[j];
    require_units_in_name("h5::write_table", c.name, c.units);
    if (c.values->size() != rows) {
      throw std::logic_error("h5::write_table: column '" + c.name + "' of " + name + " has " +
                             std::to_string(c.values->size()) + " rows, '" + columns.front().name +
                             "' " + std::to_string(rows));
    }
    for (std::size_t i = 0; i < j; ++i) {
      if (columns[i].name == c.name) {
        throw std::logic_error("h5::write_table: column '" + c.name + "' twice in " + name);
      }
    }
  }
  // Memory and file use the same packed type, so the write needs no conversion (and no
  // conversion buffer).
  const std::size_t record = k * sizeof(double);
  const Object type(H5Tcreate(H5T_COMPOUND, record));
  bool ok = type.id() >= 0;
  for (std::size_t j = 0; j < k; ++j) {
    ok = ok &&
         H5Tinsert(type.id(), columns[j].name.c_str(), j * sizeof(double), H5T_NATIVE_DOUBLE) >= 0;
  }
  if (!ok) fail("cannot make the type of the table", g.id(), name);
  // The rows are interleaved in a buffer kept from one table to the next, for the reason the
  // file image is (above): a fresh one per table took pages from the system anew at each trial's
  // largest table (/model/series), since malloc hands a freed top of its heap back.
  thread_local std::vector<double> buf;
  buf.resize(rows * k);
  for (std::size_t j = 0; j < k; ++j) {
    const std::vector<double>& v = *columns[j].values;
    for (std::size_t i = 0; i < rows; ++i) buf[i * k + j] = v[i];
  }
  const hsize_t dims[1] = {rows};
  const Object ds = create_dataset(g, name, type.id(), simple_space(1, dims), rows * record);
  if (rows > 0 && H5Dwrite(ds.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0) {
    fail("cannot write the table", g.id(), name);
  }
  // The units, in field order, as one attribute: a 1-D array of strings.
  std::vector<const char*> units;
  for (const Column& c : columns) units.push_back(c.units.c_str());
  const hsize_t n[1] = {k};
  write_attr(ds, "units", vlen_utf8_type(), units.data(), simple_space(1, n).id());
}

const std::vector<double>& Table::column(std::string_view name) const {
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (names[j] == name) return columns[j];
  }
  throw Error(dataset + " has no column '" + std::string(name) + "'");
}

Table read_table(const Group& g, const std::string& name) {
  Table t;
  t.dataset = where(g.id(), name);
  const Object ds = g.open_dataset(name);
  const Object file_type(H5Dget_type(ds.id()));
  const bool compound = file_type.id() >= 0 && H5Tget_class(file_type.id()) == H5T_COMPOUND;
  const int k = compound ? H5Tget_nmembers(file_type.id()) : -1;
  if (k <= 0) throw Error(t.dataset + " is not a table of named columns");
  // Read every field as a native double, packed in file order (HDF5 converts by name).
  const auto nk = static_cast<std::size_t>(k);
  const Object mem(H5Tcreate(H5T_COMPOUND, nk * sizeof(double)));
  bool ok = mem.id() >= 0;
  for (unsigned j = 0; ok && j < static_cast<unsigned>(k); ++j) {
    char* field = H5Tget_member_name(file_type.id(), j);
    ok = field != nullptr && H5Tinsert(mem.id(), field, j * sizeof(double), H5T_NATIVE_DOUBLE) >= 0;
    if (field != nullptr) {
      t.names.emplace_back(field);
      H5free_memory(field);
    }
  }
  const auto rows = static_cast<std::size_t>(dataset_extent(ds).points());
  std::vector<double> buf(rows * nk);
  // A conversion buffer the size of the data (HDF5's default is 1 MiB, zeroed per read).
  const Object xfer(H5Pcreate(H5P_DATASET_XFER));
  ok = ok && xfer.id() >= 0 &&
       H5Pset_buffer(xfer.id(), std::max<std::size_t>(rows * nk * 8, 4096), nullptr, nullptr) >= 0;
  ok =
      ok && (rows == 0 || H5Dread(ds.id(), mem.id(), H5S_ALL, H5S_ALL, xfer.id(), buf.data()) >= 0);
  if (!ok) throw Error("cannot read the table " + t.dataset);
  t.columns.assign(nk, std::vector<double>(rows));
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < nk; ++j) t.columns[j][i] = buf[i * nk + j];
  }
  if (has_attr(ds, "units")) {
    const Object a = open_attribute(ds, "units");
    const auto n = static_cast<std::size_t>(extent_of_space(H5Aget_space(a.id()), a.id()).points());
    std::vector<char*> ptrs(n, nullptr);
    if (n > 0) read_attribute(a, vlen_utf8_type(), ptrs.data());
    for (char* p : ptrs) {
      t.units.emplace_back(p ? p : "");
      H5free_memory(p);
    }
  }
  if (t.units.size() != nk) throw Error(t.dataset + " has no units for each of its columns");
  return t;
}

void set_attr(Object& obj, const std::string& name, const std::string& value) {
  const char* p = value.c_str();
  write_attr(obj, name, vlen_utf8_type(), &p);
}

void set_attr(Object& obj, const std::string& name, double value) {
  write_attr(obj, name, H5T_NATIVE_DOUBLE, &value);
}

void set_attr(Object& obj, const std::string& name, long value) {
  write_attr(obj, name, H5T_NATIVE_LONG, &value);
}

std::vector<double> read_vector(const Group& g, const std::string& name) {
  const Object ds = g.open_dataset(name);
  std::vector<double> v(static_cast<std::size_t>(dataset_extent(ds).points()));
  if (!v.empty()) read_doubles(ds, v.data());
  return v;
}

Eigen::MatrixXd read_matrix(const Group& g, const std::string& name) {
  const Object ds = g.open_dataset(name);
  const Extent e = dataset_extent(ds);
  if (e.dims.size() != 2) fail("not a two-dimensional dataset:", g.id(), name);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm(
      static_cast<Eigen::Index>(e.dims[0]), static_cast<Eigen::Index>(e.dims[1]));
  if (rm.size() > 0) read_doubles(ds, rm.data());
  return rm;
}

void write_list(Group& g, const std::string& name, const std::vector<double>& v,
                const std::string& units) {
  require_units_in_name("h5::write_list", name, units);
  // An empty list has a null dataspace (HDF5 has no zero-length simple attribute).
  const hsize_t dims[1] = {v.size()};
  const Object space(v.empty() ? H5Screate(H5S_NULL) : H5Screate_simple(1, dims, nullptr));
  if (space.id() < 0) fail("cannot make a dataspace for the list '" + name + "' of", g.id(), "");
  write_attr(g, name, H5T_NATIVE_DOUBLE, v.empty() ? nullptr : v.data(), space.id());
}

std::vector<double> read_list(const Group& g, const std::string& name) {
  const Object a = open_attribute(g, name);
  const Extent e = extent_of_space(H5Aget_space(a.id()), a.id());
  if (e.null) return {};
  std::vector<double> v(static_cast<std::size_t>(e.points()));
  if (!v.empty()) read_attribute(a, H5T_NATIVE_DOUBLE, v.data());
  return v;
}

double read_scalar(const Group& g, const std::string& name) {
  return attr_double(g, name);
}

std::vector<std::string> read_strings(const Group& g, const std::string& name) {
  const Object ds = g.open_dataset(name);
  const auto n = static_cast<std::size_t>(dataset_extent(ds).points());
  std::vector<char*> ptrs(n, nullptr);
  if (n > 0 && H5Dread(ds.id(), vlen_utf8_type(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0) {
    fail("cannot read the strings", g.id(), name);
  }
  std::vector<std::string> out;
  for (char* p : ptrs) {
    out.emplace_back(p ? p : "");
    H5free_memory(p);
  }
  return out;
}

std::string read_units(const Group& g, const std::string& dataset) {
  return attr_string(g.open_dataset(dataset), "units");
}

std::string attr_string(const Object& obj, const std::string& name) {
  const Object a = open_attribute(obj, name);
  const Object type(H5Aget_type(a.id()));
  if (type.id() < 0 || H5Tget_class(type.id()) != H5T_STRING) {
    fail("the attribute '" + name + "' is not text, on", obj.id(), "");
  }
  if (H5Tis_variable_str(type.id()) > 0) {
    char* p = nullptr;
    read_attribute(a, type.id(), &p);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  // A fixed-length string (files written by other tools): its bytes up to the first NUL.
  std::string s(H5Tget_size(type.id()), '\0');
  if (!s.empty()) read_attribute(a, type.id(), s.data());
  s.resize(std::min(s.size(), s.find('\0')));
  return s;
}

double attr_double(const Object& obj, const std::string& name) {
  double v = 0;
  read_attribute(open_attribute(obj, name), H5T_NATIVE_DOUBLE, &v);
  return v;
}

long attr_long(const Object& obj, const std::string& name) {
  long v = 0;
  read_attribute(open_attribute(obj, name), H5T_NATIVE_LONG, &v);
  return v;
}

bool has_attr(const Object& obj, const std::string& name) {
  return H5Aexists(obj.id(), name.c_str()) > 0;
}

}  // namespace quadwalk::h5
