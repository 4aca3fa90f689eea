#include <cstdio>

#include <fictel/config/param_loader.h>

namespace fictel::config {

double ParamLoader::checked(const std::string& key, double v, const params::Info& info) const {
  if (info.bounds.contains(v)) return v;
  char got[48];
  std::snprintf(got, sizeof got, " (got %g)", v);
  const std::string unit = *info.unit ? std::string(" [") + info.unit + "]" : std::string();
  throw ConfigError("config field '" + key + "' must be " + info.bounds.describe() + unit + got);
}

void ParamLoader::operator()(double& v, const params::Info& info) {
  const std::string key = paths_.path(info.key);
  if (skip(key, info)) return;
  v = checked(key, c_.number(key), info);
}

void ParamLoader::operator()(JointVec& v, const params::Info& info) {
  const std::string key = paths_.path(info.key);
  if (skip(key, info)) return;
  const JointVec read = c_.joints(key);
  for (int i = 0; i < kArmDof; ++i) checked(key + "[" + std::to_string(i) + "]", read[i], info);
  v = read;
}

void ParamLoader::operator()(Vec3& v, const params::Info& info) {
  const std::string key = paths_.path(info.key);
  if (skip(key, info)) return;
  const Vec3 read = c_.vec3(key);
  for (int i = 0; i < 3; ++i) checked(key + "[" + std::to_string(i) + "]", read[i], info);
  v = read;
}

void ParamLoader::operator()(bool& v, const params::Info& info) {
  const std::string key = paths_.path(info.key);
  if (skip(key, info)) return;
  v = c_.flag(key);
}

void ParamLoader::operator()(std::string& v, const params::Info& info) {
  const std::string key = paths_.path(info.key);
  if (skip(key, info)) return;
  std::string read = c_.text(key);
  if (read.empty()) throw ConfigError("config field '" + key + "' must not be empty");
  v = std::move(read);
}

void ParamLoader::operator()(std::uint64_t& v, const params::Info& info) {
  const std::string key = paths_.path(info.key);
  if (skip(key, info)) return;
  const int read = c_.integer(key);
  checked(key, static_cast<double>(read), info);
  v = static_cast<std::uint64_t>(read);
}

}  // namespace fictel::config
