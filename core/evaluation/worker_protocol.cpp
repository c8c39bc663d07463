#include "evaluation/worker_protocol.hpp"

#include <cerrno>
#include <cstring>

#include <poll.h>
#include <sys/socket.h>

namespace mfal::evaluation::protocol {

namespace {

// No evaluation result comes near this; a larger length is garbage.
constexpr uint32_t max_frame = 64u << 20;

template <class T>
void put(std::string &out, const T &v) {
  out.append(reinterpret_cast<const char *>(&v), sizeof v);
}

void put_doubles(std::string &out, const std::vector<double> &v) {
  put(out, static_cast<uint32_t>(v.size()));
  out.append(reinterpret_cast<const char *>(v.data()), v.size() * sizeof(double));
}

struct Reader {
  const std::string &in;
  size_t pos = 0;
  bool good = true;
  template <class T>
  T get() {
    T v{};
    if (in.size() - pos < sizeof v) {
      good = false;
      return v;
    }
    std::memcpy(&v, in.data() + pos, sizeof v);
    pos += sizeof v;
    return v;
  }
  std::vector<double> doubles() {
    const uint32_t n = get<uint32_t>();
    if (!good || (in.size() - pos) / sizeof(double) < n) {
      good = false;
      return {};
    }
    std::vector<double> v(n);
    if (n > 0) std::memcpy(v.data(), in.data() + pos, n * sizeof(double));  // data() may be null when empty
    pos += n * sizeof(double);
    return v;
  }
  std::string text() {
    const uint32_t n = get<uint32_t>();
    if (!good || in.size() - pos < n) {
      good = false;
      return {};
    }
    std::string s = in.substr(pos, n);
    pos += n;
    return s;
  }
  bool done() const { return good && pos == in.size(); }
};

// Waits until fd is readable; false when the deadline passes first.
bool wait_readable(int fd, std::optional<std::chrono::steady_clock::time_point> deadline) {
  for (;;) {
    int ms = -1;
    if (deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return false;
      ms = static_cast<int>(std::min<long long>(left.count(), 1 << 30));
    }
    pollfd p{fd, POLLIN, 0};
    const int n = ::poll(&p, 1, ms);
    if (n > 0) return true;
    if (n < 0 && errno != EINTR) return false;
  }
}

bool read_exactly(int fd, char *data, size_t size, std::optional<std::chrono::steady_clock::time_point> deadline) {
  size_t done = 0;
  while (done < size) {
    if (deadline && !wait_readable(fd, deadline)) return false;
    const ssize_t n = ::recv(fd, data + done, size - done, 0);
    if (n == 0) return false;
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

std::string encode(const Task &t) {
  std::string out;
  put(out, t.ticket);
  put(out, t.level);
  put(out, t.seed);
  put_doubles(out, t.x);
  put(out, static_cast<uint8_t>(t.trace));
  return out;
}

std::string encode(const Outcome &o) {
  const campaign::EvalResult &r = o.result;
  std::string out;
  put(out, o.ticket);
  put(out, static_cast<uint8_t>(r.ok()));
  put(out, static_cast<uint8_t>(r.failure ? r.failure->reason : FailureReason::plugin_error));
  put(out, r.robustness);
  put(out, r.steps);
  put(out, r.wall_time);
  put_doubles(out, r.predicates);
  const std::string message = r.failure ? r.failure->message : std::string();
  put(out, static_cast<uint32_t>(message.size()));
  out += message;
  // The known failure region (analytic benchmarks): the efficacy metrics'
  // exact "regions found" needs it from worker processes too.
  put(out, static_cast<uint8_t>(r.region.has_value()));
  put(out, static_cast<int32_t>(r.region.value_or(0)));
  const std::string trace = o.trace.is_null() ? std::string() : o.trace.dump();
  put(out, static_cast<uint32_t>(trace.size()));
  out += trace;
  return out;
}

std::optional<Task> decode_task(const std::string &payload) {
  Reader in{payload};
  Task t;
  t.ticket = in.get<uint64_t>();
  t.level = in.get<uint32_t>();
  t.seed = in.get<uint64_t>();
  t.x = in.doubles();
  t.trace = in.get<uint8_t>() != 0;
  if (!in.done()) return std::nullopt;
  return t;
}

std::optional<Outcome> decode_outcome(const std::string &payload) {
  Reader in{payload};
  Outcome o;
  o.ticket = in.get<uint64_t>();
  const bool ok = in.get<uint8_t>() != 0;
  const uint8_t reason = in.get<uint8_t>();
  o.result.robustness = in.get<double>();
  o.result.steps = in.get<uint64_t>();
  o.result.wall_time = in.get<double>();
  o.result.predicates = in.doubles();
  const std::string message = in.text();
  const bool has_region = in.get<uint8_t>() != 0;
  const int32_t region = in.get<int32_t>();
  if (has_region) o.result.region = region;
  const std::string trace = in.text();
  if (!in.done() || reason > static_cast<uint8_t>(FailureReason::plugin_error)) return std::nullopt;
  if (!trace.empty()) {
    o.trace = nlohmann::json::parse(trace, nullptr, /*allow_exceptions=*/false);
    if (o.trace.is_discarded()) return std::nullopt;
  }
  if (!ok) o.result.failure = Failure{static_cast<FailureReason>(reason), message};
  return o;
}

bool send_frame(int fd, const std::string &payload) {
  std::string frame;
  put(frame, static_cast<uint32_t>(payload.size()));
  frame += payload;
  size_t done = 0;
  while (done < frame.size()) {
    const ssize_t n = ::send(fd, frame.data() + done, frame.size() - done, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

std::optional<std::string> receive_frame(int fd, std::optional<std::chrono::steady_clock::time_point> deadline,
                                         bool *oversized) {
  uint32_t size = 0;
  if (!read_exactly(fd, reinterpret_cast<char *>(&size), sizeof size, deadline)) return std::nullopt;
  if (size > max_frame) {
    if (oversized) *oversized = true;
    return std::nullopt;
  }
  std::string payload(size, '\0');
  if (!read_exactly(fd, payload.data(), size, deadline)) return std::nullopt;
  return payload;
}

}  // namespace mfal::evaluation::protocol
