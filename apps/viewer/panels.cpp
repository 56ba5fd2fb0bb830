// The viewer's ImGui panels (viewer.hpp): the side panel (scene, files, view, renderers per
// pane, volumes with their transfer functions, meshes), the pane labels, the stats overlay,
// the DCH window of the abuffer pane, the file dialog, the help and the error window.
#include <GLFW/glfw3.h>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <volfuse/plot.hpp>

#include "viewer.hpp"

namespace volfuse::viewer {

namespace {

const char* kHelp = "Mouse (over the panes)\n"
                    "  left drag           orbit about the target\n"
                    "  middle / shift+left pan\n"
                    "  right drag, wheel   zoom\n"
                    "Keys\n"
                    "  arrows              orbit by 5 degrees\n"
                    "  + / -               zoom in / out\n"
                    "  R                   reset the camera to the scene's\n"
                    "  S                   screenshot of the panes (volfuse-view-NNN.png)\n"
                    "  1 2 3 4             number of panes\n"
                    "  F1                  this help\n"
                    "Files: drop a scene file on the window, or Open... in the side panel.\n"
                    "Panes: 'difference' shows |pane A - pane B| x 100 of the first two other\n"
                    "panes; 'bsp-cells' the BSP fusion cells (CPU).";

std::string megabytes(std::uint64_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / (1024.0 * 1024.0));
    return text;
}

} // namespace

void Viewer::draw_ui() {
    side_panel();
    pane_labels();
    if (show_stats_)
        stats_overlay();
    if (show_help_)
        help_window();
    if (show_files_)
        file_dialog();
    if (show_dch_)
        dch_window();
    if (!error_.empty())
        error_window();
}

void Viewer::side_panel() {
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(float(kSidePanelWidth), float(h)));
    ImGui::Begin("volfuse-view", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::TextWrapped("%s", scene_ ? scene_->path().c_str() : "no scene");
    if (ImGui::Button("Open..."))
        show_files_ = true;
    ImGui::SameLine();
    if (ImGui::Button("Help (F1)"))
        show_help_ = !show_help_;
    if (scene_) {
        ImGui::InputText("##save", &save_path_);
        ImGui::SameLine();
        if (ImGui::Button("Save scene"))
            save_scene(save_path_);
    }
    const std::string device = worker_->device();
    if (!device.empty())
        ImGui::TextDisabled("%s", device.c_str());
    ImGui::Separator();

    // View and panes.
    int split = split_;
    ImGui::Text("panes");
    for (int n = 1; n <= kMaxPanes; ++n) {
        ImGui::SameLine();
        char label[8];
        std::snprintf(label, sizeof label, "%d", n);
        if (ImGui::RadioButton(label, split == n))
            set_split(n);
    }
    if (scene_) {
        std::vector<std::string> choices = drawable_renderers();
        choices.push_back(kDifference);
        choices.push_back(kBspCells);
        for (int p = 0; p < split_; ++p) {
            char label[16];
            std::snprintf(label, sizeof label, "pane %d", p + 1);
            Pane& pane = panes_[std::size_t(p)];
            if (ImGui::BeginCombo(label, pane.renderer.c_str())) {
                for (const std::string& name : choices)
                    if (ImGui::Selectable(name.c_str(), name == pane.renderer))
                        set_renderer(p, name);
                ImGui::EndCombo();
            }
        }
        if (ImGui::Button("Reset camera (R)"))
            set_camera(scene_->loaded().camera);
        ImGui::SameLine();
        if (ImGui::Button("Screenshot (S)"))
            on_key(GLFW_KEY_S);
        ImGui::Checkbox("stats", &show_stats_);
        ImGui::SameLine();
        ImGui::Checkbox("DCH (abuffer)", &show_dch_);
        if (ImGui::Checkbox("near-eye spacing", &near_spacing_))
            view_changed_ = true; // every pane's ladder is made again
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("While refining, sample densest near the eye (seed 001, "
                              "render.oracle \"depth\"): a third of the samples");
        ImGui::Separator();
        scene_objects_panel();
    }
    ImGui::End();
}

