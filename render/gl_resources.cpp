#include "gl_resources.h"

#include "gl.h"

#include <stdexcept>
#include <vector>

namespace snowdem::render {

namespace detail {
void delete_buffer(unsigned id) { glDeleteBuffers(1, &id); }
void delete_vertex_array(unsigned id) { glDeleteVertexArrays(1, &id); }
void delete_program(unsigned id) { glDeleteProgram(id); }
}  // namespace detail

GlBuffer make_buffer() {
    GLuint id = 0;
    glGenBuffers(1, &id);
    if (!id) throw std::runtime_error("glGenBuffers failed");
    return GlBuffer(id);
}

GlVertexArray make_vertex_array() {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    if (!id) throw std::runtime_error("glGenVertexArrays failed");
    return GlVertexArray(id);
}

namespace {

/// Compiles one stage; the shader object is deleted once linked (or on error).
GLuint compile(const char* program_name, GLenum stage, const char* source) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        throw std::runtime_error(std::string("shader '") + program_name + "' (" +
                                 (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                                 ") does not compile: " + log.data());
    }
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const char* name, const char* vertex_source, const char* fragment_source) {
    const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex_source);
    GLuint fs = 0;
    try {
        fs = compile(name, GL_FRAGMENT_SHADER, fragment_source);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    program_ = GlHandle<detail::delete_program>(glCreateProgram());
    glAttachShader(program_.id(), vs);
    glAttachShader(program_.id(), fs);
    glLinkProgram(program_.id());
    glDeleteShader(vs);  // flagged; freed with the program
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program_.id(), GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program_.id(), GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
        glGetProgramInfoLog(program_.id(), length, nullptr, log.data());
        throw std::runtime_error(std::string("shader '") + name + "' does not link: " + log.data());
    }
}

void ShaderProgram::use() const { glUseProgram(program_.id()); }

void ShaderProgram::set(const char* uniform, const Eigen::Matrix4f& m) const {
    glUniformMatrix4fv(glGetUniformLocation(program_.id(), uniform), 1, GL_FALSE, m.data());
}
void ShaderProgram::set(const char* uniform, const Eigen::Vector3f& v) const {
    glUniform3fv(glGetUniformLocation(program_.id(), uniform), 1, v.data());
}
void ShaderProgram::set(const char* uniform, float v) const {
    glUniform1f(glGetUniformLocation(program_.id(), uniform), v);
}
void ShaderProgram::set(const char* uniform, int v) const {
    glUniform1i(glGetUniformLocation(program_.id(), uniform), v);
}

}  // namespace snowdem::render
