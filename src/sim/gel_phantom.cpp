#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fictel/math/param_check.h>
#include <fictel/sim/gel_phantom.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim {
namespace {

constexpr int kNewtonIterations = 30;
// Past this share of the block's thickness the probe would bottom out on the table: the force
// grows on at this stiffness instead of the columns' asymptote (keeps the solve finite).
constexpr double kMaxSquash = 0.95;
constexpr double kTableStiffness = 1e5;  // [N/m]

}  // namespace

std::string GelPhantomParams::validate(const std::string& prefix) const {
  if (layers.empty() || layers.size() > kMaxLayers) {
    return prefix + ".layers must hold 1 to " + std::to_string(kMaxLayers) + " layers";
  }
  if (inclusions.size() > kMaxInclusions) {
    return prefix + ".inclusions holds at most " + std::to_string(kMaxInclusions);
  }
  if (!top_center_W.allFinite()) return prefix + ".top_center must be finite";
  if (auto err = params::checkFields(prefix, {{"half_x_m", half_x_m, true},
                                              {"half_y_m", half_y_m, true},
                                              {"probe_length_m", probe_length_m, true},
                                              {"probe_width_m", probe_width_m, true},
                                              {"probe_mass_kg", probe_mass_kg, false},
                                              {"probe_com_height_m", probe_com_height_m, false},
                                              {"spread_m", spread_m, false},
                                              {"friction", friction, false},
                                              {"slip_speed_m_s", slip_speed_m_s, true}});
      !err.empty()) {
    return err;
  }
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const std::string p = prefix + ".layers[" + std::to_string(i) + "]";
    if (auto err = params::checkFields(p, {{"thickness_m", layers[i].thickness_m, true},
                                           {"youngs_pa", layers[i].youngs_pa, true},
                                           {"viscosity_pa_s", layers[i].viscosity_pa_s, false}});
        !err.empty()) {
      return err;
    }
  }
  for (std::size_t j = 0; j < inclusions.size(); ++j) {
    const std::string p = prefix + ".inclusions[" + std::to_string(j) + "]";
    if (!inclusions[j].center_W.allFinite()) return p + ".center must be finite";
    if (auto err = params::checkFields(p, {{"radius_m", inclusions[j].radius_m, true},
                                           {"youngs_pa", inclusions[j].youngs_pa, true}});
        !err.empty()) {
      return err;
    }
  }
  return {};
}

GelPhantom::GelPhantom(ArmPlant& plant, GelPhantomParams params, const std::string& prefix)
    : params_(std::move(params)) {
  if (std::string err = params_.validate(prefix); !err.empty()) throw SimError(err);
  tool_site_ = plant.siteId(params_.tool_site);
  if (tool_site_ < 0) {
    throw SimError(prefix + ".tool_site: no site '" + params_.tool_site + "'");
  }
  const double s = params_.spread_m;
  area_ = (params_.probe_length_m + s) * (params_.probe_width_m + s);
  for (const PhantomLayer& l : params_.layers) thickness_ += l.thickness_m;
}

double GelPhantom::layerModulus(std::size_t i, double x, double y) const {
  const PhantomLayer& layer = params_.layers[i];
  // The layer spans [top − Σ_{<i} h, top − Σ_{≤i} h] in z.
  double z_top = params_.top_center_W.z();
  for (std::size_t k = 0; k < i; ++k) z_top -= params_.layers[k].thickness_m;
  const double z_bottom = z_top - layer.thickness_m;
  double e = layer.youngs_pa;
  for (const PhantomInclusion& inc : params_.inclusions) {
    if (inc.center_W.z() > z_top || inc.center_W.z() <= z_bottom) continue;
    const double rho2 = (Vec2(x, y) - inc.center_W.head<2>()).squaredNorm();
    const double reach = inc.radius_m + 0.5 * params_.spread_m;
    const double fill = std::min(1.0, 2.0 * inc.radius_m / layer.thickness_m);
    e += (inc.youngs_pa - layer.youngs_pa) * fill * std::exp(-rho2 / (reach * reach));
  }
  return e;
}

