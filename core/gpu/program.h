#pragma once
// Linked GLSL programs with cached uniform locations and typed setters.
#include "gpu/resources.h"

#include <glm/glm.hpp>

#include <string>
#include <unordered_map>

namespace easel::gpu {

class Program {
  public:
    Program() = default;
    explicit Program(GLuint id) : handle_(id) {}
    GLuint id() const { return handle_.id(); }
    explicit operator bool() const { return static_cast<bool>(handle_); }
    void use() const { glUseProgram(handle_.id()); }
    // -1 when the program has no such active uniform (setting it is then a no-op).
    GLint location(const std::string& name) const;
    bool has(const std::string& name) const { return location(name) >= 0; }
    void set(const std::string& name, float v) const;
    void set(const std::string& name, int v) const;
    void set(const std::string& name, glm::vec2 v) const;
    void set(const std::string& name, glm::vec3 v) const;
    void set(const std::string& name, glm::vec4 v) const;
    void set(const std::string& name, const glm::mat4& v) const;
    void set(const std::string& name, const glm::mat3& v) const;

  private:
    Handle<deleteProgram> handle_;
    mutable std::unordered_map<std::string, GLint> locations_;
};

} // namespace easel::gpu
