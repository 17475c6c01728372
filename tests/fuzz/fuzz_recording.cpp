// The viewer recording, recording.bin.gz (`foothold view`, `render`): the
// first byte picks whether the rest is the file itself (gzip, so that the
// decompression is fuzzed) or the binary stream inside it, which the harness
// compresses first (so that mutations reach the recording's own format
// rather than failing the gzip checksum).
#include <zlib.h>

#include <string>

#include "foothold/recording/walk_recording.hpp"
#include "fuzz_support.hpp"

namespace {

std::string gzip(std::string_view bytes) {
  z_stream z{};
  if (deflateInit2(&z, Z_BEST_SPEED, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    __builtin_trap();
  }
  std::string out(deflateBound(&z, bytes.size()), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  if (deflate(&z, Z_FINISH) != Z_STREAM_END) __builtin_trap();
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foothold;
  if (size < 1) return 0;
  const std::string_view rest = fuzz::asText(data + 1, size - 1);
  fuzz::expectReturnOrInputError([&] {
    const WalkRecording recording = data[0] % 2 == 0
                                        ? decodeWalkRecording(rest, "recording.bin.gz")
                                        : decodeWalkRecording(gzip(rest), "recording.bin.gz");
    if (!recording.frames.empty()) (void)frameAtTime(recording, 1.0);
  });
  return 0;
}
