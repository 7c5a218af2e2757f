#include "png_image.hpp"

#include <zlib.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace mechsim::replay_test {

namespace {

std::uint32_t bigEndian(const unsigned char* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

}  // namespace

Image readPng(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
  const auto fail = [&](const std::string& why) { return std::runtime_error(file.string() + ": " + why); };
  if (bytes.size() < 8 || bytes[1] != 'P' || bytes[2] != 'N' || bytes[3] != 'G') throw fail("not a PNG file");
  Image image;
  int channels = 0;
  std::vector<unsigned char> compressed;
  for (std::size_t at = 8; at + 8 <= bytes.size();) {
    const std::uint32_t length = bigEndian(&bytes[at]);
    const std::string type(bytes.begin() + static_cast<long>(at) + 4, bytes.begin() + static_cast<long>(at) + 8);
    const unsigned char* data = &bytes[at + 8];
    if (at + 12 + length > bytes.size()) throw fail("truncated chunk " + type);
    if (type == "IHDR") {
      image.width = static_cast<int>(bigEndian(data));
      image.height = static_cast<int>(bigEndian(data + 4));
      if (data[8] != 8 || (data[9] != 2 && data[9] != 6) || data[12] != 0)
        throw fail("only 8-bit RGB or RGBA PNGs without interlacing are read");
      channels = data[9] == 6 ? 4 : 3;
    } else if (type == "IDAT") {
      compressed.insert(compressed.end(), data, data + length);
    }
    at += 12 + length;
  }
  const std::size_t stride = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(channels);
  std::vector<unsigned char> raw((stride + 1) * static_cast<std::size_t>(image.height));
  uLongf size = static_cast<uLongf>(raw.size());
  if (channels == 0 || uncompress(raw.data(), &size, compressed.data(), static_cast<uLong>(compressed.size())) != Z_OK ||
      size != raw.size())
    throw fail("image data does not inflate to " + std::to_string(raw.size()) + " bytes");
  std::vector<unsigned char> previous(stride, 0), row(stride);
  for (int y = 0; y < image.height; ++y) {
    const unsigned char* line = &raw[static_cast<std::size_t>(y) * (stride + 1)];
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= static_cast<std::size_t>(channels) ? row[x - static_cast<std::size_t>(channels)] : 0;
      const int b = previous[x], c = x >= static_cast<std::size_t>(channels) ? previous[x - static_cast<std::size_t>(channels)] : 0;
      const int filtered = line[1 + x];
      int value = filtered;
      switch (line[0]) {
        case 0: break;
        case 1: value += a; break;
        case 2: value += b; break;
        case 3: value += (a + b) / 2; break;
        case 4: value += paeth(a, b, c); break;
        default: throw fail("unknown row filter " + std::to_string(line[0]));
      }
      row[x] = static_cast<unsigned char>(value & 0xff);
    }
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = &row[static_cast<std::size_t>(x * channels)];
      image.pixels.push_back(std::uint32_t{p[0]} << 16 | std::uint32_t{p[1]} << 8 | p[2]);
    }
    previous = row;
  }
  return image;
}

}  // namespace mechsim::replay_test
