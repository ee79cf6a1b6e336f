/**
 * How AnimSeg recognises a single file it wrote, so that it replaces only its own files: each
 * one carries the generator name "AnimSeg <version>" (GeneratorName()):
 * - a JSON report: a "generator" member whose value starts with "AnimSeg";
 * - a glTF binary (.glb): asset.generator starting with "AnimSeg";
 * - a PNG image: a tEXt chunk with the keyword PNGGeneratorKey() ("Software") whose text starts
 *   with "AnimSeg" (vtkPNGWriter::AddText).
 * Folders are recognised by their manifest instead (AnimSegOutputManifest.h).
 */
#ifndef AnimSegOutputMarks_h
#define AnimSegOutputMarks_h

#include "AnimSegIOModule.h"

#include <string>

namespace AnimSegOutput
{
/// "AnimSeg <version>", e.g. "AnimSeg 0.1.0".
ANIMSEGIO_EXPORT std::string GeneratorName();

/// The keyword of the PNG tEXt chunk that carries GeneratorName(): "Software".
ANIMSEGIO_EXPORT const char* PNGGeneratorKey();

/// True when `file` is a PNG, glTF binary or JSON file that carries AnimSeg's generator mark
/// (the kind is told by the content, not the extension); false for anything else, also when the
/// file cannot be read.
ANIMSEGIO_EXPORT bool CarriesGeneratorMark(const std::string& file);
} // namespace AnimSegOutput

#endif
