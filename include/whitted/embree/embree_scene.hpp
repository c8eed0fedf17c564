#pragma once
// A scene traversed by Embree (target whitted::embree): the same objects and the same queries
// as Scene, so the integrator, the renderer and the viewer work unchanged with either.
//
// Each object type whose objects report bounds becomes one Embree user geometry holding all of
// them (primitive i = the i-th bounded object of that type), with bounds, intersect and occluded
// callbacks that call the very same analytic shape code as Scene. Unbounded objects (planes,
// infinite cones, CSG trees without bounds) are tested directly, next to Embree's traversal, and
// the nearest of both wins.
//
// Exactness. Embree only culls: every hit is decided by the shape code on the query's own Ray<T>,
// so EmbreeScene returns Scene's hits as long as no box that Scene's answer lies in is culled.
// Three things could cull one (docs/embree.md gives the argument in full):
// - the box itself: object bounds are rounded outward in T and again to float, and every box is
//   padded by g = 2⁻¹⁹·S (S the largest coordinate magnitude of the bounded objects), which
//   covers where a computed hit may lie off its exact surface and where Embree's float ray
//   (rounded from a double one) may lie off the query ray;
// - the ray's own rounding: a double ray is first moved along itself to where it enters the
//   scene's box (in double), so its float copy is rounded at the scene's magnitude, not at the
//   origin's; rays whose origin is too far for even that (2²⁸·S in double, 2¹⁰·S in float, where
//   Scene's own arithmetic makes errors beyond g) are answered by Scene's loop over the objects;
// - the prune distance: rounded up, plus 2⁻²⁰ relative and the time the ray takes to cross g.
// Directions are rescaled as Scene rescales them (QueryRay), so no finite non-zero direction
// trips Embree's ray checks.
//
// Threads that trace should run with flush-to-zero and denormals-are-zero set, as Embree asks;
// `render` calls `render_thread_guard()` on each worker, which sets both and restores the
// previous mode afterwards (flush_denormals.hpp).
//
// The hit rules are HitCollector's (scene/hit_collector.hpp), as in Scene: the callbacks only
// offer each primitive's hit to the query's collector. The Embree 3/4 differences live in
// embree_api.hpp, the float conversions in float_ray.hpp.
//
// A triangle mesh (shape/triangle_mesh.hpp) is one user geometry whose primitives are its
// triangles, read from the mesh's own arrays (no copy), each tested by the mesh's watertight
// test in T, so that a mesh too answers as Scene's loop does. Embree's own triangle geometry
// was measured and not used: with RTC_SCENE_FLAG_ROBUST, 182 of 19 200 rays aimed at the shared
// edges and vertices of a closed icosphere passed through it (1 974 without the flag; Embree
// 3.13.5, docs/meshes.md). A transmit query counts a mesh once, where the ray first meets it:
// the callbacks note each transparent mesh's nearest crossing, and the collector is offered
// them after the traversal.

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "../scene/hit_collector.hpp"
#include "../scene/lane_queries.hpp"
#include "../scene/scene.hpp"
#include "../shape/triangle_mesh.hpp"
#include "device.hpp"
#include "embree_api.hpp"
#include "float_ray.hpp"
#include "flush_denormals.hpp"

namespace whitted {

template <class T, class... Objects>
class EmbreeScene {
public:
    using Scalar = T;
    using Objects_ = Scene<T, Objects...>;
    static constexpr std::size_t type_count = sizeof...(Objects);
    static constexpr bool may_transmit = Objects_::may_transmit;
    template <std::size_t I>
    using ObjectType = typename Objects_::template ObjectType<I>;

    Rgb<T> background;
    Rgb<T> ambient_light;

    /// Takes the objects and lights of `scene` and builds Embree's BVH over the bounded ones.
    /// A raised `cancel` (a signal handler may raise it) stops the build within Embree's next
    /// progress report, a few milliseconds, with EmbreeBuildCancelled.
    explicit EmbreeScene(Objects_ scene, std::shared_ptr<EmbreeDevice> device = std::make_shared<EmbreeDevice>(),
                         const std::atomic<bool>* cancel = nullptr)
        : background(scene.background), ambient_light(scene.ambient_light), objects_(std::move(scene)),
          device_(std::move(device)) {
        rtc_scene_ = rtcNewScene(device_->get());
        device_->check("rtcNewScene");
        // Robust: watertight box tests. Compact: a smaller BVH (measured: docs/embree.md).
        rtcSetSceneFlags(rtc_scene_, RTCSceneFlags(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT));
        if (cancel) {
            rtcSetSceneProgressMonitorFunction(
                rtc_scene_, [](void* flag, double) { return !static_cast<const std::atomic<bool>*>(flag)->load(std::memory_order_relaxed); },
                const_cast<std::atomic<bool>*>(cancel));
        }
        const auto stop_if_cancelled = [&] {
            if (cancel && cancel->load(std::memory_order_relaxed)) {
                rtcReleaseScene(rtc_scene_);
                rtc_scene_ = nullptr;
                device_->discard_error();  // RTC_ERROR_CANCELLED, if Embree got that far
                throw EmbreeBuildCancelled("Embree: the build was cancelled");
            }
        };
        measure_bounded_objects();
        stop_if_cancelled();
        [&]<std::size_t... I>(std::index_sequence<I...>) { ((add_type<I>(), stop_if_cancelled()), ...); }(std::index_sequence_for<Objects...>{});
        rtcCommitScene(rtc_scene_);
        stop_if_cancelled();  // Embree reports RTC_ERROR_CANCELLED: the flag says why
        device_->check("rtcCommitScene");
    }
    ~EmbreeScene() {
        if (rtc_scene_) rtcReleaseScene(rtc_scene_);
    }
    // The callbacks hold pointers into this object: it stays where it was built.
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    const std::vector<PointLight<T>>& lights() const { return objects_.lights(); }
    const Objects_& objects() const { return objects_; }
    std::size_t object_count() const { return objects_.object_count(); }
    std::size_t unbounded_count() const { return unbounded_.size(); }
    const EmbreeDevice& device() const { return *device_; }

