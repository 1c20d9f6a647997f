#include "polyseg/io/vtk_writer.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "polyseg/io/output_error.hpp"
#include "text_format.hpp"

namespace polyseg::io {
namespace {

void check_faces(const std::vector<double>& faces, const char* name) {
  if (faces.size() < 2)
    throw OutputError(std::string("RectilinearGrid: '") + name + "' has " +
                      std::to_string(faces.size()) + " face positions, needs at least 2");
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!std::isfinite(faces[f]) || (f > 0 && !(faces[f] > faces[f - 1])))
      throw OutputError(std::string("RectilinearGrid: '") + name +
                        "' must be finite and "
                        "strictly increasing (position " +
                        std::to_string(f) + ")");
  }
}

/// VTK's inline binary format: base64 of a UInt64 byte count, then base64 of the values in
/// the machine's byte order (the file's byte_order). Exact, and about 40 times cheaper to write
/// than the shortest decimal text of every value, which was a third of a run's output time.
void append_array(std::string& xml, const std::string& name, std::span<const double> values,
                  const char* indent) {
  xml += indent;
  xml += "<DataArray type=\"Float64\" Name=\"" + detail::xml_escape(name) +
         "\" NumberOfComponents=\"1\" format=\"binary\">\n";
  xml += indent;
  const std::uint64_t bytes = values.size() * sizeof(double);
  detail::append_base64(xml, &bytes, sizeof bytes);
  detail::append_base64(xml, values.data(), bytes);
  xml += "\n";
  xml += indent;
  xml += "</DataArray>\n";
}

constexpr const char* kByteOrder =
    std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

std::string extent(const RectilinearGrid& grid) {
  return "0 " + std::to_string(grid.nx()) + " 0 1 0 " + std::to_string(grid.nz());
}

void check_fields(const std::filesystem::path& file, const RectilinearGrid& grid,
                  std::span<const CellField> fields) {
  const std::size_t cells = grid.nx() * grid.nz();
  std::set<std::string> seen;
  for (const CellField& field : fields) {
    const std::string where = "VTK '" + file.string() + "': field '" + field.name + "'";
    if (field.name.empty()) throw OutputError("VTK '" + file.string() + "': a field has no name");
    if (!seen.insert(field.name).second) throw OutputError(where + " repeats");
    if (field.values.size() != cells)
      throw OutputError(where + " has " + std::to_string(field.values.size()) +
                        " values, the grid has nx * nz = " + std::to_string(cells) + " cells");
    for (std::size_t c = 0; c < cells; ++c) {
      if (std::isfinite(field.values[c])) continue;
      std::ostringstream message;
      message << where << ": refusing to write " << field.values[c] << " in cell (i, k) = ("
              << c % grid.nx() << ", " << c / grid.nx() << "): every value must be finite";
      throw OutputError(message.str());
    }
  }
}

std::string index_name(const std::string& basename, int index) {
  char number[16];
  std::snprintf(number, sizeof number, "%06d", index);
  return basename + "_" + number + ".vtr";
}

// The value of attribute `name` in the tag text, or empty if absent.
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t start = tag.find(key);
  if (start == std::string::npos) return {};
  const std::size_t begin = start + key.size();
  const std::size_t end = tag.find('"', begin);
  return end == std::string::npos ? std::string() : tag.substr(begin, end - begin);
}

}  // namespace

void RectilinearGrid::validate() const {
  check_faces(x_faces, "x_faces");
  check_faces(z_faces, "z_faces");
  if (!std::isfinite(y_thickness) || y_thickness <= 0.0)
    throw OutputError("RectilinearGrid: 'y_thickness' = " + std::to_string(y_thickness) +
                      " must be finite and > 0 [m]");
}

