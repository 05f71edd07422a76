#include <memory>

#include <gtest/gtest.h>

#include "core/diagnostics.h"
#include "scene/world_view.h"
#include "scene_builder.h"

namespace bumpview::scene {
namespace {

using testing::SceneBuilder;
using testing::messages;

glm::vec3 origin(const ShapeInstance& shape) { return glm::vec3(shape.worldFromLocal[3]); }

TEST(Traversal, UsedShapeGivesOneInstancePerPathSharingTheGeometry) {
    SceneBuilder b;
    nodes::Node& shape = b.box();
    nodes::Node& left = b.root(b.make("Transform"));
    left.set("translation", nodes::SFVec3f(-3, 0, 0));
    SceneBuilder::addChild(left, shape);
    nodes::Node& right = b.root(b.make("Transform"));
    right.set("translation", nodes::SFVec3f(3, 0, 0));
    SceneBuilder::addChild(right, shape);

    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    ASSERT_EQ(view.shapes.size(), 2u);
    EXPECT_EQ(view.shapes[0].geometry, view.shapes[1].geometry);
    EXPECT_EQ(view.shapes[0].shape, &shape);
    EXPECT_EQ(origin(view.shapes[0]), glm::vec3(-3, 0, 0));
    EXPECT_EQ(origin(view.shapes[1]), glm::vec3(3, 0, 0));
    EXPECT_EQ(view.bounds.min, glm::vec3(-4, -1, -1));
    EXPECT_EQ(view.bounds.max, glm::vec3(4, 1, 1));
}

TEST(Traversal, NestedTransformsComposeParentFirst) {
    SceneBuilder b;
    nodes::Node& outer = b.root(b.make("Transform"));
    outer.set("scale", nodes::SFVec3f(2, 2, 2));
    nodes::Node& inner = b.make("Transform");
    inner.set("translation", nodes::SFVec3f(1, 0, 0));
    SceneBuilder::addChild(outer, inner);
    SceneBuilder::addChild(inner, b.box(1.0f));

    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    ASSERT_EQ(view.shapes.size(), 1u);
    EXPECT_EQ(origin(view.shapes[0]), glm::vec3(2, 0, 0));  // scale applies to the inner translation
    EXPECT_EQ(view.shapes[0].worldBounds.min, glm::vec3(1, -1, -1));
    EXPECT_EQ(view.shapes[0].worldBounds.max, glm::vec3(3, 1, 1));
}

TEST(Traversal, SwitchDrawsOnlyTheChosenChild) {
    SceneBuilder b;
    nodes::Node& sw = b.root(b.make("Switch"));
    nodes::Node& first = b.box();
    nodes::Node& second = b.box();
    SceneBuilder::addChild(sw, first);
    SceneBuilder::addChild(sw, second);
    core::DiagnosticList diagnostics;

    EXPECT_TRUE(buildWorldView(b.scene, diagnostics).shapes.empty());  // whichChoice -1
    sw.set("whichChoice", 1);
    const WorldView view = buildWorldView(b.scene, diagnostics);
    ASSERT_EQ(view.shapes.size(), 1u);
    EXPECT_EQ(view.shapes[0].shape, &second);
    sw.set("whichChoice", 7);
    EXPECT_TRUE(buildWorldView(b.scene, diagnostics).shapes.empty());
    EXPECT_TRUE(diagnostics.all().empty());
}

TEST(Traversal, LodDrawsTheFirstLevel) {
    SceneBuilder b;
    nodes::Node& lod = b.root(b.make("LOD"));
    nodes::Node& detailed = b.box();
    SceneBuilder::addChild(lod, detailed);
    SceneBuilder::addChild(lod, b.box());
    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    ASSERT_EQ(view.shapes.size(), 1u);
    EXPECT_EQ(view.shapes[0].shape, &detailed);
}

TEST(Traversal, GroupingNodesAndInlineExpansionsAreEntered) {
    SceneBuilder b;
    nodes::Node* parent = &b.root(b.make("Group"));
    for (const char* type : {"StaticGroup", "Billboard", "Collision", "Anchor"}) {
        nodes::Node& child = b.make(type);
        SceneBuilder::addChild(*parent, child);
        parent = &child;
    }
    nodes::Node& inlineNode = b.make("Inline");
    nodes::Node& inlinedShape = b.box();
    inlineNode.expansion().push_back(&inlinedShape);
    SceneBuilder::addChild(*parent, inlineNode);

    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    ASSERT_EQ(view.shapes.size(), 1u);
    EXPECT_EQ(view.shapes[0].shape, &inlinedShape);

    inlineNode.set("load", false);
    EXPECT_TRUE(buildWorldView(b.scene, diagnostics).shapes.empty());
}

TEST(Traversal, TextureColorRuleFollowsTheDeclaredVersion) {
    EXPECT_EQ(textureColorRuleOf("2.0"), TextureColorRule::Replace);
    EXPECT_EQ(textureColorRuleOf("3.3"), TextureColorRule::Replace);
    EXPECT_EQ(textureColorRuleOf("4.0"), TextureColorRule::Multiply);
    EXPECT_EQ(textureColorRuleOf("4.1"), TextureColorRule::Multiply);
    EXPECT_EQ(textureColorRuleOf("10.0"), TextureColorRule::Multiply);
    EXPECT_EQ(textureColorRuleOf(""), TextureColorRule::Replace);
    EXPECT_EQ(textureColorRuleOf("x4.0"), TextureColorRule::Replace);
    EXPECT_EQ(textureColorRuleOf("99999999999999999999"), TextureColorRule::Multiply);
}

TEST(Traversal, ShapesInsideAnInlineFollowTheInlinedFilesVersion) {
    // An X3D 3.3 file that Inlines an X3D 4.0 file: its own shape replaces, the inlined one multiplies.
    SceneBuilder b;
    b.scene.header().version = "3.3";
    nodes::Node& outerShape = b.root(b.box());
    nodes::Node& inlineNode = b.root(b.make("Inline"));
    auto inlined = std::make_unique<nodes::Scene>();
    inlined->header().version = "4.0";
    nodes::Node& inlinedShape = inlined->createNode(*nodes::NodeRegistry::standard().find("Shape"), {});
    nodes::Node& inlinedBox = inlined->createNode(*nodes::NodeRegistry::standard().find("Box"), {});
    inlinedShape.set<nodes::SFNode>("geometry", &inlinedBox);
    inlined->roots().push_back(&inlinedShape);
    inlineNode.expansion() = b.scene.addInlineScene(std::move(inlined)).roots();
    // A shape after the Inline is back in the outer file.
    nodes::Node& lastShape = b.root(b.box());

    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    ASSERT_EQ(view.shapes.size(), 3u);
    EXPECT_EQ(view.shapes[0].shape, &outerShape);
    EXPECT_EQ(view.shapes[0].textureColorRule, TextureColorRule::Replace);
    EXPECT_EQ(view.shapes[1].shape, &inlinedShape);
    EXPECT_EQ(view.shapes[1].textureColorRule, TextureColorRule::Multiply);
    EXPECT_EQ(view.shapes[2].shape, &lastShape);
    EXPECT_EQ(view.shapes[2].textureColorRule, TextureColorRule::Replace);

    b.scene.header().version = "4.0";
    EXPECT_EQ(buildWorldView(b.scene, diagnostics).shapes[0].textureColorRule, TextureColorRule::Multiply);
}

TEST(Traversal, ProtoInstanceIsReplacedByItsFirstBodyNode) {
    SceneBuilder b;
    auto declaration = std::make_unique<nodes::ProtoDeclaration>();
    declaration->name = "Moved";
    declaration->type = std::make_unique<nodes::NodeType>("Moved", nullptr, "", "children", false);
    nodes::Node& body = b.make("Transform");
    body.set("translation", nodes::SFVec3f(0, 5, 0));
    SceneBuilder::addChild(body, b.box());
    nodes::Node& instance = b.scene.createNode(*declaration->type, core::SourceLoc{1, 999});
    instance.setProto(declaration.get());
    instance.expansion().push_back(&body);
    b.root(instance);
    b.scene.protos().push_back(std::move(declaration));

    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    ASSERT_EQ(view.shapes.size(), 1u);
    EXPECT_EQ(origin(view.shapes[0]), glm::vec3(0, 5, 0));
}

TEST(Traversal, InvisibleGroupDrawsNothingButItsLightsStillShine) {
    SceneBuilder b;
    nodes::Node& hidden = b.root(b.make("Group"));
    hidden.set("visible", false);
    SceneBuilder::addChild(hidden, b.box());
    SceneBuilder::addChild(hidden, b.make("PointLight"));
    b.root(b.box());
    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    ASSERT_EQ(view.shapes.size(), 1u);
    EXPECT_EQ(view.lights.size(), 1u);
    EXPECT_EQ(view.shapes[0].lights, std::vector<std::uint32_t>{0});
}

TEST(Traversal, ShapeWithoutGeometryIsSkipped) {
    SceneBuilder b;
    b.root(b.make("Shape"));
    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    EXPECT_TRUE(view.shapes.empty());
    EXPECT_TRUE(view.bounds.empty());
}

TEST(Traversal, NodeContainingItselfIsReportedOnceAndSkipped) {
    SceneBuilder b;
    nodes::Node& outer = b.root(b.make("Group"));
    outer.setDefName("Loop");
    nodes::Node& inner = b.make("Transform");
    SceneBuilder::addChild(outer, inner);
    SceneBuilder::addChild(inner, outer);
    SceneBuilder::addChild(inner, b.box());

    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    EXPECT_EQ(view.shapes.size(), 1u);
    ASSERT_EQ(diagnostics.all().size(), 1u);
    EXPECT_EQ(diagnostics.all()[0].severity, core::Severity::Error);
    EXPECT_EQ(diagnostics.all()[0].loc.offset, outer.loc().offset);
    EXPECT_EQ(diagnostics.all()[0].message, "'Group' node 'Loop' contains itself; the inner occurrence is skipped");
}

TEST(Traversal, DeepNestingIsCutWithAnErrorInsteadOfOverflowingTheStack) {
    SceneBuilder b;
    nodes::Node* parent = &b.root(b.make("Group"));
    for (int i = 0; i < 2000; ++i) {
        nodes::Node& child = b.make("Group");
        SceneBuilder::addChild(*parent, child);
        parent = &child;
    }
    SceneBuilder::addChild(*parent, b.box());
    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    EXPECT_TRUE(view.shapes.empty());
    ASSERT_EQ(diagnostics.all().size(), 1u);
    EXPECT_EQ(diagnostics.all()[0].message, "nodes are nested more than 256 levels deep; 'Group' is skipped");
}

TEST(Traversal, ATransformThatOverflowsIsSkippedWithAnError) {
    SceneBuilder b;
    nodes::Node& outer = b.root(b.make("Transform"));
    outer.set("scale", nodes::SFVec3f(1e30f, 1e30f, 1e30f));
    nodes::Node& inner = b.make("Transform");
    inner.set("scale", nodes::SFVec3f(1e30f, 1e30f, 1e30f));
    SceneBuilder::addChild(outer, inner);
    SceneBuilder::addChild(inner, b.box());
    b.root(b.box());
    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    ASSERT_EQ(view.shapes.size(), 1u);  // the Box at the root, which the default camera frames
    EXPECT_EQ(view.bounds.max, glm::vec3(1.0f));
    ASSERT_EQ(diagnostics.all().size(), 1u);
    EXPECT_EQ(diagnostics.all()[0].severity, core::Severity::Error);
    EXPECT_EQ(diagnostics.all()[0].loc.offset, inner.loc().offset);
    EXPECT_EQ(diagnostics.all()[0].message,
              "'Transform': the transform is not finite (its scales or translations, with those of the transforms "
              "around it, overflow single precision); its children are skipped");
}

TEST(Traversal, AShapeWhoseBoundsOverflowIsSkippedWithAnError) {
    SceneBuilder b;
    nodes::Node& big = b.root(b.make("Transform"));
    big.set("scale", nodes::SFVec3f(1e30f, 1e30f, 1e30f));
    SceneBuilder::addChild(big, b.box(1e30f));
    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    EXPECT_TRUE(view.shapes.empty());
    ASSERT_EQ(diagnostics.all().size(), 1u);
    EXPECT_EQ(diagnostics.all()[0].message,
              "'Shape': its bounds are not finite (its geometry, times its transform, overflows single precision); "
              "it is skipped");
}

TEST(Traversal, ExponentialUseExpansionStopsWithAnError) {
    SceneBuilder b;
    nodes::Node* level = &b.box();
    for (int i = 0; i < 40; ++i) {  // 2^40 paths
        nodes::Node& group = b.make("Group");
        SceneBuilder::addChild(group, *level);
        SceneBuilder::addChild(group, *level);
        level = &group;
    }
    b.root(*level);
    core::DiagnosticList diagnostics;
    WorldViewOptions options;
    options.maxShapeInstances = 1000;
    const WorldView view = buildWorldView(b.scene, diagnostics, options);
    EXPECT_EQ(view.shapes.size(), 1000u);
    ASSERT_EQ(diagnostics.all().size(), 1u);
    EXPECT_EQ(diagnostics.all()[0].message,
              "the scene has more than 1000 shape instances (through USE); traversal stopped");
}

TEST(Traversal, ExponentialUseExpansionWithoutShapesStopsWithAnError) {
    SceneBuilder b;
    nodes::Node* level = &b.make("WorldInfo");
    for (int i = 0; i < 40; ++i) {
        nodes::Node& group = b.make("Group");
        SceneBuilder::addChild(group, *level);
        SceneBuilder::addChild(group, *level);
        level = &group;
    }
    b.root(*level);
    core::DiagnosticList diagnostics;
    WorldViewOptions options;
    options.maxNodeVisits = 5000;
    buildWorldView(b.scene, diagnostics, options);
    ASSERT_EQ(diagnostics.all().size(), 1u);
    EXPECT_EQ(diagnostics.all()[0].message,
              "the scene expands to more than 5000 node instances (through USE); traversal stopped");
}

TEST(Viewpoints, AreListedInOrderWithWorldPlacementAndTheFirstOutsideInlinesIsBound) {
    SceneBuilder b;
    nodes::Node& inlineNode = b.root(b.make("Inline"));
    nodes::Node& inlined = b.make("Viewpoint");
    inlineNode.expansion().push_back(&inlined);
    nodes::Node& turn = b.root(b.make("Transform"));
    turn.set("translation", nodes::SFVec3f(1, 0, 0));
    turn.set("rotation", nodes::Rotation{{0, 1, 0}, 1.57079633f});
    nodes::Node& main = b.make("Viewpoint");
    main.set("description", std::string{"main"});
    main.set("position", nodes::SFVec3f(0, 0, 5));
    SceneBuilder::addChild(turn, main);
    b.root(b.make("OrthoViewpoint"));

    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    ASSERT_EQ(view.viewpoints.size(), 3u);
    EXPECT_TRUE(view.viewpoints[0].fromInline);
    EXPECT_EQ(view.boundViewpoint, 1);
    const ViewpointInstance& v = view.viewpoints[1];
    EXPECT_EQ(v.description, "main");
    EXPECT_NEAR(v.position.x, 6.0f, 1e-5f);  // (0,0,5) turned about +Y onto +X, then moved by 1
    EXPECT_NEAR(v.position.z, 0.0f, 1e-5f);
    const glm::vec3 look = v.orientation * glm::vec3(0, 0, -1);
    EXPECT_NEAR(look.x, -1.0f, 1e-5f);
    EXPECT_TRUE(view.viewpoints[2].orthographic);
    EXPECT_EQ(view.viewpoints[2].orthoFieldOfView, glm::vec4(-1, -1, 1, 1));
}

TEST(Viewpoints, OnlyInlinedViewpointsLeaveNoneBound) {
    SceneBuilder b;
    nodes::Node& inlineNode = b.root(b.make("Inline"));
    inlineNode.expansion().push_back(&b.make("Viewpoint"));
    core::DiagnosticList diagnostics;
    EXPECT_EQ(buildWorldView(b.scene, diagnostics).boundViewpoint, -1);
}

TEST(Viewpoints, BadFieldOfViewIsReportedAndReplaced) {
    SceneBuilder b;
    nodes::Node& v = b.root(b.make("Viewpoint"));
    v.set("fieldOfView", -0.5f);
    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    EXPECT_FLOAT_EQ(view.viewpoints.at(0).fieldOfView, 0.785398f);
    EXPECT_EQ(messages(diagnostics),
              std::vector<std::string>{"'fieldOfView' must be in (0, pi), found -0.5; using the default 0.785398"});
}

TEST(Viewpoints, FarNotBeyondNearIsReportedAndBothAreChosenFromTheWorld) {
    SceneBuilder b;
    nodes::Node& v = b.root(b.make("Viewpoint"));
    v.set("nearDistance", 10.0f);
    v.set("farDistance", 1.0f);
    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    EXPECT_EQ(view.viewpoints.at(0).nearDistance, -1.0f);
    EXPECT_EQ(view.viewpoints.at(0).farDistance, -1.0f);
    EXPECT_EQ(messages(diagnostics), std::vector<std::string>{"'farDistance' 1 is not greater than 'nearDistance' 10; "
                                                              "both are chosen from the world instead"});
}

TEST(Viewpoints, AViewpointWhosePositionOverflowsIsSkippedWithAnError) {
    SceneBuilder b;
    nodes::Node& scaled = b.root(b.make("Transform"));
    scaled.set("scale", nodes::SFVec3f(10.0f));
    nodes::Node& far = b.make("Viewpoint");
    far.set("position", nodes::SFVec3f(3e38f, 0.0f, 0.0f));
    SceneBuilder::addChild(scaled, far);
    b.root(b.make("Viewpoint"));
    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    ASSERT_EQ(view.viewpoints.size(), 1u);
    EXPECT_EQ(view.boundViewpoint, 0);
    EXPECT_EQ(view.viewpoints[0].position, glm::vec3(0.0f, 0.0f, 10.0f));
    EXPECT_EQ(messages(diagnostics),
              std::vector<std::string>{"'Viewpoint': its position is not finite (with the transforms around it, it "
                                       "overflows single precision); it is skipped"});
}

TEST(Bindables, FirstNavigationInfoAndBackgroundOutsideInlinesWin) {
    SceneBuilder b;
    nodes::Node& inlineNode = b.root(b.make("Inline"));
    nodes::Node& inlinedNavigation = b.make("NavigationInfo");
    inlineNode.expansion().push_back(&inlinedNavigation);
    nodes::Node& navigation = b.root(b.make("NavigationInfo"));
    navigation.set("headlight", false);
    navigation.set("type", nodes::MFString{"WALK"});
    b.root(b.make("NavigationInfo"));
    nodes::Node& background = b.root(b.make("Background"));
    background.set("skyColor", nodes::MFColor{{glm::vec3(0, 0, 1)}, {glm::vec3(1, 1, 1)}});
    background.set("skyAngle", nodes::MFFloat{1.5f});
    b.root(b.make("Background"));

    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    EXPECT_EQ(view.navigation.node, &navigation);
    EXPECT_FALSE(view.navigation.headlight);
    EXPECT_EQ(view.navigation.types, std::vector<std::string>{"WALK"});
    ASSERT_TRUE(view.background.has_value());
    EXPECT_EQ(view.background->node, &background);
    EXPECT_EQ(view.background->skyColor.size(), 2u);
    EXPECT_EQ(view.background->skyAngle, std::vector<float>{1.5f});
}

TEST(Bindables, BackgroundAnglesOutOfOrderAreReportedAndOrdered) {
    SceneBuilder b;
    nodes::Node& background = b.root(b.make("Background"));
    background.set("skyColor", nodes::MFColor{{glm::vec3(0, 0, 1)}, {glm::vec3(1, 0, 0)}, {glm::vec3(0, 1, 0)}});
    background.set("skyAngle", nodes::MFFloat{1.2f, 0.5f});
    background.set("groundColor", nodes::MFColor{{glm::vec3(0.2f)}, {glm::vec3(0.4f)}});
    background.set("groundAngle", nodes::MFFloat{2.0f});
    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    ASSERT_TRUE(view.background.has_value());
    EXPECT_EQ(view.background->skyAngle, (std::vector<float>{1.2f, 1.2f}));
    EXPECT_EQ(view.background->groundAngle, std::vector<float>{1.5708f});
    EXPECT_EQ(messages(diagnostics),
              (std::vector<std::string>{"'skyAngle' must increase from 0 to at most 3.1416, found 1.2 0.5; using 1.2 1.2",
                                        "'groundAngle' must increase from 0 to at most 1.5708, found 2; using 1.5708"}));
}

TEST(Bindables, DefaultsWithoutNavigationInfo) {
    SceneBuilder b;
    core::DiagnosticList diagnostics;
    const WorldView view = buildWorldView(b.scene, diagnostics);
    EXPECT_EQ(view.navigation.node, nullptr);
    EXPECT_TRUE(view.navigation.headlight);
    EXPECT_FALSE(view.background.has_value());
    EXPECT_EQ(view.boundViewpoint, -1);
}

}  // namespace
}  // namespace bumpview::scene