void Viewer::scene_objects_panel() {
    const Scene& s = scene_->loaded();
    bool changed = false;
    if (!s.volumes.empty() && ImGui::CollapsingHeader("Volumes", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (std::size_t i = 0; i < s.volumes.size(); ++i) {
            VolumeEdit& e = scene_->volumes[i];
            ImGui::PushID(int(i));
            changed |= ImGui::Checkbox("##visible", &e.visible);
            ImGui::SameLine();
            if (ImGui::RadioButton(s.volumes[i].name.c_str(), tf_volume_ == int(i)))
                tf_volume_ = int(i);
            float opacity = float(e.opacity);
            if (ImGui::SliderFloat("opacity", &opacity, 0.0f, 4.0f, "x %.2f")) {
                e.opacity = opacity;
                changed = true;
            }
            ImGui::PopID();
        }
        if (tf_volume_ >= 0 && tf_volume_ < int(s.volumes.size())) {
            ImGui::Separator();
            ImGui::Text("transfer function: %s", s.volumes[std::size_t(tf_volume_)].name.c_str());
            changed |= transfer_function_editor("tf", scene_->volumes[std::size_t(tf_volume_)],
                                                *s.volumes[std::size_t(tf_volume_)].volume,
                                                histograms_[std::size_t(tf_volume_)]);
        }
    }
    if (!s.meshes.empty() && ImGui::CollapsingHeader("Meshes", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (std::size_t i = 0; i < s.meshes.size(); ++i) {
            MeshEdit& e = scene_->meshes[i];
            ImGui::PushID(1000 + int(i));
            changed |= ImGui::Checkbox(s.meshes[i].name.c_str(), &e.visible);
            float opacity = float(e.opacity);
            if (ImGui::SliderFloat("opacity", &opacity, 0.0f, 1.0f)) {
                e.opacity = opacity;
                changed = true;
            }
            float rgb[3] = {float(e.color.r), float(e.color.g), float(e.color.b)};
            if (ImGui::ColorEdit3("colour", rgb, ImGuiColorEditFlags_NoInputs)) {
                e.color = glm::dvec3(rgb[0], rgb[1], rgb[2]);
                changed = true;
            }
            ImGui::PopID();
        }
    }
    if (changed) {
        scene_->changed();
        view_changed_ = true;
    }
}

void Viewer::pane_labels() {
    if (!scene_)
        return;
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const PixelRect area = pane_area();
    for (int p = 0; p < split_; ++p) {
        const PixelRect cell = pane_cell(p, area);
        const Pane& pane = panes_[std::size_t(p)];
        char text[160];
        if (!pane.has_frame || pane.last.renderer != pane.renderer)
            std::snprintf(text, sizeof text, "%s  ...", pane.renderer.c_str());
        else if (pane.renderer == kDifference && pane.last.error.empty())
            std::snprintf(text, sizeof text, "|A - B| x %.0f  (%.1f dB)", kDifferenceScale,
                          pane.last.frame.stats.gpu_ms);
        else if (pane.last.error.empty())
            std::snprintf(text, sizeof text, "%s  %.0f ms%s", pane.renderer.c_str(),
                          pane.last.frame.stats.wall_ms, up_to_date(p) ? "" : "  ...");
        else
            std::snprintf(text, sizeof text, "%s", pane.renderer.c_str());
        const ImVec2 at(float(cell.x + 6), float(cell.y + 4));
        draw->AddRectFilled(at, ImVec2(at.x + ImGui::CalcTextSize(text).x + 8, at.y + 18),
                            IM_COL32(0, 0, 0, 160));
        draw->AddText(ImVec2(at.x + 4, at.y + 2), IM_COL32(255, 255, 255, 255), text);
        if (pane.has_frame && !pane.last.error.empty() && pane.last.renderer == pane.renderer)
            draw->AddText(nullptr, 0.0f, ImVec2(at.x + 4, at.y + 24), IM_COL32(255, 110, 90, 255),
                          pane.last.error.c_str(), nullptr, float(cell.width - 20));
    }
}

// Under each pane's label: its frame's figures (RenderStats), and the window's rate.
void Viewer::stats_overlay() {
    if (!scene_)
        return;
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const PixelRect area = pane_area();
    for (int p = 0; p < split_; ++p) {
        const Pane& pane = panes_[std::size_t(p)];
        if (!pane.has_frame || !pane.last.error.empty() || pane.renderer == kDifference ||
            pane.renderer == kBspCells || pane.last.renderer != pane.renderer)
            continue;
        const RenderStats& st = pane.last.frame.stats;
        char lines[3][128];
        std::snprintf(lines[0], sizeof lines[0], "GPU %.1f ms, rung %zu/%zu", st.gpu_ms,
                      pane.last.rung + 1, pane.last.rungs);
        if (pane.last.set_scene_ms > 0) {
            char more[48];
            std::snprintf(more, sizeof more, ", set_scene %.0f ms", pane.last.set_scene_ms);
            std::strncat(lines[0], more, sizeof lines[0] - std::strlen(lines[0]) - 1);
        }
        std::snprintf(lines[1], sizeof lines[1], "samples %.2f M, fragments %.2f M",
                      double(st.samples) / 1e6, double(st.fragments) / 1e6);
        std::snprintf(lines[2], sizeof lines[2], "GPU memory %s, %llu bricks",
                      megabytes(st.volume_bytes).c_str(),
                      static_cast<unsigned long long>(st.bricks));
        const PixelRect cell = pane_cell(p, area);
        const float line = ImGui::GetTextLineHeight();
        const int count = st.volume_bytes > 0 ? 3 : 2;
        float width = 0.0f;
        for (int i = 0; i < count; ++i)
            width = std::max(width, ImGui::CalcTextSize(lines[i]).x);
        const ImVec2 at(float(cell.x + 6), float(cell.y + 24));
        draw->AddRectFilled(at, ImVec2(at.x + width + 8, at.y + line * float(count) + 4),
                            IM_COL32(0, 0, 0, 130));
        for (int i = 0; i < count; ++i)
            draw->AddText(ImVec2(at.x + 4, at.y + 2 + line * float(i)),
                          IM_COL32(210, 210, 210, 255), lines[i]);
    }
    char rate[64];
    std::snprintf(rate, sizeof rate, "window %.0f fps%s", ImGui::GetIO().Framerate,
                  moving_ ? ", dragging" : "");
    const ImVec2 size = ImGui::CalcTextSize(rate);
    const ImVec2 at(float(area.x + area.width) - size.x - 12, float(area.y + 4));
    draw->AddRectFilled(at, ImVec2(at.x + size.x + 8, at.y + 18), IM_COL32(0, 0, 0, 160));
    draw->AddText(ImVec2(at.x + 4, at.y + 2), IM_COL32(255, 255, 255, 255), rate);
}

void Viewer::help_window() {
    ImGui::SetNextWindowPos(ImVec2(float(kSidePanelWidth + 40), 60.0f), ImGuiCond_Appearing);
    ImGui::Begin("Help", &show_help_, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::TextUnformatted(kHelp);
    ImGui::End();
}

void Viewer::error_window() {
    const PixelRect area = pane_area();
    ImGui::SetNextWindowPos(ImVec2(float(area.x + 20), float(area.y + area.height - 20)),
                            ImGuiCond_Always, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(float(area.width - 40), 0.0f));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(90, 20, 20, 235));
    ImGui::Begin("Error", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove);
    ImGui::TextWrapped("%s", error_.c_str());
    if (ImGui::Button("Dismiss"))
        error_.clear();
    ImGui::End();
    ImGui::PopStyleColor();
}

void Viewer::file_dialog() {
    namespace fs = std::filesystem;
    ImGui::SetNextWindowSize(ImVec2(520, 420), ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImVec2(float(kSidePanelWidth + 60), 80.0f), ImGuiCond_Appearing);
    ImGui::Begin("Open a scene", &show_files_);
    ImGui::InputText("folder", &file_dir_);
    ImGui::InputText("file", &file_name_);
    const bool open = ImGui::Button("Open");
    ImGui::SameLine();
    if (ImGui::Button("demo scene")) {
        load("demo");
        show_files_ = false;
    }
    ImGui::Separator();
    ImGui::BeginChild("entries");
    std::error_code ec;
    const fs::path dir(file_dir_);
    if (ImGui::Selectable("../"))
        file_dir_ = fs::absolute(dir, ec).parent_path().string();
    std::vector<fs::directory_entry> entries;
    for (fs::directory_iterator it(dir, ec), last; !ec && it != last; it.increment(ec))
        entries.push_back(*it);
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
        return a.path().filename() < b.path().filename();
    });
    for (const fs::directory_entry& e : entries) {
        const std::string name = e.path().filename().string();
        std::error_code ec2;
        if (e.is_directory(ec2)) {
            if (ImGui::Selectable((name + "/").c_str()))
                file_dir_ = e.path().string();
        } else if (e.path().extension() == ".json") {
            if (ImGui::Selectable(name.c_str(), name == file_name_,
                                  ImGuiSelectableFlags_AllowDoubleClick)) {
                file_name_ = name;
                if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
                    load((dir / name).string());
                    show_files_ = false;
                }
            }
        }
    }
    if (ec)
        ImGui::TextDisabled("%s", ec.message().c_str());
    ImGui::EndChild();
    if (open && !file_name_.empty()) {
        load((dir / file_name_).string());
        show_files_ = false;
    }
    ImGui::End();
}

