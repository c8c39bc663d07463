// The frames between a WorkerPool and its workers, over one Unix stream
// socket per worker (same machine, same binary: native byte order). Each
// frame is a 4-byte length and a payload:
//   task    ticket u64, level u32, seed u64, n u32, x[n] f64, trace u8
//   result  ticket u64, ok u8, reason u8, robustness f64, steps u64,
//           wall_time f64, n u32, predicates[n] f64, m u32, message[m],
//           has_region u8, region i32, t u32, trace[t] (JSON text; t = 0:
//           none)
// The cost is not sent: the pool knows each level's.
#pragma once

#include "evaluation/evaluator.hpp"

#include <chrono>
#include <optional>
#include <string>

namespace mfal::evaluation::protocol {

std::string encode(const Task &task);
std::string encode(const Outcome &outcome);
// Decoders return nothing for a malformed payload.
std::optional<Task> decode_task(const std::string &payload);
std::optional<Outcome> decode_outcome(const std::string &payload);

// Writes one frame; false if the peer is gone (never raises SIGPIPE).
bool send_frame(int fd, const std::string &payload);
// Reads one frame; nothing on end of file, an error, a frame over the size
// limit (then *oversized is set, when given), or (with a deadline) when the
// deadline passes first.
std::optional<std::string> receive_frame(int fd,
                                         std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt,
                                         bool *oversized = nullptr);

}  // namespace mfal::evaluation::protocol
