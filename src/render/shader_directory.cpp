#include "render/shader_directory.h"

#include "core/resource_directory.h"

namespace likeness::render {

std::string shaderDirectory() {
    return resourceDirectory("LIKENESS_SHADERS", LIKENESS_SOURCE_SHADER_DIR, "shaders");
}

}  // namespace likeness::render
