#include "stages/common/h5store.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <utility>

namespace quadwalk::h5 {
namespace {

H5::StrType vlen_string() {
  H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  t.setCset(H5T_CSET_UTF8);
  return t;
}

void set_units(H5::DataSet& ds, const std::string& units) {
  set_attr(ds, "units", units);
}

// Datasets whose raw data fits in the object header are stored compact: no separate raw-data
// block, no sieve-buffer flush at close (one write syscall per dataset otherwise). HDF5 limits
// compact data to 64 KiB; readers see no difference. Time stamps are not recorded, so the
// same inputs and configuration give byte-identical files.
constexpr hsize_t kCompactMaxBytes = 16 * 1024;

const H5::DSetCreatPropList& creation_plist(hsize_t bytes) {
  static const H5::DSetCreatPropList compact = [] {
    H5::DSetCreatPropList p;
    p.setLayout(H5D_COMPACT);
    H5Pset_obj_track_times(p.getId(), false);
    return p;
  }();
  static const H5::DSetCreatPropList contiguous = [] {
    H5::DSetCreatPropList p;
    H5Pset_obj_track_times(p.getId(), false);
    return p;
  }();
  return bytes <= kCompactMaxBytes ? compact : contiguous;
}

H5::DataSet create_dataset(H5::Group& g, const std::string& name, const H5::DataType& type,
                           const H5::DataSpace& space, hsize_t bytes) {
  return g.createDataSet(name, type, space, creation_plist(bytes));
}

}  // namespace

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
  H5::Exception::dontPrint();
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

H5::H5File create_file(const std::string& path) {
  // No data-sieve buffer: sieving gathers small partial reads and writes of one dataset, but
  // quadwalk writes every dataset whole, once. With it HDF5 allocated and zeroed a buffer of
  // each dataset's size for every write, only to copy the data through it (a sixth of a
  // study's page faults, docs/performance.md). The file's bytes are the same.
  H5::FileAccPropList access;
  H5Pset_sieve_buf_size(access.getId(), 0);
  return H5::H5File(path, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, access);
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
ImageBuffer* buffer_of(const H5::H5File& file) {
  return t_buffer.in_use && t_buffer.file == file.getId() ? &t_buffer : nullptr;
}

}  // namespace

H5::H5File create_in_memory(const std::string& name) {
  H5::FileAccPropList fapl;
  // Small steps: with the kept buffer a step costs no copy, and the driver zeroes each new step,
  // so a large one would touch memory the file never uses.
  fapl.setCore(64 * 1024, false);          // backing_store = false
  H5Pset_sieve_buf_size(fapl.getId(), 0);  // as create_file: no zeroed copy per dataset write
  const bool in_buffer = !t_buffer.in_use;
  if (in_buffer) {
    H5FD_file_image_callbacks_t callbacks = {image_malloc, image_memcpy, image_realloc, image_free,
                                             udata_copy,   udata_free,   &t_buffer};
    if (H5Pset_file_image_callbacks(fapl.getId(), &callbacks) < 0) {
      throw H5::PropListIException("H5Pset_file_image_callbacks", "cannot set the image buffer");
    }
    t_buffer.in_use = true;
  }
  try {
    H5::H5File file(name, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, fapl);
    if (in_buffer) t_buffer.file = file.getId();
    return file;
  } catch (const H5::Exception&) {
    if (in_buffer) t_buffer.in_use = false;
    throw;
  }
}

std::string_view close_to_image(H5::H5File& file) {
  file.flush(H5F_SCOPE_GLOBAL);
  const ssize_t n = H5Fget_file_image(file.getId(), nullptr, 0);
  if (n < 0) throw H5::FileIException("H5Fget_file_image", "cannot read the in-memory file");
  const auto bytes = static_cast<std::size_t>(n);
  // Built in the thread's buffer, with nothing else of it open: closing it really closes it, and
  // leaves in the buffer the file's last bytes, the superblock marked closed (which is what
  // HDF5's copy of an open file's image is made to look like). So the bytes are taken from
  // there, not copied.
  if (ImageBuffer* b = buffer_of(file);
      b != nullptr && bytes <= b->size && H5Fget_obj_count(file.getId(), H5F_OBJ_ALL) == 1) {
    file.close();
    if (b->in_use) throw std::logic_error("close_to_image: the in-memory file is still open");
    return {reinterpret_cast<const char*>(b->bytes.get()), bytes};
  }
  thread_local std::string copy;  // another file's image (the driver's own memory)
  copy.resize(bytes);
  if (H5Fget_file_image(file.getId(), copy.data(), copy.size()) != n) {
    throw H5::FileIException("H5Fget_file_image", "cannot read the in-memory file");
  }
  file.close();
  return copy;
}

H5::Group create_group(H5::Group& parent, const std::string& name) {
  return parent.createGroup(name);
}

void write_vector(H5::Group& g, const std::string& name, const std::vector<double>& v,
                  const std::string& units) {
  const hsize_t dims[1] = {v.size()};
  H5::DataSpace space(1, dims);
  H5::DataSet ds =
      create_dataset(g, name, H5::PredType::NATIVE_DOUBLE, space, v.size() * sizeof(double));
  if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
  set_units(ds, units);
}

void write_matrix(H5::Group& g, const std::string& name, const Eigen::MatrixXd& m,
                  const std::string& units) {
  const hsize_t dims[2] = {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())};
  H5::DataSpace space(2, dims);
  H5::DataSet ds = create_dataset(g, name, H5::PredType::NATIVE_DOUBLE, space,
                                  static_cast<hsize_t>(m.size()) * sizeof(double));
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = m;
  if (rm.size() > 0) ds.write(rm.data(), H5::PredType::NATIVE_DOUBLE);
  set_units(ds, units);
}