    /// Memory of the objects, the index tables and Embree's BVH, in bytes.
    std::size_t memory_bytes() const {
        std::size_t bytes = std::size_t(std::max<std::int64_t>(0, device_->bytes_in_use()));
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            ((bytes += objects_.template objects<I>().capacity() * sizeof(ObjectType<I>) +
                       std::get<I>(types_).primitive_to_object.capacity() * sizeof(std::uint32_t) +
                       std::get<I>(types_).shapes.capacity() * sizeof(typename ObjectType<I>::ShapeType) + mesh_bytes<I>()),
             ...);
        }(std::index_sequence_for<Objects...>{});
        return bytes + unbounded_.capacity() * sizeof(Unbounded);
    }

    static constexpr std::uint64_t object_id(const SceneHit<T>& hit) { return Objects_::object_id(hit); }

    template <class F>
    decltype(auto) visit(const SceneHit<T>& hit, F&& f) const {
        return objects_.visit(hit, std::forward<F>(f));
    }

    FlushDenormalsGuard render_thread_guard() const { return {}; }

    /// The padding of every box handed to Embree (g above), in the scene's units.
    T box_padding() const { return padding_; }

    /// Nearest hit with 0 < t <= tmax.
    SceneHit<T> intersect(const Ray<T>& ray, T tmax = infinity<T>()) const {
        const QueryRay<T> query_ray(ray);
        Query query(query_ray, QueryMode::nearest, tmax);
        answer(query);
        const LaneHits<T> nearest = query.hits.nearest();
        return nearest.t < infinity<T>() ? nearest.template scene_hit<T>(0) : SceneHit<T>{};
    }

    /// Whether anything lies on the ray with 0 < t <= tmax.
    bool occluded(const Ray<T>& ray, T tmax) const {
        const QueryRay<T> query_ray(ray);
        Query query(query_ray, QueryMode::any, tmax);
        answer(query);
        return query.hits.blocked();
    }

    /// Light let through along the ray for 0 < t <= tmax: as Scene::transmittance, each object
    /// counted once (a user primitive sits in exactly one BVH leaf, so its callback runs at most
    /// once per query).
    Rgb<T> transmittance(const Ray<T>& ray, T tmax, const MaterialOptions& options) const {
        const QueryRay<T> query_ray(ray);
        Query query(query_ray, QueryMode::transmit, tmax, &options);
        answer(query);
        return query.hits.transmitted();
    }

    // The same three queries for a packet of rays (P = Packet<T>, 4, 8 or 16 lanes), traced by
    // Embree's packet traversal (rtcIntersect4/8/16, rtcOccluded4/8/16). Each lane is the query
    // the scalar functions above make of that lane's ray — the same rescaling, clipping, prune
    // distances and tie rule, the same shape code in the callbacks — so every lane's answer is
    // the scalar one, bit for bit; only the traversal is shared.

    /// Nearest hits of the active lanes (t = +∞ where none).
    template <class P>
        requires embree_packet_width<P>
    LaneHits<P> intersect_lanes(const Ray<P>& ray, const MaskOf<P>& active) const {
        PacketQuery<Lanes<P>::size> query(ray, active, QueryMode::nearest, infinity<T>());
        trace_lanes(query);
        LaneHits<P> hits{P(infinity<T>()), P(T(0)), P(T(0)), P(T(0))};
        for (int i = 0; i < Lanes<P>::size; ++i) {
            if (!query.active[std::size_t(i)]) continue;
            const LaneHits<T> h = query.lanes[std::size_t(i)].hits.nearest();
            if (!(h.t < infinity<T>())) continue;
            hits.t[i] = h.t;
            hits.type[i] = T(h.type);
            hits.index[i] = T(h.index);
            hits.surface[i] = h.surface;
        }
        return hits;
    }

    /// Active lanes with something on the ray for 0 < t <= 1 (shadow rays).
    template <class P>
        requires embree_packet_width<P>
    MaskOf<P> occluded_lanes(const Ray<P>& ray, const MaskOf<P>& active) const {
        PacketQuery<Lanes<P>::size> query(ray, active, QueryMode::any, T(1));
        trace_lanes(query);
        MaskOf<P> blocked(false);
        for (int i = 0; i < Lanes<P>::size; ++i)
            blocked[i] = query.active[std::size_t(i)] && query.lanes[std::size_t(i)].hits.blocked();
        return blocked;
    }

