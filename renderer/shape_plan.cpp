#include "renderer/shape_plan.h"

#include <algorithm>
#include <optional>

#include "nodes/node.h"
#include "renderer/multitexture.h"
#include "renderer/technique.h"
#include "scene/world_view.h"

namespace bumpview::renderer {

ShapeGeometryPlan planShapeGeometry(const scene::ShapeInstance& shape, const Technique* technique) {
    ShapeGeometryPlan plan;
    const scene::MaterialInputs& material = shape.material;
    plan.lit = material.kind == scene::MaterialKind::Material || material.kind == scene::MaterialKind::Physical;

    // The colour texture: X3D 4 Material.diffuseTexture (baseTexture), else Appearance.texture
    // (for a MultiTexture only its first stage: spec/rendering.md).
    const nodes::Node* effective = shape.geometry != nullptr ? shape.geometry->effective() : nullptr;
    if (effective != nullptr && effective->type().isA("Text")) plan.text = effective;
    if (plan.text != nullptr) {
        plan.colorTexture = plan.text;
        plan.colorSet = 0;
    } else if (material.diffuseTexture.texture != nullptr) {
        plan.colorTexture = material.diffuseTexture.texture;
        plan.colorSet = material.diffuseTexture.texCoordSet;
    } else if (!shape.textures.empty() && shape.textures.front().texture != nullptr &&
               !shape.textures.front().fromMultiTexture) {
        plan.colorTexture = shape.textures.front().texture;
        plan.colorSet = shape.textures.front().texCoordSet;
    } else if (material.kind == scene::MaterialKind::Unlit && material.emissiveTexture.texture != nullptr) {
        plan.colorTexture = material.emissiveTexture.texture;
        plan.colorSet = material.emissiveTexture.texCoordSet;
    }
    plan.colorSet = std::min<std::uint8_t>(plan.colorSet, kMaxTexCoordSets - 1);

    geometry::Requirements& requirements = plan.requirements;
    requirements.normals = plan.lit;
    requirements.colors = true;
    requirements.tangents = false;
    requirements.texCoordSets = shape.requirements.texCoordSets;
    if (plan.colorTexture != nullptr)
        requirements.texCoordSets = std::max<std::uint8_t>(requirements.texCoordSets, plan.colorSet + 1);
    requirements.texCoordTransforms = shape.requirements.texCoordTransforms;
    if (plan.text != nullptr) {
        requirements.texCoordSets = 1;
        requirements.texCoordTransforms.clear();
    }

    plan.bumped = plan.text == nullptr && plan.lit && shape.bump.source != scene::NormalMapSource::None && shape.bump.normalMap != nullptr &&
                  technique != nullptr;
    plan.multiTextured = plan.text == nullptr && material.diffuseTexture.texture == nullptr && hasMultiTexture(shape);
    if (plan.multiTextured)
        multiTextureRequirementsInto(
            shape, plan.bumped ? std::optional<std::uint8_t>(shape.bump.texCoordSet) : std::nullopt, requirements);
    if (plan.bumped) requirements = technique->requirements(shape, requirements);
    if (!plan.bumped && shape.bump.source != scene::NormalMapSource::None) {
        // The normal map is not used: its texture-coordinate set is not needed either.
        std::uint8_t needed = plan.colorTexture != nullptr ? plan.colorSet + 1 : 0;
        for (const scene::TextureStage& stage : shape.textures)
            needed = std::max<std::uint8_t>(needed, stage.texCoordSet + 1);
        requirements.texCoordSets = std::min(requirements.texCoordSets, needed);
    }
    requirements.texCoordSets = std::min<std::uint8_t>(requirements.texCoordSets, kMaxTexCoordSets);
    if (requirements.texCoordTransforms.size() > requirements.texCoordSets)
        requirements.texCoordTransforms.resize(requirements.texCoordSets);
    return plan;
}

}  // namespace bumpview::renderer
