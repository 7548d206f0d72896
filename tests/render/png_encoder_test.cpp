// encode_png is lossless: for each filter and with a palette, a frame decodes
// (stb_image, an independent decoder) to the pixels that were encoded.
#include "render/frame_renderer.h"
#include "render/png_encoder.h"
#include "synthetic_scene.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <cstring>

namespace snowdem::render {
namespace {

struct Decoded {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;
};

Decoded decode(const std::string& png) {
    Decoded out;
    int channels = 0;
    unsigned char* px = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png.data()), int(png.size()), &out.width,
                                              &out.height, &channels, 3);
    if (!px) return out;
    out.rgb.assign(px, px + std::size_t(out.width) * out.height * 3);
    stbi_image_free(px);
    return out;
}

/// Number of pixels whose RGB differs from the image's (every pixel when the sizes differ).
long differing_pixels(const Image& image, const Decoded& d) {
    if (d.width != image.width || d.height != image.height) return long(image.width) * image.height;
    long n = 0;
    for (std::size_t i = 0, m = std::size_t(image.width) * image.height; i < m; ++i)
        n += std::memcmp(&image.rgba[4 * i], &d.rgb[3 * i], 3) != 0;
    return n;
}

int colour_type(const std::string& png) { return png.size() > 25 ? static_cast<unsigned char>(png[25]) : -1; }

/// An odd-sized image of `colours` colours, each its own (a low-bit-depth row does not end on a byte).
Image stripes(int colours, int width = 67, int height = 23) {
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int c = (x * 7 + y * 3) % colours;
            image.set(x, y, {std::uint8_t(c % 256), std::uint8_t(7 + 100 * (c / 256)), std::uint8_t(c * 11), 255});
        }
    return image;
}

class PngEncoderTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        testing::SyntheticScene scene;
        FrameRenderer renderer;  // 1280 x 720 chase view: shaded spheres, thousands of colours
        frame_ = new Image(renderer.render(scene.view));
    }
    static void TearDownTestSuite() { delete frame_; }
    static Image* frame_;
};
Image* PngEncoderTest::frame_ = nullptr;

TEST_F(PngEncoderTest, ARenderedFrameDecodesToItsPixelsUnderEveryFilter) {
    ASSERT_GT(count_colours(*frame_), 256);
    for (PngFilter f : {PngFilter::none, PngFilter::sub, PngFilter::up, PngFilter::average, PngFilter::paeth,
                        PngFilter::adaptive}) {
        const std::string png = encode_png(*frame_, {6, f, true});
        EXPECT_EQ(colour_type(png), 2) << "more than 256 colours stay RGB";
        EXPECT_EQ(differing_pixels(*frame_, decode(png)), 0) << "filter " << int(f);
    }
}

TEST_F(PngEncoderTest, TheDefaultEncodingDecodesToTheFramesPixels) {
    const std::string png = encode_png(*frame_);
    const Decoded d = decode(png);
    EXPECT_EQ(d.width, frame_->width);
    EXPECT_EQ(d.height, frame_->height);
    EXPECT_EQ(differing_pixels(*frame_, d), 0);
}

TEST(PngEncoder, AnImageOfFewColoursIsStoredWithAPaletteAndDecodesToItsPixels) {
    // 2, 4, 16 and 256 colours: bit depths 1, 2, 4 and 8
    for (int colours : {2, 3, 4, 16, 17, 256}) {
        const Image image = stripes(colours);
        ASSERT_EQ(count_colours(image), colours);
        for (PngFilter f : {PngFilter::none, PngFilter::adaptive}) {
            const std::string png = encode_png(image, {9, f, true});
            EXPECT_EQ(colour_type(png), 3) << colours << " colours";
            EXPECT_EQ(differing_pixels(image, decode(png)), 0) << colours << " colours, filter " << int(f);
        }
        EXPECT_EQ(colour_type(encode_png(image, {9, PngFilter::adaptive, false})), 2);
    }
    const Image many = stripes(257, 300, 20);
    ASSERT_EQ(count_colours(many), 257);  // "more than 256"
    EXPECT_EQ(colour_type(encode_png(many)), 2);
    EXPECT_EQ(differing_pixels(many, decode(encode_png(many))), 0);
}

}  // namespace
}  // namespace snowdem::render
