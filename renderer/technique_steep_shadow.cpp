// "steep-shadow": "steep" plus self-shadowing. From the point the view march found
// (uv*, surface height A* = A(uv*)) the technique decides, for every light that lights the
// shape (the renderer calls bumpShadow per light with N·L > 0, with L in tangent space),
// whether the ray towards the light rises above the height field. With the slope of that ray
// c/|L.xy| (c = max(L.z, 0.1), height per uv unit, heights scaled by s), a point at distance
// d along it is blocked when A(uv* + d·L.xy/|L.xy|) > A* + d·c/(s·|L.xy|). Two ways
// (TechniqueOptions::shadowMethod, spec/techniques.md "steep-shadow"):
//  - horizon (default): the height field's horizon S(φ), the steepest rise per level-0 texel
//    to any texel ahead in direction φ (imaging/horizon.h), precomputed once per map and mip
//    level for the 16 directions j·22.5° and read half a texel behind the point, one layer of
//    the RGBA8 array TextureCache::horizon each, next to the normal and the height. Blocked
//    when s·|t|·S(φ_j) > c, t = L.xy in level-0 texels and j the direction nearest its angle.
//    For a shape with at most one light the view march reads its heights from that light's
//    layer (HORIZON_MARCH, when the map's level 0 is the height map's), so the light costs no
//    fetch: its S is in the texel the march stops at. Otherwise each lit light is one fetch, at
//    the view march's mip level.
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
#ifdef HORIZON_MARCH
    bumpMarchLayer = bumpHorizonLayer((s.tangentFromEye * towardsLight(0, s.eyePosition)).xy * bumpMapTexels);
#endif
    BumpHit hit = bumpMarchView(s, 10, 30);
    bumpHitHeight = hit.height;
    return hit.uv;
}
vec3 bumpPerturbedNormal(BumpSurface s, vec2 uv) { return bumpLastSampleNormal(s, uv); }
)glsl";

constexpr std::string_view kHorizonLayer = R"glsl(
uniform float bumpHorizonLevelOffset;  // the height map's level that the horizon's level 0 stands for

// The horizon map's layer for a run (L.xy in texels) at angle φ: the direction j·22.5° nearest
// φ, j in 0..15. Within a quadrant, the sector k in 0..4 counts the boundaries 11.25°, 33.75°,
// 56.25° and 78.75° (by their tangents) that φ lies past; a zero run gives layer 0.
float bumpHorizonLayer(vec2 run) {
    vec2 a = abs(run);
    float k = float(a.y > 0.19891237 * a.x) + float(a.y > 0.66817864 * a.x) + float(a.y > 1.49660576 * a.x) +
              float(a.y > 5.02733949 * a.x);
    float j = run.x >= 0.0 ? (run.y >= 0.0 ? k : 16.0 - k) : (run.y >= 0.0 ? 8.0 - k : 8.0 + k);
    return j >= 16.0 ? 0.0 : j;
}
)glsl";

constexpr std::string_view kHorizonShadow = R"glsl(
// √S towards a run at `uv`, from its layer: one fetch.
float bumpFetchHorizon(vec2 uv, vec2 run) {
    ++bumpTaps;
    return textureLod(bumpHorizonMap, vec3(uv, bumpHorizonLayer(run)), max(bumpMarchLevel - bumpHorizonLevelOffset, 0.0)).a;
}

float bumpShadow(BumpSurface s, vec2 uv, vec3 lightTangent) {
    float length2 = dot(lightTangent, lightTangent);
    if (!(length2 > 1e-12)) return 1.0;
    if (lightTangent.z <= 0.0) return 0.0;
    // Nothing is normalised: with L = lightTangent/|lightTangent| and t = L.xy in level-0 texels,
    // the test s·|t|·S > max(L.z, 0.1) times |lightTangent| is the one below.
    vec2 run = lightTangent.xy * bumpMapTexels;
#ifdef HORIZON_MARCH
    // The shape's only light: the view march read its layer, so the last texel holds e.
    float e = bumpLastTexel.a;
#else
    float e = bumpFetchHorizon(uv, run);
#endif
    float rise = bumpHeightScale * e * e * sqrt(dot(run, run));  // S = e² (the map stores √S)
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
                          shadow == ShadowMethod::March
                              ? std::string(kViewHooks) + std::string(kMarchShadow)
                              : std::string(kHorizonLayer) + std::string(kViewHooks) + std::string(kHorizonShadow)),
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
