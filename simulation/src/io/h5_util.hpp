#pragma once
// Internal HDF5 helpers for simulation/src/io (never include from a public header):
// RAII handles, error messages that name the file and the operation, typed attributes
// and datasets. Serial HDF5 is not thread-safe: call from one thread only.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace inundate::sim::io::detail {

// Owns one HDF5 identifier and closes it with the matching H5?close.
class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Handle() = default;
  H5Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  H5Handle(H5Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  H5Handle& operator=(H5Handle&& o) noexcept;
  ~H5Handle() { (void)close(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now; returns the close status (0 when nothing was open).
  herr_t close();
  // Gives up ownership without closing.
  hid_t release() {
    const hid_t id = id_;
    id_ = H5I_INVALID_HID;
    return id;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Turns off HDF5's automatic error printing for its lifetime (we throw instead).
class QuietErrors {
 public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// Throws std::runtime_error("FILE: OPERATION failed (HDF5's innermost reason)").
[[noreturn]] void fail(const std::string& file, std::string_view operation);
// Throws std::runtime_error("FILE: MESSAGE") with no HDF5 detail.
[[noreturn]] void refuse(const std::string& file, std::string_view message);

H5Handle check_file(hid_t id, const std::string& file, std::string_view operation);
H5Handle check_group(hid_t id, const std::string& file, std::string_view operation);
H5Handle check_dataset(hid_t id, const std::string& file, std::string_view operation);
H5Handle check_space(hid_t id, const std::string& file, std::string_view operation);
H5Handle check_attr(hid_t id, const std::string& file, std::string_view operation);
H5Handle check_type(hid_t id, const std::string& file, std::string_view operation);
H5Handle check_plist(hid_t id, const std::string& file, std::string_view operation);
void check(herr_t status, const std::string& file, std::string_view operation);

// Element types: memory type, portable little-endian file type, and a name for messages.
template <class T> struct H5Traits;
template <> struct H5Traits<double> {
  static hid_t mem() { return H5T_NATIVE_DOUBLE; }
  static hid_t file() { return H5T_IEEE_F64LE; }
  static constexpr H5T_class_t cls = H5T_FLOAT;
  static constexpr const char* name = "float64";
};
template <> struct H5Traits<float> {
  static hid_t mem() { return H5T_NATIVE_FLOAT; }
  static hid_t file() { return H5T_IEEE_F32LE; }
  static constexpr H5T_class_t cls = H5T_FLOAT;
  static constexpr const char* name = "float32";
};
template <> struct H5Traits<std::int64_t> {
  static hid_t mem() { return H5T_NATIVE_INT64; }
  static hid_t file() { return H5T_STD_I64LE; }
  static constexpr H5T_class_t cls = H5T_INTEGER;
  static constexpr bool is_signed = true;
  static constexpr const char* name = "int64";
};
template <> struct H5Traits<std::int32_t> {
  static hid_t mem() { return H5T_NATIVE_INT32; }
  static hid_t file() { return H5T_STD_I32LE; }
  static constexpr H5T_class_t cls = H5T_INTEGER;
  static constexpr bool is_signed = true;
  static constexpr const char* name = "int32";
};
template <> struct H5Traits<std::uint8_t> {
  static hid_t mem() { return H5T_NATIVE_UINT8; }
  static hid_t file() { return H5T_STD_U8LE; }
  static constexpr H5T_class_t cls = H5T_INTEGER;
  static constexpr bool is_signed = false;
  static constexpr const char* name = "uint8";
};

bool has_attribute(hid_t obj, const char* name);
bool has_link(hid_t loc, const char* name);

// Scalar attributes on `obj`; `where` is the object's path, used in messages.
template <class T>
void write_attribute(hid_t obj, const char* name, T value, const std::string& file, std::string_view where);
void write_string_attribute(hid_t obj, const char* name, std::string_view value, const std::string& file,
                            std::string_view where);
// Reads refuse a missing attribute or one whose stored type is not exactly T.
template <class T>
T read_attribute(hid_t obj, const char* name, const std::string& file, std::string_view where);
std::string read_string_attribute(hid_t obj, const char* name, const std::string& file, std::string_view where);
// A one-dimensional float64 attribute of exactly `values.size()` / `count` elements.
void write_double_array_attribute(hid_t obj, const char* name, const std::vector<double>& values,
                                  const std::string& file, std::string_view where);
std::vector<double> read_double_array_attribute(hid_t obj, const char* name, std::size_t count,
                                                const std::string& file, std::string_view where);

// A contiguous dataset of shape rows (x cols when cols > 0) holding `data` (rows*max(cols,1) values).
template <class T>
void write_dataset(hid_t loc, const char* name, const T* data, std::size_t rows, std::size_t cols,
                   const std::string& file, std::string_view where);
// Reads a dataset that must have exactly shape rows (x cols when cols > 0) and stored type T.
template <class T>
std::vector<T> read_dataset(hid_t loc, const char* name, std::size_t rows, std::size_t cols, const std::string& file,
                            std::string_view where);
// The first dimension of a dataset (refuses a missing one or a scalar).
std::size_t dataset_rows(hid_t loc, const char* name, const std::string& file, std::string_view where);

// "/snapshots/000012" + "position" -> "/snapshots/000012/position".
std::string join(std::string_view where, std::string_view name);

}  // namespace inundate::sim::io::detail
