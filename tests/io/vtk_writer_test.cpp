// VTK writers: a .vtr reads back (extent, coordinates, named cell fields in VTK order, time),
// the .pvd is a valid collection of the steps of its last flush, also after a refused step,
// resume() for restarts, NaN/Inf and bad grids are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "mini_xml.hpp"
#include "polyseg/io/output_error.hpp"
#include "polyseg/io/vtk_writer.hpp"
#include "scratch_dir.hpp"

namespace polyseg::io {
namespace {

using Vtk = testing::ScratchDirectory;
using testing::parse_xml;
using testing::XmlElement;

/// Bytes of one padded base64 block (RFC 4648), written here independently of the writer.
std::vector<unsigned char> base64_decode(std::string_view text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes;
  EXPECT_EQ(text.size() % 4, 0u) << "base64 comes in groups of four characters";
  for (std::size_t at = 0; at + 4 <= text.size(); at += 4) {
    unsigned group = 0;
    int padding = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      group <<= 6;
      if (text[at + c] == '=') {
        ++padding;
      } else {
        const std::size_t digit = alphabet.find(text[at + c]);
        EXPECT_NE(digit, std::string::npos) << "not base64: " << text[at + c];
        group |= static_cast<unsigned>(digit);
      }
    }
    for (int b = 0; b < 3 - padding; ++b)
      bytes.push_back(static_cast<unsigned char>((group >> (16 - 8 * b)) & 0xFF));
  }
  return bytes;
}

/// The doubles of a VTK inline binary array with header_type UInt64: a separately encoded
/// (hence padded, 12-character) block with the byte count, then the values' block.
std::vector<double> numbers(const std::string& element_text) {
  std::string text;
  for (char c : element_text)
    if (c != ' ' && c != '\n') text += c;
  if (text.size() < 12) {
    ADD_FAILURE() << "no binary header in '" << text << "'";
    return {};
  }
  const std::vector<unsigned char> header = base64_decode(std::string_view(text).substr(0, 12));
  std::uint64_t count = 0;
  EXPECT_EQ(header.size(), sizeof count);
  std::memcpy(&count, header.data(), sizeof count);
  const std::vector<unsigned char> data = base64_decode(std::string_view(text).substr(12));
  EXPECT_EQ(data.size(), count) << "the header counts the bytes of the values";
  std::vector<double> values(data.size() / sizeof(double));
  std::memcpy(values.data(), data.data(), values.size() * sizeof(double));
  return values;
}

RectilinearGrid grid_3x4() {
  return {{0.0, 0.1, 0.2, 0.35}, {0.0, 0.004, 0.008, 0.012, 0.015}, 0.01};
}

const XmlElement* array_named(const XmlElement& parent, const std::string& name) {
  for (const XmlElement* array : parent.all("DataArray"))
    if (array->attributes.at("Name") == name) return array;
  return nullptr;
}

TEST_F(Vtk, VtrReadsBack) {
  const RectilinearGrid grid = grid_3x4();
  std::vector<double> u(12), phi(12);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) {
      u[i + 3 * k] = 0.1 * k + 0.01 * i + 1.0 / 3.0;
      phi[i + 3 * k] = k == 3 ? 1e-300 : 0.5;
    }
  const std::vector<CellField> fields{{"u", u}, {"phi_1 <a&b>", phi}};
  const auto file = directory_ / "fields.vtr";
  write_vtr(file, grid, fields, 0.25);
  const auto root = parse_xml(read(file));
  EXPECT_EQ(root->name, "VTKFile");
  EXPECT_EQ(root->attributes.at("type"), "RectilinearGrid");
  EXPECT_EQ(root->attributes.at("byte_order"), "LittleEndian");  // the test machines' order
  EXPECT_EQ(root->attributes.at("header_type"), "UInt64");
  const XmlElement* rectilinear = root->child("RectilinearGrid");
  ASSERT_NE(rectilinear, nullptr);
  EXPECT_EQ(rectilinear->attributes.at("WholeExtent"), "0 3 0 1 0 4");
  const XmlElement* time = array_named(*rectilinear->child("FieldData"), "TimeValue");
  ASSERT_NE(time, nullptr);
  EXPECT_EQ(numbers(time->text), std::vector<double>{0.25});
  const XmlElement* piece = rectilinear->child("Piece");
  ASSERT_NE(piece, nullptr);
  EXPECT_EQ(piece->attributes.at("Extent"), "0 3 0 1 0 4");
  const XmlElement* cells = piece->child("CellData");
  ASSERT_NE(cells, nullptr);
  ASSERT_EQ(cells->all("DataArray").size(), 2u);
  EXPECT_EQ(numbers(array_named(*cells, "u")->text), u);   // bit-exact, VTK cell order
  ASSERT_NE(array_named(*cells, "phi_1 <a&b>"), nullptr);  // escaped and unescaped
  EXPECT_EQ(numbers(array_named(*cells, "phi_1 <a&b>")->text), phi);
  const XmlElement* coordinates = piece->child("Coordinates");
  ASSERT_NE(coordinates, nullptr);
  EXPECT_EQ(numbers(array_named(*coordinates, "x")->text), grid.x_faces);
  EXPECT_EQ(numbers(array_named(*coordinates, "y")->text), (std::vector<double>{0.0, 0.01}));
  EXPECT_EQ(numbers(array_named(*coordinates, "z")->text), grid.z_faces);
  EXPECT_FALSE(std::filesystem::exists(directory_ / "fields.vtr.tmp"));
}

