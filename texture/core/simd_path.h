#pragma once
// Which instruction set the SIMD kernels run with: the texture filters' fast reads and EWA kernels, the
// batched lookups (texture/batch/batch_lookup.h) and the renderer's lane kernels all ask here.
//
// The library is built for baseline x86-64; the AVX2 and AVX-512 code lives in translation units of its
// own built with those instruction sets, called only when the CPU reports them (__builtin_cpu_supports,
// which also checks that the OS saves the wide registers). active_simd_path() picks the widest once; the
// environment variable TT_SIMD=scalar|avx2|avx512 overrides it (an unknown name or a path the CPU lacks
// throws Error at first use).
#include <optional>
#include <string_view>

namespace tt {

enum class SimdPath { Scalar, Avx2, Avx512 };

std::string_view to_string(SimdPath path);  // "scalar" | "avx2" | "avx512"
std::optional<SimdPath> parse_simd_path(std::string_view name);
bool simd_path_supported(SimdPath path);  // built into this binary and reported by this CPU
SimdPath active_simd_path();              // the widest supported, or TT_SIMD

}  // namespace tt
