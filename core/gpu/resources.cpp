#include "gpu/resources.h"

#include <algorithm>
#include <stdexcept>

namespace easel::gpu {

void deleteTexture(GLuint id) {
    glDeleteTextures(1, &id);
}
void deleteFramebuffer(GLuint id) {
    glDeleteFramebuffers(1, &id);
}
void deleteBuffer(GLuint id) {
    glDeleteBuffers(1, &id);
}
void deleteVertexArray(GLuint id) {
    glDeleteVertexArrays(1, &id);
}
void deleteProgram(GLuint id) {
    glDeleteProgram(id);
}
void deleteShader(GLuint id) {
    glDeleteShader(id);
}
void deleteQuery(GLuint id) {
    glDeleteQueries(1, &id);
}

GLenum internalFormat(Format f) {
    switch (f) {
    case Format::RGBA8:
        return GL_RGBA8;
    case Format::RGBA16F:
        return GL_RGBA16F;
    case Format::RGBA32F:
        return GL_RGBA32F;
    case Format::RG16F:
        return GL_RG16F;
    case Format::RG32F:
        return GL_RG32F;
    case Format::R16F:
        return GL_R16F;
    case Format::R32F:
        return GL_R32F;
    case Format::Depth32F:
        return GL_DEPTH_COMPONENT32F;
    }
    return GL_RGBA8;
}

size_t bytesPerPixel(Format f) {
    switch (f) {
    case Format::RGBA8:
        return 4;
    case Format::RGBA16F:
        return 8;
    case Format::RGBA32F:
        return 16;
    case Format::RG16F:
        return 4;
    case Format::RG32F:
        return 8;
    case Format::R16F:
        return 2;
    case Format::R32F:
        return 4;
    case Format::Depth32F:
        return 4;
    }
    return 4;
}

bool isFloatFormat(Format f) {
    return f != Format::RGBA8;
}

const char* formatName(Format f) {
    switch (f) {
    case Format::RGBA8:
        return "RGBA8";
    case Format::RGBA16F:
        return "RGBA16F";
    case Format::RGBA32F:
        return "RGBA32F";
    case Format::RG16F:
        return "RG16F";
    case Format::RG32F:
        return "RG32F";
    case Format::R16F:
        return "R16F";
    case Format::R32F:
        return "R32F";
    case Format::Depth32F:
        return "Depth32F";
    }
    return "?";
}

Texture2D::Texture2D(int width, int height, Format format, bool linearFilter, int levels)
    : width_(width), height_(height), format_(format) {
    if (width < 1 || height < 1) throw std::invalid_argument("texture size must be at least 1x1");
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    handle_ = Handle<deleteTexture>(id);
    glTextureStorage2D(id, levels, internalFormat(format), width, height);
    GLenum filter = linearFilter ? GL_LINEAR : GL_NEAREST;
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER,
                        static_cast<GLint>(levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : filter));
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(filter));
    setWrap(GL_CLAMP_TO_EDGE);
}

Texture3D::Texture3D(int size, const std::vector<float>& rgba) : size_(size) {
    if (size < 2) throw std::invalid_argument("a 3D lookup table needs at least 2 texels per side");
    const size_t n = static_cast<size_t>(size) * static_cast<size_t>(size) * static_cast<size_t>(size) * 4;
    if (rgba.size() != n) throw std::invalid_argument("3D lookup table: expected size^3 RGBA values");
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_3D, 1, &id);
    handle_ = Handle<deleteTexture>(id);
    glTextureStorage3D(id, 1, GL_RGBA32F, size, size, size);
    glTextureSubImage3D(id, 0, 0, 0, 0, size, size, size, GL_RGBA, GL_FLOAT, rgba.data());
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTextureParameteri(id, w, GL_CLAMP_TO_EDGE);
}

void Texture2D::upload(const void* data, GLenum dataFormat, GLenum dataType, int level) {
    glTextureSubImage2D(id(), level, 0, 0, std::max(1, width_ >> level), std::max(1, height_ >> level),
                        dataFormat, dataType, data);
}

