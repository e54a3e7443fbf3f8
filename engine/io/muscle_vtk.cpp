#include "engine/io/muscle_vtk.h"

#include <fstream>

#include "engine/core/error.h"
#include "engine/core/units.h"
#include "engine/io/csv_writer.h"

namespace quern::io {

void writeMuscleLines(const std::string& path, const std::vector<MuscleLine>& lines) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "", -1, "cannot write this file");
  std::size_t points = 0;
  for (const MuscleLine& l : lines) points += l.p_W.size();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
         "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\""
      << points << "\" NumberOfLines=\"" << lines.size() << "\">\n<Points>\n"
      << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const MuscleLine& l : lines)
    for (const Vec3& p : l.p_W)
      out << formatNumber(p.x() * units::kMmPerM) << ' ' << formatNumber(p.y() * units::kMmPerM)
          << ' ' << formatNumber(p.z() * units::kMmPerM) << '\n';
  out << "</DataArray>\n</Points>\n<Lines>\n"
      << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t next = 0;
  for (const MuscleLine& l : lines) {
    for (std::size_t k = 0; k < l.p_W.size(); ++k) out << next++ << ' ';
    out << '\n';
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t end = 0;
  for (const MuscleLine& l : lines) out << (end += l.p_W.size()) << '\n';
  out << "</DataArray>\n</Lines>\n<CellData Scalars=\"force_N\">\n"
      << "<DataArray type=\"Float64\" Name=\"force_N\" format=\"ascii\">\n";
  for (const MuscleLine& l : lines) out << formatNumber(l.force_N) << '\n';
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"activation\" format=\"ascii\">\n";
  for (const MuscleLine& l : lines) out << formatNumber(l.activation) << '\n';
  out << "</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

}  // namespace quern::io
