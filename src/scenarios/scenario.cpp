#include <array>
#include <filesystem>
#include <fstream>

#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {

namespace {
constexpr std::array kScenarios{
    ScenarioInfo{"reach",
                 "one arm tracks a scripted Cartesian trajectory, is pushed with 30 N, returns",
                 &runReach},
    ScenarioInfo{"free-space",
                 "bilateral teleoperation in free space through a delayed, lossy link",
                 &runFreeSpace},
    ScenarioInfo{"contact",
                 "bilateral teleoperation: press a stiff surface and a soft block, feel h_e",
                 &runContact},
    ScenarioInfo{"contact-hold",
                 "bilateral teleoperation: hold the tool 10 s on a stiff table, 10 s in a soft "
                 "block, under delay",
                 &runContactHold},
};
}  // namespace

std::span<const ScenarioInfo> registeredScenarios() {
  return kScenarios;
}

const ScenarioInfo* findScenario(const std::string& name) {
  for (const ScenarioInfo& s : kScenarios) {
    if (name == s.name) return &s;
  }
  return nullptr;
}

config::Config loadScenarioConfig(const std::string& name,
                                  const std::vector<std::string>& overrides,
                                  const std::vector<std::string>& config_files) {
  const std::filesystem::path root(FICTEL_SOURCE_DIR);
  config::Config c = config::Config::loadFile((root / "configs" / "gains.yaml").string());
  c.merge(config::Config::loadFile((root / "configs" / "scenarios" / (name + ".yaml")).string()));
  for (const std::string& f : config_files) c.overlay(config::Config::loadFile(f));
  for (const std::string& o : overrides) c.setAssignment(o);
  return c;
}

nlohmann::json runScenario(const std::string& name, const std::vector<std::string>& overrides,
                           const ScenarioContext& ctx,
                           const std::vector<std::string>& config_files) {
  const ScenarioInfo* info = findScenario(name);
  if (!info) throw config::ConfigError("unknown scenario '" + name + "'");
  const config::Config c = loadScenarioConfig(name, overrides, config_files);
  std::filesystem::create_directories(ctx.out_dir);
  std::ofstream(std::filesystem::path(ctx.out_dir) / "config.yaml") << c.dump();
  nlohmann::json summary = info->run(c, ctx);
  summary["scenario"] = name;
  std::ofstream(std::filesystem::path(ctx.out_dir) / "summary.json") << summary.dump(2) << "\n";
  return summary;
}

}  // namespace fictel::scenarios
