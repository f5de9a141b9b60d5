#include "scene/json_reader.h"

#include <cmath>
#include <set>
#include <vector>

#include <fmt/format.h>

namespace spectrace {

namespace {

// Where the parser is, as a JSON pointer: one frame per open object or array.
class PointerTracker {
public:
    std::string pointer() const {
        std::string out;
        for (const Frame& f : frames_) {
            if (f.object && f.key.empty() && f.keys.empty()) continue;
            out += "/" + (f.object ? escape(f.key) : std::to_string(f.index));
        }
        return out.empty() ? "/" : out;
    }

    // Returns the duplicate key's pointer, or "" when the key is new.
    std::string on_event(nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
        using E = nlohmann::json::parse_event_t;
        switch (event) {
        case E::object_start: frames_.push_back({true}); break;
        case E::array_start: frames_.push_back({false}); break;
        case E::key: {
            Frame& f = frames_.back();
            f.key = parsed.get<std::string>();
            if (!f.keys.insert(f.key).second) return pointer();
            break;
        }
        case E::object_end:
        case E::array_end:
            frames_.pop_back();
            element_done();
            break;
        case E::value: element_done(); break;
        }
        return "";
    }

private:
    struct Frame {
        bool object = false;
        std::set<std::string> keys;
        std::string key;
        std::size_t index = 0;
    };
    void element_done() {
        if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
    }
    static std::string escape(const std::string& key) {
        std::string out;
        for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
        return out;
    }
    std::vector<Frame> frames_;
};

}  // namespace

nlohmann::json parse_json(const std::string& text, const std::string& file) {
    // nlohmann's parser takes a NUL byte for the end of the text: what follows one would be ignored.
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
        throw InputError(fmt::format("{}: /: expected JSON text, found a NUL byte at offset {}", file, nul));
    PointerTracker where;
    try {
        return nlohmann::json::parse(text, [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
            const std::string duplicate = where.on_event(event, parsed);
            if (!duplicate.empty())
                throw InputError(fmt::format("{}: {}: expected each key once in an object (\"{}\" is given again)", file,
                                             duplicate, parsed.get<std::string>()));
            return true;
        });
    } catch (const nlohmann::json::out_of_range& e) {
        throw InputError(fmt::format("{}: {}: expected a number within double range ({})", file, where.pointer(), e.what()));
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: {}: expected valid JSON ({})", file, where.pointer(), e.what()));
    }
}

namespace {

// JSON pointer escaping (RFC 6901) so the reported path is a valid pointer.
std::string escape_key(std::string_view key) {
    std::string out;
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

std::string format_bound(double v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return fmt::format("{}", v);
}

}  // namespace

void JsonReader::fail(std::string_view expected) const {
    throw InputError(fmt::format("{}: {}: expected {}, got {}", file_, path_or_root(), expected, type_name()));
}

std::string JsonReader::type_name() const {
    const auto& v = *value_;
    if (v.is_null()) return "null";
    if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
    if (v.is_number()) return fmt::format("{}", v.get<double>());
    if (v.is_string()) return fmt::format("\"{}\"", v.get<std::string>());
    if (v.is_array()) return fmt::format("an array of {}", v.size());
    return "an object";
}

void JsonReader::expect_object(std::initializer_list<std::string_view> allowed_keys) const {
    if (!value_->is_object()) fail("an object");
    for (const auto& item : value_->items()) {
        bool known = false;
        for (auto k : allowed_keys) known = known || (k == item.key());
        if (!known) {
            std::string list;
            for (auto k : allowed_keys) list += (list.empty() ? "" : ", ") + std::string(k);
            throw InputError(fmt::format("{}: {}/{}: unknown key \"{}\" (expected one of: {})", file_, path_,
                                         escape_key(item.key()), item.key(), list));
        }
    }
}

bool JsonReader::has(std::string_view key) const {
    return value_->is_object() && value_->contains(std::string(key));
}

JsonReader JsonReader::at(std::string_view key) const {
    if (!value_->is_object()) fail("an object");
    const auto it = value_->find(std::string(key));
    if (it == value_->end())
        throw InputError(fmt::format("{}: {}: missing required key \"{}\"", file_, path_or_root(), key));
    return JsonReader(*it, file_, path_ + "/" + escape_key(key));
}

std::optional<JsonReader> JsonReader::find(std::string_view key) const {
    if (!has(key)) return std::nullopt;
    return at(key);
}

std::size_t JsonReader::array_size() const {
    if (!value_->is_array()) fail("an array");
    return value_->size();
}

JsonReader JsonReader::at(std::size_t index) const {
    if (!value_->is_array() || index >= value_->size()) fail(fmt::format("an array with an element {}", index));
    return JsonReader((*value_)[index], file_, fmt::format("{}/{}", path_, index));
}

double JsonReader::number() const {
    if (!value_->is_number()) fail("a number");
    const double v = value_->get<double>();
    if (!std::isfinite(v)) fail("a finite number");
    return v;
}

double JsonReader::number_in(double min, double max, bool min_open, bool max_open) const {
    const double v = number();
    const bool ok = (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
    if (!ok)
        fail(fmt::format("a number in {}{}, {}{}", min_open ? "(" : "[", format_bound(min), format_bound(max),
                         max_open ? ")" : "]"));
    return v;
}

int JsonReader::integer_in(long long min, long long max) const {
    if (!value_->is_number_integer() && !(value_->is_number() && std::floor(value_->get<double>()) == value_->get<double>()))
        fail(fmt::format("an integer in [{}, {}]", min, max));
    const double v = value_->get<double>();
    if (v < static_cast<double>(min) || v > static_cast<double>(max)) fail(fmt::format("an integer in [{}, {}]", min, max));
    return static_cast<int>(v);
}

bool JsonReader::boolean() const {
    if (!value_->is_boolean()) fail("true or false");
    return value_->get<bool>();
}

std::string JsonReader::string() const {
    if (!value_->is_string()) fail("a string");
    return value_->get<std::string>();
}

std::array<double, 3> JsonReader::triple() const {
    if (!value_->is_array() || value_->size() != 3) fail("an array of 3 numbers");
    return {at(std::size_t{0}).number(), at(std::size_t{1}).number(), at(std::size_t{2}).number()};
}

Vec3 JsonReader::vec3() const {
    const auto t = triple();
    return {t[0], t[1], t[2]};
}

Vec3 JsonReader::direction() const {
    const Vec3 v = vec3();
    if (!(length(v) > 0)) fail("a non-zero vector");
    return v;
}

int JsonReader::name_in(const std::map<std::string, int>& names, std::string_view what) const {
    const auto it = names.find(string());
    if (it != names.end()) return it->second;
    std::string known;
    for (const auto& [k, v] : names) known += (known.empty() ? "" : ", ") + k;
    fail(fmt::format("the name of {} ({})", what, known.empty() ? "none defined" : known));
}

double JsonReader::number_or(std::string_view key, double fallback, double min, double max) const {
    if (auto r = find(key)) return r->number_in(min, max);
    return fallback;
}

int JsonReader::integer_or(std::string_view key, int fallback, long long min, long long max) const {
    if (auto r = find(key)) return r->integer_in(min, max);
    return fallback;
}

}  // namespace spectrace
