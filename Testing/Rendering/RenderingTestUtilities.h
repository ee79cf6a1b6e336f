/**
 * Helpers shared by the rendering tests (TestRenderer, TestViewer): where to write images, and
 * how many pixels of two renderings differ.
 */
#ifndef RenderingTestUtilities_h
#define RenderingTestUtilities_h

#include "vtkImageData.h"

#include <cstdlib>
#include <string>

namespace animseg_test
{
/// The folder for written images: $ANIMSEG_TEST_OUTPUT, or "." when unset or empty.
inline std::string OutputDirectory()
{
  const char* dir = std::getenv("ANIMSEG_TEST_OUTPUT");
  return dir && *dir ? dir : ".";
}

/// The number of pixels whose RGB values differ by more than 6 (sum of absolute differences)
/// between two images, or -1 when their sizes differ.
inline long DifferentPixels(vtkImageData* a, vtkImageData* b)
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1])
  {
    return -1;
  }
  long different = 0;
  for (int y = 0; y < da[1]; ++y)
  {
    for (int x = 0; x < da[0]; ++x)
    {
      const auto* p = static_cast<unsigned char*>(a->GetScalarPointer(x, y, 0));
      const auto* q = static_cast<unsigned char*>(b->GetScalarPointer(x, y, 0));
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 6)
      {
        ++different;
      }
    }
  }
  return different;
}
} // namespace animseg_test

#endif
