#pragma once
// The few HDF5 operations the sweep results need, over the C API: handles closed by their owners,
// and every failure a HostError naming the file and the object (HDF5's own error stack is not
// printed).
#include <hdf5.h>

#include <filesystem>
#include <string>
#include <vector>

namespace mechsim::host::h5 {

// An HDF5 identifier and the function that closes it.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const noexcept { return id_; }

 private:
  void reset() noexcept {
    if (id_ >= 0 && close_) close_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

// `id` if >= 0, else throws HostError "<file>: <what> failed".
hid_t check(hid_t id, const std::filesystem::path& file, const std::string& what);
void check(herr_t status, const std::filesystem::path& file, const std::string& what);

Handle createFile(const std::filesystem::path& file);  // truncates
Handle openFile(const std::filesystem::path& file);    // read only
Handle createGroup(hid_t parent, const std::string& name, const std::filesystem::path& file);
// A variable-length UTF-8 string type.
Handle stringType();

void writeStringAttribute(hid_t object, const std::string& name, const std::string& value, const std::filesystem::path& file);
void writeDoubleAttribute(hid_t object, const std::string& name, double value, const std::filesystem::path& file);
std::string readStringAttribute(hid_t object, const std::string& name, const std::filesystem::path& file);
double readDoubleAttribute(hid_t object, const std::string& name, const std::filesystem::path& file);

// A scalar string dataset (e.g. a file's text).
void writeText(hid_t parent, const std::string& name, const std::string& text, const std::filesystem::path& file);
// A one-dimensional Float64 dataset, with a `unit` attribute unless `unit` is empty.
void writeDoubles(hid_t parent, const std::string& name, const std::vector<double>& values, const std::string& unit,
                  const std::filesystem::path& file);
std::vector<double> readDoubles(hid_t parent, const std::string& name, const std::filesystem::path& file);

}  // namespace mechsim::host::h5
