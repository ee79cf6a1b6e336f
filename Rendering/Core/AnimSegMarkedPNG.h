/**
 * Private to the rendering classes: writing an image as a PNG that carries AnimSeg's generator
 * mark (a tEXt chunk, AnimSegOutputMarks.h), atomically and only over an absent file or one
 * AnimSeg wrote (AnimSegStagedFile.h).
 */
#ifndef AnimSegMarkedPNG_h
#define AnimSegMarkedPNG_h

#include "AnimSegOutputSafety.h"

#include <string>

class vtkImageData;

namespace AnimSegRendering
{
/// Writes `image` to `file`; "" or the one-line error ("cannot write image 'FILE': ...").
/// `inputs` are files the image may not replace.
std::string WriteMarkedPNG(vtkImageData* image, const std::string& file,
  const AnimSegOutput::InputPaths& inputs = AnimSegOutput::InputPaths());
} // namespace AnimSegRendering

#endif
