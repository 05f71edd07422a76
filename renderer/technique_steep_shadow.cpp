// "steep-shadow": "steep" plus self-shadowing. From the point the view march found
// (uv*, surface height A* = A(uv*)) the technique decides, for every light that lights the
// shape (the renderer calls bumpShadow per light with N·L > 0, with L in tangent space),
// whether the ray towards the light rises above the height field. With the slope of that ray
// c/|L.xy| (c = max(L.z, 0.1), height per uv unit, heights scaled by s), a point at distance
// d along it is blocked when A(uv* + d·L.xy/|L.xy|) > A* + d·c/(s·|L.xy|). Two ways
// (TechniqueOptions::shadowMethod, spec/techniques.md "steep-shadow"):
//  - horizon (default): the height field's horizon S_k, the steepest rise per level-0 texel
//    to any texel ahead in direction k·45° (imaging/horizon.h), precomputed once per map and
//    mip level into a four-layer RGB8 array, layer q holding the three directions around
//    quadrant q (√S stored; TextureCache::horizon). Blocked when s·|t|·S(φ) > c, t = L.xy in
//    level-0 texels, φ its angle; S(φ) interpolates the two neighbouring directions with the
//    weights that are exact for a straight wall, S(φ) = (S_k·sin(k₁ − φ) + S_k₁·sin(φ − k)) /
//    sin 45°, read half a texel behind the point. One fetch per lit light, at the view march's
//    mip level.
//  - march (McGuire & McGuire 2005, §4): m = round(mix(24, 8, L.z)) steps up from A*,
//    Δh = (1 − A*)/m, Δuv = s·L.xy·Δh / c; blocked when some step i in 1..m−1 has
//    A(uv* + i·Δuv) > A* + i·Δh (step m is at the polygon, which nothing rises above). It
//    reads the view march's mip level but keeps its m steps on a minified surface (fewer
//    lose shadow edges). At most m − 1 heights per lit light.
// The factor (0 or 1) multiplies that light's diffuse and specular only, never ambient or
// other lights; Castle halves the whole colour when light 0 is blocked (REFERENCE.md §2.6).
// L.z ≤ 0: the light is below the polygon's plane, so the surface itself blocks it (factor 0).
// techniqueBits: 1 = march.
#include <string>

#include "internal/height_technique.h"
#include "internal/techniques.h"

namespace bumpview::renderer {

namespace {

constexpr std::string_view kViewHooks = R"glsl(
float bumpHitHeight = 1.0;  // A at the uv the view march found

vec2 bumpShiftedUV(BumpSurface s) {
    bumpBeginMarch(s.uv);
    BumpHit hit = bumpMarchView(s, 10, 30);
    bumpHitHeight = hit.height;
    return hit.uv;
}
vec3 bumpPerturbedNormal(BumpSurface s, vec2 uv) { return bumpLastSampleNormal(s, uv); }
)glsl";

constexpr std::string_view kHorizonShadow = R"glsl(
uniform sampler2DArray bumpHorizonMap;
uniform float bumpHorizonLevelOffset;  // the height map's level that the horizon's level 0 stands for

float bumpShadow(BumpSurface s, vec2 uv, vec3 lightTangent) {
    float length2 = dot(lightTangent, lightTangent);
    if (!(length2 > 1e-12)) return 1.0;
    if (lightTangent.z <= 0.0) return 0.0;
    // Nothing is normalised: with L = lightTangent/|lightTangent| and t = L.xy in level-0 texels,
    // the test s·|t|·S(φ) > max(L.z, 0.1) times |lightTangent| is the one below, whose left side
    // is linear in the unnormalised run (the weights are).
    vec2 run = lightTangent.xy * bumpMapTexels;
    float run2 = dot(run, run);
    // The quadrant q of the run's angle φ, and r = the run turned by −q·90° (both ≥ 0):
    // layer q holds directions 2q, 2q + 1, 2q + 2, i.e. r's angles 0°, 45°, 90°.
    float q;
    vec2 r;
    if (run.y >= 0.0) {
        if (run.x > 0.0) { q = 0.0; r = run; } else { q = 1.0; r = vec2(run.y, -run.x); }
    } else {
        if (run.x < 0.0) { q = 2.0; r = -run; } else { q = 3.0; r = vec2(-run.y, run.x); }
    }
    // S is read half a texel of the march level behind the point (away from the light): each
    // texel's S is relative to its own centre's height, so on a ramp rising towards the light the
    // bilinear S between the low and the high centre is too low, while the centre behind sees the ramp.
    vec2 behind = uv - run * (0.5 * exp2(bumpMarchLevel) * inversesqrt(max(run2, 1e-20))) / bumpMapTexels;
    ++bumpTaps;
    vec3 e = textureLod(bumpHorizonMap, vec3(behind, q), max(bumpMarchLevel - bumpHorizonLevelOffset, 0.0)).rgb;
    // |t|·S(φ) = |t|·(S_j·sin(φ_j+1 − φ) + S_j+1·sin(φ − φ_j)) / sin 45° for φ's neighbours j, j + 1:
    // below 45° (r.x > r.y) |r|·sin(45° − φ) = (r.x − r.y)/√2 and |r|·sin φ = r.y, above it
    // |r|·sin(90° − φ) = r.x and |r|·sin(φ − 45°) = (r.y − r.x)/√2. S = e² (the map stores √S).
    vec3 w = vec3(max(r.x - r.y, 0.0), 1.41421356 * min(r.x, r.y), max(r.y - r.x, 0.0));
    float rise = bumpHeightScale * dot(e * e, w);
    return rise > max(lightTangent.z, BUMP_MIN_COSINE * sqrt(length2)) ? 0.0 : 1.0;
}
)glsl";

