#include "mechsim/host/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <optional>
#include <sstream>

#include "mechsim/host/error.hpp"
#include "mechsim/value.hpp"

namespace mechsim::host {

CsvWriter::CsvWriter(const std::filesystem::path& file)
    : path_(file), fd_(::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666)) {
  if (fd_ < 0) throw HostError("results file '" + file.string() + "' cannot be created: " + std::strerror(errno));
}

CsvWriter::~CsvWriter() { ::close(fd_); }

void CsvWriter::write(const char* data, std::size_t size, std::optional<double> rowTime) {
  ssize_t n = ::write(fd_, data, size);
  // A short write (the disk or a file-size limit reached mid-row): the rest, once, for the reason.
  if (n > 0 && n < static_cast<ssize_t>(size)) {
    const ssize_t rest = ::write(fd_, data + n, size - static_cast<std::size_t>(n));
    n = rest < 0 ? -1 : n + rest;
  }
  if (n == static_cast<ssize_t>(size)) {
    written_ += static_cast<off_t>(size);
    return;
  }
  // Disk full, a file-size limit (EFBIG; the CLI ignores SIGXFSZ) or an I/O error: cut a partly
  // written row off again, so that the file ends at the last complete row.
  const std::string reason =
      n < 0 ? std::strerror(errno) : "only " + std::to_string(n) + " of " + std::to_string(size) + " bytes written";
  std::ostringstream os;
  os.precision(17);
  os << "results file '" << path_.string() << "': writing ";
  if (rowTime) os << "the row at t = " << *rowTime << " s";
  else os << "the header";
  os << " failed: " << reason;
  if (::ftruncate(fd_, written_) != 0 && errno != EINVAL)  // EINVAL: a device such as /dev/full
    os << "; the partial row could not be removed: " << std::strerror(errno);
  else os << "; the file ends at the last complete row";
  throw HostError(os.str());
}

void CsvWriter::begin(const std::vector<std::string>& labels) {
  std::string header = "time [s]";
  for (const auto& l : labels) header += "," + l;
  header += '\n';
  write(header.data(), header.size(), std::nullopt);
}

void CsvWriter::row(double time, const std::vector<double>& values) { format(time, values, nullptr); }

void CsvWriter::rowWithTexts(double time, const std::vector<double>& values, const std::vector<std::string>& texts) {
  format(time, values, &texts);
}

void CsvWriter::format(double time, const std::vector<double>& values, const std::vector<std::string>* texts) {
  // printf's %.17g (std::to_chars promises the same text), several times faster.
  constexpr std::size_t kMaxNumber = 32;  // "-1.2345678901234567e-308" and a comma
  std::size_t size = (values.size() + 1) * kMaxNumber + 1;
  for (const VariableInfo* v : variables_)
    if (v->type == VariableType::enumeration)
      for (const auto& item : v->items) size += item.name.size();
  if (texts != nullptr)
    for (const auto& t : *texts) size += 2 * t.size() + 2;  // every character a doubled quote, and the quotes
  line_.resize(size);
  char* out = line_.data();
  char* const end = line_.data() + line_.size();
  out = std::to_chars(out, end, time, std::chars_format::general, 17).ptr;
  for (std::size_t k = 0; k < values.size(); ++k) {
    *out++ = ',';
    const VariableInfo* v = k < variables_.size() ? variables_[k] : nullptr;
    if (texts != nullptr && v != nullptr && v->type == VariableType::string) {
      const std::string& t = (*texts)[k];
      const bool quoted = t.find_first_of(",\"\r\n") != std::string::npos;
      if (quoted) *out++ = '"';
      for (char c : t) {
        if (c == '"') *out++ = '"';
        *out++ = c;
      }
      if (quoted) *out++ = '"';
      continue;
    }
    const EnumerationItem* item =
        v != nullptr && v->type == VariableType::enumeration ? findItem(*v, static_cast<std::int64_t>(values[k])) : nullptr;
    if (item != nullptr) out = std::copy(item->name.begin(), item->name.end(), out);
    else out = std::to_chars(out, end, values[k], std::chars_format::general, 17).ptr;
  }
  *out++ = '\n';
  write(line_.data(), static_cast<std::size_t>(out - line_.data()), time);
}

}  // namespace mechsim::host
