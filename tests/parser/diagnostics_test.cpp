// Bad input, each with the exact diagnostics it must produce (STYLE.md: tested by exact text).
#include <gtest/gtest.h>

#include "tests/parser/parser_test_util.h"

namespace bumpview::parser::test {
namespace {

struct BadInput {
    const char* name;
    const char* text;
    const char* expected;  ///< Every diagnostic, one per line.
};

constexpr BadInput kClassic[] = {
    {"unterminated string", "#VRML V2.0 utf8\nWorldInfo { title \"abc",
     "<in>:2:19: error: unterminated string literal\n"
     "<in>:2:23: error: expected '}' to close node 'WorldInfo', found end of file\n"
     "<in>:2:1: note: 'WorldInfo' starts here"},
    {"misspelled field", "#VRML V2.0 utf8\nSphere { raduis 1 }",
     "<in>:2:10: warning: field 'raduis' does not exist in node 'Sphere'; did you mean 'radius'?"},
    {"unknown node", "#VRML V2.0 utf8\nShape { geometry Sphre { radius 2 } }",
     "<in>:2:18: warning: unknown node type 'Sphre'; did you mean 'Sphere'?"},
    {"bad value", "#VRML V2.0 utf8\nSphere { radius \"big\" }",
     "<in>:2:17: error: expected a number for field 'radius' (SFFloat), found '\"big\"'"},
    {"USE before DEF", "#VRML V2.0 utf8\nTransform { children USE Ball }\nDEF Ball Shape { }",
     "<in>:2:26: error: USE of undefined node 'Ball'"},
    {"USE inside its own DEF", "#VRML V2.0 utf8\nDEF G Group { children USE G }",
     "<in>:2:28: error: node 'G' is USEd inside its own definition\n<in>:2:7: note: 'G' is defined here"},
    {"wrong node type in SFNode field", "#VRML V2.0 utf8\nShape { appearance Box { } }",
     "<in>:2:20: warning: node 'Box' cannot be used in field 'appearance' of 'Shape' (expected "
     "X3DAppearanceNode); dropped"},
    {"unclosed brace", "#VRML V2.0 utf8\nGroup { children [ Shape { } ]\n",
     "<in>:3:1: error: expected '}' to close node 'Group', found end of file\n<in>:2:1: note: 'Group' starts here"},
    {"unclosed bracket", "#VRML V2.0 utf8\nGroup { children [ Shape { } }",
     "<in>:2:30: error: expected ']' to close field 'children', found '}'"},
    {"extra closing brace", "#VRML V2.0 utf8\nGroup { }\n}",
     "<in>:3:1: error: expected a node or a statement, found '}'"},
    {"unclosed MF value", "#VRML V2.0 utf8\nCoordinate { point [ 1 2 3 }",
     "<in>:2:28: error: expected ']' for field 'point' (MFVec3f), found '}'"},
    {"short MF element", "#VRML V2.0 utf8\nCoordinate { point [ 1 2 3, 4 5 ] }",
     "<in>:2:33: error: expected a number for field 'point' (MFVec3f), found ']'"},
    {"NaN", "#VRML V2.0 utf8\nSphere { radius NaN }",
     "<in>:2:17: error: non-finite number 'NaN' in field 'radius' (SFFloat)"},
    {"Inf", "#VRML V2.0 utf8\nTransform { translation 1 -inf 0 }",
     "<in>:2:27: error: non-finite number '-inf' in field 'translation' (SFVec3f)"},
    {"float overflow", "#VRML V2.0 utf8\nSphere { radius 1e39 }",
     "<in>:2:17: error: number '1e39' is out of range for field 'radius' (SFFloat)"},
    {"int out of range", "#VRML V2.0 utf8\nSwitch { whichChoice 3000000000 }",
     "<in>:2:22: error: integer '3000000000' is out of range for field 'whichChoice' (SFInt32)"},
    {"hex int out of range", "#VRML V2.0 utf8\nSwitch { whichChoice 0x100000000 }",
     "<in>:2:22: error: integer '0x100000000' is out of range for field 'whichChoice' (SFInt32)"},
    {"bad boolean", "#VRML V2.0 utf8\nBox { solid yes }",
     "<in>:2:13: error: expected TRUE or FALSE for field 'solid' (SFBool), found 'yes'\n"
     "<in>:2:13: warning: field 'yes' does not exist in node 'Box'"},
    {"bad SFImage header", "#VRML V2.0 utf8\nPixelTexture { image 2 2 7 0 0 0 0 }",
     "<in>:2:22: error: invalid SFImage header 2 2 7 for field 'image': expected width >= 0, height >= 0 and "
     "0..4 components"},
    {"huge SFImage", "#VRML V2.0 utf8\nPixelTexture { image 100000 100000 3 }",
     "<in>:2:22: error: SFImage of 100000x100000 pixels in field 'image' exceeds the limit of 268435456 pixels"},
    {"IS outside PROTO", "#VRML V2.0 utf8\nSphere { radius IS r }",
     "<in>:2:20: error: 'IS' is only allowed inside a PROTO body"},
    {"IS to unknown PROTO field", "#VRML V2.0 utf8\nPROTO P [ field SFFloat size 1 ] { Sphere { radius IS sise } }",
     "<in>:2:55: error: PROTO 'P' has no field 'sise'; did you mean 'size'?"},
    {"IS type mismatch", "#VRML V2.0 utf8\nPROTO P [ field SFVec3f size 1 1 1 ] { Sphere { radius IS size } }",
     "<in>:2:59: error: cannot connect field 'radius' (SFFloat) to PROTO field 'size' (SFVec3f)"},
    {"ROUTE to undefined node", "#VRML V2.0 utf8\nDEF T TimeSensor { }\nROUTE T.fraction_changed TO X.set_fraction",
     "<in>:3:1: error: ROUTE to undefined node 'X'"},
    {"ROUTE to unknown field", "#VRML V2.0 utf8\nDEF T Transform { }\nROUTE T.rotation_changed TO T.set_rotatoin",
     "<in>:3:1: warning: ROUTE refers to field 'set_rotatoin' which does not exist in node 'Transform'; did you "
     "mean 'set_rotation'?; route dropped"},
    {"no header", "Shape { }",
     "<in>:1:1: error: unrecognized file format: expected '#VRML V2.0 utf8', '#X3D V3.x utf8' or an X3D XML "
     "document"},
    {"VRML 1.0", "#VRML V1.0 ascii\nSeparator { }", "<in>:1:1: error: VRML 1.0 is not supported"},
    {"network EXTERNPROTO", "#X3D V3.2 utf8\nEXTERNPROTO Foo [ ] [ \"http://example.com/p.x3dv#Foo\" ]",
     "<in>:2:21: warning: network URLs are not supported: 'http://example.com/p.x3dv#Foo'\n"
     "<in>:2:1: warning: EXTERNPROTO 'Foo' could not be resolved from any of its URLs; its instances stay empty"},
    {"unresolved EXTERNPROTO of a built-in type",
     "#VRML V2.0 utf8\nEXTERNPROTO KambiAppearance [ exposedField SFNode normalMap ] [ \"urn:x:KambiAppearance\" ]\n"
     "Shape { appearance KambiAppearance { normalMap ImageTexture { } heightMapScale 0.1 } }",
     "<in>:2:1: warning: EXTERNPROTO 'KambiAppearance' could not be resolved from any of its URLs; using the "
     "built-in node 'KambiAppearance'\n"
     "<in>:3:65: warning: field 'heightMapScale' does not exist in EXTERNPROTO 'KambiAppearance'"},
    {"EXTERNPROTO of a built-in type with a network fallback URL",
     "#VRML V2.0 utf8\nEXTERNPROTO KambiAppearance [ exposedField SFNode normalMap ]\n"
     "[ \"urn:x:KambiAppearance\" \"http://example.com/fallback_prototypes.wrl#KambiAppearance\" ]",
     "<in>:2:1: warning: EXTERNPROTO 'KambiAppearance' could not be resolved from any of its URLs; using the "
     "built-in node 'KambiAppearance'"},
    {"unresolved EXTERNPROTO whose interface the built-in type lacks",
     "#VRML V2.0 utf8\nEXTERNPROTO Sphere [ exposedField SFVec3f radius field SFBool round ] [ \"urn:x:Sphere\" ]\n"
     "Sphere { radius 1 2 3 }",
     "<in>:2:1: warning: EXTERNPROTO 'Sphere' could not be resolved from any of its URLs; using the built-in node "
     "'Sphere'\n"
     "<in>:2:1: warning: EXTERNPROTO 'Sphere' field 'radius' (SFVec3f) does not match the built-in node, which has "
     "SFFloat; instances ignore it\n"
     "<in>:2:1: warning: EXTERNPROTO 'Sphere' field 'round' (SFBool) does not match the built-in node, which has no "
     "such field; instances ignore it\n"
     "<in>:3:10: warning: field 'radius' of EXTERNPROTO 'Sphere' does not match the built-in node; ignored"},
};

constexpr BadInput kXml[] = {
    {"misspelled attribute", "<X3D><Scene>\n<Sphere raduis='1'/></Scene></X3D>",
     "<in>:2:9: warning: field 'raduis' does not exist in node 'Sphere'; did you mean 'radius'?"},
    {"unknown element", "<X3D><Scene>\n<Shape><Sphre/></Shape></Scene></X3D>",
     "<in>:2:9: warning: unknown node type 'Sphre'; did you mean 'Sphere'?"},
    {"bad value points into the attribute", "<X3D><Scene>\n<Sphere radius='big'/></Scene></X3D>",
     "<in>:2:17: error: expected a number for field 'radius' (SFFloat), found 'big'"},
    {"NaN in MF attribute", "<X3D><Scene>\n<Coordinate point='1 2 3 4 nan 6'/></Scene></X3D>",
     "<in>:2:28: error: non-finite number 'nan' in field 'point' (MFVec3f)"},
    {"trailing junk", "<X3D><Scene>\n<Sphere radius='1 2'/></Scene></X3D>",
     "<in>:2:19: error: unexpected '2' after the value of field 'radius' (SFFloat)"},
    {"USE before DEF", "<X3D><Scene>\n<Transform><Shape USE='S'/></Transform></Scene></X3D>",
     "<in>:2:13: error: USE of undefined node 'S'"},
    {"wrong containerField type", "<X3D><Scene>\n<Shape><Box containerField='appearance'/></Shape></Scene></X3D>",
     "<in>:2:9: warning: node 'Box' cannot be used in field 'appearance' of 'Shape' (expected X3DAppearanceNode); "
     "dropped"},
    {"unclosed element", "<X3D><Scene>\n<Group>", "<in>:2:7: error: XML error: Start-end tags mismatch"},
    {"unknown PROTO field in connect",
     "<X3D><Scene><ProtoDeclare name='P'><ProtoInterface><field accessType='initializeOnly' type='SFFloat' "
     "name='size' value='1'/></ProtoInterface><ProtoBody>\n<Sphere><IS><connect nodeField='radius' "
     "protoField='sise'/></IS></Sphere></ProtoBody></ProtoDeclare></Scene></X3D>",
     "<in>:2:14: error: PROTO 'P' has no field 'sise'; did you mean 'size'?"},
};

TEST(ClassicParser, ReportsBadInputWithLocation) {
    for (const BadInput& c : kClassic) {
        SCOPED_TRACE(c.name);
        EXPECT_EQ(loadText(c.text)->text(), c.expected);
    }
}

TEST(XmlReader, ReportsBadInputWithLocation) {
    for (const BadInput& c : kXml) {
        SCOPED_TRACE(c.name);
        EXPECT_EQ(loadText(c.text)->text(), c.expected);
    }
}

TEST(ClassicParser, BadValueKeepsDefault) {
    const auto loaded = loadText("#VRML V2.0 utf8\nSphere { radius \"big\" }");
    ASSERT_EQ(loaded->scene->roots().size(), 1u);
    const nodes::Node& sphere = *loaded->scene->roots()[0];
    EXPECT_EQ(sphere.get<float>("radius"), 1.0f);
    EXPECT_FALSE(sphere.isSet(static_cast<std::size_t>(sphere.type().fieldIndex("radius"))));
}

TEST(ClassicParser, WrongNodeTypeIsDropped) {
    const auto loaded = loadText("#VRML V2.0 utf8\nShape { appearance Box { } geometry Box { } }");
    const nodes::Node& shape = *loaded->scene->roots()[0];
    EXPECT_EQ(shape.get<nodes::SFNode>("appearance"), nullptr);
    ASSERT_NE(shape.get<nodes::SFNode>("geometry"), nullptr);
}

TEST(ClassicParser, UnresolvedExternProtoBindsToTheBuiltInType) {
    const auto loaded = loadText(
        "#VRML V2.0 utf8\nEXTERNPROTO KambiAppearance [ exposedField SFNode normalMap exposedField SFFloat "
        "heightMapScale ] [ \"http://example.com/fallback.wrl#KambiAppearance\" ]\n"
        "Shape { appearance KambiAppearance { normalMap ImageTexture { } heightMapScale 0.05 } }");
    const nodes::Node& shape = *loaded->scene->roots()[0];
    const nodes::Node* appearance = shape.get<nodes::SFNode>("appearance");
    ASSERT_NE(appearance, nullptr);
    EXPECT_EQ(appearance->type().name(), "KambiAppearance");
    EXPECT_EQ(appearance->proto(), nullptr);
    ASSERT_NE(appearance->get<nodes::SFNode>("normalMap"), nullptr);
    EXPECT_EQ(appearance->get<nodes::SFNode>("normalMap")->type().name(), "ImageTexture");
    EXPECT_EQ(appearance->get<float>("heightMapScale"), 0.05f);
    EXPECT_EQ(loaded->diagnostics.errorCount(), 0u);
}

TEST(ClassicParser, StopsAfterMaxErrors) {
    std::string text = "#VRML V2.0 utf8\n";
    for (int i = 0; i < 500; ++i) text += "Sphere { radius x }\n";
    auto loaded = std::make_unique<Loaded>();
    core::DiagnosticList limited{10};
    loaded->scene = loadString(text, "<in>", loaded->sources, limited);
    EXPECT_EQ(limited.errorCount(), 10u);
    EXPECT_EQ(limited.all().back().message, "too many errors (10), stopping");
}

TEST(ClassicParser, AStoppedSinkStopsTheLoad) {
    std::string text = "#VRML V2.0 utf8\n";
    for (int i = 0; i < 100; ++i) text += "Group { }\n";
    auto loaded = std::make_unique<Loaded>();
    core::DiagnosticList stopped;
    stopped.stop();
    loaded->scene = loadString(text, "<in>", loaded->sources, stopped);
    EXPECT_TRUE(loaded->scene->roots().empty());
    EXPECT_TRUE(stopped.all().empty());
    stopped.clear();
    loaded->scene = loadString(text, "<in>", loaded->sources, stopped);
    EXPECT_EQ(loaded->scene->roots().size(), 100u);
}

}  // namespace
}  // namespace bumpview::parser::test
