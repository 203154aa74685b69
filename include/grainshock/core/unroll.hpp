#pragma once
// GS_UNROLL before a loop of compile-time trip count: unroll it fully, so
// that a loop around it (a row of faces) can be vectorised; GCC's vectoriser
// does not take a loop that still holds inner loops. In the host pass of a
// device compiler it is empty: nvcc's front end knows no GCC pragma, and the
// vectorised CPU path is not what such a build is for.
#if defined(__CUDA_ARCH__) || defined(__HIP_DEVICE_COMPILE__)
#define GS_UNROLL _Pragma("unroll")
#elif defined(__CUDACC__) || defined(__HIPCC__)
#define GS_UNROLL
#elif defined(__clang__)
#define GS_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define GS_UNROLL _Pragma("GCC unroll 16")
#else
#define GS_UNROLL
#endif

// GS_FLATTEN on a function that holds a vector loop: every call inside it
// is inlined, however large the translation unit (GCC's inliner otherwise
// gives up on some small helpers in a unit of many instances, and a call
// left in the loop's body stops its vectorisation: the sources' lanes in
// src/physics/source_kernels.cpp, 26 of their 48 loops). Host GCC only.
#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__) && !defined(__HIPCC__)
#define GS_FLATTEN __attribute__((flatten))
#else
#define GS_FLATTEN
#endif
