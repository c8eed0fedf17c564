#pragma once
// A scene described at run time (read from a file, or assembled in C++), and the leanest
// compiled scene that renders it.
//
// A description names materials once and refers to them by index; shapes are trees of
// primitives, transforms and CSG operations. `with_described_scene` turns it into a Scene of
// a few fixed object types chosen so that the common shapes take their compiled code: spheres,
// planes, placed spheres and placed finite cones are objects of their own types (and run in
// packets as the built-in scenes do); every other shape becomes a run-time CSG tree. A
// description without a transparent material gets a scene type that cannot transmit, so the
// refraction path is not compiled into it, and one without a triangle mesh a scene type with no
// mesh objects.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "../material/material_map.hpp"
#include "../material/simple_material.hpp"
#include "../material/wood.hpp"
#include "camera.hpp"
#include "custom_descriptions.hpp"
#include "../shape/cone.hpp"
#include "../shape/csg_tree.hpp"
#include "../shape/plane.hpp"
#include "../shape/sphere.hpp"
#include "../shape/transformed.hpp"
#include "../shape/triangle_mesh.hpp"
#include "scene.hpp"

namespace whitted {

// --- the description --------------------------------------------------------------------------

/// translate · rotate · scale, composed in the scene's scalar type as the built-in scenes
/// compose theirs (examples/scenes), so a described scene reproduces them exactly.
struct TransformDescription {
    Vec3<double> translate{};
    Vec3<double> rotation_axis{0, 0, 1};
    double rotation_angle = 0;  ///< radians
    Vec3<double> scale{1, 1, 1};

    template <class T>
    Transform<T> to_world() const {
        Transform<T> t = Transform<T>::translation(Vec3<T>(translate));
        if (rotation_angle != 0) t = t * Transform<T>::rotation(Vec3<T>(rotation_axis), T(rotation_angle));
        if (scale.x == scale.y && scale.y == scale.z) {
            if (scale.x != 1) t = t * Transform<T>::scale(T(scale.x));
        } else {
            t = t * Transform<T>::scale(Vec3<T>(scale));
        }
        return t;
    }
};

struct ShapeDescription {
    enum class Kind : std::uint8_t { sphere, plane, half_space, cone, finite_cone, transform, unite, intersect, subtract, custom };
    Kind kind = Kind::sphere;
    Vec3<double> centre{};       ///< sphere
    double radius = 1;           ///< sphere
    Vec3<double> normal{0, 0, 1};  ///< plane, half-space: the outward normal
    Vec3<double> point{};        ///< plane, half-space: a point on the boundary
    double height = 1;           ///< finite cone
    TransformDescription transform;  ///< transform: its child to the world
    std::vector<ShapeDescription> children;  ///< transform: one; CSG: two or more (folded left)
    std::shared_ptr<const CustomShapeDescription> custom;  ///< custom: a kind the library does not know
};

struct MarbleDescription {
    MarbleField<double> field;  ///< direction, frequency, distortion, noise scale, gain
    std::uint64_t seed = 1;
    std::vector<std::pair<double, LightingProperties<double>>> knots;  ///< increasing values
};

struct WoodDescription {
    WoodParameters<double> parameters;
    LightingProperties<double> dark, light;
};

struct MaterialDescription {
    std::string name;
    /// Phong (transparency 0), glass (any transparency), marble, wood or a kind the library
    /// does not know.
    using Model = std::variant<LightingProperties<double>, MarbleDescription, WoodDescription,
                               std::shared_ptr<const CustomMaterialDescription>>;
    Model model;

    bool transmits() const {
        if (const auto* custom = std::get_if<std::shared_ptr<const CustomMaterialDescription>>(&model)) return (*custom)->transmits();
        const auto* p = std::get_if<LightingProperties<double>>(&model);
        return p && max_channel(p->transparency) > 0;
    }
};

/// How an object moves with time: its shape translated by an offset.
struct MotionDescription {
    enum class Kind : std::uint8_t { none, bounce, linear };
    Kind kind = Kind::none;
    double period = 1, height = 1, phase = 0;  ///< bounce: as the lab demo's balls
    Vec3<double> up{0, 0, 1};                  ///< bounce: along this direction
    Vec3<double> velocity{};                   ///< linear: offset = velocity · time

