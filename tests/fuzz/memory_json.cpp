// libFuzzer target: memory file text -> io::memory_from_text; a memory it accepts is written with
// io::memory_to_text and read back, and must give the same text (what a load accepts, a save
// writes and a load reads back the same). Any crash, leak, hang, sanitizer report, exception
// other than io::Error or a round trip that differs is a bug; io::Error (a malformed file or a
// refused value, named by file and key) is the expected outcome of malformed input.
#include <proxemics/io/memory_json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (std::size_t{1} << 20)) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto memory = proxemics::io::memory_from_text(text, "fuzz.json");
    const std::string once = proxemics::io::memory_to_text(memory);
    const std::string twice =
        proxemics::io::memory_to_text(proxemics::io::memory_from_text(once, "again.json"));
    if (once != twice) std::abort();
  } catch (const proxemics::io::Error&) {
  }
  return 0;
}
