// "relief": refined occlusion. A linear search down the view ray with no more layers than
// the shift needs, then false-position refinement inside the bracket it found:
//   n = round(min(mix(24, 8, V.z), L / 2)·layerScale) in [1, 64], L = the whole shift
//   s·|V.xy| / max(V.z, 0.1) in texels of the height map (level 0): one layer per 2 texels
//   of shift at most, so a head-on view marches 1–2 layers where steep marches 10;
//   Δuv = −s·V.xy / (max(V.z, 0.1)·n).
// The last layer above the surface (gap g₀ = layer − A > 0) and the first at or below it
// (g₁ ≤ 0) bracket the crossing. Two false-position steps (regula falsi: the secant of the
// bracket, t = g₀ / (g₀ − g₁), then the half that still brackets the crossing is kept)
// replace relief mapping's bisections (Policarpo et al. 2005): on a smooth field each one
// gains far more than a halving. Only as many as the layer is long: 2 when a layer spans
// more than 4 texels, 1 above 1 texel, else none. Then the crossing is interpolated inside
// the final bracket (Tatarchuk 2006, POM). When the first sample is already at the surface
// (A = 1) there is no bracket and the unshifted uv is exact. Taps: at most n + 1 + 2
// heights, plus 1 normal.
#include "internal/height_technique.h"
#include "internal/techniques.h"

namespace bumpview::renderer {

namespace {

constexpr std::string_view kFragmentHooks = R"glsl(
#define RELIEF_REFINEMENTS 2
vec2 bumpShiftedUV(BumpSurface s) {
    bumpBeginFetches(s.uv);
    vec3 v = s.viewTangent;
#ifdef HAS_HEIGHT_MAP
    vec2 texels = vec2(textureSize(bumpHeightMap, 0));
#else
    vec2 texels = vec2(textureSize(bumpNormalMap, 0));
#endif
    vec2 shiftUV = -v.xy * bumpHeightScale / bumpClampedCosine(v);
    float needed = length(shiftUV * texels) * 0.5;
    int layers = bumpLayerCountAtMost(v.z, 8, 24, needed);
    BumpMarch m = bumpMarchDown(s.uv, shiftUV / float(layers), layers);
    if (!m.crossed) return m.uv;
    // Refine only as far as the layer is long: a secant over a bracket of a texel or less is
    // already within the map's resolution.
    float layerTexels = length(shiftUV * texels) / float(layers);
    int refinements = layerTexels > 4.0 ? RELIEF_REFINEMENTS : (layerTexels > 1.0 ? 1 : 0);
    for (int i = 0; i < RELIEF_REFINEMENTS; ++i) {
        if (i >= refinements) break;
        float t = m.previousGap / (m.previousGap - m.gap);
        vec2 middleUV = mix(m.previousUV, m.uv, t);
        float middleLayer = mix(m.previousLayer, m.layer, t);
        float middleGap = middleLayer - bumpFetchHeight(middleUV);
        if (middleGap > 0.0) {
            m.previousUV = middleUV;
            m.previousLayer = middleLayer;
            m.previousGap = middleGap;
        } else {
            m.uv = middleUV;
            m.layer = middleLayer;
            m.gap = middleGap;
        }
    }
    float t = m.previousGap / (m.previousGap - m.gap);
    return mix(m.previousUV, m.uv, t);
}
vec3 bumpPerturbedNormal(BumpSurface s, vec2 uv) { return bumpMappedNormal(s, uv); }
float bumpShadow(BumpSurface s, vec2 uv, vec3 lightTangent) { return 1.0; }
)glsl";

}  // namespace

std::unique_ptr<Technique> makeReliefTechnique() {
    return std::make_unique<HeightTechnique>(BumpMethod::Relief, kFragmentHooks);
}

}  // namespace bumpview::renderer