    /// Light let through each active lane's shadow ray for 0 < t <= 1 (zero where inactive).
    template <class P>
        requires embree_packet_width<P>
    Rgb<P> transmittance_lanes(const Ray<P>& ray, const MaskOf<P>& active, const MaterialOptions& options) const {
        PacketQuery<Lanes<P>::size> query(ray, active, QueryMode::transmit, T(1), &options);
        trace_lanes(query);
        Rgb<P> through(P(T(0)));
        for (int i = 0; i < Lanes<P>::size; ++i)
            if (query.active[std::size_t(i)]) set_lane(through, i, query.lanes[std::size_t(i)].hits.transmitted());
        return through;
    }

private:
    /// What a query keeps of the meshes it meets (a scene without mesh types keeps nothing).
    struct MeshNotes {
        /// transmit: the nearest crossing of each transparent mesh met, offered after the
        /// traversal (more meshes than this: every transparent mesh is tested directly).
        struct Crossing {
            std::uint32_t type, object;
            ShapeHit<T> hit;
        };
        std::array<Crossing, 8> crossings;
        std::uint8_t crossing_count = 0;
        bool crossings_overflow = false;
        /// The query's ray moved near the mesh last met (TriangleMesh::move_near), kept while
        /// Embree offers that mesh's triangles one after another.
        const TriangleMeshData* moved_near = nullptr;
        typename TriangleMesh<T>::MovedRay moved{};

        const typename TriangleMesh<T>::MovedRay& ray_near(const TriangleMesh<T>& mesh, const Ray<T>& ray) {
            if (moved_near != &mesh.data()) {
                moved = mesh.move_near(ray);
                moved_near = &mesh.data();
            }
            return moved;
        }
    };
    struct NoMeshNotes {};

    /// One ray's query: its collector, and where Embree's float copy of its ray starts.
    struct Query {
        HitCollector<T> hits;
        T shift = 0;        ///< where along the query ray Embree's float ray starts
        float slack = 0;    ///< the time Embree's ray takes to cross the box padding
        [[no_unique_address]] std::conditional_t<Objects_::has_mesh_type, MeshNotes, NoMeshNotes> meshes;

        Query(const QueryRay<T>& ray, QueryMode mode, T caller_tmax, const MaterialOptions* options = nullptr)
            : hits(mode, ray, caller_tmax, options) {}
        /// Relative widening of the prune distance: far above float's rounding of Embree's own
        /// traversal (2^-24), far below any gap between two objects' hits that matters.
        static constexpr float prune_margin = 0x1p-20f;
        /// The distance Embree may prune beyond, in its ray's parameter: never less than the
        /// query's limit, measured from the shifted start.
        float prune_distance() const {
            const T t = hits.limit();
            if (!(t < infinity<T>())) return std::numeric_limits<float>::infinity();
            const float f = embree_detail::round_up(t - shift);
            return f + std::fabs(f) * prune_margin + slack;
        }
    };

    /// Embree's context first, so the callbacks can cast back to it, then the queries of the
    /// ray or of the packet's lanes: a callback finds its lane's query through the ray's `id`
    /// (Embree may call back with another packet size or order than it was given).
    struct QueryContext {
        embree_detail::RayQueryContext context;
        Query* lanes;
        /// Packets only: the lanes' query rays side by side and each lane's current limit, so
        /// that a callback tests its primitive against all lanes at once.
        const Ray<Packet<T>>* rays = nullptr;
        T* limits = nullptr;

        explicit QueryContext(Query* queries) : lanes(queries) { embree_detail::init(context); }
    };

    /// The queries of a packet's W lanes: lane i's is what the scalar query of its ray would be.
    template <int W>
    struct PacketQuery {
        std::array<bool, std::size_t(W)> active;
        std::array<Ray<T>, std::size_t(W)> caller_rays;  ///< lane i's ray, which rays[i] refers to
        std::array<QueryRay<T>, std::size_t(W)> rays;
        std::array<Query, std::size_t(W)> lanes;

        Ray<Packet<T>> query_rays;  ///< lane i: rays[i].ray()
        alignas(64) std::array<T, std::size_t(W)> limits;

        template <class P>
        PacketQuery(const Ray<P>& ray, const MaskOf<P>& mask, QueryMode mode, T caller_tmax, const MaterialOptions* options = nullptr)
            : active(lane_flags(mask)),
              caller_rays(each_lane([&](int i) { return lane(ray, i); })),
              rays(each_lane([&](int i) { return QueryRay<T>(caller_rays[std::size_t(i)]); })),
              lanes(each_lane([&](int i) { return Query(rays[std::size_t(i)], mode, caller_tmax, options); })),
              query_rays(gather_ray<Packet<T>>([&](int i) { return rays[std::size_t(i)].ray(); })) {
            static_assert(Lanes<P>::size == W && Lanes<Packet<T>>::size == W);
        }
        PacketQuery(const PacketQuery&) = delete;  // the queries point into `rays`, which point into `caller_rays`
        PacketQuery& operator=(const PacketQuery&) = delete;

