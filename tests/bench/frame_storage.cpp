// frame_storage: the stored bytes of a run's frames under each lossless PNG
// encoding, and what each costs to encode. Not a test. The frames are either
// a run's own PNGs or chase views rendered from a settled bed along the
// board's path (t = 0, 0.05, ... s as a default run), with the paper study's
// first board:
//
//     frame_storage --frames DIR                 # every DIR/*.png, decoded
//     frame_storage --bed bed-cache/bed-KEY.bin  # 25 frames drawn from the bed
//     frame_storage --bed FILE --count 5         # fewer frames (figures scaled to 25)
//     frame_storage --bed FILE --save DIR        # and the frames drawn, as PNG files
//
// Each PNG and WebP encoding is checked to decode (stb_image, libwebp) to the
// frame's pixels.
#include "render/frame_renderer.h"
#include "render/png_encoder.h"
#include "schema/scenario_codec.h"
#include "solver/board_shape.h"
#include "solver/snow_bed.h"

#include <stb_image.h>
#include <stb_image_write.h>
#include <webp/decode.h>
#include <webp/encode.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace snowdem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kFramesPerRun = 25;  // a default run: 1.2 s at 0.05 s a frame, from t = 0

render::Image decode(const std::string& png) {
    int w = 0, h = 0, channels = 0;
    unsigned char* px = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png.data()), int(png.size()), &w, &h,
                                              &channels, 4);
    render::Image image;
    if (!px) return image;
    image = render::Image(w, h);
    std::memcpy(image.rgba.data(), px, image.rgba.size());
    stbi_image_free(px);
    return image;
}

bool same_rgb(const render::Image& a, const render::Image& b) {
    if (a.width != b.width || a.height != b.height) return false;
    for (std::size_t i = 0; i < a.rgba.size(); i += 4)
        if (std::memcmp(&a.rgba[i], &b.rgba[i], 3) != 0) return false;
    return true;
}

std::vector<render::Image> frames_from_dir(const std::string& dir) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".png") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<render::Image> out;
    for (const auto& f : files) {
        std::ifstream in(f, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        out.push_back(decode(s.str()));
    }
    return out;
}

/// Chase views of the bed with the paper study's first board moving at the
/// run's initial speed from its start (the snow as settled: no groove).
std::vector<render::Image> frames_from_bed(const std::string& path, int count) {
    const solver::SnowBed bed = solver::load_bed(path);
    std::ifstream in(std::string(SNOWDEM_SOURCE_DIR) + "/schema/examples/paper_study.json");
    std::ostringstream text;
    text << in.rdbuf();
    const auto decoded = schema::decode_study_text(text.str());
    if (!decoded.ok()) throw std::runtime_error("paper_study.json does not decode");
    const solver::Study& study = *decoded.value;
    const solver::BoardShape shape(study.boards[0]);
    double top_m = 0;
    for (std::size_t i = 0; i < bed.particles.size(); ++i)
        top_m = std::max(top_m, bed.particles.position_m[3 * i + 2] + bed.particles.radius_m[i]);
    render::FrameRenderer renderer;  // 1280 x 720 chase view, as the worker's frames
    std::vector<render::Image> out;
    for (int k = 0; k < count; ++k) {
        solver::FrameView v;
        v.t_s = 0.05 * k;
        v.particles = &bed.particles;
        v.shape = &shape;
        v.board_position_m = Eigen::Vector3d(study.run.start_from_uphill_m + study.run.initial_speed_m_s * v.t_s, 0,
                                             top_m + study.boards[0].thickness_m / 2);
        v.slope_angle_rad = bed.bed.slope_angle_rad;
        v.bed_length_m = bed.bed.length_m;
        v.bed_width_m = bed.bed.width_m;
        out.push_back(renderer.render(v));
    }
    return out;
}

void append(void* context, void* data, int size) { static_cast<std::string*>(context)->append(static_cast<char*>(data), size); }

/// stb_image_write at a level and a filter (-1: its best of five a row): the encoder before png_encoder.
std::string stb_png(const render::Image& image, int level, int filter) {
    stbi_write_png_compression_level = level;
    stbi_write_force_png_filter = filter;
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.width) * image.height * 3);
    for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) std::memcpy(&rgb[3 * i], &image.rgba[4 * i], 3);
    std::string out;
    stbi_write_png_to_func(append, &out, image.width, image.height, 3, rgb.data(), image.width * 3);
    return out;
}

