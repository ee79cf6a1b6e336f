/**
 * Checks of mesh files around VTK's readers (private to the IO module: not wrapped, not
 * installed, not a class; the module globs only vtkAnimSeg*.cxx).
 *
 * Before a VTK reader sees a file, the counts its header declares are checked against the file's
 * size, with a conservative lower bound on the bytes each element takes: VTK 9.1's readers
 * allocate what the header says (a 3 kB file declaring 1e11 points aborts the process) and some
 * of them walk cell lists without bounds. After the reader ran, what it read is checked: every
 * count the header declared was read (else the file is truncated), and every cell array is well
 * formed with point ids in range.
 *
 * Every function takes the whole file's contents and returns "" or one message that names the
 * file and what is wrong.
 */
#ifndef AnimSegFileChecks_h
#define AnimSegFileChecks_h

#include "vtkType.h"

#include <string>

class vtkPolyData;

namespace AnimSegFileChecks
{
/// What a file's header declares (-1: not declared or not known), for comparing with what the
/// reader read.
struct DeclaredCounts
{
  vtkIdType Points = -1;
  vtkIdType Cells[4] = { -1, -1, -1, -1 }; ///< vertices, lines, polygons, triangle strips
};

/// VTK XML PolyData (.vtp): every count of a <Piece> and every array's values (components times
/// tuples) must fit in the file, uncompressed or at the compressor's highest ratio; every array's
/// binary data header must be sane, its base64 well formed; string arrays must not hold more
/// strings than they declare, cell offsets must not decrease (see AnimSegVTPChecks.cxx).
std::string CheckVTPBeforeReading(const std::string& fileName, const std::string& contents);

/// Legacy VTK (.vtk): the sections before the attributes (FIELD, POINTS, VERTICES, LINES,
/// POLYGONS, TRIANGLE_STRIPS) must be complete, of known types, their ascii values whole numbers,
/// and the cell lists of version < 5 files consistent with their sizes (VTK 9.1's reader walks
/// them by their counts); `declared` receives the counts of points and cells.
std::string CheckLegacyVTKBeforeReading(
  const std::string& fileName, const std::string& contents, DeclaredCounts& declared);

/// STL: a binary file's size must be exactly what its triangle count takes.
std::string CheckSTLBeforeReading(const std::string& fileName, const std::string& contents);

/// What a reader read from `fileName` (a file of format `format`, e.g. "VTK"): every count
/// `declared` was read, every cell array is well formed and its point ids are in range.
std::string CheckReadMesh(const std::string& fileName, const std::string& format,
  vtkPolyData* mesh, const DeclaredCounts& declared);
} // namespace AnimSegFileChecks

#endif
