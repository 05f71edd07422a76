#include "renderer/overlay.h"

#include <cstdint>
#include <string>
#include <vector>

#include "imaging/image.h"
#include "internal/gl.h"
#include "internal/shader_sources.h"
#include "renderer/gl_objects.h"
#include "renderer/program_cache.h"

namespace bumpview::renderer {

struct Overlay::Impl {
    explicit Impl(core::DiagnosticSink& sink) : programs{sink} {}
    ProgramCache programs;
    gl::VertexArray emptyVertexArray;  // the rectangle's corners come from gl_VertexID
    gl::Texture texture;
    int width = 0;
    int height = 0;
};

Overlay::Overlay(core::DiagnosticSink& sink) : impl_{std::make_unique<Impl>(sink)} {}

Overlay::~Overlay() = default;

void Overlay::setImage(const imaging::Image& image) {
    Impl& impl = *impl_;
    impl.width = image.width();
    impl.height = image.height();
    impl.texture = gl::Texture{};
    if (image.empty()) return;
    // RGBA8: grey is spread to RGB, a missing alpha is opaque.
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(impl.width) * impl.height * 4);
    const int channels = image.channels();
    const bool hasAlpha = channels == 2 || channels == 4;
    std::size_t out = 0;
    for (int y = 0; y < impl.height; ++y)
        for (int x = 0; x < impl.width; ++x) {
            for (int c = 0; c < 3; ++c) bytes[out++] = imaging::quantize8(image.at(x, y, channels < 3 ? 0 : c));
            bytes[out++] = hasAlpha ? imaging::quantize8(image.at(x, y, channels - 1)) : 255;
        }
    impl.texture = gl::Texture(GL_TEXTURE_2D);
    const GLuint id = impl.texture.id();
    glTextureStorage2D(id, 1, GL_RGBA8, impl.width, impl.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(id, 0, 0, 0, impl.width, impl.height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    // Drawn unscaled at whole pixels: nearest keeps the text sharp.
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void Overlay::draw(int viewportWidth, int viewportHeight, int margin) const {
    const Impl& impl = *impl_;
    if (impl.texture.id() == 0 || viewportWidth <= 0 || viewportHeight <= 0) return;
    ShaderKey key;
    key.program = ProgramKind::Overlay;
    const CompiledProgram* program = impl_->programs.get(key, [] {
        return std::vector<StageSource>{{ShaderStage::Vertex, std::string(shaderSource("overlay.vert.glsl"))},
                                        {ShaderStage::Fragment, std::string(shaderSource("overlay.frag.glsl"))}};
    });
    if (program == nullptr) return;
    auto ndcX = [&](int pixel) { return 2.0f * static_cast<float>(pixel) / static_cast<float>(viewportWidth) - 1.0f; };
    auto ndcY = [&](int pixelFromTop) {
        return 1.0f - 2.0f * static_cast<float>(pixelFromTop) / static_cast<float>(viewportHeight);
    };
    glUseProgram(program->id());
    glUniform4f(program->uniform("rectNdc"), ndcX(margin), ndcY(margin + impl.height), ndcX(margin + impl.width),
                ndcY(margin));
    glBindTextureUnit(0, impl.texture.id());
    glUniform1i(program->uniform("overlayImage"), 0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBindVertexArray(impl.emptyVertexArray.id());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glUseProgram(0);
}

}  // namespace bumpview::renderer
