#include "scene/world_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "core/diagnostics.h"
#include "core/finite.h"
#include "core/shortest_decimal.h"
#include "nodes/node.h"
#include "nodes/scene.h"
#include "scene/appearance.h"

namespace bumpview::scene {

namespace {

const nodes::Node* effectiveOf(const nodes::Node* node) { return node != nullptr ? node->effective() : nullptr; }

const nodes::Node* nodeField(const nodes::Node& node, std::string_view field) {
    const nodes::SFNode* value = node.find<nodes::SFNode>(field);
    return value != nullptr ? effectiveOf(*value) : nullptr;
}

std::string describe(const nodes::Node& node) {
    std::string out = "'" + node.type().name() + "'";
    if (!node.defName().empty()) out += " node '" + node.defName() + "'";
    return out;
}

glm::quat quaternionOf(const nodes::Rotation& r) {
    const float length = glm::length(r.axis);
    if (!(length > 0.0f) || !std::isfinite(length) || !std::isfinite(r.angle)) return glm::quat{1.0f, 0.0f, 0.0f, 0.0f};
    return glm::angleAxis(r.angle, r.axis / length);
}

/// The rotation part of an affine matrix: columns normalised (scale removed), shear ignored.
glm::quat rotationOf(const glm::mat4& m) {
    glm::mat3 r{m};
    for (int i = 0; i < 3; ++i) {
        const float length = glm::length(r[i]);
        if (length > 0.0f && std::isfinite(length)) r[i] /= length;
    }
    if (glm::determinant(r) < 0.0f) r[2] = -r[2];
    return glm::normalize(glm::quat_cast(r));
}

float largestAxisScale(const glm::mat4& m) {
    return std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
}

class Traversal {
public:
    Traversal(core::DiagnosticSink& sink, const WorldViewOptions& options)
        : sink_{sink}, reporter_{sink}, options_{options} {}

    WorldView run(const nodes::Scene& scene) {
        indexInlineScenes(scene);
        textureColorRule_ = textureColorRuleOf(scene.header().version);
        traverseChildren(scene.roots(), glm::mat4{1.0f}, true, false);
        for (ShapeInstance& shape : view_.shapes) {
            shape.lights.insert(shape.lights.end(), globalLights_.begin(), globalLights_.end());
            std::sort(shape.lights.begin(), shape.lights.end());
            view_.bounds.add(shape.worldBounds);
        }
        return std::move(view_);
    }

private:
    /// Each loaded Inline's scene by its first root node, the one its Inline node's expansion
    /// starts with, so that shapes inside an Inline follow their own file's version.
    void indexInlineScenes(const nodes::Scene& scene) {
        for (const std::unique_ptr<nodes::Scene>& child : scene.inlineScenes()) {
            if (!child->roots().empty()) inlineScenes_.emplace(child->roots().front(), child.get());
            indexInlineScenes(*child);
        }
    }

    bool stopped() const { return stopped_ || sink_.shouldStop(); }

    /// A grouping level: its lights are collected first, since a scoped light lights all of its
    /// siblings whatever their order (ISO/IEC 19775-1 §17.2.1), then every child is traversed.
    void traverseChildren(const nodes::MFNode& children, const glm::mat4& worldFromLocal, bool visible,
                          bool inInline) {
        const std::size_t scopeMark = scopedLights_.size();
        for (const nodes::Node* raw : children) {
            const nodes::Node* child = effectiveOf(raw);
            if (child != nullptr && child->type().isA("X3DLightNode")) addLight(*child, worldFromLocal);
        }
        for (const nodes::Node* raw : children) {
            if (stopped()) break;
            traverseNode(effectiveOf(raw), worldFromLocal, visible, inInline);
        }
        scopedLights_.resize(scopeMark);
    }

