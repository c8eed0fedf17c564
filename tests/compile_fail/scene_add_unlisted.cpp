// Adding an object whose type a Scene does not list must fail at compile time with Scene::add's
// own message, not deep inside <tuple>. Built twice by tests/CMakeLists.txt: as is (it must fail,
// naming the rule), and with WHITTED_LIST_THE_TYPE (the same code, the type listed: it must
// compile, so the failure is the unlisted type's alone).
#include <whitted/whitted.hpp>

using Ball = whitted::Object<whitted::Sphere<float>, whitted::SimpleMaterial<float>>;
using Floor = whitted::Object<whitted::Plane<float>, whitted::SimpleMaterial<float>>;

#ifdef WHITTED_LIST_THE_TYPE
using LabScene = whitted::Scene<float, Ball, Floor>;
#else
using LabScene = whitted::Scene<float, Ball>;
#endif

int main() {
    LabScene scene;
    scene.add(Floor{whitted::Plane<float>{{0, 0, 1}, {0, 0, 0}}, whitted::SimpleMaterial<float>{whitted::LightingProperties<float>{}}, "floor"});
}
