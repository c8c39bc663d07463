// Long C++ calls from Python that Ctrl-C breaks off: a proposal, a model
// fit, an evaluation, a whole campaign. Python runs its signal handlers
// only on its main thread, and only between bytecodes, so the call runs on
// a thread of its own while the calling thread waits without the GIL,
// taking it every kStopPoll to run them. When a handler raises (Ctrl-C's
// KeyboardInterrupt) the call's stop flag is set, which the fits and the
// acquisition search look at before every evaluation of their objective
// and an evaluation at its next step: they throw, and Python's exception
// is what the caller sees.
#pragma once

#include "evaluation/evaluator.hpp"

#include <pybind11/pybind11.h>

#include <atomic>
#include <future>
#include <optional>
#include <string>
#include <thread>

namespace mfal::python {

namespace py = pybind11;

// Runs `body` as above. `pending` runs with the GIL at every poll and once
// at the end (the campaign's warnings); it returns false when it raised a
// Python exception, which stops the call as a signal does. Returns whether
// the call was stopped: Python's error is then current and what `body`
// threw is dropped. Rethrows what `body` threw otherwise.
template <class Body, class Pending>
bool run_until_signalled(std::atomic<bool> &stop, Body &&body, Pending &&pending) {
  std::promise<void> finished;
  auto done = finished.get_future();
  bool signalled = false;
  {
    // Plugins that host Python (environments, policies) take the GIL on
    // their own threads; holding it here would deadlock them.
    py::gil_scoped_release release;
    std::thread runner([&] {
      try {
        body();
        finished.set_value();
      } catch (...) {
        finished.set_exception(std::current_exception());
      }
    });
    while (done.wait_for(evaluation::kStopPoll) != std::future_status::ready) {
      if (signalled) continue;
      py::gil_scoped_acquire gil;
      if (!pending() || PyErr_CheckSignals() != 0) signalled = true, stop = true;
    }
    runner.join();
  }
  if (signalled || !pending()) return true;
  done.get();
  return false;
}

// Raises Python's current error, a KeyboardInterrupt with `text` (what was
// kept and how to go on) instead of its own.
[[noreturn]] inline void raise_stopped(const std::string &text) {
  if (PyErr_ExceptionMatches(PyExc_KeyboardInterrupt)) {
    PyErr_Clear();
    PyErr_SetString(PyExc_KeyboardInterrupt, text.c_str());
  }
  throw py::error_already_set();
}

// body() on the terms above with `stop` cleared first; a Ctrl-C raises
// KeyboardInterrupt with `stopped`. Call with the GIL held.
template <class Body>
auto call_until_signalled(std::atomic<bool> &stop, const std::string &stopped, Body &&body) {
  stop = false;
  std::optional<decltype(body())> result;
  if (run_until_signalled(stop, [&] { result.emplace(body()); }, [] { return true; })) raise_stopped(stopped);
  return std::move(*result);
}

}  // namespace mfal::python
