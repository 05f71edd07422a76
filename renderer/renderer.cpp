#include "renderer/renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "core/assert.h"
#include "core/diagnostics.h"
#include "geometry/build_mesh.h"
#include "internal/gl.h"
#include "internal/mesh_cache.h"
#include "internal/shader_sources.h"
#include "internal/texture_cache.h"
#include "nodes/node.h"
#include "renderer/multitexture.h"
#include "renderer/program_cache.h"
#include "renderer/shape_plan.h"
#include "renderer/technique.h"

namespace bumpview::renderer {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Replaces the //@BUMP_HOOKS marker of a surface shader with the technique's hooks.
std::string withHooks(std::string_view source, std::string_view hooks) {
    static constexpr std::string_view kMarker = "//@BUMP_HOOKS";
    std::string out(source);
    const auto at = out.find(kMarker);
    if (at != std::string::npos) out.replace(at, kMarker.size(), hooks);
    return out;
}

struct DrawItem {
    const scene::ShapeInstance* shape = nullptr;
    GpuMesh* mesh = nullptr;
    const CompiledProgram* program = nullptr;
    const Technique* technique = nullptr;  ///< Non-null only for shapes with a normal map.
    ShaderKey key;
    unsigned diffuseTexture = 0;
    unsigned normalMap = 0;
    unsigned heightMap = 0;
    const GpuTexture* horizon = nullptr;  ///< Only for a technique that usesHorizonMap().
    float maxHeight = 1.0f;               ///< DrawContext::maxHeight.
    int textureMode = 0;
    bool lit = true;
    bool transparent = false;
    bool textureModulates = false;
    glm::vec4 baseColor{1.0f};
    bool fixedFunction = false;
    bool autoSelect = false;  ///< Auto mode picks this shape's technique each frame.
    MultiTextureSetup multiTexture;  ///< Active for a MultiTexture shape (renderer/multitexture.h).
};

/// The order opaque shapes are drawn in (spec/rendering.md "Draw order"): grouped by program,
/// textures and material, so that consecutive draws share their fragment-stage uniforms.
/// llvmpipe stores a new fragment state (about 30 KB) in its scene for every draw whose
/// fragment constants differ from the previous draw's: 10 000 boxes with materials in
/// traversal order wrote 300 MB per frame. Transparent shapes keep their traversal order
/// (they are sorted back to front per frame).
bool drawnBefore(const DrawItem& a, const DrawItem& b) {
    if (a.transparent || b.transparent) return !a.transparent && b.transparent;
    const auto state = [](const DrawItem& item) {
        return std::make_tuple(item.fixedFunction, item.key.bits(), item.diffuseTexture, item.normalMap, item.heightMap,
                               item.textureMode);
    };
    if (state(a) != state(b)) return state(a) < state(b);
    const auto material = [](const DrawItem& item) {
        const scene::MaterialInputs& m = item.shape->material;
        return std::array<float, 18>{static_cast<float>(m.kind), m.diffuseColor.r, m.diffuseColor.g, m.diffuseColor.b,
                                     m.specularColor.r, m.specularColor.g, m.specularColor.b, m.emissiveColor.r,
                                     m.emissiveColor.g, m.emissiveColor.b, m.ambientIntensity, m.shininess,
                                     m.transparency, m.baseColor.r, m.baseColor.g, m.baseColor.b, m.metallic,
                                     m.roughness};
    };
    return material(a) < material(b);
}

/// Whether a lit surface's fragments need their eye-space position (spec/rendering.md "Eye
/// position"): the parallax family reads the view vector, a specular colour needs the half
/// vector, point and spot lights their distance. Without it the program has one varying less:
/// on a 1M-vertex mesh llvmpipe's triangle setup and binning are most of the frame.
bool needsEyePosition(BumpMethod bump, const scene::ShapeInstance& shape, const scene::WorldView& world) {
    if (bump != BumpMethod::None && bump != BumpMethod::Normal) return true;
    if (shape.material.kind != scene::MaterialKind::Material || shape.material.specularColor != glm::vec3(0.0f))
        return true;
    return std::any_of(shape.lights.begin(), shape.lights.end(), [&world](std::uint32_t index) {
        return index < world.lights.size() && world.lights[index].kind != scene::LightInstance::Kind::Directional;
    });
}

}  // namespace

