// The launcher of a program built for several x86-64 levels (cmake/WhittedPrograms.cmake):
// runs the build for the widest lanes this CPU has, in place of itself (execv: the same process,
// arguments, environment and standard streams), so that a package built for baseline x86-64
// renders as fast as a build for the machine it runs on.
//
// WHITTED_LANES=x86-64|x86-64-v3|x86-64-v4 picks a build instead (to compare them, or to
// reproduce another machine's pictures); a level this CPU cannot run is refused.

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#ifndef WHITTED_PROGRAM_NAME
#error "WHITTED_PROGRAM_NAME: the program this launcher runs"
#endif
#ifndef WHITTED_LIBEXEC_FROM_BIN
#define WHITTED_LIBEXEC_FROM_BIN "../libexec/whitted"
#endif

namespace {

constexpr const char* program = WHITTED_PROGRAM_NAME;

struct Level {
    const char* name;
    const char* needs;  ///< for the error when it cannot run here
    bool (*runs_here)();
};

// What the compilers' -march=x86-64-vN may use: v3 adds AVX, AVX2, FMA, BMI1/2, F16C, LZCNT and
// MOVBE to the baseline, v4 AVX-512 F, BW, CD, DQ and VL. The checks read CPUID and whether the
// operating system saves the vector registers (libgcc's __cpu_indicator_init, used by both
// compilers). GCC names the levels; Clang 14 knows the features only, and no CPU has AVX2, FMA
// and BMI2 without the other v3 features.
bool runs_v3() {
#if defined(__clang__)
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
           __builtin_cpu_supports("bmi2");
#else
    return __builtin_cpu_supports("x86-64-v3");
#endif
}

bool runs_v4() {
#if defined(__clang__)
    return runs_v3() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
           __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
#else
    return __builtin_cpu_supports("x86-64-v4");
#endif
}

bool runs_baseline() { return true; }

// Widest first.
constexpr Level levels[] = {
    {"x86-64-v4", "AVX-512 (F, BW, CD, DQ, VL)", runs_v4},
    {"x86-64-v3", "AVX2, FMA, BMI1 and BMI2", runs_v3},
    {"x86-64", "nothing beyond x86-64", runs_baseline},
};

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "%s: %s\n", program, message.c_str());
    std::exit(2);
}

const Level& chosen_level() {
    const char* wanted = std::getenv("WHITTED_LANES");
    if (wanted == nullptr || *wanted == '\0') {
        for (const Level& level : levels)
            if (level.runs_here()) return level;
    }
    std::string known;
    for (const Level& level : levels) {
        if (std::string_view(wanted) == level.name) {
            if (!level.runs_here())
                fail(std::string("WHITTED_LANES=") + wanted + ": this CPU cannot run it (it needs " + level.needs + ")");
            return level;
        }
        known += known.empty() ? "" : ", ";
        known += level.name;
    }
    fail(std::string("WHITTED_LANES=") + wanted + ": not a level this program was built for (" + known + ")");
}

/// The directory of this executable, from the kernel (not argv[0], which a caller may set).
std::string own_directory() {
    char path[PATH_MAX];
    const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
    if (n <= 0) fail(std::string("cannot find its own executable (/proc/self/exe): ") + std::strerror(errno));
    path[n] = '\0';
    std::string dir(path);
    return dir.substr(0, dir.find_last_of('/'));
}

}  // namespace

int main(int, char** argv) {
    const Level& level = chosen_level();
    const std::string file = std::string(program) + "-" + level.name;
    const std::string dir = own_directory();
    // Beside the launcher in the build tree, in libexec/whitted once installed.
    for (const std::string& candidate : {dir + "/" + file, dir + "/" WHITTED_LIBEXEC_FROM_BIN "/" + file}) {
        if (::access(candidate.c_str(), X_OK) != 0) continue;
        ::execv(candidate.c_str(), argv);
        fail("cannot run " + candidate + ": " + std::strerror(errno));
    }
    fail("its build for " + std::string(level.name) + " (" + file + ") is missing beside " + dir + " and in " + dir + "/" +
         WHITTED_LIBEXEC_FROM_BIN);
}
