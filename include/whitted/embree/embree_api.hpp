#pragma once
// The few Embree calls whose spelling differs between Embree 3 and Embree 4, behind one name
// each: the query context, single-ray and packet queries. WHITTED_EMBREE4 (set by the
// whitted::embree target) says which one device.hpp included.

#include "../math/lanes.hpp"
#include "device.hpp"

namespace whitted {

/// Packets Embree's packet queries take: 4, 8 or 16 lanes. (Two double lanes, SSE without AVX,
/// are not one of them: such builds trace Embree scenes one ray at a time.)
template <class P>
concept embree_packet_width = is_packet_v<P> && (Lanes<P>::size == 4 || Lanes<P>::size == 8 || Lanes<P>::size == 16);

namespace embree_detail {

#if defined(WHITTED_EMBREE4)
using RayQueryContext = RTCRayQueryContext;
inline void init(RayQueryContext& context) { rtcInitRayQueryContext(&context); }
/// Embree 4 passes the context inside an arguments structure.
inline RTCIntersectArguments intersect_arguments(RayQueryContext& context) {
    RTCIntersectArguments args;
    rtcInitIntersectArguments(&args);
    args.context = &context;
    return args;
}
inline RTCOccludedArguments occluded_arguments(RayQueryContext& context) {
    RTCOccludedArguments args;
    rtcInitOccludedArguments(&args);
    args.context = &context;
    return args;
}
#else
using RayQueryContext = RTCIntersectContext;
inline void init(RayQueryContext& context) { rtcInitIntersectContext(&context); }
#endif

/// Embree's queries of one ray, and of packets of W rays (the ray and hit types of width W).
inline void intersect1(RTCScene scene, RayQueryContext& context, RTCRayHit& rayhit) {
#if defined(WHITTED_EMBREE4)
    RTCIntersectArguments args = intersect_arguments(context);
    rtcIntersect1(scene, &rayhit, &args);
#else
    rtcIntersect1(scene, &context, &rayhit);
#endif
}
inline void occluded1(RTCScene scene, RayQueryContext& context, RTCRay& ray) {
#if defined(WHITTED_EMBREE4)
    RTCOccludedArguments args = occluded_arguments(context);
    rtcOccluded1(scene, &ray, &args);
#else
    rtcOccluded1(scene, &context, &ray);
#endif
}

template <int W>
struct PacketQueries;

// One specialisation per width: Embree names its packet types and calls by width.
#if defined(WHITTED_EMBREE4)
#define WHITTED_EMBREE_PACKET_CALL(call, W, valid, scene, context, rays, make_arguments) \
    auto args = make_arguments(context);                                                  \
    call##W(valid, scene, &rays, &args)
#else
#define WHITTED_EMBREE_PACKET_CALL(call, W, valid, scene, context, rays, make_arguments) call##W(valid, scene, &context, &rays)
#endif
#define WHITTED_EMBREE_PACKET_QUERIES(W)                                                                      \
    template <>                                                                                               \
    struct PacketQueries<W> {                                                                                 \
        using RayHit = RTCRayHit##W;                                                                          \
        using Ray = RTCRay##W;                                                                                \
        static void intersect(const int* valid, RTCScene scene, RayQueryContext& context, RayHit& rayhit) {   \
            WHITTED_EMBREE_PACKET_CALL(rtcIntersect, W, valid, scene, context, rayhit, intersect_arguments);  \
        }                                                                                                     \
        static void occluded(const int* valid, RTCScene scene, RayQueryContext& context, Ray& ray) {          \
            WHITTED_EMBREE_PACKET_CALL(rtcOccluded, W, valid, scene, context, ray, occluded_arguments);       \
        }                                                                                                     \
    };
WHITTED_EMBREE_PACKET_QUERIES(4)
WHITTED_EMBREE_PACKET_QUERIES(8)
WHITTED_EMBREE_PACKET_QUERIES(16)
#undef WHITTED_EMBREE_PACKET_QUERIES
#undef WHITTED_EMBREE_PACKET_CALL

}  // namespace embree_detail
}  // namespace whitted
