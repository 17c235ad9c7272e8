// Loading: PCD point clouds and PLY / OBJ / STL meshes at several sizes.
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/io/mesh_loader.h>
#include <pcl_grasp/io/object_loader.h>
#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace
{
std::string
scratchFile(const std::string& name)
{
  static const auto dir = [] {
    auto d = std::filesystem::temp_directory_path() / "pcl_grasp_bench_io";
    std::filesystem::create_directories(d);
    return d;
  }();
  return (dir / name).string();
}

/** A sphere with about n triangles (2 * segments * (rings - 1)). */
pcl_grasp::TriangleMesh
sphereWithTriangles(std::int64_t n)
{
  const int rings = std::max(2, static_cast<int>(std::sqrt(static_cast<double>(n) / 4.0)));
  return pcl_grasp::synthetic::makeSphere(0.05f, 2 * rings, rings + 1);
}

pcl::PointCloud<pcl::PointXYZ>
cloudOfSize(std::int64_t n)
{
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<pcl_grasp::TriangleMesh>(sphereWithTriangles(4000)));
  sampler.setParameters({static_cast<std::size_t>(n), 1});
  pcl::PointCloud<pcl::PointXYZ> cloud;
  sampler.sample(cloud);
  return cloud;
}

/** Writes the file once per (format, size) and returns its path. */
const std::string&
fixture(const std::string& kind, std::int64_t n)
{
  static std::map<std::string, std::string> made;
  const std::string key = kind + "_" + std::to_string(n);
  auto it = made.find(key);
  if (it != made.end())
    return it->second;
  std::string path;
  if (kind == "pcd_ascii" || kind == "pcd_binary" || kind == "pcd_compressed") {
    path = scratchFile(key + ".pcd");
    const auto cloud = cloudOfSize(n);
    pcl::PCDWriter writer;
    if (kind == "pcd_ascii")
      writer.writeASCII(path, cloud);
    else if (kind == "pcd_binary")
      writer.writeBinary(path, cloud);
    else
      writer.writeBinaryCompressed(path, cloud);
  }
  else if (kind == "ply_binary" || kind == "ply_ascii") {
    path = scratchFile(key + ".ply");
    pcl_grasp::io::writePlyMesh(path, sphereWithTriangles(n),
                                kind == "ply_ascii" ? pcl_grasp::io::PlyEncoding::ascii
                                                    : pcl_grasp::io::PlyEncoding::binary_little_endian);
  }
  else if (kind == "obj" || kind == "stl") {
    const auto mesh = sphereWithTriangles(n);
    path = scratchFile(key + "." + kind);
    std::ofstream out(path, std::ios::binary);
    if (kind == "obj") {
      for (const auto& v : mesh.vertices)
        out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
      for (const auto& t : mesh.triangles)
        out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    }
    else {
      char header[80] = "pcl_grasp benchmark";
      out.write(header, 80);
      const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
      out.write(reinterpret_cast<const char*>(&count), 4);
      for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const Eigen::Vector3f n3 = mesh.triangleNormal(i);
        out.write(reinterpret_cast<const char*>(n3.data()), 12);
        for (int k = 0; k < 3; ++k)
          out.write(reinterpret_cast<const char*>(mesh.vertices[mesh.triangles[i][k]].data()), 12);
        const std::uint16_t attribute = 0;
        out.write(reinterpret_cast<const char*>(&attribute), 2);
      }
    }
  }
  return made.emplace(key, path).first->second;
}

void
BM_LoadPointCloud(benchmark::State& state, const std::string& kind)
{
  const std::string& path = fixture(kind, state.range(0));
  for (auto _ : state) {
    auto cloud = pcl_grasp::io::loadObject<pcl::PointXYZ>(path);
    benchmark::DoNotOptimize(cloud->size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::filesystem::file_size(path)));
}

void
BM_LoadMesh(benchmark::State& state, const std::string& kind)
{
  const std::string& path = fixture(kind, state.range(0));
  for (auto _ : state) {
    auto mesh = pcl_grasp::io::loadMesh(path);
    benchmark::DoNotOptimize(mesh.triangles.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::filesystem::file_size(path)));
}

/** PCL's own PCD reader on the same files: the peer a PCL user would otherwise call. */
void
BM_PclLoadPcd(benchmark::State& state, const std::string& kind)
{
  const std::string& path = fixture(kind, state.range(0));
  for (auto _ : state) {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    pcl::io::loadPCDFile(path, cloud);
    benchmark::DoNotOptimize(cloud.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void
sizes(benchmark::internal::Benchmark* b)
{
  b->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);
}
}  // namespace

BENCHMARK_CAPTURE(BM_LoadPointCloud, pcd_binary, std::string("pcd_binary"))->Apply(sizes);
BENCHMARK_CAPTURE(BM_LoadPointCloud, pcd_compressed, std::string("pcd_compressed"))->Apply(sizes);
BENCHMARK_CAPTURE(BM_LoadPointCloud, pcd_ascii, std::string("pcd_ascii"))->Apply(sizes);
BENCHMARK_CAPTURE(BM_PclLoadPcd, pcd_binary, std::string("pcd_binary"))->Apply(sizes);
BENCHMARK_CAPTURE(BM_PclLoadPcd, pcd_ascii, std::string("pcd_ascii"))->Apply(sizes);
BENCHMARK_CAPTURE(BM_LoadMesh, ply_binary, std::string("ply_binary"))->Apply(sizes);
BENCHMARK_CAPTURE(BM_LoadMesh, ply_ascii, std::string("ply_ascii"))->Apply(sizes);
BENCHMARK_CAPTURE(BM_LoadMesh, obj, std::string("obj"))->Apply(sizes);
BENCHMARK_CAPTURE(BM_LoadMesh, stl_binary, std::string("stl"))->Apply(sizes);

BENCHMARK_MAIN();
