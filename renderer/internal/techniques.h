#pragma once

#include <memory>

#include "renderer/technique.h"

namespace bumpview::renderer {

// One factory per technique file (renderer/technique_<name>.cpp). To add a
// technique: declare its factory here, add its case to makeTechnique() in
// technique.cpp and its file to renderer/CMakeLists.txt.
std::unique_ptr<Technique> makeNormalTechnique();
std::unique_ptr<Technique> makeParallaxTechnique();
std::unique_ptr<Technique> makeParallaxLimitedTechnique();
std::unique_ptr<Technique> makeSteepTechnique();
std::unique_ptr<Technique> makeSteepShadowTechnique(const TechniqueOptions& options);
std::unique_ptr<Technique> makeReliefTechnique();
std::unique_ptr<Technique> makeCastleSteepTechnique();
std::unique_ptr<Technique> makeEmbossTechnique(const TechniqueOptions& options);
std::unique_ptr<Technique> makeDot3Technique();
std::unique_ptr<Technique> makeDot3CubeMapTechnique();
std::unique_ptr<Technique> makeDisplaceTechnique();

}  // namespace bumpview::renderer