    void traverseNode(const nodes::Node* node, const glm::mat4& worldFromLocal, bool visible, bool inInline) {
        if (node == nullptr) return;
        // USE can make a small file describe an exponentially large tree (each level USEs the
        // previous one twice), so the total is bounded as well as the depth.
        if (++visits_ > options_.maxNodeVisits) {
            stop(*node, "the scene expands to more than " + std::to_string(options_.maxNodeVisits) +
                            " node instances (through USE); traversal stopped");
            return;
        }
        if (path_.count(node) != 0) {
            reporter_.error(*node, "cycle", describe(*node) + " contains itself; the inner occurrence is skipped");
            return;
        }
        // Deeper nesting is skipped, which keeps the recursion far from the stack limit.
        if (path_.size() >= options_.maxDepth) {
            reporter_.error(*node, "depth", "nodes are nested more than " + std::to_string(options_.maxDepth) +
                                                " levels deep; " + describe(*node) + " is skipped");
            return;
        }
        path_.insert(node);
        visit(*node, worldFromLocal, visible, inInline);
        path_.erase(node);
    }

    void visit(const nodes::Node& node, const glm::mat4& worldFromLocal, bool visible, bool inInline) {
        const nodes::NodeType& type = node.type();
        // X3D 4 `visible` (§10.4 X3DGroupingNode): hidden subtrees draw nothing, but their
        // lights and bindable nodes still count.
        const bool childVisible = visible && fieldOr<nodes::SFBool>(node, "visible", true);
        if (type.isA("X3DShapeNode")) {
            if (childVisible) addShape(node, worldFromLocal);
        } else if (type.isA("Transform")) {
            const glm::mat4 childFromLocal = worldFromLocal * transformMatrix(node);
            if (!core::isFinite(childFromLocal)) {
                // Scales or translations that overflow single precision (1e30 inside 1e30) would put
                // infinities into the bounds, and the default camera with them, drawing nothing.
                reporter_.error(node, "transform",
                                describe(node) + ": the transform is not finite (its scales or translations, with "
                                                 "those of the transforms around it, overflow single precision); "
                                                 "its children are skipped");
                return;
            }
            traverseChildren(children(node), childFromLocal, childVisible, inInline);
        } else if (type.isA("Switch")) {
            const nodes::MFNode& all = children(node);
            const int choice = fieldOr<nodes::SFInt32>(node, "whichChoice", -1);
            if (choice >= 0 && std::size_t(choice) < all.size())
                traverseChildren(nodes::MFNode{all[std::size_t(choice)]}, worldFromLocal, childVisible, inInline);
        } else if (type.isA("LOD")) {
            // Always the first (most detailed) level: there is no viewer distance here (spec/scene.md).
            const nodes::MFNode& all = children(node);
            if (!all.empty()) traverseChildren(nodes::MFNode{all.front()}, worldFromLocal, childVisible, inInline);
        } else if (type.isA("X3DGroupingNode") || type.isA("StaticGroup")) {
            // Group, StaticGroup, Anchor, Collision (its proxy is never drawn), Billboard (drawn
            // unrotated, spec/scene.md) and any other grouping node.
            traverseChildren(children(node), worldFromLocal, childVisible, inInline);
        } else if (type.isA("Inline")) {
            if (fieldOr<nodes::SFBool>(node, "load", true)) {
                const TextureColorRule outer = textureColorRule_;
                const auto inlined = node.expansion().empty() ? inlineScenes_.end()
                                                               : inlineScenes_.find(node.expansion().front());
                if (inlined != inlineScenes_.end())
                    textureColorRule_ = textureColorRuleOf(inlined->second->header().version);
                traverseChildren(node.expansion(), worldFromLocal, childVisible, true);
                textureColorRule_ = outer;
            }
        } else if (type.isA("X3DViewpointNode")) {
            addViewpoint(node, worldFromLocal, inInline);
        } else if (type.isA("NavigationInfo")) {
            if (!inInline && view_.navigation.node == nullptr) setNavigation(node);
        } else if (type.isA("X3DBackgroundNode")) {
            if (!inInline && !view_.background) setBackground(node);
        }
    }

    static const nodes::MFNode& children(const nodes::Node& node) {
        static const nodes::MFNode kNone;
        const nodes::MFNode* list = node.find<nodes::MFNode>("children");
        return list != nullptr ? *list : kNone;
    }