void Texture2D::setWrap(GLenum wrap) {
    glTextureParameteri(id(), GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
    glTextureParameteri(id(), GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
}

void Texture2D::setFilter(GLenum minFilter, GLenum magFilter) {
    glTextureParameteri(id(), GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
    glTextureParameteri(id(), GL_TEXTURE_MAG_FILTER, static_cast<GLint>(magFilter));
}

int maxTextureSize() {
    GLint size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
    return size > 0 ? size : 16384;
}

void Texture2D::readRows(GLenum dataFormat, GLenum dataType, size_t bytesPerTexel, void* out,
                         size_t maxBytesPerCall) const {
    // In bands of rows: one call's byte count is a GLsizei, and a float 16384x8640 target is 2.26 GB.
    if (width_ <= 0 || height_ <= 0) return;
    const size_t rowBytes = static_cast<size_t>(width_) * bytesPerTexel;
    const int bandRows =
        static_cast<int>(std::clamp<size_t>(maxBytesPerCall / rowBytes, 1, static_cast<size_t>(height_)));
    auto* dst = static_cast<unsigned char*>(out);
    for (int y = 0; y < height_; y += bandRows) {
        const int rows = std::min(bandRows, height_ - y);
        const size_t bytes = rowBytes * static_cast<size_t>(rows);
        glGetTextureSubImage(id(), 0, 0, y, 0, width_, rows, 1, dataFormat, dataType,
                             static_cast<GLsizei>(bytes), dst);
        dst += bytes;
    }
}

std::vector<float> Texture2D::readRGBA(size_t maxBytesPerCall) const {
    std::vector<float> out(static_cast<size_t>(width_) * static_cast<size_t>(height_) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    if (format_ == Format::Depth32F) {
        std::vector<float> d(static_cast<size_t>(width_) * static_cast<size_t>(height_));
        readRows(GL_DEPTH_COMPONENT, GL_FLOAT, sizeof(float), d.data(), maxBytesPerCall);
        for (size_t i = 0; i < d.size(); ++i)
            out[i * 4] = out[i * 4 + 1] = out[i * 4 + 2] = d[i], out[i * 4 + 3] = 1.0f;
        return out;
    }
    if (format_ == Format::RGBA8) {
        // Bytes, converted here: a quarter of the data to read back, and the driver's fast path (llvmpipe
        // converts to float row by row). The same values: b / 255.
        std::vector<unsigned char> bytes(out.size());
        readRows(GL_RGBA, GL_UNSIGNED_BYTE, 4, bytes.data(), maxBytesPerCall);
        float table[256];
        for (int b = 0; b < 256; ++b) table[b] = static_cast<float>(b) / 255.0f;
        for (size_t i = 0; i < bytes.size(); ++i) out[i] = table[bytes[i]];
        return out;
    }
    readRows(GL_RGBA, GL_FLOAT, 4 * sizeof(float), out.data(), maxBytesPerCall);
    return out;
}

Framebuffer Framebuffer::create() {
    Framebuffer fb;
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    fb.handle_ = Handle<deleteFramebuffer>(id);
    return fb;
}

void Framebuffer::attachColor(int index, const Texture2D& tex) {
    glNamedFramebufferTexture(id(), static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + index), tex.id(), 0);
}

void Framebuffer::attachDepth(const Texture2D& tex) {
    glNamedFramebufferTexture(id(), GL_DEPTH_ATTACHMENT, tex.id(), 0);
}

void Framebuffer::setDrawBuffers(int count) {
    std::vector<GLenum> bufs;
    for (int i = 0; i < count; ++i) bufs.push_back(static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i));
    glNamedFramebufferDrawBuffers(id(), count, bufs.data());
}

std::string Framebuffer::status() const {
    GLenum s = glCheckNamedFramebufferStatus(id(), GL_FRAMEBUFFER);
    if (s == GL_FRAMEBUFFER_COMPLETE) return {};
    switch (s) {
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
        return "incomplete attachment";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
        return "missing attachment";
    case GL_FRAMEBUFFER_UNSUPPORTED:
        return "unsupported";
    default:
        return "incomplete (status " + std::to_string(s) + ")";
    }
}

Buffer::Buffer(size_t bytes, const void* data, bool dynamic) : size_(bytes) {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    handle_ = Handle<deleteBuffer>(id);
    glNamedBufferStorage(id, static_cast<GLsizeiptr>(std::max<size_t>(bytes, 1)), data,
                         dynamic ? GL_DYNAMIC_STORAGE_BIT : 0);
}

void Buffer::update(size_t offset, size_t bytes, const void* data) {
    if (bytes == 0) return;
    glNamedBufferSubData(id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

VertexArray VertexArray::create() {
    VertexArray va;
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    va.handle_ = Handle<deleteVertexArray>(id);
    return va;
}

void VertexArray::attribute(GLuint location, const Buffer& buffer, int components, size_t stride,
                            size_t offset) {
    GLuint binding = nextBinding_++;
    glVertexArrayVertexBuffer(id(), binding, buffer.id(), static_cast<GLintptr>(offset),
                              static_cast<GLsizei>(stride));
    glEnableVertexArrayAttrib(id(), location);
    glVertexArrayAttribFormat(id(), location, components, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(id(), location, binding);
}

void VertexArray::indices(const Buffer& buffer) {
    glVertexArrayElementBuffer(id(), buffer.id());
}

TimerQuery TimerQuery::create() {
    TimerQuery q;
    for (auto& h : q.queries_) {
        GLuint id = 0;
        glCreateQueries(GL_TIME_ELAPSED, 1, &id);
        h = Handle<deleteQuery>(id);
    }
    return q;
}

void TimerQuery::begin() {
    // The query about to be reused was issued two uses ago; its result is normally ready by now.
    collect(next_);
    begun_[next_] = std::chrono::steady_clock::now();
    glBeginQuery(GL_TIME_ELAPSED, queries_[next_].id());
}

void TimerQuery::end() {
    glEndQuery(GL_TIME_ELAPSED);
    issued_[next_] = true;
    next_ = 1 - next_;
}

void TimerQuery::collect(int index) {
    if (!issued_[index]) return;
    GLuint64 ns = 0;
    glGetQueryObjectui64v(queries_[index].id(), GL_QUERY_RESULT, &ns);
    issued_[index] = false;
    // The GPU cannot have spent more time than has passed since the query began. llvmpipe's first query of
    // a context reports the time since boot (about 18 hours here): such a result is dropped.
    const double ms = static_cast<double>(ns) / 1e6;
    const double wall =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begun_[index]).count();
    if (ms <= wall) lastMs_ = ms;
}

} // namespace easel::gpu
