#include "render/scene.h"

namespace likeness::render {

Colour defaultColour(Material material) {
    switch (material) {
        case Material::Bone:
            return {0.89f, 0.85f, 0.76f};
        case Material::Skin:
            return {0.87f, 0.66f, 0.56f};
        case Material::Plain:
            return {0.70f, 0.70f, 0.72f};
    }
    return {0.7f, 0.7f, 0.7f};
}

Colour netColour(int level) {
    static const Colour palette[] = {{0.95f, 0.75f, 0.20f},
                                     {0.30f, 0.80f, 0.95f},
                                     {0.90f, 0.35f, 0.85f},
                                     {0.50f, 0.90f, 0.40f},
                                     {0.95f, 0.45f, 0.30f}};
    return palette[static_cast<std::size_t>(level) % std::size(palette)];
}

mesh::AxisBox Scene::bounds() const {
    mesh::AxisBox box;
    for (const SceneMesh& m : meshes)
        if (m.visible && m.mesh)
            for (const Vec3& p : m.mesh->positions) box.extend(p);
    for (const SceneDowel& d : dowels) {
        box.extend(d.base);
        box.extend(d.tip);
    }
    for (const SceneNet& n : nets)
        if (n.visible)
            for (const Vec3& p : n.points) box.extend(p);
    return box;
}

}  // namespace likeness::render
