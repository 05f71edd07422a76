#include "nodes/node.h"
#include "nodes/node_type.h"
#include "nodes/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory_resource>
#include <string>
#include <utility>
#include <vector>

namespace bumpview::nodes {
namespace {

TEST(NodeRegistry, EveryFieldDefaultHasTheDeclaredType) {
    for (const auto& type : NodeRegistry::standard().types()) {
        for (const FieldSpec& f : type->fields()) {
            SCOPED_TRACE(type->name() + "." + f.name);
            EXPECT_EQ(fieldTypeOf(f.defaultValue), f.type);
            EXPECT_EQ(type->fieldIndex(f.name), f.index);
        }
    }
}

TEST(NodeRegistry, AllowedTypesNameDeclaredTypes) {
    const NodeRegistry& r = NodeRegistry::standard();
    for (const auto& type : r.types()) {
        for (const FieldSpec& f : type->fields()) {
            if (f.allowedTypes.empty()) continue;
            SCOPED_TRACE(type->name() + "." + f.name);
            EXPECT_TRUE(f.type == FieldType::SFNode || f.type == FieldType::MFNode);
            std::size_t start = 0;
            while (start < f.allowedTypes.size()) {
                std::size_t end = f.allowedTypes.find(' ', start);
                if (end == std::string::npos) end = f.allowedTypes.size();
                EXPECT_NE(r.find(f.allowedTypes.substr(start, end - start)), nullptr)
                    << f.allowedTypes.substr(start, end - start);
                start = end + 1;
            }
        }
    }
}

TEST(NodeRegistry, ConcreteTypesHaveAContainerField) {
    for (const auto& type : NodeRegistry::standard().types()) {
        if (type->isAbstract()) continue;
        SCOPED_TRACE(type->name());
        EXPECT_FALSE(type->containerField().empty());
    }
}

TEST(NodeRegistry, BumpMappingFieldsHaveSpecDefaults) {
    const NodeRegistry& r = NodeRegistry::standard();
    for (const char* name : {"Appearance", "KambiAppearance"}) {
        const NodeType* t = r.find(name);
        ASSERT_NE(t, nullptr) << name;
        ASSERT_NE(t->findField("normalMap"), nullptr);
        ASSERT_NE(t->findField("heightMap"), nullptr);
        EXPECT_EQ(std::get<SFFloat>(t->findField("heightMapScale")->defaultValue), 0.01f);
        EXPECT_TRUE(t->isA("X3DAppearanceNode"));
    }
    const NodeType* material = r.find("Material");
    ASSERT_NE(material, nullptr);
    EXPECT_EQ(std::get<SFFloat>(material->findField("normalScale")->defaultValue), 1.0f);
    EXPECT_EQ(material->findField("normalTexture")->type, FieldType::SFNode);
    EXPECT_EQ(material->findField("normalTextureMapping")->type, FieldType::SFString);
    EXPECT_EQ(r.find("Tangent")->findField("vector")->type, FieldType::MFVec4f);
}

TEST(NodeType, InheritsFieldsAndAbstractTypes) {
    const NodeType* t = NodeRegistry::standard().find("ImageTexture");
    ASSERT_NE(t, nullptr);
    EXPECT_TRUE(t->isA("X3DTexture2DNode"));
    EXPECT_TRUE(t->isA("X3DTextureNode"));
    EXPECT_TRUE(t->isA("X3DUrlObject"));
    EXPECT_FALSE(t->isA("X3DGeometryNode"));
    EXPECT_TRUE(t->fitsInto("X3DMaterialNode X3DTexture2DNode"));
    EXPECT_NE(t->findField("metadata"), nullptr);
    EXPECT_EQ(t->fields().front().name, "metadata");
}

TEST(Node, StartsWithDefaultsAndTracksExplicitFields) {
    Scene scene;
    Node& sphere = scene.createNode(*NodeRegistry::standard().find("Sphere"), {});
    EXPECT_EQ(sphere.get<SFFloat>("radius"), 1.0f);
    EXPECT_FALSE(sphere.isSet(static_cast<std::size_t>(sphere.type().fieldIndex("radius"))));
    sphere.set<SFFloat>("radius", 2.5f);
    EXPECT_EQ(sphere.get<SFFloat>("radius"), 2.5f);
    EXPECT_TRUE(sphere.isSet(static_cast<std::size_t>(sphere.type().fieldIndex("radius"))));
    EXPECT_EQ(sphere.find<SFInt32>("radius"), nullptr);
    EXPECT_EQ(sphere.effective(), &sphere);
}

TEST(Node, SetValueKeepsFieldsSortedWhateverTheOrder) {
    Scene scene;
    Node& material = scene.createNode(*NodeRegistry::standard().find("Material"), {});
    const auto index = [&](std::string_view name) { return static_cast<std::size_t>(material.type().fieldIndex(name)); };
    material.reserveFields(1);  // a hint only: more fields than reserved still fit
    material.setValue(index("transparency"), SFFloat{0.5f});
    material.setValue(index("diffuseColor"), SFColor{{0.1f, 0.2f, 0.3f}});
    material.setValue(index("shininess"), SFFloat{0.7f});
    material.setValue(index("transparency"), SFFloat{0.25f});
    EXPECT_EQ(material.storedFieldCount(), 3u);
    EXPECT_EQ(material.get<SFFloat>("transparency"), 0.25f);
    EXPECT_EQ(material.get<SFFloat>("shininess"), 0.7f);
    EXPECT_EQ(material.get<SFColor>("diffuseColor").rgb, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_TRUE(material.isSet(index("shininess")));
    EXPECT_FALSE(material.isSet(index("ambientIntensity")));
    EXPECT_EQ(material.get<SFFloat>("ambientIntensity"), 0.2f);
}

TEST(Node, ValuesThatOwnMemorySurviveInsertsAndGrowth) {
    Scene scene;
    Node& anchor = scene.createNode(*NodeRegistry::standard().find("Anchor"), {});
    const auto index = [&](std::string_view name) { return static_cast<std::size_t>(anchor.type().fieldIndex(name)); };
    const std::string longText(100, 'd');  // beyond the short-string buffer, so moves hand over heap blocks
    // Last field first: every later insert shifts the stored values, and the storage grows 1 -> 2 -> 4.
    anchor.setValue(index("url"), MFString{"a.wrl", longText});
    anchor.setValue(index("parameter"), MFString{longText + "p"});
    anchor.setValue(index("description"), SFString{longText + "!"});
    std::get<MFNode>(anchor.value(index("children"))).push_back(&anchor);
    EXPECT_EQ(anchor.storedFieldCount(), 4u);
    EXPECT_EQ(anchor.get<MFString>("url"), (MFString{"a.wrl", longText}));
    EXPECT_EQ(anchor.get<MFString>("parameter"), MFString{longText + "p"});
    EXPECT_EQ(anchor.get<SFString>("description"), longText + "!");
    EXPECT_EQ(anchor.get<MFNode>("children"), MFNode{&anchor});
    EXPECT_FALSE(anchor.isSet(index("children")));  // written through value(), not marked
    EXPECT_TRUE(anchor.get<SFBool>("load"));
}

TEST(Node, DefNameProtoAndExpansionDefaultToNone) {
    Scene scene;
    const NodeType& group = *NodeRegistry::standard().find("Group");
    Node& plain = scene.createNode(group, {});
    plain.setDefName("");
    plain.setProto(nullptr);
    EXPECT_EQ(plain.defName(), "");
    EXPECT_EQ(plain.proto(), nullptr);
    EXPECT_TRUE(std::as_const(plain).expansion().empty());
    EXPECT_EQ(plain.effective(), &plain);

    Node& named = scene.createNode(group, {});
    Node& inner = scene.createNode(group, {});
    named.setDefName("Named");
    named.expansion().push_back(&inner);
    EXPECT_EQ(named.defName(), "Named");
    EXPECT_EQ(named.proto(), nullptr);
    EXPECT_EQ(named.effective(), &named);  // an expansion without a PROTO is an Inline's: not its effective node
    ASSERT_EQ(named.expansion().size(), 1u);
    EXPECT_EQ(named.expansion()[0], &inner);
}

TEST(Scene, FieldStorageLargerThanAChunkAndManyNodesKeepTheirValues) {
    Scene scene;
    const NodeType& material = *NodeRegistry::standard().find("Material");
    const auto shininess = static_cast<std::size_t>(material.fieldIndex("shininess"));
    Node& big = scene.createNode(material, {});
    big.reserveFields(100000);  // 5.6 MB in one allocation: bigger than any chunk the arena has yet
    big.setValue(shininess, SFFloat{0.5f});
    std::vector<Node*> nodes;
    for (int i = 0; i < 50000; ++i) {
        Node& node = scene.createNode(material, {});
        node.setValue(shininess, SFFloat{static_cast<float>(i)});
        node.setDefName("N" + std::to_string(i));
        nodes.push_back(&node);
    }
    EXPECT_EQ(scene.nodeCount(), 50001u);
    EXPECT_EQ(big.get<SFFloat>("shininess"), 0.5f);
    for (int i = 0; i < 50000; ++i) {
        ASSERT_EQ(nodes[static_cast<std::size_t>(i)]->get<SFFloat>("shininess"), static_cast<float>(i));
        ASSERT_EQ(nodes[static_cast<std::size_t>(i)]->defName(), "N" + std::to_string(i));
    }
}

TEST(Scene, ChildrenListsAndRootsLiveInTheScenesMemory) {
    Scene scene;
    const NodeType& group = *NodeRegistry::standard().find("Group");
    const auto children = static_cast<std::size_t>(group.fieldIndex("children"));
    std::pmr::memory_resource* const heap = std::pmr::get_default_resource();
    Node& parent = scene.createNode(group, {});
    scene.roots().push_back(&parent);
    EXPECT_NE(scene.roots().get_allocator().resource(), heap);
    std::vector<Node*> made;
    for (int i = 0; i < 1000; ++i) {
        Node& child = scene.createNode(group, {});
        std::get<MFNode>(parent.value(children)).push_back(&child);
        made.push_back(&child);
    }
    const auto& list = parent.get<MFNode>("children");
    EXPECT_NE(list.get_allocator().resource(), heap);
    EXPECT_TRUE(std::equal(list.begin(), list.end(), made.begin(), made.end()));
    // A list made on the heap and set whole is taken into the node's memory, elements and all.
    Node& other = scene.createNode(group, {});
    other.setValue(children, MFNode{made.begin(), made.begin() + 3});
    const auto& taken = other.get<MFNode>("children");
    EXPECT_NE(taken.get_allocator().resource(), heap);
    EXPECT_EQ(taken, (MFNode{made[0], made[1], made[2]}));
    EXPECT_TRUE(other.isSet(children));
    // The type's default stays an empty list on the heap.
    EXPECT_TRUE(std::get<MFNode>(group.fields()[children].defaultValue).empty());
}

TEST(FieldTypes, NamesRoundTrip) {
    for (int i = 0; i < kFieldTypeCount; ++i) {
        FieldType t;
        ASSERT_TRUE(fieldTypeFromName(fieldTypeName(static_cast<FieldType>(i)), t));
        EXPECT_EQ(static_cast<int>(t), i);
        EXPECT_EQ(fieldTypeOf(defaultFieldValue(t)), t);
    }
    AccessType a;
    ASSERT_TRUE(accessTypeFromName("exposedField", a));
    EXPECT_EQ(a, AccessType::InputOutput);
}

}  // namespace
}  // namespace bumpview::nodes
