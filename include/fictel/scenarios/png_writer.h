// An 8-bit grayscale PNG (RFC 2083) written without a compression library: the zlib stream holds
// stored (uncompressed) deflate blocks, checked by Adler-32, every chunk by CRC-32 (link/crc32.h,
// the same polynomial). Images here are a few hundred kB; viewers and browsers read them as any
// PNG.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace fictel::scenarios {

/// The PNG file's bytes for a width × height image, rows top first.
std::string encodeGrayPng(int width, int height, std::span<const std::uint8_t> pixels);

/// Writes it atomically to `path`; throws std::runtime_error (std::invalid_argument on a size that
/// does not match the pixels).
void writeGrayPng(const std::string& path, int width, int height,
                  std::span<const std::uint8_t> pixels);

}  // namespace fictel::scenarios
