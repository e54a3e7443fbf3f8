// Unit tests of engine/io/vtk_writer: a two-piece .vtp and a .pvd are written, then read back by
// VTK's own XML reader in a Python subprocess (QUERN_PYTHON has python3-vtk9).
#include "engine/io/vtk_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>
#include <memory>

#include "engine/core/units.h"
#include "engine/geometry/primitives.h"
#include "engine/io/vtk_compression.h"
#include "tests/support/expect_error.h"
#include "tests/support/random.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using quern::testing::TempDir;

// Runs QUERN_PYTHON on a script file, returns its standard output.
std::string runPython(const std::string& script_path, const std::string& argument) {
  const std::string command =
      std::string(QUERN_PYTHON) + " " + script_path + " '" + argument + "' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "popen failed";
  std::string out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) out += buffer;
  return out;
}

constexpr const char* kReadVtp = R"(
import json, sys
import vtk
from vtk.util.numpy_support import vtk_to_numpy
r = vtk.vtkXMLPolyDataReader()
r.SetFileName(sys.argv[1])
r.Update()
pd = r.GetOutput()
out = {"points": pd.GetNumberOfPoints(), "polys": pd.GetNumberOfPolys(), "errors": r.GetErrorCode(),
       "xyz": vtk_to_numpy(pd.GetPoints().GetData()).tolist()}
for name in ["pressure_MPa", "own_pressure_MPa", "force_N", "region_id", "jaw"]:
    a = pd.GetPointData().GetArray(name)
    out[name] = None if a is None else vtk_to_numpy(a).tolist()
fd = pd.GetFieldData()
t = fd.GetArray("TimeValue")
out["time"] = None if t is None else t.GetValue(0)
names = fd.GetAbstractArray("region_names")
out["region_names"] = None if names is None else [names.GetValue(k) for k in range(names.GetNumberOfValues())]
c = pd.GetCellData().GetArray("region_id")
out["cell_region_id"] = None if c is None else vtk_to_numpy(c).tolist()
conn = []
ids = vtk.vtkIdList()
polys = pd.GetPolys()
polys.InitTraversal()
while polys.GetNextCell(ids):
    conn.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
out["cells"] = conn
print(json.dumps(out))
)";

constexpr const char* kReadPvd = R"(
import json, sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
print(json.dumps({"type": root.get("type"),
                  "sets": [{"t": float(d.get("timestep")), "file": d.get("file")} for d in root.iter("DataSet")]}))
)";

// Decodes every appended block with Python's lzma alone, from the header of block sizes
// (vtkLZMADataCompressor's layout, UInt64 words, each block one .xz stream): checks the layout
// and each array's declared type independently of VTK.
constexpr const char* kDecodeBlocks = R"py(
import json, lzma, re, struct, sys
raw = open(sys.argv[1], "rb").read()
head = raw[:raw.index(b"<AppendedData")].decode()
start = raw.index(b"_", raw.index(b"<AppendedData")) + 1
out = {"compressor": re.search(r'compressor="([^"]*)"', head).group(1), "arrays": []}
for tag in re.findall(r"<(?:DataArray|Array)\b[^>]*>", head):
    offset = int(re.search(r'offset="(\d+)"', tag).group(1))
    pos = start + offset
    blocks, block_size, last = struct.unpack_from("<3Q", raw, pos)
    sizes = struct.unpack_from(f"<{blocks}Q", raw, pos + 24)
    at, total, full = pos + 24 + 8 * blocks, 0, True
    for k, n in enumerate(sizes):
        size = len(lzma.decompress(raw[at:at + n], format=lzma.FORMAT_XZ))
        want = last if (k == blocks - 1 and last) else block_size
        full = full and size == want
        total += size
        at += n
    out["arrays"].append({"name": re.search(r'Name="([^"]*)"', tag).group(1), "blocks": blocks,
                          "type": re.search(r'type="([^"]*)"', tag).group(1),
                          "block_size": block_size, "bytes": total, "sizes_match": full,
                          "packed": at - pos})
print(json.dumps(out))
)py";

nlohmann::json readBack(const TempDir& dir, const char* script, const std::string& file) {
  const std::string script_path = dir.write("read.py", script);
  const std::string out = runPython(script_path, file);
  try {
    // The JSON is the last line (VTK may warn before it).
    const auto start = out.rfind("\n{");
    return nlohmann::json::parse(start == std::string::npos ? out : out.substr(start + 1));
  } catch (const std::exception&) {
    ADD_FAILURE() << "python said:\n" << out;
    return {};
  }
}