void write_vtr(const std::filesystem::path& file, const RectilinearGrid& grid,
               std::span<const CellField> fields, double time) {
  grid.validate();
  if (!std::isfinite(time))
    throw OutputError("VTK '" + file.string() + "': the time must be finite");
  check_fields(file, grid, fields);
  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"RectilinearGrid\" version=\"1.0\" byte_order=\"";
  xml += kByteOrder;
  xml += "\" header_type=\"UInt64\">\n";
  xml += "  <RectilinearGrid WholeExtent=\"" + extent(grid) + "\">\n";
  xml += "    <FieldData>\n";
  const double times[] = {time};
  append_array(xml, "TimeValue", times, "      ");
  xml += "    </FieldData>\n";
  xml += "    <Piece Extent=\"" + extent(grid) + "\">\n";
  xml += "      <CellData";
  if (!fields.empty()) xml += " Scalars=\"" + detail::xml_escape(fields.front().name) + "\"";
  xml += ">\n";
  for (const CellField& field : fields) append_array(xml, field.name, field.values, "        ");
  xml += "      </CellData>\n";
  xml += "      <Coordinates>\n";
  const double y_faces[] = {0.0, grid.y_thickness};
  append_array(xml, "x", grid.x_faces, "        ");
  append_array(xml, "y", y_faces, "        ");
  append_array(xml, "z", grid.z_faces, "        ");
  xml += "      </Coordinates>\n";
  xml += "    </Piece>\n";
  xml += "  </RectilinearGrid>\n";
  xml += "</VTKFile>\n";
  detail::write_file(file, xml);
}

PvdCollection::PvdCollection(std::filesystem::path directory, std::string basename)
    : directory_(std::move(directory)), basename_(std::move(basename)) {
  if (basename_.empty() || basename_.find_first_of("/\\\"<>&") != std::string::npos)
    throw OutputError("PVD basename '" + basename_ +
                      "' must be non-empty without '/', '\\', '\"', '<', '>' or '&'");
  flush();
}

PvdCollection PvdCollection::resume(std::filesystem::path directory, std::string basename,
                                    double keep_through) {
  const std::filesystem::path file = directory / (basename + ".pvd");
  std::ifstream input(file, std::ios::binary);
  if (!input) throw OutputError("cannot resume PVD '" + file.string() + "': it cannot be read");
  const std::string text((std::istreambuf_iterator<char>(input)), std::istreambuf_iterator<char>());
  std::vector<Entry> kept;
  int next_index = 0;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1)) {
    const std::size_t end = text.find('>', at);
    if (end == std::string::npos) break;
    const std::string tag = text.substr(at, end - at);
    double time = 0.0;
    const std::string name = attribute(tag, "file");
    if (!detail::parse_double(attribute(tag, "timestep"), time) || name.empty())
      throw OutputError("cannot resume PVD '" + file.string() + "': malformed entry " + tag);
    if (time > keep_through) break;
    kept.push_back({time, name});
    ++next_index;
  }
  PvdCollection collection(std::move(directory), std::move(basename));
  collection.entries_ = std::move(kept);
  collection.next_index_ = next_index;
  collection.flush();
  return collection;
}

std::filesystem::path PvdCollection::collection_file() const {
  return directory_ / (basename_ + ".pvd");
}

std::filesystem::path PvdCollection::write_step(double time, const RectilinearGrid& grid,
                                                std::span<const CellField> fields) {
  if (!std::isfinite(time) || (!entries_.empty() && !(time > entries_.back().time))) {
    std::ostringstream message;
    message << "PVD '" << collection_file().string() << "': step time " << time
            << " must be finite and after the last step"
            << (entries_.empty() ? std::string()
                                 : " (" + std::to_string(entries_.back().time) + ")");
    throw OutputError(message.str());
  }
  const std::string name = index_name(basename_, next_index_);
  const std::filesystem::path file = directory_ / name;
  write_vtr(file, grid, fields, time);
  entries_.push_back({time, name});
  ++next_index_;
  return file;
}

void PvdCollection::flush() const {
  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  xml += "  <Collection>\n";
  for (const Entry& entry : entries_) {
    xml += "    <DataSet timestep=\"";
    detail::append_shortest(xml, entry.time);
    xml += "\" group=\"\" part=\"0\" file=\"" + detail::xml_escape(entry.file) + "\"/>\n";
  }
  xml += "  </Collection>\n";
  xml += "</VTKFile>\n";
  detail::replace_file(collection_file(), xml);
}

}  // namespace polyseg::io