struct Renderer::Impl {
    core::DiagnosticSink* sink;
    RendererOptions options;
    std::unique_ptr<Technique> technique;
    ProgramCache programs;
    /// The uploaded meshes, one per geometry node and requirements. Their CPU side is built for
    /// the upload and freed after it: nothing reads it again (a 100k-box world kept 100 MB of it).
    MeshCache meshes;
    std::unique_ptr<TextureCache> textures;
    Statistics statistics;
    const scene::WorldView* world = nullptr;
    const core::SourceManager* sources = nullptr;
    std::vector<DrawItem> items;
    gl::VertexArray emptyVertexArray;  // for the attribute-less background triangle
    /// What drawItem() last bound in this frame (0: unknown), so consecutive shapes of one
    /// program and one shared vertex array (most of a large world) skip rebinding them.
    unsigned boundProgram = 0;
    unsigned boundVertexArray = 0;
    glm::quat lightRotation{1.0f, 0.0f, 0.0f, 0.0f};
    std::vector<EyeLight> eyeLights;
    /// Auto mode: one technique per (method, layer scale) chosen so far, and the choice per
    /// measured (angle, heightMapScale) cell; programs are cached by key as for any variant.
    std::map<std::pair<BumpMethod, float>, std::unique_ptr<Technique>> autoTechniques;
    std::map<std::pair<double, double>, AutoChoice> autoChoiceCache;
    std::vector<AutoShapeChoice> autoChoices;

    Impl(core::DiagnosticSink& s, RendererOptions o) : sink{&s}, options{o}, programs{s} {
        // Every auto candidate (AutoMethodTable::choose) needs what `normal` needs from the
        // geometry (normals, tangents on the bump set), so shapes are prepared with it and
        // switch technique per frame without touching their meshes.
        if (options.autoMaxError) options.method = BumpMethod::Normal;
        technique = makeTechnique(options.method, options.technique);
    }

    const AutoMethodTable& autoTable() const {
        return options.autoTable != nullptr ? *options.autoTable : AutoMethodTable::builtIn();
    }
    Technique* autoTechnique(BumpMethod method, float layerScale);
    /// The horizon map of the shape's height field (the separate height map, else the normal
    /// map's alpha), made the first time; not ok() when that texture could not be loaded.
    const GpuTexture* horizonMap(const scene::ShapeInstance& shape);
    /// Gives `item` its shape's horizon map (once) and sets key.horizonMarch where the march can
    /// read it: the map's level 0 is the height map's and the shape has at most one light.
    void useHorizonMap(DrawItem& item, ShaderKey& key);
    /// The number of lights computeEyeLights gives `shape`.
    int eyeLightCount(const scene::ShapeInstance& shape) const;
    void chooseAutoTechniques(const Camera& camera);

    std::vector<StageSource> stageSources(ProgramKind kind, const Technique* forTechnique) const {
        switch (kind) {
            case ProgramKind::Surface: {
                const std::string_view vertexHooks =
                    forTechnique && !forTechnique->vertexHooks().empty() ? forTechnique->vertexHooks()
                                                                          : shaderSource("surface_default_hooks.vert.glsl");
                const std::string_view fragmentHooks =
                    forTechnique && !forTechnique->fragmentHooks().empty()
                        ? forTechnique->fragmentHooks()
                        : shaderSource("surface_default_hooks.frag.glsl");
                std::vector<StageSource> stages{
                    {ShaderStage::Vertex, withHooks(shaderSource("surface.vert.glsl"), vertexHooks)},
                    {ShaderStage::Fragment,
                     withMultiTexture(withHooks(shaderSource("surface.frag.glsl"), fragmentHooks))}};
                if (forTechnique && !forTechnique->tessControlSource().empty() &&
                    !forTechnique->tessEvaluationSource().empty()) {
                    stages.push_back({ShaderStage::TessControl, std::string(forTechnique->tessControlSource())});
                    stages.push_back({ShaderStage::TessEvaluation, std::string(forTechnique->tessEvaluationSource())});
                }
                return stages;
            }
            case ProgramKind::Unlit:
                return {{ShaderStage::Vertex, std::string(shaderSource("unlit.vert.glsl"))},
                        {ShaderStage::Fragment, withMultiTexture(shaderSource("unlit.frag.glsl"))}};
            case ProgramKind::Background:
                return {{ShaderStage::Vertex, std::string(shaderSource("background.vert.glsl"))},
                        {ShaderStage::Fragment, std::string(shaderSource("background.frag.glsl"))}};
            case ProgramKind::Overlay: break;  // Built and drawn by renderer/overlay.cpp.
        }
        return {};
    }

    const CompiledProgram* program(const ShaderKey& key, const Technique* forTechnique) {
        return programs.get(key, [&] { return stageSources(key.program, forTechnique); });
    }

