#include <algorithm>
#include <stdexcept>
#include <vector>

#include <fictel/link/crc32.h>
#include <fictel/scenarios/png_writer.h>
#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

void put32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((v >> s) & 0xFFu));
}

void chunk(std::string& out, const char type[4], const std::string& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  std::string body(type, 4);
  body += data;
  out += body;
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(body.data());
  put32(out, link::crc32({bytes, body.size()}));
}

}  // namespace

std::string encodePng(int width, int height, int channels, std::span<const std::uint8_t> pixels) {
  if (channels != 1 && channels != 3) throw std::invalid_argument("png: 1 or 3 channels");
  const std::size_t stride = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  if (width <= 0 || height <= 0 || pixels.size() != stride * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("png: the pixels do not make a " + std::to_string(width) + " x " +
                                std::to_string(height) + " image");
  }
  // Scanlines: filter type 0 (none) then the row.
  std::string raw;
  raw.reserve(static_cast<std::size_t>(height) * (stride + 1));
  for (int r = 0; r < height; ++r) {
    raw.push_back('\0');
    const auto* row = pixels.data() + static_cast<std::size_t>(r) * stride;
    raw.append(reinterpret_cast<const char*>(row), stride);
  }
  // zlib: header (deflate, 32 K window, no preset dictionary; FCHECK makes it divisible by 31),
  // stored blocks of at most 65535 bytes, Adler-32 of the raw data.
  std::string z = {'\x78', '\x01'};
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521u;
    b = (b + a) % 65521u;
  }
  for (std::size_t pos = 0; pos < raw.size() || pos == 0;) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
    const bool last = pos + n == raw.size();
    z.push_back(last ? '\x01' : '\x00');
    z.push_back(static_cast<char>(n & 0xFF));
    z.push_back(static_cast<char>(n >> 8));
    z.push_back(static_cast<char>(~n & 0xFF));
    z.push_back(static_cast<char>((~n >> 8) & 0xFF));
    z.append(raw, pos, n);
    pos += n;
    if (last) break;
  }
  put32(z, (b << 16) | a);

  std::string out = "\x89PNG\r\n\x1a\n";
  std::string header;
  put32(header, static_cast<std::uint32_t>(width));
  put32(header, static_cast<std::uint32_t>(height));
  // 8 bits, colour type 0 (gray) or 2 (RGB), deflate, adaptive filtering, no interlace.
  header += std::string{'\x08', channels == 1 ? '\x00' : '\x02', '\x00', '\x00', '\x00'};
  chunk(out, "IHDR", header);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  return out;
}

void writeGrayPng(const std::string& path, int width, int height,
                  std::span<const std::uint8_t> pixels) {
  writeFileAtomically(path, encodePng(width, height, 1, pixels));
}

void writeRgbPng(const std::string& path, int width, int height,
                 std::span<const std::uint8_t> pixels) {
  writeFileAtomically(path, encodePng(width, height, 3, pixels));
}

}  // namespace fictel::scenarios
