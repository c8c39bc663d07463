#include "plugin/manifest.hpp"

#include "common/errors.hpp"
#include "config/json_file.hpp"
#include "config/schemas.hpp"

namespace mfal::plugin {

Manifest load_manifest(const std::filesystem::path &file) {
  Manifest m;
  m.path = std::filesystem::absolute(file).lexically_normal();
  m.dir = m.path.parent_path();
  const nlohmann::json j = config::load_json_file(m.path);
  config::schema("plugin-manifest").check(j, m.path.string());  // the schema holds every rule

  m.id = j.at("id").get<std::string>();
  m.kind = j.at("kind").get<std::string>();
  m.plugin_id = j.value("plugin", m.id);
  m.description = j.at("description").get<std::string>();
  m.library = (m.dir / j.at("library").get<std::string>()).lexically_normal();
  m.abi_major = j.at("abi").at("major").get<uint32_t>();
  m.abi_minor = j.at("abi").at("minor").get<uint32_t>();
  if (auto c = j.find("config"); c != j.end()) m.config = *c;
  if (auto f = j.find("fidelity"); f != j.end()) m.fidelity = static_cast<int>(f->get<double>());
  if (auto c = j.find("cost"); c != j.end()) m.cost = c->get<double>();
  if (auto p = j.find("config_paths"); p != j.end()) m.config_paths = p->get<std::vector<std::string>>();
  m.fork_safe = j.value("fork_safe", true);
  return m;
}

}  // namespace mfal::plugin