    void prepare();
    DrawItem prepareShape(const scene::ShapeInstance& shape);
    void computeEyeLights(const DrawItem& item, const glm::dmat4& eyeFromWorld, const glm::vec3& worldCenter);
    void drawBackground(const Camera& camera);
    void drawItem(const DrawItem& item, const glm::dmat4& eyeFromWorld, const glm::mat4& clipFromEye,
                  const glm::vec3& worldCenter);
};

Renderer::Renderer(core::DiagnosticSink& sink, RendererOptions options)
    : impl_{std::make_unique<Impl>(sink, options)} {}

Renderer::~Renderer() = default;

BumpMethod Renderer::method() const { return impl_->options.method; }

bool Renderer::setMethod(BumpMethod method) {
    if (!isImplemented(method)) return false;
    impl_->options.method = method;
    impl_->options.autoMaxError.reset();
    impl_->autoChoices.clear();
    impl_->technique = makeTechnique(method, impl_->options.technique);
    if (impl_->world != nullptr) impl_->prepare();
    return true;
}

const std::vector<AutoShapeChoice>& Renderer::autoChoicesLastFrame() const { return impl_->autoChoices; }

void Renderer::setLightRotation(const glm::quat& rotation) { impl_->lightRotation = rotation; }

const Statistics& Renderer::statistics() const {
    impl_->statistics.programsCompiled = impl_->programs.compiledCount();
    impl_->statistics.programsFailed = impl_->programs.failedCount();
    return impl_->statistics;
}

void Renderer::setWorld(const scene::WorldView& world, const core::SourceManager& sources) {
    impl_->world = &world;
    impl_->sources = &sources;
    impl_->textures = std::make_unique<TextureCache>(sources, *impl_->sink, impl_->options.flipGreen);
    impl_->meshes.clear();
    // A fresh technique: whatever it cached for the previous world's meshes goes.
    impl_->technique = makeTechnique(impl_->options.method, impl_->options.technique);
    impl_->autoTechniques.clear();
    impl_->autoChoices.clear();
    impl_->prepare();
}

void Renderer::Impl::prepare() {
    items.clear();
    items.reserve(world->shapes.size());
    for (const scene::ShapeInstance& shape : world->shapes) {
        DrawItem item = prepareShape(shape);
        if (item.mesh != nullptr) items.push_back(item);
    }
    std::stable_sort(items.begin(), items.end(), drawnBefore);
    // Lights beyond the per-shape limit are dropped; say so once per shape node.
    const int headlight = world->navigation.headlight ? 1 : 0;
    for (const scene::ShapeInstance& shape : world->shapes) {
        if (static_cast<int>(shape.lights.size()) + headlight > kMaxLightsPerShape && shape.shape != nullptr) {
            sink->warning(shape.shape->loc(), "shape is lit by " + std::to_string(shape.lights.size() + headlight) +
                                                  " lights, only the first " + std::to_string(kMaxLightsPerShape) +
                                                  " are used");
        }
    }
}

