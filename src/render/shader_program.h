#pragma once
// A linked GLSL program from one vertex/fragment pair of shaders/ (<name>.vert, <name>.frag), with
// uniform setters by name. Needs a current GL 3.3 core context for its whole life.

#include <string>
#include <unordered_map>

#include <glm/glm.hpp>

namespace likeness::render {

class ShaderProgram {
  public:
    ShaderProgram() = default;
    // Compiles and links <directory>/<name>.vert and <directory>/<name>.frag. Throws Error naming the file
    // and carrying the compiler's log on a compile error, both files and the log on a link error, and the
    // file when it cannot be read.
    static ShaderProgram load(const std::string& directory, const std::string& name);
    ~ShaderProgram();
    ShaderProgram(ShaderProgram&& other) noexcept;
    ShaderProgram& operator=(ShaderProgram&& other) noexcept;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    // Binds the program; the setters below act on the bound program.
    void use() const;
    // Uniform setters; a uniform the compiler dropped as unused is silently ignored.
    void set(const char* uniform, const glm::mat4& value) const;
    void set(const char* uniform, const glm::mat3& value) const;
    void set(const char* uniform, const glm::vec3& value) const;
    void set(const char* uniform, float value) const;
    void set(const char* uniform, int value) const;
    void set(const char* uniform, bool value) const { set(uniform, value ? 1 : 0); }

    const std::string& name() const { return name_; }

  private:
    int location(const char* uniform) const;

    unsigned id_ = 0;
    std::string name_;
    mutable std::unordered_map<std::string, int> locations_;
};

}  // namespace likeness::render
