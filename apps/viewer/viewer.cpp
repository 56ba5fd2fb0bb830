// The viewer's window, its loop and the panes' life (viewer.hpp). Input handlers are in
// input.cpp, the ImGui panels in panels.cpp.
#include "viewer.hpp"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <epoxy/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <thread>

#include <volfuse/error.hpp>
#include <volfuse/image.hpp>
#include <volfuse/scene_writer.hpp>

namespace volfuse::viewer {

namespace {

double now_ms() {
    static const Clock::time_point start = Clock::now();
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

bool same_camera(const Camera& a, const Camera& b) {
    return a.projection == b.projection && a.eye == b.eye && a.target == b.target && a.up == b.up &&
           a.fov_y_deg == b.fov_y_deg && a.height == b.height;
}

Viewer* viewer_of(GLFWwindow* window) {
    return static_cast<Viewer*>(glfwGetWindowUserPointer(window));
}

void install_callbacks(GLFWwindow* window) {
    // Installed before ImGui's, which call these first and then take the event themselves.
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
        if (action == GLFW_PRESS && ImGui::GetIO().WantCaptureMouse)
            return;
        double x = 0, y = 0;
        glfwGetCursorPos(w, &x, &y);
        viewer_of(w)->on_mouse_button(button, action == GLFW_PRESS, (mods & GLFW_MOD_SHIFT) != 0, x,
                                      y);
    });
    glfwSetCursorPosCallback(
        window, [](GLFWwindow* w, double x, double y) { viewer_of(w)->on_cursor(x, y); });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
        if (ImGui::GetIO().WantCaptureMouse)
            return;
        double x = 0, y = 0;
        glfwGetCursorPos(w, &x, &y);
        viewer_of(w)->on_scroll(x, y, dy);
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        if (action == GLFW_RELEASE || ImGui::GetIO().WantCaptureKeyboard)
            return;
        viewer_of(w)->on_key(key);
    });
    glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
        if (count > 0)
            viewer_of(w)->on_drop(paths[0]);
    });
}

} // namespace

