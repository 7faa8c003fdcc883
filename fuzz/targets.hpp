#pragma once
// Fuzz targets: every reader that takes bytes from outside. Each must return
// normally (or throw sslkit::DataError/Error, which is a reported error, not a
// crash) for any input, in bounded time and memory.
//
// The same functions run under libFuzzer (fuzz/libfuzzer_main.cpp, clang, via
// scripts/fuzz.sh) and under the seeded mutation driver (fuzz/driver.cpp, any
// compiler, a few seconds per target in `make test`).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sslkit::fuzz {

using Target = void (*)(const std::uint8_t* data, std::size_t size);

struct TargetInfo {
  const char* name;
  Target fn;
  // Small generated corpus: valid inputs of the right shape to mutate from.
  std::vector<std::string> (*seeds)();
};

const std::vector<TargetInfo>& targets();
const TargetInfo* find_target(const std::string& name);

}  // namespace sslkit::fuzz
