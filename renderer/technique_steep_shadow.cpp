// "steep-shadow": "steep" plus self-shadowing (McGuire & McGuire 2005, §4). From the
// point the view march found (uv*, surface height A* = A(uv*)) a second march goes
// up towards each light, for every light that lights the shape (the renderer calls
// bumpShadow per light with N·L > 0, with L in tangent space). With m steps,
//   m = round(mix(24, 8, L.z)),  Δh = (1 − A*)/m,  Δuv = s·L.xy·Δh / max(L.z, 0.1),
// the point is in shadow when some step i in 1..m−1 has A(uv* + i·Δuv) > A* + i·Δh
// (step m is at the polygon, which nothing rises above). The factor (0 or 1)
// multiplies that light's diffuse and specular only, never ambient or other lights;
// Castle halves the whole colour when light 0 is blocked (REFERENCE.md §2.6).
// L.z ≤ 0: the light is below the polygon's plane, so the surface itself blocks it
// (factor 0). The light march reads the view march's mip level but keeps its m steps on a
// minified surface (fewer lose shadow edges, spec/techniques.md). Taps: the steep taps, plus
// at most m − 1 heights per lit light.
#include "internal/height_technique.h"
#include "internal/techniques.h"

namespace bumpview::renderer {

namespace {

constexpr std::string_view kFragmentHooks = R"glsl(
float bumpHitHeight = 1.0;  // A at the uv the view march found

vec2 bumpShiftedUV(BumpSurface s) {
    bumpBeginMarch(s.uv);
    BumpHit hit = bumpMarchView(s, 10, 30);
    bumpHitHeight = hit.height;
    return hit.uv;
}
vec3 bumpPerturbedNormal(BumpSurface s, vec2 uv) { return bumpLastSampleNormal(s, uv); }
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

}  // namespace

std::unique_ptr<Technique> makeSteepShadowTechnique() {
    return std::make_unique<HeightTechnique>(BumpMethod::SteepShadow, kFragmentHooks);
}

}  // namespace bumpview::renderer
