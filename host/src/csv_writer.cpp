#include "mechsim/host/csv_writer.hpp"

#include <cerrno>
#include <cstring>

#include "mechsim/host/error.hpp"

namespace mechsim::host {

CsvWriter::CsvWriter(const std::filesystem::path& file) : path_(file), file_(std::fopen(file.c_str(), "w")) {
  if (file_ == nullptr)
    throw HostError("results file '" + file.string() + "' cannot be created: " + std::strerror(errno));
}

CsvWriter::~CsvWriter() { std::fclose(file_); }

void CsvWriter::check() {
  if (std::fflush(file_) != 0 || std::ferror(file_))
    throw HostError("results file '" + path_.string() + "': write failed: " + std::strerror(errno));
}

void CsvWriter::begin(const std::vector<std::string>& labels) {
  std::fputs("time [s]", file_);
  for (const auto& l : labels) {
    std::fputc(',', file_);
    std::fputs(l.c_str(), file_);
  }
  std::fputc('\n', file_);
  check();
}

void CsvWriter::row(double time, const std::vector<double>& values) {
  std::fprintf(file_, "%.17g", time);
  for (double v : values) std::fprintf(file_, ",%.17g", v);
  std::fputc('\n', file_);
  check();
}

}  // namespace mechsim::host
