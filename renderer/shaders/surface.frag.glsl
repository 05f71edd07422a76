// Lit surface: fragment stage. ISO/IEC 19775-1 §17.2.2.4 lighting equations per
// pixel, §17.2.2.5 texture/colour rules (spec/rendering.md has the exact forms).
#ifdef HAS_EYE_POSITION
in vec3 vEyePosition;
#else
// Only directional lights and no specular colour (spec/rendering.md "Eye position"):
// nothing depends on where the fragment is, so it is not interpolated. This stands in
// for it: the direction to the eye becomes the view axis, which only the specular term
// (left out below) and the parallax family (never without the eye position) would read.
const vec3 vEyePosition = vec3(0.0, 0.0, -1.0);
#endif
in vec3 vEyeNormal;
in vec4 vColor;
in vec2 vDiffuseUV;
in vec2 vBumpUV;
in vec4 vEyeTangent;
in vec3 vEyeBitangent;

layout(location = 0) out vec4 outColor;

uniform vec3 materialDiffuse;       // O_Drgb
uniform vec3 materialSpecular;      // O_Srgb
uniform vec3 materialEmissive;      // O_Ergb
uniform float materialAmbientIntensity;  // O_a
uniform float materialShininess;    // in [0, 1], exponent shininess × 128
uniform float materialAlpha;        // 1 − transparency
// 0 none, 1 intensity, 2 intensity+alpha, 3 RGB, 4 RGBA (texture channel count).
uniform int textureMode;
uniform bool textureModulates;  // an RGB(A) texture multiplies the diffuse colour (X3D 4) instead of replacing it
uniform sampler2D diffuseTexture;
uniform sampler2D bumpNormalMap;
uniform sampler2D bumpHeightMap;
uniform float bumpHeightScale;
uniform float bumpNormalScale;

#define MAX_LIGHTS 8
uniform int lightCount;
uniform int lightKind[MAX_LIGHTS];           // 0 directional, 1 point, 2 spot
uniform vec3 lightLocation[MAX_LIGHTS];      // eye space
uniform vec3 lightDirection[MAX_LIGHTS];     // eye space, where the light travels
uniform vec3 lightColor[MAX_LIGHTS];         // I_Lrgb
uniform vec3 lightIntensities[MAX_LIGHTS];   // x I_ia, y I_i, z radius
uniform vec3 lightAttenuation[MAX_LIGHTS];   // a0 a1 a2
uniform vec2 lightSpotAngles[MAX_LIGHTS];    // beamWidth, cutOffAngle

// From `position` (eye space) towards light i, not normalised: against a directional light's
// direction, else to the light's location.
vec3 towardsLight(int i, vec3 position) { return lightKind[i] == 0 ? -lightDirection[i] : lightLocation[i] - position; }

struct BumpSurface {
    vec3 eyePosition;
    vec3 normal;           // geometric, eye space, normalised, facing the viewer
    mat3 eyeFromTangent;   // columns T, B, N (identity without tangents)
    mat3 tangentFromEye;   // its inverse (T and B need not be orthogonal)
    vec3 viewTangent;      // surface to eye, tangent space, normalised
    vec2 uv;               // bump texture coordinates
};

float bumpHeight(vec2 uv) {
#ifdef HAS_HEIGHT_MAP
    return texture(bumpHeightMap, uv).r;
#else
    return texture(bumpNormalMap, uv).a;
#endif
}

// Texture fetches of this fragment: hooks add theirs; written out instead of the
// colour under BUMP_COUNT_TAPS (spec/techniques.md, "Cost").
int bumpTaps = 0;

//@MULTITEXTURE

//@BUMP_HOOKS

