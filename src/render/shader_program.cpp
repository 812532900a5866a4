#include "render/shader_program.h"

#include <algorithm>
#include <filesystem>
#include <utility>
#include <vector>

#include <epoxy/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/gl_error.h"

namespace likeness::render {
namespace {

// The info log of a shader or program object, read with the matching pair of GL functions.
template <typename GetParameter, typename GetLog>
std::string infoLog(GLuint object, GetParameter getParameter, GetLog getLog) {
    GLint length = 0;
    getParameter(object, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> text(static_cast<std::size_t>(std::max(length, 1)), '\0');
    getLog(object, length, nullptr, text.data());
    return text.data();
}

// Compiles one stage from `path`; throws Error("<path>: does not compile: <log>").
GLuint compile(GLenum stage, const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw Error(path + ": shader file not found");
    const std::string source = readFile(path);
    const GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        const std::string log = infoLog(shader, glGetShaderiv, glGetShaderInfoLog);
        glDeleteShader(shader);
        throw Error(path + ": does not compile: " + log);
    }
    return shader;
}

}  // namespace

ShaderProgram ShaderProgram::load(const std::string& directory, const std::string& name) {
    const std::string base = (std::filesystem::path(directory) / name).string();
    const GLuint vertex = compile(GL_VERTEX_SHADER, base + ".vert");
    GLuint fragment = 0;
    try {
        fragment = compile(GL_FRAGMENT_SHADER, base + ".frag");
    } catch (...) {
        glDeleteShader(vertex);
        throw;
    }
    ShaderProgram program;
    program.name_ = name;
    program.id_ = glCreateProgram();
    glAttachShader(program.id_, vertex);
    glAttachShader(program.id_, fragment);
    glLinkProgram(program.id_);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE)
        throw Error(base + ".vert, " + base +
                    ".frag: do not link: " + infoLog(program.id_, glGetProgramiv, glGetProgramInfoLog));
    checkGlError("building the shader program " + base);
    return program;
}

ShaderProgram::~ShaderProgram() {
    if (id_ != 0) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : id_(std::exchange(other.id_, 0)), name_(std::move(other.name_)), locations_(std::move(other.locations_)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
    if (this != &other) {
        if (id_ != 0) glDeleteProgram(id_);
        id_ = std::exchange(other.id_, 0);
        name_ = std::move(other.name_);
        locations_ = std::move(other.locations_);
    }
    return *this;
}

void ShaderProgram::use() const {
    glUseProgram(id_);
}

int ShaderProgram::location(const char* uniform) const {
    const auto it = locations_.find(uniform);
    if (it != locations_.end()) return it->second;
    const int where = glGetUniformLocation(id_, uniform);
    locations_.emplace(uniform, where);
    return where;
}

void ShaderProgram::set(const char* uniform, const glm::mat4& value) const {
    glUniformMatrix4fv(location(uniform), 1, GL_FALSE, glm::value_ptr(value));
}

void ShaderProgram::set(const char* uniform, const glm::mat3& value) const {
    glUniformMatrix3fv(location(uniform), 1, GL_FALSE, glm::value_ptr(value));
}

void ShaderProgram::set(const char* uniform, const glm::vec3& value) const {
    glUniform3fv(location(uniform), 1, glm::value_ptr(value));
}

void ShaderProgram::set(const char* uniform, float value) const {
    glUniform1f(location(uniform), value);
}

void ShaderProgram::set(const char* uniform, int value) const {
    glUniform1i(location(uniform), value);
}

}  // namespace likeness::render