    void addLight(const nodes::Node& node, const glm::mat4& worldFromLocal) {
        if (!fieldOr<nodes::SFBool>(node, "on", true)) return;
        LightInstance light;
        const nodes::NodeType& type = node.type();
        if (type.isA("DirectionalLight")) {
            light.kind = LightInstance::Kind::Directional;
        } else if (type.isA("PointLight")) {
            light.kind = LightInstance::Kind::Point;
        } else if (type.isA("SpotLight")) {
            light.kind = LightInstance::Kind::Spot;
        } else {
            return;
        }
        light.node = &node;
        constexpr float kInfinity = std::numeric_limits<float>::infinity();
        light.color = rangedColor(node, "color", light.color, reporter_);
        // X3D 4 lets intensity exceed 1 (§17.4.1); an older file's intensity above 1 is drawn as given.
        light.intensity = rangedFloat(node, "intensity", light.intensity, 0.0f, kInfinity, reporter_);
        light.ambientIntensity = rangedFloat(node, "ambientIntensity", light.ambientIntensity, 0.0f, 1.0f, reporter_);
        light.attenuation = rangedVec3(node, "attenuation", light.attenuation, 0.0f, kInfinity, reporter_);
        light.beamWidth = fieldOr<nodes::SFFloat>(node, "beamWidth", light.beamWidth);
        light.cutOffAngle = fieldOr<nodes::SFFloat>(node, "cutOffAngle", light.cutOffAngle);
        light.location = glm::vec3(worldFromLocal * glm::vec4(fieldOr<nodes::SFVec3f>(node, "location", glm::vec3(0.0f)), 1.0f));
        if (light.kind != LightInstance::Kind::Directional && !core::isFinite(light.location)) {
            reporter_.error(node, "location",
                            describe(node) + ": its location is not finite (with the transforms around it, it overflows "
                                             "single precision); it is skipped");
            return;
        }
        const glm::vec3 direction = glm::mat3(worldFromLocal) * fieldOr<nodes::SFVec3f>(node, "direction", light.direction);
        const float length = glm::length(direction);
        if (length > 0.0f && std::isfinite(length)) {
            light.direction = direction / length;
        } else if (light.kind != LightInstance::Kind::Point) {
            reporter_.warning(node, "direction", "'direction' of " + describe(node) +
                                                     " is zero or not finite; using 0 0 -1");
            light.direction = glm::vec3(0.0f, 0.0f, -1.0f);
        }
        light.radius = rangedFloat(node, "radius", light.radius, 0.0f, kInfinity, reporter_) * largestAxisScale(worldFromLocal);
        // The registry declares X3D §17.4's per-type defaults (FALSE for DirectionalLight, TRUE
        // for PointLight and SpotLight); VRML 2.0 has no such field and behaves the same way.
        light.global = fieldOr<nodes::SFBool>(node, "global", light.kind != LightInstance::Kind::Directional);
        const auto index = static_cast<std::uint32_t>(view_.lights.size());
        view_.lights.push_back(light);
        (light.global ? globalLights_ : scopedLights_).push_back(index);
    }

    void stop(const nodes::Node& node, std::string message) {
        if (!stopped_) sink_.error(node.loc(), std::move(message));
        stopped_ = true;
    }

    void addShape(const nodes::Node& node, const glm::mat4& worldFromLocal) {
        if (view_.shapes.size() >= options_.maxShapeInstances) {
            stop(node, "the scene has more than " + std::to_string(options_.maxShapeInstances) +
                           " shape instances (through USE); traversal stopped");
            return;
        }
        ShapeInstance shape;
        shape.shape = &node;
        shape.geometry = nodeField(node, "geometry");
        if (shape.geometry == nullptr || !shape.geometry->type().isA("X3DGeometryNode")) return;
        const nodes::Node* appearance = nodeField(node, "appearance");
        shape.appearance = appearance != nullptr && appearance->type().isA("Appearance") ? appearance : nullptr;
        shape.worldFromLocal = worldFromLocal;
        shape.localBounds = geometryBounds(*shape.geometry);
        shape.worldBounds = shape.localBounds.transformed(worldFromLocal);
        if (!shape.worldBounds.empty() && !(core::isFinite(shape.worldBounds.min) && core::isFinite(shape.worldBounds.max))) {
            reporter_.error(node, "bounds",
                            describe(node) + ": its bounds are not finite (its geometry, times its transform, overflows "
                                             "single precision); it is skipped");
            return;
        }
        shape.lights = scopedLights_;
        shape.textureColorRule = textureColorRule_;
        resolveAppearanceInto(shape, reporter_);
        view_.shapes.push_back(std::move(shape));
    }

