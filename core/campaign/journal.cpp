#include "campaign/journal.hpp"

#include "common/crc32.hpp"
#include "common/errors.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

namespace mfal::campaign {

using nlohmann::json;

namespace {
json level_scale_names(const std::vector<model::LevelScale> &scales) {
  json names = json::array();
  for (model::LevelScale s : scales) names.push_back(model::level_scale_name(s));
  return names;
}
}  // namespace

json to_json(const Request &q) {
  json j{{"type", "request"},
         {"index", q.index},
         {"phase", to_string(q.phase)},
         {"iteration", q.iteration},
         {"level", q.level},
         {"x", q.x},
         {"seed", q.seed}};
  if (q.confirms) j["confirms"] = *q.confirms;
  if (!q.level_scales.empty()) j["level_scale"] = level_scale_names(q.level_scales);
  return j;
}

Request request_from_json(const json &j) {
  Request q;
  q.index = j.at("index").get<size_t>();
  const std::string phase = j.at("phase").get<std::string>();
  const auto p = parse_phase(phase);
  if (!p) throw std::runtime_error("unknown phase '" + phase + "'");
  q.phase = *p;
  q.iteration = j.at("iteration").get<int>();
  q.level = j.at("level").get<uint32_t>();
  q.x = j.at("x").get<std::vector<double>>();
  q.seed = j.at("seed").get<uint64_t>();
  if (j.contains("confirms")) q.confirms = j.at("confirms").get<size_t>();
  q.fit_time = j.value("fit_time", 0.0);
  q.acq_time = j.value("acq_time", 0.0);
  q.proposal_failure = j.value("proposal_failure", std::string());
  if (j.contains("level_scale"))
    for (const auto &name : j.at("level_scale")) q.level_scales.push_back(model::parse_level_scale(name.get<std::string>()));
  return q;
}

// The request's fields and the result's (keys are sorted, so the line is the
// same as when the two were written out one by one).
json to_json(const Evaluation &e) {
  const Request &q = e.request;
  const EvalResult &r = e.result;
  json j = to_json(q);
  j["type"] = "evaluation";
  j["index"] = e.index;
  j["robustness"] = r.robustness;
  j["predicates"] = r.predicates;
  j["steps"] = r.steps;
  j["cost"] = r.cost;
  j["wall_time"] = r.wall_time;
  j["fit_time"] = q.fit_time;
  j["acq_time"] = q.acq_time;
  if (!q.proposal_failure.empty()) j["proposal_failure"] = q.proposal_failure;
  if (r.region) j["region"] = *r.region;
  if (!r.retried.empty()) j["retried"] = r.retried;
  j["status"] = r.ok() ? "ok" : "failed";
  if (r.failure) {
    j["robustness"] = nullptr;
    j["failure"] = {{"reason", evaluation::to_string(r.failure->reason)}, {"message", r.failure->message}};
  }
  return j;
}

Evaluation evaluation_from_json(const json &j) {
  Evaluation e;
  e.request = request_from_json(j);
  e.index = e.request.index;
  EvalResult &r = e.result;
  if (j.value("status", std::string("ok")) == "failed") {
    const json &f = j.at("failure");
    const auto reason = evaluation::failure_reason(f.at("reason").get<std::string>());
    if (!reason) throw std::runtime_error("unknown failure reason '" + f.at("reason").get<std::string>() + "'");
    r.failure = evaluation::Failure{*reason, f.at("message").get<std::string>()};
    r.robustness = std::numeric_limits<double>::quiet_NaN();
  } else {
    r.robustness = j.at("robustness").get<double>();
  }
  r.predicates = j.at("predicates").get<std::vector<double>>();
  r.steps = j.at("steps").get<uint64_t>();
  r.cost = j.at("cost").get<double>();
  r.wall_time = j.value("wall_time", 0.0);
  if (j.contains("region")) r.region = j.at("region").get<int>();
  r.retried = j.value("retried", std::string());
  return e;
}

namespace {

// `,"crc":"` + 8 hex digits + `"}`: how a format-2 line ends.
constexpr std::string_view kCrcMember = ",\"crc\":\"";
constexpr size_t kCrcTail = kCrcMember.size() + 8 + 2;

// Whether `line`'s checksum matches the rest of it; nothing when the line
// carries none.
std::optional<bool> checksum_matches(const std::string &line) {
  const size_t n = line.size();
  if (n < kCrcTail + 2 || line.compare(n - kCrcTail, kCrcMember.size(), kCrcMember) != 0 ||
      line.compare(n - 2, 2, "\"}") != 0)
    return std::nullopt;
  uint32_t recorded = 0;
  for (size_t i = n - 10; i < n - 2; ++i) {
    const char c = line[i];
    const int digit = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (digit < 0) return false;
    recorded = recorded << 4 | static_cast<uint32_t>(digit);
  }
  return crc32(line.substr(0, n - kCrcTail) + "}") == recorded;
}

}  // namespace

std::string journal_line(const json &j) {
  std::string text = j.dump();
  char crc[9];
  std::snprintf(crc, sizeof crc, "%08x", static_cast<unsigned>(crc32(text)));
  text.pop_back();  // the closing brace: the checksum is the object's last member
  return text + std::string(kCrcMember) + crc + "\"}";
}

std::string header_line(json header) {
  header["type"] = "header";
  header["journal_format"] = kJournalFormat;
  return journal_line(header);
}

JournalContents read_journal(const std::filesystem::path &file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the journal");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  JournalContents out;
  size_t pos = 0, line_no = 0;
  int format = 1;  // the header says
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    ++line_no;
    if (nl == std::string::npos) break;  // torn last line: never acknowledged
    const std::string line = text.substr(pos, nl - pos);
    json j;
    try {
      const std::optional<bool> checksum = checksum_matches(line);
      if (checksum && !*checksum)
        throw std::runtime_error("its checksum does not match: the line was changed after it was written");
      j = json::parse(line);
      if (!j.is_object()) throw std::runtime_error("not a JSON object");
      j.erase("crc");
      const std::string type = j.at("type").get<std::string>();
      if (line_no == 1) {
        if (type != "header") throw std::runtime_error("the first line is not a header");
        format = j.value("journal_format", 1);
        if (format < 1 || format > kJournalFormat)
          throw std::runtime_error("journal format " + std::to_string(format) + " (this mfal reads formats 1 to " +
                                   std::to_string(kJournalFormat) + ")");
      }
      if (format >= 2 && !checksum)
        throw std::runtime_error("it has no checksum, which every line of a format-" + std::to_string(format) +
                                 " journal ends in");
      if (line_no == 1) {
        out.header = j;
      } else if (type == "request") {
        out.requests.push_back(request_from_json(j));
      } else {
        if (type != "evaluation") throw std::runtime_error("unknown line type '" + type + "'");
        Evaluation e = evaluation_from_json(j);
        const auto at = std::lower_bound(out.evaluations.begin(), out.evaluations.end(), e.index,
                                         [](const Evaluation &x, size_t i) { return x.index < i; });
        if (at != out.evaluations.end() && at->index == e.index)
          throw std::runtime_error("evaluation index " + std::to_string(e.index) + " recorded twice");
        out.evaluations.insert(at, std::move(e));
      }
    } catch (const std::exception &e) {
      throw InputError(file.string() + ":" + std::to_string(line_no) + ": corrupt journal line: " + e.what());
    }
    pos = nl + 1;
    out.valid_bytes = pos;
  }
  // No complete line at all: the run died (or the disk filled) while
  // writing the header, so nothing of it was ever acknowledged.
  if (out.header.is_null() && out.valid_bytes == 0) return out;
  if (out.header.is_null()) throw InputError(file.string() + ": the journal has no header line");
  // A missing index below a recorded one is an evaluation in flight only if
  // its request line says so; otherwise a line was lost.
  std::vector<bool> requested;
  for (const auto &r : out.requests) {
    if (r.index >= requested.size()) requested.resize(r.index + 1, false);
    requested[r.index] = true;
  }
  size_t expected = 0;
  for (const auto &e : out.evaluations) {
    for (; expected < e.index; ++expected)
      if (expected >= requested.size() || !requested[expected])
        throw InputError(file.string() + ": evaluation " + std::to_string(expected) +
                         " is missing (no result and no request line), but later ones are recorded");
    expected = e.index + 1;
  }
  return out;
}