    /// A ball bouncing with period `period` and peak `height`: free fall between bounces,
    /// height·4u(1 − u) for the phase u in [0, 1). The offset is in T so that a described scene
    /// reproduces the built-in ones (examples/scenes) to the last bit.
    template <class T>
    Vec3<T> offset(double time) const {
        switch (kind) {
        case Kind::none: return {};
        case Kind::bounce: {
            const double u = time / period + phase;
            const double f = u - std::floor(u);
            return Vec3<T>(up) * T(height * 4 * f * (1 - f));
        }
        case Kind::linear: return Vec3<T>(velocity * time);
        }
        return {};
    }
};

struct ObjectDescription {
    std::string name;
    ShapeDescription shape;
    std::size_t material = 0;  ///< index into SceneDescription::materials
    MotionDescription motion;
};

/// Many spheres that do not move, kept as columns: a particle set read from a PLY file (one
/// Phong or glass material; each sphere may have its own radius and its own colour, which
/// scales the material's ambient and diffuse colours), or the plain spheres of a scene file,
/// each with Phong or glass properties of its own (a generated file has them by the million:
/// kept so, a sphere costs 156 bytes, not an object and a material of its own). In the compiled
/// scene its spheres are Phong spheres as any other.
struct SphereSetDescription {
    std::string name;          ///< every sphere's name (what the viewer reports of a click), unless `positions` is given
    std::size_t material = 0;  ///< index into SceneDescription::materials: Phong or glass; unused with `properties`
    std::vector<Vec3<double>> centres;
    std::vector<double> radii;        ///< one per centre
    std::vector<Rgb<float>> colours;  ///< one per centre, or none: the material's own colours
    /// One per centre, or none: each sphere's own Phong or glass properties, in place of the material's.
    std::vector<LightingProperties<double>> properties;
    /// One per centre, or none: each sphere is named "object [i]" by its place i in its file's
    /// `objects`, as a scene file's other objects are, rather than by `name`.
    std::vector<std::uint32_t> positions;

    std::size_t size() const { return centres.size(); }
    /// The name of sphere i.
    std::string name_of(std::size_t i) const { return positions.empty() ? name : "object [" + std::to_string(positions[i]) + "]"; }
    bool transmits(const std::vector<MaterialDescription>& materials) const {
        if (properties.empty()) return materials.at(material).transmits();
        for (const LightingProperties<double>& p : properties)
            if (max_channel(p.transparency) > 0) return true;
        return false;
    }
};

/// A triangle mesh read from a file and placed in the world.
struct MeshDescription {
    std::string name;
    std::size_t material = 0;  ///< index into SceneDescription::materials
    /// In the world: the file's vertices placed by `frame`, each rounded to float once.
    std::shared_ptr<const TriangleMeshData> mesh;
    /// The file's coordinates to the world: materials are evaluated in the file's coordinates,
    /// so that a marble follows the model wherever it is placed.
    TransformDescription frame;
};

struct SceneDescription {
    Rgb<double> background{0};
    Rgb<double> ambient_light{1};
    OrbitRig<double> camera;
    std::vector<PointLight<double>> lights;
    std::vector<MaterialDescription> materials;
    std::vector<ObjectDescription> objects;
    std::vector<SphereSetDescription> sphere_sets;
    std::vector<MeshDescription> meshes;

