#pragma once
// What the lookups assume of the arithmetic: IEEE doubles evaluated as written, rounded to
// nearest (the default; the runtime expects its callers to keep it). The index map of
// grid_axis.hpp computes a query's bucket with the same operations when the map is built and
// in a lookup, and its exactness rests on their being the same; sin_cos.hpp rounds to an
// integer by adding 1.5 * 2^52. Both break under -ffast-math or x87 excess precision.
#include <cfloat>

#if defined(__FAST_MATH__) || FLT_EVAL_METHOD != 0
#error "propload's runtime needs IEEE double arithmetic: no -ffast-math, no x87 excess precision"
#endif
