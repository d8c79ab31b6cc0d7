# CAPSPH_NATIVE_ARCH (default ON): compile for the building machine's instruction set
# (-march=native), so the vectorised pair loops use its widest vectors (AVX2 or AVX-512 on the
# x86 machines we measure: docs/performance.md). Results stay bitwise identical across thread
# counts and backends; they can differ in the last bits between machines with different
# instruction sets (fused multiply-add), which is why run.toml records the flags.
include(CheckCXXCompilerFlag)
option(CAPSPH_NATIVE_ARCH "Compile for the building machine's instruction set (-march=native)" ON)
set(CAPSPH_ARCH_FLAGS "")
if(CAPSPH_NATIVE_ARCH)
  check_cxx_compiler_flag(-march=native CAPSPH_HAVE_MARCH_NATIVE)
  if(CAPSPH_HAVE_MARCH_NATIVE)
    set(CAPSPH_ARCH_FLAGS "-march=native")
    add_compile_options(-march=native)
    # The pair loops' blocks are 8 doubles, one AVX-512 register. GCC's tuning for Intel cores
    # with AVX-512 (Ice Lake and later) prefers 256-bit vectors, so a block took two halves;
    # asking for 512 makes it one (1 thread: the quick tube 8 %, the dam break 13 % faster on
    # such a machine, docs/performance.md). Without AVX-512 the option is not given.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -dM -E -x c++ /dev/null
                    OUTPUT_VARIABLE capsph_native_macros ERROR_QUIET)
    if(capsph_native_macros MATCHES "__AVX512F__")
      check_cxx_compiler_flag(-mprefer-vector-width=512 CAPSPH_HAVE_PREFER_512)
      if(CAPSPH_HAVE_PREFER_512)
        add_compile_options(-mprefer-vector-width=512)
        string(APPEND CAPSPH_ARCH_FLAGS " -mprefer-vector-width=512")
      endif()
    endif()
  endif()
endif()
# errno is never read after a math call; without this flag GCC guards every sqrt with a branch
# (to set errno for a negative argument), which stops the capillary pair loop's vectorisation.
# Results do not change.
check_cxx_compiler_flag(-fno-math-errno CAPSPH_HAVE_NO_MATH_ERRNO)
if(CAPSPH_HAVE_NO_MATH_ERRNO)
  add_compile_options(-fno-math-errno)
  string(APPEND CAPSPH_ARCH_FLAGS " -fno-math-errno")
endif()
# Floating-point exceptions are never trapped or tested; without this flag GCC 12 treats the
# double-to-float conversions of the float pair loops (mixed and float precision) as possibly
# trapping and does not vectorise them. Double results with the Gaussian kernel stay bit for bit
# what they were without it (checked on the dam break and the tube).
check_cxx_compiler_flag(-fno-trapping-math CAPSPH_HAVE_NO_TRAPPING_MATH)
if(CAPSPH_HAVE_NO_TRAPPING_MATH)
  add_compile_options(-fno-trapping-math)
  string(APPEND CAPSPH_ARCH_FLAGS " -fno-trapping-math")
endif()
# The pair loops' `omp simd` pragmas need OpenMP's SIMD part even when Kokkos has no OpenMP.
check_cxx_compiler_flag(-fopenmp-simd CAPSPH_HAVE_OPENMP_SIMD)
if(CAPSPH_HAVE_OPENMP_SIMD)
  add_compile_options(-fopenmp-simd)
  string(APPEND CAPSPH_ARCH_FLAGS " -fopenmp-simd")
endif()
