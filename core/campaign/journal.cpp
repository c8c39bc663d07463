#include "campaign/journal.hpp"

#include "common/errors.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

namespace mfal::campaign {

using nlohmann::json;

json to_json(const Evaluation &e) {
  const Request &q = e.request;
  const EvalResult &r = e.result;
  json j{{"type", "evaluation"},
         {"index", e.index},
         {"phase", q.phase},
         {"iteration", q.iteration},
         {"level", q.level},
         {"x", q.x},
         {"seed", q.seed},
         {"robustness", r.robustness},
         {"predicates", r.predicates},
         {"steps", r.steps},
         {"cost", r.cost},
         {"wall_time", r.wall_time},
         {"fit_time", q.fit_time},
         {"acq_time", q.acq_time}};
  if (q.confirms) j["confirms"] = *q.confirms;
  if (!q.proposal_failure.empty()) j["proposal_failure"] = q.proposal_failure;
  if (r.region) j["region"] = *r.region;
  j["status"] = r.ok() ? "ok" : "failed";
  if (r.failure) {
    j["robustness"] = nullptr;
    j["failure"] = {{"reason", evaluation::to_string(r.failure->reason)}, {"message", r.failure->message}};
  }
  return j;
}

Evaluation evaluation_from_json(const json &j) {
  Evaluation e;
  e.index = j.at("index").get<size_t>();
  Request &q = e.request;
  q.phase = j.at("phase").get<std::string>();
  q.iteration = j.at("iteration").get<int>();
  q.level = j.at("level").get<uint32_t>();
  q.x = j.at("x").get<std::vector<double>>();
  q.seed = j.at("seed").get<uint64_t>();
  if (j.contains("confirms")) q.confirms = j.at("confirms").get<size_t>();
  q.fit_time = j.value("fit_time", 0.0);
  q.acq_time = j.value("acq_time", 0.0);
  q.proposal_failure = j.value("proposal_failure", std::string());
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
  return e;
}

JournalContents read_journal(const std::filesystem::path &file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the journal");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  JournalContents out;
  size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    ++line_no;
    if (nl == std::string::npos) break;  // torn last line: never acknowledged
    const std::string line = text.substr(pos, nl - pos);
    json j;
    try {
      j = json::parse(line);
      const std::string type = j.at("type").get<std::string>();
      if (line_no == 1) {
        if (type != "header") throw std::runtime_error("the first line is not a header");
        out.header = j;
      } else {
        if (type != "evaluation") throw std::runtime_error("unknown line type '" + type + "'");
        Evaluation e = evaluation_from_json(j);
        if (e.index != out.evaluations.size())
          throw std::runtime_error("evaluation index " + std::to_string(e.index) + " out of sequence");
        out.evaluations.push_back(std::move(e));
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
  return out;
}

namespace {

int open_or_throw(const std::filesystem::path &file, int flags) {
  const int fd = ::open(file.c_str(), flags | O_CLOEXEC, 0644);
  if (fd < 0) throw RuntimeError(file.string() + ": cannot open the journal: " + std::strerror(errno));
  return fd;
}

}  // namespace

JournalWriter::JournalWriter(const std::filesystem::path &file, const json &header) : file_(file) {
  fd_ = open_or_throw(file, O_WRONLY | O_CREAT | O_EXCL);
  json h = header;
  h["type"] = "header";
  try {
    write_line(h.dump());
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
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::append(const Evaluation &e) { write_line(to_json(e).dump()); }

void JournalWriter::write_line(const std::string &line) {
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
  if (::fsync(fd_) != 0) throw RuntimeError(file_.string() + ": fsync failed: " + std::strerror(errno));
}

}  // namespace mfal::campaign