    bool transmits() const {
        for (const ObjectDescription& o : objects)
            if (materials.at(o.material).transmits()) return true;
        for (const SphereSetDescription& set : sphere_sets)
            if (set.transmits(materials)) return true;
        for (const MeshDescription& m : meshes)
            if (materials.at(m.material).transmits()) return true;
        return false;
    }
    bool has_meshes() const { return !meshes.empty(); }
    /// Every object, every sphere of the sphere sets, and every mesh (one object each).
    std::size_t object_count() const {
        std::size_t n = objects.size() + meshes.size();
        for (const SphereSetDescription& set : sphere_sets) n += set.size();
        return n;
    }
    bool animated() const {
        for (const ObjectDescription& o : objects)
            if (o.motion.kind != MotionDescription::Kind::none) return true;
        return false;
    }
    /// The index of the material called `name`; throws std::invalid_argument if there is none.
    std::size_t material_index(std::string_view name) const {
        for (std::size_t i = 0; i < materials.size(); ++i)
            if (materials[i].name == name) return i;
        throw std::invalid_argument("the scene has no material '" + std::string(name) + "'");
    }
};

// --- operations on a description ----------------------------------------------------------------

/// The shape moved by `by`: its own coordinates where it has them, else under a translation.
inline ShapeDescription translated(ShapeDescription s, const Vec3<double>& by) {
    using K = ShapeDescription::Kind;
    switch (s.kind) {
    case K::sphere: s.centre += by; return s;
    case K::plane:
    case K::half_space: s.point += by; return s;
    case K::transform: s.transform.translate += by; return s;  // translate is the outermost step
    case K::unite:
    case K::intersect:
    case K::subtract:
        for (ShapeDescription& child : s.children) child = translated(std::move(child), by);
        return s;
    case K::cone:
    case K::finite_cone:
    case K::custom: break;
    }
    ShapeDescription placed;
    placed.kind = K::transform;
    placed.transform.translate = by;
    placed.children.push_back(std::move(s));
    return placed;
}

/// The scene moved by `by`: every object, every light and the camera's target, so that it
/// looks the same from a place far from the world origin (what precision loses there).
inline SceneDescription translated(SceneDescription d, const Vec3<double>& by) {
    for (ObjectDescription& o : d.objects) o.shape = translated(std::move(o.shape), by);
    for (SphereSetDescription& set : d.sphere_sets)
        for (Vec3<double>& c : set.centres) c += by;
    for (MeshDescription& m : d.meshes) {
        std::vector<Vec3<float>> vertices(m.mesh->vertices().begin(), m.mesh->vertices().end());
        for (Vec3<float>& v : vertices) v = Vec3<float>(Vec3<double>(v) + by);
        std::vector<TriangleMeshData::Triangle> triangles = m.mesh->triangles();
        std::vector<Vec3<float>> normals(m.mesh->normals().begin(), m.mesh->normals().end());  // in the file's frame: unmoved
        m.mesh = std::make_shared<const TriangleMeshData>(std::move(vertices), std::move(triangles), std::move(normals),
                                                          m.mesh->normal_triangles());
        m.frame.translate += by;
    }
    for (PointLight<double>& l : d.lights) l.position += by;
    d.camera.target += by;
    return d;
}

/// A described marble in scalar type T.
template <class T>
Marble<T> to_marble(const MarbleDescription& m) {
    MarbleField<T> field;
    field.direction = Vec3<T>(m.field.direction);
    field.frequency = T(m.field.frequency);
    field.distortion = T(m.field.distortion);
    field.noise_scale = T(m.field.noise_scale);
    field.gain = T(m.field.gain);
    field.noise = PerlinNoise<T>(m.seed);
    std::vector<typename PiecewiseLinearMap<T>::Knot> knots;
    for (const auto& [value, props] : m.knots) knots.push_back({T(value), splat<T>(props)});
    return Marble<T>(field, PiecewiseLinearMap<T>(std::move(knots)));
}

/// A described wood in scalar type T.
template <class T>
Wood<T> to_wood(const WoodDescription& w) {
    WoodParameters<T> params;
    params.ring_constant = T(w.parameters.ring_constant);
    params.ring_exponent = T(w.parameters.ring_exponent);
    params.year_jitter = T(w.parameters.year_jitter);
    params.grain_amplitude = T(w.parameters.grain_amplitude);
    params.grain_frequency = T(w.parameters.grain_frequency);
    params.seed = w.parameters.seed;
    return Wood<T>(splat<T>(w.dark), splat<T>(w.light), params);
}

// --- the compiled scene -----------------------------------------------------------------------

/// A build of a described scene stopped by its cancel flag (a signal, in the programs).
struct SceneBuildCancelled : std::runtime_error {
    SceneBuildCancelled() : std::runtime_error("the scene's build was cancelled") {}
};

/// One of the materials a description can name; Transmissive says whether glass is among them.
template <class T, bool Transmissive>
class DescribedMaterial {
public:
    using Scalar = T;
    using Phong = SimpleMaterial<T, Transmissive>;
    static constexpr bool may_transmit = Transmissive;
    static std::string type_name() { return Transmissive ? "described material (with glass)" : "described material"; }

    explicit DescribedMaterial(const MaterialDescription& d) : model_(convert(d)) {}
    /// A Phong or glass material named `name` (for the message when it is transparent and the
    /// scene was built opaque).
    DescribedMaterial(const LightingProperties<double>& p, const std::string& name) : model_(phong(p, name)) {}

