// Writes the link fuzzer's seed corpus: a few valid Command and Feedback frames, each once as a
// whole frame (mode byte 0) and once as the payload the fuzzer wraps in a valid frame (mode 1/3).
//   make_link_seeds <dir>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fictel/link/codec.h>

#include "link/message_testing.h"

namespace {

using namespace fictel::link;

void write(const std::string& path, std::uint8_t mode, const std::uint8_t* bytes, std::size_t n) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    std::perror(path.c_str());
    std::exit(1);
  }
  std::fputc(mode, f);
  std::fwrite(bytes, 1, n, f);
  std::fclose(f);
}

template <typename Msg>
void writeSeeds(const std::string& dir, const char* name, const Msg& msg, std::uint8_t wrap_mode) {
  std::array<std::uint8_t, kMaxFrameBytes> frame{};
  const EncodeResult enc = encode(msg, frame);
  if (!enc.ok()) std::exit(2);
  write(dir + "/" + name + "_frame", 0, frame.data(), enc.size);
  write(dir + "/" + name + "_payload", wrap_mode, frame.data() + kFrameHeaderBytes,
        enc.size - kFrameHeaderBytes - kFrameTrailerBytes);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_link_seeds <dir>\n");
    return 1;
  }
  const std::string dir = argv[1];
  testing::MessageGenerator gen(7);  // fixed: the committed corpus is reproducible
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i);
    writeSeeds(dir, ("command" + n).c_str(), gen.command(), 3);
    writeSeeds(dir, ("feedback" + n).c_str(), gen.feedback(), 1);
  }
  return 0;
}
