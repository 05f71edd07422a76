// Shared GLSL of the height-field techniques (parallax, parallax-limited, steep,
// steep-shadow, relief, castle-steep): fetches with explicit gradients that count
// their taps, the grazing-angle clamp, the normal at the shifted uv, and the
// bounded linear march through the height field. Inserted at //@BUMP_HOOKS before
// each technique's own hooks. spec/techniques.md has the formulas.
//
// Height convention (spec/extension.md §3.2-3.3): A in [0, 1], white = high; the
// polygon lies at A = 1 and the surface is carved below it, depth d = (1 − A)·s,
// s = bumpHeightScale in texture-coordinate units.

// Smallest tangent-space V.z (and L.z) used in a division: 0.1 ≈ 84.3° from the
// normal. Beyond it the shift stops growing, so grazing views stay finite.
#define BUMP_MIN_COSINE 0.1
// Compile-time cap of every march loop (layers and shadow steps).
#define BUMP_MAX_LAYERS 64

// Gradients of the unshifted bump uv, taken once in uniform control flow by
// bumpBeginFetches(); every fetch below uses them (textureGrad), so loops and
// branches never need implicit derivatives.
vec2 bumpUVdx = vec2(0.0);
vec2 bumpUVdy = vec2(0.0);

void bumpBeginFetches(vec2 uv) {
    bumpUVdx = dFdx(uv);
    bumpUVdy = dFdy(uv);
}

// The last height fetch from the normal map's alpha: the whole RGBA texel. A march whose
// result is its own last sample (the steep family) reads the normal from it
// (bumpLastSampleNormal) instead of fetching the same texel again.
vec4 bumpLastTexel = vec4(0.0);

// Height A(uv), white = high: the separate height map's red, else the normal map's
// alpha (an RGB normal map reads alpha 1: flat at the polygon, no shift).
float bumpFetchHeight(vec2 uv) {
    ++bumpTaps;
#ifdef HAS_HEIGHT_MAP
    return textureGrad(bumpHeightMap, uv, bumpUVdx, bumpUVdy).r;
#else
    bumpLastTexel = textureGrad(bumpNormalMap, uv, bumpUVdx, bumpUVdy);
    return bumpLastTexel.a;
#endif
}

// A tangent-space normal as a normal map stores it (2·rgb − 1), with xy × normalScale, taken
// to eye space. One that is (almost) nothing — (128,128,128) gives length 0.007 — is no
// direction: the geometric normal is used instead of normalising noise.
vec3 bumpEyeNormal(BumpSurface s, vec3 tangentNormal) {
    tangentNormal.xy *= bumpNormalScale;
    if (!(dot(tangentNormal, tangentNormal) > 1e-4)) return s.normal;
    vec3 n = s.eyeFromTangent * tangentNormal;
    return dot(n, n) > 1e-12 ? normalize(n) : s.normal;
}

// A normal-map texel decoded and taken to eye space (bumpEyeNormal).
vec3 bumpDecodedNormal(BumpSurface s, vec4 texel) { return bumpEyeNormal(s, texel.rgb * 2.0 - 1.0); }

// The level of detail of the layered marches (steep, steep-shadow, relief), fixed once per
// pixel by bumpBeginMarch (spec/techniques.md "relief", "steep"): the pixel's footprint in
// level-0 texels along its *shorter* screen direction (squared), the map's level-0 size, and
// the one mip level every march fetch reads (GL's level of detail, from the longer
// direction, rounded down: level 0 when magnified or for NaN derivatives).
float bumpFootprint2 = 0.0;
vec2 bumpMapTexels = vec2(1.0);
float bumpMarchLevel = 0.0;