    /// Whether the material is of model M (Phong, Marble<T> or Wood<T>).
    template <class M>
    bool is() const {
        if constexpr (std::is_same_v<M, Phong>) return std::holds_alternative<Phong>(model_);
        else return std::holds_alternative<Boxed<M>>(model_);
    }

    /// Whether the material reads texture coordinates (a custom one may).
    bool reads_texture_coordinates() const {
        const auto* custom = std::get_if<ErasedMaterial<T>>(&model_);
        return custom && custom->reads_texture_coordinates();
    }

    /// V is T or a packet of T; a custom material is asked lane by lane, for the lanes in `active`.
    template <class V>
    LightingProperties<V> properties(const SurfacePoint<V>& p, const MaterialOptions& o, const MaskOf<V>& active = MaskOf<V>(true)) const {
        auto of = [&](const auto& m) {
            if constexpr (std::is_same_v<V, T>) return m.properties(p, o);
            else return m.template properties<V>(p, o);
        };
        // Tested in turn rather than through std::visit, whose table of function pointers keeps
        // each model's code from being inlined into the shading (measured: frames 1–4 % slower).
        if (const auto* phong = std::get_if<Phong>(&model_)) return of(*phong);
        if (const auto* marble = std::get_if<Boxed<Marble<T>>>(&model_)) return of(**marble);
        if (const auto* wood = std::get_if<Boxed<Wood<T>>>(&model_)) return of(**wood);
        const auto& custom = *std::get_if<ErasedMaterial<T>>(&model_);
        if constexpr (std::is_same_v<V, T>) return custom.properties(p, o);
        else return custom.properties(p, o, active);
    }

private:
    // Marble and wood are held on the heap, so that a material of any model is the size of a
    // Phong one (72 bytes in float, not 168): a described sphere is 120 bytes, not 216. A copy
    // copies the model (objects are copied once per scene, not per ray). Not a shared_ptr: with
    // one, GCC's sanitizer build of tests/test_packet.cpp compiled for over 34 minutes instead
    // of 6 (2-core AMD EPYC, Zen 5).
    template <class M>
    class Boxed {
    public:
        explicit Boxed(M model) : model_(std::make_unique<const M>(std::move(model))) {}
        Boxed(const Boxed& other) : model_(std::make_unique<const M>(*other.model_)) {}
        Boxed(Boxed&&) noexcept = default;
        Boxed& operator=(const Boxed& other) {
            model_ = std::make_unique<const M>(*other.model_);
            return *this;
        }
        Boxed& operator=(Boxed&&) noexcept = default;
        ~Boxed() = default;
        const M& operator*() const { return *model_; }

    private:
        std::unique_ptr<const M> model_;
    };
    using Model = std::variant<Phong, Boxed<Marble<T>>, Boxed<Wood<T>>, ErasedMaterial<T>>;

    static Phong phong(const LightingProperties<double>& p, const std::string& name) {
        if (!Transmissive && max_channel(p.transparency) > 0)
            throw std::invalid_argument("material '" + name + "' is transparent but the scene was built opaque");
        return Phong(splat<T>(p));
    }

    static Model convert(const MaterialDescription& d) {
        if (const auto* p = std::get_if<LightingProperties<double>>(&d.model)) return phong(*p, d.name);
        if (const auto* m = std::get_if<MarbleDescription>(&d.model)) return Boxed<Marble<T>>(to_marble<T>(*m));
        if (const auto* custom = std::get_if<std::shared_ptr<const CustomMaterialDescription>>(&d.model)) {
            ErasedMaterial<T> m = (*custom)->material(std::type_identity<T>{});
            if (!Transmissive && m.may_transmit())
                throw std::invalid_argument("material '" + d.name + "' may be transparent but the scene was built opaque");
            return m;
        }
        return Boxed<Wood<T>>(to_wood<T>(std::get<WoodDescription>(d.model)));
    }

