#include "gnuplot_text.hpp"

#include <cctype>

namespace mechsim::host::gnuplot {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string fileSafe(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return out.empty() ? "1" : out;
}

std::string terminal(int height) { return "set terminal pngcairo size 1000," + std::to_string(height) + " noenhanced\n"; }

}  // namespace mechsim::host::gnuplot
