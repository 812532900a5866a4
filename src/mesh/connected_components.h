#pragma once
// Face components: two faces belong together when they share a vertex. Used to drop CT noise,
// loose teeth fragments or scanner debris around a skull.

#include <vector>

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

struct Components {
    std::vector<int> faceComponent;  // #F component id per face; id 0 is the largest component
    std::vector<std::size_t> sizes;  // faces per component, in decreasing order
};

// Labels the faces by component (union-find over shared vertices). O(F α(V)) plus a sort.
Components connectedComponents(const TriangleMesh& mesh);

// Keeps only the faces of the largest component, and the vertices they use.
void keepLargestComponent(TriangleMesh& mesh);

// Keeps the faces of every component with at least `minFaces` faces, and the vertices they use.
void keepComponentsAbove(TriangleMesh& mesh, std::size_t minFaces);

}  // namespace likeness::mesh
