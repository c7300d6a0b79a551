#include "h5_util.hpp"

#include <stdexcept>

namespace inundate::sim::io::detail {

H5Handle& H5Handle::operator=(H5Handle&& o) noexcept {
  if (this != &o) {
    (void)close();
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

herr_t H5Handle::close() {
  herr_t status = 0;
  if (id_ >= 0 && closer_ != nullptr) {
    QuietErrors quiet;
    status = closer_(id_);
  }
  id_ = H5I_INVALID_HID;
  return status;
}

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

namespace {

// The description of the innermost entry of the default error stack, shortened to the
// system's error text where the file driver gives one ("No space left on device").
herr_t take_innermost(unsigned n, const H5E_error2_t* err, void* out) {
  if (n == 0 && err != nullptr && err->desc != nullptr) *static_cast<std::string*>(out) = err->desc;
  return 0;
}

std::string hdf5_reason() {
  std::string desc;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, take_innermost, &desc);
  const std::string_view marker = "error message = '";
  if (const auto at = desc.find(marker); at != std::string::npos) {
    const auto begin = at + marker.size();
    const auto end = desc.find('\'', begin);
    return desc.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  }
  return desc;
}

}  // namespace

void fail(const std::string& file, std::string_view operation) {
  std::string message = file + ": " + std::string(operation) + " failed";
  if (const std::string reason = hdf5_reason(); !reason.empty()) message += " (" + reason + ")";
  throw std::runtime_error(message);
}

void refuse(const std::string& file, std::string_view message) {
  throw std::runtime_error(file + ": " + std::string(message));
}

namespace {
H5Handle checked(hid_t id, H5Handle::Closer closer, const std::string& file, std::string_view operation) {
  if (id < 0) fail(file, operation);
  return H5Handle(id, closer);
}
}  // namespace

H5Handle check_file(hid_t id, const std::string& f, std::string_view op) { return checked(id, H5Fclose, f, op); }
H5Handle check_group(hid_t id, const std::string& f, std::string_view op) { return checked(id, H5Gclose, f, op); }
H5Handle check_dataset(hid_t id, const std::string& f, std::string_view op) { return checked(id, H5Dclose, f, op); }
H5Handle check_space(hid_t id, const std::string& f, std::string_view op) { return checked(id, H5Sclose, f, op); }
H5Handle check_attr(hid_t id, const std::string& f, std::string_view op) { return checked(id, H5Aclose, f, op); }
H5Handle check_type(hid_t id, const std::string& f, std::string_view op) { return checked(id, H5Tclose, f, op); }
H5Handle check_plist(hid_t id, const std::string& f, std::string_view op) { return checked(id, H5Pclose, f, op); }

void check(herr_t status, const std::string& file, std::string_view operation) {
  if (status < 0) fail(file, operation);
}

std::string join(std::string_view where, std::string_view name) {
  std::string out(where);
  if (out.empty() || out.back() != '/') out += '/';
  out += name;
  return out;
}

bool has_attribute(hid_t obj, const char* name) {
  QuietErrors quiet;
  return H5Aexists(obj, name) > 0;
}

bool has_link(hid_t loc, const char* name) {
  QuietErrors quiet;
  return H5Lexists(loc, name, H5P_DEFAULT) > 0;
}

namespace {

H5Handle create_attribute(hid_t obj, const char* name, hid_t file_type, const std::string& file,
                          std::string_view where) {
  const std::string what = "writing attribute " + std::string(name) + " of " + std::string(where);
  if (has_attribute(obj, name)) check(H5Adelete(obj, name), file, what);
  H5Handle space = check_space(H5Screate(H5S_SCALAR), file, what);
  return check_attr(H5Acreate2(obj, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), file, what);
}

H5Handle open_attribute(hid_t obj, const char* name, const std::string& file, std::string_view where) {
  if (!has_attribute(obj, name))
    refuse(file, "missing attribute " + std::string(name) + " of " + std::string(where));
  const std::string what = "reading attribute " + std::string(name) + " of " + std::string(where);
  H5Handle attr = check_attr(H5Aopen(obj, name, H5P_DEFAULT), file, what);
  H5Handle space = check_space(H5Aget_space(attr.get()), file, what);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    refuse(file, "attribute " + std::string(name) + " of " + std::string(where) + " is not a single value");
  return attr;
}

// True when `type` stores exactly a T (class, size, and sign for integers).
template <class T>
bool type_matches(hid_t type) {
  if (H5Tget_class(type) != H5Traits<T>::cls || H5Tget_size(type) != sizeof(T)) return false;
  if constexpr (H5Traits<T>::cls == H5T_INTEGER) {
    return (H5Tget_sign(type) == H5T_SGN_2) == H5Traits<T>::is_signed;
  }
  return true;
}

}  // namespace

template <class T>
void write_attribute(hid_t obj, const char* name, T value, const std::string& file, std::string_view where) {
  QuietErrors quiet;
  H5Handle attr = create_attribute(obj, name, H5Traits<T>::file(), file, where);
  check(H5Awrite(attr.get(), H5Traits<T>::mem(), &value), file,
        "writing attribute " + std::string(name) + " of " + std::string(where));
}

void write_string_attribute(hid_t obj, const char* name, std::string_view value, const std::string& file,
                            std::string_view where) {
  QuietErrors quiet;
  const std::string what = "writing attribute " + std::string(name) + " of " + std::string(where);
  // Fixed-length, NUL-terminated UTF-8: readable by h5dump, h5py and ParaView alike.
  H5Handle type = check_type(H5Tcopy(H5T_C_S1), file, what);
  check(H5Tset_size(type.get(), value.size() + 1), file, what);
  check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), file, what);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), file, what);
  H5Handle attr = create_attribute(obj, name, type.get(), file, where);
  const std::string buffer(value);  // c_str() supplies the terminator
  check(H5Awrite(attr.get(), type.get(), buffer.c_str()), file, what);
}

