#include "renderer/offscreen_target.h"

#include <algorithm>
#include <cstring>

#include "core/assert.h"
#include "internal/gl.h"

namespace bumpview::renderer {

namespace {

template <class T>
void flipRows(std::vector<T>& pixels, int width, int height) {
    const std::size_t row = static_cast<std::size_t>(width) * 4u;
    for (int y = 0; y < height / 2; ++y) {
        std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(y * row),
                         pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                         pixels.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row));
    }
}

}  // namespace

OffscreenTarget::OffscreenTarget(int width, int height, TargetFormat format)
    : width_{width}, height_{height}, format_{format} {
    BUMPVIEW_ASSERT(width > 0 && height > 0, "renderer::OffscreenTarget(): size must be positive");
    glNamedRenderbufferStorage(color_.id(), format == TargetFormat::Rgba32F ? GL_RGBA32F : GL_RGBA8, width, height);
    glNamedRenderbufferStorage(depth_.id(), GL_DEPTH24_STENCIL8, width, height);
    glNamedFramebufferRenderbuffer(framebuffer_.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
    glNamedFramebufferRenderbuffer(framebuffer_.id(), GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
    BUMPVIEW_ASSERT(glCheckNamedFramebufferStatus(framebuffer_.id(), GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE,
                    "renderer::OffscreenTarget(): framebuffer incomplete");
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, width_, height_);
}

void OffscreenTarget::clear(float r, float g, float b, float a) const {
    bind();
    glClearColor(r, g, b, a);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

std::vector<std::uint8_t> OffscreenTarget::readRgba8() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
    return readFramebufferRgba8(width_, height_);
}

std::vector<float> OffscreenTarget::readRgbaFloat() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
    std::vector<float> pixels(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4u);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, pixels.data());
    flipRows(pixels, width_, height_);
    return pixels;
}

std::vector<std::uint8_t> readFramebufferRgba8(int width, int height) {
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    flipRows(pixels, width, height);
    return pixels;
}

}  // namespace bumpview::renderer
