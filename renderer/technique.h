#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "geometry/mesh.h"
#include "renderer/shader_key.h"
#include "renderer/technique_options.h"
#include "scene/world_view.h"

namespace bumpview::renderer {

class CompiledProgram;
struct Statistics;

/// Texture units every surface program uses. Techniques take units from
/// kFirstTechniqueUnit on for their own textures (a cube map, a shadow map).
inline constexpr int kDiffuseUnit = 0;
inline constexpr int kNormalMapUnit = 1;
inline constexpr int kHeightMapUnit = 2;
inline constexpr int kFirstTechniqueUnit = 3;
/// Lights one shape is lit by (the headlight counts); further ones are dropped with a warning.
inline constexpr int kMaxLightsPerShape = 8;

/// Generic vertex attribute locations of every uploaded mesh (the VAO layout).
/// Texture-coordinate set i is at kTexCoordLocation + i, for i < kMaxTexCoordSets.
inline constexpr int kPositionLocation = 0;
inline constexpr int kNormalLocation = 1;
inline constexpr int kColorLocation = 2;
inline constexpr int kTangentLocation = 3;
inline constexpr int kTexCoordLocation = 4;
inline constexpr int kMaxTexCoordSets = 4;

/// The GL names of one uploaded mesh, for techniques that draw themselves
/// (fixed-function ones bind the buffers to client-state arrays). 0 = absent.
/// Meshes of one vertex layout share their buffers and vertex array
/// (spec/rendering.md "Uploads once"): this mesh's vertices start at `baseVertex` in
/// every attribute buffer and its indices, relative to `baseVertex`, at `firstIndex`.
struct MeshBuffers {
    unsigned vertexArray = 0;  ///< Generic attributes at the k*Location slots above, from offset 0.
    unsigned positions = 0;    ///< vec3 floats.
    unsigned normals = 0;      ///< vec3 floats.
    unsigned colors = 0;       ///< vec4 floats.
    unsigned tangents = 0;     ///< vec4 floats: xyz, w = handedness (B = w·cross(N, T)).
    std::array<unsigned, kMaxTexCoordSets> texCoords{};  ///< vec2 floats per set.
    unsigned indices = 0;      ///< GL_UNSIGNED_INT.
    int indexCount = 0;
    int baseVertex = 0;        ///< The mesh's first vertex in the attribute buffers.
    int vertexCount = 0;
    std::size_t firstIndex = 0;  ///< The mesh's first index in `indices`.
    geometry::Primitive primitive = geometry::Primitive::Triangles;
    /// Byte offset of the mesh's first vertex in an attribute buffer of `stride` bytes per vertex.
    std::size_t vertexOffset(std::size_t stride) const { return static_cast<std::size_t>(baseVertex) * stride; }
};

/// One light as the shaders see it: eye space, after the scene's scoping.
/// ISO/IEC 19775-1 §17.2.2.4 names in brackets.
struct EyeLight {
    scene::LightInstance::Kind kind = scene::LightInstance::Kind::Directional;
    glm::vec3 color{1.0f};           ///< [I_Lrgb]
    float intensity = 1.0f;          ///< [I_i]
    float ambientIntensity = 0.0f;   ///< [I_ia]
    glm::vec3 location{0.0f};        ///< Eye space (Point, Spot).
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  ///< Eye space, normalised: where the light travels.
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  ///< [a0 a1 a2]
    float radius = 100.0f;           ///< Eye-space units (a camera has no scale, so world units).
    float beamWidth = 0.785398f;     ///< Radians.
    float cutOffAngle = 1.570796f;   ///< Radians.
};

/// Everything a technique may use to draw one shape.
struct DrawContext {
    const scene::ShapeInstance& shape;
    const MeshBuffers& mesh;
    /// The bound program (already glUseProgram'd), or nullptr for a fixed-function technique.
    const CompiledProgram* program = nullptr;
    glm::mat4 eyeFromLocal{1.0f};
    glm::mat4 clipFromEye{1.0f};
    glm::mat3 eyeNormalFromLocal{1.0f};  ///< Inverse transpose of eyeFromLocal's upper 3x3.
    /// Texture names (0 when absent); the renderer has bound them to their units.
    unsigned diffuseTexture = 0;
    unsigned normalMap = 0;
    unsigned heightMap = 0;
    std::span<const EyeLight> lights;  ///< At most kMaxLightsPerShape, headlight included.
    int textureMode = 0;               ///< Channels of the colour texture (0 none, 1-4), as the shaders' textureMode.
    std::uint8_t diffuseSet = 0;       ///< Texture-coordinate set of the colour texture.
    Statistics* statistics = nullptr;  ///< The renderer's counters, for work a technique does while drawing.
    /// The height field's horizon map (TextureCache::horizon), for a technique whose
    /// usesHorizonMap() is true; 0 otherwise.
    unsigned horizonMap = 0;
    /// The height map's mip level that the horizon map's level 0 stands for (kMaxHorizonSide).
    int horizonLevelOffset = 0;
    /// The highest height A the shape's heights reach (the separate height map's largest red, else
    /// the normal map's largest alpha, in [0, 1]; 1 without a normal map).
    float maxHeight = 1.0f;

