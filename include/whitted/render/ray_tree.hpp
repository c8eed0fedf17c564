#pragma once
// A recorder that keeps the whole tree of rays behind one pixel and prints it: how the pixel's
// colour came about. The viewer prints it when a pixel is clicked. It allocates; use it for one
// pixel at a time, never for a whole frame.

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "recorder.hpp"

namespace whitted {

template <class T>
class RayTree {
public:
    struct LightSample {
        int index;
        bool shadow_ray_cast;
        std::string blocker;  ///< nearest object on the shadow ray, if any
        Rgb<T> through;       ///< light colour let through (0: blocked, tinted: transparent blockers)
        Rgb<T> contribution;
    };
    struct Node {
        RayKind kind;
        int depth;
        Ray<T> ray;
        Rgb<T> weight;
        bool hit = false;
        std::string object;       ///< name
        std::string object_type;  ///< shape and material types
        SurfaceRecord<T> surface{};
        std::vector<LightSample> lights;
        bool refracted = false;
        T eta_from = 1, eta_to = 1;
        bool total_internal = false;
        Rgb<T> color;
        std::vector<std::unique_ptr<Node>> children;
    };

    void begin_ray(RayKind kind, const Ray<T>& ray, int depth, const Rgb<T>& weight) {
        auto node = std::make_unique<Node>();
        node->kind = kind;
        node->depth = depth;
        node->ray = ray;
        node->weight = weight;
        Node* raw = node.get();
        if (stack_.empty()) root_ = std::move(node);
        else stack_.back()->children.push_back(std::move(node));
        stack_.push_back(raw);
    }
    template <class O>
    void surface(const SurfaceRecord<T>& s, const O&) {
        Node& n = *stack_.back();
        n.hit = true;
        n.surface = s;
        n.object = std::string(s.object_name);
        n.object_type = O::ShapeType::type_name() + " / " + O::MaterialType::type_name();
    }
    void shadow_ray(const Ray<T>&) { pending_shadow_ray_ = true; }
    void shadow_blocker(std::string_view name) { pending_blocker_ = std::string(name); }
    void light(int index, const Rgb<T>& through, const Rgb<T>& contribution) {
        stack_.back()->lights.push_back({index, pending_shadow_ray_, pending_blocker_, through, contribution});
        pending_shadow_ray_ = false;
        pending_blocker_.clear();
    }
    void refraction(T from, T to, bool tir) {
        Node& n = *stack_.back();
        n.refracted = true;
        n.eta_from = from;
        n.eta_to = to;
        n.total_internal = tir;
    }
    void end_ray(const Rgb<T>& color) {
        stack_.back()->color = color;
        stack_.pop_back();
    }

    const Node* root() const { return root_.get(); }

    /// One ray per line, indented by depth; surface and light details on the lines below it.
    std::string format() const {
        std::string out;
        if (root_) format_node(*root_, 0, out);
        return out;
    }

private:
    static std::string vec(const Vec3<T>& v) { return printf_string("(%.4g, %.4g, %.4g)", double(v.x), double(v.y), double(v.z)); }
    static std::string rgb(const Rgb<T>& c) { return printf_string("(%.4f, %.4f, %.4f)", double(c.r), double(c.g), double(c.b)); }

    template <class... Args>
    static std::string printf_string(const char* format, Args... args) {
        char buffer[256];
        std::snprintf(buffer, sizeof buffer, format, args...);
        return buffer;
    }

    static void format_node(const Node& n, int indent, std::string& out) {
        const std::string pad(std::size_t(indent) * 2, ' ');
        out += pad + std::string(to_string(n.kind)) + " ray  origin " + vec(n.ray.origin) + "  direction " +
               vec(normalize(n.ray.direction)) + "  weight " + rgb(n.weight);
        if (!n.hit) {
            out += "  -> miss, background " + rgb(n.color) + "\n";
            return;
        }
        out += "  -> hit \"" + n.object + "\" [" + n.object_type + "] at distance " +
               printf_string("%.6g", double(n.surface.distance)) + "\n";
        out += pad + "    point " + vec(n.surface.point) + "  normal " + vec(n.surface.normal) + "\n";
        const LightingProperties<T>& p = n.surface.properties;
        out += pad + "    material: ambient " + rgb(p.ambient) + " diffuse " + rgb(p.diffuse) + " specular " +
               rgb(p.specular) + printf_string(" shininess %.4g reflectivity %.4g", double(p.shininess), double(p.reflectivity));
        if (max_channel(p.transparency) > T(0))
            out += " transparency " + rgb(p.transparency) + printf_string(" ior %.4g", double(p.index_of_refraction));
        out += "\n";
        for (const LightSample& l : n.lights) {
            out += pad + printf_string("    shadow ray to light %d: ", l.index);
            if (!l.shadow_ray_cast) out += "not cast (shadows off)";
            else if (max_channel(l.through) <= T(0)) out += "blocked by \"" + l.blocker + "\"";
            else if (max_channel(l.through) < T(1)) out += "tinted " + rgb(l.through) + " by \"" + l.blocker + "\"";
            else out += "unblocked";
            out += ", contribution " + rgb(l.contribution) + "\n";
        }
        if (n.refracted)
            out += pad + printf_string("    boundary: index %.4g -> %.4g%s\n", double(n.eta_from), double(n.eta_to),
                                       n.total_internal ? ", total internal reflection" : "");
        for (const auto& child : n.children) format_node(*child, indent + 1, out);
        out += pad + "    = colour " + rgb(n.color) + "\n";
    }

    std::unique_ptr<Node> root_;
    std::vector<Node*> stack_;
    bool pending_shadow_ray_ = false;
    std::string pending_blocker_;
};

}  // namespace whitted
