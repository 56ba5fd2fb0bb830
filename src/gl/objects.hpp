// Owning wrappers of GL object names (textures, buffers, framebuffers, vertex
// arrays, queries): move-only, deleted with their owner. Made with the GL 4.5
// direct-state-access glCreate* functions, so they are ready to use unbound.
#pragma once

#include <epoxy/gl.h>
#include <glm/glm.hpp>
#include <utility>
#include <vector>

namespace volfuse::gl {

template <void (*Delete)(GLuint)> class Object {
public:
    Object() = default;
    explicit Object(GLuint id) : id_(id) {}
    ~Object() { reset(); }
    Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Object& operator=(Object&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_)
            Delete(id_);
        id_ = 0;
    }

private:
    GLuint id_ = 0;
};

namespace detail {
inline void delete_texture(GLuint id) {
    glDeleteTextures(1, &id);
}
inline void delete_buffer(GLuint id) {
    glDeleteBuffers(1, &id);
}
inline void delete_framebuffer(GLuint id) {
    glDeleteFramebuffers(1, &id);
}
inline void delete_vertex_array(GLuint id) {
    glDeleteVertexArrays(1, &id);
}
inline void delete_query(GLuint id) {
    glDeleteQueries(1, &id);
}
} // namespace detail

using Texture = Object<detail::delete_texture>;
using Buffer = Object<detail::delete_buffer>;
using Framebuffer = Object<detail::delete_framebuffer>;
using VertexArray = Object<detail::delete_vertex_array>;
using Query = Object<detail::delete_query>;

inline Texture create_texture(GLenum target) {
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    return Texture(id);
}
inline Buffer create_buffer() {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    return Buffer(id);
}
inline Framebuffer create_framebuffer() {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    return Framebuffer(id);
}
inline VertexArray create_vertex_array() {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    return VertexArray(id);
}
inline Query create_query(GLenum target) {
    GLuint id = 0;
    glCreateQueries(target, 1, &id);
    return Query(id);
}

// Vertices holding only a position (attribute 0, three floats), immutable, with an
// optional index buffer (GL_UNSIGNED_INT, bound to the vertex array).
struct PositionBuffer {
    Buffer vbo;
    Buffer ibo; // 0 when drawn without indices
    VertexArray vao;
};
// `positions` may be empty (GL buffers may not be: one unused vertex is stored then).
inline PositionBuffer create_position_buffer(std::vector<glm::vec3> positions,
                                             const std::vector<GLuint>& indices = {}) {
    if (positions.empty())
        positions.emplace_back(0.0f);
    PositionBuffer b{create_buffer(), Buffer(), create_vertex_array()};
    glNamedBufferStorage(b.vbo.id(), GLsizeiptr(positions.size() * sizeof(glm::vec3)),
                         positions.data(), 0);
    if (!indices.empty()) {
        b.ibo = create_buffer();
        glNamedBufferStorage(b.ibo.id(), GLsizeiptr(indices.size() * sizeof(GLuint)),
                             indices.data(), 0);
        glVertexArrayElementBuffer(b.vao.id(), b.ibo.id());
    }
    glVertexArrayVertexBuffer(b.vao.id(), 0, b.vbo.id(), 0, sizeof(glm::vec3));
    glEnableVertexArrayAttrib(b.vao.id(), 0);
    glVertexArrayAttribFormat(b.vao.id(), 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(b.vao.id(), 0, 0);
    return b;
}

} // namespace volfuse::gl
