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
  v = checked(key, c_.number(key), info);
}

void ParamLoader::operator()(JointVec& v, const params::Info& info) {
  const std::string key = paths_.path(info.key);
  const JointVec read = c_.joints(key);
  for (int i = 0; i < kArmDof; ++i) checked(key + "[" + std::to_string(i) + "]", read[i], info);
  v = read;
}

void ParamLoader::operator()(Vec3& v, const params::Info& info) {
  const std::string key = paths_.path(info.key);
  const Vec3 read = c_.vec3(key);
  for (int i = 0; i < 3; ++i) checked(key + "[" + std::to_string(i) + "]", read[i], info);
  v = read;
}

void ParamLoader::operator()(bool& v, const params::Info& info) {
  v = c_.flag(paths_.path(info.key));
}

void ParamLoader::operator()(std::string& v, const params::Info& info) {
  const std::string key = paths_.path(info.key);
  std::string read = c_.text(key);
  if (read.empty()) throw ConfigError("config field '" + key + "' must not be empty");
  v = std::move(read);
}

}  // namespace fictel::config
