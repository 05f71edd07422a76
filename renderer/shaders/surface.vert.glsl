// Lit surface: vertex stage. The prelude (renderer/shader_key.cpp) defines the
// HAS_* features and DIFFUSE_TEXCOORD / BUMP_TEXCOORD.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColor;
layout(location = 3) in vec4 inTangent;
layout(location = 4) in vec2 inTexCoord0;
layout(location = 5) in vec2 inTexCoord1;
layout(location = 6) in vec2 inTexCoord2;
layout(location = 7) in vec2 inTexCoord3;

uniform mat4 clipFromLocal;
uniform mat4 eyeFromLocal;
uniform mat3 eyeNormalFromLocal;

#ifdef HAS_EYE_POSITION
out vec3 vEyePosition;
#endif
out vec3 vEyeNormal;
out vec4 vColor;
out vec2 vDiffuseUV;
#ifdef MULTITEXTURE_STAGES
out vec2 vMultiTexCoord[4];  // every set, for renderer/shaders/multitexture.glsl
#endif
out vec2 vBumpUV;
out vec4 vEyeTangent;  // xyz eye space, w handedness
out vec3 vEyeBitangent;  // B = w·cross(N, T) of the mesh, eye space (by the model-view matrix, like T)

//@BUMP_HOOKS

void main() {
#ifdef HAS_EYE_POSITION
    vEyePosition = (eyeFromLocal * vec4(inPosition, 1.0)).xyz;
#endif
    vEyeNormal = eyeNormalFromLocal * inNormal;
#ifdef HAS_VERTEX_COLOR
    vColor = inColor;
#else
    vColor = vec4(1.0);
#endif
#ifdef HAS_DIFFUSE_TEXTURE
    vDiffuseUV = DIFFUSE_TEXCOORD;
#else
    vDiffuseUV = vec2(0.0);
#endif
#ifdef HAS_NORMAL_MAP
    vBumpUV = BUMP_TEXCOORD;
#else
    vBumpUV = vec2(0.0);
#endif
#ifdef HAS_TANGENTS
    vEyeTangent = vec4(mat3(eyeFromLocal) * inTangent.xyz, inTangent.w);
    vEyeBitangent = mat3(eyeFromLocal) * (inTangent.w * cross(inNormal, inTangent.xyz));
#else
    vEyeTangent = vec4(0.0);
    vEyeBitangent = vec3(0.0);
#endif
#ifdef MULTITEXTURE_STAGES
    vMultiTexCoord = vec2[4](inTexCoord0, inTexCoord1, inTexCoord2, inTexCoord3);
#endif
    gl_Position = clipFromLocal * vec4(inPosition, 1.0);
    bumpVertex();
}
