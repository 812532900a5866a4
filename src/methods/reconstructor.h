#pragma once
// The H-spline reconstruction of seed 002 as a pure function of the case: the template head is aligned
// to the dowel tips once, extra dowels are generated between the standard ones, every dowel is
// associated with a head parameter, and a cached SurfaceFitter fits the head through the tips with the
// tangent plane at each tip perpendicular to its dowel. A new depth set (a variant) only moves the
// targets, so it refits without any set-up.

#include <map>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "fitting/fit_plan.h"
#include "fitting/fit_result.h"
#include "fitting/surface_fitter.h"
#include "forensic/dowel.h"
#include "forensic/landmark_network.h"
#include "forensic/skull_model.h"
#include "mesh/triangle_mesh.h"
#include "methods/extra_dowels.h"
#include "methods/head_alignment.h"
#include "methods/head_modes.h"
#include "methods/reconstruction_method.h"
#include "methods/statistical_fit.h"
#include "methods/tip_uncertainty.h"
#include "methods/vault_dowels.h"
#include "spline/tessellate.h"

namespace likeness::methods {

// The fit defaults for reconstructions: the scattered route, 0.01 mm and 0.5° at the tips.
fitting::FitOptions defaultFitOptions();

struct ReconstructionOptions {
    AlignmentOptions alignment;
    // Seed 000's interpolated points between the standard dowels. Off by default: on mean-skull-skin they
    // make the face 0.1-0.2 mm worse (the nose 2-3.6 mm worse); on cthead 0.1-0.2 mm better; they help the
    // chin on both (likeness_bench_accuracy, docs/accuracy.md).
    bool extraDowels = false;
    ExtraDowelOptions extra;
    forensic::LandmarkNetworkOptions network;
    // Empty: the default plan for the template's levels (defaultPlan()).
    fitting::FitPlan plan;
    fitting::FitOptions fit = defaultFitOptions();
    spline::TessellationOptions tessellation;
    double extraWeight = 0.5;  // an extra dowel's weight against a standard one's (1)
    // Scalp dowels over the vault (data set 2, coarse levels), which also join the alignment's
    // closest-point stage so the template's braincase is placed on the skull's.
    bool vaultDowels = true;
    VaultDowelOptions vault;
    double vaultWeight = 0.5;
    // Dowel::set -> the data set a standard dowel's constraint belongs to (the plan binds data sets to
    // levels); a set not listed is data set 0. The generated extra dowels are data set 1.
    std::map<std::string, int> dataSetIds;
    // A dowel whose direction turns more than this from the aligned head's normal at its (u,v) is fitted
    // by its tip only (no tangent plane): the plane would fold the face.
    double maxTangentTurnDeg = 60.0;
    // A named dowel whose template landmark lies farther than this from its tip once the head is aligned
    // (an open mouth, an unusual skull) pulls the head point its line meets instead: pulling the
    // landmark's own point that far folds the skin over itself.
    double maxLandmarkDistanceMm = 25.0;
    // The statistical prior: the template's identity modes, fitted with the similarity to every tip before
    // the exact fit (statistical_fit.h), which then fits what remains. Null or empty: no prior (the
    // template alone, aligned). modeCount < 0: every mode the template has.
    std::shared_ptr<const HeadModes> modes;
    int modeCount = -1;
    StatisticalFitOptions statistical;
    TipUncertainty uncertainty;
};

// The default plan for a head of `levels` levels: every level in turn, the coarse ones taking part of
// the displacement; standard dowels at every level, extra dowels (data set 1) at the levels between
// the coarsest and the finest (level 1 alone on a two-level head); vault dowels (data set 2) at the
// two coarsest levels short of the finest. Extra and vault dowels are soft: not iterated to tolerance.
fitting::FitPlan defaultPlan(int levels);

struct Variant {
    std::vector<double> depths;  // per standard dowel, mm
    std::vector<Vec3> tips;      // standard, extra, then vault, skull coordinates
    spline::HierarchicalSurface surface;
    mesh::TriangleMesh mesh;  // tessellated face, (u,v) per vertex
    fitting::FitResult fit;
    std::optional<StatisticalFit> prior;  // the statistical fit the exact fit started from
    double priorMs = 0, fitMs = 0, tessellateMs = 0;
};

class Reconstructor : public ReconstructionMethod {
  public:
    // `standard`: dowels placed on `skull` (SkullModel::placeDowels), in the order `depths` will use.
    // `firstDepths`: the depths the alignment uses (usually the first variant's). Throws Error when the
    // alignment cannot be made (see alignTemplate) or a dowel's (u,v) is outside the domain.
    Reconstructor(const spline::HierarchicalSurface& head, std::map<std::string, Vec2> landmarkUv,
                  const forensic::SkullModel& skull, std::vector<forensic::Dowel> standard,
                  const std::vector<double>& firstDepths, ReconstructionOptions options = {});
    ~Reconstructor() override;

