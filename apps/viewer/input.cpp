// Mouse and keyboard (viewer.hpp): left drag orbits, middle or shift+left drag pans, right
// drag and the wheel zoom; arrows orbit by 5 degrees, + and - zoom, R resets the camera, S
// takes a screenshot, 1-4 choose the panes, F1 shows the help. A drag's camera moves are
// "moving" jobs (progressive: the first rung within the drag budget).
#include <GLFW/glfw3.h>
#include <cmath>
#include <cstdio>

#include "orbit.hpp"
#include "viewer.hpp"

namespace volfuse::viewer {

namespace {

constexpr double kDegreesPerPixel = 0.4;
constexpr double kKeyDegrees = 5.0;
constexpr double kZoomPerClick = 0.9;   // wheel click or + key: distance times this
constexpr double kZoomPerPixel = 0.005; // right drag: exp(pixels * this)

bool inside(const PixelRect& r, double x, double y) {
    return x >= r.x && y >= r.y && x < r.x + r.width && y < r.y + r.height;
}

} // namespace

void Viewer::on_mouse_button(int button, bool pressed, bool shift, double x, double y) {
    if (pressed) {
        if (!scene_ || !inside(pane_area(), x, y) || drag_ != DragMode::None)
            return;
        if (button == GLFW_MOUSE_BUTTON_LEFT)
            drag_ = shift ? DragMode::Pan : DragMode::Orbit;
        else if (button == GLFW_MOUSE_BUTTON_MIDDLE)
            drag_ = DragMode::Pan;
        else if (button == GLFW_MOUSE_BUTTON_RIGHT)
            drag_ = DragMode::Zoom;
        drag_x_ = x;
        drag_y_ = y;
        return;
    }
    if (drag_ == DragMode::None)
        return;
    drag_ = DragMode::None;
    if (moving_) {
        // The view rests: nothing to ask for when the drag's last job draws it at its last
        // rung; otherwise (progressive) submit_if_changed() climbs once the worker is idle.
        moving_ = false;
        log_.drag_ended();
    }
}

void Viewer::on_cursor(double x, double y) {
    cursor_x_ = x;
    cursor_y_ = y;
    if (drag_ == DragMode::None || !scene_)
        return;
    const double dx = x - drag_x_, dy = y - drag_y_;
    drag_x_ = x;
    drag_y_ = y;
    if (dx == 0.0 && dy == 0.0)
        return;
    const Scene& s = scene_->loaded();
    const double image_height =
        fit_rect(pane_cell(0, pane_area()), double(s.width) / s.height).height;
    switch (drag_) {
    case DragMode::Orbit:
        set_camera(orbit_camera(camera_, dx * kDegreesPerPixel, dy * kDegreesPerPixel));
        break;
    case DragMode::Pan:
        set_camera(pan_camera(camera_, dx / image_height, -dy / image_height));
        break;
    case DragMode::Zoom:
        set_camera(zoom_camera(camera_, std::exp(dy * kZoomPerPixel)));
        break;
    case DragMode::None:
        break;
    }
    moving_ = true;
    log_.drag_moved(next_job_);
}

void Viewer::on_scroll(double x, double y, double clicks) {
    if (!scene_ || !inside(pane_area(), x, y))
        return;
    set_camera(zoom_camera(camera_, std::pow(kZoomPerClick, clicks)));
}

void Viewer::on_key(int key) {
    if (key == GLFW_KEY_F1) {
        show_help_ = !show_help_;
        return;
    }
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_4) {
        set_split(key - GLFW_KEY_1 + 1);
        return;
    }
    if (!scene_)
        return;
    switch (key) {
    case GLFW_KEY_LEFT:
        set_camera(orbit_camera(camera_, -kKeyDegrees, 0.0));
        break;
    case GLFW_KEY_RIGHT:
        set_camera(orbit_camera(camera_, kKeyDegrees, 0.0));
        break;
    case GLFW_KEY_UP:
        set_camera(orbit_camera(camera_, 0.0, -kKeyDegrees));
        break;
    case GLFW_KEY_DOWN:
        set_camera(orbit_camera(camera_, 0.0, kKeyDegrees));
        break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
        set_camera(zoom_camera(camera_, kZoomPerClick));
        break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
        set_camera(zoom_camera(camera_, 1.0 / kZoomPerClick));
        break;
    case GLFW_KEY_R:
        set_camera(scene_->loaded().camera);
        break;
    case GLFW_KEY_S: {
        char name[64];
        std::snprintf(name, sizeof name, "volfuse-view-%03d.png", ++screenshots_);
        screenshot(name);
        break;
    }
    default:
        break;
    }
}

void Viewer::on_drop(const std::string& path) {
    load(path);
}

} // namespace volfuse::viewer