DrawItem Renderer::Impl::prepareShape(const scene::ShapeInstance& shape) {
    DrawItem item;
    item.shape = &shape;
    const scene::MaterialInputs& material = shape.material;
    const ShapeGeometryPlan plan = planShapeGeometry(shape, technique.get());
    const bool litMaterial = plan.lit;
    const nodes::Node* colorTexture = plan.colorTexture;
    const std::uint8_t colorSet = plan.colorSet;
    const bool bumped = plan.bumped;
    const bool multiTextured = plan.multiTextured;
    const geometry::Requirements& requirements = plan.requirements;

    GpuMesh* mesh = meshes.find(shape.geometry, requirements);
    if (mesh == nullptr) {
        if (meshes.contains(shape.geometry, requirements)) return item;  // built before, nothing to draw
        const auto geometryStart = Clock::now();
        // Text is laid out from its font's measurements, which geometry cannot read: its quads
        // come from the text cache, once per key like every other mesh.
        const geometry::MeshData data = plan.text != nullptr
                                            ? textures->texts().mesh(*plan.text, requirements, *sink)
                                            : geometry::buildMesh(*shape.geometry, requirements, *sink);
        if (plan.text == nullptr) ++statistics.meshesBuilt;
        statistics.geometrySeconds += secondsSince(geometryStart);
        if (data.positions.empty() || data.indices.empty()) {
            meshes.addEmpty(shape.geometry, requirements);
            return item;
        }
        const auto uploadStart = Clock::now();
        mesh = &meshes.upload(shape.geometry, requirements, data, statistics);
        statistics.uploadSeconds += secondsSince(uploadStart);
    }
    item.mesh = mesh;

    const auto uploadStart = Clock::now();
    const GpuTexture* color = colorTexture ? &textures->get(*colorTexture, statistics) : nullptr;
    if (color != nullptr && color->ok() && mesh->texCoordSets > colorSet) {
        item.diffuseTexture = color->texture.id();
        item.textureMode = color->channels;
    }
    const bool linesOrPoints = mesh->names.primitive != geometry::Primitive::Triangles;
    item.lit = litMaterial && !linesOrPoints;

    ShaderKey key;
    key.program = item.lit ? ProgramKind::Surface : ProgramKind::Unlit;
    key.vertexColor = mesh->hasColors;
    key.diffuseTexture = item.diffuseTexture != 0;
    key.diffuseSet = colorSet;
    if (multiTextured) {
        const bool baseOpaque = material.transparency <= 0.0f && !mesh->colorsHaveAlpha;
        item.multiTexture = prepareMultiTexture(shape, *textures, statistics, mesh->texCoordSets,
                                                requirements.texCoordTransforms, baseOpaque, *sink);
        setMultiTextureKey(item.multiTexture, key);
    }

    if (item.lit && bumped) {
        const GpuTexture& normalMap = textures->get(*shape.bump.normalMap, statistics, TextureRole::NormalMap);
        const GpuTexture* heightMap = shape.bump.heightMap ? &textures->get(*shape.bump.heightMap, statistics) : nullptr;
        if (normalMap.ok() && mesh->texCoordSets > shape.bump.texCoordSet) {
            key.bump = technique->method();
            key.normalMap = true;
            key.bumpSet = std::min<std::uint8_t>(shape.bump.texCoordSet, kMaxTexCoordSets - 1);
            key.tangents = mesh->hasTangents;
            item.normalMap = normalMap.texture.id();
            item.maxHeight = static_cast<float>(normalMap.maxAlpha) / 255.0f;
            if (heightMap != nullptr && heightMap->ok()) {
                key.heightMap = true;
                item.heightMap = heightMap->texture.id();
                item.maxHeight = static_cast<float>(heightMap->maxRed) / 255.0f;
            }
            item.technique = technique.get();
            if (technique->usesHorizonMap()) useHorizonMap(item, key);
            item.fixedFunction = !technique->key(shape, key);
            item.autoSelect = options.autoMaxError.has_value() && !item.fixedFunction;
        }
    }
    statistics.uploadSeconds += secondsSince(uploadStart);

    const float materialAlpha = 1.0f - std::clamp(material.transparency, 0.0f, 1.0f);
    if (item.lit) {
        item.transparent = materialAlpha < 1.0f;
    } else if (material.kind == scene::MaterialKind::None) {
        item.baseColor = glm::vec4(1.0f);
    } else {
        // UnlitMaterial, and lines/points with a Material: the emissive colour (X3D §17.2.2.3).
        item.baseColor = glm::vec4(material.emissiveColor, materialAlpha);
        item.transparent = materialAlpha < 1.0f;
    }
    item.textureModulates =
        shape.textureColorRule == scene::TextureColorRule::Multiply || material.kind == scene::MaterialKind::Unlit;
    if (color != nullptr && color->ok() && color->translucent && item.diffuseTexture != 0) item.transparent = true;
    if (mesh->colorsHaveAlpha) item.transparent = true;
    if (item.multiTexture.mayBeTranslucent) item.transparent = true;
    key.countTaps = options.countTaps && key.program == ProgramKind::Surface;
    key.outputShiftedUV = options.outputShiftedUV && key.program == ProgramKind::Surface;
    key.eyePosition = key.program != ProgramKind::Surface || item.autoSelect || needsEyePosition(key.bump, shape, *world);
    item.key = key;
    if (!item.fixedFunction) item.program = program(key, item.technique);
    return item;
}

void Renderer::Impl::useHorizonMap(DrawItem& item, ShaderKey& key) {
    if (item.horizon == nullptr) item.horizon = horizonMap(*item.shape);
    key.horizonMarch = item.horizon->ok() && item.horizon->baseLevel == 0 && eyeLightCount(*item.shape) <= 1;
}

int Renderer::Impl::eyeLightCount(const scene::ShapeInstance& shape) const {
    int count = world->navigation.headlight ? 1 : 0;
    for (std::uint32_t index : shape.lights) count += index < world->lights.size() ? 1 : 0;
    return std::min(count, kMaxLightsPerShape);
}

