//! \file replay_main.cpp
//! The main() of the fuzz replay programs: feeds every file named on the command line (and
//! every regular file in the folders named there, in sorted order) to the target's
//! LLVMFuzzerTestOneInput once, as libFuzzer would. Built with any compiler, so that every
//! `make test` runs the seed corpora and the inputs of earlier findings through the loaders.
//! A finding aborts, as it would under libFuzzer; the input is printed before each call so
//! that the last name printed is the culprit. Exits 1 when there was nothing to replay.
//! Without AddressSanitizer the address space is capped at 4 GiB, as libFuzzer caps memory.

#include <sys/resource.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

// AddressSanitizer needs far more address space than it uses (its shadow memory), so only a
// build without it caps its own.
#if defined(__SANITIZE_ADDRESS__)
#define TUFT_REPLAY_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TUFT_REPLAY_UNDER_ASAN 1
#endif
#endif

namespace {

// libFuzzer stops an input that takes more than its memory limit; the replay does the same
// with a cap on its address space, so that an input asking for gigabytes fails at once
// (std::bad_alloc, an abort) instead of taking the machine's memory.
// Under AddressSanitizer, whose shadow memory does not fit under such a cap, the sanitizer's
// own allocation limit does it (max_allocation_size_mb in sanitize.cmake).
void capAddressSpace() {
#ifndef TUFT_REPLAY_UNDER_ASAN
  constexpr rlim_t kAddressSpaceCap = rlim_t(4) << 30;
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0) return;
  if (limit.rlim_cur != RLIM_INFINITY && limit.rlim_cur <= kAddressSpaceCap) return;
  limit.rlim_cur = kAddressSpaceCap;
  ::setrlimit(RLIMIT_AS, &limit);
#endif
}

} // namespace

int main(int argc, char** argv) {
  capAddressSpace();
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const fs::path arg(argv[i]);
    std::error_code error;
    if (fs::is_directory(arg, error)) {
      std::vector<fs::path> files;
      for (const fs::directory_entry& entry : fs::directory_iterator(arg, error))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      inputs.insert(inputs.end(), files.begin(), files.end());
    } else if (fs::is_regular_file(arg, error)) {
      inputs.push_back(arg);
    } else {
      std::cerr << argv[0] << ": " << arg.string() << ": no such file or folder\n";
      return 1;
    }
  }
  if (inputs.empty()) {
    std::cerr << argv[0] << ": nothing to replay\n";
    return 1;
  }
  for (const fs::path& input : inputs) {
    std::ifstream in(input, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    std::cerr << "replaying " << input.string() << " (" << bytes.size() << " bytes)\n";
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << "replayed " << inputs.size() << " inputs\n";
  return 0;
}
