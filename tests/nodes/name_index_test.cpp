#include "nodes/name_index.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nodes/node_type.h"

namespace bumpview::nodes {
namespace {

TEST(NameIndex, FindsEveryInsertedNameAfterGrowing) {
    // Names that share their first and last 8 bytes and differ only in the length or the middle.
    std::vector<std::string> names;
    for (int i = 0; i < 500; ++i) names.push_back("prefix__" + std::string(static_cast<std::size_t>(i % 7), 'x') +
                                                  std::to_string(i) + "__suffix");
    for (int i = 0; i < 100; ++i) names.push_back(std::string(static_cast<std::size_t>(i % 8), 'a') + char('A' + i % 26));
    std::vector<std::string> unique;
    NameIndex<int> index;
    for (const std::string& name : names) {
        if (index.find(name) != nullptr) continue;
        index.insert(name, static_cast<int>(unique.size()));
        unique.push_back(name);
    }
    ASSERT_GT(unique.size(), 500u);
    for (std::size_t i = 0; i < unique.size(); ++i) {
        const int* value = index.find(unique[i]);
        ASSERT_NE(value, nullptr) << unique[i];
        EXPECT_EQ(*value, static_cast<int>(i)) << unique[i];
    }
    EXPECT_EQ(index.find("prefix____suffix"), nullptr);
    EXPECT_EQ(index.find(""), nullptr);
    EXPECT_EQ(index.find("aaaaaaaaA"), nullptr);
}

// Names up to 16 bytes are compared as their length and first and last 8 bytes: every byte
// counts, at every length, including a NUL.
TEST(NameIndex, NamesDifferingInAnyOneByteAreTold) {
    for (std::size_t length = 1; length <= 24; ++length) {
        SCOPED_TRACE(length);
        std::string base;
        for (std::size_t i = 0; i < length; ++i) base += static_cast<char>('a' + i % 26);
        NameIndex<int> index;
        index.insert(base, 1);
        ASSERT_NE(index.find(base), nullptr);
        for (std::size_t at = 0; at < length; ++at) {
            for (const char c : {'Z', '\0'}) {
                std::string other = base;
                other[at] = c;
                EXPECT_EQ(index.find(other), nullptr) << at;
            }
        }
        EXPECT_EQ(index.find(base.substr(0, length - 1)), nullptr);
        EXPECT_EQ(index.find(base + '\0'), nullptr);
    }
}

TEST(NameIndex, EmptyAndClearedFindNothing) {
    NameIndex<int> index;
    EXPECT_EQ(index.find("translation"), nullptr);
    index.insert("translation", 3);
    ASSERT_NE(index.find("translation"), nullptr);
    index.clear();
    EXPECT_EQ(index.find("translation"), nullptr);
}

TEST(NodeType, FieldsAddedOneByOneStayFoundWhileTheVectorGrows) {
    // A PROTO interface grows its field list one field at a time; short names live inside each
    // std::string and move with the vector, so the index must follow them.
    NodeType type{"P", nullptr, "", "children", false};
    for (int i = 0; i < 40; ++i) {
        FieldSpec spec;
        spec.name = "f" + std::to_string(i);
        spec.type = FieldType::SFInt32;
        spec.defaultValue = SFInt32{i};
        type.addField(std::move(spec));
        for (int j = 0; j <= i; ++j) ASSERT_EQ(type.fieldIndex("f" + std::to_string(j)), j) << "after adding " << i;
    }
    EXPECT_EQ(type.fieldIndex("f40"), -1);
}

}  // namespace
}  // namespace bumpview::nodes
