#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>

#include "core/fwd.h"
#include "internal/text_cache.h"
#include "renderer/gl_objects.h"
#include "renderer/statistics.h"

namespace bumpview::nodes {
class Node;
}

namespace bumpview::renderer {

/// One texture on the GPU, or the record that it could not be made.
struct GpuTexture {
    gl::Texture texture;          ///< id 0 when loading failed: the shape renders untextured.
    int channels = 0;             ///< 1 intensity, 2 intensity+alpha, 3 RGB, 4 RGBA (after alphaChannel NONE).
    bool translucent = false;     ///< Some alpha value is below 1 (the shape is blended).
    int width = 0;
    int height = 0;
    /// Horizon maps: the source's mip level that this texture's level 0 stands for.
    int baseLevel = 0;
    /// The largest red and alpha values of the texels as the shaders read them (alpha 255 without
    /// an alpha channel, red = the intensity of an intensity texture): no filtered read of any
    /// level exceeds them, so the height marches skip the layers above the highest height.
    std::uint8_t maxRed = 255;
    std::uint8_t maxAlpha = 255;
    bool ok() const { return texture.id() != 0; }
};

/// The largest side of a horizon map's level 0 (TextureCache::horizon): 1024² texels take 64 MiB
/// on the GPU (85 MiB with mips) and 32 MiB of slopes while they are computed.
inline constexpr int kMaxHorizonSide = 1024;

/// Layers of a horizon map: one per direction layer·22.5° (spec/techniques.md "steep-shadow").
inline constexpr int kHorizonLayers = 16;

/// What a texture is sampled for.
enum class TextureRole : std::uint8_t {
    Color,      ///< Colours and every other use: texels as stored.
    NormalMap,  ///< A normal map: green is inverted when the cache flips green.
};

/// Textures keyed by texture node and role: each ImageTexture/PixelTexture is decoded
/// and uploaded once, with mipmaps (twice only when one node is both a normal map and
/// something else while green is flipped). ImageTexture nodes that read the same files the same
/// way (same resolved url list, alphaChannel, repeatS/repeatT and TextureProperties node, same
/// green flip) share one texture, and so one horizon map. Failures are cached per node (warned
/// once at each node).
class TextureCache {
public:
    /// `flipGreenNormalMaps`: normal maps get G' = 255 − G at upload, which negates the
    /// decoded n.y exactly (RendererOptions::flipGreen).
    TextureCache(const core::SourceManager& sources, core::DiagnosticSink& sink, bool flipGreenNormalMaps = false)
        : sources_{&sources}, sink_{&sink}, flipGreen_{flipGreenNormalMaps} {}
    /// The texture of `node` (ImageTexture, PixelTexture, or a Text node's glyphs from texts()),
    /// uploading it the first time.
    /// Unsupported node types and images that cannot be loaded give a warning at the
    /// node and a GpuTexture with ok() false. Expects: a current context.
    const GpuTexture& get(const nodes::Node& node, Statistics& statistics, TextureRole role = TextureRole::Color);
    /// The horizon map of the heights the height-field programs read from `node`'s texture
    /// (get(node, role)): red for a height map (role Color), alpha for a normal map. A
    /// GL_TEXTURE_2D_ARRAY of kHorizonLayers RGBA8 layers with the source's mip levels, each level
    /// computed from that level's texels as the GPU holds them. Layer j, for direction φ = j·22.5°:
    /// red and green the normal's x and y after normalising (a normal map; 128 for a height map),
    /// blue the height, alpha √S(φ) read half a texel behind (imaging::horizonSlopes, S clamped
    /// to [0, 1], odd layers interpolated from their two neighbours). So the view march can read
    /// its heights from the light's layer and find the normal and that light's horizon in the
    /// texel it stops at. Lines wrap along the axes the source repeats, and end at the edges of
    /// the others. A source larger than kMaxHorizonSide on a side starts the horizon at its first
    /// level that is not (the texture then has fewer, smaller levels; its level 0 stands for the
    /// source's level baseLevel). Made once per key; ok() false when the source texture is not.
    const GpuTexture& horizon(const nodes::Node& node, Statistics& statistics, TextureRole role = TextureRole::Color);
    void clear() {
        horizons_.clear();
        shared_.clear();
        textures_.clear();
        texts_ = {};
    }
    /// The Text nodes' glyph images and layouts.
    TextCache& texts() { return texts_; }

private:
    struct Key {
        const nodes::Node* node;
        bool flipGreen;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& key) const {
            return std::hash<const nodes::Node*>{}(key.node) ^ static_cast<std::size_t>(key.flipGreen);
        }
    };
    /// A horizon map: its source texture and whether the heights are a normal map's alpha.
    struct HorizonKey {
        const GpuTexture* source;
        bool normalMap;
        bool operator==(const HorizonKey&) const = default;
    };
    struct HorizonKeyHash {
        std::size_t operator()(const HorizonKey& key) const {
            return std::hash<const GpuTexture*>{}(key.source) ^ static_cast<std::size_t>(key.normalMap);
        }
    };
    /// The directory that `node`'s relative urls resolve against (empty without a location).
    std::filesystem::path baseDirectory(const nodes::Node& node) const;
    /// What decides an ImageTexture's texels and sampling, for sharing; empty for other nodes.
    std::string imageSignature(const nodes::Node& node, bool flipGreen) const;
    const core::SourceManager* sources_;
    core::DiagnosticSink* sink_;
    bool flipGreen_;
    std::unordered_map<Key, std::shared_ptr<GpuTexture>, KeyHash> textures_;
    std::unordered_map<std::string, std::shared_ptr<GpuTexture>> shared_;  ///< by imageSignature
    std::unordered_map<HorizonKey, std::unique_ptr<GpuTexture>, HorizonKeyHash> horizons_;
    TextCache texts_;
};

}  // namespace bumpview::renderer