/// Not a PNG: the frame's colours as a palette sorted by brightness and each
/// pixel's 16-bit index, rows filtered "up", high and low bytes in two deflated
/// planes (what a store could keep, to draw the PNG from on request).
std::string indexed16(const render::Image& image, int level) {
    const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
    std::vector<std::uint32_t> colours(n);
    for (std::size_t i = 0; i < n; ++i)
        colours[i] = std::uint32_t(image.rgba[4 * i]) << 16 | std::uint32_t(image.rgba[4 * i + 1]) << 8 | image.rgba[4 * i + 2];
    std::vector<std::uint32_t> palette = colours;
    std::sort(palette.begin(), palette.end(), [](std::uint32_t a, std::uint32_t b) {
        const int la = (a >> 16) + (a >> 8 & 255) + (a & 255), lb = (b >> 16) + (b >> 8 & 255) + (b & 255);
        return la != lb ? la < lb : a < b;
    });
    palette.erase(std::unique(palette.begin(), palette.end()), palette.end());
    if (palette.size() > 65536) return std::string(n * 3, '\0');
    std::vector<std::uint16_t> index(n);
    for (std::size_t i = 0; i < n; ++i)
        index[i] = static_cast<std::uint16_t>(std::lower_bound(palette.begin(), palette.end(), colours[i],
                                                               [](std::uint32_t a, std::uint32_t b) {
                                                                   const int la = (a >> 16) + (a >> 8 & 255) + (a & 255),
                                                                             lb = (b >> 16) + (b >> 8 & 255) + (b & 255);
                                                                   return la != lb ? la < lb : a < b;
                                                               }) - palette.begin());
    std::vector<std::uint8_t> hi(n), lo(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint16_t up = i >= std::size_t(image.width) ? index[i - image.width] : 0;
        const std::uint16_t d = static_cast<std::uint16_t>(index[i] - up);
        hi[i] = static_cast<std::uint8_t>(d >> 8), lo[i] = static_cast<std::uint8_t>(d & 255);
    }
    auto deflate = [&](const std::vector<std::uint8_t>& v) {
        uLongf size = compressBound(uLong(v.size()));
        std::string out(size, '\0');
        compress2(reinterpret_cast<Bytef*>(out.data()), &size, v.data(), uLong(v.size()), level);
        out.resize(size);
        return out;
    };
    return std::string(palette.size() * 3, 'p') + deflate(hi) + deflate(lo);
}

/// WebP lossless (libwebp), at its slowest and smallest with `method` 6.
std::string webp_lossless(const render::Image& image, int method) {
    WebPConfig config;
    WebPConfigInit(&config);
    config.lossless = 1, config.exact = 1, config.quality = 100, config.method = method;
    WebPPicture picture;
    WebPPictureInit(&picture);
    picture.use_argb = 1, picture.width = image.width, picture.height = image.height;
    WebPPictureImportRGBA(&picture, image.rgba.data(), image.width * 4);
    WebPMemoryWriter writer;
    WebPMemoryWriterInit(&writer);
    picture.writer = WebPMemoryWrite, picture.custom_ptr = &writer;
    WebPEncode(&config, &picture);
    std::string out(reinterpret_cast<char*>(writer.mem), writer.size);
    WebPMemoryWriterClear(&writer);
    WebPPictureFree(&picture);
    return out;
}

render::Image webp_decode(const std::string& bytes) {
    int w = 0, h = 0;
    std::uint8_t* px = WebPDecodeRGBA(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), &w, &h);
    render::Image image;
    if (!px) return image;
    image = render::Image(w, h);
    std::memcpy(image.rgba.data(), px, image.rgba.size());
    WebPFree(px);
    return image;
}

struct Option {
    std::string name;
    std::function<std::string(const render::Image&)> encode;
    /// Back to pixels, to check the encoding is lossless; empty: not checked.
    std::function<render::Image(const std::string&)> decode_back = decode;
};

