#include <algorithm>
#include <utility>

#include <fictel/config/declared_params.h>
#include <fictel/config/param_loader.h>
#include <fictel/replica/arm_controller.h>
#include <fictel/replica/bimanual_controller.h>
#include <fictel/replica/force_control.h>
#include <fictel/replica/squeeze_control.h>
#include <fictel/replica/tool_wrench_estimator.h>

namespace fictel::config {
namespace {

std::string cell(std::string s) {
  for (std::size_t at = 0; (at = s.find('|', at)) != std::string::npos; at += 2) s.insert(at, "\\");
  return s;
}

}  // namespace

std::vector<params::TableRow> gainParameters(const Config& gains) {
  std::vector<params::TableRow> rows;
  replica::ArmControllerParams arm;
  replica::InteractionSwitches switches;
  replica::ToolWrenchParams wrench;
  replica::ForceControlParams fc;
  listDeclared(gains, "", arm, rows);
  listDeclared(gains, "interaction", switches, rows);
  listDeclared(gains, "wrench_observer", wrench, rows);
  listDeclared(gains, "force_control", fc, rows);
  if (gains.has("bimanual")) {
    replica::BimanualControllerParams bimanual;
    listDeclared(gains, "bimanual", bimanual, rows);
  }
  if (gains.has("squeeze_control")) {
    replica::SqueezeControlParams squeeze;
    listDeclared(gains, "squeeze_control", squeeze, rows);
  }
  return rows;
}

std::string parametersMarkdown(const std::vector<params::TableRow>& rows) {
  // One table per top-level section, in the order the sections first appear.
  std::vector<std::string> sections;
  for (const params::TableRow& r : rows) {
    const std::string top = r.key.substr(0, r.key.find('.'));
    if (std::find(sections.begin(), sections.end(), top) == sections.end()) {
      sections.push_back(top);
    }
  }
  std::string out;
  for (const std::string& section : sections) {
    out += "\n## `" + section + "`\n\n| key | unit | allowed | value | meaning |\n";
    out += "|---|---|---|---|---|\n";
    for (const params::TableRow& r : rows) {
      if (r.key.substr(0, r.key.find('.')) != section) continue;
      out += "| `" + r.key + "` | " + cell(r.unit) + " | " + cell(r.bounds) + " | " +
             cell(r.value) + " | " + cell(r.doc) + " |\n";
    }
  }
  return out;
}

}  // namespace fictel::config
