// Writes the fuzz targets' seed corpora: small valid inputs made by the project's own generator,
// in every format and variant the readers accept, one folder per target.
//
//   pcl_grasp_make_fuzz_seeds OUT_FOLDER
//
// Deterministic: the same build writes the same bytes.
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using pcl_grasp::TriangleMesh;

struct Seeds
{
  fs::path folder;
  /** Starts the folder afresh (only the target's own folder is removed). */
  explicit Seeds(fs::path target_folder) : folder(std::move(target_folder))
  {
    fs::remove_all(folder);
    fs::create_directories(folder);
  }
  void
  write(const std::string& name, const std::string& bytes) const
  {
    std::ofstream(folder / name, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
};

std::string
readText(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  if (!in)
    throw std::runtime_error(path.string() + ": cannot read");
  return out.str();
}

template <typename T>
void
append(std::string& out, T value, bool big_endian = false)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian)
    std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

// The meshes: a tetrahedron (the smallest solid), a box, a coarse can and a coarse mug.
std::vector<std::pair<std::string, TriangleMesh>>
meshes()
{
  TriangleMesh tetra;
  tetra.vertices = {{0.f, 0.f, 0.f}, {0.05f, 0.f, 0.f}, {0.f, 0.05f, 0.f}, {0.f, 0.f, 0.05f}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  pcl_grasp::synthetic::MugParameters mug;
  mug.segments = 8;
  mug.handle_arc_segments = 6;
  mug.handle_tube_segments = 4;
  pcl_grasp::synthetic::CanParameters can;
  can.segments = 6;
  return {{"tetra", tetra},
          {"box", pcl_grasp::synthetic::makeObject("box")},
          {"can", pcl_grasp::synthetic::makeCan(can)},
          {"mug", pcl_grasp::synthetic::makeMug(mug)}};
}

pcl::PointCloud<pcl::PointNormal>
sampled(const TriangleMesh& mesh, std::size_t n)
{
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<TriangleMesh>(mesh));
  sampler.setParameters({n, 3});
  pcl::PointCloud<pcl::PointNormal> cloud;
  sampler.sample(cloud);
  return cloud;
}

std::string
number(float v)
{
  std::ostringstream out;
  out.precision(9);
  out << v;
  return out.str();
}

enum class PlyEncoding { ascii, little, big };

// PLY: float vertices with optional normals and colours, uchar-count int-index faces (or none).
std::string
ply(const TriangleMesh& mesh, PlyEncoding encoding, bool normals_and_colours, bool faces)
{
  const char* format = encoding == PlyEncoding::ascii    ? "ascii"
                       : encoding == PlyEncoding::little ? "binary_little_endian"
                                                         : "binary_big_endian";
  std::string out = std::string("ply\nformat ") + format + " 1.0\ncomment pcl_grasp fuzz seed\n";
  out += "element vertex " + std::to_string(mesh.vertices.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\n";
  if (normals_and_colours)
    out += "property float nx\nproperty float ny\nproperty float nz\n"
           "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (faces)
    out += "element face " + std::to_string(mesh.triangles.size()) +
           "\nproperty list uchar int vertex_indices\n";
  out += "end_header\n";
  const bool big = encoding == PlyEncoding::big;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3f& v = mesh.vertices[i];
    const Eigen::Vector3f n = v.normalized();
    const std::uint8_t colour = static_cast<std::uint8_t>(40 * i);
    if (encoding == PlyEncoding::ascii) {
      out += number(v.x()) + " " + number(v.y()) + " " + number(v.z());
      if (normals_and_colours)
        out += " " + number(n.x()) + " " + number(n.y()) + " " + number(n.z()) + " " +
               std::to_string(colour) + " 200 17";
      out += "\n";
      continue;
    }
    for (int c = 0; c < 3; ++c)
      append(out, v[c], big);
    if (normals_and_colours) {
      for (int c = 0; c < 3; ++c)
        append(out, n[c], big);
      append(out, colour);
      append(out, std::uint8_t{200});
      append(out, std::uint8_t{17});
    }
  }
  if (faces)
    for (const auto& t : mesh.triangles) {
      if (encoding == PlyEncoding::ascii) {
        out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
               std::to_string(t[2]) + "\n";
        continue;
      }
      append(out, std::uint8_t{3});
      for (int c = 0; c < 3; ++c)
        append(out, std::int32_t{t[c]}, big);
    }
  return out;
}

std::string
obj(const TriangleMesh& mesh, int corner_style)
{
  std::string out = "# pcl_grasp fuzz seed\no object\n";
  for (const auto& v : mesh.vertices)
    out += "v " + number(v.x()) + " " + number(v.y()) + " " + number(v.z()) + "\n";
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector3f n = v.normalized();
    out += "vn " + number(n.x()) + " " + number(n.y()) + " " + number(n.z()) + "\n";
  }
  out += "vt 0 0\ns off\nusemtl none\n";
  const int n = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    out += "f";
    for (int c = 0; c < 3; ++c) {
      const int i = t[c] + 1;
      switch (corner_style) {
      case 0: out += " " + std::to_string(i); break;
      case 1: out += " " + std::to_string(i) + "//" + std::to_string(i); break;
      case 2: out += " " + std::to_string(i) + "/1/" + std::to_string(i); break;
      default: out += " " + std::to_string(t[c] - n); break;  // relative indices
      }
    }
    out += "\n";
  }
  return out;
}

