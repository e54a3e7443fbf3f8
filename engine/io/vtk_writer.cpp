#include "engine/io/vtk_writer.h"

#include <cstdint>
#include <cstring>
#include <sstream>

#include "engine/io/atomic_file.h"
#include "engine/io/csv_writer.h"
#include "engine/io/vtk_compression.h"

namespace quern::io {

namespace {

template <typename T>
const char* vtkType();
template <>
const char* vtkType<float>() {
  return "Float32";
}
template <>
const char* vtkType<double>() {
  return "Float64";
}
template <>
const char* vtkType<std::int32_t>() {
  return "Int32";
}
template <>
const char* vtkType<std::uint8_t>() {
  return "UInt8";
}

// Collects the compressed appended blocks and writes the XML tags that point into them.
class Appended {
 public:
  explicit Appended(std::ostream& xml) : xml_(xml) {}
  template <typename T>
  void array(const char* indent, const char* name, int components, const std::vector<T>& values) {
    xml_ << indent << "<DataArray type=\"" << vtkType<T>() << "\" Name=\"" << name
         << "\" NumberOfComponents=\"" << components << "\" NumberOfTuples=\""
         << values.size() / std::size_t(components) << "\" format=\"appended\" offset=\""
         << add(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T))
         << "\"/>\n";
  }
  // A string array as VTK writes one: the strings one after another, each ended by a zero.
  void strings(const char* indent, const char* name, const std::vector<std::string>& values) {
    std::string joined;
    for (const std::string& s : values) joined.append(s.c_str(), s.size() + 1);
    xml_ << indent << "<Array type=\"String\" Name=\"" << name << "\" NumberOfTuples=\""
         << values.size() << "\" format=\"appended\" offset=\"" << add(joined.data(), joined.size())
         << "\"/>\n";
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::size_t add(const char* data, std::size_t size) {
    const std::size_t offset = bytes_.size();
    bytes_ += compressVtkBlocks(data, size);
    return offset;
  }
  std::ostream& xml_;
  std::string bytes_;
};

constexpr const char* kArray = "        ";

void writePiece(const VtkPiece& piece, double length_unit_m, std::ostream& xml, Appended& data) {
  const TriMesh& mesh = *piece.mesh;
  const std::size_t nv = mesh.vertexCount(), nt = mesh.triangleCount();
  std::vector<float> points(3 * nv), force(3 * nv, 0.0f), pressure(nv, 0.0f), own(nv, 0.0f);
  for (std::size_t i = 0; i < nv; ++i) {
    const Vec3 p = piece.X_W * mesh.vertices[i] / length_unit_m;
    for (int k = 0; k < 3; ++k) points[3 * i + k] = static_cast<float>(p[k]);
    if (i < piece.force_N.size())
      for (int k = 0; k < 3; ++k) force[3 * i + k] = static_cast<float>(piece.force_N[i][k]);
    if (i < piece.pressure_MPa.size()) pressure[i] = static_cast<float>(piece.pressure_MPa[i]);
    if (i < piece.own_pressure_MPa.size()) own[i] = static_cast<float>(piece.own_pressure_MPa[i]);
  }
  std::vector<std::int32_t> connectivity(3 * nt), offsets(nt), cell_region(nt, -1);
  for (std::size_t t = 0; t < nt && t < piece.cell_label.size(); ++t)
    cell_region[t] = piece.cell_label[t];
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) connectivity[3 * t + k] = mesh.triangles[t][k];
    offsets[t] = static_cast<std::int32_t>(3 * (t + 1));
  }
  std::vector<std::int32_t> point_region(nv, -1);
  for (std::size_t i = 0; i < nv && i < piece.point_label.size(); ++i)
    point_region[i] = piece.point_label[i];
  const std::vector<std::uint8_t> point_jaw(nv, static_cast<std::uint8_t>(piece.jaw));
  xml << "    <Piece NumberOfPoints=\"" << nv << "\" NumberOfPolys=\"" << nt << "\">\n";
  xml << "      <PointData Scalars=\"pressure_MPa\" Vectors=\"force_N\">\n";
  data.array(kArray, "pressure_MPa", 1, pressure);
  data.array(kArray, "own_pressure_MPa", 1, own);
  data.array(kArray, "force_N", 3, force);
  data.array(kArray, "region_id", 1, point_region);
  data.array(kArray, "jaw", 1, point_jaw);
  xml << "      </PointData>\n      <CellData Scalars=\"region_id\">\n";
  data.array(kArray, "region_id", 1, cell_region);
  xml << "      </CellData>\n      <Points>\n";
  data.array(kArray, "Points", 3, points);
  xml << "      </Points>\n      <Polys>\n";
  data.array(kArray, "connectivity", 1, connectivity);
  data.array(kArray, "offsets", 1, offsets);
  xml << "      </Polys>\n    </Piece>\n";
}

}  // namespace

void writeVtp(const std::string& path, const std::vector<VtkPiece>& pieces, double length_unit_m,
              const VtkFrameInfo& info) {
  std::ostringstream xml;
  Appended data(xml);
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\" compressor=\"vtkLZMADataCompressor\">\n"
      << "  <PolyData>\n    <FieldData>\n";
  data.array("      ", "TimeValue", 1, std::vector<double>{info.time_s});
  data.strings("      ", "region_names", info.region_names);
  xml << "    </FieldData>\n";
  for (const VtkPiece& piece : pieces) writePiece(piece, length_unit_m, xml, data);
  xml << "  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
  std::string file = xml.str();
  file.append(data.bytes().data(), data.bytes().size());
  file += "\n  </AppendedData>\n</VTKFile>\n";
  writeFileAtomically(path, file);
}

void writePvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
         "byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const PvdEntry& e : entries)
    out << "    <DataSet timestep=\"" << formatNumber(e.time_s) << "\" part=\"0\" file=\"" << e.file
        << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  writeFileAtomically(path, out.str());
}

}  // namespace quern::io
