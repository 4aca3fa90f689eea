// An 8-bit grayscale or RGB PNG (RFC 2083) written without a compression library: the zlib stream
// holds stored (uncompressed) deflate blocks, checked by Adler-32, every chunk by CRC-32
// (link/crc32.h, the same polynomial). Images here are a few hundred kB; viewers and browsers read
// them as any PNG.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace fictel::scenarios {

/// The PNG file's bytes for a width × height image, rows top first, `channels` bytes a pixel:
/// 1 gray, 3 RGB.
std::string encodePng(int width, int height, int channels, std::span<const std::uint8_t> pixels);
inline std::string encodeGrayPng(int width, int height, std::span<const std::uint8_t> pixels) {
  return encodePng(width, height, 1, pixels);
}

/// Writes it atomically to `path`; throws std::runtime_error (std::invalid_argument on a size that
/// does not match the pixels).
void writeGrayPng(const std::string& path, int width, int height,
                  std::span<const std::uint8_t> pixels);
void writeRgbPng(const std::string& path, int width, int height,
                 std::span<const std::uint8_t> pixels);

}  // namespace fictel::scenarios
