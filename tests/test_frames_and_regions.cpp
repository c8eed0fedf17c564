// whitted-render's frame ranges, file patterns and regions (examples/common/frames_and_regions.hpp).
#include <catch2/catch.hpp>

#include "common/frames_and_regions.hpp"

using namespace whitted::cli;

TEST_CASE("a frame range includes both ends and steps from the first", "[cli]") {
    CHECK(parse_frame_range("1:5:2").frames() == std::vector<int>{1, 3, 5});
    CHECK(parse_frame_range("0:3").frames() == std::vector<int>{0, 1, 2, 3});
    CHECK(parse_frame_range("2:7:3").frames() == std::vector<int>{2, 5});  // 8 would pass the end
    CHECK(parse_frame_range("4:4").frames() == std::vector<int>{4});
}

TEST_CASE("malformed or backward frame ranges are usage errors naming the flag", "[cli]") {
    for (const char* bad : {"5:2", "1", "1:2:3:4", "a:b", "0:5:0", "-1:3", "0:5:-1", "1-5", "0:20000000"})
        CHECK_THROWS_WITH(parse_frame_range(bad), Catch::StartsWith("--frame-range"));
}

TEST_CASE("a frame pattern's one integer field takes the frame number, zero-padded as asked", "[cli]") {
    CHECK(frame_path("out/frame-%04d.exr", 7) == "out/frame-0007.exr");
    CHECK(frame_path("f%d.png", 123) == "f123.png");
    CHECK(frame_path("f%03d.png", 12345) == "f12345.png");  // wider than the field: all digits kept
    CHECK(frame_path("100%%-%02d.png", 3) == "100%-03.png");
}

TEST_CASE("a frame pattern without exactly one integer field is a usage error", "[cli]") {
    for (const char* bad : {"frame.png", "f%d-%d.png", "f%s.png", "f%4d.png", "f%.png", "f%%d.png"})
        CHECK_THROWS_WITH(frame_path(bad, 1), Catch::StartsWith("--out: with --frame-range"));
}

TEST_CASE("a region is a rectangle inside the picture, placed by its top-left corner", "[cli]") {
    const Region r = parse_region("10,20,30,40", 640, 480);
    CHECK(r.width == 30);
    CHECK(r.height == 40);
    CHECK(r.window.x == 10);
    CHECK(r.window.y == 20);
    CHECK(r.window.full_width == 640);
    CHECK(r.window.full_height == 480);
    CHECK(parse_region("0,0,640,480", 640, 480).width == 640);  // the whole picture is a region
    for (const char* bad : {"1,2,3", "0,0,641,1", "-1,0,5,5", "0,0,0,5", "639,479,2,1", "a,b,c,d", "1,2,3,4,5"})
        CHECK_THROWS_WITH(parse_region(bad, 640, 480), Catch::StartsWith("--region"));
}
