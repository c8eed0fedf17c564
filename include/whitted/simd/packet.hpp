#pragma once
// Everything the packet path needs of lanes, in one include: the lane helpers of points and
// rays (math/vec3_lanes.hpp), of colours (material/rgb.hpp) and of lighting properties
// (material/lighting_properties.hpp), and pow over lanes (math/lane_pow.hpp). The material
// headers include only math/, so nothing includes back up into simd/.

#include "../material/lighting_properties.hpp"
#include "../math/lane_pow.hpp"
#include "../math/lanes.hpp"
#include "../math/vec3_lanes.hpp"
