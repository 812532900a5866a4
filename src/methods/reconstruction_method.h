#pragma once
// The one interface every reconstruction method implements: seed 002's H-spline fit (Reconstructor), seed
// 000's template-free network (TemplateFreeReconstructor) and seed 001's cylinder (CylinderMethod). A method is
// set up once for a skull and its placed dowels; face() then gives the skin for one depth set, so a variant
// (emaciated, normal, obese) costs one call. The set-up and each face say what they did, for the report.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/json_file.h"
#include "core/types.h"
#include "mesh/triangle_mesh.h"

namespace likeness::methods {

enum class Method { HSpline, TemplateFree, Cylinder };

// Every method, the default first.
inline constexpr std::array<Method, 3> kMethods = {Method::HSpline, Method::TemplateFree, Method::Cylinder};

// "hspline", "template-free" or "cylinder": the name in the CLI's --method, project files and reports.
const char* methodName(Method method);
// The method called `name`. Throws Error("<where>: unknown method '<name>' (hspline, template-free or cylinder)").
Method parseMethod(const std::string& name, const std::string& where);

// One face of a method: the skin for one depth set.
struct MethodFace {
    std::vector<double> depths;  // per standard dowel, mm
    std::vector<Vec3> tips;      // the standard dowels' first, then any the method adds (extra, vault)
    mesh::TriangleMesh mesh;     // the skin, mm
    // Per standard dowel, for a method that fits a surface through the tips; empty otherwise.
    std::vector<double> residualMm, normalAngleDeg;
    // Per mesh vertex, the face's standard deviation along its normal from the method's statistical
    // prior, mm; empty for a method or a run without one.
    std::vector<float> sdMm;
    double ms = 0.0;                // making this face
    Json figures = Json::object();  // the method's own figures for it (the report's variant entry)
};

class ReconstructionMethod {
  public:
    virtual ~ReconstructionMethod() = default;
    virtual Method method() const = 0;
    // The face for one depth set (one depth per standard dowel, mm, >= 0). Throws Error for a wrong count.
    virtual MethodFace face(const std::vector<double>& depths) = 0;
    // What the set-up did: the report's "setup" object, and one line for the log.
    virtual Json setupReport() const = 0;
    virtual std::string setupSummary() const = 0;
    virtual double setupMs() const = 0;
    // One face's figures as a line for the log (after the variant's name and table).
    virtual std::string faceSummary(const MethodFace& face) const = 0;
    // The set-up's figures of standard dowel `index` (the H-spline's (u,v)); none by default.
    virtual Json dowelFigures(std::size_t /*index*/) const { return Json::object(); }
};

}  // namespace likeness::methods
