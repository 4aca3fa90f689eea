// The page's two kinds of server message, as JSON text (built on the web server's thread, never
// in the 1 kHz loop):
//  - the scene, once per connection: every visible geom of the MuJoCo model (type, size, colour,
//    its body and its pose in that body; mesh vertices and faces), so the page draws what the
//    simulator simulates (the geometry comes from the MJCF, not from a copy in the page);
//  - a frame, ~30 per second: the bodies' poses and what the console shows of the instant.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include <fictel/console/console_frame.h>

namespace fictel::console {

/// {"type":"scene","bodies":[names],"geoms":[{body,type,size,pos,quat,rgba[,mesh]}],
///  "meshes":[{vertices,faces}],"info":{...}}. Geoms of groups ≥ 3 (MuJoCo hides them by
/// default) and fully transparent ones are left out. `info` is written in as it is.
std::string sceneJson(const mjModel& m, const std::string& info_json);

/// {"type":"frame", ...} of `f` (field names as in ConsoleFrame).
std::string frameJson(const ConsoleFrame& f);

/// Fills f.bodies from the simulator's body poses (at most kMaxConsoleBodies). No allocation.
void copyBodyPoses(const mjModel& m, const mjData& d, ConsoleFrame& f);

}  // namespace fictel::console
