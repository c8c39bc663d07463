// Where the running executable is, so that mfal finds its bundled plugins
// and schemas from the build tree and from an install prefix alike.
#pragma once

#include <filesystem>

namespace mfal::config {

// Absolute path of the running executable (/proc/self/exe).
std::filesystem::path executable_path();
// The folder the bundled plugins and schemas are found from: the
// executable's, unless a host that embeds mfal (the Python module, whose
// executable is python3) named its own stand-in for <prefix>/bin.
std::filesystem::path executable_dir();
// Set once, before the first plugin or schema look-up.
void set_executable_dir(const std::filesystem::path &dir);

}  // namespace mfal::config
