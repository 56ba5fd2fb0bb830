// volfuse diff: how far two PNGs are apart (RMSE, PSNR, share of pixels over a threshold), and
// optionally the difference image scaled for viewing.
#include <cmath>
#include <cstdio>
#include <memory>

#include <volfuse/error.hpp>
#include <volfuse/image.hpp>

#include "commands.hpp"

namespace volfuse::cli {

namespace {

struct DiffOptions {
    std::string a, b;
    double threshold = 1.0; // on the 0-255 scale
    std::string diff_image;
    double scale = 10.0;
};

int run_diff(const DiffOptions& o) {
    const Image a = read_png(o.a);
    const Image b = read_png(o.b);
    if (a.width != b.width || a.height != b.height)
        throw InputError(o.b, "size " + std::to_string(b.width) + "x" + std::to_string(b.height) +
                                  " differs from " + o.a + " (" + std::to_string(a.width) + "x" +
                                  std::to_string(a.height) + ")");
    const ImageDifference d = compare_images(a, b, o.threshold / 255.0);
    const std::size_t pixels = a.pixels.size();
    std::printf("rmse:       %.6f (%.3f of 255)\n", d.rmse, d.rmse * 255.0);
    if (std::isinf(d.psnr_db))
        std::printf("psnr:       inf dB (identical)\n");
    else
        std::printf("psnr:       %.2f dB\n", d.psnr_db);
    std::printf("max:        %.6f (%.1f of 255)\n", d.max_abs, d.max_abs * 255.0);
    std::printf("over %g/255: %.4f%% of pixels (%zu of %zu)\n", o.threshold, d.share_over * 100.0,
                std::size_t(std::llround(d.share_over * double(pixels))), pixels);
    if (!o.diff_image.empty())
        write_png(o.diff_image, difference_image(a, b, o.scale));
    std::fflush(stdout);
    return 0;
}

} // namespace

Command add_diff_command(CLI::App& app) {
    auto o = std::make_shared<DiffOptions>();
    CLI::App* sub = app.add_subcommand("diff", "Compare two PNG images (RMSE, PSNR over RGB)");
    sub->add_option("a", o->a, "First PNG")->required()->type_name("A.png");
    sub->add_option("b", o->b, "Second PNG")->required()->type_name("B.png");
    sub->add_option("--threshold", o->threshold,
                    "Count pixels whose largest RGB difference exceeds T (0-255 scale)")
        ->check(CLI::Range(0.0, 255.0))
        ->type_name("T")
        ->capture_default_str();
    sub->add_option("--diff-image", o->diff_image, "Write |A - B| x scale as a PNG")
        ->type_name("PNG");
    sub->add_option("--scale", o->scale, "Factor for --diff-image")
        ->check(CLI::PositiveNumber)
        ->type_name("N")
        ->capture_default_str();
    sub->footer(example("volfuse diff out.png ref.png --diff-image diff.png --scale 10"));
    return {sub, [o] { return run_diff(*o); }};
}

} // namespace volfuse::cli
