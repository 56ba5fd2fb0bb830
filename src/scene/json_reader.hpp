// Validated reading of JSON values for the scene loader. Every value carries its JSON path
// ("volumes[1].transfer_function.points[3]") and the file it came from, so every failure can
// throw an InputError of the form "FILE: PATH: expected ..., got ...".
#pragma once

#include <glm/glm.hpp>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace volfuse::scene {

// Parses JSON text strictly: syntax errors name FILE:LINE:COLUMN, duplicate keys are errors
// naming their path. Throws InputError.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

// "parent.key" (or "key" at the top level) and "parent[index]".
std::string json_child_path(const std::string& parent, const std::string& key);
std::string json_index_path(const std::string& parent, std::size_t index);

// A JSON value with its path. Refers to the json value and the file name; both must outlive it.
class JsonValue {
public:
    JsonValue(const nlohmann::json& json, std::string path, const std::string& file)
        : json_(&json), path_(std::move(path)), file_(&file) {}

    const nlohmann::json& json() const { return *json_; }
    const std::string& path() const { return path_; }
    const std::string& file() const { return *file_; }

    // Throws InputError("FILE", "PATH: what").
    [[noreturn]] void fail(const std::string& what) const;
    // "expected WHAT, got TYPE" (TYPE is the JSON type name).
    [[noreturn]] void fail_expected(const std::string& what) const;
    // The value as JSON text, for "got ..." in messages: numbers as the file wrote them up to
    // notation (a float keeps its decimal point, 16.0 prints "16.0"; every double is printed
    // with the digits that read back to it), strings quoted.
    std::string written() const;

    // Numbers: failures say "got " written().
    double number() const;
    // A number in [lo, hi]; `open_lo`/`open_hi` make that end exclusive.
    double number_in(double lo, double hi, bool open_lo = false, bool open_hi = false) const;
    long long integer() const;
    long long integer_in(long long lo, long long hi) const;
    bool boolean() const;
    std::string string() const; // any string
    std::string non_empty_string() const;
    // An array of exactly `count` numbers; `what` names them in messages ("[x, y, z]").
    std::vector<double> numbers(std::size_t count, const std::string& what) const;
    glm::dvec3 vec3() const;
    std::vector<JsonValue> elements() const; // fails unless an array

private:
    const nlohmann::json* json_;
    std::string path_;
    const std::string* file_;
};

// A JSON object whose keys must all be among `known`; an unknown key fails at construction,
// naming the key and listing the known ones.
class JsonObject {
public:
    JsonObject(const JsonValue& value, std::initializer_list<const char*> known);

    const JsonValue& value() const { return value_; }
    bool has(const std::string& key) const;
    std::optional<JsonValue> get(const std::string& key) const;
    JsonValue require(const std::string& key) const; // fails naming the missing key

private:
    JsonValue value_;
};

} // namespace volfuse::scene
