// "displace": tessellation evaluation stage. Every generated vertex is moved along
// the surface normal to the height field's surface: with the polygon at A = 1 and
// depth (1 − A)·s below it (spec/extension.md §3.2–3.3, the parallax techniques'
// convention), P' = P − normalize(N)·(1 − A(uv))·s·k, k = object units per texture
// unit, a per-vertex value (geometry's tangent length) interpolated: every patch that
// shares a vertex or an edge computes the same k there, so no crack opens between them
// (a per-patch k did: pinholes at the vertices of a sphere). The outputs are the surface
// vertex stage's, interpolated, so the fragment stage shades as for "normal" (the normal
// map perturbs the interpolated normal).
layout(triangles, equal_spacing, ccw) in;

in vec3 tcEyeNormal[];
in vec4 tcColor[];
in vec2 tcDiffuseUV[];
in vec2 tcBumpUV[];
in vec4 tcEyeTangent[];
in vec3 tcEyeBitangent[];
in vec3 tcLocalPosition[];
in vec3 tcLocalNormal[];
in float tcUnitsPerUV[];

out vec3 vEyePosition;
out vec3 vEyeNormal;
out vec4 vColor;
out vec2 vDiffuseUV;
out vec2 vBumpUV;
out vec4 vEyeTangent;
out vec3 vEyeBitangent;

uniform mat4 clipFromLocal;
uniform mat4 eyeFromLocal;
uniform float bumpHeightScale;
uniform sampler2D bumpNormalMap;
uniform sampler2D bumpHeightMap;

// Level 0 only: a level picked per patch would differ between the patches sharing an
// edge and open cracks (the edge levels keep the sampling near texel density).
float displaceHeight(vec2 uv) {
#ifdef HAS_HEIGHT_MAP
    return textureLod(bumpHeightMap, uv, 0.0).r;
#else
    return textureLod(bumpNormalMap, uv, 0.0).a;
#endif
}

#define INTERPOLATE(name) (w.x * name[0] + w.y * name[1] + w.z * name[2])

void main() {
    vec3 w = gl_TessCoord;
    vec3 position = INTERPOLATE(tcLocalPosition);
    vec3 normal = INTERPOLATE(tcLocalNormal);
    vec2 uv = INTERPOLATE(tcBumpUV);
    float k = INTERPOLATE(tcUnitsPerUV);
    float normalLength = length(normal);
    vec3 direction = normalLength > 1e-20 ? normal / normalLength : vec3(0.0);
    float depth = (1.0 - clamp(displaceHeight(uv), 0.0, 1.0)) * bumpHeightScale * k;
    vec3 displaced = position - direction * depth;

    vEyePosition = (eyeFromLocal * vec4(displaced, 1.0)).xyz;
    vEyeNormal = INTERPOLATE(tcEyeNormal);
    vColor = INTERPOLATE(tcColor);
    vDiffuseUV = INTERPOLATE(tcDiffuseUV);
    vBumpUV = uv;
    vEyeTangent = INTERPOLATE(tcEyeTangent);
    vEyeBitangent = INTERPOLATE(tcEyeBitangent);
    gl_Position = clipFromLocal * vec4(displaced, 1.0);
}
