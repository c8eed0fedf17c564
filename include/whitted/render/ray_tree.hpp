#pragma once
// A recorder that keeps the whole tree of rays behind one pixel: how the pixel's colour came
// about. render/explain.hpp prints it (as text a student can follow, or as JSON); the viewer's
// click and `whitted-render --explain` use it. It allocates: use it for one pixel at a time,
// never for a whole frame.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "recorder.hpp"

namespace whitted {

template <class T>
class RayTree : public NoRecorder {
public:
    /// One light as seen from a hit point, and the object in the way of its shadow ray, if any.
    struct Light {
        LightRecord<T> record;
        std::string blocker;  ///< nearest object on the shadow ray ("" if none, or none was cast)
    };
    struct Hit {
        std::string object;         ///< the object's name
        std::string shape_type;     ///< its shape's type name
        std::string material_type;  ///< its material's type name
        SurfaceRecord<T> surface;   ///< (its object_name points into `object`'s scene: use `object`)
    };
    struct Node {
        RayKind kind;
        int depth;
        Ray<T> ray;
        Rgb<T> path_weight;  ///< product of the weights from the pixel to this ray
        Rgb<T> weight;       ///< factor of this ray's colour in its parent's (1 for the camera ray)
        std::optional<Hit> hit;
        std::vector<Light> lights;
        std::optional<BoundaryRecord<T>> boundary;
        Rgb<T> local;   ///< ambient plus every light's diffuse and specular term (the background on a miss)
        Rgb<T> color;   ///< local + Σ children weight · colour
        std::vector<std::unique_ptr<Node>> children;
    };

    void begin_ray(RayKind kind, const Ray<T>& ray, int depth, const Rgb<T>& path_weight, const Rgb<T>& weight) {
        auto node = std::make_unique<Node>();
        node->kind = kind;
        node->depth = depth;
        node->ray = ray;
        node->path_weight = path_weight;
        node->weight = weight;
        Node* raw = node.get();
        if (stack_.empty()) root_ = std::move(node);
        else stack_.back()->children.push_back(std::move(node));
        stack_.push_back(raw);
    }
    template <class O>
    void surface(const SurfaceRecord<T>& s, const O&) {
        stack_.back()->hit = Hit{std::string(s.object_name), O::ShapeType::type_name(), O::MaterialType::type_name(), s};
    }
    void shadow_blocker(std::string_view name) { pending_blocker_ = std::string(name); }
    void light(const LightRecord<T>& l) {
        stack_.back()->lights.push_back({l, std::move(pending_blocker_)});
        pending_blocker_.clear();
    }
    void refraction(const BoundaryRecord<T>& b) { stack_.back()->boundary = b; }
    void end_ray(const Rgb<T>& local, const Rgb<T>& color) {
        stack_.back()->local = local;
        stack_.back()->color = color;
        stack_.pop_back();
    }

    /// The camera ray, once a trace has been recorded.
    const Node* root() const { return root_.get(); }

private:
    std::unique_ptr<Node> root_;
    std::vector<Node*> stack_;
    std::string pending_blocker_;
};

}  // namespace whitted
