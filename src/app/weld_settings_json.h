#pragma once
// The session file's "weld" object (docs/file-formats.md): the Poses panel's
// defaults, the seams' own settings and the writers' names and speeds.
#include <nlohmann/json_fwd.hpp>

#include "app/weld_settings.h"

namespace seamline::app {

nlohmann::json weldToJson(const WeldSettings& weld);
// Missing keys keep their defaults (a session of an older Seamline has no
// "weld" at all). Throws Error for a value the engine refuses.
WeldSettings weldFromJson(const nlohmann::json& j);

}  // namespace seamline::app
