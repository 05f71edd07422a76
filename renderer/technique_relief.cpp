// "relief": refined occlusion. A search down the view ray with no more layers than the
// shift needs, then false-position refinement inside the bracket it found:
//   n = round(min(mix(24, 8, V.z), L / 2)·layerScale) in [1, 64], L = the whole shift
//   s·|V.xy| / max(V.z, 0.1) in texels of the level of a minified pixel's footprint along its
//   shorter screen direction (level 0 texels divided by that footprint): one layer per 2
//   texels of shift at most, so a head-on view marches 1–2 layers where steep marches 10;
//   Δuv = −s·V.xy / (max(V.z, 0.1)·n).
// Every height fetch, and the normal fetch, reads one mip level (textureLod at GL's level of
// detail rounded down): bilinear where textureGrad would blend two levels on a minified surface.
// With n > 1 the search is linear: the last layer above the surface (gap g₀ = layer − A > 0)
// and the first at or below it (g₁ ≤ 0) bracket the crossing. With n = 1 it is a parallax
// start (Kaneko et al. 2001, iterated as in Premecz 2006): from the last sample above the
// surface the next is where the ray meets the plane at that sample's height, until one lands
// at or below the surface. False-position steps (regula falsi: the secant of the bracket,
// t = g₀ / (g₀ − g₁), then the half that still brackets the crossing is kept) replace relief
// mapping's bisections (Policarpo et al. 2005): on a smooth field each one gains far more
// than a halving. Only as many as the layer is long (times layerScale): 2 when a layer spans
// more than 4 texels, 1 above 1 texel, else none; the parallax start adds one step of its own,
// except on a minified surface (footprint > 1 texel) or for a shift within half a texel, which
// takes parallax's guess from the entry without any step. Then the crossing is interpolated inside the final bracket
// (Tatarchuk 2006, POM). When the first sample is already at the surface (A = 1) there is no
// bracket, the unshifted uv is exact and its texel gives the normal; so does the last sample's
// texel wherever the result lies within half a pixel and half a level texel of it. Taps: at
// most n + 1 + 2 heights, plus 1 normal. spec/techniques.md "relief".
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
// The ray parameter of the last height fetch. Its texel gives the result's normal where the
// result lies within half a pixel and half a texel of the march level of that sample (exactly
// on it: the entry at the surface, A = 1, or a bracket ending on the surface; or a shift
// smaller than that): no fetch resolves more there.
float reliefLastT = 0.0;
bool reliefNormalFromLastTexel = false;
// The false-position point of the bracket (above, g₀ > 0), (below, g₁ ≤ 0) on the ray:
// exactly `below` when g₁ = 0.
float reliefCrossing(float above, float aboveGap, float below, float belowGap) {
    float fraction = aboveGap / (aboveGap - belowGap);
    return fraction >= 1.0 ? below : above + (below - above) * fraction;
}
vec2 bumpShiftedUV(BumpSurface s) {
    // The march's level and footprint (bumpBeginMarch): every height fetch and the normal
    // fetch read one mip level, and the shift counts in texels of a minified surface's level.
    bumpBeginMarch(s.uv);
    vec3 v = s.viewTangent;
    vec2 shiftUV = -v.xy * bumpHeightScale / bumpClampedCosine(v);
    float shiftLength = length(shiftUV * bumpMapTexels);
    float shiftTexels = bumpShiftTexels(shiftUV);
    // Half a texel of the march level and half a pixel (along the shorter direction), in level-0 texels.
    float reuseTexels = 0.5 * min(exp2(bumpMarchLevel), sqrt(bumpFootprint2));
    int layers = bumpLayerCountAtMost(v.z, 8, 24, shiftTexels * 0.5);
    bool linear = layers > 1;
    // Every sample lies on the ray: depth fraction t, uv = entry + t·shiftUV, layer 1 − t,
    // gap g = layer − A. (above, aboveGap): the last sample above the surface (g > 0);
    // (below, belowGap): the first at or below it, once `bracketed`.
    float above = 0.0;
    float aboveGap = 1.0 - bumpFetchMarchHeight(s.uv);
    float below = 1.0;
    float belowGap = 0.0;
    bool bracketed = false;
    // Steps after the linear search (with n = 1: all steps, the parallax start's included);
    // the parallax start's first step is skipped when the whole shift is within half a texel,
    // where parallax's own guess from the entry is as close as the map resolves, and on a
    // minified surface, where a texel of the level is about a pixel (fewer refinements there).
    int steps = reliefRefinements(shiftTexels / float(layers)) +
                (linear || bumpMinified() || !(shiftTexels * bumpLayerScale > 0.5) ? 0 : 1);
    // One loop for the linear search and the refinements: llvmpipe runs a loop until every
    // pixel of its SIMD block is done, so one loop costs the block max(k + r) passes, two
    // loops max(k) + max(r). At most layers + 1 + RELIEF_REFINEMENTS passes.
    for (int i = 1; i <= BUMP_MAX_LAYERS + RELIEF_REFINEMENTS + 1; ++i) {
        bool searching = linear && !bracketed;
        if (!(aboveGap > 0.0) || (!searching && steps <= 0)) break;
        // The linear search's layer i; the parallax step, where the ray meets the plane at
        // the height of the last sample above; or the false-position step of the bracket.
        float t = searching ? float(i) / float(layers)
                            : (bracketed ? reliefCrossing(above, aboveGap, below, belowGap) : above + aboveGap);
        float gap = (1.0 - t) - bumpFetchMarchHeight(s.uv + t * shiftUV);
        reliefLastT = t;
        if (!searching) --steps;
        if (gap > 0.0) {
            above = t;
            aboveGap = gap;
        } else {
            below = t;
            belowGap = gap;
            bracketed = true;
        }
    }
    // Interpolated inside the final bracket (POM); without one, parallax's guess from the last
    // sample above (0 at the entry when it is at the surface).
    float t = bracketed ? reliefCrossing(above, aboveGap, below, belowGap) : above + max(aboveGap, 0.0);
    reliefNormalFromLastTexel = t == reliefLastT || abs(t - reliefLastT) * shiftLength <= reuseTexels;
    return t > 0.0 ? s.uv + t * shiftUV : s.uv;
}
vec3 bumpPerturbedNormal(BumpSurface s, vec2 uv) {
#ifdef HAS_HEIGHT_MAP
    return bumpMappedNormal(s, uv);
#else
    // A loop of at most one pass where an if would do: llvmpipe (Mesa 22.3) runs both sides of
    // an if for its whole SIMD block, but skips a loop that no pixel of the block enters, so a
    // block whose pixels all reuse their last texel (flat tops, small shifts) makes no normal
    // fetch. The fetch reads the march's level, as the reused texel does.
    vec4 texel = bumpLastTexel;
    for (int i = reliefNormalFromLastTexel ? 1 : 0; i < 1; ++i) texel = bumpFetchMarchNormalTexel(uv);
    return bumpDecodedNormal(s, texel);
#endif
}
float bumpShadow(BumpSurface s, vec2 uv, vec3 lightTangent) { return 1.0; }
)glsl";

}  // namespace

std::unique_ptr<Technique> makeReliefTechnique() {
    return std::make_unique<HeightTechnique>(BumpMethod::Relief, kFragmentHooks);
}

}  // namespace bumpview::renderer