constexpr std::string_view kMarchShadow = R"glsl(
float bumpShadow(BumpSurface s, vec2 uv, vec3 lightTangent) {
    float length2 = dot(lightTangent, lightTangent);
    if (!(length2 > 1e-12)) return 1.0;
    vec3 l = lightTangent * inversesqrt(length2);
    if (l.z <= 0.0) return 0.0;
    float rise = 1.0 - bumpHitHeight;
    if (!(rise > 0.0)) return 1.0;
    vec2 shiftUV = l.xy * (bumpHeightScale * rise / bumpClampedCosine(l));
    int steps = bumpLayerCount(l.z, 8, 24);
    float stepHeight = rise / float(steps);
    vec2 stepUV = shiftUV / float(steps);
    for (int i = 1; i < BUMP_MAX_LAYERS; ++i) {
        if (i >= steps) break;
        if (bumpFetchMarchHeight(uv + float(i) * stepUV) > bumpHitHeight + float(i) * stepHeight) return 0.0;
    }
    return 1.0;
}
)glsl";

constexpr std::uint8_t kMarchBit = 1;

class SteepShadowTechnique final : public HeightTechnique {
public:
    explicit SteepShadowTechnique(ShadowMethod shadow)
        : HeightTechnique(BumpMethod::SteepShadow,
                          std::string(kViewHooks) + std::string(shadow == ShadowMethod::March ? kMarchShadow : kHorizonShadow)),
          shadow_{shadow} {}

    bool key(const scene::ShapeInstance&, ShaderKey& key) const override {
        if (shadow_ == ShadowMethod::March) key.techniqueBits |= kMarchBit;
        return true;
    }
    bool usesHorizonMap() const override { return shadow_ == ShadowMethod::Horizon; }
    void bind(const DrawContext& context) const override {
        HeightTechnique::bind(context);
        if (shadow_ != ShadowMethod::Horizon) return;
        glBindTextureUnit(kFirstTechniqueUnit, context.horizonMap);
        glUniform1i(context.program->uniform("bumpHorizonMap"), kFirstTechniqueUnit);
        glUniform1f(context.program->uniform("bumpHorizonLevelOffset"), static_cast<float>(context.horizonLevelOffset));
    }

private:
    ShadowMethod shadow_;
};

constexpr std::string_view kShadowNames[] = {"horizon", "march"};

}  // namespace

std::string_view shadowMethodName(ShadowMethod method) { return kShadowNames[static_cast<std::size_t>(method)]; }

std::optional<ShadowMethod> shadowMethodFromName(std::string_view name) {
    for (std::size_t i = 0; i < std::size(kShadowNames); ++i)
        if (kShadowNames[i] == name) return static_cast<ShadowMethod>(i);
    return std::nullopt;
}

std::unique_ptr<Technique> makeSteepShadowTechnique(const TechniqueOptions& options) {
    return std::make_unique<SteepShadowTechnique>(options.shadowMethod);
}

}  // namespace bumpview::renderer