    Model model_;
};

/// The object types of a described scene: five kinds of shape, and triangle meshes when Meshes.
template <class T, bool Transmissive, bool Meshes, class M = DescribedMaterial<T, Transmissive>>
using DescribedSceneBase =
    std::conditional_t<Meshes,
                       Scene<T, Object<Sphere<T>, M>, Object<Plane<T>, M>, Object<Transformed<Sphere<T>>, M>,
                             Object<Transformed<FiniteCone<T>>, M>, Object<CsgTree<T>, M>, Object<TriangleMesh<T>, M>>,
                       Scene<T, Object<Sphere<T>, M>, Object<Plane<T>, M>, Object<Transformed<Sphere<T>>, M>,
                             Object<Transformed<FiniteCone<T>>, M>, Object<CsgTree<T>, M>>>;

/// The scene a description compiles to, with what it needs to move its objects in time.
/// Meshes: whether it has an object type for triangle meshes (a scene without meshes compiles no
/// mesh code).
template <class T, bool Transmissive, bool Meshes = false>
class DescribedScene : public DescribedSceneBase<T, Transmissive, Meshes> {
public:
    using Base = DescribedSceneBase<T, Transmissive, Meshes>;

    /// Moves every object with a motion to `time`, in place (nothing is allocated).
    void set_time(double time) {
        for (const Moving& m : moving_) {
            Base::for_each_type([&]<std::size_t I>() {
                if (I != m.type_index) return;
                using O = typename Base::template ObjectType<I>;
                auto& shape = this->template object<O>(m.object_index).shape;
                using S = std::remove_cvref_t<decltype(shape)>;
                const Vec3<T> by = m.motion.template offset<T>(time);
                if constexpr (std::is_same_v<S, CsgTree<T>>) shape.place_translated(std::get<S>(m.rest), by);
                else if constexpr (!is_triangle_mesh<S>) shape = whitted::translated(std::get<S>(m.rest), by);  // meshes do not move
            });
        }
    }
    bool animated() const { return !moving_.empty(); }

private:
    template <class, bool, bool>
    friend class DescribedSceneBuilder;

    using Shape = std::variant<Sphere<T>, Plane<T>, Transformed<Sphere<T>>, Transformed<FiniteCone<T>>, CsgTree<T>>;
    struct Moving {
        std::size_t type_index, object_index;
        Shape rest;  ///< the shape at offset 0
        MotionDescription motion;
    };

    std::vector<Moving> moving_;
};

/// Builds the compiled scene of a description (DescribedScene's friend).
template <class T, bool Transmissive, bool Meshes = false>
class DescribedSceneBuilder {
public:
    using SceneT = DescribedScene<T, Transmissive, Meshes>;
    using Material = DescribedMaterial<T, Transmissive>;

    /// The scene at `time`. A raised `cancel` stops the build within a few thousand objects
    /// (a millisecond) with SceneBuildCancelled: ten million spheres take about 0.4 s.
    static SceneT build(const SceneDescription& d, double time, const std::atomic<bool>* cancel = nullptr) {
        SceneT scene;
        scene.background = Rgb<T>(d.background);
        scene.ambient_light = Rgb<T>(d.ambient_light);
        for (const PointLight<double>& l : d.lights) scene.add(PointLight<T>{Vec3<T>(l.position), Rgb<T>(l.color)});
        // Only the materials objects use: an unused glass must not refuse an opaque scene type.
        std::vector<std::optional<Material>> materials(d.materials.size());
        const auto material_at = [&](std::size_t i) -> const Material& {
            std::optional<Material>& used = materials.at(i);
            if (!used) used.emplace(d.materials[i]);
            return *used;
        };
        std::size_t built = 0;
        for (const ObjectDescription& o : d.objects) {
            check_cancel(cancel, ++built);
            const Material& material = material_at(o.material);
            std::visit(
                [&](auto shape) {
                    using S = decltype(shape);
                    using O = Object<S, Material>;
                    if (o.motion.kind != MotionDescription::Kind::none) {
                        scene.moving_.push_back({index_of<O>(), scene.template objects<O>().size(), shape, o.motion});
                    }
                    scene.add(O{std::move(shape), material, o.name});
                },
                compiled_shape(o.shape));
        }
        add_sphere_sets(scene, d, cancel);
        if (d.has_meshes()) {
            if constexpr (Meshes) {
                for (const MeshDescription& m : d.meshes)
                    scene.add(Object<TriangleMesh<T>, Material>{TriangleMesh<T>(m.mesh, m.frame.template to_world<T>()), material_at(m.material), m.name});
            } else {
                throw std::invalid_argument("the description has triangle meshes but its scene type has none (DescribedScene<T, Transmissive, true> has)");
            }
        }
        scene.set_time(time);
        return scene;
    }