void write_array3(H5::Group& g, const std::string& name, const std::vector<Eigen::MatrixXd>& items,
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
  H5::DataSpace space(3, dims);
  H5::DataSet ds =
      create_dataset(g, name, H5::PredType::NATIVE_DOUBLE, space, buf.size() * sizeof(double));
  if (!buf.empty()) ds.write(buf.data(), H5::PredType::NATIVE_DOUBLE);
  set_units(ds, units);
}

std::vector<Eigen::MatrixXd> read_array3(const H5::Group& g, const std::string& name) {
  H5::DataSet ds = g.openDataSet(name);
  const H5::DataSpace space = ds.getSpace();
  if (space.getSimpleExtentNdims() != 3) {
    throw H5::DataSetIException("read_array3", name + " is not three-dimensional");
  }
  hsize_t dims[3] = {0, 0, 0};
  space.getSimpleExtentDims(dims);
  std::vector<double> buf(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  if (!buf.empty()) ds.read(buf.data(), H5::PredType::NATIVE_DOUBLE);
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

void write_scalar(H5::Group& g, const std::string& name, double value, const std::string& units) {
  // A scalar result is an attribute of its stage group, not a dataset: an HDF5 dataset costs
  // an object header, a link and its own `units` attribute for one number (CHANGELOG.md, the
  // performance work of 0.1.0). The name carries the units instead.
  require_units_in_name("h5::write_scalar", name, units);
  set_attr(g, name, value);
}

void write_strings(H5::Group& g, const std::string& name, const std::vector<std::string>& v) {
  const hsize_t dims[1] = {v.size()};
  H5::DataSpace space(1, dims);
  const H5::StrType t = vlen_string();
  H5::DataSet ds = create_dataset(g, name, t, space, 16 * v.size());
  std::vector<const char*> ptrs;
  for (const auto& s : v) ptrs.push_back(s.c_str());
  if (ptrs.empty()) return;
  // A variable-length write goes through HDF5's type conversion, whose buffers default to
  // 1 MiB each and are calloc'ed on every write: 2 MiB zeroed per string dataset, ~40% of a
  // trial's run time. A buffer sized to the strings' pointers/descriptors is enough.
  H5::DSetMemXferPropList xfer;
  xfer.setBuffer(64 * ptrs.size(), nullptr, nullptr);
  ds.write(ptrs.data(), t, H5::DataSpace::ALL, H5::DataSpace::ALL, xfer);
}

namespace {

// The attribute writers run ~150 times per trial file: they use the C API with one cached
// string type and one scalar dataspace instead of building both per call.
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

void write_attr(const H5::H5Object& obj, const std::string& name, hid_t type, const void* value) {
  const hid_t a =
      H5Acreate2(obj.getId(), name.c_str(), type, scalar_space(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) throw H5::AttributeIException("set_attr", "cannot create attribute '" + name + "'");
  const herr_t written = H5Awrite(a, type, value);
  const herr_t closed = H5Aclose(a);
  if (written < 0 || closed < 0) {
    throw H5::AttributeIException("set_attr", "cannot write attribute '" + name + "'");
  }
}

}  // namespace

void write_table(H5::Group& g, const std::string& name, const std::vector<Column>& columns) {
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
  const hid_t type = H5Tcreate(H5T_COMPOUND, record);
  if (type < 0) throw H5::DataTypeIException("write_table", "cannot make the type of " + name);
  bool ok = true;
  for (std::size_t j = 0; j < k; ++j) {
    ok = ok && H5Tinsert(type, columns[j].name.c_str(), j * sizeof(double), H5T_NATIVE_DOUBLE) >= 0;
  }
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
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t ds = ok && space >= 0 ? H5Dcreate2(g.getId(), name.c_str(), type, space, H5P_DEFAULT,
                                                 creation_plist(rows * record).getId(), H5P_DEFAULT)
                                    : -1;
  const herr_t written =
      ds < 0 ? -1 : (rows == 0 ? 0 : H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()));
  // The units, in field order, as one attribute: a 1-D array of strings.
  herr_t units_written = -1;
  if (ds >= 0) {
    std::vector<const char*> units;
    for (const Column& c : columns) units.push_back(c.units.c_str());
    const hsize_t n[1] = {k};
    const hid_t us = H5Screate_simple(1, n, nullptr);
    const hid_t a = H5Acreate2(ds, "units", vlen_utf8_type(), us, H5P_DEFAULT, H5P_DEFAULT);
    units_written = a < 0 ? -1 : H5Awrite(a, vlen_utf8_type(), units.data());
    if (a >= 0 && H5Aclose(a) < 0) units_written = -1;
    H5Sclose(us);
  }
  const herr_t closed = ds < 0 ? -1 : H5Dclose(ds);
  if (space >= 0) H5Sclose(space);
  H5Tclose(type);
  if (!ok || written < 0 || units_written < 0 || closed < 0) {
    throw H5::DataSetIException("write_table", "cannot write table '" + name + "'");
  }
}

const std::vector<double>& Table::column(std::string_view name) const {
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (names[j] == name) return columns[j];
  }
  throw H5::DataSetIException("read_table", dataset + " has no column '" + std::string(name) + "'");
}

Table read_table(const H5::Group& g, const std::string& name) {
  Table t;
  t.dataset = g.getObjName() + "/" + name;
  const H5::DataSet ds = g.openDataSet(name);
  const hid_t file_type = H5Dget_type(ds.getId());
  const bool compound = file_type >= 0 && H5Tget_class(file_type) == H5T_COMPOUND;
  const int k = compound ? H5Tget_nmembers(file_type) : -1;
  if (k <= 0) {
    if (file_type >= 0) H5Tclose(file_type);
    throw H5::DataSetIException("read_table", t.dataset + " is not a table of named columns");
  }
  // Read every field as a native double, packed in file order (HDF5 converts by name).
  const auto nk = static_cast<std::size_t>(k);
  const hid_t mem = H5Tcreate(H5T_COMPOUND, nk * sizeof(double));
  bool ok = mem >= 0;
  for (unsigned j = 0; ok && j < static_cast<unsigned>(k); ++j) {
    char* field = H5Tget_member_name(file_type, j);
    ok = field != nullptr && H5Tinsert(mem, field, j * sizeof(double), H5T_NATIVE_DOUBLE) >= 0;
    if (field != nullptr) {
      t.names.emplace_back(field);
      H5free_memory(field);
    }
  }
  H5Tclose(file_type);
  const auto rows = static_cast<std::size_t>(ds.getSpace().getSimpleExtentNpoints());
  std::vector<double> buf(rows * nk);
  // A conversion buffer the size of the data (HDF5's default is 1 MiB, zeroed per read).
  const hid_t xfer = H5Pcreate(H5P_DATASET_XFER);
  ok = ok && xfer >= 0 &&
       H5Pset_buffer(xfer, std::max<std::size_t>(rows * nk * 8, 4096), nullptr, nullptr) >= 0;
  ok = ok && (rows == 0 || H5Dread(ds.getId(), mem, H5S_ALL, H5S_ALL, xfer, buf.data()) >= 0);
  if (xfer >= 0) H5Pclose(xfer);
  if (mem >= 0) H5Tclose(mem);
  if (!ok) throw H5::DataSetIException("read_table", "cannot read table " + t.dataset);
  t.columns.assign(nk, std::vector<double>(rows));
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < nk; ++j) t.columns[j][i] = buf[i * nk + j];
  }
  if (ds.attrExists("units")) {
    const H5::Attribute a = ds.openAttribute("units");
    const auto n = static_cast<std::size_t>(a.getSpace().getSimpleExtentNpoints());
    std::vector<char*> ptrs(n, nullptr);
    const H5::StrType st = vlen_string();
    if (n > 0) a.read(st, ptrs.data());
    for (char* p : ptrs) {
      t.units.emplace_back(p ? p : "");
      H5free_memory(p);
    }
  }
  if (t.units.size() != nk) {
    throw H5::DataSetIException("read_table", t.dataset + " has no units for each of its columns");
  }
  return t;
}

