#pragma once
// The camera is part of a scene (scene/camera.hpp); this path still reaches it.
#include "../scene/camera.hpp"
