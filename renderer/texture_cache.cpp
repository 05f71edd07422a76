#include "internal/texture_cache.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/diagnostics.h"
#include "core/parallel.h"
#include "core/source_file.h"
#include "imaging/horizon.h"
#include "imaging/image_io.h"
#include "internal/gl.h"
#include "nodes/node.h"

namespace bumpview::renderer {

namespace {

/// Decoded texels, bottom row first (GL convention: t = 0 is row 0), 8 bits per channel.
struct Texels {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<std::uint8_t> bytes;
};

bool hasScheme(const std::string& url) {
    const auto colon = url.find(':');
    if (colon == std::string::npos || colon < 2) return false;  // "C:" drive letters are paths
    return std::all_of(url.begin(), url.begin() + static_cast<std::ptrdiff_t>(colon),
                       [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.'; });
}

// A url with a scheme other than file: (http:, urn:, data:, ...): never read, kept as it is.
bool remoteUrl(const std::string& url) { return hasScheme(url) && url.rfind("file:", 0) != 0; }

std::filesystem::path resolveUrl(const std::string& url, const std::filesystem::path& base) {
    std::string path = url;
    if (path.rfind("file://", 0) == 0) path = path.substr(7);
    std::filesystem::path p(path);
    if (p.is_absolute() || base.empty()) return p;
    return base / p;
}

Texels fromImage(const imaging::Image& image) {
    Texels texels;
    texels.width = image.width();
    texels.height = image.height();
    texels.channels = image.channels();
    texels.bytes.resize(static_cast<std::size_t>(texels.width) * texels.height * texels.channels);
    std::size_t i = 0;
    for (int row = 0; row < texels.height; ++row) {
        const int y = texels.height - 1 - row;  // imaging rows start at the top
        for (int x = 0; x < texels.width; ++x) {
            for (int c = 0; c < texels.channels; ++c) texels.bytes[i++] = imaging::quantize8(image.at(x, y, c));
        }
    }
    return texels;
}

/// SFImage (ISO/IEC 19775-1 §5.3.6): pixels from the lower left, one integer each,
/// 0xRRGGBBAA with as many bytes as components.
Texels fromSFImage(const nodes::Image& image) {
    Texels texels;
    texels.width = image.width;
    texels.height = image.height;
    texels.channels = image.components;
    const std::size_t count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    texels.bytes.resize(count * static_cast<std::size_t>(image.components));
    for (std::size_t p = 0; p < count; ++p) {
        const std::uint32_t packed = image.pixels[p];
        for (int c = 0; c < image.components; ++c) {
            const int shift = 8 * (image.components - 1 - c);
            texels.bytes[p * image.components + c] = static_cast<std::uint8_t>((packed >> shift) & 0xffu);
        }
    }
    return texels;
}

/// Mip levels of a full chain down to 1x1 (glTextureStorage2D's count).
int mipLevels(int width, int height) { return 1 + static_cast<int>(std::floor(std::log2(std::max(width, height)))); }

GLint wrapMode(const std::string& mode, bool repeatFallback) {
    if (mode == "CLAMP" || mode == "CLAMP_TO_EDGE") return GL_CLAMP_TO_EDGE;
    if (mode == "CLAMP_TO_BOUNDARY") return GL_CLAMP_TO_BORDER;
    if (mode == "MIRRORED_REPEAT") return GL_MIRRORED_REPEAT;
    if (mode == "REPEAT") return GL_REPEAT;
    return repeatFallback ? GL_REPEAT : GL_CLAMP_TO_EDGE;
}

}  // namespace

std::filesystem::path TextureCache::baseDirectory(const nodes::Node& node) const {
    if (!node.loc().valid()) return {};
    return std::filesystem::path(sources_->file(node.loc().file).path()).parent_path();
}

std::string TextureCache::imageSignature(const nodes::Node& node, bool flipGreen) const {
    if (!node.type().isA("ImageTexture")) return {};
    // Fields joined by '\n', which no url, path or alphaChannel value holds unescaped.
    std::string signature = flipGreen ? "flip\n" : "\n";
    const std::filesystem::path base = baseDirectory(node);
    if (const auto* urls = node.find<nodes::MFString>("url"))
        for (const std::string& url : *urls)
            signature += (remoteUrl(url) ? url : resolveUrl(url, base).lexically_normal().string()) + '\n';
    const auto* alphaChannel = node.find<nodes::SFString>("alphaChannel");
    const auto* repeatS = node.find<nodes::SFBool>("repeatS");
    const auto* repeatT = node.find<nodes::SFBool>("repeatT");
    const auto* properties = node.find<nodes::SFNode>("textureProperties");
    signature += (alphaChannel != nullptr ? *alphaChannel : std::string()) + '\n';
    signature += repeatS == nullptr || *repeatS ? 'S' : 's';
    signature += repeatT == nullptr || *repeatT ? 'T' : 't';
    signature += std::to_string(reinterpret_cast<std::uintptr_t>(properties != nullptr ? *properties : nullptr));
    return signature;
}

const GpuTexture& TextureCache::get(const nodes::Node& node, Statistics& statistics, TextureRole role) {
    const Key key{&node, flipGreen_ && role == TextureRole::NormalMap};
    auto found = textures_.find(key);
    if (found != textures_.end()) return *found->second;
    const std::string signature = imageSignature(node, key.flipGreen);
    if (!signature.empty()) {
        auto shared = shared_.find(signature);
        if (shared != shared_.end()) return *textures_.emplace(key, shared->second).first->second;
    }
    auto entry = std::make_shared<GpuTexture>();
    GpuTexture& result = *entry;
    textures_.emplace(key, entry);

    Texels texels;
    bool loaded = false;
    const std::string& typeName = node.type().name();
    // What a failure costs the picture (the first use of a node decides, failures are cached).
    const std::string consequence =
        role == TextureRole::NormalMap ? "the shape is drawn without its normal map" : "the shape is drawn untextured";
    if (node.type().isA("ImageTexture")) {
        const auto* urls = node.find<nodes::MFString>("url");
        const std::filesystem::path base = baseDirectory(node);
        std::string reasons;
        for (const std::string& url : urls ? *urls : nodes::MFString{}) {
            if (remoteUrl(url)) {
                reasons += "; '" + url + "': only local files are read";
                continue;
            }
            core::DiagnosticList attempt;
            auto image = imaging::loadImage(resolveUrl(url, base), attempt, node.loc());
            if (image && !image->empty()) {
                texels = fromImage(*image);
                loaded = true;
                break;
            }
            for (const core::Diagnostic& d : attempt.all()) reasons += "; " + d.message;
        }
        if (!loaded) {
            if (urls == nullptr || urls->empty()) reasons = "; the url list is empty";
            sink_->warning(node.loc(), "cannot load any url of '" + typeName + "', " + consequence +
                                           reasons);
        }
    } else if (node.type().isA("PixelTexture")) {
        const auto* image = node.find<nodes::SFImage>("image");
        const bool valid = image != nullptr && image->width > 0 && image->height > 0 && image->components >= 1 &&
                           image->components <= 4 &&
                           image->pixels.size() ==
                               static_cast<std::size_t>(image->width) * static_cast<std::size_t>(image->height);
        if (valid) {
            texels = fromSFImage(*image);
            loaded = true;
        } else {
            sink_->warning(node.loc(), "'PixelTexture' has an empty or inconsistent image, " + consequence);
        }
    } else if (node.type().isA("Text")) {
        // Failures were reported by the text cache, and such a Text has no quads to draw.
        const imaging::Image& glyphs = texts_.get(node, *sink_).image;
        if (!glyphs.empty()) {
            texels = fromImage(glyphs);
            loaded = true;
        }
    } else {
        sink_->warning(node.loc(), "texture node '" + typeName + "' is not supported, " + consequence);
    }
    if (!loaded) return result;

    const auto* alphaChannel = node.find<nodes::SFString>("alphaChannel");
    if (alphaChannel != nullptr && *alphaChannel == "NONE" && (texels.channels == 2 || texels.channels == 4)) {
        // Drop the alpha channel: 2 -> 1, 4 -> 3 components.
        const int from = texels.channels;
        const int to = from - 1;
        std::vector<std::uint8_t> bytes;
        bytes.reserve(texels.bytes.size() / from * to);
        for (std::size_t i = 0; i < texels.bytes.size(); i += from)
            bytes.insert(bytes.end(), texels.bytes.begin() + static_cast<std::ptrdiff_t>(i),
                         texels.bytes.begin() + static_cast<std::ptrdiff_t>(i + to));
        texels.bytes.swap(bytes);
        texels.channels = to;
    }
    if (key.flipGreen && texels.channels >= 3) {
        const auto stride = static_cast<std::size_t>(texels.channels);
        for (std::size_t i = 1; i < texels.bytes.size(); i += stride)
            texels.bytes[i] = static_cast<std::uint8_t>(255 - texels.bytes[i]);
    }
    const auto stride = static_cast<std::size_t>(texels.channels);
    std::uint8_t maxRed = 0;
    for (std::size_t i = 0; i < texels.bytes.size(); i += stride) maxRed = std::max(maxRed, texels.bytes[i]);
    result.maxRed = maxRed;
    if (texels.channels == 2 || texels.channels == 4) {
        std::uint8_t minAlpha = 255, maxAlpha = 0;
        for (std::size_t i = stride - 1; i < texels.bytes.size(); i += stride) {
            minAlpha = std::min(minAlpha, texels.bytes[i]);
            maxAlpha = std::max(maxAlpha, texels.bytes[i]);
        }
        result.translucent = minAlpha < 255;
        result.maxAlpha = maxAlpha;
    }

    static constexpr GLenum kFormats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    static constexpr GLenum kInternal[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
    const int levels = mipLevels(texels.width, texels.height);
    gl::Texture texture(GL_TEXTURE_2D);
    const GLuint id = texture.id();
    glTextureStorage2D(id, levels, kInternal[texels.channels - 1], texels.width, texels.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(id, 0, 0, 0, texels.width, texels.height, kFormats[texels.channels - 1], GL_UNSIGNED_BYTE,
                        texels.bytes.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    // Intensity textures read as (L, L, L, A): the shaders see one layout.
    if (texels.channels == 1) {
        const GLint swizzle[] = {GL_RED, GL_RED, GL_RED, GL_ONE};
        glTextureParameteriv(id, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    } else if (texels.channels == 2) {
        const GLint swizzle[] = {GL_RED, GL_RED, GL_RED, GL_GREEN};
        glTextureParameteriv(id, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    }
    glGenerateTextureMipmap(id);

    // Defaults: trilinear with mipmaps, repeatS/repeatT. TextureProperties overrides
    // (spec/rendering.md "Textures").
    const auto* repeatS = node.find<nodes::SFBool>("repeatS");
    const auto* repeatT = node.find<nodes::SFBool>("repeatT");
    GLint wrapS = (repeatS == nullptr || *repeatS) ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    GLint wrapT = (repeatT == nullptr || *repeatT) ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    GLint minFilter = GL_LINEAR_MIPMAP_LINEAR;
    GLint magFilter = GL_LINEAR;
    float anisotropy = 1.0f;
    const auto* propertiesField = node.find<nodes::SFNode>("textureProperties");
    if (propertiesField != nullptr && *propertiesField != nullptr) {
        const nodes::Node& properties = **propertiesField;
        wrapS = wrapMode(properties.get<nodes::SFString>("boundaryModeS"), wrapS == GL_REPEAT);
        wrapT = wrapMode(properties.get<nodes::SFString>("boundaryModeT"), wrapT == GL_REPEAT);
        const std::string& mag = properties.get<nodes::SFString>("magnificationFilter");
        if (mag == "NEAREST_PIXEL") magFilter = GL_NEAREST;
        const std::string& min = properties.get<nodes::SFString>("minificationFilter");
        if (min == "NEAREST_PIXEL") minFilter = GL_NEAREST;
        else if (min == "AVG_PIXEL") minFilter = GL_LINEAR;
        else if (min == "NEAREST_PIXEL_NEAREST_MIPMAP") minFilter = GL_NEAREST_MIPMAP_NEAREST;
        else if (min == "NEAREST_PIXEL_AVG_MIPMAP") minFilter = GL_NEAREST_MIPMAP_LINEAR;
        else if (min == "AVG_PIXEL_NEAREST_MIPMAP") minFilter = GL_LINEAR_MIPMAP_NEAREST;
        anisotropy = std::max(1.0f, properties.get<nodes::SFFloat>("anisotropicDegree"));
        const glm::vec4 border = properties.get<nodes::SFColorRGBA>("borderColor").rgba;
        glTextureParameterfv(id, GL_TEXTURE_BORDER_COLOR, &border.x);
    }
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, wrapS);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, wrapT);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, minFilter);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, magFilter);
    if (anisotropy > 1.0f && GLAD_GL_ARB_texture_filter_anisotropic) {
        GLfloat maximum = 1.0f;
        glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &maximum);
        glTextureParameterf(id, GL_TEXTURE_MAX_ANISOTROPY, std::min(anisotropy, maximum));
    }

    result.texture = std::move(texture);
    result.channels = texels.channels;
    result.width = texels.width;
    result.height = texels.height;
    if (!signature.empty()) shared_.emplace(signature, std::move(entry));
    ++statistics.texturesUploaded;
    statistics.textureBytes += static_cast<std::uint64_t>(texels.bytes.size()) * 4u / 3u;
    return result;
}

namespace {

/// One layer of a horizon map at one level: for direction φ = layer·22.5°, the horizon S(φ) of
/// each texel — a lattice direction's own, else the straight-wall interpolation of its two
/// neighbours, (S_k + S_k+1)·sin 22.5°/sin 45° — read bilinearly half a texel behind the texel
/// (at p − ½·(cos φ, sin φ), wrapped or clamped as the lines are), as √S in [0, 1] → alpha, next to
/// the level's `surface` texels (normal xy and height) in red, green and blue.
void horizonLayer(std::span<const float> slopes, std::size_t width, std::size_t height, int layer,
                  const imaging::HorizonOptions& options, std::span<const std::uint8_t> surface,
                  std::vector<float>& scratch, std::uint8_t* out) {
    const std::size_t count = width * height;
    const float* field = &slopes[static_cast<std::size_t>(layer / 2) * count];
    if (layer % 2 == 1) {
        // sin 22.5° / sin 45°
        constexpr float kMiddle = 0.541196100f;
        const float* next = &slopes[static_cast<std::size_t>((layer / 2 + 1) % imaging::kHorizonDirections) * count];
        scratch.resize(count);
        for (std::size_t i = 0; i < count; ++i) scratch[i] = (field[i] + next[i]) * kMiddle;
        field = scratch.data();
    }
    const double angle = layer * (std::numbers::pi / 8.0);
    // Where each texel reads, in texels: floor and fraction of the half-texel offset.
    const double offsetX = -0.5 * std::cos(angle);
    const double offsetY = -0.5 * std::sin(angle);
    const auto floorX = static_cast<std::ptrdiff_t>(std::floor(offsetX));
    const auto floorY = static_cast<std::ptrdiff_t>(std::floor(offsetY));
    const auto fx = static_cast<float>(offsetX - static_cast<double>(floorX));
    const auto fy = static_cast<float>(offsetY - static_cast<double>(floorY));
    auto index = [](std::ptrdiff_t i, std::size_t size, bool wrap) {
        const auto n = static_cast<std::ptrdiff_t>(size);
        if (wrap) return static_cast<std::size_t>(((i % n) + n) % n);
        return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(i, 0, n - 1));
    };
    // The two columns each texel reads, found once per layer (a per-texel modulo took most of the time).
    std::vector<std::size_t> columns(2 * width);
    for (std::size_t x = 0; x < width; ++x) {
        const auto px = static_cast<std::ptrdiff_t>(x) + floorX;
        columns[2 * x] = index(px, width, options.wrapX);
        columns[2 * x + 1] = index(px + 1, width, options.wrapX);
    }
    for (std::size_t y = 0; y < height; ++y) {
        const auto py = static_cast<std::ptrdiff_t>(y) + floorY;
        const float* row0 = field + index(py, height, options.wrapY) * width;
        const float* row1 = field + index(py + 1, height, options.wrapY) * width;
        for (std::size_t x = 0; x < width; ++x) {
            const std::size_t x0 = columns[2 * x];
            const std::size_t x1 = columns[2 * x + 1];
            const float top = row0[x0] + fx * (row0[x1] - row0[x0]);
            const float bottom = row1[x0] + fx * (row1[x1] - row1[x0]);
            const float value = std::clamp(top + fy * (bottom - top), 0.0f, 1.0f);
            const std::size_t i = y * width + x;
            std::uint8_t* texel = out + i * 4;
            texel[0] = surface[i * 3];
            texel[1] = surface[i * 3 + 1];
            texel[2] = surface[i * 3 + 2];
            texel[3] = static_cast<std::uint8_t>(std::sqrt(value) * 255.0f + 0.5f);
        }
    }
}

/// A normal-map texel's x and y after normalising (2·rgb − 1), as unsigned bytes: with z ≥ 0
/// rebuilt as √(1 − x² − y²) they give the direction the shaders normalise, whatever normalScale.
/// A texel that decodes to (almost) nothing — the shaders' 1e-4 on the squared length — stays
/// (128, 128), the flat normal.
std::array<std::uint8_t, 2> normalisedXY(const std::uint8_t* rgb) {
    const glm::vec3 n = glm::vec3(rgb[0], rgb[1], rgb[2]) * (2.0f / 255.0f) - 1.0f;
    const float length2 = glm::dot(n, n);
    const glm::vec2 xy = length2 > 1e-4f ? glm::vec2(n) / std::sqrt(length2) : glm::vec2(0.0f);
    auto byte = [](float v) { return static_cast<std::uint8_t>(std::clamp((v * 0.5f + 0.5f) * 255.0f + 0.5f, 0.0f, 255.0f)); };
    return {byte(xy.x), byte(xy.y)};
}

}  // namespace

const GpuTexture& TextureCache::horizon(const nodes::Node& node, Statistics& statistics, TextureRole role) {
    const GpuTexture& source = get(node, statistics, role);
    const HorizonKey key{&source, role == TextureRole::NormalMap};
    auto found = horizons_.find(key);
    if (found != horizons_.end()) return *found->second;
    GpuTexture& result = *horizons_.emplace(key, std::make_unique<GpuTexture>()).first->second;
    if (!source.ok()) return result;

    // The channel the programs read as height: a height map's red (every layout has it there),
    // a normal map's alpha (a luminance-alpha texture keeps it in green, an RGB one reads 1).
    const bool normalMap = role == TextureRole::NormalMap;
    std::size_t channel = 0;
    if (normalMap) channel = source.channels == 2 ? 1 : 3;
    const int levels = mipLevels(source.width, source.height);
    // Lines wrap where the source repeats; any other mode (clamp, border, mirrored) ends them at
    // the edge (spec/techniques.md "steep-shadow").
    GLint wrapS = GL_REPEAT, wrapT = GL_REPEAT;
    glGetTextureParameteriv(source.texture.id(), GL_TEXTURE_WRAP_S, &wrapS);
    glGetTextureParameteriv(source.texture.id(), GL_TEXTURE_WRAP_T, &wrapT);
    imaging::HorizonOptions options;
    options.wrapX = wrapS == GL_REPEAT;
    options.wrapY = wrapT == GL_REPEAT;
    options.threads = core::hardwareThreads();
    // The horizon starts at the first level no side of which exceeds kMaxHorizonSide.
    int first = 0;
    while (std::max(source.width >> first, source.height >> first) > kMaxHorizonSide) ++first;
    gl::Texture texture(GL_TEXTURE_2D_ARRAY);
    const GLuint id = texture.id();
    glTextureStorage3D(id, levels - first, GL_RGBA8, std::max(1, source.width >> first),
                       std::max(1, source.height >> first), kHorizonLayers);
    std::vector<std::uint8_t> rgba;
    std::vector<std::uint8_t> surface;  // per texel: normal x, y and height, as the layers hold them
    std::vector<float> heights;
    std::vector<float> slopes;  // level 0's size; smaller levels reuse it
    std::vector<std::uint8_t> layers;
    std::uint64_t bytes = 0;
    for (int level = first; level < levels; ++level) {
        const int width = std::max(1, source.width >> level);
        const int height = std::max(1, source.height >> level);
        const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        rgba.resize(count * 4);
        glGetTextureImage(source.texture.id(), level, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(rgba.size()),
                          rgba.data());
        heights.resize(count);
        surface.resize(count * 3);
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint8_t* texel = &rgba[i * 4];
            heights[i] = static_cast<float>(texel[channel]) / 255.0f;
            // An intensity(-alpha) normal map reads (L, L, L) in the shaders (TextureCache::get's swizzle).
            const std::uint8_t rgb[3] = {texel[0], source.channels <= 2 ? texel[0] : texel[1],
                                         source.channels <= 2 ? texel[0] : texel[2]};
            const std::array<std::uint8_t, 2> xy = normalMap ? normalisedXY(rgb) : std::array<std::uint8_t, 2>{128, 128};
            surface[i * 3] = xy[0];
            surface[i * 3 + 1] = xy[1];
            surface[i * 3 + 2] = texel[channel];
        }
        options.spacingX = static_cast<double>(source.width) / width;
        options.spacingY = static_cast<double>(source.height) / height;
        slopes.resize(count * imaging::kHorizonDirections);
        imaging::horizonSlopes(heights, width, height, slopes, options);
        layers.resize(count * 4 * kHorizonLayers);
        core::parallelRanges(kHorizonLayers, std::min<std::size_t>(options.threads, kHorizonLayers),
                             [&](std::size_t, std::size_t begin, std::size_t end) {
                                 std::vector<float> scratch;
                                 for (std::size_t layer = begin; layer < end; ++layer)
                                     horizonLayer(std::span<const float>(slopes.data(), count * imaging::kHorizonDirections),
                                                  static_cast<std::size_t>(width), static_cast<std::size_t>(height),
                                                  static_cast<int>(layer), options, surface, scratch,
                                                  &layers[layer * count * 4]);
                             });
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage3D(id, level - first, 0, 0, 0, width, height, kHorizonLayers, GL_RGBA, GL_UNSIGNED_BYTE,
                            layers.data());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        bytes += layers.size();
    }
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, options.wrapX ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, options.wrapY ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    // Every read is at a whole level (steep's ℓ), so the nearest level is the exact one.
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    result.texture = std::move(texture);
    result.channels = 4;
    result.width = std::max(1, source.width >> first);
    result.height = std::max(1, source.height >> first);
    result.baseLevel = first;
    ++statistics.texturesUploaded;
    statistics.textureBytes += bytes;
    return result;
}

}  // namespace bumpview::renderer
