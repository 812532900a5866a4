#pragma once
// A linear model of head shape on the template's H-spline: the identity modes of a morphable head model
// (the ICT Face Model's), each carried onto the template as a world-space displacement of every unknown
// of every level, for one standard deviation of that mode.
//
// A head of the model is modelHead(template, modes, w): level 0's unknowns move by sum_k w_k X0_k, and
// every finer level's active control points take the template's world offset plus sum_k w_k Xl_k,
// re-expressed in the frames the coarser levels now give. Because the world offsets, not the local
// ones, are what the weights add to, the surface is exactly linear in w:
//   S(u, v; w) = S_template(u, v) + basisAt(u, v) w,
// with basisAt the sum over levels of the unknowns' B-spline weights at (u, v) times their modes.
//
// The modes are made by projectModes from the mesh the template was fitted to: each mode's vertex
// displacements are interpolated at the fit's samples (the same rays, faces and barycentrics for every
// mode, hence the same parameterisation) and fitted level by level with the template fit's own
// least-squares systems (head_level_system.h).
//
// File: "<template>.modes.f32", float32 little-endian, [mode][unknown][xyz], unknowns level by level in
// the template's dof order; the template JSON's "modes" object names it and gives the counts.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/types.h"
#include "mesh/triangle_mesh.h"
#include "methods/head_mesh_fit.h"
#include "spline/hierarchical_surface.h"

namespace likeness::methods {

class HeadModes {
  public:
    HeadModes() = default;
    // `dofs`: unknowns per level; `basis`: (3 * sum(dofs)) x modes, row 3 * (first dof of the level + dof) + axis.
    HeadModes(std::vector<int> dofs, Eigen::MatrixXd basis);

    int count() const { return static_cast<int>(basis_.cols()); }
    bool empty() const { return basis_.cols() == 0; }
    const std::vector<int>& dofs() const { return dofs_; }
    const Eigen::MatrixXd& basis() const { return basis_; }
    // The first `count` modes (all when count < 0 or beyond).
    HeadModes truncated(int count) const;
    // Throws Error naming `context` unless the per-level unknowns are the surface's.
    void checkMatches(const spline::HierarchicalSurface& surface, const std::string& context) const;

    // The 3 x count() displacement of the surface point at (u, v) per unit weight of each mode.
    Eigen::Matrix<double, 3, Eigen::Dynamic> basisAt(const spline::HierarchicalSurface& surface, double u,
                                                      double v) const;

  private:
    std::vector<int> dofs_;
    std::vector<int> first_;  // first unknown of each level
    Eigen::MatrixXd basis_;
};

// The head of the model with weights `w` (w.size() <= modes.count(): the first modes; the rest zero).
spline::HierarchicalSurface modelHead(const spline::HierarchicalSurface& head, const HeadModes& modes,
                                      const Eigen::VectorXd& w);

struct ModeProjectionOptions {
    double smoothness = HeadMeshFitOptions{}.smoothness;
    double damping = HeadMeshFitOptions{}.damping;
    int passes = 5;  // sweeps over the levels (the template fit's: one, then one per re-parameterisation)
};

// `vertexModes[k][i]`: mode k's displacement of vertex i of `mesh`, in the template frame, mm.
HeadModes projectModes(const spline::HierarchicalSurface& head, const mesh::TriangleMesh& mesh,
                       const std::vector<HeadMeshSample>& samples, const std::vector<std::vector<Vec3>>& vertexModes,
                       const ModeProjectionOptions& options = {});

// Reads `count` modes (all when count < 0) of a file of [mode][vertex][xyz] float32 displacements for
// `vertices` vertices (the ICT model's identity-modes.f32). Throws Error naming the file when it is not a
// whole number of modes or holds fewer than asked.
std::vector<std::vector<Vec3>> readVertexModes(const std::string& path, int vertices, int count = -1);

// The binary file of the template's modes (see above); read checks the size against `dofs` and `count`.
void writeModes(const std::string& path, const HeadModes& modes);
HeadModes readModes(const std::string& path, const std::vector<int>& dofs, int count);

}  // namespace likeness::methods
