// Reading a script of events (script.hpp).
#include "script.hpp"

#include <GLFW/glfw3.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <volfuse/error.hpp>

namespace volfuse::viewer {

namespace {

using Json = nlohmann::json;

glm::dvec2 point(const Json& v, const std::string& where) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
        throw InputError(where, "expected [x, y] in pixels of the pane area");
    return {v[0].get<double>(), v[1].get<double>()};
}

const Json& member(const Json& o, const char* key, const std::string& where) {
    if (!o.is_object() || !o.contains(key))
        throw InputError(where, std::string("expected the key \"") + key + "\"");
    return o[key];
}

ScriptEvent parse_event(const Json& e, const std::string& where) {
    if (!e.is_object() || e.size() != 1)
        throw InputError(where, "expected an object with one key: drag, scroll, key, "
                                "wait_until_refined, renderer, split, wait_ms, load, "
                                "screenshot, window_screenshot, save_scene or show");
    const std::string name = e.begin().key();
    const Json& v = e.begin().value();
    const std::string at = where + "." + name;
    ScriptEvent out;
    out.where = at;
    if (name == "drag") {
        out.kind = ScriptEvent::Kind::Drag;
        out.from = point(member(v, "from", at), at + ".from");
        out.to = point(member(v, "to", at), at + ".to");
        const std::string button = v.value("button", "left");
        if (button == "left")
            out.button = GLFW_MOUSE_BUTTON_LEFT;
        else if (button == "middle")
            out.button = GLFW_MOUSE_BUTTON_MIDDLE;
        else if (button == "right")
            out.button = GLFW_MOUSE_BUTTON_RIGHT;
        else
            throw InputError(at + ".button", "expected left, middle or right");
        out.frames = v.value("frames", 10);
        if (out.frames < 1)
            throw InputError(at + ".frames", "expected at least 1");
        out.shift = v.value("shift", false);
    } else if (name == "scroll") {
        out.kind = ScriptEvent::Kind::Scroll;
        out.from = point(member(v, "at", at), at + ".at");
        out.clicks = member(v, "clicks", at).get<double>();
    } else if (name == "key") {
        out.kind = ScriptEvent::Kind::Key;
        out.text = v.get<std::string>();
        if (script_key(out.text) < 0)
            throw InputError(at, "unknown key \"" + out.text +
                                     "\" (expected left, right, up, down, plus, minus, R, S, "
                                     "1, 2, 3, 4 or F1)");
    } else if (name == "wait_until_refined") {
        out.kind = ScriptEvent::Kind::WaitUntilRefined;
        out.ms = v.is_object() ? v.value("timeout_ms", 120000.0) : 120000.0;
    } else if (name == "renderer") {
        out.kind = ScriptEvent::Kind::Renderer;
        out.number = v.value("pane", 0);
        out.text = member(v, "name", at).get<std::string>();
        if (out.number < 0 || out.number > 3)
            throw InputError(at + ".pane", "expected 0 .. 3");
    } else if (name == "split") {
        out.kind = ScriptEvent::Kind::Split;
        out.number = v.get<int>();
        if (out.number < 1 || out.number > 4)
            throw InputError(at, "expected 1 .. 4 panes");
    } else if (name == "wait_ms") {
        out.kind = ScriptEvent::Kind::Wait;
        out.ms = v.get<double>();
    } else if (name == "load" || name == "screenshot" || name == "save_scene" ||
               name == "window_screenshot") {
        out.kind = name == "load"                ? ScriptEvent::Kind::Load
                   : name == "screenshot"        ? ScriptEvent::Kind::Screenshot
                   : name == "window_screenshot" ? ScriptEvent::Kind::WindowScreenshot
                                                 : ScriptEvent::Kind::SaveScene;
        out.text = v.get<std::string>();
    } else if (name == "show") {
        out.kind = ScriptEvent::Kind::Show;
        out.text = v.get<std::string>();
        if (out.text != "dch" && out.text != "help" && out.text != "stats" && out.text != "files")
            throw InputError(at, "expected dch, help, stats or files");
    } else {
        throw InputError(where, "unknown event \"" + name + "\"");
    }
    return out;
}

} // namespace

int script_key(const std::string& name) {
    if (name == "left")
        return GLFW_KEY_LEFT;
    if (name == "right")
        return GLFW_KEY_RIGHT;
    if (name == "up")
        return GLFW_KEY_UP;
    if (name == "down")
        return GLFW_KEY_DOWN;
    if (name == "plus")
        return GLFW_KEY_EQUAL;
    if (name == "minus")
        return GLFW_KEY_MINUS;
    if (name == "R" || name == "r")
        return GLFW_KEY_R;
    if (name == "S" || name == "s")
        return GLFW_KEY_S;
    if (name == "F1")
        return GLFW_KEY_F1;
    if (name.size() == 1 && name[0] >= '1' && name[0] <= '4')
        return GLFW_KEY_1 + (name[0] - '1');
    return -1;
}

std::vector<ScriptEvent> load_script(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in)
        throw InputError(path.string(), "cannot open the script");
    std::stringstream text;
    text << in.rdbuf();
    Json doc;
    try {
        doc = Json::parse(text.str());
    } catch (const Json::exception& e) {
        throw InputError(path.string(), std::string("invalid JSON: ") + e.what());
    }
    if (!doc.is_array())
        throw InputError(path.string(), "expected a JSON list of events");
    std::vector<ScriptEvent> events;
    for (std::size_t i = 0; i < doc.size(); ++i) {
        const std::string where = path.string() + ": [" + std::to_string(i) + "]";
        try {
            events.push_back(parse_event(doc[i], where));
        } catch (const Json::exception& e) {
            throw InputError(where, std::string("wrong type: ") + e.what());
        }
    }
    return events;
}

} // namespace volfuse::viewer
