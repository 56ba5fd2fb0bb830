// volfuse render --progressive DIR: every rung of the quality ladder drawn through the
// scene's camera as a view at rest would get them, each written as a PNG, with a table of
// their times and their PSNR against the last (full-quality) rung.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <volfuse/error.hpp>
#include <volfuse/progressive.hpp>

#include "commands.hpp"

namespace volfuse::cli {

int run_progressive(const Scene& scene, const std::string& renderer, const std::string& dir,
                    double budget_ms, Spacing spacing, const std::string& final_png) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
        throw InputError(dir, "--progressive: cannot make the directory: " + ec.message());
    ProgressiveRenderer progressive(scene, renderer, budget_ms, default_ladder(scene, spacing),
                                    terminal_progress("measuring the ladder"));
    const std::vector<Rung>& ladder = progressive.ladder();
    RefinementScheduler scheduler(ladder.size(), budget_ms);
    scheduler.view_changed(progressive.costs());
    const std::size_t first = *scheduler.next();
    const bool fits = progressive.costs().predicted(first) <= budget_ms;
    std::vector<double> predicted;
    for (std::size_t r = 0; r < ladder.size(); ++r)
        predicted.push_back(progressive.costs().predicted(r));

    // The rungs below the first are drawn too, for the table; the time from rest counts
    // from the first.
    std::vector<Frame> frames;
    for (std::size_t r = 0; r < ladder.size(); ++r)
        frames.push_back(progressive.render(scene.camera, r));
    const Image& final_image = frames.back().image;

    std::ostringstream csv, table;
    csv << "rung,level,step_scale,spacing,image_divisor,predicted_ms,wall_ms,since_rest_ms,"
           "samples,psnr_db,file\n";
    table << "| rung | level | step | image | predicted ms | wall ms | since rest ms | samples "
             "| PSNR vs final (dB) |\n|---|---|---|---|---|---|---|---|---|\n";
    double since_rest = 0.0;
    for (std::size_t r = 0; r < ladder.size(); ++r) {
        const Rung& rung = ladder[r];
        const RenderStats& st = frames[r].stats;
        if (r >= first)
            since_rest += st.wall_ms;
        const double psnr = compare_images(frames[r].image, final_image).psnr_db;
        const std::string file = "rung-" + std::to_string(r) + ".png";
        write_png(std::filesystem::path(dir) / file, frames[r].image);
        char line[512];
        std::snprintf(line, sizeof(line), "%zu,%d,%g,%s,%d,%.2f,%.2f,%.2f,%llu,%.2f,%s\n", r,
                      rung.level, rung.step_scale, spacing_name(rung.spacing), rung.image_divisor,
                      predicted[r], st.wall_ms, r >= first ? since_rest : 0.0,
                      (unsigned long long)st.samples, psnr, file.c_str());
        csv << line;
        std::snprintf(
            line, sizeof(line), "| %zu%s | %d | x%g%s | 1/%d | %.1f | %.1f | %s | %llu | %.2f |\n",
            r, r == first ? " (first)" : "", rung.level, rung.step_scale,
            rung.spacing == Spacing::Near ? " near" : "", rung.image_divisor, predicted[r],
            st.wall_ms, r >= first ? std::to_string(int(since_rest + 0.5)).c_str() : "-",
            (unsigned long long)st.samples, psnr);
        table << line;
    }
    PendingTextFile(std::filesystem::path(dir) / "progressive.csv", csv.str()).commit();
    if (!final_png.empty())
        write_png(final_png, final_image);
    std::cout << dir << ": " << ladder.size() << " rungs of " << progressive.renderer_name()
              << " at " << scene.width << "x" << scene.height << ", budget " << budget_ms
              << " ms: first rung " << first
              << (fits ? " (predicted within it)" : " (none is predicted to fit: the lowest)")
              << ", final after " << int(since_rest + 0.5) << " ms at rest; set-up "
              << int(progressive.setup_ms() + 0.5) << " ms\n"
              << table.str();
    return 0;
}

} // namespace volfuse::cli
