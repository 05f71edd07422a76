// "steep": steep parallax mapping (McGuire & McGuire 2005), i.e. the linear search
// of parallax occlusion mapping without its interpolation. The view ray enters at
// the polygon (layer 1, unshifted uv) and descends in n equal layers,
//   n = round(mix(30, 10, V.z)),  Δuv = −s·V.xy / (max(V.z, 0.1)·n),
// stopping at the first layer at or below the surface; that layer's uv is the result.
// Same layer counts as Castle (REFERENCE.md §2.4) on a magnified surface; on a minified one
// (a pixel over more than one texel in both directions) the heights come from one mip level
// and n is at most the level's texels the shift crosses. The other differences are the V.z
// clamp, the hard loop cap, explicit-level fetches, and the normal (and every texture)
// sampled at the shifted uv. Taps: at most n + 1 heights, plus 1 normal.
#include "internal/height_technique.h"
#include "internal/techniques.h"

namespace bumpview::renderer {

namespace {

constexpr std::string_view kFragmentHooks = R"glsl(
vec2 bumpShiftedUV(BumpSurface s) {
    bumpBeginMarch(s.uv);
    return bumpMarchView(s, 10, 30).uv;
}
vec3 bumpPerturbedNormal(BumpSurface s, vec2 uv) { return bumpLastSampleNormal(s, uv); }
float bumpShadow(BumpSurface s, vec2 uv, vec3 lightTangent) { return 1.0; }
)glsl";

}  // namespace

std::unique_ptr<Technique> makeSteepTechnique() {
    return std::make_unique<HeightTechnique>(BumpMethod::Steep, kFragmentHooks);
}

}  // namespace bumpview::renderer