    /// An RGB(A) colour texture takes the place of the diffuse colour (VRML 2.0 / X3D 3), instead
    /// of multiplying it (X3D 4): spec/rendering.md "Colours and textures".
    bool textureReplacesDiffuse() const {
        return textureMode >= 3 && shape.textureColorRule == scene::TextureColorRule::Replace;
    }
};

/// A bump-mapping technique: one file renderer/technique_<name>.cpp each, made by
/// makeTechnique(). The renderer asks it, per shape that has a normal map:
///  1. requirements(): what geometry must provide (tangents, which sets);
///  2. key(): the shader variant (GLSL techniques) — fixed-function ones return false;
///  3. vertexHooks()/fragmentHooks(): GLSL inserted at the `//@BUMP_HOOKS` marker of
///     renderer/shaders/surface.{vert,frag}.glsl when ShaderKey::bump is this method;
///  4. bind() per shape before the draw (extra uniforms, textures on kFirstTechniqueUnit+),
///     or drawFixedFunction() instead of the renderer's draw.
/// Shapes without a normal map never reach a technique: they use the plain lit path
/// (ShaderKey::bump == None) and get no tangents.
///
/// The fragment hooks (see surface_default_hooks.frag.glsl for the defaults, which
/// implement "none") are:
///   vec2  bumpShiftedUV(BumpSurface s)                 // texture-coordinate shift (parallax family)
///   vec3  bumpPerturbedNormal(BumpSurface s, vec2 uv)  // eye-space normal, normalised
///   float bumpShadow(BumpSurface s, vec2 uv, vec3 lightTangent)  // per-light factor in [0, 1]
/// with `BumpSurface` { eyePosition, normal (geometric, eye space, facing the viewer),
/// eyeFromTangent (TBN, columns T, B, N in eye space; identity without tangents),
/// viewTangent (surface→eye, tangent space, normalised), uv (bump set) }, and the
/// uniforms bumpNormalMap (unit 1), bumpHeightMap (unit 2, only with HAS_HEIGHT_MAP),
/// bumpHeightScale (Appearance.heightMapScale) and bumpNormalScale (Material.normalScale).
/// A technique that wants height reads `bumpHeight(uv)` (the separate map's red channel,
/// else the normal map's alpha). The shifted uv is applied to the colour texture too.
/// The vertex hook is `void bumpVertex()`, called last in main(), free to write its own outputs.
class Technique {
public:
    virtual ~Technique() = default;
    virtual BumpMethod method() const = 0;

    /// What geometry must provide for `shape` (which has a normal map). `base` is the plain
    /// path's requirement (normals, texture-coordinate sets, colours); add to it.
    virtual geometry::Requirements requirements(const scene::ShapeInstance& shape,
                                                geometry::Requirements base) const = 0;

    /// GLSL techniques: fill in the variant for `shape` and return true. `key` arrives with
    /// the plain path's fields set and bump = method(), normalMap/heightMap/tangents/bumpSet
    /// filled in from the shape. Fixed-function techniques return false.
    virtual bool key(const scene::ShapeInstance& shape, ShaderKey& key) const = 0;

    /// Whether bind() needs DrawContext::horizonMap: the renderer then makes the horizon map
    /// of the shape's height field (once per map) and passes it.
    virtual bool usesHorizonMap() const { return false; }

    /// GLSL inserted at //@BUMP_HOOKS in the vertex and fragment surface shaders.
    /// Empty: the defaults (no vertex work; the "none" fragment hooks).
    virtual std::string_view vertexHooks() const { return {}; }
    virtual std::string_view fragmentHooks() const { return {}; }

    /// GLSL techniques: called with the program bound and the renderer's uniforms set,
    /// right before the draw of one shape. Set extra uniforms, bind extra textures.
    virtual void bind(const DrawContext&) const {}

    /// GLSL tessellation stages placed between the surface vertex and fragment shaders
    /// (the key's prelude is added as for the others). When both are non-empty the
    /// renderer draws the shape's triangles as GL_PATCHES of 3 vertices.
    virtual std::string_view tessControlSource() const { return {}; }
    virtual std::string_view tessEvaluationSource() const { return {}; }

    /// Fixed-function techniques: draw the shape with glUseProgram(0). The renderer
    /// resets texture units 0-7 (GL_TEXTURE_2D/CUBE_MAP disabled, GL_MODULATE env),
    /// client arrays and the blend state afterwards.
    virtual void drawFixedFunction(const DrawContext&) const {}
};

/// The technique for `method`, or nullptr when it is not implemented yet (apps then
/// report it). None gives nullptr too: it is the renderer's own plain path.
std::unique_ptr<Technique> makeTechnique(BumpMethod method, const TechniqueOptions& options = {});

/// True when makeTechnique(method) gives a technique, or method is None.
bool isImplemented(BumpMethod method);

}  // namespace bumpview::renderer