std::string
stlAscii(const TriangleMesh& mesh)
{
  std::string out = "solid seed\n";
  for (const auto& t : mesh.triangles) {
    out += "  facet normal 0 0 1\n    outer loop\n";
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3f& v = mesh.vertices[t[c]];
      out += "      vertex " + number(v.x()) + " " + number(v.y()) + " " + number(v.z()) + "\n";
    }
    out += "    endloop\n  endfacet\n";
  }
  return out + "endsolid seed\n";
}

std::string
stlBinary(const TriangleMesh& mesh)
{
  std::string out(80, '\0');
  out.replace(0, 20, "pcl_grasp fuzz seed ");
  append(out, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    for (int c = 0; c < 3; ++c)
      append(out, 0.f);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        append(out, mesh.vertices[t[c]][k]);
    append(out, std::uint16_t{0});
  }
  return out;
}

std::string
off(const TriangleMesh& mesh, const std::string& keyword)
{
  const bool colours = keyword.find('C') != std::string::npos;
  const bool normals = keyword.find('N') != std::string::npos;
  std::string out = keyword + "\n# pcl_grasp fuzz seed\n" + std::to_string(mesh.vertices.size()) +
                    " " + std::to_string(mesh.triangles.size()) + " 0\n";
  for (const auto& v : mesh.vertices) {
    out += number(v.x()) + " " + number(v.y()) + " " + number(v.z());
    if (normals) {
      const Eigen::Vector3f n = v.normalized();
      out += " " + number(n.x()) + " " + number(n.y()) + " " + number(n.z());
    }
    if (colours)
      out += " 0.5 0.25 1 1";
    out += "\n";
  }
  for (const auto& t : mesh.triangles)
    out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
           std::to_string(t[2]) + "\n";
  return out;
}

template <typename PointT>
void
writePcdVariants(const Seeds& seeds, const std::string& stem,
                 const pcl::PointCloud<PointT>& cloud)
{
  const fs::path tmp = seeds.folder / ".tmp.pcd";
  pcl::PCDWriter writer;
  writer.writeASCII(tmp.string(), cloud);
  seeds.write(stem + "_ascii.pcd", readText(tmp));
  writer.writeBinary(tmp.string(), cloud);
  seeds.write(stem + "_binary.pcd", readText(tmp));
  writer.writeBinaryCompressed(tmp.string(), cloud);
  seeds.write(stem + "_compressed.pcd", readText(tmp));
  fs::remove(tmp);
}