std::vector<Option> options() {
    using render::PngFilter;
    auto ours = [](int level, PngFilter f, bool palette) {
        return [=](const render::Image& im) { return render::encode_png(im, {level, f, palette}); };
    };
    return {
        {"stb level 2, sub (before)", [](const render::Image& im) { return stb_png(im, 2, 1); }},
        {"stb level 8, best of 5", [](const render::Image& im) { return stb_png(im, 8, -1); }},
        {"zlib 6, none", ours(6, PngFilter::none, false)},
        {"zlib 9, none", ours(9, PngFilter::none, false)},
        {"zlib 6, sub", ours(6, PngFilter::sub, false)},
        {"zlib 9, sub", ours(9, PngFilter::sub, false)},
        {"zlib 9, up", ours(9, PngFilter::up, false)},
        {"zlib 9, paeth", ours(9, PngFilter::paeth, false)},
        {"zlib 6, adaptive", ours(6, PngFilter::adaptive, false)},
        {"zlib 9, adaptive", ours(9, PngFilter::adaptive, false)},
        {"zlib 9, none, palette <= 256", ours(9, PngFilter::none, true)},
        {"zlib 6, none, palette <= 256", ours(6, PngFilter::none, true)},
        {"zlib 9, adaptive, palette <= 256", ours(9, PngFilter::adaptive, true)},
        {"zlib 6, adaptive, palette <= 256", ours(6, PngFilter::adaptive, true)},
        {"WebP lossless, method 4 (not PNG)", [](const render::Image& im) { return webp_lossless(im, 4); }, webp_decode},
        {"WebP lossless, method 6 (not PNG)", [](const render::Image& im) { return webp_lossless(im, 6); }, webp_decode},
        {"16-bit palette index (not PNG)", [](const render::Image& im) { return indexed16(im, 9); }, {}},
    };
}

}  // namespace

int main(int argc, char** argv) {
    std::string frames_dir, bed_path, save_dir;
    int count = kFramesPerRun;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--frames") frames_dir = argv[i + 1];
        else if (a == "--bed") bed_path = argv[i + 1];
        else if (a == "--count") count = std::max(1, std::atoi(argv[i + 1]));
        else if (a == "--save") save_dir = argv[i + 1];
        else frames_dir.clear(), bed_path.clear(), i = argc;
    }
    if (frames_dir.empty() == bed_path.empty()) {
        std::fprintf(stderr, "usage: frame_storage --frames DIR | --bed FILE [--count N] [--save DIR]\n");
        return 2;
    }
    const std::vector<render::Image> frames = bed_path.empty() ? frames_from_dir(frames_dir) : frames_from_bed(bed_path, count);
    if (frames.empty()) {
        std::fprintf(stderr, "frame_storage: no frames\n");
        return 1;
    }
    if (!save_dir.empty()) {
        std::filesystem::create_directories(save_dir);
        for (std::size_t k = 0; k < frames.size(); ++k) {
            char name[32];
            std::snprintf(name, sizeof name, "/%04zu.png", k);
            std::ofstream(save_dir + name, std::ios::binary) << render::encode_png(frames[k]);
        }
    }
    int few_colours = 0;
    for (const auto& f : frames) {
        const int c = render::count_colours(f, 256);
        few_colours += c <= 256;
    }
    std::printf("frame_storage: %zu frames of %dx%d from %s; %d of them with <= 256 colours; the first has %d\n",
                frames.size(), frames[0].width, frames[0].height, bed_path.empty() ? frames_dir.c_str() : bed_path.c_str(),
                few_colours, render::count_colours(frames[0], 1 << 24));
    std::printf("%-36s %12s %14s %12s %s\n", "encoding", "KB/frame", "MB per run", "ms/frame", "lossless");
    const double scale = double(kFramesPerRun) / double(frames.size());
    for (const Option& o : options()) {
        double bytes = 0, seconds = 0;
        bool lossless = true;
        for (const auto& f : frames) {
            const auto t0 = Clock::now();
            const std::string png = o.encode(f);
            seconds += std::chrono::duration<double>(Clock::now() - t0).count();
            bytes += double(png.size());
            lossless = lossless && (!o.decode_back || same_rgb(o.decode_back(png), f));
        }
        std::printf("%-36s %12.1f %14.2f %12.1f %s\n", o.name.c_str(), bytes / frames.size() / 1e3, bytes * scale / 1e6,
                    1e3 * seconds / frames.size(), !o.decode_back ? "not checked" : lossless ? "yes" : "NO");
    }
    std::printf("MB per run: bytes of %d frames (scaled from %zu); ms/frame: encoding only, this machine, not quiet\n",
                kFramesPerRun, frames.size());
    return 0;
}