const GpuTexture* Renderer::Impl::horizonMap(const scene::ShapeInstance& shape) {
    // As the program reads heights: a separate height map that loaded, else the normal map's alpha.
    const bool separate = shape.bump.heightMap != nullptr && textures->get(*shape.bump.heightMap, statistics).ok();
    return separate ? &textures->horizon(*shape.bump.heightMap, statistics)
                    : &textures->horizon(*shape.bump.normalMap, statistics, TextureRole::NormalMap);
}

Technique* Renderer::Impl::autoTechnique(BumpMethod method, float layerScale) {
    std::unique_ptr<Technique>& slot = autoTechniques[{method, layerScale}];
    if (slot == nullptr) {
        TechniqueOptions techniqueOptions = options.technique;
        techniqueOptions.layerScale = layerScale;
        slot = makeTechnique(method, techniqueOptions);
    }
    return slot.get();
}

void Renderer::Impl::chooseAutoTechniques(const Camera& camera) {
    autoChoices.clear();
    const AutoMethodTable& table = autoTable();
    for (DrawItem& item : items) {
        if (!item.autoSelect) continue;
        const scene::ShapeInstance& shape = *item.shape;
        const double angle = shapeViewAngleDegrees(shape, camera.position);
        const std::pair<double, double> cell{table.measuredAngle(angle), table.measuredScale(shape.bump.heightScale)};
        auto cached = autoChoiceCache.find(cell);
        if (cached == autoChoiceCache.end())
            cached = autoChoiceCache.emplace(cell, table.choose(cell.first, cell.second, *options.autoMaxError)).first;
        const AutoChoice& choice = cached->second;
        autoChoices.push_back({&shape, angle, choice});
        // An empty table chooses `normal` at layer scale 1: the technique the shape was prepared with.
        Technique* chosen =
            choice.method == BumpMethod::Normal ? technique.get() : autoTechnique(choice.method, choice.layerScale);
        if (chosen == nullptr || chosen == item.technique) continue;
        ShaderKey key = item.key;
        key.bump = chosen->method();
        key.techniqueBits = 0;
        key.horizonMarch = false;
        chosen->key(shape, key);
        item.technique = chosen;
        if (chosen->usesHorizonMap()) useHorizonMap(item, key);
        item.key = key;
        item.program = program(key, chosen);
    }
    // Items are in draw order (drawnBefore); the choices are reported in the world's shape order,
    // and shape instances live in one vector, in that order.
    std::sort(autoChoices.begin(), autoChoices.end(),
              [](const AutoShapeChoice& a, const AutoShapeChoice& b) { return a.shape < b.shape; });
}

void Renderer::Impl::computeEyeLights(const DrawItem& item, const glm::dmat4& eyeFromWorld,
                                      const glm::vec3& worldCenter) {
    eyeLights.clear();
    if (world->navigation.headlight) {
        // NavigationInfo.headlight: a DirectionalLight along the view direction, intensity 1,
        // ambientIntensity 0, white (ISO/IEC 19775-1 §23.4.4).
        EyeLight headlight;
        headlight.kind = scene::LightInstance::Kind::Directional;
        headlight.direction = glm::normalize(glm::mat3_cast(lightRotation) * glm::vec3(0.0f, 0.0f, -1.0f));
        eyeLights.push_back(headlight);
    }
    const glm::mat3 rotation = glm::mat3_cast(lightRotation);
    const glm::mat3 eyeRotation = glm::mat3(glm::dmat3(eyeFromWorld));
    for (std::uint32_t index : item.shape->lights) {
        if (static_cast<int>(eyeLights.size()) >= kMaxLightsPerShape) break;
        if (index >= world->lights.size()) continue;
        const scene::LightInstance& light = world->lights[index];
        EyeLight eye;
        eye.kind = light.kind;
        eye.color = light.color;
        eye.intensity = light.intensity;
        eye.ambientIntensity = light.ambientIntensity;
        const glm::vec3 location = worldCenter + rotation * (light.location - worldCenter);
        eye.location = glm::vec3(eyeFromWorld * glm::dvec4(location, 1.0));
        const glm::vec3 direction = rotation * light.direction;
        const float length = glm::length(direction);
        eye.direction = length > 0.0f ? eyeRotation * (direction / length) : glm::vec3(0.0f, 0.0f, -1.0f);
        eye.attenuation = light.attenuation;
        eye.radius = light.radius;
        eye.beamWidth = light.beamWidth;
        eye.cutOffAngle = light.cutOffAngle;
        eyeLights.push_back(eye);
    }
}

