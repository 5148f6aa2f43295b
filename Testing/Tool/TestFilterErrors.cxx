// The filter's errors as quadsmooth words them (FilterErrors.h): only a rejected mesh is
// called one.
#include "FilterErrors.h"

#include <gtest/gtest.h>

using quadsmooth::DescribeFilterError;

TEST(FilterErrors, OutOfMemoryIsNotARejectedMesh)
{
  // The filter's barrier message, as ExceptionBarrier.OutOfMemory... sees it.
  EXPECT_EQ(DescribeFilterError(
              "out of memory while smoothing (1002001 points, 1000000 cells); the output is empty"),
    "not enough memory: the smoother ran out of memory while smoothing (1002001 points, 1000000 "
    "cells); it needs about 3 times the input mesh's memory beside the mesh (BENCHMARKS.md, "
    "\"Peak memory\"): free memory or run it on a machine with more");
}

TEST(FilterErrors, AnInternalFailureIsNotARejectedMesh)
{
  // A thread that could not be started under a low address-space limit, as measured.
  EXPECT_EQ(DescribeFilterError("failed while smoothing: Resource temporarily unavailable "
                                "(1002001 points, 1000000 cells); the output is empty"),
    "the smoother failed while smoothing: Resource temporarily unavailable (1002001 points, "
    "1000000 cells) (not a fault of the mesh; unless memory or threads ran short, please report "
    "it with the input)");
}

TEST(FilterErrors, ABadMeshIsARejectedMesh)
{
  EXPECT_EQ(DescribeFilterError("point 24 has a non-finite coordinate (NaN or infinity)"),
    "the smoother rejected the mesh: point 24 has a non-finite coordinate (NaN or infinity)");
}
