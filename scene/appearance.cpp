#include "scene/appearance.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/shortest_decimal.h"
#include "nodes/node.h"

namespace bumpview::scene {

void OnceReporter::warning(const nodes::Node& node, std::string_view kind, std::string message) {
    if (first(node, kind)) sink_.warning(node.loc(), std::move(message));
}

void OnceReporter::error(const nodes::Node& node, std::string_view kind, std::string message) {
    if (first(node, kind)) sink_.error(node.loc(), std::move(message));
}

bool OnceReporter::first(const nodes::Node& node, std::string_view kind) {
    return reported_.emplace(&node, std::string{kind}).second;
}

namespace {

std::string rangeText(float low, float high) {
    return std::isinf(high) ? ">= " + core::shortestDecimal(low)
                            : "in [" + core::shortestDecimal(low) + ", " + core::shortestDecimal(high) + "]";
}

glm::vec3 clampedVec3(const nodes::Node& node, std::string_view name, const glm::vec3& value, float low, float high,
                      OnceReporter& reporter) {
    const glm::vec3 clamped = glm::clamp(value, glm::vec3(low), glm::vec3(high));
    if (clamped != value)
        reporter.warning(node, name, "'" + std::string{name} + "' must be " + rangeText(low, high) + ", found " +
                                         core::shortestDecimals({&value.x, 3}) + "; using " + core::shortestDecimals({&clamped.x, 3}));
    return clamped;
}

}  // namespace

float rangedFloat(const nodes::Node& node, std::string_view name, float fallback, float low, float high,
                  OnceReporter& reporter) {
    const float value = fieldOr<nodes::SFFloat>(node, name, fallback);
    const float clamped = std::clamp(value, low, high);
    if (clamped != value)
        reporter.warning(node, name, "'" + std::string{name} + "' must be " + rangeText(low, high) + ", found " +
                                         core::shortestDecimal(value) + "; using " + core::shortestDecimal(clamped));
    return clamped;
}

glm::vec3 rangedColor(const nodes::Node& node, std::string_view name, glm::vec3 fallback, OnceReporter& reporter) {
    return clampedVec3(node, name, fieldOr<nodes::SFColor>(node, name, {fallback}).rgb, 0.0f, 1.0f, reporter);
}

glm::vec3 rangedVec3(const nodes::Node& node, std::string_view name, glm::vec3 fallback, float low, float high,
                     OnceReporter& reporter) {
    return clampedVec3(node, name, fieldOr<nodes::SFVec3f>(node, name, fallback), low, high, reporter);
}

namespace {

constexpr std::array kModes = {
    "MODULATE",   "MODULATE2X",        "MODULATE4X",        "REPLACE",           "SUBTRACT",
    "ADD",        "ADDSIGNED",         "ADDSIGNED2X",       "ADDSMOOTH",         "BLENDDIFFUSEALPHA",
    "BLENDTEXTUREALPHA", "BLENDFACTORALPHA", "BLENDCURRENTALPHA", "MODULATEALPHA_ADDCOLOR",
    "MODULATEINVALPHA_ADDCOLOR", "MODULATEINVCOLOR_ADDALPHA", "OFF", "SELECTARG1", "SELECTARG2", "DOTPRODUCT3"};
constexpr std::array kSources = {"", "DIFFUSE", "SPECULAR", "FACTOR"};
constexpr std::array kFunctions = {"", "COMPLEMENT", "ALPHAREPLICATE"};

template <std::size_t N>
bool contains(const std::array<const char*, N>& names, const std::string& value) {
    return std::any_of(names.begin(), names.end(), [&](const char* name) { return value == name; });
}

const nodes::Node* nodeField(const nodes::Node& node, std::string_view field) {
    const nodes::SFNode* value = node.find<nodes::SFNode>(field);
    return value != nullptr && *value != nullptr ? (*value)->effective() : nullptr;
}

std::vector<const nodes::Node*> nodeList(const nodes::Node& node, std::string_view field) {
    std::vector<const nodes::Node*> out;
    if (const nodes::MFNode* list = node.find<nodes::MFNode>(field))
        for (const nodes::Node* n : *list) out.push_back(n != nullptr ? n->effective() : nullptr);
    return out;
}

std::string upperTrimmed(std::string_view text) {
    std::size_t begin = 0;
    std::size_t end = text.size();
    while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
    while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
    std::string out{text.substr(begin, end - begin)};
    for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

glm::mat3 transformOf(const nodes::Node* node) {
    return node != nullptr && node->type().isA("TextureTransform") ? textureTransformMatrix(*node) : glm::mat3{1.0f};
}

/// The geometry's texture-coordinate nodes, one per set (a MultiTextureCoordinate's children).
std::vector<const nodes::Node*> coordinateSets(const nodes::Node& geometry) {
    const nodes::Node* texCoord = nodeField(geometry, "texCoord");
    if (texCoord == nullptr) return {};
    if (texCoord->type().isA("MultiTextureCoordinate")) return nodeList(*texCoord, "texCoord");
    return {texCoord};
}

/// Appearance.textureTransform as a list: one entry, or a MultiTextureTransform's children.
std::vector<const nodes::Node*> transformList(const nodes::Node* appearance, bool* isMulti) {
    *isMulti = false;
    const nodes::Node* t = appearance != nullptr ? nodeField(*appearance, "textureTransform") : nullptr;
    if (t == nullptr) return {};
    if (t->type().isA("MultiTextureTransform")) {
        *isMulti = true;
        return nodeList(*t, "textureTransform");
    }
    return {t};
}

/// Stage i samples coordinate set i; with fewer sets than stages, the last set serves the rest,
/// and a geometry without explicit sets has only set 0 (its default mapping).
std::uint8_t setForStage(std::size_t stage, std::size_t setCount) {
    if (setCount == 0) return 0;
    return static_cast<std::uint8_t>(std::min<std::size_t>({stage, setCount - 1, 255}));
}

struct Context {
    const nodes::Node* appearance = nullptr;
    const nodes::Node* geometry = nullptr;
    std::vector<const nodes::Node*> sets;
    std::vector<const nodes::Node*> transforms;
    bool multiTransform = false;
    OnceReporter* reporter = nullptr;
};

/// Transform 0: Appearance.textureTransform, or the first child of a MultiTextureTransform.
glm::mat3 firstTransform(const Context& c) { return c.transforms.empty() ? glm::mat3{1.0f} : transformOf(c.transforms.front()); }

/// spec/extension.md §4: a non-empty mapping picks the coordinates and transform whose
/// `mapping` matches; empty means set 0 and transform 0.
void resolveMapping(const Context& c, const nodes::Node& owner, std::string_view mappingField, std::uint8_t& set,
                    glm::mat3& transform) {
    const std::string mapping = fieldOr<nodes::SFString>(owner, mappingField, "");
    set = 0;
    transform = firstTransform(c);
    if (mapping.empty()) return;
    transform = glm::mat3{1.0f};
    for (const nodes::Node* t : c.transforms)
        if (t != nullptr && fieldOr<nodes::SFString>(*t, "mapping", "") == mapping) {
            transform = transformOf(t);
            break;
        }
    for (std::size_t i = 0; i < c.sets.size(); ++i)
        if (c.sets[i] != nullptr && fieldOr<nodes::SFString>(*c.sets[i], "mapping", "") == mapping) {
            set = static_cast<std::uint8_t>(std::min<std::size_t>(i, 255));
            return;
        }
    c.reporter->warning(owner, mappingField,
                        "'" + std::string{mappingField} + "' names no texture coordinates with mapping '" + mapping +
                            "'; using set 0");
}

MaterialTexture materialTexture(const Context& c, const nodes::Node& material, std::string_view textureField,
                                std::string_view mappingField) {
    MaterialTexture out;
    out.texture = nodeField(material, textureField);
    if (out.texture != nullptr) resolveMapping(c, material, mappingField, out.texCoordSet, out.transform);
    return out;
}

void resolveMaterialInto(MaterialInputs& m, const Context& c) {
    const nodes::Node* node = c.appearance != nullptr ? nodeField(*c.appearance, "material") : nullptr;
    if (node == nullptr) return;
    const nodes::NodeType& type = node->type();
    m.node = node;
    OnceReporter& reporter = *c.reporter;
    if (type.isA("Material")) {
        m.kind = MaterialKind::Material;
        m.diffuseColor = rangedColor(*node, "diffuseColor", m.diffuseColor, reporter);
        m.specularColor = rangedColor(*node, "specularColor", m.specularColor, reporter);
        m.ambientIntensity = rangedFloat(*node, "ambientIntensity", m.ambientIntensity, 0.0f, 1.0f, reporter);
        m.shininess = rangedFloat(*node, "shininess", m.shininess, 0.0f, 1.0f, reporter);
        m.diffuseTexture = materialTexture(c, *node, "diffuseTexture", "diffuseTextureMapping");
        m.specularTexture = materialTexture(c, *node, "specularTexture", "specularTextureMapping");
        m.ambientTexture = materialTexture(c, *node, "ambientTexture", "ambientTextureMapping");
        m.shininessTexture = materialTexture(c, *node, "shininessTexture", "shininessTextureMapping");
        m.occlusionTexture = materialTexture(c, *node, "occlusionTexture", "occlusionTextureMapping");
    } else if (type.isA("PhysicalMaterial")) {
        m.kind = MaterialKind::Physical;
        m.baseColor = rangedColor(*node, "baseColor", m.baseColor, reporter);
        m.metallic = rangedFloat(*node, "metallic", m.metallic, 0.0f, 1.0f, reporter);
        m.roughness = rangedFloat(*node, "roughness", m.roughness, 0.0f, 1.0f, reporter);
        m.diffuseTexture = materialTexture(c, *node, "baseTexture", "baseTextureMapping");
        m.metallicRoughnessTexture =
            materialTexture(c, *node, "metallicRoughnessTexture", "metallicRoughnessTextureMapping");
        m.occlusionTexture = materialTexture(c, *node, "occlusionTexture", "occlusionTextureMapping");
    } else if (type.isA("UnlitMaterial")) {
        m.kind = MaterialKind::Unlit;
    } else {
        m.node = nullptr;
        return;
    }
    m.emissiveColor = rangedColor(*node, "emissiveColor", m.emissiveColor, reporter);
    m.emissiveTexture = materialTexture(c, *node, "emissiveTexture", "emissiveTextureMapping");
    m.transparency = rangedFloat(*node, "transparency", m.transparency, 0.0f, 1.0f, reporter);
    m.occlusionStrength = rangedFloat(*node, "occlusionStrength", m.occlusionStrength, 0.0f, 1.0f, reporter);
}

/// One part of a MultiTexture mode/source/function entry, already upper-cased; an empty
/// or invalid one becomes `fallback` (invalid ones with a warning).
template <std::size_t N>
std::string checkedEntry(const Context& c, const nodes::Node& multi, const std::string& value, std::size_t stage,
                         std::string_view field, const char* fallback, const std::array<const char*, N>& allowed) {
    if (value.empty()) return fallback;
    if (contains(allowed, value)) return value;
    const std::string fallbackText = "'" + std::string{fallback} + "'";
    c.reporter->warning(multi, std::string{field} + std::to_string(stage) + value,
                        "'" + std::string{field} + "' of stage " + std::to_string(stage) + " is '" + value +
                            "', which is not a MultiTexture " + std::string{field} + "; using " + fallbackText);
    return fallback;
}

std::string entryAt(const nodes::MFString* list, std::size_t i) { return list != nullptr && i < list->size() ? (*list)[i] : ""; }

void resolveTexturesInto(std::vector<TextureStage>& stages, const Context& c) {
    const nodes::Node* texture = c.appearance != nullptr ? nodeField(*c.appearance, "texture") : nullptr;
    if (texture == nullptr) return;
    if (texture->type().isA("X3DSingleTextureNode")) {
        TextureStage stage;
        stage.texture = texture;
        stage.transform = firstTransform(c);
        stages.push_back(std::move(stage));
        return;
    }
    if (!texture->type().isA("MultiTexture")) return;
    const auto* modes = texture->find<nodes::MFString>("mode");
    const auto* sources = texture->find<nodes::MFString>("source");
    const auto* functions = texture->find<nodes::MFString>("function");
    const glm::vec3 color = fieldOr<nodes::SFColor>(*texture, "color", {glm::vec3(1.0f)}).rgb;
    const float alpha = fieldOr<nodes::SFFloat>(*texture, "alpha", 1.0f);
    const std::vector<const nodes::Node*> children = nodeList(*texture, "texture");
    for (std::size_t i = 0; i < children.size(); ++i) {
        // A NULL or non-single entry keeps its stage index (stage i still samples set i) but draws nothing.
        if (children[i] == nullptr || !children[i]->type().isA("X3DSingleTextureNode")) continue;
        TextureStage stage;
        stage.texture = children[i];
        stage.fromMultiTexture = true;
        const SplitEntry mode = splitMultiTextureEntry(entryAt(modes, i));
        const SplitEntry source = splitMultiTextureEntry(entryAt(sources, i));
        stage.mode = checkedEntry(c, *texture, mode.rgb, i, "mode", "MODULATE", kModes);
        stage.modeAlpha = checkedEntry(c, *texture, mode.alpha, i, "mode", "MODULATE", kModes);
        stage.source = checkedEntry(c, *texture, source.rgb, i, "source", "", kSources);
        stage.sourceAlpha = checkedEntry(c, *texture, source.alpha, i, "source", "", kSources);
        stage.function = checkedEntry(c, *texture, upperTrimmed(entryAt(functions, i)), i, "function", "", kFunctions);
        stage.factorColor = color;
        stage.factorAlpha = alpha;
        stage.texCoordSet = setForStage(i, c.sets.size());
        // §18.4.3: with MultiTexture only a MultiTextureTransform counts; a plain TextureTransform
        // (and missing entries) mean identity.
        if (c.multiTransform && i < c.transforms.size()) stage.transform = transformOf(c.transforms[i]);
        stages.push_back(std::move(stage));
    }
}

bool isValidScale(float value, bool allowZero) { return std::isfinite(value) && (allowZero ? value >= 0.0f : value > 0.0f); }

void resolveBumpInto(BumpInputs& bump, const MaterialInputs& material, const Context& c) {
    OnceReporter& reporter = *c.reporter;
    const nodes::Node* appearance = c.appearance;
    const nodes::Node* normalMap = appearance != nullptr ? nodeField(*appearance, "normalMap") : nullptr;
    const nodes::Node* heightMap = appearance != nullptr ? nodeField(*appearance, "heightMap") : nullptr;
    const nodes::Node* oneSided =
        material.node != nullptr && material.node->type().isA("X3DOneSidedMaterialNode") ? material.node : nullptr;
    const nodes::Node* normalTexture = oneSided != nullptr ? nodeField(*oneSided, "normalTexture") : nullptr;

    if (normalTexture != nullptr) {
        if (normalMap != nullptr)
            reporter.warning(*appearance, "normalMap-ignored",
                             "'normalMap' is ignored because the material has a 'normalTexture'");
        if (!normalTexture->type().isA("X3DTexture2DNode")) {
            reporter.warning(*oneSided, "normalTexture-type",
                             "'normalTexture' of type '" + normalTexture->type().name() +
                                 "' is not a 2D texture; the normal map is ignored");
        } else {
            bump.source = NormalMapSource::MaterialNormalTexture;
            bump.normalMap = normalTexture;
            const float scale = fieldOr<nodes::SFFloat>(*oneSided, "normalScale", 1.0f);
            if (isValidScale(scale, true)) {
                bump.normalScale = scale;
            } else {
                reporter.warning(*oneSided, "normalScale",
                                 "'normalScale' must be >= 0, found " + core::shortestDecimal(scale) + "; using the default 1");
            }
            resolveMapping(c, *oneSided, "normalTextureMapping", bump.texCoordSet, bump.transform);
        }
    } else if (normalMap != nullptr) {
        bump.source = NormalMapSource::AppearanceNormalMap;
        bump.normalMap = normalMap;
        bump.texCoordSet = 0;
        bump.transform = firstTransform(c);
    }

    if (bump.source == NormalMapSource::None) {
        if (heightMap != nullptr)
            reporter.warning(*appearance, "heightMap-alone", "'heightMap' is ignored without a normal map");
        return;
    }
    bump.heightMap = heightMap;
    if (appearance != nullptr) {
        const float scale = fieldOr<nodes::SFFloat>(*appearance, "heightMapScale", 0.01f);
        if (isValidScale(scale, false)) {
            bump.heightScale = scale;
        } else {
            reporter.warning(*appearance, "heightMapScale",
                             "'heightMapScale' must be > 0, found " + core::shortestDecimal(scale) + "; using the default 0.01");
        }
    }
}

/// spec/extension.md §1.4: tangents follow the normals' ordering, so a Tangent node must hold
/// as many vectors as the Normal node; otherwise the geometry stage generates them.
void checkTangentsOf(const nodes::Node& geometry, OnceReporter& reporter) {
    const nodes::Node* tangent = nodeField(geometry, "tangent");
    const nodes::Node* normal = nodeField(geometry, "normal");
    if (tangent == nullptr || normal == nullptr) return;
    const auto* tangents = tangent->find<nodes::MFVec4f>("vector");
    const auto* normals = normal->find<nodes::MFVec3f>("vector");
    if (tangents == nullptr || normals == nullptr || tangents->size() == normals->size()) return;
    reporter.warning(*tangent, "tangent-count",
                     "'Tangent.vector' has " + std::to_string(tangents->size()) + " values but the geometry needs " +
                         std::to_string(normals->size()) + "; tangents are generated");
}

void resolveRequirementsInto(ShapeInstance& shape) {
    ShapeRequirements r;
    std::vector<bool> seen;
    // The first sampler of a set gives its transform; the normal map is noted first so that
    // tangents follow the coordinates it is sampled with.
    auto note = [&](std::uint8_t set, const glm::mat3& transform) {
        if (set >= seen.size()) {
            seen.resize(std::size_t(set) + 1, false);
            r.texCoordTransforms.resize(std::size_t(set) + 1, glm::mat3{1.0f});
        }
        if (!seen[set]) r.texCoordTransforms[set] = transform;
        seen[set] = true;
    };
    if (shape.bump.source != NormalMapSource::None) {
        r.bump = true;
        r.tangentSet = shape.bump.texCoordSet;
        note(shape.bump.texCoordSet, shape.bump.transform);
    }
    for (const TextureStage& stage : shape.textures) note(stage.texCoordSet, stage.transform);
    const MaterialInputs& m = shape.material;
    for (const MaterialTexture* t : {&m.diffuseTexture, &m.specularTexture, &m.emissiveTexture, &m.ambientTexture,
                                     &m.shininessTexture, &m.occlusionTexture, &m.metallicRoughnessTexture})
        if (t->texture != nullptr) note(t->texCoordSet, t->transform);
    r.texCoordSets = static_cast<std::uint8_t>(r.texCoordTransforms.size());
    shape.requirements = std::move(r);
}

}  // namespace

SplitEntry splitMultiTextureEntry(const std::string& entry) {
    const std::size_t slash = entry.find('/');
    if (slash == std::string::npos) {
        std::string whole = upperTrimmed(entry);
        return {whole, whole};
    }
    return {upperTrimmed(std::string_view{entry}.substr(0, slash)),
            upperTrimmed(std::string_view{entry}.substr(slash + 1))};
}

void resolveAppearanceInto(ShapeInstance& shape, OnceReporter& reporter) {
    BUMPVIEW_ASSERT(shape.geometry != nullptr, "scene::resolveAppearanceInto(): shape has no geometry");
    Context c;
    c.appearance = shape.appearance;
    c.geometry = shape.geometry;
    c.sets = coordinateSets(*shape.geometry);
    c.transforms = transformList(shape.appearance, &c.multiTransform);
    c.reporter = &reporter;

    resolveMaterialInto(shape.material, c);
    resolveTexturesInto(shape.textures, c);
    resolveBumpInto(shape.bump, shape.material, c);
    if (shape.bump.source != NormalMapSource::None) checkTangentsOf(*shape.geometry, reporter);
    resolveRequirementsInto(shape);

    if (shape.appearance != nullptr) {
        shape.alphaMode = upperTrimmed(fieldOr<nodes::SFString>(*shape.appearance, "alphaMode", "AUTO"));
        shape.alphaCutoff = fieldOr<nodes::SFFloat>(*shape.appearance, "alphaCutoff", 0.5f);
        if (shape.alphaMode != "AUTO" && shape.alphaMode != "OPAQUE" && shape.alphaMode != "MASK" &&
            shape.alphaMode != "BLEND") {
            reporter.warning(*shape.appearance, "alphaMode",
                             "'alphaMode' must be 'AUTO', 'OPAQUE', 'MASK' or 'BLEND', found '" + shape.alphaMode +
                                 "'; using 'AUTO'");
            shape.alphaMode = "AUTO";
        }
    }
    shape.transparent = shape.alphaMode == "BLEND" || (shape.alphaMode == "AUTO" && shape.material.transparency > 0.0f);
}

}  // namespace bumpview::scene
