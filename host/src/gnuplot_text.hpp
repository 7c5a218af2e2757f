#pragma once
// What the gnuplot scripts of `mechsim plot` share: quoting, file-safe names and the terminal line.
#include <string>


namespace mechsim::host::gnuplot {

// A gnuplot single-quoted string: a quote is written twice.
std::string quoted(const std::string& s);
// Text safe in a file name: letters, digits, "." and "-" are kept, anything else becomes "_".
std::string fileSafe(const std::string& s);
// `set terminal ...` for a PNG 1000 pixels wide and `height` high; text is not parsed for markup
// (noenhanced), so names such as x_dot print as written.
std::string terminal(int height);

}  // namespace mechsim::host::gnuplot
