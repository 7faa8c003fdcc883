// libFuzzer entry for one target, chosen at compile time (SSLKIT_FUZZ_TARGET).
// Built only in the clang configuration that scripts/fuzz.sh drives.
#include <cstdlib>
#include <cstdio>

#include "targets.hpp"

namespace {
const sslkit::fuzz::TargetInfo* target() {
  static const sslkit::fuzz::TargetInfo* t = [] {
    const auto* found = sslkit::fuzz::find_target(SSLKIT_FUZZ_TARGET);
    if (!found) {
      std::fprintf(stderr, "unknown fuzz target %s\n", SSLKIT_FUZZ_TARGET);
      std::abort();
    }
    return found;
  }();
  return t;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  target()->fn(data, size);
  return 0;
}
