#include "methods/reconstructor.h"

#include <cmath>

#include "core/error.h"
#include "core/printf_string.h"
#include "core/stopwatch.h"
#include "methods/dowel_association.h"
#include "spline/closest_parameter.h"

namespace likeness::methods {

fitting::FitOptions defaultFitOptions() {
    fitting::FitOptions o;
    // Seed 002's multi-level scattered-data fit (eq. 6–8, 10–11): each control point moves by a weighted
    // average of what the dowels near it ask, so crowded dowels and the rim of the dowel cloud cannot
    // drive control points wild, which a least-squares step at a coarse level does.
    o.route = fitting::FitRoute::Scattered;
    return o;
}

fitting::FitPlan defaultPlan(int levels) {
    fitting::FitPlan plan;
    for (int level = 0; level < levels; ++level) {
        const double df = level == levels - 1 ? 1.0 : level == 0 ? 0.5 : 0.8;
        plan.steps.push_back({level, df});
    }
    // Extra dowels shape the levels between the coarsest and the finest; the finest level then meets
    // the standard dowels exactly (more extras than its unknowns would make it a compromise).
    std::vector<int> middle;
    for (int level = 1; level < std::max(levels - 1, 2); ++level) middle.push_back(level);
    plan.dataSetLevels[1] = middle;
    plan.softDataSets.insert(1);
    // Vault dowels hold the braincase at the coarse levels; the fine levels shape the face.
    std::vector<int> coarse;
    for (int level = 0; level < std::min(2, std::max(levels - 1, 1)); ++level) coarse.push_back(level);
    plan.dataSetLevels[2] = coarse;
    plan.softDataSets.insert(2);
    return plan;
}

Reconstructor::Reconstructor(const spline::HierarchicalSurface& head, std::map<std::string, Vec2> landmarkUv,
                             const forensic::SkullModel& skull, std::vector<forensic::Dowel> standard,
                             const std::vector<double>& firstDepths, ReconstructionOptions options)
    : options_(std::move(options)), standard_(std::move(standard)), template_(head) {
    Stopwatch clock;
    if (options_.modes && options_.modeCount != 0) {
        options_.modes->checkMatches(head, "statistical prior");
        modes_ = options_.modes->truncated(options_.modeCount);
    }
    if (firstDepths.size() != standard_.size())
        throw Error("the depth set has " + std::to_string(firstDepths.size()) + " depths for " +
                    std::to_string(standard_.size()) + " dowels");
    const std::vector<Vec3> tips0 = tipsFor(firstDepths);
    std::vector<std::string> names;
    for (const forensic::Dowel& d : standard_) names.push_back(d.name);
    alignment_ = alignTemplate(head, landmarkUv, tips0, names, options_.alignment);
    const auto place = [&] {
        aligned_ = head;
        const Vec3& s = alignment_.transform.scale;
        aligned_.transform(alignment_.transform.linear(), alignment_.transform.translation,
                           std::cbrt(s.x() * s.y() * s.z()));
    };
    place();

    if (options_.extraDowels) {
        std::vector<Vec3> local;
        for (const forensic::Dowel& d : standard_) local.push_back(inverseApply(alignment_.transform, d.position));
        const auto network = forensic::landmarkNetwork(local, options_.network);
        extras_ = generateExtraDowels(skull, standard_, network, options_.extra, &extraReport_);
    }

    if (options_.vaultDowels) {
        std::vector<Vec2> knownUv;
        for (const forensic::Dowel& d : standard_) {
            const auto it = d.name.empty() ? landmarkUv.end() : landmarkUv.find(d.name);
            if (d.uv)
                knownUv.push_back(*d.uv);
            else if (it != landmarkUv.end())
                knownUv.push_back(it->second);
        }
        if (!knownUv.empty()) {
            const double fromV = vaultStartV(knownUv);
            const std::vector<Vec3> avoid = tipsFor(firstDepths);  // standard and extra (vault_ still empty)
            vault_ = generateVaultDowels(skull, aligned_, fromV, avoid, options_.vault, &vaultReport_);
            if (!vault_.empty()) {
                // Align again with the vault at scalp depth as closest-point pairs, then cast the vault
                // dowels afresh from the head in its new place.
                std::vector<Vec3> tips = tips0;
                std::vector<std::string> allNames = names;
                for (const forensic::Dowel& d : vault_) {
                    tips.push_back(d.position + options_.vault.scalpMm * d.direction);
                    allNames.emplace_back();
                }
                alignment_ = alignTemplate(head, landmarkUv, tips, allNames, options_.alignment);
                place();
                vault_ = generateVaultDowels(skull, aligned_, fromV, avoid, options_.vault, &vaultReport_);
            }
        }
    }

    // Parameters: a named dowel the template knows uses its landmark's (u,v); a dowel with its own (u,v)
    // keeps it; every other one is associated along its line.
    const std::size_t total = standard_.size() + extras_.size() + vault_.size();
    uvs_.assign(total, Vec2::Zero());
    tiedAcross_.assign(total, false);
    std::vector<std::size_t> toAssociate;
    for (std::size_t i = 0; i < standard_.size(); ++i) {
        const forensic::Dowel& d = standard_[i];
        const auto it = d.name.empty() ? landmarkUv.end() : landmarkUv.find(d.name);
        if (d.uv) {
            uvs_[i] = *d.uv;
            tiedAcross_[i] = true;
        } else if (it != landmarkUv.end() &&
                   (aligned_.evaluate(it->second.x(), it->second.y()).position - tips0[i]).norm() <=
                       options_.maxLandmarkDistanceMm) {
            uvs_[i] = it->second;
            tiedAcross_[i] = true;
        } else {
            if (it != landmarkUv.end()) reassociated_.push_back(d.name);
            toAssociate.push_back(i);
        }
    }
    for (std::size_t k = 0; k < extras_.size(); ++k) toAssociate.push_back(standard_.size() + k);
    for (std::size_t k = 0; k < vault_.size(); ++k) uvs_[standard_.size() + extras_.size() + k] = *vault_[k].uv;
    const std::vector<Vec3> tipsAll = tipsFor(firstDepths);  // standard, extra, vault
    if (!toAssociate.empty()) {
        spline::TessellationOptions tess;
        tess.samplesU = tess.samplesV = 128;
        tess.normals = false;
        const mesh::TriangleMesh mesh = spline::tessellate(aligned_, tess);
        std::vector<Vec3> tips, directions;
        for (std::size_t i : toAssociate) {
            tips.push_back(tipsAll[i]);
            directions.push_back(i < standard_.size() ? standard_[i].direction
                                                      : extras_[i - standard_.size()].dowel.direction);
        }
        const std::vector<Vec2> found = associateDowels(mesh, tips, directions);
        for (std::size_t k = 0; k < toAssociate.size(); ++k) uvs_[toAssociate[k]] = found[k];
    }
    for (std::size_t i = 0; i < total; ++i)
        if (!(uvs_[i].y() >= 0 && uvs_[i].y() <= 1 && std::isfinite(uvs_[i].x())))
            throw Error("dowel " + std::to_string(i) + ": head parameter (" + std::to_string(uvs_[i].x()) + ", " +
                        std::to_string(uvs_[i].y()) + ") is outside the head");

    if (!modes_.empty()) {
        for (Vec2 uv : uvs_) {
            uv.x() -= std::floor(uv.x());
            model_.mean.push_back(template_.evaluate(uv.x(), uv.y()).position);
            model_.basis.push_back(modes_.basisAt(template_, uv.x(), uv.y()));
        }
        lastPrior_.transform = alignment_.transform;
        lastPrior_ = fitPrior(tipsAll, firstDepths, aligned_);
        firstPrior_ = lastPrior_;
        // The statistical fit has placed the head's skin beside each tip, across it within the template
        // landmark's uncertainty; the exact fit pulls the head's point nearest the tip (found from the
        // landmark's own (u,v), so it stays on that part of the face), so it corrects along the dowels and
        // does not drag a misplaced landmark across the skin.
        // Two tips whose nearest points crowd together, closer than 80 % of the tips' own distance (a fold such
        // as the lower lip over the chin-lip fold, where the skin turns away from both), keep their own (u,v):
        // pulling one stretch of skin two ways folds it.
        const spline::ClosestParameterFinder finder(aligned_);
        const std::vector<Vec2> own = uvs_;
        for (std::size_t i = 0; i < total; ++i) {
            Vec2 start = uvs_[i];
            start.x() -= std::floor(start.x());
            uvs_[i] = finder.polish(tipsAll[i], start).uv;
        }
        std::vector<Vec3> at(total);
        for (std::size_t i = 0; i < total; ++i) at[i] = aligned_.evaluate(uvs_[i].x(), uvs_[i].y()).position;
        std::vector<bool> crowded(total, false);
        for (std::size_t i = 0; i < total; ++i)
            for (std::size_t j = i + 1; j < total; ++j)
                if ((at[i] - at[j]).norm() < 0.8 * (tipsAll[i] - tipsAll[j]).norm()) crowded[i] = crowded[j] = true;
        for (std::size_t i = 0; i < total; ++i)
            if (crowded[i]) uvs_[i] = own[i];
    }

    std::vector<fitting::Constraint> constraints(total);
    const std::size_t firstVault = standard_.size() + extras_.size();
    for (std::size_t i = 0; i < total; ++i) {
        const bool extra = i >= standard_.size() && i < firstVault;
        const bool vault = i >= firstVault;
        fitting::Constraint& c = constraints[i];
        c.uv = uvs_[i];
        c.uv.x() -= std::floor(c.uv.x());
        c.target = tipsAll[i];
        c.normal = vault   ? vault_[i - firstVault].direction
                   : extra ? extras_[i - standard_.size()].dowel.direction
                           : standard_[i].direction;
        // The tangent plane asks the skin to stand normal to the dowel. A dowel turned far from the head's
        // own normal there (a rim normal pointing into an orbit, bone too coarse to orient) would fold the
        // face; it keeps its tip and drops its tangent plane.
        const Vec3 headNormal = aligned_.evaluate(c.uv.x(), c.uv.y()).normal;
        if (headNormal.dot(*c.normal) < std::cos(options_.maxTangentTurnDeg * M_PI / 180.0)) {
            c.normal.reset();
            ++droppedTangents_;
        }
        c.weight = vault ? options_.vaultWeight : extra ? options_.extraWeight : 1.0;
        if (vault) {
            c.dataSet = 2;
        } else if (extra) {
            c.dataSet = 1;
        } else {
            const auto id = options_.dataSetIds.find(standard_[i].set);
            c.dataSet = id == options_.dataSetIds.end() ? 0 : id->second;
        }
    }
    fitting::FitPlan plan = options_.plan.steps.empty() ? defaultPlan(aligned_.levelCount()) : options_.plan;
    plan.validate(aligned_.levelCount());
    fitter_ = std::make_unique<fitting::SurfaceFitter>(aligned_, std::move(constraints), std::move(plan), options_.fit);
    setupMs_ = clock.elapsedMs();
}

Reconstructor::~Reconstructor() = default;

std::vector<Vec3> Reconstructor::tipsFor(const std::vector<double>& depths) const {
    std::vector<Vec3> tips;
    for (std::size_t i = 0; i < standard_.size(); ++i)
        tips.push_back(standard_[i].position + depths[i] * standard_[i].direction);
    for (const ExtraDowel& x : extras_) tips.push_back(x.dowel.position + blendedDepth(x, depths) * x.dowel.direction);
    for (const forensic::Dowel& d : vault_) tips.push_back(d.tip());
    return tips;
}

std::vector<TipNoise> Reconstructor::tipNoise(const std::vector<double>& depths) const {
    const TipUncertainty& u = options_.uncertainty;
    std::vector<TipNoise> noise;
    const auto add = [&](double depth, const Vec3& direction) {
        const std::size_t i = noise.size();
        const double along = u.sigma(depth);
        noise.push_back({along, tiedAcross_[i] ? std::hypot(along, u.landmarkAcrossMm) : u.freeAcrossMm, direction});
    };
    for (std::size_t i = 0; i < standard_.size(); ++i) add(depths[i], standard_[i].direction);
    for (const ExtraDowel& x : extras_) add(blendedDepth(x, depths), x.dowel.direction);
    for (const forensic::Dowel& d : vault_) add(d.depthMm.value_or(0.0), d.direction);
    return noise;
}

StatisticalFit Reconstructor::fitPrior(const std::vector<Vec3>& tips, const std::vector<double>& depths,
                                       spline::HierarchicalSurface& placed) {
    StatisticalFitOptions o = options_.statistical;
    o.covariance = false;  // faceSd computes it when asked
    Stopwatch clock;
    // Every depth set starts from the first one's similarity, so a face depends on its depths alone (not
    // on the order the variants were fitted in).
    const Similarity& start = firstPrior_.weights.size() ? firstPrior_.transform : lastPrior_.transform;
    StatisticalFit fit = fitStatistical(model_, tips, tipNoise(depths), start, o);
    priorFitMs_ = clock.elapsedMs();
    clock.restart();
    placed = modelHead(template_, modes_, fit.weights);
    const double s = fit.transform.scale.x();
    placed.transform(fit.transform.linear(), fit.transform.translation, s);
    priorHeadMs_ = clock.elapsedMs();
    return fit;
}

std::vector<float> Reconstructor::faceSd(const Variant& v) {
    if (!v.prior || modes_.empty()) return {};
    StatisticalFit prior = *v.prior;
    if (prior.covariance.size() == 0)
        prior.covariance = posteriorCovariance(model_, prior, tipNoise(v.depths), options_.statistical.priorWeight);
    if (vertexBasis_.size() != v.mesh.vertexCount()) {
        vertexBasis_.clear();
        for (Vec2 uv : v.mesh.uvs) {
            uv.x() -= std::floor(uv.x());
            vertexBasis_.push_back(modes_.basisAt(template_, uv.x(), std::clamp(uv.y(), 0.0, 1.0)));
        }
    }
    std::vector<float> sd(v.mesh.vertexCount(), 0.0f);
    for (std::size_t i = 0; i < sd.size(); ++i)
        if (i < v.mesh.normals.size())
            sd[i] = static_cast<float>(std::hypot(
                prior.normalSd(vertexBasis_[i], inverseApply(v.prior->transform, v.mesh.positions[i]), v.mesh.normals[i]),
                options_.uncertainty.unexplainedSdMm));
    return sd;
}

void Reconstructor::previewMove(std::size_t index, const forensic::Dowel& placed) {
    if (index >= standard_.size())
        throw Error("dowel " + std::to_string(index) + " is not one of the " + std::to_string(standard_.size()) +
                    " standard dowels");
    const Vec3 before = standard_[index].direction;
    standard_[index].position = placed.position;
    standard_[index].direction = placed.direction;
    const std::vector<fitting::Constraint>& constraints = fitter_->constraints();
    if (!constraints[index].normal || before == placed.direction) return;  // targets move in reconstruct()
    std::vector<std::optional<Vec3>> normals;
    for (const fitting::Constraint& c : constraints) normals.push_back(c.normal);
    normals[index] = placed.direction;
    fitter_->setNormals(normals);
}

Variant Reconstructor::reconstruct(const std::vector<double>& depths) {
    if (depths.size() != standard_.size())
        throw Error("the depth set has " + std::to_string(depths.size()) + " depths for " +
                    std::to_string(standard_.size()) + " dowels");
    Variant v;
    v.depths = depths;
    v.tips = tipsFor(depths);
    Stopwatch clock;
    if (!modes_.empty()) {
        spline::HierarchicalSurface placed;
        lastPrior_ = fitPrior(v.tips, depths, placed);
        v.prior = lastPrior_;
        fitter_->setBase(placed);
        v.priorMs = clock.elapsedMs();
        clock.restart();
    }
    fitter_->setTargets(v.tips);
    v.fit = fitter_->fit();
    v.fitMs = clock.elapsedMs();
    clock.restart();
    v.surface = fitter_->surface();
    spline::tessellate(v.surface.flattened(), options_.tessellation, v.mesh);
    v.tessellateMs = clock.elapsedMs();
    return v;
}

// ===== ReconstructionMethod =====

MethodFace Reconstructor::face(const std::vector<double>& depths) {
    Variant v = reconstruct(depths);
    MethodFace f;
    for (std::size_t i = 0; i < standard_.size(); ++i) {
        f.residualMm.push_back(v.fit.residuals[i].distance);
        f.normalAngleDeg.push_back(v.fit.residuals[i].normalAngleDeg);
    }
    f.figures = {{"converged", v.fit.converged},
                 {"iterations", v.fit.iterations},
                 {"fit_ms", v.fitMs},
                 {"tessellate_ms", v.tessellateMs}};
    if (v.prior) {
        const StatisticalFit& p = *v.prior;
        std::vector<double> w(p.weights.data(), p.weights.data() + p.weights.size());
        f.figures["prior"] = {{"modes", modes_.count()},
                              {"weights", w},
                              {"weights_norm", p.weights.norm()},
                              {"scale", p.transform.scale.x()},
                              {"rotation", {vec3ToJson(p.transform.rotation.row(0).transpose()),
                                            vec3ToJson(p.transform.rotation.row(1).transpose()),
                                            vec3ToJson(p.transform.rotation.row(2).transpose())}},
                              {"translation", vec3ToJson(p.transform.translation)},
                              {"rms_mm", p.rmsMm},
                              {"chi2", p.chi2},
                              {"iterations", p.iterations},
                              {"converged", p.converged},
                              {"ms", v.priorMs},
                              {"standard_misfit_mm", std::vector<double>(p.misfitMm.begin(),
                                                                         p.misfitMm.begin() + static_cast<long>(standard_.size()))},
                              {"fit_ms", priorFitMs_},
                              {"head_ms", priorHeadMs_}};
        f.sdMm = faceSd(v);
    }
    f.ms = v.priorMs + v.fitMs + v.tessellateMs;
    f.depths = std::move(v.depths);
    f.tips = std::move(v.tips);
    f.mesh = std::move(v.mesh);
    return f;
}

Json Reconstructor::setupReport() const {
    const AlignmentResult& al = alignment_;
    Json rotation = Json::array();
    for (int r = 0; r < 3; ++r)
        rotation.push_back({al.transform.rotation(r, 0), al.transform.rotation(r, 1), al.transform.rotation(r, 2)});
    return {{"plan", plan().describe()},
            {"extra_dowels",
             {{"count", extras_.size()},
              {"candidates", extraReport_.candidates},
              {"dropped_no_bone", extraReport_.droppedNoBone},
              {"dropped_turned", extraReport_.droppedTurned}}},
            {"vault_dowels",
             {{"count", vault_.size()},
              {"candidates", vaultReport_.candidates},
              {"dropped_no_bone", vaultReport_.droppedNoBone},
              {"dropped_turned", vaultReport_.droppedTurned}}},
            {"tangent_planes_dropped", droppedTangents_},
            {"prior", priorReport()},
            {"associated_along_line", reassociated_},
            {"alignment",
             {{"rotation", rotation},
              {"scale", vec3ToJson(al.transform.scale)},
              {"translation", vec3ToJson(al.transform.translation)},
              {"named_pairs", al.namedPairs},
              {"iterations", al.iterations},
              {"rms_named_mm", al.rmsNamedMm},
              {"rms_all_mm", al.rmsAllMm}}}};
}

Json Reconstructor::priorReport() const {
    if (modes_.empty()) return {{"kind", "none"}, {"modes", 0}};
    const TipUncertainty& u = options_.uncertainty;
    return {{"kind", "modes"},
            {"modes", modes_.count()},
            {"prior_weight", options_.statistical.priorWeight},
            {"tip_sigma",
             {{"relative_depth_sd", u.relativeDepthSd},
              {"min_depth_sd_mm", u.minDepthSdMm},
              {"placement_mm", u.placementMm},
              {"landmark_across_mm", u.landmarkAcrossMm},
              {"unexplained_sd_mm", u.unexplainedSdMm},
              {"free_across_mm", u.freeAcrossMm}}}};
}

std::string Reconstructor::setupSummary() const {
    const std::string extras =
        options_.extraDowels
            ? printfString(" + %zu extra dowels (%d candidates, %d over no bone, %d turned away)", extras_.size(),
                           extraReport_.candidates, extraReport_.droppedNoBone, extraReport_.droppedTurned)
            : std::string();
    std::string line = printfString(
        "reconstruct: %zu dowels (%d named in the template)%s + %zu vault dowels%s; %d tangent planes dropped; "
        "alignment rms %.2f mm named, %.2f mm all; set-up %.1f ms",
        standard_.size(), alignment_.namedPairs, extras.c_str(), vault_.size(),
        options_.extraDowels ? "" : " (no extra dowels: --extra adds them)", droppedTangents_, alignment_.rmsNamedMm,
        alignment_.rmsAllMm, setupMs_);
    line += modes_.empty() ? std::string("\n  prior: none (the template alone)")
                           : printfString("\n  prior: %d identity modes fitted to the tips before the exact fit",
                                          modes_.count());
    if (!reassociated_.empty()) {
        std::string names;
        for (const std::string& n : reassociated_) names += (names.empty() ? "" : ", ") + n;
        line += printfString("\n  landmark more than %.0f mm from its tip, associated along the dowel: %s",
                             options_.maxLandmarkDistanceMm, names.c_str());
    }
    return line;
}

std::string Reconstructor::faceSummary(const MethodFace& face) const {
    double maxTip = 0, maxAngle = 0;
    for (std::size_t i = 0; i < face.residualMm.size(); ++i) {
        maxTip = std::max(maxTip, face.residualMm[i]);
        maxAngle = std::max(maxAngle, face.normalAngleDeg[i]);
    }
    std::string prior;
    if (face.figures.contains("prior"))
        prior = printfString("prior |w| %.2f, %.1f ms, ", face.figures["prior"].value("weights_norm", 0.0),
                             face.figures["prior"].value("ms", 0.0));
    return printfString("tips max %.3f mm, normals max %.2f deg, %sfit %.1f ms, tessellate %.1f ms", maxTip, maxAngle,
                        prior.c_str(), face.figures.value("fit_ms", 0.0), face.figures.value("tessellate_ms", 0.0));
}

Json Reconstructor::dowelFigures(std::size_t index) const {
    return {{"uv", {uvs_.at(index).x(), uvs_.at(index).y()}}};
}

}  // namespace likeness::methods
