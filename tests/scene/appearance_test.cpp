#include <gtest/gtest.h>

#include "core/diagnostics.h"
#include "scene/world_view.h"
#include "scene_builder.h"

namespace bumpview::scene {
namespace {

using testing::SceneBuilder;
using testing::messages;
using Messages = std::vector<std::string>;

struct Built {
    WorldView view;
    core::DiagnosticList diagnostics;
};

std::unique_ptr<Built> build(const nodes::Scene& scene) {
    auto out = std::make_unique<Built>();
    out->view = buildWorldView(scene, out->diagnostics);
    return out;
}

TEST(Material, NoMaterialMeansUnlitAndPhongFieldsAreCopied) {
    SceneBuilder b;
    b.root(b.box(2.0f, &b.make("Appearance")));
    nodes::Node& material = b.make("Material");
    material.set("diffuseColor", nodes::SFColor{glm::vec3(1, 0, 0)});
    material.set("transparency", 0.5f);
    nodes::Node& appearance = b.make("Appearance");
    appearance.set<nodes::SFNode>("material", &material);
    b.root(b.box(2.0f, &appearance));

    const auto r = build(b.scene);
    ASSERT_EQ(r->view.shapes.size(), 2u);
    EXPECT_EQ(r->view.shapes[0].material.kind, MaterialKind::None);
    EXPECT_FALSE(r->view.shapes[0].transparent);
    const MaterialInputs& m = r->view.shapes[1].material;
    EXPECT_EQ(m.kind, MaterialKind::Material);
    EXPECT_EQ(m.node, &material);
    EXPECT_EQ(m.diffuseColor, glm::vec3(1, 0, 0));
    EXPECT_TRUE(r->view.shapes[1].transparent);
    EXPECT_EQ(r->view.shapes[1].requirements.texCoordSets, 0);
}

TEST(Material, ValuesOutsideTheirRangesAreClampedAndReportedOncePerNode) {
    SceneBuilder b;
    nodes::Node& material = b.make("Material");
    material.set("diffuseColor", nodes::SFColor{glm::vec3(5, -1, 0.5f)});
    material.set("shininess", -5.0f);
    material.set("transparency", 2.0f);
    nodes::Node& appearance = b.make("Appearance");
    appearance.set<nodes::SFNode>("material", &material);
    b.root(b.box(2.0f, &appearance));
    b.root(b.box(1.0f, &appearance));  // the same Material again: no second report

    const auto r = build(b.scene);
    ASSERT_EQ(r->view.shapes.size(), 2u);
    for (const ShapeInstance& shape : r->view.shapes) {
        EXPECT_EQ(shape.material.diffuseColor, glm::vec3(1, 0, 0.5f));
        EXPECT_EQ(shape.material.shininess, 0.0f);
        EXPECT_EQ(shape.material.transparency, 1.0f);
    }
    EXPECT_EQ(messages(r->diagnostics), (Messages{"'diffuseColor' must be in [0, 1], found 5 -1 0.5; using 1 0 0.5",
                                                  "'shininess' must be in [0, 1], found -5; using 0",
                                                  "'transparency' must be in [0, 1], found 2; using 1"}));
}

TEST(Lights, NegativeIntensityAndAttenuationAreClampedAndReported) {
    SceneBuilder b;
    nodes::Node& light = b.root(b.make("PointLight"));
    light.set("intensity", -1.0f);
    light.set("attenuation", nodes::SFVec3f(-1, 0, 2));
    light.set("color", nodes::SFColor{glm::vec3(0.5f, 2, 0)});
    nodes::Node& bright = b.root(b.make("DirectionalLight"));
    bright.set("intensity", 3.0f);  // X3D 4 allows intensities above 1
    b.root(b.box());

    const auto r = build(b.scene);
    ASSERT_EQ(r->view.lights.size(), 2u);
    EXPECT_EQ(r->view.lights[0].intensity, 0.0f);
    EXPECT_EQ(r->view.lights[0].attenuation, glm::vec3(0, 0, 2));
    EXPECT_EQ(r->view.lights[0].color, glm::vec3(0.5f, 1, 0));
    EXPECT_EQ(r->view.lights[1].intensity, 3.0f);
    EXPECT_EQ(messages(r->diagnostics), (Messages{"'color' must be in [0, 1], found 0.5 2 0; using 0.5 1 0",
                                                  "'intensity' must be >= 0, found -1; using 0",
                                                  "'attenuation' must be >= 0, found -1 0 2; using 0 0 2"}));
}

TEST(Lights, ALightWhoseLocationOverflowsIsSkippedWithAnError) {
    SceneBuilder b;
    nodes::Node& scaled = b.root(b.make("Transform"));
    scaled.set("scale", nodes::SFVec3f(10.0f));
    nodes::Node& light = b.make("PointLight");
    light.set("location", nodes::SFVec3f(3e38f, 0.0f, 0.0f));
    SceneBuilder::addChild(scaled, light);
    SceneBuilder::addChild(scaled, b.box());

    const auto r = build(b.scene);
    EXPECT_TRUE(r->view.lights.empty());
    EXPECT_EQ(r->view.shapes.size(), 1u);
    EXPECT_EQ(messages(r->diagnostics), (Messages{"'PointLight': its location is not finite (with the transforms around "
                                                  "it, it overflows single precision); it is skipped"}));
}

TEST(Material, AlphaModeOverridesTransparency) {
    SceneBuilder b;
    nodes::Node& material = b.make("Material");
    material.set("transparency", 0.5f);
    nodes::Node& appearance = b.make("Appearance");
    appearance.set<nodes::SFNode>("material", &material);
    appearance.set("alphaMode", std::string{"OPAQUE"});
    b.root(b.box(2.0f, &appearance));
    nodes::Node& bad = b.make("Appearance");
    bad.set("alphaMode", std::string{"SOMETIMES"});
    b.root(b.box(2.0f, &bad));

    const auto r = build(b.scene);
    EXPECT_FALSE(r->view.shapes.at(0).transparent);
    EXPECT_EQ(r->view.shapes.at(1).alphaMode, "AUTO");
    EXPECT_EQ(messages(r->diagnostics),
              Messages{"'alphaMode' must be 'AUTO', 'OPAQUE', 'MASK' or 'BLEND', found 'SOMETIMES'; using 'AUTO'"});
}

TEST(Textures, SingleTextureUsesSetZeroAndTheAppearanceTransform) {
    SceneBuilder b;
    nodes::Node& texture = b.imageTexture("a.png");
    nodes::Node& transform = b.make("TextureTransform");
    transform.set("translation", nodes::SFVec2f(0.5f, 0));
    nodes::Node& appearance = b.make("Appearance");
    appearance.set<nodes::SFNode>("texture", &texture);
    appearance.set<nodes::SFNode>("textureTransform", &transform);
    b.root(b.box(2.0f, &appearance));

    const auto r = build(b.scene);
    const ShapeInstance& shape = r->view.shapes.at(0);
    ASSERT_EQ(shape.textures.size(), 1u);
    EXPECT_EQ(shape.textures[0].texture, &texture);
    EXPECT_FALSE(shape.textures[0].fromMultiTexture);
    EXPECT_EQ(shape.textures[0].texCoordSet, 0);
    EXPECT_EQ(shape.textures[0].transform * glm::vec3(0, 0, 1), glm::vec3(0.5f, 0, 1));
    EXPECT_EQ(shape.requirements.texCoordSets, 1);
    EXPECT_EQ(shape.requirements.texCoordTransforms.at(0), shape.textures[0].transform);
}

struct MultiTextureScene {
    SceneBuilder b;
    nodes::Node* multi = nullptr;
    nodes::Node* appearance = nullptr;
    nodes::Node* geometry = nullptr;
    MultiTextureScene(int stages) {
        multi = &b.make("MultiTexture");
        nodes::MFNode textures;
        for (int i = 0; i < stages; ++i) textures.push_back(&b.imageTexture("t" + std::to_string(i) + ".png"));
        multi->set("texture", textures);
        appearance = &b.make("Appearance");
        appearance->set<nodes::SFNode>("texture", multi);
        geometry = &b.make("IndexedFaceSet");
        b.root(b.shape(*geometry, appearance));
    }
};

TEST(Textures, MultiTextureSplitsRgbAndAlphaModesAndDefaultsMissingEntries) {
    MultiTextureScene s{3};
    s.multi->set("mode", nodes::MFString{"DOTPRODUCT3 / REPLACE", " modulate2x "});
    s.multi->set("source", nodes::MFString{"FACTOR", "DIFFUSE/ FACTOR"});
    s.multi->set("function", nodes::MFString{"", "COMPLEMENT"});
    s.multi->set("color", nodes::SFColor{glm::vec3(0.5f, 0.5f, 1)});
    s.multi->set("alpha", 0.25f);

    const auto r = build(s.b.scene);
    EXPECT_TRUE(r->diagnostics.all().empty());
    const auto& stages = r->view.shapes.at(0).textures;
    ASSERT_EQ(stages.size(), 3u);
    EXPECT_TRUE(stages[0].fromMultiTexture);
    EXPECT_EQ(stages[0].mode, "DOTPRODUCT3");
    EXPECT_EQ(stages[0].modeAlpha, "REPLACE");
    EXPECT_EQ(stages[0].source, "FACTOR");
    EXPECT_EQ(stages[0].sourceAlpha, "FACTOR");
    EXPECT_EQ(stages[0].factorColor, glm::vec3(0.5f, 0.5f, 1));
    EXPECT_EQ(stages[0].factorAlpha, 0.25f);
    EXPECT_EQ(stages[1].mode, "MODULATE2X");
    EXPECT_EQ(stages[1].modeAlpha, "MODULATE2X");
    EXPECT_EQ(stages[1].source, "DIFFUSE");
    EXPECT_EQ(stages[1].sourceAlpha, "FACTOR");
    EXPECT_EQ(stages[1].function, "COMPLEMENT");
    EXPECT_EQ(stages[2].mode, "MODULATE");
    EXPECT_EQ(stages[2].source, "");
    EXPECT_EQ(stages[2].function, "");
}

TEST(Textures, UnknownMultiTextureEntriesAreReportedOnce) {
    MultiTextureScene s{1};
    s.multi->set("mode", nodes::MFString{"MULTIPLY"});
    s.b.root(s.b.shape(*s.geometry, s.appearance));  // USE: reported once
    const auto r = build(s.b.scene);
    EXPECT_EQ(r->view.shapes.at(0).textures.at(0).mode, "MODULATE");
    EXPECT_EQ(messages(r->diagnostics),
              Messages{"'mode' of stage 0 is 'MULTIPLY', which is not a MultiTexture mode; using 'MODULATE'"});
}

TEST(Textures, MultiTextureStagesUseCoordinateSetIAndOnlyMultiTextureTransforms) {
    MultiTextureScene s{3};
    nodes::Node& coords = s.b.make("MultiTextureCoordinate");
    coords.set("texCoord", nodes::MFNode{&s.b.make("TextureCoordinate"), &s.b.make("TextureCoordinate")});
    s.geometry->set<nodes::SFNode>("texCoord", &coords);
    nodes::Node& plain = s.b.make("TextureTransform");
    plain.set("translation", nodes::SFVec2f(9, 9));
    s.appearance->set<nodes::SFNode>("textureTransform", &plain);

    auto r = build(s.b.scene);
    auto stages = r->view.shapes.at(0).textures;
    ASSERT_EQ(stages.size(), 3u);
    EXPECT_EQ(stages[0].texCoordSet, 0);
    EXPECT_EQ(stages[1].texCoordSet, 1);
    EXPECT_EQ(stages[2].texCoordSet, 1);  // fewer sets than stages: the last serves the rest
    EXPECT_EQ(stages[0].transform, glm::mat3{1.0f});  // a plain TextureTransform is ignored
    EXPECT_EQ(r->view.shapes.at(0).requirements.texCoordSets, 2);

    nodes::Node& second = s.b.make("TextureTransform");
    second.set("translation", nodes::SFVec2f(0, 0.5f));
    nodes::Node& multiTransform = s.b.make("MultiTextureTransform");
    multiTransform.set("textureTransform", nodes::MFNode{&s.b.make("TextureTransform"), &second});
    s.appearance->set<nodes::SFNode>("textureTransform", &multiTransform);
    r = build(s.b.scene);
    stages = r->view.shapes.at(0).textures;
    EXPECT_EQ(stages[1].transform * glm::vec3(0, 0, 1), glm::vec3(0, 0.5f, 1));
    EXPECT_EQ(stages[2].transform, glm::mat3{1.0f});  // missing entry: identity
}

TEST(SplitEntry, SplitsOnSlashAndUpperCases) {
    EXPECT_EQ(splitMultiTextureEntry("MODULATE / REPLACE").rgb, "MODULATE");
    EXPECT_EQ(splitMultiTextureEntry("MODULATE / REPLACE").alpha, "REPLACE");
    EXPECT_EQ(splitMultiTextureEntry("add").alpha, "ADD");
    EXPECT_EQ(splitMultiTextureEntry("/OFF").rgb, "");
}

struct BumpScene {
    SceneBuilder b;
    nodes::Node* appearance = nullptr;
    nodes::Node* material = nullptr;
    nodes::Node* geometry = nullptr;
    BumpScene(const char* appearanceType = "Appearance") {
        appearance = &b.make(appearanceType);
        material = &b.make("Material");
        appearance->set<nodes::SFNode>("material", material);
        geometry = &b.make("IndexedFaceSet");
        b.root(b.shape(*geometry, appearance));
    }
};

TEST(Bump, AppearanceNormalMapUsesSetZeroScaleOneAndHeightMapScale) {
    BumpScene s{"KambiAppearance"};
    nodes::Node& normalMap = s.b.imageTexture("n.png");
    nodes::Node& heightMap = s.b.imageTexture("h.png");
    s.appearance->set<nodes::SFNode>("normalMap", &normalMap);
    s.appearance->set<nodes::SFNode>("heightMap", &heightMap);
    s.appearance->set("heightMapScale", 0.05f);
    const auto r = build(s.b.scene);
    EXPECT_TRUE(r->diagnostics.all().empty());
    const ShapeInstance& shape = r->view.shapes.at(0);
    EXPECT_EQ(shape.bump.source, NormalMapSource::AppearanceNormalMap);
    EXPECT_EQ(shape.bump.normalMap, &normalMap);
    EXPECT_EQ(shape.bump.heightMap, &heightMap);
    EXPECT_EQ(shape.bump.heightScale, 0.05f);
    EXPECT_EQ(shape.bump.normalScale, 1.0f);
    EXPECT_TRUE(shape.requirements.bump);
    EXPECT_EQ(shape.requirements.tangentSet, 0);
    EXPECT_EQ(shape.requirements.texCoordSets, 1);
}

TEST(Bump, MaterialNormalTextureWinsWithAWarningOncePerAppearance) {
    BumpScene s;
    nodes::Node& normalTexture = s.b.imageTexture("nt.png");
    s.material->set<nodes::SFNode>("normalTexture", &normalTexture);
    s.material->set("normalScale", 2.0f);
    s.appearance->set<nodes::SFNode>("normalMap", &s.b.imageTexture("n.png"));
    s.b.root(s.b.shape(*s.geometry, s.appearance));  // the same Appearance again
    const auto r = build(s.b.scene);
    ASSERT_EQ(r->view.shapes.size(), 2u);
    const BumpInputs& bump = r->view.shapes[0].bump;
    EXPECT_EQ(bump.source, NormalMapSource::MaterialNormalTexture);
    EXPECT_EQ(bump.normalMap, &normalTexture);
    EXPECT_EQ(bump.normalScale, 2.0f);
    EXPECT_EQ(bump.heightScale, 0.01f);
    EXPECT_EQ(messages(r->diagnostics), Messages{"'normalMap' is ignored because the material has a 'normalTexture'"});
    EXPECT_EQ(r->diagnostics.all()[0].loc.offset, s.appearance->loc().offset);
    EXPECT_EQ(r->diagnostics.all()[0].severity, core::Severity::Warning);
}

TEST(Bump, NormalTextureMappingPicksCoordinatesAndTransformByName) {
    BumpScene s;
    s.material->set<nodes::SFNode>("normalTexture", &s.b.imageTexture("nt.png"));
    s.material->set("normalTextureMapping", std::string{"detail"});
    nodes::Node& base = s.b.make("TextureCoordinate");
    base.set("mapping", std::string{"base"});
    nodes::Node& detail = s.b.make("TextureCoordinate");
    detail.set("mapping", std::string{"detail"});
    nodes::Node& coords = s.b.make("MultiTextureCoordinate");
    coords.set("texCoord", nodes::MFNode{&base, &detail});
    s.geometry->set<nodes::SFNode>("texCoord", &coords);
    nodes::Node& detailTransform = s.b.make("TextureTransform");
    detailTransform.set("mapping", std::string{"detail"});
    detailTransform.set("scale", nodes::SFVec2f(4, 4));
    nodes::Node& transforms = s.b.make("MultiTextureTransform");
    transforms.set("textureTransform", nodes::MFNode{&s.b.make("TextureTransform"), &detailTransform});
    s.appearance->set<nodes::SFNode>("textureTransform", &transforms);

    const auto r = build(s.b.scene);
    EXPECT_TRUE(r->diagnostics.all().empty());
    const ShapeInstance& shape = r->view.shapes.at(0);
    EXPECT_EQ(shape.bump.texCoordSet, 1);
    EXPECT_EQ(shape.bump.transform * glm::vec3(1, 1, 1), glm::vec3(4, 4, 1));
    EXPECT_EQ(shape.requirements.tangentSet, 1);
    EXPECT_EQ(shape.requirements.texCoordSets, 2);
    EXPECT_EQ(shape.requirements.texCoordTransforms.at(1), shape.bump.transform);
}

TEST(Bump, UnknownMappingFallsBackToSetZeroWithAWarning) {
    BumpScene s;
    s.material->set<nodes::SFNode>("normalTexture", &s.b.imageTexture("nt.png"));
    s.material->set("normalTextureMapping", std::string{"nowhere"});
    const auto r = build(s.b.scene);
    EXPECT_EQ(r->view.shapes.at(0).bump.texCoordSet, 0);
    EXPECT_EQ(messages(r->diagnostics),
              Messages{"'normalTextureMapping' names no texture coordinates with mapping 'nowhere'; using set 0"});
    EXPECT_EQ(r->diagnostics.all()[0].loc.offset, s.material->loc().offset);
}

TEST(Bump, BadScalesAreReplacedByTheirDefaults) {
    BumpScene s;
    s.material->set<nodes::SFNode>("normalTexture", &s.b.imageTexture("nt.png"));
    s.material->set("normalScale", -1.0f);
    s.appearance->set("heightMapScale", -0.5f);
    const auto r = build(s.b.scene);
    const BumpInputs& bump = r->view.shapes.at(0).bump;
    EXPECT_EQ(bump.normalScale, 1.0f);
    EXPECT_EQ(bump.heightScale, 0.01f);
    EXPECT_EQ(messages(r->diagnostics),
              (Messages{"'normalScale' must be >= 0, found -1; using the default 1",
                        "'heightMapScale' must be > 0, found -0.5; using the default 0.01"}));
}

TEST(Bump, ZeroNormalScaleIsAllowed) {
    BumpScene s;
    s.material->set<nodes::SFNode>("normalTexture", &s.b.imageTexture("nt.png"));
    s.material->set("normalScale", 0.0f);
    const auto r = build(s.b.scene);
    EXPECT_EQ(r->view.shapes.at(0).bump.normalScale, 0.0f);
    EXPECT_TRUE(r->diagnostics.all().empty());
}

TEST(Bump, HeightMapWithoutNormalMapIsIgnoredWithAWarning) {
    BumpScene s;
    s.appearance->set<nodes::SFNode>("heightMap", &s.b.imageTexture("h.png"));
    const auto r = build(s.b.scene);
    EXPECT_EQ(r->view.shapes.at(0).bump.source, NormalMapSource::None);
    EXPECT_EQ(r->view.shapes.at(0).bump.heightMap, nullptr);
    EXPECT_FALSE(r->view.shapes.at(0).requirements.bump);
    EXPECT_EQ(messages(r->diagnostics), Messages{"'heightMap' is ignored without a normal map"});
}

TEST(Bump, NonTwoDimensionalNormalTextureIsIgnored) {
    BumpScene s;
    nodes::Node& multi = s.b.make("MultiTexture");
    // MultiTexture is not an X3DSingleTextureNode, so the loader would reject it; any single
    // texture that is not 2D gets the same treatment. Here the field is set directly.
    s.material->set<nodes::SFNode>("normalTexture", &multi);
    const auto r = build(s.b.scene);
    EXPECT_EQ(r->view.shapes.at(0).bump.source, NormalMapSource::None);
    EXPECT_EQ(messages(r->diagnostics),
              Messages{"'normalTexture' of type 'MultiTexture' is not a 2D texture; the normal map is ignored"});
}

TEST(Bump, TangentCountThatDoesNotMatchTheNormalsIsReported) {
    BumpScene s;
    s.appearance->set<nodes::SFNode>("normalMap", &s.b.imageTexture("n.png"));
    nodes::Node& normal = s.b.make("Normal");
    normal.set("vector", nodes::MFVec3f{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    nodes::Node& tangent = s.b.make("Tangent");
    tangent.set("vector", nodes::MFVec4f{{1, 0, 0, 1}, {1, 0, 0, 1}});
    s.geometry->set<nodes::SFNode>("normal", &normal);
    s.geometry->set<nodes::SFNode>("tangent", &tangent);
    auto r = build(s.b.scene);
    EXPECT_EQ(messages(r->diagnostics),
              Messages{"'Tangent.vector' has 2 values but the geometry needs 3; tangents are generated"});
    EXPECT_EQ(r->diagnostics.all()[0].loc.offset, tangent.loc().offset);

    tangent.set("vector", nodes::MFVec4f{{1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, -1}});
    r = build(s.b.scene);
    EXPECT_TRUE(r->diagnostics.all().empty());
}

TEST(Bump, MaterialTexturesResolveTheirMappings) {
    BumpScene s;
    nodes::Node& diffuse = s.b.imageTexture("d.png");
    s.material->set<nodes::SFNode>("diffuseTexture", &diffuse);
    const auto r = build(s.b.scene);
    const MaterialInputs& m = r->view.shapes.at(0).material;
    EXPECT_EQ(m.diffuseTexture.texture, &diffuse);
    EXPECT_EQ(m.diffuseTexture.texCoordSet, 0);
    EXPECT_EQ(r->view.shapes.at(0).requirements.texCoordSets, 1);
    EXPECT_FALSE(r->view.shapes.at(0).requirements.bump);
}

}  // namespace
}  // namespace bumpview::scene