void Renderer::Impl::drawBackground(const Camera& camera) {
    const scene::BackgroundInputs& background = *world->background;
    ShaderKey key;
    key.program = ProgramKind::Background;
    const CompiledProgram* backgroundProgram = program(key, nullptr);
    if (backgroundProgram == nullptr || background.skyColor.empty()) return;
    constexpr int kMaxColors = 16;
    glUseProgram(backgroundProgram->id());
    // Directions only: the background is infinitely far, so the eye's translation is dropped.
    const glm::mat4 rotationOnly(glm::mat3(camera.eyeFromWorld()));
    const glm::mat4 worldDirectionFromNdc = glm::inverse(camera.clipFromEye() * rotationOnly);
    glUniformMatrix4fv(backgroundProgram->uniform("worldDirectionFromNdc"), 1, GL_FALSE,
                       glm::value_ptr(worldDirectionFromNdc));
    auto upload = [&](const std::vector<glm::vec3>& colors, const std::vector<float>& angles, const char* countName,
                      const char* colorName, const char* angleName) {
        // n colours need n - 1 angles; extra entries of either list are ignored.
        int count = std::min<int>(static_cast<int>(colors.size()), kMaxColors);
        if (count > 1) count = std::min<int>(count, static_cast<int>(angles.size()) + 1);
        glUniform1i(backgroundProgram->uniform(countName), count);
        if (count > 0) glUniform3fv(backgroundProgram->uniform(colorName), count, glm::value_ptr(colors[0]));
        if (count > 1) glUniform1fv(backgroundProgram->uniform(angleName), count - 1, angles.data());
    };
    upload(background.skyColor, background.skyAngle, "skyCount", "skyColor", "skyAngle");
    upload(background.groundColor, background.groundAngle, "groundCount", "groundColor", "groundAngle");
    glUniform1f(backgroundProgram->uniform("alpha"), 1.0f - std::clamp(background.transparency, 0.0f, 1.0f));
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(emptyVertexArray.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    ++statistics.drawCallsLastFrame;
}

namespace {

void resetFixedFunctionState() {
    for (int unit = 7; unit >= 0; --unit) {
        glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_CUBE_MAP);
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glClientActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisable(GL_LIGHTING);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

}  // namespace

void Renderer::Impl::drawItem(const DrawItem& item, const glm::dmat4& eyeFromWorld, const glm::mat4& clipFromEye,
                              const glm::vec3& worldCenter) {
    if (!item.fixedFunction && item.program == nullptr) return;
    const scene::ShapeInstance& shape = *item.shape;
    // In double, relative to the camera: at 1e7 a float product would lose about one unit.
    const glm::mat4 eyeFromLocal(eyeFromWorld * glm::dmat4(shape.worldFromLocal));
    const glm::mat4 clipFromLocal = clipFromEye * eyeFromLocal;
    const glm::mat3 linear(eyeFromLocal);
    const float determinant = glm::determinant(linear);
    const glm::mat3 eyeNormalFromLocal =
        std::abs(determinant) > 1e-30f ? glm::transpose(glm::inverse(linear)) : glm::mat3(1.0f);
    // A mirroring transform turns counter-clockwise faces clockwise.
    glFrontFace(determinant < 0.0f ? GL_CW : GL_CCW);
    if (item.mesh->solid && item.mesh->names.primitive == geometry::Primitive::Triangles) glEnable(GL_CULL_FACE);
    else glDisable(GL_CULL_FACE);

    computeEyeLights(item, eyeFromWorld, worldCenter);
    BUMPVIEW_ASSERT(!item.key.horizonMarch || eyeLights.size() <= 1,
                    "renderer: eyeLightCount() disagrees with computeEyeLights()");
    DrawContext context{shape, item.mesh->names, item.program, eyeFromLocal, clipFromEye, eyeNormalFromLocal,
                        item.diffuseTexture, item.normalMap, item.heightMap, eyeLights};
    context.textureMode = item.textureMode;
    context.diffuseSet = item.key.diffuseSet;
    context.statistics = &statistics;
    context.maxHeight = item.maxHeight;
    if (item.horizon != nullptr) {
        context.horizonMap = item.horizon->texture.id();
        context.horizonLevelOffset = item.horizon->baseLevel;
    }

    if (item.fixedFunction) {
        glUseProgram(0);
        glBindVertexArray(0);
        boundProgram = 0;
        boundVertexArray = 0;
        item.technique->drawFixedFunction(context);
        resetFixedFunctionState();
        ++statistics.drawCallsLastFrame;
        statistics.trianglesLastFrame += item.mesh->triangles;
        return;
    }

    const CompiledProgram& p = *item.program;
    if (boundProgram != p.id()) {
        glUseProgram(p.id());
        boundProgram = p.id();
    }
    glUniformMatrix4fv(p.uniform("clipFromLocal"), 1, GL_FALSE, glm::value_ptr(clipFromLocal));
    glBindTextureUnit(kDiffuseUnit, item.diffuseTexture);
    glUniform1i(p.uniform("diffuseTexture"), kDiffuseUnit);
    glUniform1i(p.uniform("textureMode"), item.textureMode);
    glUniform1i(p.uniform("textureModulates"), item.textureModulates ? 1 : 0);
    bindMultiTexture(item.multiTexture, p);
    if (item.lit) {
        const scene::MaterialInputs& material = shape.material;
        const bool physical = material.kind == scene::MaterialKind::Physical;
        // PhysicalMaterial is approximated with Phong (spec/rendering.md).
        const glm::vec3 diffuse = physical ? material.baseColor * (1.0f - material.metallic * 0.5f) : material.diffuseColor;
        const glm::vec3 specular = physical ? glm::mix(glm::vec3(0.04f), material.baseColor, material.metallic)
                                            : material.specularColor;
        const float shininess = physical ? std::clamp(1.0f - material.roughness, 0.0f, 1.0f) : material.shininess;
        glUniformMatrix4fv(p.uniform("eyeFromLocal"), 1, GL_FALSE, glm::value_ptr(eyeFromLocal));
        glUniformMatrix3fv(p.uniform("eyeNormalFromLocal"), 1, GL_FALSE, glm::value_ptr(eyeNormalFromLocal));
        glUniform3fv(p.uniform("materialDiffuse"), 1, glm::value_ptr(diffuse));
        glUniform3fv(p.uniform("materialSpecular"), 1, glm::value_ptr(specular));
        glUniform3fv(p.uniform("materialEmissive"), 1, glm::value_ptr(material.emissiveColor));
        glUniform1f(p.uniform("materialAmbientIntensity"), physical ? 1.0f : material.ambientIntensity);
        glUniform1f(p.uniform("materialShininess"), shininess);
        glUniform1f(p.uniform("materialAlpha"), 1.0f - std::clamp(material.transparency, 0.0f, 1.0f));
        glBindTextureUnit(kNormalMapUnit, item.normalMap);
        glBindTextureUnit(kHeightMapUnit, item.heightMap);
        glUniform1i(p.uniform("bumpNormalMap"), kNormalMapUnit);
        glUniform1i(p.uniform("bumpHeightMap"), kHeightMapUnit);
        glUniform1f(p.uniform("bumpHeightScale"), shape.bump.heightScale);
        glUniform1f(p.uniform("bumpNormalScale"), shape.bump.normalScale);

        const int count = static_cast<int>(eyeLights.size());
        int kinds[kMaxLightsPerShape];
        glm::vec3 locations[kMaxLightsPerShape], directions[kMaxLightsPerShape], colors[kMaxLightsPerShape],
            intensities[kMaxLightsPerShape], attenuations[kMaxLightsPerShape];
        glm::vec2 spots[kMaxLightsPerShape];
        for (int i = 0; i < count; ++i) {
            const EyeLight& light = eyeLights[static_cast<std::size_t>(i)];
            kinds[i] = static_cast<int>(light.kind);
            locations[i] = light.location;
            directions[i] = light.direction;
            colors[i] = light.color;
            intensities[i] = glm::vec3(light.ambientIntensity, light.intensity, light.radius);
            attenuations[i] = light.attenuation;
            spots[i] = glm::vec2(light.beamWidth, light.cutOffAngle);
        }
        glUniform1i(p.uniform("lightCount"), count);
        if (count > 0) {
            glUniform1iv(p.uniform("lightKind"), count, kinds);
            glUniform3fv(p.uniform("lightLocation"), count, glm::value_ptr(locations[0]));
            glUniform3fv(p.uniform("lightDirection"), count, glm::value_ptr(directions[0]));
            glUniform3fv(p.uniform("lightColor"), count, glm::value_ptr(colors[0]));
            glUniform3fv(p.uniform("lightIntensities"), count, glm::value_ptr(intensities[0]));
            glUniform3fv(p.uniform("lightAttenuation"), count, glm::value_ptr(attenuations[0]));
            glUniform2fv(p.uniform("lightSpotAngles"), count, glm::value_ptr(spots[0]));
        }
        if (item.technique != nullptr) item.technique->bind(context);
    } else {
        glUniform4fv(p.uniform("baseColor"), 1, glm::value_ptr(item.baseColor));
    }

    static constexpr GLenum kModes[] = {GL_TRIANGLES, GL_LINES, GL_POINTS};
    if (boundVertexArray != item.mesh->names.vertexArray) {
        glBindVertexArray(item.mesh->names.vertexArray);
        boundVertexArray = item.mesh->names.vertexArray;
    }
    const bool patches = item.technique != nullptr && !item.technique->tessControlSource().empty() &&
                         item.mesh->names.primitive == geometry::Primitive::Triangles;
    const MeshBuffers& mesh = item.mesh->names;
    const auto drawElements = [&](GLenum mode, int first, int count) {
        glDrawElementsBaseVertex(mode, count, GL_UNSIGNED_INT,
                                 reinterpret_cast<const void*>((mesh.firstIndex + first) * sizeof(std::uint32_t)),
                                 mesh.baseVertex);
        ++statistics.drawCallsLastFrame;
    };
    if (patches) {
        // llvmpipe's draw module grows a draw's tessellated output with one realloc per patch,
        // which is quadratic in the patches of one draw wherever realloc moves the block (always
        // under ASan; often in glibc). Draws of at most kPatchesPerDraw patches keep it linear:
        // displace on the demo world, 480x360, 890 -> 710 CPU-ms a frame (bench/RESULTS.md).
        constexpr int kPatchesPerDraw = 64;
        glPatchParameteri(GL_PATCH_VERTICES, 3);
        for (int first = 0; first < mesh.indexCount; first += 3 * kPatchesPerDraw)
            drawElements(GL_PATCHES, first, std::min(3 * kPatchesPerDraw, mesh.indexCount - first));
    } else {
        drawElements(kModes[static_cast<int>(mesh.primitive)], 0, mesh.indexCount);
    }
    statistics.trianglesLastFrame += item.mesh->triangles;
}

void Renderer::drawFrame(const Camera& camera) {
    Impl& impl = *impl_;
    const std::size_t uploadsBefore = impl.statistics.bufferUploads;
    const std::size_t lightVectorsBefore = impl.statistics.lightVectorUpdates;
    impl.statistics.drawCallsLastFrame = 0;
    impl.statistics.trianglesLastFrame = 0;
    glViewport(0, 0, camera.width, camera.height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_BLEND);
    if (impl.world == nullptr) return;
    if (impl.world->background) impl.drawBackground(camera);
    impl.boundProgram = 0;
    impl.boundVertexArray = 0;
    if (impl.options.autoMaxError) impl.chooseAutoTechniques(camera);

    const glm::dmat4 eyeFromWorld = camera.eyeFromWorldPrecise();
    const glm::mat4 clipFromEye = camera.clipFromEye();
    const glm::vec3 worldCenter =
        impl.world->bounds.empty() ? glm::vec3(0.0f) : (impl.world->bounds.min + impl.world->bounds.max) * 0.5f;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    std::vector<const DrawItem*> transparent;
    for (const DrawItem& item : impl.items) {
        if (item.transparent) transparent.push_back(&item);
        else impl.drawItem(item, eyeFromWorld, clipFromEye, worldCenter);
    }
    // Transparent shapes last, back to front by the eye-space depth of their bounds' centre.
    auto depth = [&](const DrawItem* item) {
        const scene::Bounds& b = item->shape->worldBounds;
        const glm::vec3 center = b.empty() ? glm::vec3(item->shape->worldFromLocal[3]) : (b.min + b.max) * 0.5f;
        return (eyeFromWorld * glm::dvec4(center, 1.0)).z;
    };
    std::stable_sort(transparent.begin(), transparent.end(),
                     [&](const DrawItem* a, const DrawItem* b) { return depth(a) < depth(b); });
    if (!transparent.empty()) {
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
        for (const DrawItem* item : transparent) impl.drawItem(*item, eyeFromWorld, clipFromEye, worldCenter);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }
    glUseProgram(0);
    glBindVertexArray(0);
    glFrontFace(GL_CCW);
    ++impl.statistics.framesDrawn;
    impl.statistics.bufferUploadsLastFrame = impl.statistics.bufferUploads - uploadsBefore;
    impl.statistics.lightVectorUpdatesLastFrame = impl.statistics.lightVectorUpdates - lightVectorsBefore;
}

}  // namespace bumpview::renderer
