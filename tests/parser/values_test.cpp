// The lexer and the field-value parser shared by both encodings, and what the builder makes of them.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "parser/lexer.h"
#include "parser/value_parser.h"
#include "parser/writer.h"
#include "tests/parser/parser_test_util.h"

namespace bumpview::parser::test {
namespace {

using nodes::FieldType;
using nodes::FieldValue;

// Parses `text` as one value of `type`; the diagnostics land in `sink`.
bool parseValue(std::string_view text, FieldType type, FieldValue& out, core::DiagnosticList& sink,
                ValueSyntax syntax = ValueSyntax::Classic) {
    Lexer lexer{text, 1};
    if (syntax == ValueSyntax::Xml) lexer.setCommentsAllowed(false);
    ValueParser parser{lexer, sink, syntax};
    return parser.parse(type, "f", out);
}

template <class T>
T valueOf(std::string_view text, FieldType type, ValueSyntax syntax = ValueSyntax::Classic) {
    core::DiagnosticList sink;
    FieldValue out;
    EXPECT_TRUE(parseValue(text, type, out, sink, syntax)) << text;
    EXPECT_TRUE(sink.all().empty()) << (sink.all().empty() ? "" : sink.all()[0].message);
    const T* value = nodes::fieldIf<T>(out);
    EXPECT_NE(value, nullptr) << text;
    return value != nullptr ? *value : T{};
}

TEST(Lexer, SkipsCommasCommentsAndWhitespace) {
    Lexer lexer{" ,\t# comment\n, Shape", 1};
    EXPECT_EQ(lexer.identifier(), "Shape");
    EXPECT_TRUE(lexer.atEnd());
}

TEST(Lexer, IdentifiersStopAtDotsAndBrackets) {
    Lexer lexer{"Node_1.field-x+{", 1, 100};
    EXPECT_EQ(lexer.identifier(), "Node_1");
    EXPECT_TRUE(lexer.consume('.'));
    EXPECT_EQ(lexer.identifier(), "field-x+");
    EXPECT_EQ(lexer.loc().offset, 115u);
    EXPECT_TRUE(lexer.consume('{'));
    EXPECT_EQ(lexer.identifier(), "");
}

TEST(Lexer, IdentifiersCannotStartWithDigitsOrSigns) {
    Lexer lexer{"1abc", 1};
    EXPECT_EQ(lexer.identifier(), "");
    Lexer signed_{"-abc", 1};
    EXPECT_EQ(signed_.identifier(), "");
}

TEST(Lexer, StringsUnescapeQuotesAndBackslashes) {
    core::DiagnosticList sink;
    Lexer lexer{R"("a \"b\" \\ c # not a comment")", 1};
    std::string out;
    ASSERT_TRUE(lexer.quotedString(out, sink));
    EXPECT_EQ(out, R"(a "b" \ c # not a comment)");
}

TEST(ValueParser, Numbers) {
    EXPECT_EQ(valueOf<float>("+1.5e2", FieldType::SFFloat), 150.0f);
    EXPECT_EQ(valueOf<float>(".5", FieldType::SFFloat), 0.5f);
    EXPECT_EQ(valueOf<float>("1e-50", FieldType::SFFloat), 0.0f);
    EXPECT_EQ(valueOf<double>("1e300", FieldType::SFDouble), 1e300);
    EXPECT_EQ(valueOf<std::int32_t>("-2147483648", FieldType::SFInt32), INT32_MIN);
    EXPECT_EQ(valueOf<std::int32_t>("0xFF", FieldType::SFInt32), 255);
    EXPECT_EQ(valueOf<std::int32_t>("0xFFFFFFFF", FieldType::SFInt32), -1);
    EXPECT_EQ(valueOf<nodes::SFTime>("12.25", FieldType::SFTime).seconds, 12.25);
}

TEST(ValueParser, BooleansDependOnTheEncoding) {
    EXPECT_TRUE(valueOf<bool>("TRUE", FieldType::SFBool));
    EXPECT_FALSE(valueOf<bool>("false", FieldType::SFBool, ValueSyntax::Xml));
    core::DiagnosticList sink;
    FieldValue out;
    EXPECT_FALSE(parseValue("true", FieldType::SFBool, out, sink));
    EXPECT_EQ(sink.all().at(0).message, "expected TRUE or FALSE for field 'f' (SFBool), found 'true'");
}

TEST(ValueParser, MultiValuesWithAndWithoutBrackets) {
    EXPECT_EQ(valueOf<nodes::MFInt32>("[ 1, 2 3 -1 ]", FieldType::MFInt32), (nodes::MFInt32{1, 2, 3, -1}));
    EXPECT_EQ(valueOf<nodes::MFInt32>("7", FieldType::MFInt32), (nodes::MFInt32{7}));
    EXPECT_EQ(valueOf<nodes::MFInt32>("[]", FieldType::MFInt32), nodes::MFInt32{});
    EXPECT_EQ(valueOf<nodes::MFString>("\"a\"", FieldType::MFString), (nodes::MFString{"a"}));
    EXPECT_EQ(valueOf<nodes::MFVec3f>("[ 1 2 3, 4 5 6 ]", FieldType::MFVec3f),
              (nodes::MFVec3f{{1, 2, 3}, {4, 5, 6}}));
    EXPECT_EQ(valueOf<nodes::MFVec3f>("1 2 3 4 5 6", FieldType::MFVec3f, ValueSyntax::Xml),
              (nodes::MFVec3f{{1, 2, 3}, {4, 5, 6}}));
}

TEST(ValueParser, LargeArraysKeepEveryValue) {
    std::string text = "[";
    for (int i = 0; i < 10000; ++i) text += std::to_string(i) + (i % 3 == 2 ? ",\n" : " ");
    text += "]";
    const auto values = valueOf<nodes::MFInt32>(text, FieldType::MFInt32);
    ASSERT_EQ(values.size(), 10000u);
    for (int i = 0; i < 10000; ++i) ASSERT_EQ(values[static_cast<std::size_t>(i)], i);
}

TEST(ValueParser, RandomIntegersOfEveryLengthKeepTheirValues) {
    // 1 to 12 digits (the longest are out of range, and the whole value is refused); every value
    // that fits must come back exactly.
    std::mt19937_64 random{7};
    std::uniform_int_distribution<int> length{1, 12}, digit{0, 9}, sign{0, 2};
    for (int round = 0; round < 2000; ++round) {
        std::string text = "[";
        nodes::MFInt32 expected;
        bool valid = true;
        for (int i = 0; i < 20; ++i) {
            std::string number = sign(random) == 0 ? "-" : "";
            const int digits = length(random);
            number += static_cast<char>('1' + digit(random) % 9);
            for (int d = 1; d < digits; ++d) number += static_cast<char>('0' + digit(random));
            const long long value = std::stoll(number);
            valid = valid && value >= INT32_MIN && value <= INT32_MAX;
            expected.push_back(static_cast<std::int32_t>(value));
            text += number + (i % 4 == 3 ? ",\n" : " ");
        }
        text += "]";
        SCOPED_TRACE(text);
        core::DiagnosticList sink;
        FieldValue out;
        ASSERT_EQ(parseValue(text, FieldType::MFInt32, out, sink), valid);
        if (valid) {
            ASSERT_EQ(*nodes::fieldIf<nodes::MFInt32>(out), expected);
        }
    }
}

TEST(ValueParser, ArraysMixTheFastAndTheGeneralForms) {
    // Elements the fast path reads straight from the text sit beside ones it hands to the general
    // reader (a comment between components, hexadecimal, a leading zero, 20 significant digits).
    EXPECT_EQ(valueOf<nodes::MFInt32>("[ 1 0x10, 007 # seven\n -2147483648 2 ]", FieldType::MFInt32),
              (nodes::MFInt32{1, 16, 7, INT32_MIN, 2}));
    EXPECT_EQ(valueOf<nodes::MFVec3f>("[ 1 2 # between\n 3, +4 5e1 6, 0.50000000000000000001 -0 .25 ]",
                                      FieldType::MFVec3f),
              (nodes::MFVec3f{{1, 2, 3}, {4, 50, 6}, {0.5f, 0, 0.25f}}));
    EXPECT_EQ(valueOf<nodes::MFRotation>("[ 0 1 0 1.5, 1 0 0 # x\n -1 ]", FieldType::MFRotation),
              (nodes::MFRotation{{{0, 1, 0}, 1.5f}, {{1, 0, 0}, -1.0f}}));
    core::DiagnosticList sink;
    FieldValue out;
    EXPECT_FALSE(parseValue("[ 1 2 3, 4 5x 6 ]", FieldType::MFVec3f, out, sink));
    ASSERT_EQ(sink.all().size(), 1u);
    EXPECT_EQ(sink.all()[0].message, "expected a number for field 'f' (MFVec3f), found '5x'");
}

TEST(ValueParser, XmlStringForms) {
    EXPECT_EQ(valueOf<nodes::MFString>(R"("a.png" "b \"c\".png")", FieldType::MFString, ValueSyntax::Xml),
              (nodes::MFString{"a.png", "b \"c\".png"}));
    EXPECT_EQ(valueOf<nodes::MFString>("textures/a b.png", FieldType::MFString, ValueSyntax::Xml),
              (nodes::MFString{"textures/a b.png"}));
    EXPECT_EQ(valueOf<std::string>("Hello # world", FieldType::SFString, ValueSyntax::Xml), "Hello # world");
}

TEST(ValueParser, Image) {
    const auto image = valueOf<nodes::Image>("2 1 4 0xFF0000FF 255", FieldType::SFImage);
    EXPECT_EQ(image.width, 2);
    EXPECT_EQ(image.height, 1);
    EXPECT_EQ(image.components, 4);
    EXPECT_EQ(image.pixels, (std::vector<std::uint32_t>{0xFF0000FFu, 255u}));
}

TEST(ValueParser, RotationColorAndMatrices) {
    const auto rotation = valueOf<nodes::Rotation>("0 1 0 3.14", FieldType::SFRotation);
    EXPECT_EQ(rotation.axis, glm::vec3(0, 1, 0));
    EXPECT_EQ(rotation.angle, 3.14f);
    EXPECT_EQ(valueOf<nodes::SFColor>("1 0.5 0", FieldType::SFColor).rgb, glm::vec3(1, 0.5f, 0));
    // Written row by row; glm indexes [column][row].
    const auto m = valueOf<glm::mat3>("1 2 3 4 5 6 7 8 9", FieldType::SFMatrix3f);
    EXPECT_EQ(m[0][1], 4.0f);
    EXPECT_EQ(m[1][0], 2.0f);
    EXPECT_EQ(valueOf<glm::dmat4>("1 0 0 5 0 1 0 6 0 0 1 7 0 0 0 1", FieldType::SFMatrix4d)[3],
              glm::dvec4(5, 6, 7, 1));
}

TEST(ClassicParser, ReadsTheHeaderStatements) {
    const auto loaded = loadText(
        "#X3D V4.0 utf8\nPROFILE Immersive\nCOMPONENT Shaders:1\nCOMPONENT Texturing : 2\n"
        "META \"author\" \"me\"\nUNIT length km 1000\n");
    EXPECT_EQ(loaded->text(), "");
    const nodes::SceneHeader& header = loaded->scene->header();
    EXPECT_EQ(header.encoding, nodes::Encoding::X3dClassic);
    EXPECT_EQ(header.version, "4.0");
    EXPECT_EQ(header.profile, "Immersive");
    ASSERT_EQ(header.components.size(), 2u);
    EXPECT_EQ(header.components[0], (std::pair<std::string, std::int32_t>{"Shaders", 1}));
    EXPECT_EQ(header.components[1], (std::pair<std::string, std::int32_t>{"Texturing", 2}));
    EXPECT_EQ(header.meta.at(0), (std::pair<std::string, std::string>{"author", "me"}));
    EXPECT_EQ(header.units.at(0).conversionFactor, 1000.0);
}

TEST(ClassicParser, DefUseSharesTheNode) {
    const auto loaded = loadText("#VRML V2.0 utf8\nDEF A Shape { }\nTransform { children [ USE A USE A ] }");
    EXPECT_EQ(loaded->text(), "");
    const nodes::Node* a = loaded->scene->findDef("A");
    ASSERT_NE(a, nullptr);
    const auto& children = loaded->scene->roots()[1]->get<nodes::MFNode>("children");
    EXPECT_EQ(children, (nodes::MFNode{const_cast<nodes::Node*>(a), const_cast<nodes::Node*>(a)}));
}

TEST(ClassicParser, Vrml2SpellingsAndRoutes) {
    const auto loaded = loadText(
        "#VRML V2.0 utf8\nPROTO P [ exposedField SFFloat r 2 eventIn SFBool go field MFString s [] ] "
        "{ Sphere { radius IS r } }\nDEF X P { r 3 }\nDEF T TimeSensor { }\nROUTE T.isActive TO X.go\n");
    EXPECT_EQ(loaded->text(), "");
    ASSERT_EQ(loaded->scene->routes().size(), 1u);
    EXPECT_EQ(loaded->scene->routes()[0].toField, "go");
    const nodes::Node& instance = *loaded->scene->findDef("X");
    EXPECT_EQ(instance.type().findField("r")->access, nodes::AccessType::InputOutput);
    EXPECT_EQ(instance.type().findField("go")->access, nodes::AccessType::InputOnly);
    ASSERT_EQ(instance.expansion().size(), 1u);
    EXPECT_EQ(instance.expansion()[0]->get<float>("radius"), 3.0f);
}

TEST(ClassicParser, RoutesInAProtoBodyAreKeptWithTheProtoAndWrittenBack) {
    constexpr std::string_view kText =
        "#X3D V3.2 utf8\nPROFILE Immersive\n"
        "PROTO Blink [ ] { DEF T TimeSensor { loop TRUE } DEF M Material { }\n"
        "  DEF C ColorInterpolator { key [ 0 1 ] keyValue [ 1 0 0, 0 0 1 ] }\n"
        "  ROUTE T.fraction_changed TO C.set_fraction\n  ROUTE C.value_changed TO M.set_diffuseColor }\n"
        "Blink { }\n";
    const auto loaded = loadText(kText);
    EXPECT_EQ(loaded->text(), "");
    EXPECT_TRUE(loaded->scene->routes().empty());  // the body's routes are not the scene's
    ASSERT_EQ(loaded->scene->protos().size(), 1u);
    const nodes::ProtoDeclaration& proto = *loaded->scene->protos()[0];
    ASSERT_EQ(proto.routes.size(), 2u);
    EXPECT_EQ(proto.routes[0].fromNode, proto.body[0]);
    EXPECT_EQ(proto.routes[0].toField, "set_fraction");
    EXPECT_EQ(proto.routes[1].toNode, proto.body[1]);
    EXPECT_EQ(proto.routes[1].fromField, "value_changed");
    const std::string classic = writeClassic(*loaded->scene, nodes::Encoding::X3dClassic);
    EXPECT_NE(classic.find("  ROUTE T.fraction_changed TO C.set_fraction\n  ROUTE C.value_changed TO "
                           "M.set_diffuseColor\n}\n"),
              std::string::npos)
        << classic;
    // Through XML and back: the routes stay inside the ProtoBody.
    const auto again = loadText(writeXml(*loaded->scene));
    EXPECT_EQ(again->text(), "");
    ASSERT_EQ(again->scene->protos().size(), 1u);
    EXPECT_EQ(again->scene->protos()[0]->routes.size(), 2u);
    EXPECT_TRUE(again->scene->routes().empty());
}

TEST(ClassicParser, ARouteInAProtoBodyToAnOuterNodeIsAnError) {
    const auto loaded = loadText(
        "#X3D V3.2 utf8\nPROFILE Immersive\nDEF Outer Material { }\n"
        "PROTO P [ ] { DEF T TimeSensor { } ROUTE T.isActive TO Outer.set_transparency }\n");
    EXPECT_EQ(loaded->text(), "<in>:4:36: error: ROUTE to undefined node 'Outer'");
}

TEST(ClassicParser, NestedProtosExpandWithTheirOwnArguments) {
    const auto loaded = loadText(
        "#VRML V2.0 utf8\n"
        "PROTO Outer [ field SFFloat size 1 ] {\n"
        "  PROTO Inner [ field SFFloat r 1 ] { Shape { geometry Sphere { radius IS r } } }\n"
        "  Group { children [ Inner { r IS size } Inner { r 5 } ] }\n"
        "}\n"
        "Outer { size 7 } Outer { }\n");
    EXPECT_EQ(loaded->text(), "");
    ASSERT_EQ(loaded->scene->roots().size(), 2u);
    const auto radii = [](const nodes::Node& outer) {
        std::vector<float> r;
        for (const nodes::Node* inner : outer.effective()->get<nodes::MFNode>("children"))
            r.push_back(inner->effective()->get<nodes::SFNode>("geometry")->get<float>("radius"));
        return r;
    };
    EXPECT_EQ(radii(*loaded->scene->roots()[0]), (std::vector<float>{7, 5}));
    EXPECT_EQ(radii(*loaded->scene->roots()[1]), (std::vector<float>{1, 5}));
}

TEST(ClassicParser, ImportAndExportAreKept) {
    const auto loaded = loadText("#X3D V3.3 utf8\nDEF I Inline { }\nIMPORT I.Light AS L\nDEF G Group { }\nEXPORT G AS Gr\n");
    EXPECT_EQ(loaded->text(), "");
    ASSERT_EQ(loaded->scene->imports().size(), 1u);
    EXPECT_EQ(loaded->scene->imports()[0].exportedName, "Light");
    EXPECT_EQ(loaded->scene->imports()[0].asName, "L");
    ASSERT_EQ(loaded->scene->exports().size(), 1u);
    EXPECT_EQ(loaded->scene->exports()[0].asName, "Gr");
}

TEST(XmlReader, ChildrenGoToTheirContainerFields) {
    const auto loaded = loadText(
        "<X3D version='3.3' profile='Immersive'><head><component name='Shaders' level='1'/></head><Scene>"
        "<Shape><Appearance DEF='A'><ImageTexture containerField='normalMap' url='\"n.png\"'/></Appearance>"
        "<Box/></Shape><Shape><Appearance USE='A'/></Shape></Scene></X3D>");
    EXPECT_EQ(loaded->text(), "");
    EXPECT_EQ(loaded->scene->header().encoding, nodes::Encoding::X3dXml);
    EXPECT_EQ(loaded->scene->header().profile, "Immersive");
    EXPECT_EQ(loaded->scene->header().components.at(0).first, "Shaders");
    const nodes::Node& shape = *loaded->scene->roots()[0];
    const nodes::Node* appearance = shape.get<nodes::SFNode>("appearance");
    ASSERT_NE(appearance, nullptr);
    const nodes::Node* normalMap = appearance->get<nodes::SFNode>("normalMap");
    ASSERT_NE(normalMap, nullptr);
    EXPECT_EQ(normalMap->get<nodes::MFString>("url"), (nodes::MFString{"n.png"}));
    EXPECT_EQ(shape.get<nodes::SFNode>("geometry")->type().name(), "Box");
    EXPECT_EQ(loaded->scene->roots()[1]->get<nodes::SFNode>("appearance"), appearance);
}

TEST(XmlReader, EntitiesInAttributesAreDecoded) {
    const auto loaded = loadText("<X3D><Scene><ImageTexture url='&quot;a&amp;b.png&quot;'/></Scene></X3D>");
    EXPECT_EQ(loaded->text(), "");
    EXPECT_EQ(loaded->scene->roots()[0]->get<nodes::MFString>("url"), (nodes::MFString{"a&b.png"}));
}

}  // namespace
}  // namespace bumpview::parser::test
