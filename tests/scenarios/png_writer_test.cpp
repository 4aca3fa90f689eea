// The PNG writer: a file any reader accepts — signature, chunks with valid CRCs, IHDR as asked, a
// zlib stream of stored blocks whose Adler-32 checks and whose scanlines are the image.
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/link/crc32.h>
#include <fictel/scenarios/png_writer.h>

namespace fictel::scenarios {
namespace {

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

struct Chunk {
  std::string type, data;
};

std::vector<Chunk> chunks(const std::string& png) {
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::vector<Chunk> out;
  for (std::size_t at = 8; at < png.size();) {
    const std::uint32_t n = be32(png, at);
    const std::string body = png.substr(at + 4, 4 + n);
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(body.data());
    EXPECT_EQ(be32(png, at + 8 + n), link::crc32({bytes, body.size()})) << body.substr(0, 4);
    out.push_back({body.substr(0, 4), body.substr(4)});
    at += 12 + n;
  }
  return out;
}

// Inflates a zlib stream of stored blocks (what the writer makes), checking its Adler-32.
std::string inflateStored(const std::string& z) {
  EXPECT_EQ((static_cast<unsigned char>(z[0]) * 256 + static_cast<unsigned char>(z[1])) % 31, 0);
  std::string out;
  std::size_t at = 2;
  for (bool last = false; !last;) {
    last = (z[at] & 1) != 0;
    EXPECT_EQ(z[at] & 6, 0);  // BTYPE 00: stored
    const unsigned n =
        static_cast<unsigned char>(z[at + 1]) | (static_cast<unsigned char>(z[at + 2]) << 8);
    const unsigned nn =
        static_cast<unsigned char>(z[at + 3]) | (static_cast<unsigned char>(z[at + 4]) << 8);
    EXPECT_EQ(n ^ 0xFFFFu, nn);
    out += z.substr(at + 5, n);
    at += 5 + n;
  }
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : out) {
    a = (a + c) % 65521u;
    b = (b + a) % 65521u;
  }
  EXPECT_EQ(be32(z, at), (b << 16) | a);
  return out;
}

TEST(PngWriter, AnyReaderGetsTheImageBack) {
  // 300 × 250 gray: its scanlines span several 64 kB stored blocks.
  const int w = 300, h = 250;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<std::uint8_t>(i * 7 % 251);
  const std::vector<Chunk> c = chunks(encodeGrayPng(w, h, px));
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].type, "IHDR");
  EXPECT_EQ(be32(c[0].data, 0), static_cast<std::uint32_t>(w));
  EXPECT_EQ(be32(c[0].data, 4), static_cast<std::uint32_t>(h));
  EXPECT_EQ(c[0].data.substr(8), std::string("\x08\x00\x00\x00\x00", 5));  // 8-bit gray
  EXPECT_EQ(c[1].type, "IDAT");
  EXPECT_EQ(c[2].type, "IEND");
  const std::string raw = inflateStored(c[1].data);
  ASSERT_EQ(raw.size(), static_cast<std::size_t>(h) * (w + 1));
  for (int r = 0; r < h; ++r) {
    ASSERT_EQ(raw[static_cast<std::size_t>(r) * (w + 1)], '\0') << r;  // filter: none
    for (int x = 0; x < w; ++x) {
      ASSERT_EQ(static_cast<std::uint8_t>(raw[static_cast<std::size_t>(r) * (w + 1) + 1 + x]),
                px[static_cast<std::size_t>(r) * w + x]);
    }
  }
}

TEST(PngWriter, ASizeThatDoesNotMatchThePixelsIsRefused) {
  const std::vector<std::uint8_t> px(10);
  EXPECT_THROW(encodeGrayPng(4, 3, px), std::invalid_argument);
  EXPECT_THROW(encodeGrayPng(0, 10, px), std::invalid_argument);
}

}  // namespace
}  // namespace fictel::scenarios
