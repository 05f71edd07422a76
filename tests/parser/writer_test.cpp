// Writer unit tests on scenes built in code: exact text for each canonical rule.
#include <string>

#include <gtest/gtest.h>
#include <zlib.h>

#include "nodes/node.h"
#include "nodes/node_type.h"
#include "nodes/scene.h"
#include "parser/writer.h"

namespace bumpview::parser {
namespace {

using namespace nodes;

Node& make(Scene& scene, const char* type) {
    const NodeType* t = NodeRegistry::standard().find(type);
    BUMPVIEW_ASSERT(t != nullptr, "test: unknown node type");
    return scene.createNode(*t, {});
}

// Transform { Shape { appearance DEF App Appearance { material Material {...} } geometry Box } }
// followed by a second Shape that USEs the appearance.
void buildShapes(Scene& scene) {
    Node& transform = make(scene, "Transform");
    transform.setDefName("Root");
    transform.set<SFVec3f>("translation", SFVec3f(0.1f, -2.0f, 1e-7f));
    transform.set<SFRotation>("rotation", Rotation{SFVec3f(0.0f, 1.0f, 0.0f), 1.5707964f});
    Node& shape = make(scene, "Shape");
    Node& appearance = make(scene, "Appearance");
    appearance.setDefName("App");
    Node& material = make(scene, "Material");
    material.set<SFColor>("diffuseColor", SFColor{SFVec3f(1.0f, 0.5f, 0.25f)});
    material.set<SFFloat>("transparency", 0.5f);
    appearance.set<SFNode>("material", &material);
    appearance.set<SFFloat>("heightMapScale", 0.02f);
    shape.set<SFNode>("appearance", &appearance);
    shape.set<SFNode>("geometry", &make(scene, "Box"));
    Node& second = make(scene, "Shape");
    second.set<SFNode>("appearance", &appearance);
    transform.set<MFNode>("children", MFNode{&shape, &second});
    scene.roots().push_back(&transform);
}

TEST(ClassicWriter, WritesSetFieldsInDeclarationOrderWithDefAndUse) {
    Scene scene;
    scene.header().version = "4.0";
    scene.header().profile = "Interchange";
    buildShapes(scene);
    EXPECT_EQ(writeClassic(scene, Encoding::X3dClassic),
              "#X3D V4.0 utf8\n"
              "PROFILE Interchange\n"
              "\n"
              "DEF Root Transform {\n"
              "  children [\n"
              "    Shape {\n"
              "      appearance DEF App Appearance {\n"
              "        material Material {\n"
              "          diffuseColor 1 0.5 0.25\n"
              "          transparency 0.5\n"
              "        }\n"
              "        heightMapScale 0.02\n"
              "      }\n"
              "      geometry Box {}\n"
              "    }\n"
              "    Shape {\n"
              "      appearance USE App\n"
              "    }\n"
              "  ]\n"
              "  rotation 0 1 0 1.5707964\n"
              "  translation 0.1 -2 1e-07\n"
              "}\n");
}

TEST(ClassicWriter, WritesVrml2HeaderAccessNamesAndFieldSpellings) {
    Scene scene;
    scene.header().encoding = Encoding::Vrml2;
    scene.header().version = "2.0";
    Node& sw = make(scene, "Switch");
    sw.set<SFInt32>("whichChoice", 0);
    sw.set<MFNode>("children", MFNode{&make(scene, "WorldInfo")});
    Node& collision = make(scene, "Collision");
    collision.set<SFBool>("enabled", false);
    scene.roots() = {&sw, &collision};
    EXPECT_EQ(writeClassic(scene, Encoding::Vrml2),
              "#VRML V2.0 utf8\n"
              "\n"
              "Switch {\n"
              "  choice [\n"
              "    WorldInfo {}\n"
              "  ]\n"
              "  whichChoice 0\n"
              "}\n"
              "Collision {\n"
              "  collide FALSE\n"
              "}\n");
    // A VRML 2.0 scene written as X3D gets the X3D names and an X3D header.
    const std::string x3d = writeClassic(scene, Encoding::X3dClassic);
    EXPECT_TRUE(x3d.starts_with("#X3D V3.3 utf8\nPROFILE Full\n\nSwitch {\n  children [\n")) << x3d;
    EXPECT_NE(x3d.find("\n  enabled FALSE\n"), std::string::npos) << x3d;
}

TEST(ClassicWriter, WritesMultiValuesOnePerLineAndNumbersTenPerLine) {
    Scene scene;
    Node& face = make(scene, "IndexedFaceSet");
    face.set<MFInt32>("coordIndex", MFInt32{0, 1, 2, -1, 0, 2, 3, -1});
    face.set<MFInt32>("texCoordIndex", MFInt32{7});
    face.set<MFInt32>("normalIndex", MFInt32{});
    Node& coord = make(scene, "Coordinate");
    coord.set<MFVec3f>("point", MFVec3f{{0, 0, 0}, {1, 0, 0}});
    face.set<SFNode>("coord", &coord);
    Node& info = make(scene, "WorldInfo");
    info.set<MFString>("info", MFString{"say \"hi\"", "back\\slash"});
    Node& elevation = make(scene, "ElevationGrid");
    elevation.set<MFFloat>("height", MFFloat{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
    scene.roots() = {&face, &info, &elevation};
    EXPECT_EQ(writeClassic(scene, Encoding::X3dClassic),
              "#X3D V3.3 utf8\n"
              "PROFILE Full\n"
              "\n"
              "IndexedFaceSet {\n"
              "  coord Coordinate {\n"
              "    point [\n"
              "      0 0 0\n"
              "      1 0 0\n"
              "    ]\n"
              "  }\n"
              "  coordIndex [\n"
              "    0 1 2 -1\n"
              "    0 2 3 -1\n"
              "  ]\n"
              "  normalIndex []\n"
              "  texCoordIndex [ 7 ]\n"
              "}\n"
              "WorldInfo {\n"
              "  info [\n"
              "    \"say \\\"hi\\\"\"\n"
              "    \"back\\\\slash\"\n"
              "  ]\n"
              "}\n"
              "ElevationGrid {\n"
              "  height [\n"
              "    1 2 3 4 5 6 7 8 9 10\n"
              "    11 12\n"
              "  ]\n"
              "}\n");
}

// PROTO Ball [ inputOutput SFFloat size 1, inputOnly SFBool go ] { Sphere { radius IS size } }
// with an instance and its expansion (which must not be written).
void buildProto(Scene& scene) {
    auto proto = std::make_unique<ProtoDeclaration>();
    proto->name = "Ball";
    proto->type = std::make_unique<NodeType>("Ball", nullptr, "", "children", false);
    proto->type->addField(FieldSpec{"size", FieldType::SFFloat, AccessType::InputOutput, FieldValue{SFFloat{1.0f}}, "", 0});
    proto->type->addField(FieldSpec{"go", FieldType::SFBool, AccessType::InputOnly, FieldValue{SFBool{false}}, "", 0});
    Node& sphere = make(scene, "Sphere");
    proto->body.push_back(&sphere);
    proto->links.push_back({&sphere, static_cast<std::uint16_t>(sphere.type().fieldIndex("radius")), 0});
    Node& instance = scene.createNode(*proto->type, {});
    instance.setProto(proto.get());
    instance.setDefName("B");
    instance.set<SFFloat>("size", 3.0f);
    Node& expanded = make(scene, "Sphere");
    expanded.set<SFFloat>("radius", 3.0f);
    instance.expansion().push_back(&expanded);
    Node& inlined = make(scene, "Inline");
    inlined.set<MFString>("url", MFString{"other.wrl"});
    inlined.expansion().push_back(&make(scene, "Box"));
    Node& timer = make(scene, "TimeSensor");
    timer.setDefName("T");
    scene.protos().push_back(std::move(proto));
    scene.roots() = {&instance, &inlined, &timer};
    scene.routes().push_back(Route{&timer, "isActive", &instance, "go", {}});
}

TEST(ClassicWriter, WritesProtosBeforeNodesInstancesAsInstancesAndRoutesLast) {
    Scene scene;
    buildProto(scene);
    EXPECT_EQ(writeClassic(scene, Encoding::Vrml2),
              "#VRML V2.0 utf8\n"
              "\n"
              "PROTO Ball [\n"
              "  exposedField SFFloat size 1\n"
              "  eventIn SFBool go\n"
              "] {\n"
              "  Sphere {\n"
              "    radius IS size\n"
              "  }\n"
              "}\n"
              "\n"
              "DEF B Ball {\n"
              "  size 3\n"
              "}\n"
              "Inline {\n"
              "  url [ \"other.wrl\" ]\n"
              "}\n"
              "DEF T TimeSensor {}\n"
              "ROUTE T.isActive TO B.go\n");
}

TEST(ClassicWriter, WritesExternProtoUrlsAndHeaderStatements) {
    Scene scene;
    scene.header().version = "3.2";
    scene.header().profile = "Immersive";
    scene.header().components = {{"Shaders", 1}};
    scene.header().units = {{"angle", "degree", 0.017453292519943295}};
    scene.header().meta = {{"creator", "me \"quoted\""}};
    auto proto = std::make_unique<ProtoDeclaration>();
    proto->name = "KambiAppearance";
    proto->external = true;
    proto->urls = {"urn:castle-engine.sourceforge.net:node:KambiAppearance"};
    proto->type = std::make_unique<NodeType>("KambiAppearance", nullptr, "", "children", false);
    proto->type->addField(FieldSpec{"normalMap", FieldType::SFNode, AccessType::InputOutput, FieldValue{SFNode{}}, "", 0});
    scene.protos().push_back(std::move(proto));
    EXPECT_EQ(writeClassic(scene, Encoding::X3dClassic),
              "#X3D V3.2 utf8\n"
              "PROFILE Immersive\n"
              "COMPONENT Shaders:1\n"
              "UNIT angle degree 0.017453292519943295\n"
              "META \"creator\" \"me \\\"quoted\\\"\"\n"
              "\n"
              "EXTERNPROTO KambiAppearance [\n"
              "  inputOutput SFNode normalMap\n"
              "] [ \"urn:castle-engine.sourceforge.net:node:KambiAppearance\" ]\n");
}

TEST(ClassicWriter, WritesEveryFieldTypeReadably) {
    Scene scene;
    Node& pixel = make(scene, "PixelTexture");
    pixel.set<SFImage>("image", Image{2, 1, 3, {0xFF0000u, 0x00FF00u}});
    Node& matrix = make(scene, "TextureTransformMatrix3D");
    SFMatrix4f m(1.0f);
    m[3][0] = 5.0f;  // column 3, row 0: the translation x, written as the 4th number of the first row
    matrix.set<SFMatrix4f>("matrix", m);
    Node& timer = make(scene, "TimeSensor");
    timer.set<SFTime>("cycleInterval", SFTime{0.1});
    timer.set<SFBool>("loop", true);
    Node& text = make(scene, "Text");
    text.set<MFString>("string", MFString{"one"});
    scene.roots() = {&pixel, &matrix, &timer, &text};
    EXPECT_EQ(writeClassic(scene, Encoding::X3dClassic),
              "#X3D V3.3 utf8\n"
              "PROFILE Full\n"
              "\n"
              "PixelTexture {\n"
              "  image 2 1 3 0xFF0000 0x00FF00\n"
              "}\n"
              "TextureTransformMatrix3D {\n"
              "  matrix 1 0 0 5 0 1 0 0 0 0 1 0 0 0 0 1\n"
              "}\n"
              "TimeSensor {\n"
              "  loop TRUE\n"
              "  cycleInterval 0.1\n"
              "}\n"
              "Text {\n"
              "  string [ \"one\" ]\n"
              "}\n");
}

TEST(XmlWriter, WritesAttributesChildrenAndContainerFieldOnlyWhenItDiffers) {
    Scene scene;
    scene.header().version = "3.0";
    scene.header().profile = "Interchange";
    buildShapes(scene);
    EXPECT_EQ(writeXml(scene),
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<X3D profile='Interchange' version='3.0'>\n"
              "  <Scene>\n"
              "    <Transform DEF='Root' rotation='0 1 0 1.5707964' translation='0.1 -2 1e-07'>\n"
              "      <Shape>\n"
              "        <Appearance DEF='App' heightMapScale='0.02'>\n"
              "          <Material diffuseColor='1 0.5 0.25' transparency='0.5'/>\n"
              "        </Appearance>\n"
              "        <Box/>\n"
              "      </Shape>\n"
              "      <Shape>\n"
              "        <Appearance USE='App'/>\n"
              "      </Shape>\n"
              "    </Transform>\n"
              "  </Scene>\n"
              "</X3D>\n");
}

TEST(XmlWriter, EscapesTextAndQuotesMFString) {
    Scene scene;
    Node& info = make(scene, "WorldInfo");
    info.set<SFString>("title", "a<b & 'c'\n");
    info.set<MFString>("info", MFString{"x \"y\"", "z"});
    Node& appearance = make(scene, "Appearance");
    Node& texture = make(scene, "ImageTexture");
    texture.set<MFString>("url", MFString{"n.png"});
    texture.set<SFBool>("repeatS", false);
    appearance.set<SFNode>("normalMap", &texture);
    scene.roots() = {&info, &appearance};
    EXPECT_EQ(writeXml(scene),
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<X3D profile='Full' version='3.3'>\n"
              "  <Scene>\n"
              "    <WorldInfo info='\"x \\\"y\\\"\" \"z\"' title='a&lt;b &amp; &apos;c&apos;&#10;'/>\n"
              "    <Appearance>\n"
              "      <ImageTexture containerField='normalMap' repeatS='false' url='\"n.png\"'/>\n"
              "    </Appearance>\n"
              "  </Scene>\n"
              "</X3D>\n");
}

TEST(XmlWriter, WritesProtoDeclareIsConnectAndProtoInstance) {
    Scene scene;
    buildProto(scene);
    EXPECT_EQ(writeXml(scene),
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<X3D profile='Full' version='3.3'>\n"
              "  <Scene>\n"
              "    <ProtoDeclare name='Ball'>\n"
              "      <ProtoInterface>\n"
              "        <field accessType='inputOutput' type='SFFloat' name='size' value='1'/>\n"
              "        <field accessType='inputOnly' type='SFBool' name='go'/>\n"
              "      </ProtoInterface>\n"
              "      <ProtoBody>\n"
              "        <Sphere>\n"
              "          <IS>\n"
              "            <connect nodeField='radius' protoField='size'/>\n"
              "          </IS>\n"
              "        </Sphere>\n"
              "      </ProtoBody>\n"
              "    </ProtoDeclare>\n"
              "    <ProtoInstance name='Ball' DEF='B'>\n"
              "      <fieldValue name='size' value='3'/>\n"
              "    </ProtoInstance>\n"
              "    <Inline url='\"other.wrl\"'/>\n"
              "    <TimeSensor DEF='T'/>\n"
              "    <ROUTE fromNode='T' fromField='isActive' toNode='B' toField='go'/>\n"
              "  </Scene>\n"
              "</X3D>\n");
}

TEST(Writer, PicksTheEncodingFromTheFileName) {
    struct Case {
        const char* path;
        bool ok;
        Encoding encoding;
        bool gzip;
    };
    const Case cases[] = {
        {"a.wrl", true, Encoding::Vrml2, false},       {"dir/A.WRL.GZ", true, Encoding::Vrml2, true},
        {"a.x3dv", true, Encoding::X3dClassic, false}, {"a.x3dv.gz", true, Encoding::X3dClassic, true},
        {"a.x3dvz", true, Encoding::X3dClassic, true}, {"a.x3d", true, Encoding::X3dXml, false},
        {"a.x3d.gz", true, Encoding::X3dXml, true},    {"a.x3dz", true, Encoding::X3dXml, true},
        {"a.gltf", false, Encoding::X3dXml, false},    {"a.gz", false, Encoding::X3dXml, true},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.path);
        Encoding encoding = Encoding::X3dXml;
        bool gzip = false;
        EXPECT_EQ(encodingForPath(c.path, encoding, gzip), c.ok);
        if (!c.ok) continue;
        EXPECT_EQ(encoding, c.encoding);
        EXPECT_EQ(gzip, c.gzip);
    }
}

TEST(Writer, GzipIsDeterministicAndDecompresses) {
    const std::string text = "#VRML V2.0 utf8\nShape { geometry Box {} }\n";
    const std::string packed = gzipCompress(text);
    EXPECT_EQ(packed, gzipCompress(text));
    ASSERT_GE(packed.size(), 10u);
    EXPECT_EQ(static_cast<unsigned char>(packed[0]), 0x1f);
    EXPECT_EQ(static_cast<unsigned char>(packed[1]), 0x8b);
    z_stream stream{};
    ASSERT_EQ(inflateInit2(&stream, 15 + 16), Z_OK);
    std::string unpacked(text.size() + 16, '\0');
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
    stream.avail_in = static_cast<uInt>(packed.size());
    stream.next_out = reinterpret_cast<Bytef*>(unpacked.data());
    stream.avail_out = static_cast<uInt>(unpacked.size());
    EXPECT_EQ(inflate(&stream, Z_FINISH), Z_STREAM_END);
    unpacked.resize(stream.total_out);
    inflateEnd(&stream);
    EXPECT_EQ(unpacked, text);
}

TEST(Writer, MapsTheRenamedVrml2Fields) {
    EXPECT_EQ(vrml2FieldName("Switch", "children"), "choice");
    EXPECT_EQ(vrml2FieldName("LOD", "children"), "level");
    EXPECT_EQ(vrml2FieldName("Collision", "enabled"), "collide");
    EXPECT_EQ(vrml2FieldName("Group", "children"), "children");
    EXPECT_EQ(x3dFieldNameFromVrml2("Switch", "choice"), "children");
    EXPECT_EQ(x3dFieldNameFromVrml2("LOD", "level"), "children");
    EXPECT_EQ(x3dFieldNameFromVrml2("Collision", "collide"), "enabled");
    EXPECT_EQ(x3dFieldNameFromVrml2("Transform", "choice"), "choice");
}

}  // namespace
}  // namespace bumpview::parser
