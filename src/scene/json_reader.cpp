// Validated JSON reading for the scene loader (see json_reader.hpp).
#include "json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>

#include <volfuse/error.hpp>

namespace volfuse::scene {

std::string json_child_path(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
}

std::string json_index_path(const std::string& parent, std::size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

namespace {

// Where the parser is, for naming duplicate keys: one frame per open object or array.
struct ParseFrame {
    bool is_array = false;
    std::string key;            // objects: the key being read
    std::size_t index = 0;      // arrays: elements seen so far
    std::set<std::string> keys; // objects: keys seen so far
};

std::string frames_path(const std::vector<ParseFrame>& frames) {
    // frames[0] is the top-level value; each later frame is an element of the one before.
    std::string path;
    for (std::size_t f = 0; f + 1 < frames.size(); ++f)
        path = frames[f].is_array ? json_index_path(path, frames[f].index - 1)
                                  : json_child_path(path, frames[f].key);
    return path;
}

// "line L, column C" of the 1-based byte position `byte` in `text`.
std::string line_column(const std::string& text, std::size_t byte) {
    const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

} // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
    std::vector<ParseFrame> frames;
    auto enter_element = [&frames] {
        if (!frames.empty() && frames.back().is_array)
            ++frames.back().index;
    };
    using Event = nlohmann::json::parse_event_t;
    auto callback = [&](int, Event event, nlohmann::json& parsed) {
        switch (event) {
        case Event::object_start:
        case Event::array_start:
            enter_element();
            frames.push_back(ParseFrame{event == Event::array_start, {}, 0, {}});
            break;
        case Event::key: {
            ParseFrame& frame = frames.back();
            frame.key = parsed.get<std::string>();
            if (!frame.keys.insert(frame.key).second) {
                frames.push_back({}); // so frames_path includes the key itself
                throw InputError(file, frames_path(frames) + ": duplicate key");
            }
            break;
        }
        case Event::value:
            enter_element();
            break;
        case Event::object_end:
        case Event::array_end:
            frames.pop_back();
            break;
        }
        return true;
    };
    try {
        return nlohmann::json::parse(text, callback);
    } catch (const nlohmann::json::parse_error& e) {
        // e.what() is "[json.exception.parse_error.N] parse error at line L, column C: WHAT".
        std::string what = e.what();
        const std::size_t colon = what.find(": ");
        if (colon != std::string::npos)
            what = what.substr(colon + 2);
        throw InputError(file + ":" + line_column(text, e.byte), "invalid JSON: " + what);
    } catch (const nlohmann::json::out_of_range& e) {
        // A number past the doubles' range (1e999): error 406, "number overflow parsing
        // '1e999'", which has no position; the frames name the value being read.
        const std::string what = e.what();
        const std::size_t open = what.find('\''), close = what.rfind('\'');
        std::string number =
            open < close ? what.substr(open + 1, close - open - 1) : std::string("a number");
        if (number.size() > 40)
            number = number.substr(0, 40) + "...";
        enter_element();
        frames.push_back({});
        const std::string path = frames_path(frames);
        throw InputError(file, (path.empty() ? std::string("top level") : path) +
                                   ": expected a number within +-1.8e308, got " + number);
    }
}

void JsonValue::fail(const std::string& what) const {
    throw InputError(*file_, (path_.empty() ? std::string("top level") : path_) + ": " + what);
}

void JsonValue::fail_expected(const std::string& what) const {
    fail("expected " + what + ", got " + std::string(json_->type_name()));
}

double JsonValue::number() const {
    if (!json_->is_number())
        fail_expected("a number");
    return json_->get<double>();
}

namespace {

// A bound of a range in a message ("0", "180", "0.5").
std::string format_number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

std::string JsonValue::written() const {
    return json_->dump();
}

double JsonValue::number_in(double lo, double hi, bool open_lo, bool open_hi) const {
    const double v = number();
    const bool below = open_lo ? !(v > lo) : !(v >= lo);
    const bool above = open_hi ? !(v < hi) : !(v <= hi);
    if (below || above) {
        std::string range;
        if (std::isinf(hi))
            range = open_lo ? "> " + format_number(lo) : ">= " + format_number(lo);
        else
            range = "in " + std::string(open_lo ? "(" : "[") + format_number(lo) + ", " +
                    format_number(hi) + (open_hi ? ")" : "]");
        fail("expected a number " + range + ", got " + written());
    }
    return v;
}

long long JsonValue::integer() const {
    constexpr long long kMax = std::numeric_limits<long long>::max();
    if (json_->is_number_unsigned() && json_->get<std::uint64_t>() > std::uint64_t(kMax))
        fail("expected an integer of at most " + std::to_string(kMax) + ", got " + written());
    if (json_->is_number_integer())
        return json_->get<long long>();
    if (json_->is_number())
        fail("expected an integer, got " + written()); // 16.0 stays "16.0", 1e3 is "1000.0"
    fail_expected("an integer");
}

long long JsonValue::integer_in(long long lo, long long hi) const {
    const auto out_of_range = [&] {
        fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
             "], got " + written());
    };
    // Checked before integer() so that a value past long long still gets the range.
    if (json_->is_number_unsigned() && (hi < 0 || json_->get<std::uint64_t>() > std::uint64_t(hi)))
        out_of_range();
    const long long v = integer();
    if (v < lo || v > hi)
        out_of_range();
    return v;
}

bool JsonValue::boolean() const {
    if (!json_->is_boolean())
        fail_expected("true or false");
    return json_->get<bool>();
}

std::string JsonValue::string() const {
    if (!json_->is_string())
        fail_expected("a string");
    return json_->get<std::string>();
}

std::string JsonValue::non_empty_string() const {
    std::string s = string();
    if (s.empty())
        fail("expected a non-empty string");
    return s;
}

std::vector<double> JsonValue::numbers(std::size_t count, const std::string& what) const {
    const std::string expected = std::to_string(count) + " numbers " + what;
    if (!json_->is_array())
        fail_expected(expected);
    if (json_->size() != count)
        fail("expected " + expected + ", got " + std::to_string(json_->size()) +
             (json_->size() == 1 ? " element" : " elements"));
    std::vector<double> out;
    for (const JsonValue& e : elements())
        out.push_back(e.number());
    return out;
}

glm::dvec3 JsonValue::vec3() const {
    const std::vector<double> v = numbers(3, "[x, y, z]");
    return {v[0], v[1], v[2]};
}

std::vector<JsonValue> JsonValue::elements() const {
    if (!json_->is_array())
        fail_expected("an array");
    std::vector<JsonValue> out;
    for (std::size_t i = 0; i < json_->size(); ++i)
        out.emplace_back((*json_)[i], json_index_path(path_, i), *file_);
    return out;
}

JsonObject::JsonObject(const JsonValue& value, std::initializer_list<const char*> known)
    : value_(value) {
    if (!value.json().is_object())
        value.fail_expected("an object");
    for (const auto& item : value.json().items()) {
        const bool is_known =
            std::any_of(known.begin(), known.end(), [&](const char* k) { return item.key() == k; });
        if (!is_known) {
            std::string list;
            for (const char* k : known)
                list += (list.empty() ? "" : ", ") + std::string(k);
            JsonValue(item.value(), json_child_path(value.path(), item.key()), value.file())
                .fail("unknown key (expected one of: " + list + ")");
        }
    }
}

bool JsonObject::has(const std::string& key) const {
    return value_.json().contains(key);
}

std::optional<JsonValue> JsonObject::get(const std::string& key) const {
    auto it = value_.json().find(key);
    if (it == value_.json().end())
        return std::nullopt;
    return JsonValue(*it, json_child_path(value_.path(), key), value_.file());
}

JsonValue JsonObject::require(const std::string& key) const {
    std::optional<JsonValue> v = get(key);
    if (!v)
        value_.fail("missing required key \"" + key + "\"");
    return *v;
}

} // namespace volfuse::scene
