// A campaign as Python hands it over: a loaded Campaign, a path, or a dict.
#pragma once

#include "bindings.hpp"

#include "campaign/campaign.hpp"

namespace mfal::python {

// path: load_campaign(path); dict: parse_campaign(doc) (messages call it
// "campaign"); Campaign: itself.
campaign::Campaign to_campaign(py::handle value);

}  // namespace mfal::python
