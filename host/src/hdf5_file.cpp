#include "hdf5_file.hpp"

#include "mechsim/host/error.hpp"

namespace mechsim::host::h5 {

namespace {

// HDF5 prints its error stack to stderr by default; the HostErrors say what failed instead.
void silence() {
  static const bool silenced = [] { return H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0; }();
  (void)silenced;
}

Handle scalarSpace(const std::filesystem::path& file) {
  return {check(H5Screate(H5S_SCALAR), file, "a dataspace"), &H5Sclose};
}

}  // namespace

hid_t check(hid_t id, const std::filesystem::path& file, const std::string& what) {
  if (id < 0) throw HostError(file.string() + ": HDF5: " + what + " failed");
  return id;
}

void check(herr_t status, const std::filesystem::path& file, const std::string& what) {
  if (status < 0) throw HostError(file.string() + ": HDF5: " + what + " failed");
}

Handle createFile(const std::filesystem::path& file) {
  silence();
  return {check(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), file, "creating the file"), &H5Fclose};
}

Handle openFile(const std::filesystem::path& file) {
  silence();
  return {check(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), file, "opening the file"), &H5Fclose};
}

Handle createGroup(hid_t parent, const std::string& name, const std::filesystem::path& file) {
  return {check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file, "creating group '" + name + "'"),
          &H5Gclose};
}

Handle stringType() {
  Handle t(H5Tcopy(H5T_C_S1), &H5Tclose);
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

void writeStringAttribute(hid_t object, const std::string& name, const std::string& value, const std::filesystem::path& file) {
  const Handle type = stringType();
  const Handle space = scalarSpace(file);
  const Handle a(check(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), file,
                       "creating attribute '" + name + "'"),
                 &H5Aclose);
  const char* text = value.c_str();
  check(H5Awrite(a.get(), type.get(), &text), file, "writing attribute '" + name + "'");
}

void writeDoubleAttribute(hid_t object, const std::string& name, double value, const std::filesystem::path& file) {
  const Handle space = scalarSpace(file);
  const Handle a(check(H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), file,
                       "creating attribute '" + name + "'"),
                 &H5Aclose);
  check(H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &value), file, "writing attribute '" + name + "'");
}

std::string readStringAttribute(hid_t object, const std::string& name, const std::filesystem::path& file) {
  const Handle a(check(H5Aopen(object, name.c_str(), H5P_DEFAULT), file, "opening attribute '" + name + "'"), &H5Aclose);
  const Handle type = stringType();
  char* text = nullptr;
  check(H5Aread(a.get(), type.get(), &text), file, "reading attribute '" + name + "'");
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

double readDoubleAttribute(hid_t object, const std::string& name, const std::filesystem::path& file) {
  const Handle a(check(H5Aopen(object, name.c_str(), H5P_DEFAULT), file, "opening attribute '" + name + "'"), &H5Aclose);
  double value = 0.0;
  check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, &value), file, "reading attribute '" + name + "'");
  return value;
}

void writeText(hid_t parent, const std::string& name, const std::string& text, const std::filesystem::path& file) {
  const Handle type = stringType();
  const Handle space = scalarSpace(file);
  const Handle d(check(H5Dcreate2(parent, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       file, "creating dataset '" + name + "'"),
                 &H5Dclose);
  const char* data = text.c_str();
  check(H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &data), file, "writing dataset '" + name + "'");
}

void writeDoubles(hid_t parent, const std::string& name, const std::vector<double>& values, const std::string& unit,
                  const std::filesystem::path& file) {
  const hsize_t size = values.size();
  const Handle space(check(H5Screate_simple(1, &size, nullptr), file, "a dataspace"), &H5Sclose);
  const Handle d(check(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       file, "creating dataset '" + name + "'"),
                 &H5Dclose);
  if (!values.empty())
    check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), file,
          "writing dataset '" + name + "'");
  if (!unit.empty()) writeStringAttribute(d.get(), "unit", unit, file);
}

std::vector<double> readDoubles(hid_t parent, const std::string& name, const std::filesystem::path& file) {
  const Handle d(check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), file, "opening dataset '" + name + "'"), &H5Dclose);
  const Handle space(check(H5Dget_space(d.get()), file, "the dataspace of '" + name + "'"), &H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<double> values(static_cast<std::size_t>(n > 0 ? n : 0));
  if (!values.empty())
    check(H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), file,
          "reading dataset '" + name + "'");
  return values;
}

}  // namespace mechsim::host::h5
