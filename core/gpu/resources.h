#pragma once
// Move-only RAII wrappers for OpenGL objects. A default-constructed object is empty and safe to destroy
// without a context; destroying a non-empty object deletes the GL name.
#include "gpu/gl.h"

#include <glm/glm.hpp>

#include <chrono>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace easel::gpu {

template <void (*Delete)(GLuint)> class Handle {
  public:
    Handle() = default;
    explicit Handle(GLuint id) : id_(id) {}
    ~Handle() { reset(); }
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) Delete(id_);
        id_ = 0;
    }
    GLuint release() { return std::exchange(id_, 0); }

  private:
    GLuint id_ = 0;
};

void deleteTexture(GLuint id);
void deleteFramebuffer(GLuint id);
void deleteBuffer(GLuint id);
void deleteVertexArray(GLuint id);
void deleteProgram(GLuint id);
void deleteShader(GLuint id);
void deleteQuery(GLuint id);

// Texture formats the renderer uses, with their sizes for memory accounting.
enum class Format { RGBA8, RGBA16F, RGBA32F, RG16F, RG32F, R16F, R32F, Depth32F };
GLenum internalFormat(Format f);
size_t bytesPerPixel(Format f);
bool isFloatFormat(Format f);
const char* formatName(Format f);
// The largest texture width or height the current context allows (GL_MAX_TEXTURE_SIZE).
int maxTextureSize();

class Texture2D {
  public:
    Texture2D() = default;
    Texture2D(int width, int height, Format format, bool linearFilter = true, int levels = 1);
    GLuint id() const { return handle_.id(); }
    int width() const { return width_; }
    int height() const { return height_; }
    Format format() const { return format_; }
    size_t bytes() const {
        return static_cast<size_t>(width_) * static_cast<size_t>(height_) * bytesPerPixel(format_);
    }
    explicit operator bool() const { return static_cast<bool>(handle_); }
    void upload(const void* data, GLenum dataFormat, GLenum dataType, int level = 0);
    void setWrap(GLenum wrap);
    void setFilter(GLenum minFilter, GLenum magFilter);
    void bind(int unit) const { glBindTextureUnit(static_cast<GLuint>(unit), handle_.id()); }
    // Reads the whole level 0 as float RGBA, row 0 at the bottom (GL convention), in bands of whole rows
    // of at most maxBytesPerCall (at least one row): a single call's size is a GLsizei.
    std::vector<float> readRGBA(size_t maxBytesPerCall = size_t{1} << 30) const;

  private:
    void readRows(GLenum dataFormat, GLenum dataType, size_t bytesPerTexel, void* out,
                  size_t maxBytesPerCall) const;
    Handle<deleteTexture> handle_;
    int width_ = 0, height_ = 0;
    Format format_ = Format::RGBA8;
};

// A size^3 RGBA32F lookup table, linearly filtered, clamped at its edges (colour transforms).
class Texture3D {
  public:
    Texture3D() = default;
    // `rgba`: size^3 texels, red varying fastest.
    Texture3D(int size, const std::vector<float>& rgba);
    GLuint id() const { return handle_.id(); }
    int size() const { return size_; }
    explicit operator bool() const { return static_cast<bool>(handle_); }
    void bind(int unit) const { glBindTextureUnit(static_cast<GLuint>(unit), handle_.id()); }

  private:
    Handle<deleteTexture> handle_;
    int size_ = 0;
};

class Framebuffer {
  public:
    Framebuffer() = default;
    static Framebuffer create();
    GLuint id() const { return handle_.id(); }
    explicit operator bool() const { return static_cast<bool>(handle_); }
    void attachColor(int index, const Texture2D& tex);
    void attachDepth(const Texture2D& tex);
    void setDrawBuffers(int count);
    // Empty string when complete, else the status name.
    std::string status() const;
    void bind() const { glBindFramebuffer(GL_FRAMEBUFFER, handle_.id()); }

  private:
    Handle<deleteFramebuffer> handle_;
};

class Buffer {
  public:
    Buffer() = default;
    // Immutable-size storage that may be updated in ranges (dynamic).
    Buffer(size_t bytes, const void* data, bool dynamic = true);
    GLuint id() const { return handle_.id(); }
    size_t size() const { return size_; }
    explicit operator bool() const { return static_cast<bool>(handle_); }
    void update(size_t offset, size_t bytes, const void* data);

  private:
    Handle<deleteBuffer> handle_;
    size_t size_ = 0;
};

class VertexArray {
  public:
    VertexArray() = default;
    static VertexArray create();
    GLuint id() const { return handle_.id(); }
    explicit operator bool() const { return static_cast<bool>(handle_); }
    // Attribute `location` reads `components` floats from `buffer` with the given stride.
    void attribute(GLuint location, const Buffer& buffer, int components, size_t stride, size_t offset = 0);
    void indices(const Buffer& buffer);
    void bind() const { glBindVertexArray(handle_.id()); }

  private:
    Handle<deleteVertexArray> handle_;
    GLuint nextBinding_ = 0;
};

// GPU timer query pair read back a frame later so that timing never stalls the pipeline.
class TimerQuery {
  public:
    TimerQuery() = default;
    static TimerQuery create();
    void begin();
    void end();
    // Milliseconds of the last collected measurement (from two uses ago); negative when none yet.
    double lastMs() const { return lastMs_; }

  private:
    void collect(int index);
    Handle<deleteQuery> queries_[2];
    std::chrono::steady_clock::time_point begun_[2]{};
    int next_ = 0;
    double lastMs_ = -1.0;
    bool issued_[2] = {false, false};
};

} // namespace easel::gpu