    /// The shape as the leanest type that holds it.
    static typename SceneT::Shape compiled_shape(const ShapeDescription& d) {
        using K = ShapeDescription::Kind;
        switch (d.kind) {
        case K::sphere: return sphere(d);
        case K::plane:
        case K::half_space: return plane(d);
        case K::finite_cone: return Transformed<FiniteCone<T>>(finite_cone<T>(T(d.height)), Transform<T>{});
        case K::transform: {
            const ShapeDescription& child = d.children.at(0);
            if (child.kind == K::sphere) return Transformed<Sphere<T>>(sphere(child), d.transform.template to_world<T>());
            if (child.kind == K::finite_cone)
                return Transformed<FiniteCone<T>>(finite_cone<T>(T(child.height)), d.transform.template to_world<T>());
            break;
        }
        default: break;
        }
        return tree(d, Transform<T>{}, false);
    }

private:
    /// A sphere set's spheres are described spheres: a sixth object type only for them made
    /// every described scene's frame 11-17 % slower (2-core AMD EPYC, Zen 5, same run), though
    /// none of the lab scenes has one.
    using SetSphere = Object<Sphere<T>, Material>;

    /// Each sphere of a set with its own Phong properties: the set's material with ambient and
    /// diffuse scaled by the sphere's colour.
    static void check_cancel(const std::atomic<bool>* cancel, std::size_t built) {
        if (cancel && built % 4096 == 1 && cancel->load(std::memory_order_relaxed)) throw SceneBuildCancelled();
    }

    static void add_sphere_sets(SceneT& scene, const SceneDescription& d, const std::atomic<bool>* cancel) {
        std::size_t count = 0;
        for (const SphereSetDescription& set : d.sphere_sets) count += set.size();
        if (count == 0) return;
        scene.template reserve<SetSphere>(scene.template objects<SetSphere>().size() + count);
        for (const SphereSetDescription& set : d.sphere_sets) {
            const auto column_fits = [&](const auto& column) { return column.empty() || column.size() == set.size(); };
            if (set.radii.size() != set.size() || !column_fits(set.colours) || !column_fits(set.properties) || !column_fits(set.positions))
                throw std::invalid_argument("sphere set '" + set.name + "': its columns differ in length");
            const LightingProperties<double>* phong = nullptr;  // the set's material, unless each sphere has its own
            const std::string* material_name = nullptr;
            if (set.properties.empty()) {
                const MaterialDescription& m = d.materials.at(set.material);
                phong = std::get_if<LightingProperties<double>>(&m.model);
                if (!phong) throw std::invalid_argument("sphere set '" + set.name + "': its material '" + m.name + "' is not Phong or glass");
                material_name = &m.name;
            }
            for (std::size_t i = 0; i < set.size(); ++i) {
                check_cancel(cancel, i + 1);
                const LightingProperties<double>& own = phong ? *phong : set.properties[i];
                LightingProperties<double> p = own;
                if (!set.colours.empty()) {  // scaled in double, as a file that wrote the product would give it
                    const Rgb<double> c(set.colours[i]);
                    p.ambient = own.ambient * c;
                    p.diffuse = own.diffuse * c;
                }
                std::string name = set.name_of(i);
                Material material(p, material_name ? *material_name : name);  // a sphere's own properties go by its name
                scene.add(SetSphere{Sphere<T>(Vec3<T>(set.centres[i]), T(set.radii[i])), std::move(material), std::move(name)});
            }
        }
    }

    template <class O>
    static std::size_t index_of() {
        std::size_t index = 0, i = 0;
        SceneT::for_each_type([&]<std::size_t I>() {
            if (std::is_same_v<O, typename SceneT::template ObjectType<I>>) index = i;
            ++i;
        });
        return index;
    }

    static Sphere<T> sphere(const ShapeDescription& d) { return Sphere<T>(Vec3<T>(d.centre), T(d.radius)); }
    static Plane<T> plane(const ShapeDescription& d) { return Plane<T>(Vec3<T>(d.normal), Vec3<T>(d.point)); }

