#ifndef animseg_PartitionComparison_h
#define animseg_PartitionComparison_h

#include "animseg/Types.h"

namespace animseg
{
/// Adjusted Rand index of two partitions of the same vertices (Hubert & Arabie 1985): 1 for
/// identical partitions (up to renumbering), about 0 for independent ones.
/// @param[in] a  #V labels, each >= 0
/// @param[in] b  #V labels, each >= 0
/// @return the index, or NaN when the sizes differ or a label is negative
double AdjustedRandIndex(const Labels& a, const Labels& b);
} // namespace animseg

#endif
