#include "renderer/shader_key.h"

#include <set>

#include <gtest/gtest.h>

#include "renderer/technique.h"

namespace bumpview::renderer {
namespace {

TEST(BumpMethod, NamesRoundTripForEveryMethod) {
    std::set<std::string_view> names;
    for (BumpMethod method : allBumpMethods()) {
        const std::string_view name = bumpMethodName(method);
        EXPECT_TRUE(names.insert(name).second) << name;
        ASSERT_TRUE(bumpMethodFromName(name).has_value()) << name;
        EXPECT_EQ(*bumpMethodFromName(name), method);
    }
    EXPECT_EQ(names.size(), static_cast<std::size_t>(kBumpMethodCount));
    EXPECT_FALSE(bumpMethodFromName("Parallax").has_value());
    EXPECT_EQ(bumpMethodName(BumpMethod::ParallaxLimited), "parallax-limited");
    EXPECT_EQ(bumpMethodName(BumpMethod::Dot3CubeMap), "dot3-cubemap");
    EXPECT_EQ(bumpMethodName(BumpMethod::SteepShadow), "steep-shadow");
    EXPECT_EQ(bumpMethodName(BumpMethod::CastleSteep), "castle-steep");
}

TEST(ShaderKey, DistinctFeaturesGiveDistinctBits) {
    ShaderKey base;
    std::set<std::uint64_t> seen{base.bits()};
    auto variant = [&](auto change) {
        ShaderKey key;
        change(key);
        EXPECT_TRUE(seen.insert(key.bits()).second) << describe(key);
    };
    variant([](ShaderKey& k) { k.program = ProgramKind::Unlit; });
    variant([](ShaderKey& k) { k.bump = BumpMethod::Normal; });
    variant([](ShaderKey& k) { k.vertexColor = true; });
    variant([](ShaderKey& k) { k.diffuseTexture = true; });
    variant([](ShaderKey& k) { k.normalMap = true; });
    variant([](ShaderKey& k) { k.heightMap = true; });
    variant([](ShaderKey& k) { k.tangents = true; });
    variant([](ShaderKey& k) { k.diffuseSet = 1; });
    variant([](ShaderKey& k) { k.bumpSet = 2; });
    variant([](ShaderKey& k) { k.techniqueBits = 5; });
    variant([](ShaderKey& k) { k.eyePosition = false; });
    variant([](ShaderKey& k) { k.horizonMarch = true; });
}

TEST(ShaderKey, PreludeDefinesExactlyTheSetFeatures) {
    ShaderKey key;
    key.bump = BumpMethod::ParallaxLimited;
    key.diffuseTexture = true;
    key.diffuseSet = 1;
    key.normalMap = true;
    key.tangents = true;
    EXPECT_EQ(definePrelude(key),
              "#define BUMP_METHOD_PARALLAX_LIMITED 1\n"
              "#define HAS_DIFFUSE_TEXTURE 1\n"
              "#define DIFFUSE_TEXCOORD inTexCoord1\n"
              "#define HAS_NORMAL_MAP 1\n"
              "#define BUMP_TEXCOORD inTexCoord0\n"
              "#define HAS_TANGENTS 1\n"
              "#define HAS_EYE_POSITION 1\n"
              "#define TECHNIQUE_BITS 0\n");
    ShaderKey plain;
    EXPECT_EQ(definePrelude(plain), "#define BUMP_METHOD_NONE 1\n#define HAS_EYE_POSITION 1\n#define TECHNIQUE_BITS 0\n");
    plain.eyePosition = false;
    EXPECT_EQ(definePrelude(plain), "#define BUMP_METHOD_NONE 1\n#define TECHNIQUE_BITS 0\n");
    EXPECT_EQ(describe(plain), "surface/none-eyeposition");
    ShaderKey shadowed;
    shadowed.bump = BumpMethod::SteepShadow;
    shadowed.horizonMarch = true;
    EXPECT_EQ(definePrelude(shadowed),
              "#define BUMP_METHOD_STEEP_SHADOW 1\n#define HAS_EYE_POSITION 1\n#define HORIZON_MARCH 1\n"
              "#define TECHNIQUE_BITS 0\n");
    EXPECT_EQ(describe(shadowed), "surface/steep-shadow+horizonmarch");
}

TEST(Technique, NoneIsBuiltInAndNormalIsRegistered) {
    EXPECT_TRUE(isImplemented(BumpMethod::None));
    EXPECT_EQ(makeTechnique(BumpMethod::None), nullptr);
    auto normal = makeTechnique(BumpMethod::Normal);
    ASSERT_NE(normal, nullptr);
    EXPECT_EQ(normal->method(), BumpMethod::Normal);
    scene::ShapeInstance shape;
    shape.bump.texCoordSet = 1;
    const geometry::Requirements requirements = normal->requirements(shape, geometry::Requirements{});
    EXPECT_TRUE(requirements.tangents);
    EXPECT_EQ(requirements.tangentSet, 1);
    EXPECT_EQ(requirements.texCoordSets, 2);
}

}  // namespace
}  // namespace bumpview::renderer