template <class T>
T read_attribute(hid_t obj, const char* name, const std::string& file, std::string_view where) {
  QuietErrors quiet;
  const std::string what = "reading attribute " + std::string(name) + " of " + std::string(where);
  H5Handle attr = open_attribute(obj, name, file, where);
  H5Handle type = check_type(H5Aget_type(attr.get()), file, what);
  if (!type_matches<T>(type.get()))
    refuse(file, "attribute " + std::string(name) + " of " + std::string(where) + " is not " + H5Traits<T>::name);
  T value{};
  check(H5Aread(attr.get(), H5Traits<T>::mem(), &value), file, what);
  return value;
}

std::string read_string_attribute(hid_t obj, const char* name, const std::string& file, std::string_view where) {
  QuietErrors quiet;
  const std::string what = "reading attribute " + std::string(name) + " of " + std::string(where);
  H5Handle attr = open_attribute(obj, name, file, where);
  H5Handle type = check_type(H5Aget_type(attr.get()), file, what);
  if (H5Tget_class(type.get()) != H5T_STRING)
    refuse(file, "attribute " + std::string(name) + " of " + std::string(where) + " is not a string");
  if (H5Tis_variable_str(type.get()) > 0) {
    H5Handle mem = check_type(H5Tcopy(H5T_C_S1), file, what);
    check(H5Tset_size(mem.get(), H5T_VARIABLE), file, what);
    check(H5Tset_cset(mem.get(), H5Tget_cset(type.get())), file, what);
    char* text = nullptr;
    check(H5Aread(attr.get(), mem.get(), &text), file, what);
    std::string out = text != nullptr ? text : "";
    H5free_memory(text);
    return out;
  }
  std::string out(H5Tget_size(type.get()), '\0');
  check(H5Aread(attr.get(), type.get(), out.data()), file, what);
  if (const auto nul = out.find('\0'); nul != std::string::npos) out.resize(nul);
  return out;
}