void
writeGeometrySeeds(const fs::path& out)
{
  const Seeds pcd{out / "fuzz_pcd_reader"}, ply_seeds{out / "fuzz_ply_reader"},
      obj_seeds{out / "fuzz_obj_reader"}, stl{out / "fuzz_stl_reader"},
      off_seeds{out / "fuzz_off_reader"};
  for (const auto& [name, mesh] : meshes()) {
    ply_seeds.write(name + "_ascii.ply", ply(mesh, PlyEncoding::ascii, name == "can", true));
    ply_seeds.write(name + "_le.ply", ply(mesh, PlyEncoding::little, name != "box", true));
    ply_seeds.write(name + "_be.ply", ply(mesh, PlyEncoding::big, name == "mug", true));
    ply_seeds.write(name + "_points.ply", ply(mesh, PlyEncoding::ascii, true, false));
    for (int style = 0; style < 4; ++style)
      obj_seeds.write(name + "_" + std::to_string(style) + ".obj", obj(mesh, style));
    stl.write(name + "_ascii.stl", stlAscii(mesh));
    stl.write(name + "_binary.stl", stlBinary(mesh));
    for (const char* keyword : {"OFF", "COFF", "NOFF", "CNOFF"})
      off_seeds.write(name + "_" + keyword + ".off", off(mesh, keyword));

    const auto normals = sampled(mesh, name == "mug" ? 120 : 40);
    pcl::PointCloud<pcl::PointXYZ> xyz;
    pcl::PointCloud<pcl::PointXYZRGB> rgb;
    pcl::copyPointCloud(normals, xyz);
    pcl::copyPointCloud(normals, rgb);
    for (std::size_t i = 0; i < rgb.size(); ++i)
      rgb[i].r = static_cast<std::uint8_t>(i);
    writePcdVariants(pcd, name + "_xyz", xyz);
    // A camera's view: its pose in VIEWPOINT.
    xyz.sensor_origin_ = Eigen::Vector4f(-0.6f, 0.1f, 0.45f, 0.f);
    xyz.sensor_orientation_ = Eigen::Quaternionf(0.287f, -0.546f, 0.696f, -0.367f).normalized();
    writePcdVariants(pcd, name + "_view", xyz);
    writePcdVariants(pcd, name + "_rgb", rgb);
    writePcdVariants(pcd, name + "_normal", normals);
  }
  // Point files with only vertices, and a polygon with more than three corners.
  obj_seeds.write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  off_seeds.write("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  obj_seeds.write("points.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\n");
}

// A cloud for fuzz_pipeline: byte 0 (config), byte 1 (sensor origin flag), then x y z float32s.
std::string
pipelineInput(const pcl::PointCloud<pcl::PointNormal>& cloud, bool filters, bool origin)
{
  std::string out;
  out += static_cast<char>(filters ? 0 : 1);
  out += static_cast<char>(origin ? 1 : 0);
  if (origin)
    for (float v : {0.6f, -0.2f, 0.4f})
      append(out, v);
  for (const auto& p : cloud)
    for (float v : {p.x, p.y, p.z})
      append(out, v);
  return out;
}

void
writePipelineSeeds(const fs::path& out)
{
  const Seeds seeds{out / "fuzz_pipeline"};
  for (const char* kind : {"mug", "bowl", "bottle", "plate", "glass", "box"}) {
    const auto cloud = sampled(pcl_grasp::synthetic::makeObject(kind, 24), 600);
    seeds.write(std::string(kind) + "_filtered.bin", pipelineInput(cloud, true, false));
    seeds.write(std::string(kind) + "_raw_origin.bin", pipelineInput(cloud, false, true));
  }
}

/** A small frame for fuzz_scene: a camera looking down at a table 0.6 m away, seen as a Kinect
 * sees one (its normal (0, -0.82, -0.57) in the camera frame, +Y down), with a box on it: an
 * organized width x height image (pinhole f = 2 width). */
pcl::PointCloud<pcl::PointXYZRGBA>
tableFrame(unsigned width, unsigned height)
{
  pcl::PointCloud<pcl::PointXYZRGBA> cloud(width, height);
  const float f = 2.f * static_cast<float>(width);
  for (unsigned v = 0; v < height; ++v)
    for (unsigned u = 0; u < width; ++u) {
      auto& p = cloud.at(u, v);
      const float a = (u - 0.5f * width) / f, b = (v - 0.5f * height) / f;
      // The table (its far end, at the image's top, deeper), a box 8 cm in front of it.
      float depth = 0.6f / (0.57f + 0.82f * b);
      if (std::abs(a) < 0.08f && std::abs(b) < 0.08f)
        depth -= 0.08f;
      if (u % 13 == 7 && v % 11 == 5)
        depth = std::numeric_limits<float>::quiet_NaN();
      p.x = a * depth;
      p.y = b * depth;
      p.z = depth;
      p.r = static_cast<std::uint8_t>(u);
      p.g = static_cast<std::uint8_t>(v);
      p.b = 128;
      p.a = 255;
    }
  cloud.is_dense = false;
  return cloud;
}

void
writeSceneSeeds(const fs::path& out)
{
  const Seeds seeds{out / "fuzz_scene"};
  const fs::path tmp = seeds.folder / ".tmp.pcd";
  pcl::PCDWriter writer;
  for (const auto& [width, height] : {std::pair<unsigned, unsigned>{64, 48}, {96, 72}}) {
    const auto frame = tableFrame(width, height);
    const std::string stem = "frame" + std::to_string(width);
    writer.writeBinaryCompressed(tmp.string(), frame);
    seeds.write(stem + "_compressed.pcd.bin", std::string(1, '\0') + readText(tmp));
    writer.writeBinary(tmp.string(), frame);
    seeds.write(stem + "_binary.pcd.bin", std::string(1, '\0') + readText(tmp));
    std::string raw;
    raw += static_cast<char>(1);
    raw += static_cast<char>(width - 1);
    for (const auto& p : frame)
      for (float value : {p.x, p.y, p.z})
        append(raw, value);
    seeds.write(stem + "_raw.bin", raw);
    raw[0] = 3;  // unorganized
    seeds.write(stem + "_raw_unorganized.bin", raw);
  }
  fs::remove(tmp);
}

void
writeModelSeeds(const fs::path& out, const fs::path& source_dir)
{
  const fs::path models = source_dir / "models" / "default";
  std::string bundle;
  for (const char* file : {"parameters.txt", "scaling.txt", "signature.txt", "metadata.yaml",
                           "bottle.svm", "mug.svm", "plate.svm"}) {
    if (!bundle.empty())
      bundle += "\n@@@@\n";
    bundle += readText(models / file);
  }
  Seeds{out / "fuzz_model_bundle"}.write("default_bundle.txt", bundle);

  const Seeds config{out / "fuzz_pipeline_config"};
  const std::string shipped = readText(models / "pipeline.yaml");
  config.write("shipped.yaml", shipped);
  config.write("minimal.yaml", "signature: ours\n");
  config.write("filters.yaml",
               "filters:\n  - type: crop_box\n    min_m: [-0.2, -0.2, -0.01]\n"
               "    max_m: [0.2, 0.2, 0.3]\n    negative: false\n"
               "  - {type: voxel_grid, leaf_size_m: 0.005, min_points_per_voxel: 2}\n"
               "  - {type: outlier_removal, mean_k: 8, stddev_multiplier: 1.5}\n"
               "alignment: {up: [0, 0, 1], normalize_yaw: false}\n"
               "rejection_margin: -0.5\n");
  config.write("grasp.yaml",
               "grasp:\n  strategies:\n    mug: [hough_handle, bottle_side]\n"
               "    plate: [plate_rim]\n  gripper: {max_opening: 0.1, finger_depth: 0.05}\n");

  const Seeds manifest{out / "fuzz_dataset_manifest"};
  manifest.write("manifest.tsv",
                 "path\tlabel\tambiguous\tquality\tup\tR\tscale_to_m\tmetric\theight_m\twidth_m\t"
                 "dup_group\tsource\tlicense\tnote\n"
                 "meshes/mug.ply\tmug\t0\tok\t+Z\t1,0,0,0,1,0,0,0,1\t1\t1\t0.095\t0.12\t"
                 "g1\tgenerated\tCC0\t\n"
                 "meshes/bottle.stl\tbottle\t0\tok\t+Y\t1,0,0,0,0,-1,0,1,0\t0.001\t1\t"
                 "0.2\t0.07\t\tgenerated\tCC0\ta note\n");
}
// What pcl_grasp_viewer reads back: a pcl_grasp_classify line and a pcl_grasp_eval --json file,
// in the shape those apps write them.
void
writeRecordSeeds(const fs::path& out)
{
  const std::string line =
      "{\"file\":\"test/data/mug.ply\",\"class\":\"mug\",\"rejected\":false,\"margins\":{"
      "\"bottle\":-1.23778,\"plate\":-1.08743,\"mug\":1.32053},\"grasp\":{\"position\":["
      "0.0691933,-9.23258e-06,0.0534573],\"approach\":[-0.999983,-0.00583491,0],\"closing\":["
      "0.00583491,-0.999983,0],\"width\":0.021953,\"score\":0.921427,\"strategy\":"
      "\"mug_handle\",\"feasible\":true},\"timings_ms\":{\"voxel_grid\":9.665,"
      "\"outlier_removal\":57.27,\"alignment\":0.6426,\"signature\":8.191,\"classifier\":"
      "0.03986,\"grasp\":0.3843,\"total\":76.2},\"warnings\":[],\"points\":{\"input\":5000,"
      "\"filtered\":3373}}";
  const Seeds classify{out / "fuzz_classify_record"};
  classify.write("mug.json", line);
  classify.write("mug_camera.json",
                 line.substr(0, line.find(",\"timings_ms\"")) +
                     ",\"sensor_origin\":[-0.6,0.1,0.45],\"sensor_origin_source\":\"file\","
                     "\"up\":[0,0,1]" + line.substr(line.find(",\"timings_ms\"")));
  classify.write("no_grasp.json",
                 "{\"file\":\"a.pcd\",\"expected\":\"plate\",\"class\":\"unknown\",\"rejected\":"
                 "true,\"margins\":{\"bottle\":-1.5,\"plate\":-1.2,\"mug\":-1.1},\"warnings\":["
                 "\"no strategy\"]}");
  const std::string linear =
      "{\"signature\":\"ours\",\"objects\":\"3 classes\",\"split\":\"cv\",\"views\":\"full\","
      "\"kernel\":\"linear\",\"folds\":4,\"accuracy\":0.9,\"per_class\":{\"bottle\":{\"f1\":1},"
      "\"plate\":{\"f1\":1},\"mug\":{\"f1\":1}},\"confusion\":{\"bottle->bottle\":70,"
      "\"bottle->plate\":1,\"plate->plate\":19,\"mug->mug\":31},\"misclassified\":[]}";
  const std::string other =
      "{\"signature\":\"ours\",\"objects\":\"3 classes + other\",\"split\":\"cv\",\"views\":"
      "\"partial\",\"kernel\":\"rbf\",\"accuracy\":0.5,\"per_class\":{\"bottle\":{},\"plate\":{},"
      "\"mug\":{}},\"confusion\":{\"bottle->bottle\":3,\"other->unknown\":4,\"other->mug\":2}}";
  const Seeds evaluation{out / "fuzz_evaluation_record"};
  evaluation.write("document.json", "{\"manifest\":\"m.tsv\",\"objects\":2,\"results\":[\n" +
                                        linear + ",\n" + other + "\n],\"real_segments\":[]}\n");
  evaluation.write("lines.json", linear + "\n" + other + "\n");
}
}  // namespace

int
main(int argc, char** argv)
{
  if (argc != 2) {
    std::cerr << "usage: pcl_grasp_make_fuzz_seeds OUT_FOLDER\n";
    return 2;
  }
  try {
    const fs::path out(argv[1]);
    writeGeometrySeeds(out);
    writePipelineSeeds(out);
    writeSceneSeeds(out);
    writeModelSeeds(out, PCL_GRASP_SOURCE_DIR);
    writeRecordSeeds(out);
  }
  catch (const std::exception& e) {
    std::cerr << "pcl_grasp_make_fuzz_seeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
