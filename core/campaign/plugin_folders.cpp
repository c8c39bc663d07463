#include "campaign/plugin_folders.hpp"

#include "common/errors.hpp"
#include "config/json_file.hpp"

namespace mfal::campaign {

plugin::Registry campaign_registry(const std::vector<Campaign> &campaigns) {
  std::vector<std::filesystem::path> path = plugin::Registry::default_search_path();
  for (const auto &c : campaigns)
    for (const auto &folder : c.plugin_folders) {
      if (!std::filesystem::is_directory(folder))
        throw InputError(c.file.string() + ": /plugins: " + folder.string() + " is not a folder");
      path.push_back(folder);
    }
  return plugin::Registry(path);
}

nlohmann::json system_manifests(const Campaign &c, const plugin::Registry &registry) {
  nlohmann::json out = nlohmann::json::object();
  auto record = [&](const std::string &id) { out[id] = registry.find(id).path.string(); };
  for (const auto &level : c.levels) record(level.simulator);
  if (c.controller) record(c.controller->id);
  record(c.specification.id);
  return out;
}

nlohmann::json resolved_manifests(const Campaign &c, const plugin::Registry &registry) {
  nlohmann::json out = system_manifests(c, registry);
  for (const auto &m : c.methods)
    if (m.kind != MethodKind::random) out[m.acquisition] = registry.find(m.acquisition).path.string();
  return out;
}

nlohmann::json with_campaign_paths(const Campaign &c, const plugin::Registry &registry, const std::string &id,
                                   const nlohmann::json &overrides) {
  if (!overrides.is_object()) return overrides;
  nlohmann::json out = overrides;
  for (const auto &key : registry.find(id).config_paths) {
    const auto it = out.find(key);
    if (it == out.end() || !it->is_string()) continue;  // the plugin reports a wrong type
    const std::filesystem::path path = it->get<std::string>();
    if (path.is_relative()) *it = campaign_path(c, path).string();
  }
  return out;
}

plugin::Registry results_registry(const std::filesystem::path &results_dir) {
  const auto where = results_dir / "campaign.json";
  const nlohmann::json doc = config::load_json_file(where);
  if (!doc.contains("manifests")) return plugin::Registry(plugin::Registry::default_search_path());
  plugin::Registry registry;
  for (const auto &[id, path] : doc.at("manifests").items()) {
    if (!path.is_string()) throw InputError(where.string() + ": /manifests/" + id + ": expected a path");
    if (!std::filesystem::exists(path.get<std::string>()))
      throw InputError(where.string() + ": /manifests/" + id + ": the manifest the run used, " +
                       path.get<std::string>() + ", is gone");
    registry.add_manifest(path.get<std::string>());
  }
  return registry;
}

}  // namespace mfal::campaign
