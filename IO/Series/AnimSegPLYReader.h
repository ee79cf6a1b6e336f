/**
 * A PLY reader of the IO module's own (private: not wrapped, not installed, not a class; the
 * module globs only vtkAnimSeg*.cxx). VTK 9.1's vtkPLYReader crashes, or loops for minutes, on
 * truncated or corrupted files; this one checks every read against the end of the file.
 *
 * Formats: ascii, binary_little_endian, binary_big_endian. The points are the x, y, z properties
 * of the `vertex` element (any scalar type; float32 when all three fit in it, else double), the
 * polygons the `vertex_indices` (or `vertex_index`) list of the `face` element (any count and
 * index type). Every other element and property is skipped by its size.
 */
#ifndef AnimSegPLYReader_h
#define AnimSegPLYReader_h

#include <string>

class vtkPolyData;

namespace AnimSegPLYReader
{
/// Reads `fileName` into `output` (points, and polygons when the file has faces). Returns "" on
/// success, else one message naming the file and what is wrong. Thread-safe.
std::string ReadPLYFile(const std::string& fileName, vtkPolyData* output);
} // namespace AnimSegPLYReader

#endif