void bumpBeginMarch(vec2 uv) {
    bumpBeginFetches(uv);
#ifdef HAS_HEIGHT_MAP
    bumpMapTexels = vec2(textureSize(bumpHeightMap, 0));
#else
    bumpMapTexels = vec2(textureSize(bumpNormalMap, 0));
#endif
    vec2 texelsDx = bumpUVdx * bumpMapTexels;
    vec2 texelsDy = bumpUVdy * bumpMapTexels;
    bumpFootprint2 = min(dot(texelsDx, texelsDx), dot(texelsDy, texelsDy));
    float detail = 0.5 * log2(max(dot(texelsDx, texelsDx), dot(texelsDy, texelsDy)));
    bumpMarchLevel = detail > 0.0 ? floor(detail) : 0.0;
}

// Whether a pixel spans more than one level-0 texel in both screen directions.
bool bumpMinified() { return bumpFootprint2 > 1.0; }

// A shift in uv units measured in texels of a minified surface's mip level: level-0 texels
// divided by the footprint where it exceeds one texel (a level blurred over that many texels
// resolves nothing finer), plain level-0 texels otherwise.
float bumpShiftTexels(vec2 shiftUV) {
    return length(shiftUV * bumpMapTexels) / (bumpMinified() ? sqrt(bumpFootprint2) : 1.0);
}

// The normal map's texel at `uv` in the march level: one fetch.
vec4 bumpFetchMarchNormalTexel(vec2 uv) {
    ++bumpTaps;
    return textureLod(bumpNormalMap, uv, bumpMarchLevel);
}

// steep-shadow's horizon map (TextureCache::horizon): layer j for the direction j·22.5° holds
// the normal's x and y, the height and the horizon √S. Under HORIZON_MARCH (a shape with one
// light) the view march reads its heights from that light's layer (bumpMarchLayer), and its last
// texel gives the normal and the light's horizon without a fetch of their own.
uniform sampler2DArray bumpHorizonMap;
float bumpMarchLayer = 0.0;

// Height A(uv) in the march level, as bumpFetchHeight reads it otherwise (keeps the texel).
float bumpFetchMarchHeight(vec2 uv) {
#if defined(HORIZON_MARCH)
    ++bumpTaps;
    bumpLastTexel = textureLod(bumpHorizonMap, vec3(uv, bumpMarchLayer), bumpMarchLevel);
    return bumpLastTexel.b;
#elif defined(HAS_HEIGHT_MAP)
    ++bumpTaps;
    return textureLod(bumpHeightMap, uv, bumpMarchLevel).r;
#else
    bumpLastTexel = bumpFetchMarchNormalTexel(uv);
    return bumpLastTexel.a;
#endif
}

// The normal map's texel at `uv`: one fetch.
vec4 bumpFetchNormalTexel(vec2 uv) {
    ++bumpTaps;
    return textureGrad(bumpNormalMap, uv, bumpUVdx, bumpUVdy);
}

// The normal map at `uv`: one fetch.
vec3 bumpMappedNormal(BumpSurface s, vec2 uv) { return bumpDecodedNormal(s, bumpFetchNormalTexel(uv)); }

// The normal at the steep family's result, which is always its last height sample: with the
// height in the normal map's alpha that RGBA texel holds the normal; a horizon map's texel holds
// its x and y after normalising, and z ≥ 0 follows from them.
vec3 bumpLastSampleNormal(BumpSurface s, vec2 uv) {
#ifdef HAS_HEIGHT_MAP
    return bumpMappedNormal(s, uv);
#elif defined(HORIZON_MARCH)
    vec2 xy = bumpLastTexel.rg * 2.0 - 1.0;
    return bumpEyeNormal(s, vec3(xy, sqrt(max(1.0 - dot(xy, xy), 0.0))));
#else
    return bumpDecodedNormal(s, bumpLastTexel);
#endif
}

// max(v.z, BUMP_MIN_COSINE) for a tangent-space direction v.
float bumpClampedCosine(vec3 v) { return max(v.z, BUMP_MIN_COSINE); }

// TechniqueOptions::layerScale (1 = the documented counts), set by HeightTechnique::bind.
uniform float bumpLayerScale;

