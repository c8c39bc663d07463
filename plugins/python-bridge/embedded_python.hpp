// What the Python bridge plugins (python-env, python-policy) share: the
// embedded interpreter, the objects a config names, and Python exceptions
// turned into plugin errors that carry the traceback.
//
// One interpreter per process. A plugin started by the mfal binary
// initialises it; inside a Python process (the `mfal` module) the running
// interpreter is used. Plugins are opened RTLD_LOCAL, which would hide
// libpython's symbols from the extension modules Python imports (numpy's
// `_multiarray_umath` resolves `PyExc_*` globally), so libpython is promoted
// to RTLD_GLOBAL before the interpreter starts. The GIL is released between
// calls; every call into Python holds a py::gil_scoped_acquire, so runs on
// several threads (`--jobs`) take turns.
#pragma once

#include <mfal/base.h>
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace mfal::plugins::python_bridge {

namespace py = pybind11;

// Starts the interpreter once (no-op when one runs already). Thread-safe.
void ensure_interpreter();

// Throws sdk::Error (MFAL_ERR_STATE) when called in a process other than the
// one that started the interpreter (a fork of it, where taking the GIL could
// hang forever). mfal's evaluation workers are mfal-worker processes, never
// forks, so only a host that forks after creating an instance meets it.
void require_interpreter_process();

// Prepends each folder (relative to resource_dir unless absolute) to
// sys.path, once. Call with the GIL held.
void add_to_sys_path(const std::vector<std::string> &folders, const std::string &resource_dir);

// "package.module:attribute.path" → the object (module imported). Call with
// the GIL held; throws sdk::InvalidArgument naming `pointer` on a bad spec.
py::object resolve(const std::string &spec, const std::string &pointer);

// JSON → Python (dicts, lists, numbers, strings, booleans, None).
py::object to_python(const nlohmann::json &value);

// Runs `body` with the GIL held; a Python exception becomes an sdk::Error
// with `status` whose message is `what` and the formatted traceback. Calls on
// an episode use MFAL_ERR_INTERNAL (an exception in the plugin's Python code:
// the host records a plugin error; the instance and the interpreter stay
// usable, the next reset starts a fresh episode); creation uses
// MFAL_ERR_INVALID_ARGUMENT (the config names something that does not work).
template <class Body>
auto with_python(const std::string &what, mfal_status status, Body &&body) -> decltype(body());

// The traceback of a caught Python error, as Python prints it.
std::string traceback_text(const py::error_already_set &e);
[[noreturn]] void throw_python_error(const std::string &what, mfal_status status, const py::error_already_set &e);

template <class Body>
auto with_python(const std::string &what, mfal_status status, Body &&body) -> decltype(body()) {
  require_interpreter_process();  // before the GIL: in a fork, taking it may never return
  py::gil_scoped_acquire gil;
  try {
    return body();
  } catch (py::error_already_set &e) {
    throw_python_error(what, status, e);
  }
}

}  // namespace mfal::plugins::python_bridge
