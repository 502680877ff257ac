#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "ErrorOf.h"
#include "core/Error.h"
#include "core/File.h"
#include "core/Image.h"

using namespace ghost;
namespace fs = std::filesystem;
using test::errorOf;

namespace {

fs::path tempDir() {
    fs::path d = fs::temp_directory_path() / ("ghost_image_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

Image randomImage(uint32_t w, uint32_t h, uint32_t seed) {
    Image img(w, h);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1000.f, 1000.f);
    for (auto& v : img.rgba) v = u(rng);
    img.rgba[0] = 1e-30f;  // denormal-adjacent and extreme values survive a float round trip
    img.rgba[1] = 3.4e38f;
    return img;
}

}  // namespace

TEST(Exr, FloatRoundTripIsBitExact) {
    Image img = randomImage(37, 23, 7);
    fs::path p = tempDir() / "float.exr";
    writeExr(p, img, ExrPixelType::Float);
    Image back = readExr(p);
    ASSERT_EQ(back.width, img.width);
    ASSERT_EQ(back.height, img.height);
    ASSERT_EQ(0, std::memcmp(back.rgba.data(), img.rgba.data(), img.rgba.size() * sizeof(float)));
}

TEST(Exr, HalfRoundTripWithinHalfPrecision) {
    Image img(8, 4);
    for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = 0.1f * float(i) + 0.01f;
    fs::path p = tempDir() / "half.exr";
    writeExr(p, img, ExrPixelType::Half);
    Image back = readExr(p);
    for (size_t i = 0; i < img.rgba.size(); ++i)
        EXPECT_NEAR(back.rgba[i], img.rgba[i], std::abs(img.rgba[i]) * 1e-3f) << i;
}

TEST(Exr, NamedLayers) {
    Image a = randomImage(5, 6, 1), b = randomImage(5, 6, 2);
    fs::path p = tempDir() / "layers.exr";
    writeExr(p, {{"color", &a}, {"albedo", &b}});
    auto layers = listExrLayers(p);
    EXPECT_EQ(layers, (std::vector<std::string>{"albedo", "color"}));
    Image ra = readExr(p, "color"), rb = readExr(p, "albedo");
    EXPECT_EQ(0, std::memcmp(ra.rgba.data(), a.rgba.data(), a.rgba.size() * 4));
    EXPECT_EQ(0, std::memcmp(rb.rgba.data(), b.rgba.data(), b.rgba.size() * 4));
    std::string msg = errorOf([&] { readExr(p, "normal"); });
    EXPECT_NE(msg.find("no layer 'normal'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'albedo'"), std::string::npos) << msg;
}

TEST(Exr, MissingFileNamesThePath) {
    std::string msg = errorOf([] { readExr("/nonexistent/dir/image.exr"); });
    EXPECT_NE(msg.find("/nonexistent/dir/image.exr"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
}

TEST(Exr, TruncatedFileNamesThePath) {
    Image img = randomImage(64, 64, 3);
    fs::path p = tempDir() / "full.exr", t = tempDir() / "truncated.exr";
    writeExr(p, img);
    auto bytes = readBinaryFile(p);
    bytes.resize(bytes.size() / 2);
    writeBinaryFileAtomic(t, bytes.data(), bytes.size());
    std::string msg = errorOf([&] { readExr(t); });
    EXPECT_NE(msg.find(t.string()), std::string::npos) << msg;
    // Not an EXR at all.
    fs::path junk = tempDir() / "junk.exr";
    writeTextFile(junk, "this is not an image");
    msg = errorOf([&] { readExr(junk); });
    EXPECT_NE(msg.find(junk.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("not a readable OpenEXR"), std::string::npos) << msg;
}

TEST(Exr, ReadsTheSharedSkyAsset) {
    fs::path sky = fs::path(GHOST_SHARED_DIR) / "assets/exr/blender_sunrise_1k_dwab.exr";
    if (!fs::exists(sky)) GTEST_SKIP() << "shared asset not present: " << sky;
    Image img = readExr(sky);
    EXPECT_EQ(img.width, 2 * img.height);  // lat-long
    double sum = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4) sum += img.rgba[i];
    EXPECT_GT(sum, 0.0);
}

TEST(Png, WritesAValidFile) {
    Image img(4, 3, 0.5f);
    fs::path p = tempDir() / "out.png";
    writePng(p, img);
    auto bytes = readBinaryFile(p);
    ASSERT_GT(bytes.size(), 8u);
    const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    EXPECT_EQ(0, std::memcmp(bytes.data(), sig, 8));
}
