// Meta tests over the whole node registry: properties every declaration in
// nodes/spec/*.def must have, and the components bumpview promises to parse.
#include <cctype>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "nodes/node.h"
#include "nodes/node_type.h"
#include "nodes/scene.h"

namespace bumpview::nodes {
namespace {

bool isIdentifier(std::string_view s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}

std::vector<std::string> words(const std::string& list) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start < list.size()) {
        std::size_t end = list.find(' ', start);
        if (end == std::string::npos) end = list.size();
        out.push_back(list.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

TEST(NodeRegistryMeta, EveryConcreteTypeIsInstantiableWithItsDefaults) {
    Scene scene;
    for (const auto& type : NodeRegistry::standard().types()) {
        if (type->isAbstract()) continue;
        SCOPED_TRACE(type->name());
        Node& node = scene.createNode(*type, {});
        ASSERT_EQ(&node.type(), type.get());
        for (const FieldSpec& f : type->fields()) {
            SCOPED_TRACE(f.name);
            EXPECT_EQ(node.value(f.index), f.defaultValue);
            EXPECT_FALSE(node.isSet(f.index));
        }
        EXPECT_EQ(node.effective(), &node);
    }
    EXPECT_EQ(scene.nodeCount(), NodeRegistry::standard().concreteNames().size());
}

TEST(NodeRegistryMeta, TypeNamesAreUniqueAndFindable) {
    const NodeRegistry& r = NodeRegistry::standard();
    std::set<std::string> seen;
    for (const auto& type : r.types()) {
        SCOPED_TRACE(type->name());
        EXPECT_TRUE(seen.insert(type->name()).second);
        EXPECT_EQ(r.find(type->name()), type.get());
        EXPECT_TRUE(isIdentifier(type->name()));
        EXPECT_TRUE(std::isupper(static_cast<unsigned char>(type->name()[0])));
    }
    EXPECT_EQ(r.find("NoSuchNode"), nullptr);
}

TEST(NodeRegistryMeta, AbstractTypesAndOnlyThemAreNamedX3D) {
    for (const auto& type : NodeRegistry::standard().types()) {
        SCOPED_TRACE(type->name());
        EXPECT_EQ(type->isAbstract(), type->name().starts_with("X3D"));
    }
}

TEST(NodeRegistryMeta, FieldNamesAreUniqueIdentifiersAndInheritedFirst) {
    for (const auto& type : NodeRegistry::standard().types()) {
        SCOPED_TRACE(type->name());
        std::set<std::string> seen;
        for (const FieldSpec& f : type->fields()) {
            EXPECT_TRUE(seen.insert(f.name).second) << f.name;
            EXPECT_TRUE(isIdentifier(f.name)) << f.name;
            EXPECT_TRUE(std::islower(static_cast<unsigned char>(f.name[0]))) << f.name;
        }
        if (const NodeType* parent = type->parent()) {
            ASSERT_GE(type->fields().size(), parent->fields().size());
            for (std::size_t i = 0; i < parent->fields().size(); ++i) {
                EXPECT_EQ(type->fields()[i].name, parent->fields()[i].name);
                EXPECT_EQ(type->fields()[i].type, parent->fields()[i].type);
                EXPECT_EQ(type->fields()[i].access, parent->fields()[i].access);
            }
            EXPECT_TRUE(type->isA(parent->name()));
        }
    }
}

TEST(NodeRegistryMeta, EveryNodeDerivesFromX3DNodeAndHasMetadataFirst) {
    for (const auto& type : NodeRegistry::standard().types()) {
        if (type->parent() == nullptr) continue;  // X3DNode itself and pure interfaces
        SCOPED_TRACE(type->name());
        EXPECT_TRUE(type->isA("X3DNode"));
        ASSERT_FALSE(type->fields().empty());
        EXPECT_EQ(type->fields().front().name, "metadata");
    }
}

TEST(NodeRegistryMeta, NodeFieldDefaultsAreEmpty) {
    for (const auto& type : NodeRegistry::standard().types()) {
        for (const FieldSpec& f : type->fields()) {
            SCOPED_TRACE(type->name() + "." + f.name);
            if (f.type == FieldType::SFNode) {
                EXPECT_EQ(std::get<SFNode>(f.defaultValue), nullptr);
            } else if (f.type == FieldType::MFNode) {
                EXPECT_TRUE(std::get<MFNode>(f.defaultValue).empty());
            } else {
                EXPECT_TRUE(f.allowedTypes.empty());
            }
        }
    }
}

TEST(NodeRegistryMeta, AllowedTypesAcceptSomeConcreteType) {
    const NodeRegistry& r = NodeRegistry::standard();
    for (const auto& type : r.types()) {
        for (const FieldSpec& f : type->fields()) {
            if (f.allowedTypes.empty()) continue;
            SCOPED_TRACE(type->name() + "." + f.name);
            for (const std::string& allowed : words(f.allowedTypes)) {
                bool accepted = false;
                for (const auto& candidate : r.types())
                    if (!candidate->isAbstract() && candidate->isA(allowed)) accepted = true;
                EXPECT_TRUE(accepted) << allowed;
            }
        }
    }
}

// URL fields (BUMPVIEW_URL_FIELD) are what the loader resolves and `convert` rebases: each is an
// MFString named url or *Url, every X3DUrlObject has one, and no such MFString lacks the flag.
TEST(NodeRegistryMeta, UrlFieldsAreMFStringsNamedUrlOnEveryUrlObject) {
    std::set<std::string> urlFields;
    for (const auto& type : NodeRegistry::standard().types()) {
        SCOPED_TRACE(type->name());
        for (const FieldSpec& f : type->fields()) {
            SCOPED_TRACE(f.name);
            const bool named = f.name == "url" || f.name.ends_with("Url");
            EXPECT_EQ(f.isUrl, named && f.type == FieldType::MFString);
            if (f.isUrl && !type->isAbstract()) urlFields.insert(type->name() + '.' + f.name);
        }
        if (type->isAbstract() || !type->isA("X3DUrlObject")) continue;
        const FieldSpec* url = type->findField("url");
        ASSERT_NE(url, nullptr);
        EXPECT_TRUE(url->isUrl);
    }
    for (const char* expected : {"ImageTexture.url", "MovieTexture.url", "ImageTexture3D.url", "ImageCubeMapTexture.url",
                                 "AudioClip.url", "Inline.url", "Anchor.url", "Script.url", "ShaderPart.url",
                                 "ShaderProgram.url", "PackagedShader.url", "Background.frontUrl", "Background.topUrl"})
        EXPECT_EQ(urlFields.count(expected), 1u) << expected;
}

TEST(NodeRegistryMeta, ContainerFieldsAreIdentifiers) {
    for (const auto& type : NodeRegistry::standard().types()) {
        if (type->isAbstract()) continue;
        SCOPED_TRACE(type->name());
        EXPECT_TRUE(isIdentifier(type->containerField()));
    }
}

// The components bumpview declares completely (spec/nodes.md). A missing or
// abstract entry here is a gap in nodes/spec/*.def.
struct Component {
    const char* name;
    std::vector<const char*> nodes;
};
const std::vector<Component> kComponents = {
    {"Core", {"MetadataBoolean", "MetadataDouble", "MetadataFloat", "MetadataInteger", "MetadataSet",
              "MetadataString", "WorldInfo"}},
    {"Time", {"TimeSensor"}},
    {"Networking", {"Anchor", "Inline", "LoadSensor"}},
    {"Grouping", {"Group", "StaticGroup", "Switch", "Transform"}},
    {"Rendering", {"ClipPlane", "Color", "ColorRGBA", "Coordinate", "CoordinateDouble", "IndexedLineSet",
                   "IndexedTriangleFanSet", "IndexedTriangleSet", "IndexedTriangleStripSet", "LineSet", "Normal",
                   "PointSet", "Tangent", "TriangleFanSet", "TriangleSet", "TriangleStripSet"}},
    {"Shape", {"AcousticProperties", "Appearance", "FillProperties", "LineProperties", "Material",
               "PhysicalMaterial", "PointProperties", "Shape", "UnlitMaterial"}},
    {"Geometry3D", {"Box", "Cone", "Cylinder", "ElevationGrid", "Extrusion", "IndexedFaceSet", "Sphere"}},
    {"Geometry2D", {"Arc2D", "ArcClose2D", "Circle2D", "Disk2D", "Polyline2D", "Polypoint2D", "Rectangle2D",
                    "TriangleSet2D"}},
    {"Text", {"FontStyle", "Text"}},
    {"Sound", {"AudioClip", "Sound", "SpatialSound"}},
    {"Lighting", {"DirectionalLight", "PointLight", "SpotLight"}},
    {"Texturing", {"ImageTexture", "MovieTexture", "MultiTexture", "MultiTextureCoordinate",
                   "MultiTextureTransform", "PixelTexture", "TextureCoordinate", "TextureCoordinateGenerator",
                   "TextureProperties", "TextureTransform"}},
    {"Texturing3D", {"ComposedTexture3D", "ImageTexture3D", "PixelTexture3D", "TextureCoordinate3D",
                     "TextureCoordinate4D", "TextureTransform3D", "TextureTransformMatrix3D"}},
    {"CubeMapTexturing", {"ComposedCubeMapTexture", "GeneratedCubeMapTexture", "ImageCubeMapTexture"}},
    {"Interpolation", {"ColorInterpolator", "CoordinateInterpolator", "CoordinateInterpolator2D", "EaseInEaseOut",
                       "NormalInterpolator", "OrientationInterpolator", "PositionInterpolator",
                       "PositionInterpolator2D", "ScalarInterpolator", "SplinePositionInterpolator",
                       "SplinePositionInterpolator2D", "SplineScalarInterpolator",
                       "SquadOrientationInterpolator"}},
    {"PointingDeviceSensor", {"CylinderSensor", "PlaneSensor", "SphereSensor", "TouchSensor"}},
    {"KeyDeviceSensor", {"KeySensor", "StringSensor"}},
    {"EnvironmentalSensor", {"ProximitySensor", "TransformSensor", "VisibilitySensor"}},
    {"Navigation", {"Billboard", "Collision", "LOD", "NavigationInfo", "OrthoViewpoint", "Viewpoint",
                    "ViewpointGroup"}},
    {"EnvironmentalEffects", {"Background", "Fog", "FogCoordinate", "LocalFog", "TextureBackground"}},
    {"Scripting", {"Script"}},
    {"EventUtilities", {"BooleanFilter", "BooleanSequencer", "BooleanToggle", "BooleanTrigger",
                        "IntegerSequencer", "IntegerTrigger", "TimeTrigger"}},
    {"Shaders", {"ComposedShader", "FloatVertexAttribute", "Matrix3VertexAttribute", "Matrix4VertexAttribute",
                 "PackagedShader", "ProgramShader", "ShaderPart", "ShaderProgram"}},
    {"CADGeometry (quad sets)", {"IndexedQuadSet", "QuadSet"}},
    {"Castle extensions", {"BlendMode", "ColorSetInterpolator", "InlineLoadControl", "KambiAppearance",
                           "KambiInline", "Teapot"}},
};

TEST(NodeRegistryMeta, DeclaresEveryNodeOfTheSupportedComponents) {
    const NodeRegistry& r = NodeRegistry::standard();
    std::size_t count = 0;
    for (const Component& c : kComponents) {
        SCOPED_TRACE(c.name);
        for (const char* name : c.nodes) {
            const NodeType* t = r.find(name);
            ASSERT_NE(t, nullptr) << name;
            EXPECT_FALSE(t->isAbstract()) << name;
            ++count;
        }
    }
    EXPECT_EQ(count, r.concreteNames().size()) << "a concrete type is missing from kComponents";
}

// Spot checks of X3D 4.0 defaults and access types that are easy to get wrong.
TEST(NodeRegistryMeta, SpotChecksAgainstTheStandard) {
    const NodeRegistry& r = NodeRegistry::standard();
    const auto field = [&](const char* type, const char* name) -> const FieldSpec& {
        const NodeType* t = r.find(type);
        BUMPVIEW_ASSERT(t != nullptr && t->findField(name) != nullptr, "test: field must exist");
        return *t->findField(name);
    };
    EXPECT_EQ(std::get<SFTime>(field("TimeSensor", "cycleInterval").defaultValue).seconds, 1.0);
    EXPECT_EQ(field("TimeSensor", "fraction_changed").access, AccessType::OutputOnly);
    EXPECT_EQ(field("ScalarInterpolator", "set_fraction").access, AccessType::InputOnly);
    EXPECT_EQ(field("ColorSetInterpolator", "value_changed").type, FieldType::MFColor);
    EXPECT_EQ(std::get<MFString>(field("FontStyle", "family").defaultValue), MFString{"SERIF"});
    EXPECT_EQ(std::get<SFFloat>(field("CylinderSensor", "diskAngle").defaultValue), 0.26179167f);
    EXPECT_EQ(std::get<SFRotation>(field("SphereSensor", "offset").defaultValue).axis, SFVec3f(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(std::get<SFVec3f>(field("Teapot", "size").defaultValue), SFVec3f(3.0f));
    EXPECT_EQ(std::get<SFString>(field("BlendMode", "destFactor").defaultValue), "one_minus_src_alpha");
    EXPECT_EQ(std::get<SFInt32>(field("IntegerTrigger", "integerKey").defaultValue), -1);
    EXPECT_EQ(std::get<MFInt32>(field("PixelTexture3D", "image").defaultValue), (MFInt32{0, 0, 0, 0}));
    EXPECT_EQ(*fieldIf<SFMatrix4f>(field("TextureTransformMatrix3D", "matrix").defaultValue), SFMatrix4f(1.0f));
    EXPECT_FALSE(std::get<SFBool>(field("ImageTexture3D", "repeatS").defaultValue));
    EXPECT_EQ(field("Script", "directOutput").access, AccessType::InitializeOnly);
    EXPECT_TRUE(r.find("TimeSensor")->isA("X3DSensorNode"));
    EXPECT_TRUE(r.find("MovieTexture")->isA("X3DTimeDependentNode"));
    EXPECT_TRUE(r.find("KambiInline")->isA("X3DUrlObject"));
    EXPECT_TRUE(r.find("QuadSet")->isA("X3DComposedGeometryNode"));
    EXPECT_NE(r.find("QuadSet")->findField("tangent"), nullptr);
    EXPECT_TRUE(r.find("ComposedShader")->fitsInto(field("Appearance", "shaders").allowedTypes));
    EXPECT_TRUE(r.find("BlendMode")->fitsInto(field("KambiAppearance", "blendMode").allowedTypes));
    EXPECT_FALSE(r.find("Box")->fitsInto(field("Appearance", "normalMap").allowedTypes));
    EXPECT_TRUE(r.find("PixelTexture")->fitsInto(field("Appearance", "normalMap").allowedTypes));
    EXPECT_FALSE(r.find("ImageTexture3D")->fitsInto(field("Appearance", "normalMap").allowedTypes));
}

}  // namespace
}  // namespace bumpview::nodes
