#pragma once
// PLY files (Greg Turk's polygon file format): the header's elements and properties, and their
// items read where they lie — ASCII, binary little-endian and binary big-endian. Debian packages
// no PLY reader that keeps non-mesh elements (assimp turns a file into meshes), and what a
// particle set needs is small: this reader checks the header against the file's size before it
// reads anything, so a header that lies about its counts is an error, not an allocation.
//
// Errors are SceneFileErrors naming the file and where: `file:line:1:` for the header and ASCII
// data, `file: byte N (vertex 17): ...` for binary data.

#include <bit>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "value.hpp"

namespace whitted::scene_file {

enum class PlyType : std::uint8_t { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

inline constexpr std::size_t ply_size(PlyType t) {
    constexpr std::size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
    return sizes[std::size_t(t)];
}
inline constexpr bool ply_is_integer(PlyType t) { return t != PlyType::float32 && t != PlyType::float64; }
inline constexpr std::string_view ply_name(PlyType t) {
    constexpr std::string_view names[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double"};
    return names[std::size_t(t)];
}

namespace ply_detail {

/// 'text' (its first 40 characters), for messages. Built by appending: GCC 12 reports a false
/// -Wrestrict for a literal + std::string temporary here (GCC bug 105651).
inline std::string quoted(std::string_view text) {
    std::string q(1, '\'');
    q.append(text.substr(0, 40));
    q += '\'';
    return q;
}

}  // namespace ply_detail

class PlyFile {
public:
    enum class Format : std::uint8_t { ascii, binary_little_endian, binary_big_endian };

    struct Property {
        std::string name;
        PlyType type = PlyType::float32;  ///< a list's items
        bool is_list = false;
        PlyType count_type = PlyType::uint8;  ///< a list's count
    };
    struct Element {
        std::string name;
        std::uint64_t count = 0;
        std::vector<Property> properties;
        int header_line = 0;
        std::size_t data_begin = 0;  ///< binary: the byte where its first item starts; ASCII: the line, 0-based past the header
        std::size_t stride = 0;      ///< binary, no list property: the bytes of one item; else 0

        /// The index of the property called `name`, or -1.
        int find(std::string_view property) const {
            for (std::size_t i = 0; i < properties.size(); ++i)
                if (properties[i].name == property) return int(i);
            return -1;
        }
    };

    /// Reads the header of the PLY file `bytes` (named `file` in messages) and checks that the
    /// data it declares is what the file holds: throws SceneFileError otherwise. `bytes` must
    /// outlive the PlyFile.
    static PlyFile parse(std::span<const std::byte> bytes, std::string file) {
        PlyFile ply(bytes, std::move(file));
        ply.read_header();
        ply.lay_out_data();
        return ply;
    }

    Format format() const { return format_; }
    const std::string& file() const { return file_; }
    const std::vector<Element>& elements() const { return elements_; }
    /// The element called `name`, or null.
    const Element* element(std::string_view name) const {
        for (const Element& e : elements_)
            if (e.name == name) return &e;
        return nullptr;
    }

    /// Where item `item` of `e` is, for a message: "atoms.ply:12:1 (vertex 9)" for ASCII,
    /// "atoms.ply: byte 352 (vertex 9)" for binary.
    std::string where(const Element& e, std::uint64_t item) const {
        const std::string what = "(" + e.name + " " + std::to_string(item) + ")";
        if (format_ == Format::ascii)
            return file_ + ":" + std::to_string(header_lines_ + e.data_begin + item + 1) + ":1 " + what;
        if (e.stride > 0) return file_ + ": byte " + std::to_string(e.data_begin + item * e.stride) + " " + what;
        return file_ + ": " + what;
    }

    /// The index of `e`'s number property `name`, or -1 if it has none and need not; throws
    /// SceneFileError if `required` and it has none, or if it is a list.
    int number_property(const Element& e, std::string_view name, bool required) const {
        const int c = e.find(name);
        if (c < 0 && required) fail_header(e.header_line, "element '" + e.name + "' has no property '" + std::string(name) + "'");
        if (c >= 0 && e.properties[std::size_t(c)].is_list)
            fail_header(e.header_line, e.name + " property '" + std::string(name) + "' is a list, not a number");
        return c;
    }

    /// Calls row(i, values) for every item i of `e`, where values[k] is the item's property
    /// columns[k] (which must not be a list) as a double: exact for every PLY type.
    template <class F>
    void read(const Element& e, std::span<const int> columns, F&& row) const {
        for (int c : columns)
            if (e.properties.at(std::size_t(c)).is_list) fail_header(e.header_line, "property '" + e.properties[std::size_t(c)].name + "' is a list");
        std::vector<double> values(columns.size());
        if (format_ == Format::ascii) read_ascii(e, columns, values, row);
        else read_binary(e, columns, values, row);
    }

    /// Calls row(i, items) for every item i of `e`, where items are the values of its list
    /// property `list` (a face's vertex indices), each a double: exact for every PLY type.
    template <class F>
    void read_list(const Element& e, int list, F&& row) const {
        if (!e.properties.at(std::size_t(list)).is_list) fail_header(e.header_line, "property '" + e.properties[std::size_t(list)].name + "' is not a list");
        std::vector<double> items;
        if (format_ == Format::ascii) {
            std::vector<double> unused;
            read_ascii(e, {}, unused, [](std::uint64_t, const double*) {}, [&](std::uint64_t i, std::size_t p, std::span<const double> values) {
                if (int(p) == list) row(i, values);
            });
            return;
        }
        std::size_t at = e.data_begin;
        for (std::uint64_t i = 0; i < e.count; ++i)
            for (std::size_t p = 0; p < e.properties.size(); ++p) {
                const Property& prop = e.properties[p];
                if (!prop.is_list) {
                    at += ply_size(prop.type);
                    continue;
                }
                const std::size_t n = std::size_t(load(at, prop.count_type));
                at += ply_size(prop.count_type);
                if (int(p) == list) {
                    items.resize(n);
                    for (std::size_t k = 0; k < n; ++k) items[k] = load(at + k * ply_size(prop.type), prop.type);
                    row(i, std::span<const double>(items));
                }
                at += n * ply_size(prop.type);
            }
    }

private:
    PlyFile(std::span<const std::byte> bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}

    [[noreturn]] void fail_header(int line, const std::string& message) const { throw SceneFileError(file_, line, 1, message); }
    [[noreturn]] void fail_at_byte(std::size_t byte, const Element& e, std::uint64_t item, const std::string& message) const {
        throw SceneFileError(file_, 0, 0, "byte " + std::to_string(byte) + " (" + e.name + " " + std::to_string(item) + "): " + message);
    }

    std::string_view text(std::size_t begin, std::size_t end) const {
        return {reinterpret_cast<const char*>(bytes_.data()) + begin, end - begin};
    }

    /// One line of the header without its end of line; false at the end of the file.
    bool next_line(std::size_t& at, std::string_view& line) const {
        if (at >= bytes_.size()) return false;
        std::size_t end = at;
        while (end < bytes_.size() && bytes_[end] != std::byte('\n')) ++end;
        line = text(at, end);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        at = end < bytes_.size() ? end + 1 : end;
        return true;
    }

    static std::vector<std::string_view> words(std::string_view line) {
        std::vector<std::string_view> out;
        for (std::size_t i = 0; i < line.size();) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
            const std::size_t start = i;
            while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
            if (i > start) out.push_back(line.substr(start, i - start));
        }
        return out;
    }

    PlyType type_named(std::string_view name, int line) const {
        struct Alias {
            std::string_view name;
            PlyType type;
        };
        static constexpr Alias aliases[] = {
            {"char", PlyType::int8},     {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
            {"uint8", PlyType::uint8},   {"short", PlyType::int16},     {"int16", PlyType::int16},
            {"ushort", PlyType::uint16}, {"uint16", PlyType::uint16},   {"int", PlyType::int32},
            {"int32", PlyType::int32},   {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
            {"float", PlyType::float32}, {"float32", PlyType::float32}, {"double", PlyType::float64},
            {"float64", PlyType::float64},
        };
        for (const Alias& a : aliases)
            if (a.name == name) return a.type;
        fail_header(line, ply_detail::quoted(name) + " is not a PLY type (char, uchar, short, ushort, int, uint, float, double)");
    }

    void read_header() {
        std::size_t at = 0;
        std::string_view line;
        int number = 0;
        auto next = [&] {
            if (at > max_header_bytes) fail_header(number, "has no end_header within its first " + std::to_string(max_header_bytes) + " bytes");
            ++number;
            return next_line(at, line);
        };
        if (!next() || line != "ply") throw SceneFileError(file_, 0, 0, "is not a PLY file (its first line is not 'ply')");
        bool have_format = false;
        for (;;) {
            if (!next()) fail_header(number, "ends before end_header");
            const std::vector<std::string_view> w = words(line);
            if (w.empty()) continue;
            if (w[0] == "comment" || w[0] == "obj_info") continue;
            if (w[0] == "end_header") break;
            if (w[0] == "format") {
                if (have_format) fail_header(number, "gives its format twice");
                if (w.size() != 3) fail_header(number, "format needs a kind and a version ('format binary_little_endian 1.0')");
                if (w[1] == "ascii") format_ = Format::ascii;
                else if (w[1] == "binary_little_endian") format_ = Format::binary_little_endian;
                else if (w[1] == "binary_big_endian") format_ = Format::binary_big_endian;
                else fail_header(number, std::string("format ") + ply_detail::quoted(w[1]) + " is not ascii, binary_little_endian or binary_big_endian");
                if (w[2] != "1.0") fail_header(number, std::string("format version ") + ply_detail::quoted(w[2]) + " is not 1.0");
                have_format = true;
            } else if (w[0] == "element") {
                if (!have_format) fail_header(number, "declares an element before its format");
                if (w.size() != 3) fail_header(number, "element needs a name and a count ('element vertex 1000')");
                Element e;
                e.name = std::string(w[1].substr(0, 64));
                e.header_line = number;
                const auto [end, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), e.count);
                if (ec != std::errc{} || end != w[2].data() + w[2].size())
                    fail_header(number, std::string("element ") + ply_detail::quoted(e.name) + " count " + ply_detail::quoted(w[2]) + " is not a whole number");
                for (const Element& other : elements_)
                    if (other.name == e.name) fail_header(number, "declares the element '" + e.name + "' twice");
                elements_.push_back(std::move(e));
            } else if (w[0] == "property") {
                if (elements_.empty()) fail_header(number, "declares a property before any element");
                Element& e = elements_.back();
                Property p;
                if (w.size() >= 2 && w[1] == "list") {
                    if (w.size() != 5) fail_header(number, "a list property needs a count type, an item type and a name");
                    p.is_list = true;
                    p.count_type = type_named(w[2], number);
                    if (!ply_is_integer(p.count_type)) fail_header(number, "a list's count type must be an integer type");
                    p.type = type_named(w[3], number);
                    p.name = std::string(w[4].substr(0, 64));
                } else {
                    if (w.size() != 3) fail_header(number, "a property needs a type and a name ('property float x')");
                    p.type = type_named(w[1], number);
                    p.name = std::string(w[2].substr(0, 64));
                }
                if (e.find(p.name) >= 0) fail_header(number, "element '" + e.name + "' declares the property '" + p.name + "' twice");
                if (e.properties.size() >= max_properties) fail_header(number, "element '" + e.name + "' has more than 256 properties");
                e.properties.push_back(std::move(p));
            } else {
                fail_header(number, ply_detail::quoted(w[0]) + " is not a PLY header keyword (format, element, property, comment, end_header)");
            }
        }
        if (!have_format) fail_header(number, "has no format line");
        header_end_ = at;
        header_lines_ = number;
    }

    /// Where each element's data begins, checked against the file: a count the file cannot
    /// hold is an error before anything is read or allocated.
    void lay_out_data() {
        if (format_ == Format::ascii) return lay_out_ascii();
        std::size_t at = header_end_;
        for (Element& e : elements_) {
            e.data_begin = at;
            bool fixed = true;
            std::size_t stride = 0;
            for (const Property& p : e.properties) {
                fixed = fixed && !p.is_list;
                stride += ply_size(p.type);
            }
            if (fixed) {
                e.stride = stride;
                const std::size_t left = bytes_.size() - at;
                if (stride == 0 ? e.count > 0 : e.count > left / stride)
                    fail_header(e.header_line, "element '" + e.name + "' declares " + std::to_string(e.count) + " items of " +
                                                   std::to_string(stride) + " bytes, but the file holds " + std::to_string(left) +
                                                   " bytes of data from byte " + std::to_string(at) + " (it is truncated, or the count is wrong)");
                at += std::size_t(e.count) * stride;
            } else {
                for (std::uint64_t i = 0; i < e.count; ++i)
                    for (const Property& p : e.properties) {
                        if (!p.is_list) {
                            need(at, ply_size(p.type), e, i);
                            at += ply_size(p.type);
                            continue;
                        }
                        need(at, ply_size(p.count_type), e, i);
                        const double n = load(at, p.count_type);
                        if (n < 0) fail_at_byte(at, e, i, "list '" + p.name + "' has a negative count");
                        at += ply_size(p.count_type);
                        const std::size_t items = std::size_t(n);
                        if (items > (bytes_.size() - at) / ply_size(p.type))
                            fail_at_byte(at, e, i, "list '" + p.name + "' of " + std::to_string(items) + " items runs past the end of the file");
                        at += items * ply_size(p.type);
                    }
            }
        }
        if (at != bytes_.size())
            throw SceneFileError(file_, 0, 0, "has " + std::to_string(bytes_.size() - at) + " bytes after its last element's data (byte " +
                                                  std::to_string(at) + " on): its header's counts do not match its data");
    }

    void need(std::size_t at, std::size_t size, const Element& e, std::uint64_t item) const {
        if (size > bytes_.size() - at) fail_at_byte(at, e, item, "the file ends inside this item (it is truncated, or a count is wrong)");
    }

    /// ASCII: every item is one line; counts the lines each element needs.
    void lay_out_ascii() {
        std::size_t at = header_end_, line_index = 0;
        std::string_view line;
        for (Element& e : elements_) {
            e.data_begin = line_index;
            for (std::uint64_t i = 0; i < e.count; ++i) {
                if (!next_line(at, line))
                    fail_header(e.header_line, "element '" + e.name + "' declares " + std::to_string(e.count) + " items, but the file ends after " +
                                                   std::to_string(i) + " of them (it is truncated, or the count is wrong)");
                ++line_index;
            }
        }
        while (next_line(at, line))
            if (!words(line).empty())
                fail_header(int(header_lines_ + line_index + 1), "has data after its last element's (its header's counts do not match its data)");
            else ++line_index;
    }

    double load(std::size_t at, PlyType t) const {
        unsigned char raw[8];
        const std::size_t n = ply_size(t);
        std::memcpy(raw, bytes_.data() + at, n);
        const bool big = format_ == Format::binary_big_endian;
        if (big != (std::endian::native == std::endian::big))
            for (std::size_t i = 0; i < n / 2; ++i) std::swap(raw[i], raw[n - 1 - i]);
        switch (t) {
        case PlyType::int8: return double(std::int8_t(raw[0]));
        case PlyType::uint8: return double(raw[0]);
        case PlyType::int16: return as<std::int16_t>(raw);
        case PlyType::uint16: return as<std::uint16_t>(raw);
        case PlyType::int32: return as<std::int32_t>(raw);
        case PlyType::uint32: return as<std::uint32_t>(raw);
        case PlyType::float32: return as<float>(raw);
        case PlyType::float64: return as<double>(raw);
        }
        return 0;
    }
    template <class V>
    static double as(const unsigned char* raw) {
        V v;
        std::memcpy(&v, raw, sizeof v);
        return double(v);
    }

    template <class F>
    void read_binary(const Element& e, std::span<const int> columns, std::vector<double>& values, F& row) const {
        if (e.stride > 0) {
            std::vector<std::size_t> offsets;
            for (int c : columns) {
                std::size_t offset = 0;
                for (int k = 0; k < c; ++k) offset += ply_size(e.properties[std::size_t(k)].type);
                offsets.push_back(offset);
            }
            for (std::uint64_t i = 0; i < e.count; ++i) {
                const std::size_t item = e.data_begin + std::size_t(i) * e.stride;
                for (std::size_t k = 0; k < columns.size(); ++k)
                    values[k] = load(item + offsets[k], e.properties[std::size_t(columns[k])].type);
                row(i, static_cast<const double*>(values.data()));
            }
            return;
        }
        std::size_t at = e.data_begin;
        std::vector<double> item_values(e.properties.size());
        for (std::uint64_t i = 0; i < e.count; ++i) {
            for (std::size_t p = 0; p < e.properties.size(); ++p) {
                const Property& prop = e.properties[p];
                if (!prop.is_list) {
                    item_values[p] = load(at, prop.type);
                    at += ply_size(prop.type);
                } else {
                    const std::size_t n = std::size_t(load(at, prop.count_type));
                    at += ply_size(prop.count_type) + n * ply_size(prop.type);
                }
            }
            for (std::size_t k = 0; k < columns.size(); ++k) values[k] = item_values[std::size_t(columns[k])];
            row(i, static_cast<const double*>(values.data()));
        }
    }

    /// Every item of `e` on its line: row(i, values) with the columns' values, and
    /// list_row(i, property, items) with each list's items.
    template <class F, class L = void (*)(std::uint64_t, std::size_t, std::span<const double>)>
    void read_ascii(const Element& e, std::span<const int> columns, std::vector<double>& values, F&& row,
                    L&& list_row = [](std::uint64_t, std::size_t, std::span<const double>) {}) const {
        std::size_t at = header_end_;
        std::string_view line;
        for (std::size_t skip = 0; skip < e.data_begin; ++skip) next_line(at, line);
        std::vector<double> item_values(e.properties.size()), list_items;
        for (std::uint64_t i = 0; i < e.count; ++i) {
            next_line(at, line);
            const int number = int(header_lines_ + e.data_begin + i + 1);
            const std::vector<std::string_view> w = words(line);
            std::size_t next = 0;
            auto fail = [&](const std::string& message) {
                fail_header(number, "(" + e.name + " " + std::to_string(i) + ") " + message);
            };
            auto take = [&](PlyType t, const std::string& what) {
                if (next >= w.size()) fail("ends before its " + what);
                const std::string_view token = w[next++];
                double v = 0;
                if (!detail::decode_decimal(token, v))
                    fail(what + " " + ply_detail::quoted(token) + " is not a number");
                if (ply_is_integer(t) && (v != std::floor(v) || v < min_of(t) || v > max_of(t)))
                    fail(what + " " + ply_detail::quoted(token) + " is not a " + std::string(ply_name(t)));
                return v;
            };
            for (std::size_t p = 0; p < e.properties.size(); ++p) {
                const Property& prop = e.properties[p];
                if (!prop.is_list) {
                    item_values[p] = take(prop.type, "'" + prop.name + "'");
                    continue;
                }
                const double n = take(prop.count_type, "list '" + prop.name + "' count");
                if (n < 0 || n > double(w.size())) fail("list '" + prop.name + "' count " + std::to_string(n) + " is more than the line holds");
                list_items.resize(std::size_t(n));
                for (std::size_t k = 0; k < std::size_t(n); ++k) list_items[k] = take(prop.type, "list '" + prop.name + "' item");
                list_row(i, p, std::span<const double>(list_items));
            }
            if (next != w.size()) fail("has " + std::to_string(w.size() - next) + " values more than its properties");
            for (std::size_t k = 0; k < columns.size(); ++k) values[k] = item_values[std::size_t(columns[k])];
            row(i, static_cast<const double*>(values.data()));
        }
    }

    static double min_of(PlyType t) {
        constexpr double lows[] = {-128, 0, -32768, 0, -2147483648.0, 0, 0, 0};
        return lows[std::size_t(t)];
    }
    static double max_of(PlyType t) {
        constexpr double highs[] = {127, 255, 32767, 65535, 2147483647.0, 4294967295.0, 0, 0};
        return highs[std::size_t(t)];
    }

    static constexpr std::size_t max_header_bytes = 1 << 16;
    static constexpr std::size_t max_properties = 256;

    std::span<const std::byte> bytes_;
    std::string file_;
    Format format_ = Format::ascii;
    std::vector<Element> elements_;
    std::size_t header_end_ = 0;
    int header_lines_ = 0;
};

}  // namespace whitted::scene_file
