#include <fictel/scenarios/teleop_log_row.h>

namespace fictel::scenarios {

std::vector<std::string> TeleopLogRow::columns() {
  std::vector<std::string> names;
  TeleopLogRow{}.visit([&](const char* stem, int index, double) {
    names.push_back(index == 0 ? std::string(stem) : stem + std::to_string(index));
  });
  return names;
}

bool TeleopLogRow::writeTo(sim::Recorder& rec) const {
  rec.beginRow();
  visit([&](const char*, int, double v) { rec.push(v); });
  return rec.endRow();
}

}  // namespace fictel::scenarios
