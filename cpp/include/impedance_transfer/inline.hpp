// Inlining hints. GCC inlines against a budget per translation unit, so code
// added anywhere in a unit that instantiates many solvers can push a small hot
// function out of line elsewhere in it (bench/README.md, "Inlining"). The
// functions whose speed depends on being inlined say so with IT_ALWAYS_INLINE;
// rarely taken paths that would crowd a hot caller take IT_NOINLINE.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define IT_ALWAYS_INLINE inline __attribute__((always_inline))
#define IT_NOINLINE __attribute__((noinline))
#else
#define IT_ALWAYS_INLINE inline
#define IT_NOINLINE
#endif
