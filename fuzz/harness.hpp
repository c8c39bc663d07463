// Shared by the libFuzzer harnesses. A harness feeds one input to one
// loader; the loader must either accept it or refuse it with its own input
// error. Anything else — another exception, a crash, a sanitizer report, a
// hang (libFuzzer's -timeout), runaway memory (-rss_limit_mb) — is a
// finding: an uncaught exception aborts, which libFuzzer reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace mfal::fuzz {

inline std::string text(const uint8_t *data, size_t size) { return std::string(reinterpret_cast<const char *>(data), size); }

// For loaders that read a file: the input written to a per-process scratch
// file with the given name.
inline std::filesystem::path scratch_file(const std::string &name, const std::string &content) {
  static const auto dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("mfal-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const auto file = dir / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc) << content;
  return file;
}

}  // namespace mfal::fuzz
