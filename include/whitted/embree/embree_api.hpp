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
inline void intersect1(RTCScene scene, RayQueryContext& context, RTCRayHit& rayhit) {
    RTCIntersectArguments args;
    rtcInitIntersectArguments(&args);
    args.context = &context;
    rtcIntersect1(scene, &rayhit, &args);
}
inline void occluded1(RTCScene scene, RayQueryContext& context, RTCRay& ray) {
    RTCOccludedArguments args;
    rtcInitOccludedArguments(&args);
    args.context = &context;
    rtcOccluded1(scene, &ray, &args);
}
#else
using RayQueryContext = RTCIntersectContext;
inline void init(RayQueryContext& context) { rtcInitIntersectContext(&context); }
inline void intersect1(RTCScene scene, RayQueryContext& context, RTCRayHit& rayhit) { rtcIntersect1(scene, &context, &rayhit); }
inline void occluded1(RTCScene scene, RayQueryContext& context, RTCRay& ray) { rtcOccluded1(scene, &context, &ray); }
#endif

/// Embree's packet types and queries for packets of W rays.
template <int W>
struct PacketQueries;

#if defined(WHITTED_EMBREE4)
#define WHITTED_EMBREE_PACKET_QUERIES(W)                                                          \
    template <>                                                                                   \
    struct PacketQueries<W> {                                                                     \
        using RayHit = RTCRayHit##W;                                                              \
        using Ray = RTCRay##W;                                                                    \
        static void intersect(const int* valid, RTCScene scene, RayQueryContext& context, RayHit& rayhit) { \
            RTCIntersectArguments args;                                                           \
            rtcInitIntersectArguments(&args);                                                     \
            args.context = &context;                                                              \
            rtcIntersect##W(valid, scene, &rayhit, &args);                                        \
        }                                                                                         \
        static void occluded(const int* valid, RTCScene scene, RayQueryContext& context, Ray& ray) { \
            RTCOccludedArguments args;                                                            \
            rtcInitOccludedArguments(&args);                                                      \
            args.context = &context;                                                              \
            rtcOccluded##W(valid, scene, &ray, &args);                                            \
        }                                                                                         \
    };
#else
#define WHITTED_EMBREE_PACKET_QUERIES(W)                                                          \
    template <>                                                                                   \
    struct PacketQueries<W> {                                                                     \
        using RayHit = RTCRayHit##W;                                                              \
        using Ray = RTCRay##W;                                                                    \
        static void intersect(const int* valid, RTCScene scene, RayQueryContext& context, RayHit& rayhit) { \
            rtcIntersect##W(valid, scene, &context, &rayhit);                                     \
        }                                                                                         \
        static void occluded(const int* valid, RTCScene scene, RayQueryContext& context, Ray& ray) { \
            rtcOccluded##W(valid, scene, &context, &ray);                                         \
        }                                                                                         \
    };
#endif
WHITTED_EMBREE_PACKET_QUERIES(4)
WHITTED_EMBREE_PACKET_QUERIES(8)
WHITTED_EMBREE_PACKET_QUERIES(16)
#undef WHITTED_EMBREE_PACKET_QUERIES

}  // namespace embree_detail
}  // namespace whitted
