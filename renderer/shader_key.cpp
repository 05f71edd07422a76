#include "renderer/shader_key.h"

#include <array>

#include "renderer/multitexture.h"

namespace bumpview::renderer {

namespace {

constexpr std::array<BumpMethod, kBumpMethodCount> kMethods = {
    BumpMethod::None,     BumpMethod::Emboss,          BumpMethod::Dot3,  BumpMethod::Dot3CubeMap,
    BumpMethod::Normal,   BumpMethod::Parallax,        BumpMethod::ParallaxLimited,
    BumpMethod::Steep,    BumpMethod::SteepShadow,     BumpMethod::Relief, BumpMethod::Displace,
    BumpMethod::CastleSteep,
};
constexpr std::array<std::string_view, kBumpMethodCount> kNames = {
    "none",  "emboss",       "dot3",   "dot3-cubemap", "normal",   "parallax",
    "parallax-limited", "steep", "steep-shadow", "relief", "displace", "castle-steep",
};
// The GLSL macro suffix of each method (BUMP_METHOD_<suffix>).
constexpr std::array<std::string_view, kBumpMethodCount> kMacroNames = {
    "NONE",  "EMBOSS",          "DOT3",  "DOT3_CUBEMAP", "NORMAL",   "PARALLAX",
    "PARALLAX_LIMITED", "STEEP", "STEEP_SHADOW", "RELIEF", "DISPLACE", "CASTLE_STEEP",
};

}  // namespace

std::string_view bumpMethodName(BumpMethod method) { return kNames[static_cast<std::size_t>(method)]; }

std::optional<BumpMethod> bumpMethodFromName(std::string_view name) {
    for (std::size_t i = 0; i < kNames.size(); ++i) {
        if (kNames[i] == name) return kMethods[i];
    }
    return std::nullopt;
}

std::span<const BumpMethod> allBumpMethods() { return kMethods; }

std::uint64_t ShaderKey::bits() const {
    return std::uint64_t(program) | std::uint64_t(bump) << 4 | std::uint64_t(vertexColor) << 12 |
           std::uint64_t(diffuseTexture) << 13 | std::uint64_t(normalMap) << 14 |
           std::uint64_t(heightMap) << 15 | std::uint64_t(tangents) << 16 | std::uint64_t(countTaps) << 17 |
           std::uint64_t(outputShiftedUV) << 18 | std::uint64_t(eyePosition) << 19 | std::uint64_t(diffuseSet & 3u) << 20 |
           std::uint64_t(bumpSet & 3u) << 24 | std::uint64_t(horizonMarch) << 26 | std::uint64_t(techniqueBits) << 32 |
           std::uint64_t(multiTextureStages) << 40;
}

std::string definePrelude(const ShaderKey& key) {
    std::string out;
    auto define = [&out](std::string_view name, long value = 1) {
        out += "#define ";
        out += name;
        out += ' ';
        out += std::to_string(value);
        out += '\n';
    };
    out += "#define BUMP_METHOD_";
    out += kMacroNames[static_cast<std::size_t>(key.bump)];
    out += " 1\n";
    if (key.vertexColor) define("HAS_VERTEX_COLOR");
    if (key.diffuseTexture) {
        define("HAS_DIFFUSE_TEXTURE");
        out += "#define DIFFUSE_TEXCOORD inTexCoord" + std::to_string(key.diffuseSet & 3u) + "\n";
    }
    if (key.normalMap) {
        define("HAS_NORMAL_MAP");
        out += "#define BUMP_TEXCOORD inTexCoord" + std::to_string(key.bumpSet & 3u) + "\n";
    }
    if (key.heightMap) define("HAS_HEIGHT_MAP");
    if (key.tangents) define("HAS_TANGENTS");
    if (key.eyePosition) define("HAS_EYE_POSITION");
    if (key.horizonMarch) define("HORIZON_MARCH");
    if (key.countTaps) define("BUMP_COUNT_TAPS");
    if (key.outputShiftedUV) define("BUMP_OUTPUT_UV");
    define("TECHNIQUE_BITS", key.techniqueBits);
    out += multiTexturePrelude(key);
    return out;
}

std::string describe(const ShaderKey& key) {
    static constexpr std::array<std::string_view, 4> kPrograms = {"surface", "unlit", "background", "overlay"};
    std::string out{kPrograms[static_cast<std::size_t>(key.program)]};
    out += '/';
    out += bumpMethodName(key.bump);
    if (key.vertexColor) out += "+color";
    if (key.diffuseTexture) out += "+texture(set " + std::to_string(key.diffuseSet) + ")";
    if (key.normalMap) out += "+normalmap(set " + std::to_string(key.bumpSet) + ")";
    if (key.heightMap) out += "+heightmap";
    if (key.tangents) out += "+tangents";
    if (!key.eyePosition) out += "-eyeposition";
    if (key.horizonMarch) out += "+horizonmarch";
    if (key.techniqueBits != 0) out += "+bits" + std::to_string(key.techniqueBits);
    if (key.multiTextureStages != 0) out += "+multitexture(" + std::to_string(key.multiTextureStages) + ")";
    if (key.countTaps) out += "+taps";
    if (key.outputShiftedUV) out += "+uv";
    return out;
}

}  // namespace bumpview::renderer
