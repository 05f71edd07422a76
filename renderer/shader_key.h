#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace bumpview::renderer {

/// The bump-mapping technique, one global choice per run (ARCHITECTURE.md).
/// Each one lives in its own renderer/technique_<name>.cpp.
enum class BumpMethod : std::uint8_t {
    None,             ///< "none": normal maps ignored, plain per-pixel lighting.
    Emboss,           ///< "emboss": fixed-function multitexture emboss.
    Dot3,             ///< "dot3": fixed-function DOT3_RGB combiner, light vector per vertex.
    Dot3CubeMap,      ///< "dot3-cubemap": dot3 with a normalization cube map.
    Normal,           ///< "normal": GLSL per-pixel normal mapping.
    Parallax,         ///< "parallax": classic parallax mapping.
    ParallaxLimited,  ///< "parallax-limited": parallax with offset limiting.
    Steep,            ///< "steep": steep parallax (parallax occlusion).
    SteepShadow,      ///< "steep-shadow": steep parallax with self-shadowing.
    Relief,           ///< "relief": refined occlusion (binary-search relief).
    Displace,         ///< "displace": true displacement (tessellation).
    CastleSteep,      ///< "castle-steep": Castle Game Engine's steep parallax, a bench baseline.
};
inline constexpr int kBumpMethodCount = 12;

/// The exact --method spelling, e.g. "parallax-limited".
std::string_view bumpMethodName(BumpMethod method);
/// Parses a --method spelling; nullopt when unknown.
std::optional<BumpMethod> bumpMethodFromName(std::string_view name);
/// Every method, in enum order.
std::span<const BumpMethod> allBumpMethods();

/// Which of the renderer's programs a key selects.
enum class ProgramKind : std::uint8_t {
    Surface,     ///< Lit triangles (Material), with the technique hooks.
    Unlit,       ///< Triangles without Material, UnlitMaterial, lines and points.
    Background,  ///< Sky/ground gradient pass.
    Overlay,     ///< Screen-space image over the frame (renderer/overlay.h).
};

/// One shader variant (STYLE.md snippet 4): which program, which bump technique
/// and which optional inputs. Programs are compiled per distinct key actually
/// used. Continuous parameters (heightMapScale, normalScale, light values) are
/// uniforms and never part of a key.
struct ShaderKey {
    ProgramKind program = ProgramKind::Surface;
    BumpMethod bump = BumpMethod::None;  ///< None whenever the shape has no normal map.
    bool vertexColor = false;            ///< The mesh has a color attribute.
    bool diffuseTexture = false;         ///< A colour texture is sampled (unit 0).
    bool normalMap = false;              ///< A normal map is bound (unit 1); only with bump != None.
    bool heightMap = false;              ///< A separate height map is bound (unit 2); else height is normal-map alpha.
    bool tangents = false;               ///< The mesh has tangents (attribute 3).
    /// HAS_EYE_POSITION: the surface interpolates its eye-space position (point and spot lights,
    /// specular highlights, the parallax family's view vector). Off only where none of them
    /// applies (spec/rendering.md "Eye position"): one varying less per vertex and triangle.
    bool eyePosition = true;
    /// HORIZON_MARCH: the view march reads its heights from the horizon map, whose texels also hold
    /// the normal and the horizon towards the shape's light (a technique that usesHorizonMap(),
    /// for a shape with at most one light, when the map's level 0 is the height map's;
    /// TextureCache::horizon).
    bool horizonMarch = false;
    std::uint8_t diffuseSet = 0;         ///< Texture-coordinate set of the colour texture (0..3).
    std::uint8_t bumpSet = 0;            ///< Texture-coordinate set of the normal/height maps (0..3).
    /// Free for the technique: its own variants (e.g. a sample-count choice). Techniques
    /// document their bits in their file.
    std::uint8_t techniqueBits = 0;
    /// BUMP_COUNT_TAPS: the surface writes its texture-fetch count (red) instead of its
    /// colour, for bench/ (RendererOptions::countTaps, spec/techniques.md "Cost").
    bool countTaps = false;
    /// BUMP_OUTPUT_UV: the surface writes its shifted uv and light 0's shadow factor instead
    /// of its colour, for bench/ (RendererOptions::outputShiftedUV, spec/tradeoff.md).
    bool outputShiftedUV = false;

    /// MultiTexture stages (renderer/multitexture.h): how many (0 = none, at most 8) and
    /// each stage's packed mode/source/function/set code (StageCode::packed()).
    std::uint8_t multiTextureStages = 0;
    std::array<std::uint32_t, 8> multiTextureCodes{};

    std::uint64_t bits() const;  ///< Equality and hashing use this and multiTextureCodes.
    bool operator==(const ShaderKey& other) const {
        return bits() == other.bits() && multiTextureCodes == other.multiTextureCodes;
    }
};

/// "#define BUMP_METHOD_NORMAL 1\n#define HAS_VERTEX_COLOR 1\n…", one line per set feature.
std::string definePrelude(const ShaderKey& key);
/// A short readable form for diagnostics and statistics: "surface/normal+color+texture(set 0)".
std::string describe(const ShaderKey& key);

struct ShaderKeyHash {
    std::size_t operator()(const ShaderKey& key) const {
        std::uint64_t h = key.bits();
        for (std::uint32_t code : key.multiTextureCodes) h = h * 0x100000001b3ull ^ code;
        return std::hash<std::uint64_t>{}(h);
    }
};

}  // namespace bumpview::renderer