namespace {

int open_or_throw(const std::filesystem::path &file, int flags) {
  // Never through a link: the journal stays inside the results folder.
  const int fd = ::open(file.c_str(), flags | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw RuntimeError(file.string() + ": cannot open the journal: " + std::strerror(errno));
  return fd;
}

}  // namespace

JournalWriter::JournalWriter(const std::filesystem::path &file, const json &header) : file_(file) {
  fd_ = open_or_throw(file, O_WRONLY | O_CREAT | O_EXCL);
  try {
    write_line(header_line(header), Sync::now);
  } catch (...) {
    // A full disk must not leave a journal without its header behind.
    ::close(fd_);
    fd_ = -1;
    ::unlink(file.c_str());
    throw;
  }
}

JournalWriter::JournalWriter(const std::filesystem::path &file, uint64_t valid_bytes) : file_(file) {
  fd_ = open_or_throw(file, O_WRONLY);
  if (::ftruncate(fd_, static_cast<off_t>(valid_bytes)) != 0 ||
      ::lseek(fd_, static_cast<off_t>(valid_bytes), SEEK_SET) < 0)
    throw RuntimeError(file.string() + ": cannot cut the torn last line: " + std::strerror(errno));
}

JournalWriter::~JournalWriter() {
  if (fd_ < 0) return;
  if (unsynced_) ::fsync(fd_);  // no exception from a destructor; the lines are written either way
  ::close(fd_);
}

void JournalWriter::append(const Evaluation &e, Sync sync) { write_line(journal_line(to_json(e)), sync); }
void JournalWriter::append(const Request &r, Sync sync) { write_line(journal_line(to_json(r)), sync); }

void JournalWriter::sync() {
  if (!unsynced_) return;
  if (::fsync(fd_) != 0) throw RuntimeError(file_.string() + ": fsync failed: " + std::strerror(errno));
  unsynced_ = false;
}

void JournalWriter::write_line(const std::string &line, Sync sync) {
  const std::string data = line + "\n";
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw RuntimeError(file_.string() + ": cannot write the journal: " + std::strerror(errno));
    }
    done += static_cast<size_t>(n);
  }
  unsynced_ = true;
  if (sync == Sync::now) this->sync();
}

}  // namespace mfal::campaign
