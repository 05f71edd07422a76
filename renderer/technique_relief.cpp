// "relief": refined occlusion. A search down the view ray with no more layers than the
// shift needs, then false-position refinement inside the bracket it found:
//   n = round(min(mix(24, 8, V.z), L / 2)·layerScale) in [1, 64], L = the whole shift
//   s·|V.xy| / max(V.z, 0.1) in texels of the mip level a minified surface samples (level 0
//   divided by the pixel's footprint along its shorter screen direction): one layer per 2
//   texels of shift at most, so a head-on view marches 1–2 layers where steep marches 10;
//   Δuv = −s·V.xy / (max(V.z, 0.1)·n).
// With n > 1 the search is linear: the last layer above the surface (gap g₀ = layer − A > 0)
// and the first at or below it (g₁ ≤ 0) bracket the crossing. With n = 1 it is a parallax
// start (Kaneko et al. 2001, iterated as in Premecz 2006): from the last sample above the
// surface the next is where the ray meets the plane at that sample's height, until one lands
// at or below the surface. False-position steps (regula falsi: the secant of the bracket,
// t = g₀ / (g₀ − g₁), then the half that still brackets the crossing is kept) replace relief
// mapping's bisections (Policarpo et al. 2005): on a smooth field each one gains far more
// than a halving. Only as many as the layer is long (times layerScale): 2 when a layer spans
// more than 4 texels, 1 above 1 texel, else none; a shift within half a texel takes parallax's
// guess from the entry without any step. Then the crossing is interpolated inside the final bracket
// (Tatarchuk 2006, POM). When the first sample is already at the surface (A = 1) there is no
// bracket, the unshifted uv is exact and its texel gives the normal. Taps: at most n + 1 + 2
// heights, plus 1 normal. spec/techniques.md "relief".
#include "internal/height_technique.h"
#include "internal/techniques.h"

namespace bumpview::renderer {

namespace {

constexpr std::string_view kFragmentHooks = R"glsl(
#define RELIEF_REFINEMENTS 2
// Refinements after the search, as many as the bracket is long in texels: a secant over a
// bracket of a texel or less is already within the map's resolution.
int reliefRefinements(float bracketTexels) {
    float effort = bracketTexels * bumpLayerScale;
    return effort > 4.0 ? RELIEF_REFINEMENTS : (effort > 1.0 ? 1 : 0);
}
vec2 bumpShiftedUV(BumpSurface s) {
    bumpBeginFetches(s.uv);
    vec3 v = s.viewTangent;
#ifdef HAS_HEIGHT_MAP
    vec2 texels = vec2(textureSize(bumpHeightMap, 0));
#else
    vec2 texels = vec2(textureSize(bumpNormalMap, 0));
#endif
    vec2 shiftUV = -v.xy * bumpHeightScale / bumpClampedCosine(v);
    // The shift in texels of a minified surface's mip level: where a pixel spans more than
    // one level-0 texel in *both* screen directions, the fetches read a level blurred over
    // that many texels and finer layers resolve nothing more. The shorter gradient (in
    // level-0 texels) is taken, not GL's longer one (GL 4.6 §8.14.1), so a surface that is
    // only foreshortened (a grazing view, minified along the shift) keeps its layers.
    vec2 texelsDx = bumpUVdx * texels;
    vec2 texelsDy = bumpUVdy * texels;
    float footprint = min(dot(texelsDx, texelsDx), dot(texelsDy, texelsDy));
    float shiftTexels = length(shiftUV * texels) / (footprint > 1.0 ? sqrt(footprint) : 1.0);
    int layers = bumpLayerCountAtMost(v.z, 8, 24, shiftTexels * 0.5);
    // With one layer the search is a parallax start: the first sample is the entry (0 heights
    // marched), the next ones follow the ray to where it meets the plane at the height of the
    // last sample above the surface (exact on a plane), until one lands at or below it.
    BumpMarch m = bumpMarchDown(s.uv, shiftUV / float(layers), layers == 1 ? 0 : layers);
    bool bracketed = m.crossed;
    if (!(m.gap > 0.0) && !bracketed) return m.uv;
    // The parallax start's first step is skipped when the whole shift is within half a texel:
    // parallax's own guess from the entry is then as close as the map resolves.
    int refinements = reliefRefinements(shiftTexels / float(layers)) +
                      (bracketed || !(shiftTexels * bumpLayerScale > 0.5) ? 0 : 1);
    for (int i = 0; i <= RELIEF_REFINEMENTS; ++i) {
        if (i >= refinements) break;
        vec2 nextUV;
        float nextLayer;
        if (bracketed) {
            float t = m.previousGap / (m.previousGap - m.gap);
            nextUV = mix(m.previousUV, m.uv, t);
            nextLayer = mix(m.previousLayer, m.layer, t);
        } else {
            nextUV = m.uv + m.gap * shiftUV;
            nextLayer = m.layer - m.gap;
        }
        float nextGap = nextLayer - bumpFetchHeight(nextUV);
        if (nextGap > 0.0) {
            if (!bracketed) {
                m.uv = nextUV;
                m.layer = nextLayer;
                m.gap = nextGap;
            }
            m.previousUV = nextUV;
            m.previousLayer = nextLayer;
            m.previousGap = nextGap;
        } else {
            if (!bracketed) {
                m.previousUV = m.uv;
                m.previousLayer = m.layer;
                m.previousGap = m.gap;
                bracketed = true;
            }
            m.uv = nextUV;
            m.layer = nextLayer;
            m.gap = nextGap;
        }
    }
    if (!bracketed) return m.uv + m.gap * shiftUV;
    float t = m.previousGap / (m.previousGap - m.gap);
    return mix(m.previousUV, m.uv, t);
}
vec3 bumpPerturbedNormal(BumpSurface s, vec2 uv) { return bumpMarchedNormal(s, uv); }
float bumpShadow(BumpSurface s, vec2 uv, vec3 lightTangent) { return 1.0; }
)glsl";

}  // namespace

std::unique_ptr<Technique> makeReliefTechnique() {
    return std::make_unique<HeightTechnique>(BumpMethod::Relief, kFragmentHooks);
}

}  // namespace bumpview::renderer
