#include "mechsim/host/csv_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>

#include "mechsim/host/error.hpp"
#include "mechsim/value.hpp"

namespace mechsim::host {

CsvWriter::CsvWriter(const std::filesystem::path& file) : path_(file), file_(std::fopen(file.c_str(), "w")) {
  if (file_ == nullptr)
    throw HostError("results file '" + file.string() + "' cannot be created: " + std::strerror(errno));
  std::setvbuf(file_, nullptr, _IONBF, 0);  // every row goes out in one write, whatever its width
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
  // printf's %.17g (std::to_chars promises the same text), several times faster.
  constexpr std::size_t kMaxNumber = 32;  // "-1.2345678901234567e-308" and a comma
  std::size_t size = (values.size() + 1) * kMaxNumber + 1;
  for (const VariableInfo* v : variables_)
    if (v->type == VariableType::enumeration)
      for (const auto& item : v->items) size += item.name.size();
  line_.resize(size);
  char* out = line_.data();
  char* const end = line_.data() + line_.size();
  out = std::to_chars(out, end, time, std::chars_format::general, 17).ptr;
  for (std::size_t k = 0; k < values.size(); ++k) {
    *out++ = ',';
    const VariableInfo* v = k < variables_.size() ? variables_[k] : nullptr;
    const EnumerationItem* item =
        v != nullptr && v->type == VariableType::enumeration ? findItem(*v, static_cast<std::int64_t>(values[k])) : nullptr;
    if (item != nullptr) out = std::copy(item->name.begin(), item->name.end(), out);
    else out = std::to_chars(out, end, values[k], std::chars_format::general, 17).ptr;
  }
  *out++ = '\n';
  std::fwrite(line_.data(), 1, static_cast<std::size_t>(out - line_.data()), file_);
  check();
}

}  // namespace mechsim::host