        template <class F>
        static auto each_lane(F&& f) {
            return [&]<std::size_t... I>(std::index_sequence<I...>) {
                return std::array{f(int(I))...};
            }(std::make_index_sequence<std::size_t(W)>{});
        }
    };

    /// Primitive i of a type's geometry is its i-th bounded object; when every object of the
    /// type is bounded (the usual case) that is object i and no table is kept. The primitives'
    /// shapes are kept again side by side, in primitive order: a callback then reads a few bytes
    /// per primitive, not the whole object (measured: 1M spheres, docs/performance.md). (Sorting
    /// the primitives in Morton order was measured too and not kept: docs/embree.md.)
    /// What a mesh's triangle geometry calls back with: its object.
    struct MeshGeometry {
        const EmbreeScene* self;
        std::uint32_t object;
    };
    template <class O>
    struct TypeData {
        const EmbreeScene* self = nullptr;
        std::vector<MeshGeometry> meshes;  ///< mesh types: one per object, in order
        std::uint32_t primitive_count = 0;
        std::vector<std::uint32_t> primitive_to_object;  ///< empty: identity
        std::vector<typename O::ShapeType> shapes;       ///< of the primitives
        std::uint32_t object(unsigned primitive) const {
            return primitive_to_object.empty() ? primitive : primitive_to_object[primitive];
        }
    };
    struct Unbounded {
        std::uint32_t type_index, object_index;
    };

    /// The box of the bounded objects, and from its magnitude S: the padding g = 2⁻¹⁹·S, the box
    /// a double ray is moved into (the objects' box padded by 2g), and how far from the origin a
    /// ray may start and still be traced by Embree. Rays from farther away (2¹⁰·S in float,
    /// 2²⁸·S in double, where Scene's own arithmetic — rounding the origin — errs by more than g)
    /// go through the object loop.
    void measure_bounded_objects() {
        Bounds3<T> box;
        Scene<T, Objects...>::for_each_type([&]<std::size_t I>() {
            for (const auto& object : objects_.template objects<I>()) {
                const auto b = object.shape.bounds();
                if (b && is_finite(b->lower) && is_finite(b->upper)) box = hull(box, *b);
            }
        });
        if (box.empty()) return;
        const T size = magnitude(box);
        padding_ = size * T(0x1p-19);
        entry_box_ = widened(box, T(2) * padding_);
        far_limit_ = size * (std::is_same_v<T, float> ? T(0x1p10) : T(0x1p28));
        near_limit_ = size * T(4);
    }

    template <std::size_t I>
    static constexpr bool is_mesh_type = is_triangle_mesh<typename ObjectType<I>::ShapeType>;

    template <std::size_t I>
    std::size_t mesh_bytes() const {
        std::size_t bytes = 0;
        if constexpr (is_mesh_type<I>)
            for (const auto& object : objects_.template objects<I>())
                bytes += object.shape.data().vertex_count() * sizeof(Vec3<float>) +
                         object.shape.data().triangle_count() * sizeof(TriangleMeshData::Triangle);
        return bytes;
    }

    /// Each mesh object of type I as an Embree user geometry of its triangles (primitive i:
    /// triangle i), with the boxes of the other user geometries (padded by g) and callbacks that
    /// test the triangle with the mesh's own watertight test.
    template <std::size_t I>
    void add_meshes() {
        auto& data = std::get<I>(types_);
        data.self = this;
        const auto& list = objects_.template objects<I>();
        data.meshes.reserve(list.size());  // the geometries point into it
        for (std::uint32_t k = 0; k < list.size(); ++k) {
            data.meshes.push_back({this, k});
            attach_user_geometry(unsigned(list[k].shape.triangle_count()), &data.meshes.back(), &triangle_bounds<I>,
                                 &triangle_intersect<I>, &triangle_occluded<I>);
        }
    }

