// Which plugins a campaign sees, which it used, and the file paths it hands
// them.
//
// A campaign may name plugin folders ("plugins", relative to its file); they
// are searched after the bundled plugins and MFAL_PLUGIN_PATH. The manifests
// its ids resolved to are recorded in the results (campaign.json,
// "manifests"), and a results folder's registry is built from exactly those,
// so replay and report do not depend on the environment.
#pragma once

#include "campaign/campaign.hpp"
#include "plugin/registry.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace mfal::campaign {

// The default search path plus every campaign's own folders.
plugin::Registry campaign_registry(const std::vector<Campaign> &campaigns);

// {id: absolute manifest path} for every plugin the campaign names (levels,
// controller, specification, acquisitions). The ids must resolve (check
// first).
nlohmann::json resolved_manifests(const Campaign &campaign, const plugin::Registry &registry);
// The same for the system under test alone (levels, controller,
// specification): what a System is built from.
nlohmann::json system_manifests(const Campaign &campaign, const plugin::Registry &registry);

// A campaign's config override for plugin `id` with the relative values at
// the manifest's "config_paths" keys resolved by campaign_path (a user
// writes paths relative to the campaign).
nlohmann::json with_campaign_paths(const Campaign &campaign, const plugin::Registry &registry, const std::string &id,
                                   const nlohmann::json &overrides);

// The registry a results folder's run used: exactly the manifests recorded
// in its campaign.json (a recorded manifest that is gone is an InputError);
// the default search path for results written before they were recorded.
plugin::Registry results_registry(const std::filesystem::path &results_dir);

}  // namespace mfal::campaign
