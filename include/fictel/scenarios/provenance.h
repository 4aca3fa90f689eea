// What a run's summary.json records so that its numbers can be traced back: the build (version,
// git revision) and the inputs (every seed, a hash of the resolved configuration).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>

namespace fictel::scenarios {

/// The project version from CMake's project(VERSION), e.g. "0.1.0".
const char* fictelVersion() noexcept;
/// `git rev-parse --short=12 HEAD` at build time, "-dirty" appended when tracked files had
/// uncommitted changes, "unknown" when built without git or outside a repository.
const char* fictelGitRevision() noexcept;

/// 64-bit FNV-1a of `text`: a stable fingerprint (not a cryptographic one) of a config.
std::uint64_t fnv1a64(std::string_view text) noexcept;

/// {"fictel_version", "git_revision", "seeds": {"<key>": n, ...} (every leaf key named `seed`),
///  "config_fnv1a64": 16 hex digits of fnv1a64(config_text)}. `config_text` is the config.yaml
/// written beside the summary, so `fnv1a64` of that file's bytes matches.
nlohmann::json provenance(const config::Config& config, const std::string& config_text);

}  // namespace fictel::scenarios