Viewer::Viewer(ViewerOptions options)
    : options_(std::move(options)), near_spacing_(options_.spacing == Spacing::Near) {
    if (!options_.script.empty())
        script_ = load_script(options_.script);
    glfwSetErrorCallback(
        [](int code, const char* text) { std::fprintf(stderr, "GLFW %d: %s\n", code, text); });
    if (!glfwInit())
        throw GlError("GLFW could not start: no display (set DISPLAY, use ssh -X, or run under "
                      "xvfb-run -a -s \"-screen 0 1280x1024x24\")");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(options_.window_width, options_.window_height, "volfuse-view",
                               nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw GlError("GLFW: no window with an OpenGL 3.3 core context on this display");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(script_.empty() ? 1 : 0);
    glfwSetWindowUserPointer(window_, this);
    install_callbacks(window_);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    billboard_ = std::make_unique<BillboardDrawer>();
    for (Pane& pane : panes_)
        pane.texture = std::make_unique<PaneTexture>();
    dch_texture_ = std::make_unique<PaneTexture>();
    worker_ = std::make_unique<RenderWorker>([] { glfwPostEmptyEvent(); });
    split_ = std::clamp(options_.split, 1, kMaxPanes);
    std::error_code ec;
    file_dir_ = std::filesystem::current_path(ec).string();
    if (!options_.scene.empty())
        load(options_.scene);
}

Viewer::~Viewer() {
    worker_.reset(); // the worker's renderers go first, on its own thread
    for (Pane& pane : panes_)
        pane.texture.reset();
    dch_texture_.reset();
    billboard_.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
}

// --- layout ---------------------------------------------------------------------------------

PixelRect Viewer::pane_area() const {
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    return {kSidePanelWidth, 0, std::max(1, w - kSidePanelWidth), std::max(1, h)};
}

void Viewer::grid(int& columns, int& rows) const {
    columns = split_ == 1 ? 1 : 2;
    rows = split_ <= 2 ? 1 : 2;
}

PixelRect Viewer::pane_cell(int pane, const PixelRect& area) const {
    int columns = 1, rows = 1;
    grid(columns, rows);
    const int col = pane % columns, row = pane / columns;
    const int w = area.width / columns, h = area.height / rows;
    return {area.x + col * w, area.y + row * h, w, h};
}

// --- scene and panes ------------------------------------------------------------------------

void Viewer::load(const std::string& path) {
    try {
        SceneState state = SceneState::load(path, options_.width, options_.height);
        scene_ = std::move(state);
    } catch (const std::exception& e) {
        show_error(e.what());
        return;
    }
    error_.clear();
    camera_ = scene_->loaded().camera;
    histograms_.assign(scene_->volumes.size(), {});
    tf_volume_ = 0;
    save_path_ = path == "demo"
                     ? "demo-edited.json"
                     : std::filesystem::path(path).replace_extension("").string() + "-edited.json";
    reset_panes();
}

std::vector<std::string> Viewer::drawable_renderers() {
    std::vector<std::string> out;
    if (!scene_)
        return out;
    const Scene& s = *scene_->edited();
    const bool meshes = !s.meshes.empty(), volumes = !s.volumes.empty();
    const bool convex = !meshes || default_renderer(s) == "cell-raycast";
    for (const std::string& name : renderer_names()) {
        if ((name == "raycast" && (meshes || !volumes)) ||
            (name == "adaptive" && (meshes || s.volumes.size() != 1)) ||
            ((name == "cell-raycast" || name == "cell-slice") && (!volumes || !convex)))
            continue;
        out.push_back(name);
    }
    return out;
}

void Viewer::reset_panes() {
    const std::vector<std::string> drawable = drawable_renderers();
    const Scene& s = scene_->loaded();
    const std::string primary =
        !s.render.renderer.empty() ? s.render.renderer : default_renderer(s);
    std::string secondary = primary;
    for (const char* name : {"cell-slice", "cell-raycast", "raycast", "abuffer"})
        if (name != primary && std::count(drawable.begin(), drawable.end(), name)) {
            secondary = name;
            break;
        }
    const std::array<std::string, kMaxPanes> defaults{primary, secondary, kDifference, kBspCells};
    for (int p = 0; p < kMaxPanes; ++p) {
        Pane& pane = panes_[std::size_t(p)];
        pane.renderer = std::size_t(p) < options_.renderers.size()
                            ? options_.renderers[std::size_t(p)]
                            : defaults[std::size_t(p)];
        pane.texture = std::make_unique<PaneTexture>();
        pane.last = PaneFrame{};
        pane.sources = {0, 0};
        pane.has_frame = false;
    }
    view_changed_ = true;
}

void Viewer::set_renderer(int pane, const std::string& name) {
    Pane& p = panes_[std::size_t(pane)];
    if (p.renderer == name)
        return;
    log_.renderer_switched(std::size_t(pane), p.renderer, name, next_job_);
    p.renderer = name;
    view_changed_ = true;
}

void Viewer::set_split(int panes) {
    split_ = std::clamp(panes, 1, kMaxPanes);
    view_changed_ = true;
}

void Viewer::set_camera(const Camera& camera) {
    camera_ = camera;
    view_changed_ = true;
}

void Viewer::show_error(const std::string& message) {
    error_ = message;
    std::fprintf(stderr, "volfuse-view: %s\n", message.c_str());
    log_.error_shown(message);
}

// Whether pane p shows the current view at its last rung (an error for it counts).
bool Viewer::up_to_date(int p) {
    const Pane& pane = panes_[std::size_t(p)];
    if (!scene_ || pane.renderer.empty())
        return true;
    if (!pane.has_frame || pane.last.renderer != pane.renderer ||
        pane.last.scene != scene_->edited() || !same_camera(pane.last.camera, camera_) ||
        pane.last.spacing != spacing())
        return false;
    return !pane.last.error.empty() || pane.last.rung + 1 >= pane.last.rungs;
}

void Viewer::submit_if_changed() {
    if (!scene_)
        return;
    bool stale = false;
    for (int p = 0; p < split_; ++p)
        stale = stale || (!up_to_date(p) && panes_[std::size_t(p)].renderer != kDifference);
    // Panes a job abandoned for a newer one, or a rung to climb: ask again once idle.
    if (stale && !worker_->busy())
        view_changed_ = true;
    if (!view_changed_)
        return;
    view_changed_ = false;
    RenderJob job;
    job.scene = scene_->edited();
    job.camera = camera_;
    job.moving = moving_;
    job.spacing = spacing();
    job.submitted = Clock::now();
    job.renderers.assign(std::size_t(split_), "");
    job.rungs.assign(std::size_t(split_), kFirstRung);
    for (int p = 0; p < split_; ++p) {
        const Pane& pane = panes_[std::size_t(p)];
        if (pane.renderer == kDifference || up_to_date(p))
            continue;
        job.renderers[std::size_t(p)] = pane.renderer;
        if (pane.has_frame && pane.last.error.empty() && pane.last.renderer == pane.renderer &&
            pane.last.scene == job.scene && same_camera(pane.last.camera, camera_) &&
            pane.last.spacing == job.spacing)
            job.rungs[std::size_t(p)] = long(pane.last.rung) + 1; // resting: climb a rung
    }
    if (std::all_of(job.renderers.begin(), job.renderers.end(),
                    [](const std::string& r) { return r.empty(); }))
        return;
    job.id = next_job_++;
    submitted_job_ = job.id;
    worker_->submit(std::move(job));
}

void Viewer::collect_results() {
    for (PaneFrame& frame : worker_->take_results()) {
        Pane& pane = panes_[frame.pane];
        if (frame.renderer != pane.renderer || (pane.has_frame && frame.job < pane.last.job))
            continue; // the pane has moved on
        const Clock::time_point start = Clock::now();
        if (frame.error.empty())
            pane.texture->set(frame.frame.image, frame.camera);
        glFinish(); // the upload's cost, not its deferral, in the log
        log_.frame_shown(frame,
                         std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        pane.last = std::move(frame);
        pane.has_frame = true;
    }
    update_difference();
}

void Viewer::update_difference() {
    // The first two panes that are not difference panes are its sources.
    std::vector<int> sources;
    for (int p = 0; p < split_ && sources.size() < 2; ++p)
        if (panes_[std::size_t(p)].renderer != kDifference)
            sources.push_back(p);
    for (int p = 0; p < split_; ++p) {
        Pane& pane = panes_[std::size_t(p)];
        if (pane.renderer != kDifference)
            continue;
        PaneFrame frame;
        frame.renderer = kDifference;
        if (sources.size() < 2) {
            frame.error = "the difference needs two other panes";
            frame.scene = scene_ ? scene_->edited() : nullptr;
            frame.camera = camera_;
        } else {
            const Pane& a = panes_[std::size_t(sources[0])];
            const Pane& b = panes_[std::size_t(sources[1])];
            // A pair of one view (the panes may come from different jobs: a job skips the
            // panes that already show its view).
            if (!a.has_frame || !b.has_frame || a.last.scene != b.last.scene ||
                !same_camera(a.last.camera, b.last.camera))
                continue;
            const std::pair<std::uint64_t, std::uint64_t> made_from{a.last.job, b.last.job};
            if (pane.has_frame && pane.sources == made_from)
                continue; // made already
            pane.sources = made_from;
            frame.job = std::max(a.last.job, b.last.job);
            frame.scene = a.last.scene;
            frame.camera = a.last.camera;
            // Final once both sources are at their last rungs.
            const bool final = a.last.rung + 1 >= a.last.rungs && b.last.rung + 1 >= b.last.rungs;
            frame.rung = 0;
            frame.rungs = final ? 1 : 2;
            if (!a.last.error.empty() || !b.last.error.empty()) {
                frame.error = "a source pane has no image";
            } else {
                const Clock::time_point start = Clock::now();
                frame.frame.image =
                    difference_image(a.last.frame.image, b.last.frame.image, kDifferenceScale);
                const ImageDifference d = compare_images(a.last.frame.image, b.last.frame.image);
                frame.frame.stats.wall_ms =
                    std::chrono::duration<double, std::milli>(Clock::now() - start).count();
                frame.frame.stats.gpu_ms = d.psnr_db; // shown as the PSNR of the pair
                pane.texture->set(frame.frame.image, frame.camera);
            }
        }
        pane.last = std::move(frame);
        pane.has_frame = true;
    }
}

bool Viewer::refined() {
    if (!scene_)
        return true;
    if (view_changed_)
        return false;
    for (int p = 0; p < split_; ++p)
        if (!up_to_date(p))
            return false;
    return true;
}

// --- drawing --------------------------------------------------------------------------------

void Viewer::draw_panes() {
    int fb_w = 0, fb_h = 0, win_w = 1, win_h = 1;
    glfwGetFramebufferSize(window_, &fb_w, &fb_h);
    glfwGetWindowSize(window_, &win_w, &win_h);
    const double sx = double(fb_w) / std::max(1, win_w), sy = double(fb_h) / std::max(1, win_h);
    glViewport(0, 0, fb_w, fb_h);
    glClearColor(0.12f, 0.12f, 0.13f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!scene_)
        return;
    const Scene& s = scene_->loaded();
    const glm::vec4 background(s.background);
    const PixelRect area = pane_area();
    for (int p = 0; p < split_; ++p) {
        const PixelRect r = fit_rect(pane_cell(p, area), double(s.width) / s.height);
        const PixelRect scaled{int(r.x * sx), int(r.y * sy), int(r.width * sx), int(r.height * sy)};
        billboard_->draw(*panes_[std::size_t(p)].texture, camera_, scaled, fb_h, background);
    }
}

void Viewer::screenshot(const std::string& path) {
    if (!scene_) {
        show_error("no scene to take a screenshot of (" + path + " not written)");
        return;
    }
    const Scene& s = scene_->loaded();
    int columns = 1, rows = 1;
    grid(columns, rows);
    const int w = s.width, h = s.height;
    OffscreenTarget target(columns * w, rows * h);
    target.bind();
    glViewport(0, 0, columns * w, rows * h);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int p = 0; p < split_; ++p) {
        const PixelRect rect{(p % columns) * w, (p / columns) * h, w, h};
        billboard_->draw(*panes_[std::size_t(p)].texture, camera_, rect, rows * h,
                         glm::vec4(s.background));
    }
    const Image image = read_framebuffer({0, 0, columns * w, rows * h}, rows * h);
    OffscreenTarget::unbind();
    try {
        write_png(path, image);
        std::fprintf(stderr, "volfuse-view: wrote %s (%dx%d)\n", path.c_str(), image.width,
                     image.height);
    } catch (const std::exception& e) {
        show_error(e.what());
    }
}

void Viewer::save_scene(const std::string& path) {
    if (!scene_) {
        show_error("no scene to save (" + path + " not written)");
        return;
    }
    Scene s = *scene_->edited();
    s.camera = camera_;
    if (panes_[0].renderer != kDifference && panes_[0].renderer != kBspCells)
        s.render.renderer = panes_[0].renderer;
    try {
        volfuse::save_scene(s, path);
        std::fprintf(stderr, "volfuse-view: saved %s\n", path.c_str());
    } catch (const std::exception& e) {
        show_error(e.what());
    }
}

// --- the loop -------------------------------------------------------------------------------

bool Viewer::step_script() {
    if (script_next_ >= script_.size())
        return false;
    const ScriptEvent& e = script_[script_next_];
    const double now = now_ms();
    if (script_event_start_ms_ < 0) {
        script_event_start_ms_ = now;
        script_frame_ = 0;
    }
    const PixelRect area = pane_area();
    const glm::dvec2 origin(area.x, area.y);
    bool done = true;
    switch (e.kind) {
    case ScriptEvent::Kind::Drag: {
        const glm::dvec2 a = origin + e.from, b = origin + e.to;
        if (script_frame_ == 0) {
            on_cursor(a.x, a.y);
            on_mouse_button(e.button, true, e.shift, a.x, a.y);
            done = false;
        } else if (script_frame_ <= e.frames) {
            const glm::dvec2 p = a + (b - a) * (double(script_frame_) / e.frames);
            on_cursor(p.x, p.y);
            done = false;
        } else {
            on_mouse_button(e.button, false, e.shift, b.x, b.y);
        }
        ++script_frame_;
        break;
    }
    case ScriptEvent::Kind::Scroll:
        on_scroll(origin.x + e.from.x, origin.y + e.from.y, e.clicks);
        break;
    case ScriptEvent::Kind::Key:
        on_key(script_key(e.text));
        break;
    case ScriptEvent::Kind::WaitUntilRefined:
        done = refined();
        if (!done && now - script_event_start_ms_ > e.ms) {
            show_error(e.where + ": not refined after " + std::to_string(int(e.ms)) + " ms");
            script_timed_out_ = true;
            done = true;
        }
        break;
    case ScriptEvent::Kind::Renderer:
        set_renderer(e.number, e.text);
        split_ = std::max(split_, e.number + 1);
        break;
    case ScriptEvent::Kind::Split:
        set_split(e.number);
        break;
    case ScriptEvent::Kind::Wait:
        done = now - script_event_start_ms_ >= e.ms;
        break;
    case ScriptEvent::Kind::Load:
        load(e.text);
        break;
    case ScriptEvent::Kind::Screenshot:
        screenshot(e.text);
        break;
    case ScriptEvent::Kind::WindowScreenshot:
        window_shot_ = e.text; // read back after the next frame is drawn
        break;
    case ScriptEvent::Kind::SaveScene:
        save_scene(e.text);
        break;
    case ScriptEvent::Kind::Show:
        (e.text == "dch"     ? show_dch_
         : e.text == "help"  ? show_help_
         : e.text == "files" ? show_files_
                             : show_stats_) ^= true;
        break;
    }
    if (done) {
        ++script_next_;
        script_event_start_ms_ = -1;
    }
    return true;
}

int Viewer::run() {
    const bool scripted = !options_.script.empty();
    while (!glfwWindowShouldClose(window_)) {
        const Clock::time_point frame_start = Clock::now();
        if (scripted)
            glfwPollEvents();
        else
            glfwWaitEventsTimeout(moving_ || worker_->busy() ? 0.03 : 0.5);
        collect_results();
        if (scripted && !step_script())
            break;
        submit_if_changed();

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        draw_ui();
        ImGui::Render();
        draw_panes();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (!window_shot_.empty()) {
            int fb_w = 0, fb_h = 0;
            glfwGetFramebufferSize(window_, &fb_w, &fb_h);
            try {
                write_png(window_shot_, read_framebuffer({0, 0, fb_w, fb_h}, fb_h));
            } catch (const std::exception& e) {
                show_error(e.what());
            }
            window_shot_.clear();
        }
        glfwSwapBuffers(window_);
        log_.ui_frame();
        if (scripted) // about 60 window frames a second, as with vsync
            std::this_thread::sleep_until(frame_start + std::chrono::milliseconds(16));
    }
    int code = 0;
    if (scripted) {
        if (!options_.screenshot.empty())
            screenshot(options_.screenshot);
        if (!options_.save_scene.empty())
            save_scene(options_.save_scene);
        if (script_timed_out_)
            code = 5; // not 4: the CLI's internal errors
    }
    if (!options_.log.empty()) {
        log_.set_info(scene_ ? scene_->path() : options_.scene, worker_->device());
        try {
            log_.write(options_.log);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "volfuse-view: %s\n", e.what());
            code = 1;
        }
    }
    return code;
}

} // namespace volfuse::viewer
