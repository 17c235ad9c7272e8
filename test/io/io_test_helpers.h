#pragma once

// Helpers shared by the io tests: a known mesh, byte encoders, and error-message checks.

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/core/triangle_mesh.h>
#include <pcl_grasp/io/geometry.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>

namespace pcl_grasp_test
{
/** A tetrahedron with vertices at the origin and on the unit axes, wound outward. */
inline pcl_grasp::TriangleMesh
unitTetrahedron()
{
  pcl_grasp::TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return mesh;
}

/** Appends the bytes of a value, little- or big-endian. */
template <typename T>
void
appendBytes(std::string& out, T value, bool big_endian = false)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian)
    std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

/** The message of the InputError that f throws, or a description of what happened instead. */
/** Expects the geometry to be exactly unitTetrahedron(). */
inline void
expectTetra(const pcl_grasp::io::Geometry& geometry)
{
  const pcl_grasp::TriangleMesh tetra = unitTetrahedron();
  EXPECT_EQ(geometry.points, tetra.vertices);
  EXPECT_EQ(geometry.triangles, tetra.triangles);
}

inline std::string
inputErrorMessage(const std::function<void()>& f)
{
  try {
    f();
  }
  catch (const pcl_grasp::InputError& e) {
    return e.what();
  }
  catch (const std::exception& e) {
    return std::string("<not an InputError: ") + e.what() + ">";
  }
  return "<no exception>";
}

inline std::string
parameterErrorMessage(const std::function<void()>& f)
{
  try {
    f();
  }
  catch (const pcl_grasp::ParameterError& e) {
    return e.what();
  }
  catch (const std::exception& e) {
    return std::string("<not a ParameterError: ") + e.what() + ">";
  }
  return "<no exception>";
}

}  // namespace pcl_grasp_test

/** Expects statement to throw InputError whose message contains both path and problem. */
#define EXPECT_INPUT_ERROR(statement, path, problem)                                               \
  do {                                                                                             \
    const std::string message_ = pcl_grasp_test::inputErrorMessage([&]() { statement; });          \
    EXPECT_NE(message_.find(path), std::string::npos) << "message: " << message_;                  \
    EXPECT_NE(message_.find(problem), std::string::npos) << "message: " << message_;               \
  } while (false)

/** Expects statement to throw ParameterError whose message contains text. */
#define EXPECT_PARAMETER_ERROR(statement, text)                                                    \
  do {                                                                                             \
    const std::string message_ = pcl_grasp_test::parameterErrorMessage([&]() { statement; });      \
    EXPECT_NE(message_.find(text), std::string::npos) << "message: " << message_;                  \
  } while (false)
