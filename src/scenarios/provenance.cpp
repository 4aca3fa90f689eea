#include <cstdio>

#include <fictel/scenarios/provenance.h>

namespace fictel::scenarios {

std::uint64_t fnv1a64(std::string_view text) noexcept {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  for (const char ch : text) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;  // FNV-1a 64 prime
  }
  return h;
}

nlohmann::json provenance(const config::Config& config, const std::string& config_text) {
  nlohmann::json seeds = nlohmann::json::object();
  for (const std::string& key : config.leafKeys()) {
    const auto dot = key.rfind('.');
    if (key.substr(dot == std::string::npos ? 0 : dot + 1) == "seed") {
      seeds[key] = config.integer(key);
    }
  }
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(fnv1a64(config_text)));
  return {{"fictel_version", fictelVersion()},
          {"git_revision", fictelGitRevision()},
          {"seeds", seeds},
          {"config_fnv1a64", hash}};
}

}  // namespace fictel::scenarios
