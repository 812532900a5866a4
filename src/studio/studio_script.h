#pragma once
// Scripted studio sessions, for tests and CI: a JSON list of the edits an artist makes, applied through
// the same commands as the panels, with renders and saves in between. The file:
//   {"format": "likeness-studio-script/1", "commands": [
//     {"op": "clear_dowels"}, {"op": "place_from_case", "file": "dowels.json"},
//     {"op": "place", "name": "nasion", "point": [x,y,z]}, {"op": "place_automatically", "frankfurt_tilt"?: deg},
//     {"op": "method", "name": "hspline"|"template-free"|"cylinder"}, {"op": "cylinder_outline", "points":
//     [[x,y,z], ...]}, {"op": "step", "to": 3}, {"op": "fit"},
//     {"op": "sculpt", "level": -1, "at": "nose-tip" | [x,y,z], "delta": [x,y,z] | "offset_mm": 3, "radius": 0},
//     {"op": "variant", "name": "obese"}, {"op": "undo"}, {"op": "redo"},
//     {"op": "export", "mesh"?, "report"?, "turntable"?, "sheet"?},
//     {"op": "growth", "mesh"?, "scale"?, "landmarks"?, "weights"?, "from"?, "to"?},
//     {"op": "auto_weights", "radius", "falloff"?, "linear_precision"?, "expansion_share"?},
//     {"op": "age", "to", "from"?}, {"op": "paint", "landmark", "layer"?, "at"?: [x,y,z], "radius"?, "strength"?,
//      "mode"?}, {"op": "growth_view", "colouring"?: "bone"|"layer"|"influence", "landmark"?, "layer"?, "tool"?,
//      "overlay"?, "vectors"?, "interpenetration"?}, {"op": "move_landmark", "name", "offset": [x,y,z], "age"?},
//     {"op": "check_interpenetration"}, {"op": "use_grown_skull"},
//     {"op": "render", "path": "out.png", "view"?: "front", "step"?: N | "growth"}, {"op": "save", "path":
//     "p.likeness.json"}]}
// Relative paths are taken from the script's folder. Level -1 is the finest; "offset_mm" moves along the
// skull's front direction. The growth ops drive the Growth workspace (growth_commands.h); "paint" dabs at the
// landmark's vertex unless "at" is given.

#include <string>

#include "core/json_file.h"
#include "studio/headless_render.h"

namespace likeness::studio {

struct ScriptOptions {
    int width = 1280, height = 800;  // renders
    bool verbose = true;             // one line per command on stdout
};

// Runs the script at `path` on the app. Throws Error naming the file and the command ("<file>: commands[3]
// (sculpt): ...") when a command fails; what ran before stays applied.
void runScript(StudioWindow& window, StudioApp& app, const std::string& path, const ScriptOptions& options = {});

// The nose tip on the active face: its most anterior vertex between the tips of the end-of-nasals and
// mid-philtrum dowels, near the midline. Throws Error when those dowels are missing.
Vec3 noseTip(const document::Document& document);

}  // namespace likeness::studio
