/**
 * Small helpers shared by the kernel tests: generated meshes with known answers and access to
 * the real animations in ../shared/data (tests that need them skip with a message when absent).
 */
#ifndef animseg_KernelTestUtilities_h
#define animseg_KernelTestUtilities_h

#include "animseg/SyntheticAnimation.h"
#include "animseg/Types.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>

namespace animseg_test
{
/// The folder of the shared animations (ANIMSEG_SHARED_DATA, set by ctest), or "" when absent.
inline std::string SharedDataDirectory()
{
  const char* dir = std::getenv("ANIMSEG_SHARED_DATA");
  struct stat info;
  if (!dir || stat(dir, &info) != 0 || !S_ISDIR(info.st_mode))
  {
    return std::string();
  }
  return dir;
}

/// A regular nx by ny grid of vertices in the z = 0 plane, spacing 1, split into triangles.
inline void MakeGrid(int nx, int ny, animseg::Points& points, animseg::Triangles& triangles)
{
  points.resize(nx * ny, 3);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      points.row(j * nx + i) << i, j, 0.0;
    }
  }
  triangles.resize(2 * (nx - 1) * (ny - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      const int a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      triangles.row(f++) << a, b, d;
      triangles.row(f++) << a, d, c;
    }
  }
}

/// Reads the `v` and `f` lines of an OBJ file (triangles only), keeping the file's vertex order.
inline bool ReadObj(const std::string& path, animseg::Points& points, animseg::Triangles& triangles)
{
  std::ifstream in(path);
  if (!in)
  {
    return false;
  }
  std::vector<double> coords;
  std::vector<int> faces;
  std::string line;
  while (std::getline(in, line))
  {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v")
    {
      double x, y, z;
      ls >> x >> y >> z;
      coords.insert(coords.end(), { x, y, z });
    }
    else if (tag == "f")
    {
      std::string token;
      for (int c = 0; c < 3 && ls >> token; ++c)
      {
        faces.push_back(std::stoi(token.substr(0, token.find('/'))) - 1);
      }
    }
  }
  points = Eigen::Map<animseg::Points>(coords.data(), static_cast<Eigen::Index>(coords.size() / 3), 3);
  triangles =
    Eigen::Map<animseg::Triangles>(faces.data(), static_cast<Eigen::Index>(faces.size() / 3), 3);
  return true;
}

/// A small synthetic animation (12 poses, resolution 8) of `parts` rigid parts, with the given
/// blend width near the joints and per-vertex noise.
inline animseg::SyntheticAnimation MakeSyntheticAnimation(
  animseg::SyntheticShape shape, int parts, double blend, double noise = 0.0)
{
  animseg::SyntheticAnimationParameters p;
  p.Shape = shape;
  p.NumberOfParts = parts;
  p.NumberOfPoses = 12;
  p.Resolution = 8;
  p.BlendWidth = blend;
  p.NoiseAmplitude = noise;
  animseg::SyntheticAnimation a;
  EXPECT_TRUE(animseg::GenerateSyntheticAnimation(p, a).IsOk());
  return a;
}

/// Reads the shared horse-gallop animation: rest.obj (the rest pose, not a frame), its faces and
/// the 48 frames 0001.obj .. 0048.obj. False when the data is absent or a file cannot be read.
inline bool ReadHorseGallop(
  animseg::Points& rest, animseg::Triangles& faces, animseg::PoseList& frames)
{
  const std::string dir = SharedDataDirectory();
  if (dir.empty() || !ReadObj(dir + "/horse-gallop/rest.obj", rest, faces))
  {
    return false;
  }
  frames.clear();
  for (int i = 1; i <= 48; ++i)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "/horse-gallop/%04d.obj", i);
    animseg::Points points;
    animseg::Triangles triangles;
    if (!ReadObj(dir + name, points, triangles))
    {
      return false;
    }
    frames.push_back(std::move(points));
  }
  return true;
}
} // namespace animseg_test

#endif