TEST(VtkWriter, TwoPieceFileReadsBackWithVtk) {
  TempDir dir;
  testing::Random rng(1);
  const TriMesh upper =
      makeBox(Vec3(-0.01, -0.005, -0.01), Vec3(0.01, 0.0, 0.01), Eigen::Vector3i(2, 1, 2));
  const TriMesh lower = makeIcosphere(Vec3::Zero(), 0.004, 1);
  VtkPiece a, b;
  a.mesh = &upper;
  a.point_label.assign(upper.vertexCount(), 3);
  a.cell_label.assign(upper.triangleCount(), 3);
  a.jaw = 0;
  for (std::size_t i = 0; i < upper.vertexCount(); ++i) {
    a.pressure_MPa.push_back(0.25 * double(i));
    a.own_pressure_MPa.push_back(0.125 * double(i));
    a.force_N.push_back(Vec3(0.5 * double(i), -1.0, 1e-3 * double(i)));
  }
  b.mesh = &lower;
  b.X_W = rng.transform(0.02);  // the lower jaw's pose
  b.point_label.assign(lower.vertexCount(), 5);
  b.cell_label.assign(lower.triangleCount(), 5);
  b.jaw = 1;
  b.pressure_MPa = {1.5, 2.5};  // shorter than the mesh: the rest is zero
  const std::string path = dir.file("frame_00000.vtp");
  writeVtp(path, {a, b}, units::kMillimetre, {0.125, {"LJ", "RJ", "", "T36", "", "T46"}});

  const nlohmann::json j = readBack(dir, kReadVtp, path);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["errors"], 0);
  EXPECT_EQ(j["time"].get<double>(), 0.125);
  EXPECT_THAT(j["region_names"].get<std::vector<std::string>>(),
              ::testing::ElementsAre("LJ", "RJ", "", "T36", "", "T46"));
  const std::size_t na = upper.vertexCount(), nb = lower.vertexCount();
  // VTK's reader appends the pieces: points and polygons of both, piece a first.
  ASSERT_EQ(j["points"].get<std::size_t>(), na + nb);
  ASSERT_EQ(j["polys"].get<std::size_t>(), upper.triangleCount() + lower.triangleCount());
  for (std::size_t i = 0; i < na + nb; ++i) {
    const Vec3 expected =
        (i < na ? upper.vertices[i] : Vec3(b.X_W * lower.vertices[i - na])) / units::kMillimetre;
    const auto& xyz = j["xyz"][i];
    // Float32: the value rounded to float, exactly (the compression is lossless).
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(xyz[k].get<double>(), double(float(expected[k]))) << "point " << i;
    const double pressure =
        i < na ? a.pressure_MPa[i] : (i - na < 2 ? b.pressure_MPa[i - na] : 0.0);
    EXPECT_EQ(j["pressure_MPa"][i].get<double>(), double(float(pressure))) << i;
    EXPECT_EQ(j["own_pressure_MPa"][i].get<double>(), i < na ? 0.125 * double(i) : 0.0) << i;
    const Vec3 force = i < na ? a.force_N[i] : Vec3::Zero();
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(j["force_N"][i][k].get<double>(), double(float(force[k]))) << i;
    EXPECT_EQ(j["region_id"][i].get<int>(), i < na ? 3 : 5);
    EXPECT_EQ(j["jaw"][i].get<int>(), i < na ? 0 : 1);
  }
  // Cells: piece b's connectivity is shifted past piece a's points by the reader.
  for (std::size_t t = 0; t < upper.triangleCount() + lower.triangleCount(); ++t) {
    const bool first = t < upper.triangleCount();
    const Tri tri = first ? upper.triangles[t] : lower.triangles[t - upper.triangleCount()];
    const int shift = first ? 0 : int(na);
    ASSERT_EQ(j["cells"][t].size(), 3u);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(j["cells"][t][k].get<int>(), tri[k] + shift) << "cell " << t;
    EXPECT_EQ(j["cell_region_id"][t].get<int>(), first ? 3 : 5);
  }
}

