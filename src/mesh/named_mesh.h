#pragma once
// A mesh with the name it carries in a scene file (a glTF node name such as "skull").

#include <string>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

struct NamedMesh {
    std::string name;   // node name; unique names keep a scene readable in other tools
    TriangleMesh mesh;  // positions in mm, in scene coordinates
};

}  // namespace likeness::mesh
