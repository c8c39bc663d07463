// The contract between a WorkerPool and an exec'ed worker process (the
// mfal-worker binary): a worker that inherits none of mfal's memory, for
// plugins that cannot run in a fork (their manifest's "fork_safe": false,
// e.g. the Python bridges: an interpreter's threads and locks do not survive
// fork()).
//
// The pool starts `mfal-worker <parent pid>` with posix_spawn (fork+exec,
// nothing runs in between) and its end of the socket on fd 3 (stdout goes
// to stderr, every other descriptor is closed). The first frame it sends is
// the setup: enough to build the same System the host built. The worker
// loads the plugins once, answers with one frame (empty: ready; else the
// error message) and then speaks the task/result frames of
// worker_protocol.hpp exactly as a forked worker does.
//
// Setup payload (JSON text):
//   campaign   the document as the user wrote it (Campaign::source)
//   file       its path (relative paths in it start from its folder; the
//              worker runs in the host's working directory)
//   params     the searched parameters in the host's order
//   manifests  {id: manifest path} of the system's plugins
//   expect     the host campaign's "system" and "space" (to_json): the
//              worker refuses to serve a System built from anything else
#pragma once

#include "campaign/campaign.hpp"
#include "plugin/registry.hpp"

#include <filesystem>
#include <string>

namespace mfal::evaluation {

// The descriptor the worker's socket is on.
constexpr int exec_worker_fd = 3;

// The worker binary's name; it is installed next to mfal.
constexpr const char *exec_worker_name = "mfal-worker";

std::string encode_setup(const campaign::Campaign &campaign, const plugin::Registry &registry);

struct WorkerSetup {
  campaign::Campaign campaign;
  plugin::Registry registry;  // exactly the manifests the setup names
};
// Throws InputError for a malformed payload, a manifest that does not load,
// or a campaign that parses into another system than the host's (one
// changed in memory after it was parsed).
WorkerSetup decode_setup(const std::string &payload);

// `dir`/mfal-worker; RuntimeError naming the path (and what to do) when it
// is missing or not executable. `dir` is the mfal executable's folder
// (config::executable_dir(): the Python module names its own).
std::filesystem::path exec_worker_binary(const std::filesystem::path &dir);

}  // namespace mfal::evaluation
