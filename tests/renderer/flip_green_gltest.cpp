// --flip-green (RendererOptions::flipGreen, spec/extension.md §2): a DirectX-style normal
// map read with the flag lights exactly like the OpenGL-style map with n.y negated.
#include <string>

#include <gtest/gtest.h>

#include "gl_test_context.h"

namespace bumpview::testing {
namespace {

using renderer::BumpMethod;

// A quad facing +z lit from above (+y) at a grazing angle, with a one-texel normal map whose
// n = (0, g, 0.8): g > 0 tilts the surface towards the light, g < 0 away from it.
std::string tiltedQuadWorld(const std::string& normalTexel) {
    return "#X3D V3.3 utf8\nPROFILE Interchange\nNavigationInfo { headlight FALSE }\n"
           "Viewpoint { position 0 0 4 }\n"
           "DirectionalLight { direction 0 -1 -0.3 }\n"
           "Shape { appearance Appearance { material Material { diffuseColor 1 1 1 specularColor 0 0 0 }\n"
           "  normalMap PixelTexture { image 1 1 3 " + normalTexel + " } }\n"
           "  geometry IndexedFaceSet { coordIndex [ 0 1 2 3 -1 ]\n"
           "    coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
           "    texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } } }\n";
}

// Green 0xcc = 204 decodes to +0.6, 0x33 = 51 = 255 - 204 to -0.6.
constexpr const char* kUp = "0x80cce6";
constexpr const char* kDown = "0x8033e6";

std::vector<std::uint8_t> render(const char* texel, BumpMethod method, bool flipGreen) {
    auto world = loadWorldString(tiltedQuadWorld(texel));
    EXPECT_FALSE(world->diagnostics.hasErrors()) << world->messages();
    renderer::RendererOptions options;
    options.method = method;
    options.flipGreen = flipGreen;
    const RenderResult result = renderWorld(*world, 32, 32, options);
    EXPECT_EQ(result.glErrors, "");
    return result.rgba8;
}

// The centre pixel's red: the quad is grey, so red is the diffuse term.
int centreRed(const std::vector<std::uint8_t>& rgba) { return rgba[(16 * 32 + 16) * 4]; }

class FlipGreen : public ::testing::TestWithParam<BumpMethod> {};

TEST_P(FlipGreen, ReadsTheMapWithGreenNegated) {
    ASSERT_TRUE(ensureGlContext());
    const auto upPlain = render(kUp, GetParam(), false);
    const auto upFlipped = render(kUp, GetParam(), true);
    const auto downPlain = render(kDown, GetParam(), false);
    EXPECT_EQ(upFlipped, downPlain);
    // The flag matters: towards the light is brighter than away from it.
    EXPECT_GT(centreRed(upPlain), centreRed(downPlain) + 20);
}

INSTANTIATE_TEST_SUITE_P(GlslAndFixedFunction, FlipGreen,
                         ::testing::Values(BumpMethod::Normal, BumpMethod::Dot3, BumpMethod::Steep),
                         [](const ::testing::TestParamInfo<BumpMethod>& info) {
                             std::string name(renderer::bumpMethodName(info.param));
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

}  // namespace
}  // namespace bumpview::testing