void Viewer::dch_window() {
    const PixelRect area = pane_area();
    ImGui::SetNextWindowSize(ImVec2(400, 480), ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(
        ImVec2(float(area.x + area.width - 10), float(area.y + area.height - 10)),
        ImGuiCond_Appearing, ImVec2(1.0f, 1.0f));
    ImGui::Begin("Depth complexity (abuffer)", &show_dch_);
    const Pane* source = nullptr;
    for (int p = 0; p < split_; ++p) {
        const Pane& pane = panes_[std::size_t(p)];
        if (pane.has_frame && pane.renderer == "abuffer" &&
            !pane.last.frame.depth_complexity.empty())
            source = &pane;
    }
    if (!source) {
        ImGui::TextWrapped("Choose the abuffer renderer for a pane: its frames count each "
                           "pixel's fragments (seed 003's depth complexity).");
        ImGui::End();
        return;
    }
    const std::vector<std::uint32_t>& depth = source->last.frame.depth_complexity;
    if (depth.size() != source->last.frame.image.pixels.size()) {
        ImGui::TextWrapped("The depth complexity comes with the pane's last rung (a coarser rung "
                           "counts at its own, smaller size).");
        ImGui::End();
        return;
    }
    const std::uint32_t deepest = *std::max_element(depth.begin(), depth.end());
    std::vector<float> histogram(std::size_t(deepest) + 1, 0.0f);
    for (std::uint32_t d : depth)
        histogram[d] += 1.0f;
    double sum = 0.0, covered = 0.0;
    for (std::size_t d = 1; d < histogram.size(); ++d) {
        sum += double(d) * histogram[d];
        covered += histogram[d];
    }
    ImGui::Text("largest depth %u, mean %.2f over %.0f pixels with fragments", deepest,
                covered > 0 ? sum / covered : 0.0, covered);
    std::vector<float> logged(histogram.size());
    for (std::size_t d = 0; d < histogram.size(); ++d)
        logged[d] = std::log10(1.0f + histogram[d]);
    ImGui::PlotHistogram("##dch", logged.data(), int(logged.size()), 0,
                         "log10(1 + pixels) by fragments per pixel", 0.0f, FLT_MAX,
                         ImVec2(ImGui::GetContentRegionAvail().x, 140));
    if (dch_job_ != source->last.job) {
        const Image& shown = source->last.frame.image;
        Image image(shown.width, shown.height);
        const float top = std::log2(1.0f + float(deepest));
        for (std::size_t i = 0; i < depth.size() && i < image.pixels.size(); ++i)
            image.pixels[i] = depth[i] == 0 ? glm::vec4(0, 0, 0, 1)
                                            : viridis(std::log2(1.0f + float(depth[i])) / top);
        dch_texture_->set(image, source->last.camera);
        dch_job_ = source->last.job;
    }
    const float side = std::min(ImGui::GetContentRegionAvail().x, 360.0f);
    ImGui::Image(reinterpret_cast<ImTextureID>(std::uintptr_t(dch_texture_->texture())),
                 ImVec2(side, side * float(dch_texture_->height()) /
                                  float(std::max(1, dch_texture_->width()))));
    ImGui::TextDisabled("log2 of the fragments per pixel on viridis (black: none)");
    ImGui::End();
}

} // namespace volfuse::viewer
