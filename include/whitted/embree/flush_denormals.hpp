#pragma once
// Flush-to-zero and denormals-are-zero for a thread that traces, as Embree asks of the threads
// that call it (its float traversal is written for that mode, and denormals are slow). The
// floating-point control register is the CPU's, so each instruction set has its own branch
// here; elsewhere the guard does nothing.

#if defined(__SSE__) || defined(_M_X64) || defined(_M_IX86)
#include <pmmintrin.h>
#include <xmmintrin.h>
#define WHITTED_DENORMALS_X86 1
#elif defined(__aarch64__) && (defined(__GNUC__) || defined(__clang__))
#include <cstdint>
#define WHITTED_DENORMALS_AARCH64 1
#endif

namespace whitted {

/// Sets flush-to-zero (and, on x86, denormals-are-zero) for the current thread and restores
/// the previous modes when destroyed.
class FlushDenormalsGuard {
public:
#if defined(WHITTED_DENORMALS_X86)
    FlushDenormalsGuard() : ftz_(_MM_GET_FLUSH_ZERO_MODE()), daz_(_MM_GET_DENORMALS_ZERO_MODE()) {
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    }
    ~FlushDenormalsGuard() {
        _MM_SET_FLUSH_ZERO_MODE(ftz_);
        _MM_SET_DENORMALS_ZERO_MODE(daz_);
    }
#elif defined(WHITTED_DENORMALS_AARCH64)
    // FPCR.FZ (bit 24) flushes denormal inputs and results of float and double arithmetic alike.
    FlushDenormalsGuard() : fpcr_(read_fpcr()) { write_fpcr(fpcr_ | flush_to_zero_bit); }
    ~FlushDenormalsGuard() { write_fpcr(fpcr_); }
#else
    FlushDenormalsGuard() = default;
#endif
    FlushDenormalsGuard(const FlushDenormalsGuard&) = delete;
    FlushDenormalsGuard& operator=(const FlushDenormalsGuard&) = delete;

private:
#if defined(WHITTED_DENORMALS_X86)
    unsigned ftz_, daz_;
#elif defined(WHITTED_DENORMALS_AARCH64)
    static constexpr std::uint64_t flush_to_zero_bit = std::uint64_t(1) << 24;
    static std::uint64_t read_fpcr() {
        std::uint64_t value;
        asm volatile("mrs %0, fpcr" : "=r"(value));
        return value;
    }
    static void write_fpcr(std::uint64_t value) { asm volatile("msr fpcr, %0" : : "r"(value)); }
    std::uint64_t fpcr_;
#endif
};

}  // namespace whitted
