#include <cglib/core/cpu_dispatch.h>

#include <cstdlib>

namespace cglib {

bool cpu_has_avx2_fma()
{
    static const bool answer = [] {
        if (std::getenv("CGLIB_DISABLE_AVX2"))
            return false;
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
        // Also checks that the operating system saves the 256-bit registers (OSXSAVE, XCR0).
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
        return false;
#endif
    }();
    return answer;
}

} // namespace cglib