// Layers of a march along a direction whose tangent-space z is `cosine`:
// round(min(mix(maxLayers, minLayers, cosine), needed)·layerScale), kept in [1, BUMP_MAX_LAYERS]
// whatever the inputs (the clamp also guards drivers that mis-evaluate the mix, Castle PR #326;
// a NaN scale fails the comparison and gives 1 layer, a NaN `needed` is ignored). `needed`
// caps the count for marches that follow the length of the shift (relief).
int bumpLayerCountAtMost(float cosine, int minLayers, int maxLayers, float needed) {
    float cap = mix(float(maxLayers), float(minLayers), clamp(cosine, 0.0, 1.0));
    float layers = floor((needed < cap ? needed : cap) * bumpLayerScale + 0.5);
    return layers >= 1.0 ? min(int(min(layers, float(BUMP_MAX_LAYERS))), BUMP_MAX_LAYERS) : 1;
}

int bumpLayerCount(float cosine, int minLayers, int maxLayers) {
    return bumpLayerCountAtMost(cosine, minLayers, maxLayers, float(BUMP_MAX_LAYERS));
}

// The result of the steep family's march: the first layer at or below the surface, its uv
// and the height A there.
struct BumpHit {
    vec2 uv;
    float height;
};

// 1 − the highest height A of the shape's map (DrawContext::maxHeight, set by HeightTechnique::bind;
// 0, no headroom, where nothing sets it): no filtered read of any level exceeds that height.
uniform float bumpHeadroom;

// Linear search down the ray from the polygon (layer 1 at `entryUV`) to the deepest
// point (layer 0 at entryUV + layers·stepUV). Layer i is at 1 − i/layers; the march stops
// at the first i with A(uv_i) ≥ layer_i. The ray reaches layer 0 at i = layers, where
// A ≥ 0 = layer always holds, so the march stops by then: at most layers + 1 height taps,
// layers ≤ BUMP_MAX_LAYERS. No layer above the map's highest height can stop it (that needs
// i ≥ bumpHeadroom·layers), so it starts at the first layer i₀ that can: the same hit,
// i₀ taps fewer (the 1e-3 keeps the product's rounding from skipping that layer). Only the
// layer index and the last height live across iterations (llvmpipe keeps every variable a loop
// writes in memory, with masked stores), and uv_i is computed from the entry (no accumulated error).
BumpHit bumpMarchDown(vec2 entryUV, vec2 stepUV, int layers) {
    int hit = clamp(int(ceil(bumpHeadroom * float(layers) - 1e-3)), 0, layers);
    float height = bumpFetchMarchHeight(entryUV + float(hit) * stepUV);
    for (int i = 0; i < BUMP_MAX_LAYERS; ++i) {
        if (hit >= layers || height >= 1.0 - float(hit) / float(layers)) break;
        ++hit;
        height = bumpFetchMarchHeight(entryUV + float(hit) * stepUV);
    }
    return BumpHit(entryUV + float(hit) * stepUV, height);
}

// Layers of a march along `shiftUV` whose tangent-space z is `cosine`: bumpLayerCount's, and
// on a minified surface no more than the texels of the march level the shift crosses
// (rounded up, at least 1); the cap does not scale with layerScale.
int bumpMarchLayers(float cosine, int minLayers, int maxLayers, vec2 shiftUV) {
    int layers = bumpLayerCount(cosine, minLayers, maxLayers);
    float crossed = ceil(bumpShiftTexels(shiftUV));
    return bumpMinified() && crossed < float(layers) ? max(int(crossed), 1) : layers;
}

// The view ray's march for the steep family: entry at the unshifted uv (the polygon
// is the top, layer 1), step −s·V.xy / (max(V.z, 0.1)·layers), layers from V.z (and
// the footprint). Call bumpBeginMarch first.
BumpHit bumpMarchView(BumpSurface s, int minLayers, int maxLayers) {
    vec3 v = s.viewTangent;
    vec2 shiftUV = -v.xy * bumpHeightScale / bumpClampedCosine(v);
    int layers = bumpMarchLayers(v.z, minLayers, maxLayers, shiftUV);
    return bumpMarchDown(s.uv, shiftUV / float(layers), layers);
}
