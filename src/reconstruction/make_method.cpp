#include "reconstruction/make_method.h"

#include <cmath>

#include "core/error.h"
#include "forensic/reference_network.h"
#include "methods/reconstructor.h"
#include "methods/template_free.h"
#include "reconstruction/face_uncertainty.h"

namespace likeness::reconstruction {

std::map<std::string, Vec2> landmarkParameters(const methods::TemplateHead& head) {
    std::map<std::string, Vec2> uv;
    for (const methods::TemplateLandmark& l : head.landmarks) uv[l.name] = l.uv;
    return uv;
}

methods::CylinderOptions cylinderOptions(const methods::CylinderFrame& frame,
                                         const std::vector<std::vector<Vec3>>& outlines) {
    methods::CylinderOptions options;
    for (const std::vector<Vec3>& outline : outlines) {
        std::vector<Vec2> polygon;
        for (const Vec3& q : outline) {
            double theta = frame.angle(q);
            if (!polygon.empty()) theta = polygon.back().x() + std::remainder(theta - polygon.back().x(), 2.0 * M_PI);
            polygon.emplace_back(theta, frame.height(q));
        }
        options.fillOutlines.push_back(std::move(polygon));
    }
    return options;
}

methods::ReconstructionOptions withPrior(methods::ReconstructionOptions options, const methods::TemplateHead& head,
                                         const std::string& prior, int modeCount) {
    options.modes = prior == "modes" ? head.modes : nullptr;
    options.modeCount = modeCount;
    return options;
}

std::unique_ptr<methods::ReconstructionMethod> makeMethod(const Case& c) {
    if (!c.skull) throw Error("the case has no skull");
    if (c.variants.empty()) throw Error("the case has no variants: choose at least one depth table");
    switch (c.method) {
        case methods::Method::HSpline: {
            if (!c.templateHead) throw Error("the H-spline method needs a template head");
            const methods::TemplateHead& head = *c.templateHead;
            return std::make_unique<methods::Reconstructor>(head.surface, landmarkParameters(head), *c.skull,
                                                            c.dowels.dowels, c.variants[0].depths,
                                                            withPrior(c.hspline, head, c.prior, c.modeCount));
        }
        case methods::Method::TemplateFree:
            return std::make_unique<methods::TemplateFreeReconstructor>(
                *c.skull, c.dowels.dowels, forensic::readReferenceNetwork(c.networkPath), c.templateFree);
        case methods::Method::Cylinder: {
            const methods::CylinderFrame frame = methods::cylinderFrameFromDowels(c.skull->mesh(), c.dowels);
            return std::make_unique<methods::CylinderMethod>(*c.skull, frame, c.dowels.dowels,
                                                             cylinderOptions(frame, c.cylinderOutlines));
        }
    }
    throw Error("unknown reconstruction method");
}

std::vector<methods::MethodFace> reconstructVariants(const Case& c, methods::ReconstructionMethod& method) {
    std::vector<methods::MethodFace> faces;
    for (const DepthVariant& v : c.variants) faces.push_back(method.face(v.depths));
    attachUncertainty(faces);
    return faces;
}

}  // namespace likeness::reconstruction