void set_attr(H5::H5Object& obj, const std::string& name, const std::string& value) {
  const char* p = value.c_str();
  write_attr(obj, name, vlen_utf8_type(), &p);
}

void set_attr(H5::H5Object& obj, const std::string& name, double value) {
  write_attr(obj, name, H5T_NATIVE_DOUBLE, &value);
}

void set_attr(H5::H5Object& obj, const std::string& name, long value) {
  write_attr(obj, name, H5T_NATIVE_LONG, &value);
}

std::vector<double> read_vector(const H5::Group& g, const std::string& name) {
  H5::DataSet ds = g.openDataSet(name);
  const H5::DataSpace space = ds.getSpace();
  std::vector<double> v(static_cast<std::size_t>(space.getSimpleExtentNpoints()));
  if (!v.empty()) ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
  return v;
}

Eigen::MatrixXd read_matrix(const H5::Group& g, const std::string& name) {
  H5::DataSet ds = g.openDataSet(name);
  const H5::DataSpace space = ds.getSpace();
  hsize_t dims[2] = {0, 0};
  if (space.getSimpleExtentNdims() != 2) {
    throw H5::DataSetIException("read_matrix", name + " is not two-dimensional");
  }
  space.getSimpleExtentDims(dims);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm(
      static_cast<Eigen::Index>(dims[0]), static_cast<Eigen::Index>(dims[1]));
  if (rm.size() > 0) ds.read(rm.data(), H5::PredType::NATIVE_DOUBLE);
  return rm;
}

