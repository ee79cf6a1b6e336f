#ifndef animseg_ColorPropagation_h
#define animseg_ColorPropagation_h

/**
 * Segment colouring and pose-to-pose colour propagation (paper §4.1, "Smooth Visualization of
 * Cluster Transitions").
 *
 * **Palette.** Colours are palette indices 0, 1, 2, ... Index i lies on ring r = i / 12 at hue
 * slot s = i % 12. Ring 0 is the paper's 12-division RGB colour wheel (Figure 7: primaries,
 * secondaries, tertiaries), in this traversal order (hue angle in degrees, RGB):
 *
 *  | index | name          | hue | RGB           |
 *  |-------|---------------|-----|---------------|
 *  | 0     | red           |   0 | 255,   0,   0 |
 *  | 1     | green         | 120 |   0, 255,   0 |
 *  | 2     | blue          | 240 |   0,   0, 255 |
 *  | 3     | yellow        |  60 | 255, 255,   0 |
 *  | 4     | cyan          | 180 |   0, 255, 255 |
 *  | 5     | magenta       | 300 | 255,   0, 255 |
 *  | 6     | orange        |  30 | 255, 128,   0 |
 *  | 7     | spring green  | 150 |   0, 255, 128 |
 *  | 8     | violet        | 270 | 128,   0, 255 |
 *  | 9     | chartreuse    |  90 | 128, 255,   0 |
 *  | 10    | azure         | 210 |   0, 128, 255 |
 *  | 11    | rose          | 330 | 255,   0, 128 |
 *
 * (primaries, then secondaries, then tertiaries; consecutive indices are at least 90 degrees
 * apart on the wheel, so the cyclic "next colour" of the greedy colouring keeps changing hue
 * strongly). The paper's Figure 7 shows the wheel with the traversal order in brackets, which
 * the text does not reproduce; this order is our choice.
 *
 * When more than 12 colours are needed (a segment with 12 or more differently coloured
 * neighbours), the palette extends with further rings of the same 12 hues (the paper: "a larger
 * ring of colours should be used"): ring 1 darker (each component c -> c * 5 / 9, e.g. red
 * 141,0,0), ring 2 lighter (c -> c + (255 - c) / 2, e.g. red 255,127,127), ring 3 darker still
 * (c -> c / 3, e.g. red 85,0,0), ring 4 lighter still (c -> c + 3 (255 - c) / 4, e.g. red
 * 255,191,191); integer arithmetic, rounding down. Indices >= 60 are
 * generated in HSV: hue (i * 137.50776...) mod 360 degrees (the golden angle), saturation 1 or
 * 0.55 and value 0.8 or 0.55 alternating with i. The first 60 colours are pairwise distinct.
 *
 * **Segments.** A segmentation is #V non-negative labels; a segment is the set of vertices with
 * one label (a label whose vertices are not connected is still one segment). Two segments are
 * adjacent when an edge of a triangle joins them.
 *
 * **Colouring one segmentation (the paper's "rest-pose colouring").** Segments are ordered by
 * decreasing vertex count, ties by increasing smallest vertex index (so the result does not
 * depend on the label values). A breadth-first traversal of the segment graph starts at the first
 * segment in that order (and restarts at the first uncoloured one for every further component of
 * the graph); each segment's neighbours are queued in the same order. Each visited segment takes
 * the next palette colour, cycling from a cursor that advances past each colour given (the
 * paper's "next colour from the palette"), that no neighbour has; with `avoidSecondRing`
 * (default) a colour that no segment within two steps has is preferred when one exists. Adjacent
 * segments never share a colour index; extended-ring colours are used only when all 12 wheel
 * colours are taken by neighbours.
 *
 * **Propagating from a previous segmentation (pose to pose).** Overlaps are vertex counts. Each
 * pair (new segment f, old segment p) that shares vertices is a claim of f on p's colour, with
 * strength = the shared vertex count. Claims are granted greedily in order of decreasing
 * strength (ties: larger f, then smaller smallest-vertex of f, then of p): a claim is granted when
 * f has no colour yet, p's colour has not already been given through p to another new segment
 * (each old segment passes its colour on once: "the first of its past clusters not covered by the
 * rest of the future clusters"), and no neighbour of f already has that colour. So a new segment
 * takes the colour of the old segment it overlaps most unless another new segment overlaps that
 * old segment more (a split segment keeps its colour on its larger half) or that would break the
 * neighbour rule; it then tries its next-largest overlap. The new segments left without a colour
 * are coloured by the greedy rule above (same traversal, neighbours' colours fixed). The paper
 * mixes the colours of the two largest past clusters in that case; we keep palette indices
 * instead, so that every colour stays a palette colour and an index array exists; the paper's
 * remedies for mixed colours (changing the cyclic order, avoiding complementary neighbours) are
 * therefore not needed and not implemented.
 * The same rule colours any pair of segmentations of one mesh (e.g. one pose at two resolutions).
 *
 * Everything is deterministic, independent of the thread count, and invariant under
 * renumbering of the segment labels (all orders use vertex counts and smallest vertex indices).
 */

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <utility>
#include <vector>

