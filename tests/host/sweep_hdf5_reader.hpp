#pragma once
// Reads a sweep results file back with the HDF5 C API alone, as a user without mechsim would:
// one column of the `cases` table, a string attribute, a scalar string dataset, a Float64 dataset.
#include <hdf5.h>

#include <filesystem>
#include <string>
#include <vector>

namespace mechsim::host::test {

class Hdf5Reader {
 public:
  explicit Hdf5Reader(const std::filesystem::path& file) : file_(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~Hdf5Reader() {
    if (file_ >= 0) H5Fclose(file_);
  }
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;
  bool open() const { return file_ >= 0; }

  // A Float64 (or Int64, converted) column of the compound dataset `table`.
  std::vector<double> column(const std::string& field, const std::string& table = "cases") const {
    const hid_t d = H5Dopen2(file_, table.c_str(), H5P_DEFAULT);
    const hid_t type = H5Tcreate(H5T_COMPOUND, sizeof(double));
    H5Tinsert(type, field.c_str(), 0, H5T_NATIVE_DOUBLE);
    std::vector<double> values(rows(d));
    if (H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) values.clear();
    H5Tclose(type);
    H5Dclose(d);
    return values;
  }

  std::vector<std::string> textColumn(const std::string& field, const std::string& table = "cases") const {
    const hid_t d = H5Dopen2(file_, table.c_str(), H5P_DEFAULT);
    const hid_t text = stringType();
    const hid_t type = H5Tcreate(H5T_COMPOUND, sizeof(char*));
    H5Tinsert(type, field.c_str(), 0, text);
    std::vector<char*> raw(rows(d), nullptr);
    std::vector<std::string> values;
    if (H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) >= 0)
      for (char* s : raw) {
        values.emplace_back(s ? s : "");
        H5free_memory(s);
      }
    H5Tclose(type);
    H5Tclose(text);
    H5Dclose(d);
    return values;
  }

  std::string attribute(const std::string& object, const std::string& name) const {
    const hid_t o = H5Oopen(file_, object.c_str(), H5P_DEFAULT);
    const hid_t a = H5Aopen(o, name.c_str(), H5P_DEFAULT);
    const hid_t text = stringType();
    char* s = nullptr;
    std::string value = "(unreadable)";
    if (a >= 0 && H5Aread(a, text, &s) >= 0) value = s ? s : "";
    H5free_memory(s);
    H5Tclose(text);
    if (a >= 0) H5Aclose(a);
    H5Oclose(o);
    return value;
  }

  std::string text(const std::string& dataset) const {
    const hid_t d = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
    const hid_t type = stringType();
    char* s = nullptr;
    std::string value = "(unreadable)";
    if (H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &s) >= 0) value = s ? s : "";
    H5free_memory(s);
    H5Tclose(type);
    H5Dclose(d);
    return value;
  }

  std::vector<double> doubles(const std::string& dataset) const {
    const hid_t d = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
    std::vector<double> values(rows(d));
    if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) values.clear();
    H5Dclose(d);
    return values;
  }

  bool exists(const std::string& path) const { return H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0; }

 private:
  static hid_t stringType() {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);
    return t;
  }
  static std::size_t rows(hid_t dataset) {
    const hid_t space = H5Dget_space(dataset);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    H5Sclose(space);
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  hid_t file_;
};

}  // namespace mechsim::host::test