    // Fits the head to the tips for one depth set (one depth per standard dowel, mm).
    Variant reconstruct(const std::vector<double>& depths);

    // ===== ReconstructionMethod: reconstruct() as a MethodFace, and the set-up's figures =====
    Method method() const override { return Method::HSpline; }
    MethodFace face(const std::vector<double>& depths) override;
    // The plan, the extra and vault dowels, dropped tangent planes, re-associated dowels and the alignment.
    Json setupReport() const override;
    std::string setupSummary() const override;
    // {"kind": "modes" | "none", "modes", the prior's weight and the tips' uncertainty rule}.
    Json priorReport() const;
    std::string faceSummary(const MethodFace& face) const override;
    // {"uv": [u, v]}: the head parameter the dowel pulls.
    Json dowelFigures(std::size_t index) const override;

    // A drag's preview: standard dowel `index` takes `placed`'s base and direction, and only its own
    // target and tangent plane follow; the alignment, every (u,v) and the extra and vault dowels stay as
    // they were built (so the next fits cost what a new depth set costs). Not what a new Reconstructor
    // for the moved dowels gives: the studio builds that when the drag ends. Throws Error for an index
    // out of range.
    void previewMove(std::size_t index, const forensic::Dowel& placed);

    const AlignmentResult& alignment() const { return alignment_; }
    const std::vector<forensic::Dowel>& standardDowels() const { return standard_; }
    const std::vector<ExtraDowel>& extraDowels() const { return extras_; }
    const ExtraDowelReport& extraReport() const { return extraReport_; }
    const std::vector<forensic::Dowel>& vaultDowels() const { return vault_; }
    const VaultDowelReport& vaultReport() const { return vaultReport_; }
    // (u,v) per constraint: standard dowels, then extras, then vault dowels.
    const std::vector<Vec2>& parameters() const { return uvs_; }
    const fitting::FitPlan& plan() const { return fitter_->plan(); }
    // The aligned template before fitting (with the prior: the first depth set's model head).
    const spline::HierarchicalSurface& alignedHead() const { return aligned_; }
    // The modes the statistical fit uses (none without the prior).
    int modeCount() const { return modes_.count(); }
    // The tips' uncertainties for a depth set (standard, extra, vault): along each dowel, and across it
    // (a template landmark's, or free), mm.
    std::vector<TipNoise> tipNoise(const std::vector<double>& depths) const;
    // Per face vertex of `v`, the standard deviation of the face along its normal from the prior's
    // posterior with TipUncertainty::unexplainedSdMm added in quadrature (empty without the prior). The first
    // call caches the modes at the tessellation's (u,v).
    std::vector<float> faceSd(const Variant& v);
    double setupMs() const override { return setupMs_; }
    // Dowels fitted without their tangent plane (see maxTangentTurnDeg).
    int droppedTangents() const { return droppedTangents_; }
    // Names of the dowels associated along their line because their landmark was too far (see
    // maxLandmarkDistanceMm).
    const std::vector<std::string>& reassociated() const { return reassociated_; }

  private:
    std::vector<Vec3> tipsFor(const std::vector<double>& depths) const;
    // The statistical fit to `tips`, starting from the last one, and the head it gives, placed.
    StatisticalFit fitPrior(const std::vector<Vec3>& tips, const std::vector<double>& depths,
                            spline::HierarchicalSurface& placed);

    ReconstructionOptions options_;
    std::vector<forensic::Dowel> standard_;
    std::vector<ExtraDowel> extras_;
    ExtraDowelReport extraReport_;
    std::vector<forensic::Dowel> vault_;
    VaultDowelReport vaultReport_;
    AlignmentResult alignment_;
    spline::HierarchicalSurface aligned_;
    std::vector<Vec2> uvs_;
    std::unique_ptr<fitting::SurfaceFitter> fitter_;
    double setupMs_ = 0;
    int droppedTangents_ = 0;
    std::vector<std::string> reassociated_;
    std::vector<bool> tiedAcross_;  // per constraint: pulls a template landmark (or the dowel's own (u,v))
    spline::HierarchicalSurface template_;  // unaligned, for the model heads
    HeadModes modes_;
    ModelPoints model_;
    StatisticalFit lastPrior_, firstPrior_;
    double priorFitMs_ = 0, priorHeadMs_ = 0;  // the last statistical fit's two parts
    std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> vertexBasis_;  // faceSd's cache
};

}  // namespace likeness::methods
