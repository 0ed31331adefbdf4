// A stand-in for libFuzzer's driver in ordinary builds: runs the fuzz target
// it is linked with over every file given, and every regular file of every
// directory given (sorted, so that a run is repeatable), once each. The target
// aborts on a broken promise; the replay fails (exit 1) if an argument is
// missing or names no input at all, so that a lost corpus is a failure, not a
// pass over nothing. Prints the number of inputs replayed.
//   fuzz_replay_TARGET CORPUS_DIR_OR_FILE...
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

bool read_input(const fs::path& path, std::vector<char>* bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR_OR_FILE...\n", argv[0]);
    return 2;
  }
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const fs::path arg(argv[i]);
    std::error_code ec;
    if (fs::is_directory(arg, ec)) {
      std::vector<fs::path> files;
      for (const fs::directory_entry& entry : fs::directory_iterator(arg, ec)) {
        if (entry.is_regular_file(ec)) files.push_back(entry.path());
      }
      if (ec) {
        std::fprintf(stderr, "cannot list %s: %s\n", argv[i], ec.message().c_str());
        return 1;
      }
      if (files.empty()) {
        std::fprintf(stderr, "%s has no inputs\n", argv[i]);
        return 1;
      }
      std::sort(files.begin(), files.end());
      inputs.insert(inputs.end(), files.begin(), files.end());
    } else if (fs::is_regular_file(arg, ec)) {
      inputs.push_back(arg);
    } else {
      std::fprintf(stderr, "%s is neither a corpus directory nor an input file\n", argv[i]);
      return 1;
    }
  }
  std::vector<char> bytes;
  for (const fs::path& input : inputs) {
    if (!read_input(input, &bytes)) {
      std::fprintf(stderr, "cannot read %s\n", input.string().c_str());
      return 1;
    }
    // The target sees exactly the file's bytes (libFuzzer's own driver copies
    // them to a buffer of that size too, so reads past the end are caught).
    std::vector<std::uint8_t> exact(bytes.begin(), bytes.end());
    LLVMFuzzerTestOneInput(exact.data(), exact.size());
  }
  std::printf("replayed %zu inputs\n", inputs.size());
  return 0;
}
