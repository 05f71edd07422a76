#pragma once

#include <cstdint>
#include <vector>

#include "renderer/gl_objects.h"

namespace bumpview::renderer {

/// Pixel format of an offscreen colour buffer.
enum class TargetFormat : std::uint8_t {
    Rgba8,    ///< For PNG output.
    Rgba32F,  ///< GL_RGBA32F: shader results before quantisation (tests check for NaN/Inf).
};

/// A framebuffer object with one colour buffer and a 24-bit depth / 8-bit stencil
/// buffer. Expects: a current context for every call, including destruction.
class OffscreenTarget {
public:
    OffscreenTarget(int width, int height, TargetFormat format = TargetFormat::Rgba8);
    int width() const { return width_; }
    int height() const { return height_; }
    TargetFormat format() const { return format_; }
    /// Binds it as the draw and read framebuffer, with a matching viewport.
    void bind() const;
    /// Binds it and clears colour to (r, g, b, a) and depth to 1.
    void clear(float r, float g, float b, float a = 1.0f) const;
    /// RGBA, 8 bits per channel, row 0 at the TOP (image order, ready for a PNG).
    std::vector<std::uint8_t> readRgba8() const;
    /// RGBA floats, row 0 at the TOP.
    std::vector<float> readRgbaFloat() const;

private:
    int width_;
    int height_;
    TargetFormat format_;
    gl::Framebuffer framebuffer_;
    gl::Renderbuffer color_;
    gl::Renderbuffer depth_;
};

/// Reads the currently bound read framebuffer (e.g. OSMesa's or a window's default one)
/// as RGBA8, row 0 at the TOP. Expects: a current context.
std::vector<std::uint8_t> readFramebufferRgba8(int width, int height);

}  // namespace bumpview::renderer
