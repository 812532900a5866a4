#include "methods/reconstruction_method.h"

#include "core/error.h"

namespace likeness::methods {

const char* methodName(Method method) {
    switch (method) {
        case Method::HSpline:
            return "hspline";
        case Method::TemplateFree:
            return "template-free";
        case Method::Cylinder:
            return "cylinder";
    }
    return "hspline";
}

Method parseMethod(const std::string& name, const std::string& where) {
    for (Method m : kMethods)
        if (name == methodName(m)) return m;
    throw Error(where + ": unknown method '" + name + "' (hspline, template-free or cylinder)");
}

}  // namespace likeness::methods
