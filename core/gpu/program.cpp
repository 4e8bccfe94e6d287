#include "gpu/program.h"

#include <glm/gtc/type_ptr.hpp>

namespace easel::gpu {

GLint Program::location(const std::string& name) const {
    auto it = locations_.find(name);
    if (it != locations_.end()) return it->second;
    GLint loc = glGetUniformLocation(handle_.id(), name.c_str());
    locations_.emplace(name, loc);
    return loc;
}

void Program::set(const std::string& name, float v) const {
    if (GLint l = location(name); l >= 0) glProgramUniform1f(id(), l, v);
}
void Program::set(const std::string& name, int v) const {
    if (GLint l = location(name); l >= 0) glProgramUniform1i(id(), l, v);
}
void Program::set(const std::string& name, glm::vec2 v) const {
    if (GLint l = location(name); l >= 0) glProgramUniform2fv(id(), l, 1, glm::value_ptr(v));
}
void Program::set(const std::string& name, glm::vec3 v) const {
    if (GLint l = location(name); l >= 0) glProgramUniform3fv(id(), l, 1, glm::value_ptr(v));
}
void Program::set(const std::string& name, glm::vec4 v) const {
    if (GLint l = location(name); l >= 0) glProgramUniform4fv(id(), l, 1, glm::value_ptr(v));
}
void Program::set(const std::string& name, const glm::mat4& v) const {
    if (GLint l = location(name); l >= 0) glProgramUniformMatrix4fv(id(), l, 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const std::string& name, const glm::mat3& v) const {
    if (GLint l = location(name); l >= 0) glProgramUniformMatrix3fv(id(), l, 1, GL_FALSE, glm::value_ptr(v));
}

} // namespace easel::gpu
