#pragma once
// The pixels of a PNG file as Chromium's --screenshot writes it: 8-bit RGB or RGBA, not interlaced
// (zlib inflates, the five PNG row filters are undone here).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mechsim::replay_test {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;  // 0xRRGGBB, row by row
};

// Throws std::runtime_error naming the file and what is not supported.
Image readPng(const std::filesystem::path& file);

}  // namespace mechsim::replay_test