void write_list(H5::Group& g, const std::string& name, const std::vector<double>& v,
                const std::string& units) {
  require_units_in_name("h5::write_list", name, units);
  // An empty list has a null dataspace (HDF5 has no zero-length simple attribute).
  const hsize_t dims[1] = {v.size()};
  const hid_t space = v.empty() ? H5Screate(H5S_NULL) : H5Screate_simple(1, dims, nullptr);
  if (space < 0) throw H5::AttributeIException("write_list", "cannot make a dataspace for " + name);
  const hid_t a =
      H5Acreate2(g.getId(), name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(space);
  if (a < 0) throw H5::AttributeIException("write_list", "cannot create attribute '" + name + "'");
  const herr_t written = v.empty() ? 0 : H5Awrite(a, H5T_NATIVE_DOUBLE, v.data());
  const herr_t closed = H5Aclose(a);
  if (written < 0 || closed < 0) {
    throw H5::AttributeIException("write_list", "cannot write attribute '" + name + "'");
  }
}

std::vector<double> read_list(const H5::Group& g, const std::string& name) {
  const H5::Attribute a = g.openAttribute(name);
  const H5::DataSpace space = a.getSpace();
  if (space.getSimpleExtentType() == H5S_NULL) return {};
  std::vector<double> v(static_cast<std::size_t>(space.getSimpleExtentNpoints()));
  if (!v.empty()) a.read(H5::PredType::NATIVE_DOUBLE, v.data());
  return v;
}

double read_scalar(const H5::Group& g, const std::string& name) {
  return attr_double(g, name);
}

std::vector<std::string> read_strings(const H5::Group& g, const std::string& name) {
  H5::DataSet ds = g.openDataSet(name);
  const auto n = static_cast<std::size_t>(ds.getSpace().getSimpleExtentNpoints());
  std::vector<char*> ptrs(n, nullptr);
  const H5::StrType t = vlen_string();
  if (n > 0) ds.read(ptrs.data(), t);
  std::vector<std::string> out;
  for (char* p : ptrs) out.emplace_back(p ? p : "");
  if (n > 0) {
    H5::DataSet::vlenReclaim(ptrs.data(), t, ds.getSpace());
  }
  return out;
}

std::string read_units(const H5::Group& g, const std::string& dataset) {
  return attr_string(g.openDataSet(dataset), "units");
}

std::string attr_string(const H5::H5Object& obj, const std::string& name) {
  H5::Attribute a = obj.openAttribute(name);
  std::string s;
  a.read(a.getStrType(), s);
  return s;
}

double attr_double(const H5::H5Object& obj, const std::string& name) {
  H5::Attribute a = obj.openAttribute(name);
  double v = 0;
  a.read(H5::PredType::NATIVE_DOUBLE, &v);
  return v;
}

long attr_long(const H5::H5Object& obj, const std::string& name) {
  H5::Attribute a = obj.openAttribute(name);
  long v = 0;
  a.read(H5::PredType::NATIVE_LONG, &v);
  return v;
}

bool has_attr(const H5::H5Object& obj, const std::string& name) {
  return obj.attrExists(name);
}

}  // namespace quadwalk::h5
