#include "evaluation/serve_tasks.hpp"

#include "evaluation/in_process.hpp"
#include "evaluation/worker_protocol.hpp"

namespace mfal::evaluation {

int serve_tasks(campaign::System &system, int fd) {
  try {
    for (;;) {
      const auto frame = protocol::receive_frame(fd);
      if (!frame) return 0;
      const auto task = protocol::decode_task(*frame);
      if (!task) return 2;
      const Outcome outcome = run_task(system, *task);
      if (!protocol::send_frame(fd, protocol::encode(outcome))) return 0;
    }
  } catch (...) {
    return 3;
  }
}

}  // namespace mfal::evaluation
