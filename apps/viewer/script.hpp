// Scripted sessions (--script events.json): a JSON list of events played into the window one
// UI frame at a time, through the same handlers as the mouse and keyboard, so a test drives
// the real viewer without a person. Positions are pixels of the pane area (the window right
// of the side panel), origin top-left. Events:
//   {"drag": {"from": [x, y], "to": [x, y], "button": "left"|"middle"|"right",
//             "frames": 10, "shift": false}}   press, move over `frames` frames, release
//   {"scroll": {"at": [x, y], "clicks": 1}}     wheel clicks (positive: zoom in)
//   {"key": "R"}                                 left right up down plus minus R S 1-4 F1
//   {"wait_until_refined": {"timeout_ms": 120000}}  every pane shows the newest view at its
//                                                last rung (or true for the default timeout)
//   {"renderer": {"pane": 0, "name": "cell-slice"}}
//   {"split": 4}                                 panes 1 .. 4
//   {"wait_ms": 500}
//   {"load": "scene.json"}   {"screenshot": "out.png"}   {"save_scene": "out.json"}
//   {"window_screenshot": "window.png"}          the whole window, panels included
//   {"show": "dch"}                              toggles a window: dch, help, stats, files
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace volfuse::viewer {

struct ScriptEvent {
    enum class Kind {
        Drag,
        Scroll,
        Key,
        WaitUntilRefined,
        Renderer,
        Split,
        Wait,
        Load,
        Screenshot,
        WindowScreenshot,
        SaveScene,
        Show
    };
    Kind kind = Kind::Wait;
    std::string where;             // "events.json: [3]" for messages
    glm::dvec2 from{0.0}, to{0.0}; // drag; scroll: `from`
    int button = 0;                // GLFW_MOUSE_BUTTON_LEFT, _RIGHT (1), _MIDDLE (2)
    int frames = 10;               // drag
    bool shift = false;            // drag
    double clicks = 0.0;           // scroll
    std::string text;              // key name, renderer name, file
    int number = 0;                // renderer: pane; split: panes
    double ms = 0.0;               // wait, wait_until_refined's timeout
};

// Throws InputError naming the file and the event for anything not described above.
std::vector<ScriptEvent> load_script(const std::filesystem::path& path);

// The GLFW key code of a script key name, or -1.
int script_key(const std::string& name);

} // namespace volfuse::viewer