    void addViewpoint(const nodes::Node& node, const glm::mat4& worldFromLocal, bool inInline) {
        ViewpointInstance v;
        v.node = &node;
        v.orthographic = node.type().isA("OrthoViewpoint");
        v.fromInline = inInline;
        v.worldFromLocal = worldFromLocal;
        v.description = fieldOr<nodes::SFString>(node, "description", "");
        v.position = glm::vec3(worldFromLocal * glm::vec4(fieldOr<nodes::SFVec3f>(node, "position", v.position), 1.0f));
        v.orientation = glm::normalize(rotationOf(worldFromLocal) *
                                       quaternionOf(fieldOr<nodes::SFRotation>(node, "orientation", {})));
        v.centerOfRotation =
            glm::vec3(worldFromLocal * glm::vec4(fieldOr<nodes::SFVec3f>(node, "centerOfRotation", glm::vec3(0.0f)), 1.0f));
        if (!core::isFinite(v.position) || !core::isFinite(v.centerOfRotation)) {
            reporter_.error(node, "position",
                            describe(node) + ": its position is not finite (with the transforms around it, it overflows "
                                             "single precision); it is skipped");
            return;
        }
        v.nearDistance = fieldOr<nodes::SFFloat>(node, "nearDistance", v.nearDistance);
        v.farDistance = fieldOr<nodes::SFFloat>(node, "farDistance", v.farDistance);
        if (v.nearDistance > 0.0f && v.farDistance > 0.0f && !(v.farDistance > v.nearDistance)) {
            // The projection would map depth backwards and draw nothing.
            reporter_.warning(node, "farDistance",
                              "'farDistance' " + core::shortestDecimal(v.farDistance) + " is not greater than 'nearDistance' " +
                                  core::shortestDecimal(v.nearDistance) + "; both are chosen from the world instead");
            v.nearDistance = -1.0f;
            v.farDistance = -1.0f;
        }
        if (v.orthographic) {
            const nodes::MFFloat field = fieldOr<nodes::MFFloat>(node, "fieldOfView", {});
            if (field.size() == 4) {
                v.orthoFieldOfView = glm::vec4(field[0], field[1], field[2], field[3]);
            } else {
                reporter_.warning(node, "fieldOfView", "'fieldOfView' of 'OrthoViewpoint' needs 4 values, found " +
                                                           std::to_string(field.size()) + "; using -1 -1 1 1");
            }
        } else {
            const float fov = fieldOr<nodes::SFFloat>(node, "fieldOfView", v.fieldOfView);
            // §23.4.5: 0 < fieldOfView < π.
            if (fov > 0.0f && fov < 3.14159265f) {
                v.fieldOfView = fov;
            } else {
                reporter_.warning(node, "fieldOfView", "'fieldOfView' must be in (0, pi), found " + core::shortestDecimal(fov) +
                                                           "; using the default 0.785398");
            }
        }
        if (view_.boundViewpoint < 0 && !inInline) view_.boundViewpoint = static_cast<int>(view_.viewpoints.size());
        view_.viewpoints.push_back(std::move(v));
    }