GelPhantom::LayerArray GelPhantom::columnStiffness(double x, double y) const {
  LayerArray k{};
  for (std::size_t i = 0; i < params_.layers.size(); ++i) {
    k[i] = layerModulus(i, x, y) * area_ / params_.layers[i].thickness_m;
  }
  return k;
}

double GelPhantom::compression(double force, const LayerArray& k, double* slope,
                               LayerArray* parts) const {
  double total = 0.0, d_total = 0.0;
  for (std::size_t i = 0; i < params_.layers.size(); ++i) {
    const double h = params_.layers[i].thickness_m;
    const double denom = k[i] + force / h;
    const double di = force / denom;  // F = k δ/(1 − δ/h) solved for δ
    total += di;
    d_total += k[i] / (denom * denom);
    if (parts != nullptr) (*parts)[i] = di;
  }
  if (slope != nullptr) *slope = d_total;
  return total;
}

double GelPhantom::solve(double indentation, const LayerArray& k, LayerArray* parts) const {
  if (!(indentation > 0.0)) return 0.0;
  const double limit = kMaxSquash * thickness_;
  const double depth = std::min(indentation, limit);
  // Σ δ_i(F) is increasing and concave in F: Newton from below converges monotonically.
  double f = 0.0;
  for (int it = 0; it < kNewtonIterations; ++it) {
    double slope = 0.0;
    const double g = compression(f, k, &slope, nullptr) - depth;
    if (std::abs(g) < 1e-12 || !(slope > 0.0)) break;
    f = std::max(0.0, f - g / slope);
  }
  if (parts != nullptr) compression(f, k, nullptr, parts);
  return f + (indentation > limit ? kTableStiffness * (indentation - limit) : 0.0);
}

double GelPhantom::normalForce(double indentation, double x, double y) const {
  return solve(indentation, columnStiffness(x, y), nullptr);
}

void GelPhantom::apply(ArmPlant& plant) {
  const mjModel& m = plant.model();
  const mjData& d = plant.data();
  const Vec3 p = Eigen::Map<const Vec3>(d.site_xpos + 3 * tool_site_);
  mjtNum vel[6];
  mj_objectVelocity(&m, &d, mjOBJ_SITE, tool_site_, vel, 0);
  const Vec3 v = Eigen::Map<const Vec3>(vel + 3);
  const GelPhantomParams& q = params_;
  const Vec3 rel = p - q.top_center_W;
  const double depth = -rel.z();
  contact_ = {};
  contact_.probe_W = p;
  force_.setZero();
  if (depth > 0.0 && std::abs(rel.x()) <= q.half_x_m && std::abs(rel.y()) <= q.half_y_m) {
    double f = solve(depth, columnStiffness(p.x(), p.y()), &contact_.layer_compression_m);
    // Kelvin–Voigt dampers in series: c = 1 / Σ (h_i / (η_i A)), on the indentation rate.
    double inv_c = 0.0;
    for (const PhantomLayer& l : q.layers) {
      inv_c += l.viscosity_pa_s > 0.0 ? l.thickness_m / (l.viscosity_pa_s * area_) : 1e300;
    }
    f = std::max(0.0, f + (-v.z()) / inv_c);
    const Vec2 v_t = v.head<2>();
    const double speed = v_t.norm();
    Vec2 f_t = Vec2::Zero();
    if (speed > 1e-12) f_t = -q.friction * f * std::tanh(speed / q.slip_speed_m_s) * v_t / speed;
    force_ = Vec3(f_t.x(), f_t.y(), f);
    contact_.in_contact = f > 0.0;
    contact_.indentation_m = depth;
    contact_.normal_force_n = f;
  }
  // The probe's weight at its centre of mass (taken above the face), and the gel's force.
  const Vec3 weight = q.probe_mass_kg * Eigen::Map<const Vec3>(m.opt.gravity);
  Vec6 w = Vec6::Zero();
  w.head<3>() = force_ + weight;
  w.tail<3>() = Vec3(0.0, 0.0, q.probe_com_height_m).cross(weight);
  plant.setExternalWrench(tool_site_, w);
}

}  // namespace fictel::sim