    /// A leaf under the transforms above it (none: `placed` false).
    template <class S>
    static CsgTree<T> leaf(S shape, const Transform<T>& to_world, bool placed) {
        if (placed) return CsgTree<T>(Transformed<S>(std::move(shape), to_world));
        return CsgTree<T>(std::move(shape));
    }

    static CsgTree<T> tree(const ShapeDescription& d, const Transform<T>& to_world, bool placed) {
        using K = ShapeDescription::Kind;
        switch (d.kind) {
        case K::sphere: return leaf(sphere(d), to_world, placed);
        case K::plane:
        case K::half_space: return leaf(plane(d), to_world, placed);
        case K::cone: return leaf(Cone<T>{}, to_world, placed);
        case K::custom: return CsgTree<T>(d.custom->shape(placed ? &to_world : nullptr));
        case K::finite_cone:
            return CsgTree<T>::intersect(leaf(Cone<T>{}, to_world, placed),
                                         leaf(HalfSpace<T>({T(0), T(0), T(1)}, {T(0), T(0), T(d.height)}), to_world, placed));
        case K::transform: return tree(d.children.at(0), to_world * d.transform.template to_world<T>(), true);
        case K::unite:
        case K::intersect:
        case K::subtract: {
            // A list of operands is combined as a balanced tree, in order, so that its depth grows
            // with the logarithm of its length: a ∪ b ∪ c ∪ d = (a ∪ b) ∪ (c ∪ d), and
            // a − b − c − d = a − ((b ∪ c) ∪ d).
            std::vector<CsgTree<T>> operands;
            operands.reserve(d.children.size());
            for (const ShapeDescription& child : d.children) operands.push_back(tree(child, to_world, placed));
            if (d.kind == K::subtract) return CsgTree<T>::subtract(operands.at(0), balanced(operands, 1, operands.size(), K::unite));
            return balanced(operands, 0, operands.size(), d.kind);
        }
        }
        throw std::invalid_argument("whitted: unknown shape kind");
    }

    /// operands[begin, end) combined by `kind` (unite or intersect) as a balanced tree.
    static CsgTree<T> balanced(const std::vector<CsgTree<T>>& operands, std::size_t begin, std::size_t end, ShapeDescription::Kind kind) {
        if (end - begin == 1) return operands.at(begin);
        const std::size_t middle = begin + (end - begin) / 2;
        const CsgTree<T> left = balanced(operands, begin, middle, kind), right = balanced(operands, middle, end, kind);
        return kind == ShapeDescription::Kind::unite ? CsgTree<T>::unite(left, right) : CsgTree<T>::intersect(left, right);
    }
};

/// Whether a described scene's type has the refraction path only when one of its materials is
/// transparent and mesh objects only when it has a mesh (the default), or always
/// (WHITTED_ONE_DESCRIBED_SCENE_TYPE: one scene type per scalar for every description, so that a
/// build which must instantiate little, the sanitizer's test build, compiles the tracer once per
/// scalar).
#if defined(WHITTED_ONE_DESCRIBED_SCENE_TYPE)
inline constexpr bool described_scene_types_by_transparency = false;
#else
inline constexpr bool described_scene_types_by_transparency = true;
#endif

/// Calls f(std::integral_constant<bool, Transmissive>, std::integral_constant<bool, Meshes>) for
/// the scene type a description takes: refraction only when a material is transparent, mesh
/// objects only when it has a mesh. A scene with meshes always has the refraction path: one
/// scene type more per scalar, not two.
template <class F>
decltype(auto) with_described_scene_type(const SceneDescription& d, F&& f) {
    using Yes = std::true_type;
    using No = std::false_type;
    if constexpr (described_scene_types_by_transparency) {
        if (!d.has_meshes()) {
            if (!d.transmits()) return f(No{}, No{});
            return f(Yes{}, No{});
        }
    }
    return f(Yes{}, Yes{});
}

/// Builds the scene a description compiles to at `time` and calls f(scene) with it, in the
/// scene type with_described_scene_type chooses.
template <class T, class F>
decltype(auto) with_described_scene(const SceneDescription& d, double time, F&& f) {
    return with_described_scene_type(d, [&](auto transmissive, auto meshes) -> decltype(auto) {
        return f(DescribedSceneBuilder<T, decltype(transmissive)::value, decltype(meshes)::value>::build(d, time));
    });
}

}  // namespace whitted
