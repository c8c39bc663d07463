#include "config/paths.hpp"

#include "common/errors.hpp"

#include <system_error>

namespace mfal::config {

namespace {
std::filesystem::path &stand_in_dir() {
  static std::filesystem::path dir;
  return dir;
}
}  // namespace

std::filesystem::path executable_path() {
  std::error_code ec;
  auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw RuntimeError("cannot locate the running executable: /proc/self/exe: " + ec.message());
  return path;
}

std::filesystem::path executable_dir() {
  return stand_in_dir().empty() ? executable_path().parent_path() : stand_in_dir();
}

void set_executable_dir(const std::filesystem::path &dir) { stand_in_dir() = dir; }

}  // namespace mfal::config
