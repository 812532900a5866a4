#include "document/dowel_commands.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "forensic/dowel_placement.h"

namespace likeness::document {
namespace {

using Dowels = std::vector<forensic::Dowel>;

constexpr double kNormalRadiusMm = 5.0;  // as forensic::PlacementOptions

std::string labelOf(const forensic::Dowel& d, std::size_t index) {
    return d.name.empty() ? "extra dowel " + std::to_string(index) : d.name;
}

std::string labelAt(const Document& document, std::size_t index) {
    const Dowels& dowels = document.project().dowels;
    return index < dowels.size() ? labelOf(dowels[index], index) : "dowel " + std::to_string(index);
}

void requireIndex(const Document& document, std::size_t index) {
    if (index >= document.project().dowels.size())
        throw Error("no dowel " + std::to_string(index) + " (the case has " +
                    std::to_string(document.project().dowels.size()) + ")");
}

// The closest point of the skull to `point`; Error when it is more than 5 mm away (the point misses it).
Vec3 snapToSkull(const Document& document, const Vec3& point, const std::string& label) {
    if (!point.allFinite()) throw Error(label + ": the point is not finite");
    forensic::DowelSet set;
    forensic::Dowel d;
    d.name = label;
    d.position = point;
    d.hasDirection = true;  // only the position is wanted
    set.dowels.push_back(d);
    forensic::placeDowels(document.skull(), set);
    return set.dowels[0].position;
}

Vec3 unitDirection(const Vec3& direction, const std::string& label) {
    if (!direction.allFinite() || direction.norm() < 1e-9)
        throw Error(label + ": a direction must be a finite, non-zero vector");
    return direction.normalized();
}

// The tangent frame at dowel `index`'s base: the skull normal N and two tangents (t0 towards the skull's up).
std::array<Vec3, 3> tangentFrame(const Document& document, std::size_t index) {
    requireIndex(document, index);
    const Vec3& base = document.project().dowels[index].position;
    const Vec3 n = document.skull().stableNormal(base, kNormalRadiusMm);
    const Vec3 up = document.project().orientation ? document.project().orientation->up : Vec3::UnitZ();
    Vec3 t0 = up - up.dot(n) * n;
    if (t0.norm() < 1e-6) t0 = n.unitOrthogonal();
    t0.normalize();
    return {n, t0, n.cross(t0)};
}

// A command name from the dowel's label before the change: "Move nasion".
std::function<std::string(const Document&)> named(std::string verb, std::size_t index, std::string rest = {}) {
    return [verb = std::move(verb), index, rest = std::move(rest)](const Document& doc) {
        return verb + " " + labelAt(doc, index) + rest;
    };
}

// `dowels` with landmark `name` placed at `base` (already on the skull), in catalogue order.
void placeNamed(const forensic::LandmarkCatalogue& catalogue, Dowels& dowels, const std::string& name,
                const Vec3& base) {
    for (forensic::Dowel& d : dowels)
        if (d.name == name) {
            d.position = base;
            d.hasDirection = false;
            return;
        }
    auto rank = [&](const forensic::Dowel& d) {
        const auto& all = catalogue.landmarks();
        for (std::size_t k = 0; k < all.size(); ++k)
            if (all[k].name == d.name) return k;
        return all.size();  // unnamed and unknown dowels after the catalogue's
    };
    forensic::Dowel d;
    d.name = name;
    d.position = base;
    const auto at =
        std::find_if(dowels.begin(), dowels.end(), [&](const forensic::Dowel& other) { return rank(other) > rank(d); });
    dowels.insert(at, d);
}

}  // namespace

std::unique_ptr<Command> placeDowel(const std::string& name, const Vec3& skullPoint) {
    return replacePart("Place " + name, &project::Project::dowels, [=](const Document& doc) {
        const forensic::LandmarkCatalogue& catalogue = doc.catalogue();
        if (!catalogue.find(name))
            throw Error("'" + name + "' is not a landmark of the " + catalogue.name() + " catalogue");
        const Vec3 base = snapToSkull(doc, skullPoint, name);
        Dowels dowels = doc.project().dowels;
        placeNamed(catalogue, dowels, name, base);
        return dowels;
    });
}

forensic::DowelSet automaticDowels(const Document& document, double frankfurtTiltDeg,
                                   forensic::RhinePlacementReport* report) {
    if (document.catalogue().name() != "rhine")
        throw Error("automatic placement: only the Rhine catalogue is placed automatically (the project uses " +
                    document.catalogue().name() + ")");
    forensic::RhinePlacementOptions options;
    if (const auto& o = document.project().orientation) {
        const Vec3 up = o->up.normalized();
        const Vec3 front = (o->front - o->front.dot(up) * up).normalized();
        options.rotation.row(0) = up.cross(front).transpose();  // the subject's left
        options.rotation.row(1) = up.transpose();
        options.rotation.row(2) = front.transpose();
    }
    options.frankfurtTiltDeg = frankfurtTiltDeg;
    return forensic::placeRhineDowels(document.skull(), options, report);
}

std::unique_ptr<Command> placeAutomatically(const forensic::DowelSet& placed) {
    return replacePart("Place the landmarks automatically", &project::Project::dowels, [=](const Document& doc) {
        const forensic::LandmarkCatalogue& catalogue = doc.catalogue();
        if (placed.landmarkSet != catalogue.name())
            throw Error("the automatic placement placed the " + placed.landmarkSet +
                        " landmarks, the project uses the " + catalogue.name() + " catalogue");
        Dowels dowels = doc.project().dowels;
        for (const forensic::Dowel& d : placed.dowels) {
            if (!catalogue.find(d.name))
                throw Error("'" + d.name + "' is not a landmark of the " + catalogue.name() + " catalogue");
            placeNamed(catalogue, dowels, d.name, snapToSkull(doc, d.position, d.name));
        }
        return dowels;
    });
}

std::unique_ptr<Command> moveDowel(std::size_t index, const Vec3& skullPoint, std::uint64_t drag) {
    return replacePart(
        named("Move", index), &project::Project::dowels,
        [=](const Document& doc) {
            requireIndex(doc, index);
            Dowels dowels = doc.project().dowels;
            dowels[index].position = snapToSkull(doc, skullPoint, labelAt(doc, index));
            return dowels;
        },
        drag ? "move " + std::to_string(index) + " " + std::to_string(drag) : "");
}

std::unique_ptr<Command> setDowelDirection(std::size_t index, const Vec3& direction, std::uint64_t drag) {
    return replacePart(
        named("Turn", index), &project::Project::dowels,
        [=](const Document& doc) {
            requireIndex(doc, index);
            Dowels dowels = doc.project().dowels;
            dowels[index].direction = unitDirection(direction, labelAt(doc, index));
            dowels[index].hasDirection = true;
            return dowels;
        },
        drag ? "turn " + std::to_string(index) + " " + std::to_string(drag) : "");
}

std::unique_ptr<Command> resetDowelDirection(std::size_t index) {
    return replacePart(named("Reset", index, " to the skull normal"), &project::Project::dowels,
                       [=](const Document& doc) {
                           requireIndex(doc, index);
                           Dowels dowels = doc.project().dowels;
                           dowels[index].hasDirection = false;
                           dowels[index].direction = Vec3::UnitZ();  // unused until set again; kept canonical
                           return dowels;
                       });
}

Vec3 dowelDirectionFromAngles(const Document& document, std::size_t index, double tiltDeg, double azimuthDeg) {
    const auto [n, t0, t1] = tangentFrame(document, index);
    const double tilt = tiltDeg * M_PI / 180.0, azimuth = azimuthDeg * M_PI / 180.0;
    return (std::cos(tilt) * n + std::sin(tilt) * (std::cos(azimuth) * t0 + std::sin(azimuth) * t1)).normalized();
}

std::array<double, 2> dowelAngles(const Document& document, std::size_t index) {
    const auto [n, t0, t1] = tangentFrame(document, index);
    const forensic::Dowel& d = document.project().dowels[index];
    const Vec3 dir = d.hasDirection ? d.direction : n;
    const double tilt = std::acos(std::clamp(dir.dot(n), -1.0, 1.0));
    const double azimuth = std::atan2(dir.dot(t1), dir.dot(t0));
    return {tilt * 180.0 / M_PI, azimuth * 180.0 / M_PI};
}

std::unique_ptr<Command> setDowelDepth(std::size_t index, std::optional<double> depthMm) {
    return replacePart(named(depthMm ? "Set the depth of" : "Take the table depth of", index),
                       &project::Project::dowels, [=](const Document& doc) {
                           requireIndex(doc, index);
                           Dowels dowels = doc.project().dowels;
                           const std::string label = labelAt(doc, index);
                           if (depthMm && !(std::isfinite(*depthMm) && *depthMm >= 0))
                               throw Error(label + ": a depth is a finite number of mm, 0 or more");
                           if (!depthMm && dowels[index].name.empty())
                               throw Error(label + " has no landmark name to look its depth up by");
                           dowels[index].depthMm = depthMm;
                           return dowels;
                       });
}

std::unique_ptr<Command> addExtraDowel(const Vec3& skullPoint, double depthMm, std::optional<Vec3> direction) {
    return replacePart("Add extra dowel", &project::Project::dowels, [=](const Document& doc) {
        Dowels dowels = doc.project().dowels;
        const std::string label = "extra dowel " + std::to_string(dowels.size());
        if (!(std::isfinite(depthMm) && depthMm >= 0))
            throw Error(label + ": a depth is a finite number of mm, 0 or more");
        forensic::Dowel d;
        d.position = snapToSkull(doc, skullPoint, label);
        d.depthMm = depthMm;
        if (direction) {
            d.direction = unitDirection(*direction, label);
            d.hasDirection = true;
        }
        dowels.push_back(d);
        return dowels;
    });
}

std::unique_ptr<Command> removeDowel(std::size_t index) {
    return replacePart(named("Remove", index), &project::Project::dowels, [=](const Document& doc) {
        requireIndex(doc, index);
        Dowels dowels = doc.project().dowels;
        dowels.erase(dowels.begin() + static_cast<std::ptrdiff_t>(index));
        return dowels;
    });
}

std::unique_ptr<Command> assignDataSet(const std::vector<std::size_t>& indices, const std::string& set) {
    return replacePart("Assign to data set '" + set + "'", &project::Project::dowels, [=](const Document& doc) {
        if (set.empty()) throw Error("a data set needs a name");
        Dowels dowels = doc.project().dowels;
        for (std::size_t index : indices) {
            requireIndex(doc, index);
            dowels[index].set = set;
        }
        return dowels;
    });
}

}  // namespace likeness::document
