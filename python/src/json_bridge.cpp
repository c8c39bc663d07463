#include "bindings.hpp"

#include "common/errors.hpp"

namespace mfal::python {

nlohmann::json json_from_python(py::handle object) {
  const auto json = py::module_::import("json");
  std::string text;
  try {
    text = json.attr("dumps")(object, py::arg("allow_nan") = false).cast<std::string>();
  } catch (const py::error_already_set &e) {
    throw InputError(std::string("expected JSON-like data (dict, list, str, number, bool, None): ") + e.what());
  }
  return nlohmann::json::parse(text);
}

py::object json_to_python(const nlohmann::json &value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

}  // namespace mfal::python
