// volfuse-view: the window, its panes and panels, and the loop that ties the UI thread to the
// render worker (render_worker.hpp). The UI thread owns the GLFW window (OpenGL 3.3 core over
// GLX) and Dear ImGui; it never renders the scene itself: every change of camera, scene edit,
// renderer or split makes a RenderJob, and each finished pane frame is uploaded as a texture
// and shown, reprojected to the current camera while a newer one is on its way.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <volfuse/progressive.hpp>

#include "frame_log.hpp"
#include "pane_view.hpp"
#include "render_worker.hpp"
#include "scene_state.hpp"
#include "script.hpp"
#include "tf_editor.hpp"

struct GLFWwindow;

namespace volfuse::viewer {

// The pseudo-renderer of a pane that shows |pane 1 - pane 2| x 100 (difference_image()).
inline constexpr const char* kDifference = "difference";
inline constexpr double kDifferenceScale = 100.0;
inline constexpr int kMaxPanes = 4;
inline constexpr int kSidePanelWidth = 360; // pixels of the window left of the panes

struct ViewerOptions {
    std::string scene;         // a scene file, "demo", or empty (none yet)
    int width = 0, height = 0; // render size (both > 0), else the scene's
    int window_width = 1280, window_height = 800;
    int split = 1;                      // panes at the start
    std::vector<std::string> renderers; // per pane at the start (else chosen by content)
    std::string script;                 // events to play, then exit
    std::string screenshot;             // written at the end of the script
    std::string save_scene;             // the edited scene and camera, at the end of the script
    std::string log;                    // the timing log, at exit
    Spacing spacing = Spacing::Uniform; // of the progressive rungs below the last
};

class Viewer {
public:
    // Opens the window and starts the worker; throws GlError when there is no display or no
    // OpenGL 3.3 core context for the window, InputError for a bad script.
    explicit Viewer(ViewerOptions options);
    ~Viewer();
    // Runs until the window closes or the script ends; returns the exit code.
    int run();

    // Input (GLFW callbacks and the script both come here). Positions are window pixels.
    void on_mouse_button(int button, bool pressed, bool shift, double x, double y);
    void on_cursor(double x, double y);
    void on_scroll(double x, double y, double clicks);
    void on_key(int key);
    void on_drop(const std::string& path);

private:
    struct Pane {
        std::string renderer;
        std::unique_ptr<PaneTexture> texture;
        PaneFrame last; // the last frame shown (its image and depth complexity kept)
        bool has_frame = false;
        // A difference pane: the jobs of the two frames it was made from.
        std::pair<std::uint64_t, std::uint64_t> sources{0, 0};
    };
    enum class DragMode { None, Orbit, Pan, Zoom };

    // Layout, in window pixels (the framebuffer may be larger on high-DPI screens).
    PixelRect pane_area() const;
    PixelRect pane_cell(int pane, const PixelRect& area) const;
    void grid(int& columns, int& rows) const;

    void load(const std::string& path);
    void reset_panes();
    std::vector<std::string> drawable_renderers();
    void set_renderer(int pane, const std::string& name);
    void set_split(int panes);
    void set_camera(const Camera& camera);
    void submit_if_changed();
    void collect_results();
    void update_difference();
    bool up_to_date(int pane);
    bool refined();
    void draw_panes();
    void screenshot(const std::string& path);
    void save_scene(const std::string& path);
    void show_error(const std::string& message);
    bool step_script(); // false when the script has ended

    // panels.cpp
    void draw_ui();
    void side_panel();
    void scene_objects_panel();
    void stats_overlay();
    void pane_labels();
    void help_window();
    void file_dialog();
    void dch_window();
    void error_window();

    ViewerOptions options_;
    GLFWwindow* window_ = nullptr;
    std::unique_ptr<RenderWorker> worker_;
    std::unique_ptr<BillboardDrawer> billboard_;
    std::optional<SceneState> scene_;
    Camera camera_;
    std::array<Pane, kMaxPanes> panes_;
    int split_ = 1;
    std::uint64_t next_job_ = 1;
    std::uint64_t submitted_job_ = 0; // the newest job sent to the worker
    bool view_changed_ = false;       // something a job depends on changed since the last one
    bool moving_ = false;             // a drag is under way
    DragMode drag_ = DragMode::None;
    double drag_x_ = 0, drag_y_ = 0;
    double cursor_x_ = 0, cursor_y_ = 0;
    std::string error_; // shown in the window until dismissed or the next scene
    FrameLog log_;
    std::vector<ScriptEvent> script_;
    std::size_t script_next_ = 0;
    int script_frame_ = 0;
    double script_event_start_ms_ = -1;
    bool script_timed_out_ = false;
    int screenshots_ = 0;
    std::string window_shot_; // script: write the whole window after the next frame
    // Panels
    bool show_help_ = false, show_stats_ = true, show_dch_ = false, show_files_ = false;
    bool near_spacing_ = false; // the rungs below the last spaced near the eye (seed 001)
    Spacing spacing() const { return near_spacing_ ? Spacing::Near : Spacing::Uniform; }
    std::string file_dir_, file_name_, save_path_;
    int tf_volume_ = 0;
    std::vector<Histogram> histograms_; // per volume, over its window
    std::unique_ptr<PaneTexture> dch_texture_;
    std::uint64_t dch_job_ = 0;
};

} // namespace volfuse::viewer