void main() {
    BumpSurface s;
    s.eyePosition = vEyePosition;
    vec3 n = normalize(vEyeNormal);
    // Two-sided lighting (solid FALSE): the back side is lit with the flipped normal.
    // With solid TRUE back faces are culled, so this never applies there.
    if (!gl_FrontFacing) n = -n;
    s.normal = n;
    vec3 toEye = normalize(-vEyePosition);
#ifdef HAS_TANGENTS
    // T and B went through the model-view matrix and N through its inverse transpose
    // (REFERENCE.md §3.4, Castle #201): each is made perpendicular to N and
    // renormalised. Under non-uniform scale T and B need not stay orthogonal, so V and
    // L are taken to tangent space by the true inverse, not the transpose. On back
    // faces only N flips (the tangent-space n.z flip, REFERENCE.md §2.1): T and B
    // still follow the texture, so parallax shifts the right way seen from behind.
    vec3 t = vEyeTangent.xyz - n * dot(n, vEyeTangent.xyz);
    t = dot(t, t) > 1e-12 ? normalize(t) : (abs(n.x) < 0.9 ? normalize(cross(n, vec3(1, 0, 0))) : normalize(cross(n, vec3(0, 1, 0))));
    float handedness = vEyeTangent.w < 0.0 ? -1.0 : 1.0;
    vec3 b = vEyeBitangent - n * dot(n, vEyeBitangent);
    b = dot(b, b) > 1e-12 ? normalize(b) : handedness * cross(gl_FrontFacing ? n : -n, t);
    s.eyeFromTangent = mat3(t, b, n);
    vec3 bn = cross(b, n);
    float det = dot(t, bn);  // det [T B N]
    if (abs(det) < 1e-3) {
        // T and B (nearly) parallel: degenerate texture coordinates. Fall back to an
        // orthonormal frame around T.
        s.eyeFromTangent[1] = handedness * cross(gl_FrontFacing ? n : -n, t);
        s.tangentFromEye = transpose(s.eyeFromTangent);
    } else {
        // The inverse's rows are (B×N, N×T, T×B)/det, and T×B = det·N since T, B ⟂ N:
        // the cofactors of a general inverse, three of them known.
        float inv = 1.0 / det;
        s.tangentFromEye = transpose(mat3(bn * inv, cross(n, t) * inv, n));
    }
#else
    s.eyeFromTangent = mat3(1.0);
    s.tangentFromEye = mat3(1.0);
#endif
    s.viewTangent = normalize(s.tangentFromEye * toEye);
    s.uv = vBumpUV;

    vec2 shiftedUV = bumpShiftedUV(s);
    vec3 normal = bumpPerturbedNormal(s, shiftedUV);
    vec2 diffuseUV = vDiffuseUV + (shiftedUV - vBumpUV);

    vec3 diffuseColor = materialDiffuse;
    float alpha = materialAlpha;
#ifdef HAS_VERTEX_COLOR
    // A Color node replaces the diffuse colour; ColorRGBA's alpha multiplies.
    diffuseColor = vColor.rgb;
    alpha *= vColor.a;
#endif
#ifdef HAS_DIFFUSE_TEXTURE
    // Gradients of the unshifted coordinates: a parallax shift jumps between layers,
    // and implicit derivatives of the shifted uv would pick far too coarse mip levels there.
    vec4 texel = textureGrad(diffuseTexture, diffuseUV, dFdx(vDiffuseUV), dFdy(vDiffuseUV));
    // Intensity modulates; RGB replaces (VRML 2.0, X3D 3) or multiplies (X3D 4), alpha likewise.
    if (textureMode == 1 || textureMode == 2) diffuseColor *= texel.r;
    else if (textureMode >= 3) diffuseColor = textureModulates ? diffuseColor * texel.rgb : texel.rgb;
    if (textureMode == 2 || textureMode == 4) alpha = textureModulates ? alpha * texel.a : texel.a;
#endif

    vec3 color = materialEmissive;
    vec3 specularSum = vec3(0.0);  // kept apart: MultiTexture stages act on the rest only
    float firstShadow = -1.0;  // light 0's bumpShadow factor, for BUMP_OUTPUT_UV
    for (int i = 0; i < lightCount; ++i) {
        vec3 l = towardsLight(i, vEyePosition);
        float attenuation = 1.0;
        if (lightKind[i] != 0) {
            vec3 toLight = l;
            float d = length(toLight);
            if (d > lightIntensities[i].z) continue;  // beyond radius: no contribution
            l = d > 0.0 ? toLight / d : n;
            vec3 a = lightAttenuation[i];
            attenuation = 1.0 / max(a.x + a.y * d + a.z * d * d, 1.0);
        }
        float spot = 1.0;
        if (lightKind[i] == 2) {
            float spotAngle = acos(clamp(dot(-l, lightDirection[i]), -1.0, 1.0));
            float beamWidth = lightSpotAngles[i].x;
            float cutOff = lightSpotAngles[i].y;
            if (spotAngle >= cutOff) spot = 0.0;
            else if (spotAngle > beamWidth) spot = (spotAngle - cutOff) / (beamWidth - cutOff);
        }
        vec3 ambient = lightIntensities[i].x * diffuseColor * materialAmbientIntensity;
        float nDotL = dot(normal, l);
        vec3 diffuse = vec3(0.0);
        vec3 specular = vec3(0.0);
        float shadow = 1.0;
        if (nDotL > 0.0) {
            shadow = bumpShadow(s, shiftedUV, s.tangentFromEye * l);
            if (i == 0) firstShadow = shadow;
            diffuse = lightIntensities[i].y * diffuseColor * nDotL;
#ifdef HAS_EYE_POSITION
            vec3 h = normalize(l + toEye);
            float nDotH = max(dot(normal, h), 0.0);
            specular = lightIntensities[i].y * materialSpecular * pow(nDotH, max(materialShininess * 128.0, 1e-4));
#endif
        }
        vec3 received = attenuation * spot * lightColor[i];
        color += received * (ambient + shadow * diffuse);
        specularSum += received * shadow * specular;
    }
#ifdef MULTITEXTURE_STAGES
    // The stages act on the lit diffuse colour (stage 0's "current" and the DIFFUSE source);
    // specular is added after them, as X3D adds it unmodulated (spec/multitexture.md).
    multiTextureShift = shiftedUV - vBumpUV;  // stages on the bump set follow the parallax shift
    vec4 litDiffuse = vec4(clamp(color, 0.0, 1.0), clamp(alpha, 0.0, 1.0));
    vec4 combined = multiTextureCombine(litDiffuse, litDiffuse, vec4(clamp(specularSum, 0.0, 1.0), litDiffuse.a));
    outColor = vec4(clamp(combined.rgb + specularSum, 0.0, 1.0), combined.a);
#else
    outColor = vec4(clamp(color + specularSum, 0.0, 1.0), clamp(alpha, 0.0, 1.0));
#endif
#ifdef BUMP_COUNT_TAPS
#ifdef HAS_DIFFUSE_TEXTURE
    ++bumpTaps;
#endif
    outColor = vec4(float(bumpTaps), 0.0, 0.0, 1.0);
#endif
#ifdef BUMP_OUTPUT_UV
    outColor = vec4(shiftedUV, firstShadow, 1.0);
#endif
}