    void setNavigation(const nodes::Node& node) {
        NavigationInputs& n = view_.navigation;
        n.node = &node;
        n.headlight = fieldOr<nodes::SFBool>(node, "headlight", n.headlight);
        n.types = fieldOr<nodes::MFString>(node, "type", n.types);
        n.avatarSize = fieldOr<nodes::MFFloat>(node, "avatarSize", n.avatarSize);
        n.speed = fieldOr<nodes::SFFloat>(node, "speed", n.speed);
        n.visibilityLimit = fieldOr<nodes::SFFloat>(node, "visibilityLimit", n.visibilityLimit);
    }

    void setBackground(const nodes::Node& node) {
        BackgroundInputs b;
        b.node = &node;
        for (const nodes::SFColor& c : fieldOr<nodes::MFColor>(node, "skyColor", {})) b.skyColor.push_back(c.rgb);
        for (const nodes::SFColor& c : fieldOr<nodes::MFColor>(node, "groundColor", {})) b.groundColor.push_back(c.rgb);
        b.skyAngle = fieldOr<nodes::MFFloat>(node, "skyAngle", {});
        b.groundAngle = fieldOr<nodes::MFFloat>(node, "groundAngle", {});
        b.transparency = fieldOr<nodes::SFFloat>(node, "transparency", 0.0f);
        // §24.2.1: one more colour than angles. Mismatches are reported; the renderer uses the
        // consistent prefix.
        if (!b.skyColor.empty() && b.skyAngle.size() + 1 != b.skyColor.size())
            reporter_.warning(node, "skyAngle", "'skyColor' needs one more value than 'skyAngle' (" +
                                                    std::to_string(b.skyAngle.size()) + "), found " +
                                                    std::to_string(b.skyColor.size()));
        if (!b.groundColor.empty() && b.groundAngle.size() + 1 != b.groundColor.size())
            reporter_.warning(node, "groundAngle", "'groundColor' needs one more value than 'groundAngle' (" +
                                                       std::to_string(b.groundAngle.size()) + "), found " +
                                                       std::to_string(b.groundColor.size()));
        // pi and pi/2 as files write them (1.5708 is above the float nearest pi/2).
        orderAngles(node, "skyAngle", b.skyAngle, 3.1416f);
        orderAngles(node, "groundAngle", b.groundAngle, 1.5708f);
        view_.background = std::move(b);
    }

    /// §24.2.1: the angles increase from 0 (straight up for the sky, down for the ground) to at
    /// most `high`. Others are reported and each is raised to the one before and clamped, so the
    /// bands the renderer draws stay in order.
    void orderAngles(const nodes::Node& node, const char* field, std::vector<float>& angles, float high) {
        std::vector<float> ordered = angles;
        float floor = 0.0f;
        for (float& angle : ordered) floor = angle = std::clamp(angle, floor, high);
        if (ordered == angles) return;
        reporter_.warning(node, std::string{field} + "-order",
                          "'" + std::string{field} + "' must increase from 0 to at most " + core::shortestDecimal(high) +
                              ", found " + core::shortestDecimals(angles) + "; using " + core::shortestDecimals(ordered));
        angles = std::move(ordered);
    }

    core::DiagnosticSink& sink_;
    OnceReporter reporter_;
    WorldViewOptions options_;
    WorldView view_;
    std::vector<std::uint32_t> scopedLights_;
    std::vector<std::uint32_t> globalLights_;
    std::unordered_set<const nodes::Node*> path_;
    std::size_t visits_ = 0;
    bool stopped_ = false;
    std::unordered_map<const nodes::Node*, const nodes::Scene*> inlineScenes_;
    TextureColorRule textureColorRule_ = TextureColorRule::Replace;
};

}  // namespace

TextureColorRule textureColorRuleOf(std::string_view version) {
    int major = 0;
    for (const char c : version) {
        if (c < '0' || c > '9') break;
        major = std::min(major * 10 + (c - '0'), 1000);
    }
    return major >= 4 ? TextureColorRule::Multiply : TextureColorRule::Replace;
}

WorldView buildWorldView(const nodes::Scene& scene, core::DiagnosticSink& sink, const WorldViewOptions& options) {
    return Traversal{sink, options}.run(scene);
}

}  // namespace bumpview::scene