TEST_F(Vtk, RefusesNonFiniteValuesAndBadGrids) {
  const RectilinearGrid grid = grid_3x4();
  std::vector<double> u(12, 1.0);
  u[7] = std::nan("");
  const std::vector<CellField> fields{{"u", u}};
  try {
    write_vtr(directory_ / "bad.vtr", grid, fields, 0.0);
    FAIL() << "NaN must be refused";
  } catch (const OutputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("field 'u'"), std::string::npos) << message;
    EXPECT_NE(message.find("(i, k) = (1, 2)"), std::string::npos) << message;
  }
  EXPECT_FALSE(std::filesystem::exists(directory_ / "bad.vtr"));
  u[7] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(write_vtr(directory_ / "bad.vtr", grid, fields, 0.0), OutputError);
  std::vector<double> short_field(11, 1.0);
  EXPECT_THROW(
      write_vtr(directory_ / "bad.vtr", grid, std::vector<CellField>{{"u", short_field}}, 0.0),
      OutputError);
  RectilinearGrid bad = grid;
  bad.z_faces[2] = bad.z_faces[1];
  EXPECT_THROW(bad.validate(), OutputError);
  bad = grid;
  bad.y_thickness = 0.0;
  EXPECT_THROW(bad.validate(), OutputError);
  const std::vector<double> ok(12, 1.0);
  EXPECT_THROW(
      write_vtr(directory_ / "bad.vtr", grid, std::vector<CellField>{{"u", ok}, {"u", ok}}, 0.0),
      OutputError);
}

// The .pvd must list exactly `times` with files that exist and parse.
void expect_valid_collection(const std::filesystem::path& pvd, const std::vector<double>& times) {
  const auto root = parse_xml(testing::ScratchDirectory::read(pvd));
  ASSERT_EQ(root->name, "VTKFile");
  EXPECT_EQ(root->attributes.at("type"), "Collection");
  const XmlElement* collection = root->child("Collection");
  ASSERT_NE(collection, nullptr);
  const auto datasets = collection->all("DataSet");
  ASSERT_EQ(datasets.size(), times.size());
  for (std::size_t s = 0; s < times.size(); ++s) {
    EXPECT_EQ(std::strtod(datasets[s]->attributes.at("timestep").c_str(), nullptr), times[s]);
    const auto file = pvd.parent_path() / datasets[s]->attributes.at("file");
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    EXPECT_NO_THROW(parse_xml(testing::ScratchDirectory::read(file)));
  }
}

TEST_F(Vtk, CollectionIsValidAndListsTheStepsOfTheLastFlush) {
  const RectilinearGrid grid = grid_3x4();
  PvdCollection series(directory_ / "vtk", "chute");
  expect_valid_collection(series.collection_file(), {});
  std::vector<double> times;
  for (int step = 0; step < 4; ++step) {
    const double t = 0.1 * step;
    std::vector<double> u(12, t);
    const auto written = series.write_step(t, grid, std::vector<CellField>{{"u", u}});
    EXPECT_EQ(written.filename().string(), "chute_00000" + std::to_string(step) + ".vtr");
    EXPECT_TRUE(std::filesystem::exists(written));
    if (step == 1) {
      // Between flushes the collection stays the valid one of the last flush.
      expect_valid_collection(series.collection_file(), {});
      series.flush();
    }
    times.push_back(t);
    if (step == 1) expect_valid_collection(series.collection_file(), times);
  }
  series.flush();
  expect_valid_collection(series.collection_file(), times);
  // A refused step (time going back, or a NaN) leaves the collection as it was.
  std::vector<double> u(12, 1.0);
  EXPECT_THROW(series.write_step(0.3, grid, std::vector<CellField>{{"u", u}}), OutputError);
  u[0] = std::nan("");
  EXPECT_THROW(series.write_step(0.5, grid, std::vector<CellField>{{"u", u}}), OutputError);
  series.flush();
  expect_valid_collection(series.collection_file(), times);
  EXPECT_FALSE(std::filesystem::exists(series.collection_file().string() + ".tmp"));
}

TEST_F(Vtk, ResumeContinuesTheSeries) {
  const RectilinearGrid grid = grid_3x4();
  std::vector<double> u(12, 1.0);
  {
    PvdCollection series(directory_, "chute");
    for (double t : {0.0, 1.0, 2.0}) series.write_step(t, grid, std::vector<CellField>{{"u", u}});
    series.flush();
  }
  PvdCollection resumed = PvdCollection::resume(directory_, "chute", 1.0);
  expect_valid_collection(resumed.collection_file(), {0.0, 1.0});
  const auto next = resumed.write_step(1.5, grid, std::vector<CellField>{{"u", u}});
  EXPECT_EQ(next.filename().string(), "chute_000002.vtr");  // replaces the dropped step
  resumed.flush();
  expect_valid_collection(resumed.collection_file(), {0.0, 1.0, 1.5});
  EXPECT_THROW((void)PvdCollection::resume(directory_, "missing", 1.0), OutputError);
}

}  // namespace
}  // namespace polyseg::io