template <class T>
void write_dataset(hid_t loc, const char* name, const T* data, std::size_t rows, std::size_t cols,
                   const std::string& file, std::string_view where) {
  QuietErrors quiet;
  const std::string what = "writing " + join(where, name);
  const hsize_t dims[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(cols)};
  H5Handle space = check_space(H5Screate_simple(cols > 0 ? 2 : 1, dims, nullptr), file, what);
  H5Handle set = check_dataset(
      H5Dcreate2(loc, name, H5Traits<T>::file(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file, what);
  if (rows > 0) {  // nothing to transfer for an empty array
    check(H5Dwrite(set.get(), H5Traits<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file, what);
  }
  check(set.close(), file, what);
}

namespace {
std::string shape_text(int rank, const hsize_t* dims) {
  if (rank == 0) return "a scalar";
  std::string s;
  for (int i = 0; i < rank; ++i) {
    if (i > 0) s += 'x';
    s += std::to_string(dims[i]);
  }
  return s;
}

H5Handle open_dataset(hid_t loc, const char* name, const std::string& file, std::string_view where) {
  if (!has_link(loc, name)) refuse(file, "missing dataset " + join(where, name));
  return check_dataset(H5Dopen2(loc, name, H5P_DEFAULT), file, "opening " + join(where, name));
}
}  // namespace

std::size_t dataset_rows(hid_t loc, const char* name, const std::string& file, std::string_view where) {
  QuietErrors quiet;
  const std::string what = "reading " + join(where, name);
  H5Handle set = open_dataset(loc, name, file, where);
  H5Handle space = check_space(H5Dget_space(set.get()), file, what);
  hsize_t dims[H5S_MAX_RANK] = {};
  const int rank = H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (rank < 0) fail(file, what);
  if (rank == 0) refuse(file, join(where, name) + " is a scalar, expected an array");
  return static_cast<std::size_t>(dims[0]);
}

template <class T>
std::vector<T> read_dataset(hid_t loc, const char* name, std::size_t rows, std::size_t cols, const std::string& file,
                            std::string_view where) {
  QuietErrors quiet;
  const std::string path = join(where, name);
  const std::string what = "reading " + path;
  H5Handle set = open_dataset(loc, name, file, where);
  H5Handle type = check_type(H5Dget_type(set.get()), file, what);
  if (!type_matches<T>(type.get())) refuse(file, path + " is not " + H5Traits<T>::name);
  H5Handle space = check_space(H5Dget_space(set.get()), file, what);
  hsize_t dims[H5S_MAX_RANK] = {};
  const int rank = H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (rank < 0) fail(file, what);
  const int want_rank = cols > 0 ? 2 : 1;
  const hsize_t want[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(cols)};
  if (rank != want_rank || dims[0] != want[0] || (want_rank == 2 && dims[1] != want[1]))
    refuse(file, path + " has shape " + shape_text(rank, dims) + ", expected " + shape_text(want_rank, want));
  std::vector<T> out(rows * (cols > 0 ? cols : 1));
  if (!out.empty()) check(H5Dread(set.get(), H5Traits<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), file, what);
  return out;
}

void write_double_array_attribute(hid_t obj, const char* name, const std::vector<double>& values,
                                  const std::string& file, std::string_view where) {
  QuietErrors quiet;
  const std::string what = "writing attribute " + std::string(name) + " of " + std::string(where);
  if (has_attribute(obj, name)) check(H5Adelete(obj, name), file, what);
  const hsize_t n = values.size();
  H5Handle space = check_space(H5Screate_simple(1, &n, nullptr), file, what);
  H5Handle attr = check_attr(H5Acreate2(obj, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), file, what);
  check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, values.data()), file, what);
}

std::vector<double> read_double_array_attribute(hid_t obj, const char* name, std::size_t count,
                                                const std::string& file, std::string_view where) {
  QuietErrors quiet;
  if (!has_attribute(obj, name)) refuse(file, "missing attribute " + std::string(name) + " of " + std::string(where));
  const std::string what = "reading attribute " + std::string(name) + " of " + std::string(where);
  H5Handle attr = check_attr(H5Aopen(obj, name, H5P_DEFAULT), file, what);
  H5Handle space = check_space(H5Aget_space(attr.get()), file, what);
  H5Handle type = check_type(H5Aget_type(attr.get()), file, what);
  if (H5Sget_simple_extent_npoints(space.get()) != static_cast<hssize_t>(count) || !type_matches<double>(type.get()))
    refuse(file, "attribute " + std::string(name) + " of " + std::string(where) + " is not " + std::to_string(count) +
                     " float64 values");
  std::vector<double> values(count);
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, values.data()), file, what);
  return values;
}

#define INUNDATE_IO_INSTANTIATE(T)                                                                            \
  template void write_attribute<T>(hid_t, const char*, T, const std::string&, std::string_view);             \
  template T read_attribute<T>(hid_t, const char*, const std::string&, std::string_view);                    \
  template void write_dataset<T>(hid_t, const char*, const T*, std::size_t, std::size_t, const std::string&, \
                                 std::string_view);                                                           \
  template std::vector<T> read_dataset<T>(hid_t, const char*, std::size_t, std::size_t, const std::string&,  \
                                          std::string_view);
INUNDATE_IO_INSTANTIATE(double)
INUNDATE_IO_INSTANTIATE(float)
INUNDATE_IO_INSTANTIATE(std::int64_t)
INUNDATE_IO_INSTANTIATE(std::int32_t)
INUNDATE_IO_INSTANTIATE(std::uint8_t)
#undef INUNDATE_IO_INSTANTIATE

}  // namespace inundate::sim::io::detail
