#pragma once
// One level's linear least-squares system of the head-mesh fit (the objective is in head_mesh_fit.h):
// the data rows of the samples the level's unknowns reach, the membrane rows, and the factorised
// normal matrix. Built once per level and solved for any number of right-hand sides: the template's
// own fit solves three columns (x, y, z), the identity modes three per mode.

#include <memory>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/types.h"
#include "spline/hierarchical_surface.h"

namespace likeness::methods {

struct HeadLevelSystem {
    using Sparse = Eigen::SparseMatrix<double>;

    int level = 0;
    int unknowns = 0;
    std::vector<int> sampleOfRow;  // the sample each data row belongs to
    Sparse data;                   // rows x unknowns: world displacement of an unknown -> the sample's point
    Sparse membrane;               // the displacement field's scaled partials at the quadrature points
    double dataScale = 0.0;        // 1 / rows
    double membraneScale = 0.0;    // smoothness / quadrature points
    std::shared_ptr<Eigen::SimplicialLDLT<Sparse>> normal;

    bool empty() const { return unknowns == 0 || sampleOfRow.empty(); }

    // The increments d (unknowns x columns) minimising
    //   dataScale |data d - residual|² + membraneScale |membrane (current + d)|² + damping |d|²,
    // `residual` one row per data row; `current` the level's present contribution per unknown (null at
    // level 0, whose membrane acts on the increment alone).
    Eigen::MatrixXd solve(const Eigen::MatrixXd& residual, const Eigen::MatrixXd* current) const;
};

// Throws Error when the normal matrix cannot be factorised.
HeadLevelSystem headLevelSystem(const spline::HierarchicalSurface& surface, int level, const std::vector<Vec2>& uv,
                                double smoothness, double damping);

}  // namespace likeness::methods
