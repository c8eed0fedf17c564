#pragma once
// A strict little JSON reader for tests: enough to read back what the library writes (the ray
// tree's JSON) and fail loudly on anything malformed.

#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace whitted::test {

struct Json {
    using Array = std::vector<Json>;
    using Object = std::map<std::string, Json>;
    std::variant<std::nullptr_t, bool, double, std::string, std::shared_ptr<Array>, std::shared_ptr<Object>> value;

    bool is_null() const { return std::holds_alternative<std::nullptr_t>(value); }
    double number() const { return std::get<double>(value); }
    bool boolean() const { return std::get<bool>(value); }
    const std::string& string() const { return std::get<std::string>(value); }
    const Array& array() const { return *std::get<std::shared_ptr<Array>>(value); }
    const Object& object() const { return *std::get<std::shared_ptr<Object>>(value); }
    bool has(const std::string& key) const { return object().count(key) > 0; }
    const Json& operator[](const std::string& key) const {
        const auto it = object().find(key);
        if (it == object().end()) throw std::runtime_error("json: no key '" + key + "'");
        return it->second;
    }
    const Json& operator[](std::size_t i) const { return array().at(i); }

    static Json parse(std::string_view text) {
        std::size_t at = 0;
        Json j = read(text, at);
        skip_space(text, at);
        if (at != text.size()) fail("trailing characters", at);
        return j;
    }

private:
    [[noreturn]] static void fail(const char* what, std::size_t at) {
        throw std::runtime_error(std::string("json: ") + what + " at offset " + std::to_string(at));
    }
    static void skip_space(std::string_view t, std::size_t& at) {
        while (at < t.size() && (t[at] == ' ' || t[at] == '\n' || t[at] == '\t' || t[at] == '\r')) ++at;
    }
    static void expect(std::string_view t, std::size_t& at, std::string_view word) {
        if (t.substr(at, word.size()) != word) fail("unexpected token", at);
        at += word.size();
    }
    static std::string read_string(std::string_view t, std::size_t& at) {
        expect(t, at, "\"");
        std::string s;
        while (at < t.size() && t[at] != '"') {
            const char c = t[at++];
            if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string", at);
            if (c != '\\') {
                s += c;
                continue;
            }
            if (at >= t.size()) fail("unfinished escape", at);
            const char e = t[at++];
            if (e == 'u') {
                if (at + 4 > t.size()) fail("short \\u escape", at);
                s += char(std::strtol(std::string(t.substr(at, 4)).c_str(), nullptr, 16));  // ASCII is all we write
                at += 4;
            } else if (e == 'n') s += '\n';
            else if (e == 't') s += '\t';
            else if (e == '"' || e == '\\' || e == '/') s += e;
            else fail("unknown escape", at);
        }
        expect(t, at, "\"");
        return s;
    }
    static Json read(std::string_view t, std::size_t& at) {
        skip_space(t, at);
        if (at >= t.size()) fail("unexpected end", at);
        const char c = t[at];
        if (c == 'n') return expect(t, at, "null"), Json{nullptr};
        if (c == 't') return expect(t, at, "true"), Json{true};
        if (c == 'f') return expect(t, at, "false"), Json{false};
        if (c == '"') return Json{read_string(t, at)};
        if (c == '[') {
            auto array = std::make_shared<Array>();
            ++at;
            skip_space(t, at);
            if (at < t.size() && t[at] == ']') return ++at, Json{array};
            for (;;) {
                array->push_back(read(t, at));
                skip_space(t, at);
                if (at < t.size() && t[at] == ',') { ++at; continue; }
                expect(t, at, "]");
                return Json{array};
            }
        }
        if (c == '{') {
            auto object = std::make_shared<Object>();
            ++at;
            skip_space(t, at);
            if (at < t.size() && t[at] == '}') return ++at, Json{object};
            for (;;) {
                skip_space(t, at);
                std::string key = read_string(t, at);
                skip_space(t, at);
                expect(t, at, ":");
                if (!object->emplace(std::move(key), read(t, at)).second) fail("duplicate key", at);
                skip_space(t, at);
                if (at < t.size() && t[at] == ',') { ++at; continue; }
                expect(t, at, "}");
                return Json{object};
            }
        }
        if (c != '-' && (c < '0' || c > '9')) fail("not a value", at);  // strtod would take nan and inf too
        const std::string rest(t.substr(at, 64));
        char* end = nullptr;
        const double number = std::strtod(rest.c_str(), &end);
        if (end == rest.c_str()) fail("not a value", at);
        at += std::size_t(end - rest.c_str());
        return Json{number};
    }
};

}  // namespace whitted::test
