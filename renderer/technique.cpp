#include "renderer/technique.h"

#include "internal/height_technique.h"
#include "internal/techniques.h"

namespace bumpview::renderer {

namespace {

std::unique_ptr<Technique> makeTechniqueWithDefaults(BumpMethod method, const TechniqueOptions& options) {
    switch (method) {
        case BumpMethod::Normal: return makeNormalTechnique();
        case BumpMethod::Parallax: return makeParallaxTechnique();
        case BumpMethod::ParallaxLimited: return makeParallaxLimitedTechnique();
        case BumpMethod::Steep: return makeSteepTechnique();
        case BumpMethod::SteepShadow: return makeSteepShadowTechnique(options);
        case BumpMethod::Relief: return makeReliefTechnique();
        case BumpMethod::CastleSteep: return makeCastleSteepTechnique();
        case BumpMethod::Emboss: return makeEmbossTechnique(options);
        case BumpMethod::Dot3: return makeDot3Technique();
        case BumpMethod::Dot3CubeMap: return makeDot3CubeMapTechnique();
        case BumpMethod::Displace: return makeDisplaceTechnique();
        case BumpMethod::None: return nullptr;
    }
    return nullptr;
}

}  // namespace

std::unique_ptr<Technique> makeTechnique(BumpMethod method, const TechniqueOptions& options) {
    std::unique_ptr<Technique> technique = makeTechniqueWithDefaults(method, options);
    if (auto* height = dynamic_cast<HeightTechnique*>(technique.get())) height->setLayerScale(options.layerScale);
    return technique;
}

bool isImplemented(BumpMethod method) { return method == BumpMethod::None || makeTechnique(method) != nullptr; }

}  // namespace bumpview::renderer