namespace animseg
{
/// #V by 3 RGB colours, one row per vertex.
using Colors = Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// Number of colours on one ring of the palette (the paper's colour wheel).
constexpr int ColorWheelSize = 12;

/// RGB of palette colour `index` (see the file comment). A negative index gives mid grey
/// (128, 128, 128), the colour of "no segment".
void PaletteColor(int index, unsigned char rgb[3]);

/// Options of the colouring.
struct ColoringOptions
{
  /// Prefer colours that no segment within two steps of the graph has (the paper's 2-ring
  /// neighbourhood), when such a colour exists; the neighbour rule is always enforced.
  bool AvoidSecondRing = true;
};

/// The colouring of one segmentation.
struct SegmentColoring
{
  /// #V palette index of each vertex (that of its segment).
  Labels VertexColorIndex;
  /// r: the label value of each segment; segments are ordered by their smallest vertex index.
  std::vector<int> SegmentLabel;
  /// r: palette index of each segment (same order as SegmentLabel).
  std::vector<int> SegmentColorIndex;
  /// r: number of vertices of each segment.
  std::vector<int> SegmentSize;
  /// Largest palette index used + 1 (0 for an empty mesh).
  int NumberOfColors = 0;
  /// Number of segments that inherited a colour from the previous segmentation (0 when none).
  int NumberOfInherited = 0;
};

/**
 * Colours one segmentation (see "Colouring one segmentation" in the file comment).
 * @param[in] triangles  #F by 3 vertex indices in [0, #V)
 * @param[in] segments   #V non-negative segment labels
 * @param[out] coloring  the colouring
 * Errors: a triangle index out of range, a negative label.
 */
Status ColorSegments(const Triangles& triangles, const Labels& segments, SegmentColoring& coloring,
  const ColoringOptions& options = ColoringOptions(), int numberOfThreads = 0);

/**
 * Colours `segments` by propagation from a previous segmentation of the same vertices and its
 * per-vertex colours (see "Propagating" in the file comment).
 * @param[in] triangles              #F by 3 vertex indices in [0, #V)
 * @param[in] previousSegments       #V non-negative labels of the previous segmentation
 * @param[in] previousColorIndex     #V palette index per vertex of the previous segmentation
 *                                   (each previous segment takes the index of its smallest
 *                                   vertex; negative indices are never inherited)
 * @param[in] segments               #V non-negative labels of the segmentation to colour
 * @param[out] coloring              the colouring of `segments`
 * Errors: size mismatches, an index out of range, a negative label.
 */
Status PropagateSegmentColors(const Triangles& triangles, const Labels& previousSegments,
  const Labels& previousColorIndex, const Labels& segments, SegmentColoring& coloring,
  const ColoringOptions& options = ColoringOptions(), int numberOfThreads = 0);

/**
 * Colours a sequence of segmentations of one mesh (poses in order, or resolutions): the first
 * with ColorSegments, each further one by propagation from the one before.
 * @param[in] triangles      #F by 3
 * @param[in] segmentations  k >= 1 arrays of #V non-negative labels
 * @param[out] colorings     k colourings
 */
Status ColorSegmentationSequence(const Triangles& triangles,
  const std::vector<Labels>& segmentations, std::vector<SegmentColoring>& colorings,
  const ColoringOptions& options = ColoringOptions(), int numberOfThreads = 0);

/// #V by 3 RGB colours of per-vertex palette indices (PaletteColor of each).
Colors ColorIndicesToRGB(const Labels& colorIndex, int numberOfThreads = 0);

/**
 * The segment adjacency of a segmentation, for checks: every unordered pair of distinct labels
 * (a < b) joined by a triangle edge, sorted, without duplicates.
 * Errors: a triangle index out of range or a size mismatch.
 */
Status SegmentAdjacencyPairs(const Triangles& triangles, const Labels& segments,
  std::vector<std::pair<int, int>>& pairs, int numberOfThreads = 0);
} // namespace animseg

#endif
