#include "AnimSegMarkedPNG.h"

#include "AnimSegOutputMarks.h"
#include "AnimSegStagedFile.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"

namespace AnimSegRendering
{
std::string WriteMarkedPNG(
  vtkImageData* image, const std::string& file, const AnimSegOutput::InputPaths& inputs)
{
  return AnimSegOutput::WriteFileAtomically(
    "image", file,
    [image](const std::string& staged) {
      vtkNew<vtkPNGWriter> writer;
      writer->SetFileName(staged.c_str());
      writer->SetInputData(image);
      writer->AddText(AnimSegOutput::PNGGeneratorKey(), AnimSegOutput::GeneratorName().c_str());
      writer->Write();
      return writer->GetErrorCode() == 0 ? std::string() : std::string("the PNG writer failed");
    },
    inputs);
}
} // namespace AnimSegRendering
