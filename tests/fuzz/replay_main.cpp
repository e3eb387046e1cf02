// Replays fuzz inputs without libFuzzer: every file named on the command line, or found in a
// named folder, goes once through LLVMFuzzerTestOneInput. A crash or a broken invariant
// aborts the process, so a fixed crash kept in the corpus stays fixed. Targets with a custom
// mutator (tests/fuzz/json_mutator.h) also get kMutants mutants of each file, from fixed seeds,
// so the mutator runs in every build too. Exit 1 if nothing ran.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
// Defined by the targets that include tests/fuzz/json_mutator.h; null in the others.
extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t maxSize,
                                               unsigned int seed) __attribute__((weak));

namespace {

constexpr int kMutants = 4;
constexpr std::size_t kMaxMutantSize = 65536;

std::uint32_t gState = 1;

std::uint32_t NextRandom() {  // xorshift32: a fixed sequence, enough to pick bytes
  gState ^= gState << 13;
  gState ^= gState >> 17;
  gState ^= gState << 5;
  return gState;
}

}  // namespace

// libFuzzer's byte mutator, as far as the custom mutator needs it: one byte changed, inserted
// or removed.
extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize) {
  const std::uint32_t what = NextRandom() % 3;
  if ((what == 1 && size < maxSize) || size == 0) {
    std::size_t at = size == 0 ? 0 : NextRandom() % (size + 1);
    std::copy_backward(data + at, data + size, data + size + 1);
    data[at] = static_cast<std::uint8_t>(NextRandom());
    return size + 1;
  }
  std::size_t at = NextRandom() % size;
  if (what == 2) {
    std::copy(data + at + 1, data + size, data + at);
    return size - 1;
  }
  data[at] = static_cast<std::uint8_t>(NextRandom());
  return size;
}

int main(int argc, char** argv) {
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::filesystem::is_directory(argv[i])) {
      files.push_back(argv[i]);
      continue;
    }
    for (const auto& entry : std::filesystem::directory_iterator(argv[i]))
      if (entry.is_regular_file()) files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  int mutants = 0;
  for (std::size_t f = 0; f < files.size(); ++f) {
    std::ifstream in(files[f], std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    if (!LLVMFuzzerCustomMutator || bytes.size() > kMaxMutantSize) continue;
    for (int k = 0; k < kMutants; ++k, ++mutants) {
      std::vector<std::uint8_t> mutant(bytes.begin(), bytes.end());
      mutant.resize(kMaxMutantSize);
      gState = static_cast<std::uint32_t>(f * kMutants + k + 1);
      std::size_t size = LLVMFuzzerCustomMutator(mutant.data(), bytes.size(), mutant.size(), gState);
      LLVMFuzzerTestOneInput(mutant.data(), size);
    }
  }
  std::printf("replayed %zu inputs and %d mutants\n", files.size(), mutants);
  return files.empty() ? 1 : 0;
}