TEST(VtkWriter, BlocksAreLzmaWithVtksHeaderAndShrinkALargeMesh) {
  // A mesh of ~10k nodes: its connectivity spans two 128 KiB blocks, the last one partial.
  TempDir dir;
  const TriMesh mesh = makeIcosphere(Vec3::Zero(), 0.01, 5);
  VtkPiece piece;
  piece.mesh = &mesh;
  piece.pressure_MPa.assign(mesh.vertexCount(), 0.0);
  piece.pressure_MPa[7] = 3.5;  // contact is sparse: most of a frame is zeros
  const std::string path = dir.file("big.vtp");
  writeVtp(path, {piece}, units::kMillimetre, {0.5, {"LJ"}});
  const nlohmann::json j = readBack(dir, kDecodeBlocks, path);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["compressor"], "vtkLZMADataCompressor");
  // The narrowest types that hold the values: the sizes below count on them.
  const std::map<std::string, std::string> types{{"TimeValue", "Float64"},
                                                 {"region_names", "String"},
                                                 {"pressure_MPa", "Float32"},
                                                 {"own_pressure_MPa", "Float32"},
                                                 {"force_N", "Float32"},
                                                 {"region_id", "Int32"},
                                                 {"jaw", "UInt8"},
                                                 {"Points", "Float32"},
                                                 {"connectivity", "Int32"},
                                                 {"offsets", "Int32"}};
  for (const auto& a : j["arrays"])
    EXPECT_EQ(a["type"].get<std::string>(), types.at(a["name"].get<std::string>())) << a["name"];
  std::size_t packed = 0, plain = 0;
  bool multi_block = false;
  for (const auto& a : j["arrays"]) {
    EXPECT_TRUE(a["sizes_match"].get<bool>()) << a["name"];
    EXPECT_EQ(a["block_size"].get<std::size_t>(), kVtkBlockSize) << a["name"];
    multi_block = multi_block || a["blocks"].get<int>() > 1;
    packed += a["packed"].get<std::size_t>();
    plain += a["bytes"].get<std::size_t>();
  }
  EXPECT_TRUE(multi_block);
  const std::size_t nv = mesh.vertexCount(), nt = mesh.triangleCount();
  // Points, force (3 x Float32), two pressures (Float32), region ids (Int32), jaw (UInt8);
  // cells' region ids, connectivity and offsets (Int32); TimeValue (Float64) and "LJ\0".
  EXPECT_EQ(plain, nv * (12 + 12 + 4 + 4 + 4 + 1) + nt * (4 + 12 + 4) + 8 + 3);
  // Zero arrays and index runs compress well: the whole data under half its raw size.
  EXPECT_LT(packed, plain / 2);
  const nlohmann::json v = readBack(dir, kReadVtp, path);
  EXPECT_EQ(v["errors"], 0);
  EXPECT_EQ(v["points"].get<std::size_t>(), nv);
  EXPECT_EQ(v["pressure_MPa"][7].get<double>(), 3.5);
}

TEST(VtkWriter, PvdListsEveryFrame) {
  TempDir dir;
  const std::string path = dir.file("contacts.pvd");
  writePvd(path,
           {{0.0, "frame_00000.vtp"}, {0.01, "frame_00001.vtp"}, {1.0 / 3.0, "frame_00002.vtp"}});
  const nlohmann::json j = readBack(dir, kReadPvd, path);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["type"], "Collection");
  ASSERT_EQ(j["sets"].size(), 3u);
  EXPECT_EQ(j["sets"][1]["file"], "frame_00001.vtp");
  EXPECT_EQ(j["sets"][1]["t"].get<double>(), 0.01);
  EXPECT_NEAR(j["sets"][2]["t"].get<double>(), 1.0 / 3.0, 1e-10);  // 10 significant digits
}

TEST(VtkWriter, PvdAndFrameOpenTogetherInVtk) {
  // The frame a .pvd names reads with VTK from the .pvd's folder.
  TempDir dir;
  const TriMesh mesh = makeBox(Vec3::Zero(), Vec3(0.01, 0.01, 0.01), Eigen::Vector3i(1, 1, 1));
  VtkPiece piece;
  piece.mesh = &mesh;
  std::filesystem::create_directories(dir.path() / "frames");
  writeVtp(dir.file("frames/frame_00000.vtp"), {piece}, units::kMillimetre);
  writePvd(dir.file("contacts.pvd"), {{0.0, "frames/frame_00000.vtp"}});
  const nlohmann::json pvd = readBack(dir, kReadPvd, dir.file("contacts.pvd"));
  ASSERT_EQ(pvd["sets"].size(), 1u);
  const nlohmann::json frame =
      readBack(dir, kReadVtp, (dir.path() / pvd["sets"][0]["file"].get<std::string>()).string());
  EXPECT_EQ(frame["points"].get<std::size_t>(), mesh.vertexCount());
  EXPECT_EQ(frame["region_id"][0].get<int>(), -1);  // the default region id
}

TEST(VtkWriter, UnwritablePathIsAnInputError) {
  const TriMesh mesh = makeBox(Vec3::Zero(), Vec3::Ones(), Eigen::Vector3i(1, 1, 1));
  VtkPiece piece;
  piece.mesh = &mesh;
  EXPECT_EQ(quern::testing::expectInputError([&] {
              writeVtp("/nonexistent/dir/x.vtp", {piece}, units::kMillimetre);
            }).file(),
            "/nonexistent/dir/x.vtp");
  EXPECT_EQ(
      quern::testing::expectInputError([&] { writePvd("/nonexistent/dir/x.pvd", {}); }).file(),
      "/nonexistent/dir/x.pvd");
}

}  // namespace
}  // namespace quern::io
