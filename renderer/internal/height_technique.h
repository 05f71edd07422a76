#pragma once

#include <string>
#include <string_view>

#include "internal/gl.h"
#include "internal/shader_sources.h"
#include "renderer/program_cache.h"
#include "renderer/technique.h"

namespace bumpview::renderer {

/// The common part of the height-field techniques (technique_parallax*.cpp,
/// technique_steep*.cpp, technique_relief.cpp, technique_castle_steep.cpp): they need
/// what "normal" needs (tangents on the bump set) and differ only in their fragment
/// hooks, which follow the shared renderer/shaders/height_march.glsl.
/// heightMapScale and normalScale stay uniforms (bumpHeightScale, bumpNormalScale).
class HeightTechnique : public Technique {
public:
    /// `hooks`: GLSL defining bumpShiftedUV, bumpPerturbedNormal and bumpShadow; it may
    /// use everything height_march.glsl defines.
    HeightTechnique(BumpMethod method, std::string_view hooks)
        : method_{method}, hooks_{std::string(shaderSource("height_march.glsl")) + std::string(hooks)} {}

    BumpMethod method() const override { return method_; }

    geometry::Requirements requirements(const scene::ShapeInstance& shape,
                                        geometry::Requirements base) const override {
        base.normals = true;
        base.tangents = true;
        base.tangentSet = shape.bump.texCoordSet;
        if (base.texCoordSets <= shape.bump.texCoordSet) base.texCoordSets = shape.bump.texCoordSet + 1;
        return base;
    }

    bool key(const scene::ShapeInstance&, ShaderKey&) const override { return true; }

    std::string_view fragmentHooks() const override { return hooks_; }
    void bind(const DrawContext& context) const override {
        glUniform1f(context.program->uniform("bumpLayerScale"), layerScale_);
        glUniform1f(context.program->uniform("bumpHeadroom"), 1.0f - context.maxHeight);
    }
    /// TechniqueOptions::layerScale; a uniform, so changing it compiles nothing.
    void setLayerScale(float scale) { layerScale_ = scale; }

private:
    BumpMethod method_;
    std::string hooks_;
    float layerScale_ = 1.0f;
};

}  // namespace bumpview::renderer