    /// One user geometry of `count` primitives with its callbacks (`user`: what they are given).
    void attach_user_geometry(unsigned count, void* user, RTCBoundsFunction bounds_fn, RTCIntersectFunctionN intersect_fn,
                              RTCOccludedFunctionN occluded_fn) {
        RTCGeometry geometry = rtcNewGeometry(device_->get(), RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(geometry, count);
        rtcSetGeometryUserData(geometry, user);
        rtcSetGeometryBoundsFunction(geometry, bounds_fn, user);
        rtcSetGeometryIntersectFunction(geometry, intersect_fn);
        rtcSetGeometryOccludedFunction(geometry, occluded_fn);
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(rtc_scene_, geometry);
        rtcReleaseGeometry(geometry);
        device_->check("building a user geometry");
    }

    template <std::size_t I>
    static void triangle_bounds(const RTCBoundsFunctionArguments* args) {
        const auto& mesh = *static_cast<const MeshGeometry*>(args->geometryUserPtr);
        const auto [a, b, c] = mesh.self->objects_.template objects<I>()[mesh.object].shape.triangle(args->primID);
        *args->bounds_o = embree_detail::float_bounds(widened(Bounds3<T>::of({a, b, c}), mesh.self->padding_));
    }

    template <std::size_t I>
    static void triangle_intersect(const RTCIntersectFunctionNArguments* args) {
        const auto& mesh = *static_cast<const MeshGeometry*>(args->geometryUserPtr);
        const QueryContext& c = *reinterpret_cast<const QueryContext*>(args->context);
        const unsigned n = args->N;
        RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, n);
        RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, n);
        for (unsigned k = 0; k < n; ++k) {
            if (!args->valid[k]) continue;
            const unsigned lane = RTCRayN_id(rays, n, k);
            Query& q = c.lanes[lane];
            if (mesh.self->template offer_triangle<I>(mesh.object, args->primID, q)) {
                RTCRayN_tfar(rays, n, k) = q.prune_distance();
                RTCHitN_geomID(hits, n, k) = args->geomID;
                RTCHitN_primID(hits, n, k) = args->primID;
            }
            if (c.limits) c.limits[lane] = q.hits.limit();
        }
    }

    template <std::size_t I>
    static void triangle_occluded(const RTCOccludedFunctionNArguments* args) {
        const auto& mesh = *static_cast<const MeshGeometry*>(args->geometryUserPtr);
        const QueryContext& c = *reinterpret_cast<const QueryContext*>(args->context);
        for (unsigned k = 0; k < args->N; ++k) {
            if (!args->valid[k]) continue;
            Query& q = c.lanes[RTCRayN_id(args->ray, args->N, k)];
            if (mesh.self->template offer_triangle<I>(mesh.object, args->primID, q) && q.hits.blocked())
                RTCRayN_tfar(args->ray, args->N, k) = -std::numeric_limits<float>::infinity();  // Embree's "occluded"
        }
    }

    /// Triangle `primitive` of mesh object `object_index` tested against q and its hit offered
    /// (noted instead, for a transmit query and a transparent mesh). Returns whether it changed
    /// the answer.
    template <std::size_t I>
    bool offer_triangle(std::uint32_t object_index, unsigned primitive, Query& q) const {
        const auto& object = objects_.template objects<I>()[object_index];
        const ShapeHit<T> h = object.shape.intersect_triangle(SurfaceId(primitive), q.meshes.ray_near(object.shape, q.hits.ray()), q.hits.limit());
        if (!h.hit()) return false;
        if constexpr (material_may_transmit<typename ObjectType<I>::MaterialType>()) {
            if (q.hits.mode() == QueryMode::transmit) {
                note_crossing(q, std::uint32_t(I), object_index, h);
                return false;  // on through the mesh: its other crossings are noted too
            }
        }
        return any(offer<I>(object_index, {h.t, T(h.surface)}, q));
    }

    static void note_crossing(Query& q, std::uint32_t type, std::uint32_t object, const ShapeHit<T>& h) {
        MeshNotes& m = q.meshes;
        for (std::uint8_t i = 0; i < m.crossing_count; ++i) {
            auto& c = m.crossings[i];
            if (c.type == type && c.object == object) {
                if (h.t < c.hit.t) c.hit = h;
                return;
            }
        }
        if (m.crossing_count == m.crossings.size()) m.crossings_overflow = true;
        else m.crossings[m.crossing_count++] = {type, object, h};
    }

    /// transmit: each transparent mesh met, offered once at its nearest crossing.
    void offer_crossings(Query& q) const {
        if constexpr (!Objects_::has_mesh_type) return;
        else offer_noted_crossings(q);
    }
    void offer_noted_crossings(Query& q) const {
        const MeshNotes& m = q.meshes;
        if (m.crossings_overflow) {
            Scene<T, Objects...>::for_each_type([&]<std::size_t I>() {
                if constexpr (is_mesh_type<I> && material_may_transmit<typename ObjectType<I>::MaterialType>())
                    for (std::uint32_t k = 0; k < objects_.template objects<I>().size() && q.hits.open(); ++k) test_object<I>(k, q);
            });
            return;
        }
        for (std::uint8_t i = 0; i < m.crossing_count && q.hits.open(); ++i) {
            const auto& c = m.crossings[i];
            with_type(c.type, [&]<std::size_t I>() { (void)offer<I>(c.object, {c.hit.t, T(c.hit.surface)}, q); });
        }
    }

    template <std::size_t I>
    void add_type() {
        if constexpr (is_mesh_type<I>) {
            add_meshes<I>();
            return;
        }
        auto& data = std::get<I>(types_);
        data.self = this;
        const auto& list = objects_.template objects<I>();
        std::vector<std::uint32_t> bounded;
        for (std::uint32_t k = 0; k < list.size(); ++k) {
            const auto b = list[k].shape.bounds();
            if (b && is_finite(b->lower) && is_finite(b->upper)) bounded.push_back(k);
            else unbounded_.push_back({std::uint32_t(I), k});
        }
        data.primitive_count = std::uint32_t(bounded.size());
        if (bounded.empty()) return;
        data.shapes.reserve(bounded.size());
        for (const std::uint32_t k : bounded) data.shapes.push_back(list[k].shape);
        if (bounded.size() < list.size()) data.primitive_to_object = std::move(bounded);
        attach_user_geometry(data.primitive_count, &data, &bounds_callback<I>, &intersect_callback<I>, &occluded_callback<I>);
    }

    template <std::size_t I>
    static void bounds_callback(const RTCBoundsFunctionArguments* args) {
        const auto& data = *static_cast<const TypeData<ObjectType<I>>*>(args->geometryUserPtr);
        *args->bounds_o = embree_detail::float_bounds(widened(*data.shapes[args->primID].bounds(), data.self->padding_));
    }

    /// The analytic test of one object against the query, shared by callbacks and the direct
    /// tests of unbounded objects. Returns true if Embree should stop (or shorten) the ray.
    template <std::size_t I>
    bool test_object(std::uint32_t object_index, Query& q) const {
        return offer<I>(object_index, intersect_on_lanes(objects_.template objects<I>()[object_index].shape, q.hits.ray(), q.hits.limit(), true), q);
    }

    /// test_object for primitive p of type I's geometry, from the shapes kept side by side.
    template <std::size_t I>
    bool test_primitive(const TypeData<ObjectType<I>>& data, unsigned p, Query& q) const {
        return offer<I>(data.object(p), intersect_on_lanes(data.shapes[p], q.hits.ray(), q.hits.limit(), true), q);
    }

    /// Offers the object's hit h (found by the scalar or the packet shape code: they agree bit
    /// for bit) to the query. Returns true if Embree should stop (or shorten) the ray.
    template <std::size_t I>
    bool offer(std::uint32_t object_index, const LaneHit<T>& h, Query& q) const {
        return q.hits.offer(std::uint32_t(I), object_index, objects_.template objects<I>()[object_index], h);
    }

    /// Calls `f.template operator()<I>()` for the object type I numbered `type_index`.
    template <class F>
    static void with_type(std::uint32_t type_index, F&& f) {
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            ((type_index == I ? f.template operator()<I>() : void()), ...);
        }(std::index_sequence_for<Objects...>{});
    }

    void test_unbounded(const Unbounded& u, Query& q) const {
        with_type(u.type_index, [&]<std::size_t I>() { (void)test_object<I>(u.object_index, q); });
    }

    /// A callback's rays, one per lane of the query's packet in order? Then the primitive is
    /// tested against all of them at once: `valid` as a mask, the limits as a packet.
    static bool packet_order(const QueryContext& c, const int* valid, RTCRayN* rays, unsigned n, MaskOf<Packet<T>>& lanes) {
        if (!c.rays || n != unsigned(Lanes<Packet<T>>::size)) return false;
        for (unsigned k = 0; k < n; ++k) {
            if (valid[k] && RTCRayN_id(rays, n, k) != k) return false;
            lanes[int(k)] = valid[k] != 0;
        }
        return true;
    }

    /// The primitive's hits on the lanes of a packet query (`update` applies each taken hit).
    template <std::size_t I, class Update>
    void test_packet(const TypeData<ObjectType<I>>& data, unsigned primitive, const QueryContext& c, const MaskOf<Packet<T>>& lanes,
                     Update&& update) const {
        test_lanes<I>(data.shapes[primitive], data.object(primitive), *c.rays, c.limits, c.lanes, lanes, update);
    }

    /// Object `object_index` of type I (its shape `shape`) tested against the lanes of a packet
    /// query at once: `rays` the lanes' query rays, `limits` their limits (kept up to date),
    /// `queries` their queries. The packet shape code finds the scalar code's hits bit for bit,
    /// so each lane's query sees what its own scalar test would give it.
    template <std::size_t I, class Shape, class Update>
    void test_lanes(const Shape& shape, std::uint32_t object_index, const Ray<Packet<T>>& rays, T* limits, Query* queries,
                    const MaskOf<Packet<T>>& lanes, Update&& update) const {
        using P = Packet<T>;
        const P limit = load_lanes<P>(limits);
        const PacketHit<P> h = intersect_packet(shape, rays, select(lanes, limit, P(-infinity<T>())), lanes);
        const auto hit_lanes = lanes && h.t < infinity<T>();
        if (none(hit_lanes)) return;
        const auto found = lane_flags(hit_lanes);
        for (int k = 0; k < Lanes<P>::size; ++k) {
            if (!found[std::size_t(k)]) continue;
            Query& q = queries[k];
            if (offer<I>(object_index, {T(h.t[k]), T(h.surface[k])}, q)) update(unsigned(k), q);
            limits[k] = q.hits.limit();
        }
    }

    /// The unbounded objects tested against the lanes `lanes` of a packet query, as
    /// test_unbounded tests one query: in order, a lane leaving off once something stops it.
    template <int W>
    void test_unbounded_lanes(PacketQuery<W>& query, MaskOf<Packet<T>> lanes) const {
        for (int i = 0; i < W; ++i) query.limits[std::size_t(i)] = query.lanes[std::size_t(i)].hits.limit();
        for (const Unbounded& u : unbounded_) {
            if (none(lanes)) return;
            with_type(u.type_index, [&]<std::size_t I>() {
                test_lanes<I>(objects_.template objects<I>()[u.object_index].shape, u.object_index, query.query_rays,
                              query.limits.data(), query.lanes.data(), lanes, [](unsigned, const Query&) {});
            });
            for (int i = 0; i < W; ++i) lanes[i] = lanes[i] && query.lanes[std::size_t(i)].hits.open();
        }
    }

    template <std::size_t I>
    static void intersect_callback(const RTCIntersectFunctionNArguments* args) {
        const auto& data = *static_cast<const TypeData<ObjectType<I>>*>(args->geometryUserPtr);
        const QueryContext& c = *reinterpret_cast<const QueryContext*>(args->context);
        const unsigned n = args->N;
        RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, n);
        RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, n);
        const auto shorten = [&](unsigned k, const Query& q) {
            RTCRayN_tfar(rays, n, k) = q.prune_distance();
            RTCHitN_geomID(hits, n, k) = args->geomID;
            RTCHitN_primID(hits, n, k) = args->primID;
        };
        MaskOf<Packet<T>> lanes(false);
        if (packet_order(c, args->valid, rays, n, lanes)) {
            data.self->template test_packet<I>(data, args->primID, c, lanes, shorten);
            return;
        }
        for (unsigned k = 0; k < n; ++k) {
            if (!args->valid[k]) continue;
            const unsigned lane = RTCRayN_id(rays, n, k);
            Query& q = c.lanes[lane];
            if (data.self->template test_primitive<I>(data, args->primID, q)) shorten(k, q);
            if (c.limits) c.limits[lane] = q.hits.limit();
        }
    }

    template <std::size_t I>
    static void occluded_callback(const RTCOccludedFunctionNArguments* args) {
        const auto& data = *static_cast<const TypeData<ObjectType<I>>*>(args->geometryUserPtr);
        const QueryContext& c = *reinterpret_cast<const QueryContext*>(args->context);
        const unsigned n = args->N;
        const auto stop = [&](unsigned k, const Query& q) {
            if (q.hits.blocked()) RTCRayN_tfar(args->ray, n, k) = -std::numeric_limits<float>::infinity();  // Embree's "occluded"
        };
        MaskOf<Packet<T>> lanes(false);
        if (packet_order(c, args->valid, args->ray, n, lanes)) {
            data.self->template test_packet<I>(data, args->primID, c, lanes, stop);
            return;
        }
        for (unsigned k = 0; k < n; ++k) {
            if (!args->valid[k]) continue;
            Query& q = c.lanes[RTCRayN_id(args->ray, n, k)];
            if (data.self->template test_primitive<I>(data, args->primID, q)) stop(k, q);
        }
    }

    /// Every bounded object tested in turn, as Scene does: for rays from too far away.
    void test_all_bounded(Query& q) const {
        Scene<T, Objects...>::for_each_type([&]<std::size_t I>() {
            if constexpr (is_mesh_type<I>) {
                for (std::uint32_t k = 0; k < objects_.template objects<I>().size() && q.hits.open(); ++k) test_object<I>(k, q);
            } else {
                const auto& data = std::get<I>(types_);
                for (std::uint32_t p = 0; p < data.primitive_count && q.hits.open(); ++p) test_object<I>(data.object(p), q);
            }
        });
    }

    /// Prepares query q for Embree's traversal, or answers it without (returns false): nothing
    /// to trace, or an origin too far for Embree's float ray (then the object loop answers).
    bool float_ray(Query& q, embree_detail::FloatRay& out) const {
        if (q.hits.settled() || entry_box_.empty()) return false;
        const Ray<T>& r = q.hits.ray();
        if (!(max_abs(r.origin) <= far_limit_)) {
            test_all_bounded(q);
            return false;
        }
        Vec3<T> start = r.origin;
        if constexpr (!std::is_same_v<T, float>) {
            // Start Embree's float ray where the query ray enters the scene, so that rounding it
            // to float moves it by the scene's magnitude times 2⁻²⁴, not the origin's.
            const auto [enter, exit] = embree_detail::clip(r, entry_box_);
            if (!(enter <= exit) || exit < T(0) || enter > q.hits.limit()) return false;  // no box can be met
            if (enter > T(0)) q.shift = enter;
            if (q.shift > T(0)) start = r.at(q.shift);
        } else if (!(max_abs(r.origin) <= near_limit_)) {
            // A float ray from farther than 4·S: Embree's box tests subtract its origin from the
            // boxes, which rounds by |o|·2⁻²⁴, more than the padding g where |o| nears 2¹⁰·S, so
            // it too starts where it enters the scene. That point is found in double, at a
            // float parameter at or before it (so that t − shift is exact), and rounded once.
            const Ray<double> wide{Vec3<double>(r.origin), Vec3<double>(r.direction)};
            const auto [enter, exit] = embree_detail::clip(wide, Bounds3<double>{Vec3<double>(entry_box_.lower), Vec3<double>(entry_box_.upper)});
            if (!(enter <= exit) || exit < 0.0 || enter > double(q.hits.limit())) return false;  // no box can be met
            if (enter > 0.0) {
                q.shift = embree_detail::round_down(enter);
                start = Vec3<T>(wide.origin + wide.direction * double(q.shift));
            }
        }
        out = {{float(start.x), float(start.y), float(start.z)},
               {float(r.direction.x), float(r.direction.y), float(r.direction.z)},
               0.0f};
        q.slack = embree_detail::round_up(T(2) * padding_ / max_abs(r.direction));
        out.tfar = q.prune_distance();
        return true;
    }

    /// Runs Embree's traversal for the query (nearest: rtcIntersect1; any, transmit: rtcOccluded1).
    void trace(Query& q) const {
        embree_detail::FloatRay f;
        if (!float_ray(q, f)) return;
        RTCRayHit rayhit{};
        RTCRay& ray = rayhit.ray;
        ray.org_x = f.org[0];
        ray.org_y = f.org[1];
        ray.org_z = f.org[2];
        ray.dir_x = f.dir[0];
        ray.dir_y = f.dir[1];
        ray.dir_z = f.dir[2];
        ray.tnear = 0.0f;
        ray.tfar = f.tfar;
        ray.mask = 0xffffffffu;
        ray.id = 0;
        rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        QueryContext c(&q);
        if (q.hits.mode() == QueryMode::nearest) embree_detail::intersect1(rtc_scene_, c.context, rayhit);
        else embree_detail::occluded1(rtc_scene_, c.context, ray);
        if (q.hits.mode() == QueryMode::transmit) offer_crossings(q);
    }

    /// The unbounded objects tested directly (in order, until the answer is settled), then
    /// Embree's traversal of the bounded ones.
    void answer(Query& q) const {
        for (const Unbounded& u : unbounded_) {
            if (q.hits.settled()) return;
            test_unbounded(u, q);
        }
        trace(q);
    }

    /// Each active lane's query as `intersect`/`occluded`/`transmittance` make it (unbounded
    /// objects first), then one packet traversal for the lanes Embree must see.
    template <int W>
    void trace_lanes(PacketQuery<W>& query) const {
        using Queries = embree_detail::PacketQueries<W>;
        alignas(64) typename Queries::RayHit rayhit{};
        alignas(64) int valid[W];
        bool any_valid = false;
        MaskOf<Packet<T>> traced(false);
        for (int i = 0; i < W; ++i) traced[i] = query.active[std::size_t(i)] && query.rays[std::size_t(i)].valid();
        if (!unbounded_.empty()) test_unbounded_lanes(query, traced);
        for (int i = 0; i < W; ++i) {
            const auto k = std::size_t(i);
            valid[i] = 0;
            rayhit.ray.id[i] = unsigned(i);
            rayhit.ray.tnear[i] = 0.0f;
            rayhit.ray.tfar[i] = -std::numeric_limits<float>::infinity();
            rayhit.ray.mask[i] = 0xffffffffu;
            rayhit.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
            if (!traced[i]) continue;
            Query& q = query.lanes[k];
            embree_detail::FloatRay f;
            if (!float_ray(q, f)) continue;
            rayhit.ray.org_x[i] = f.org[0];
            rayhit.ray.org_y[i] = f.org[1];
            rayhit.ray.org_z[i] = f.org[2];
            rayhit.ray.dir_x[i] = f.dir[0];
            rayhit.ray.dir_y[i] = f.dir[1];
            rayhit.ray.dir_z[i] = f.dir[2];
            rayhit.ray.tfar[i] = f.tfar;
            valid[i] = -1;
            any_valid = true;
        }
        if (!any_valid) return;
        for (int i = 0; i < W; ++i) query.limits[std::size_t(i)] = query.lanes[std::size_t(i)].hits.limit();
        QueryContext c(query.lanes.data());
        c.rays = &query.query_rays;
        c.limits = query.limits.data();
        if (query.lanes[0].hits.mode() == QueryMode::nearest) Queries::intersect(valid, rtc_scene_, c.context, rayhit);
        else Queries::occluded(valid, rtc_scene_, c.context, rayhit.ray);
        if (query.lanes[0].hits.mode() == QueryMode::transmit)
            for (int i = 0; i < W; ++i)
                if (valid[i]) offer_crossings(query.lanes[std::size_t(i)]);
    }

    Objects_ objects_;
    std::shared_ptr<EmbreeDevice> device_;
    RTCScene rtc_scene_ = nullptr;
    std::tuple<TypeData<Objects>...> types_;
    std::vector<Unbounded> unbounded_;
    T padding_ = 0;
    Bounds3<T> entry_box_{};  ///< empty: no bounded object
    T far_limit_ = 0;
    T near_limit_ = 0;  ///< float: rays from farther away start where they enter the scene
};

template <class T, class... Objects>
EmbreeScene(Scene<T, Objects...>) -> EmbreeScene<T, Objects...>;

/// The EmbreeScene type for a Scene type.
template <class SceneT>
struct EmbreeSceneFor;
template <class T, class... Objects>
struct EmbreeSceneFor<Scene<T, Objects...>> {
    using type = EmbreeScene<T, Objects...>;
};
/// A scene type that extends a Scene (and names it Base) is traced as that Scene.
template <class Derived>
    requires requires { typename Derived::Base; }
struct EmbreeSceneFor<Derived> : EmbreeSceneFor<typename Derived::Base> {};

}  // namespace whitted
