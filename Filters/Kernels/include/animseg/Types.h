#ifndef animseg_Types_h
#define animseg_Types_h

#include <Eigen/Core>

#include <vector>

namespace animseg
{
/// #V by 3 vertex coordinates of one pose (row-major so that a row is one vertex).
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// #F by 3 vertex indices of the triangles, shared by every pose.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// One integer label per vertex (cluster id, segment id, ...).
using Labels = Eigen::VectorXi;
/// The frames of an animation, in order (the rest pose is passed separately).
using PoseList = std::vector<Points>;
} // namespace animseg

#endif
