#pragma once
// VTK output for ParaView: cell data of the nx x nz chute grid as XML RectilinearGrid (.vtr)
// files, and a ParaView Data (.pvd) collection that lists them with their output times.
//
// Geometry: x along the slope (nx cells), z normal to the bed (nz cells), y one cell of
// thickness `y_thickness` (VTK needs a 3D cell). Face coordinates are given, strictly
// increasing. A cell field holds nx * nz values, cell (i, k) at index i + nx * k (x fastest,
// VTK's own cell order). Files are XML with the values in VTK's inline binary format (base64
// of the doubles: exact, and far cheaper to write than decimal text). The .pvd is the commit
// point of a series: flush() (the runners call it at every checkpoint and at the end of a run)
// writes it to a temporary name and renames it into place, so a reader (or a crash) always
// finds a complete, valid collection that lists only .vtr files written before it: the steps
// a restart from the last checkpoint keeps. A .vtr is written in place (a rename per output
// cost a tenth of the default scene's output time); a step torn by a crash is not listed, and
// the restart writes it again. NaN/Inf values are refused before anything is written
// (OutputError naming field and cell).
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace polyseg::io {

struct RectilinearGrid {
  std::vector<double> x_faces;  ///< nx + 1 face positions along the slope [m]
  std::vector<double> z_faces;  ///< nz + 1 face positions normal to the bed [m]
  double y_thickness = 0.0;     ///< cross-slope thickness of the single y cell [m] (> 0)

  [[nodiscard]] std::size_t nx() const { return x_faces.empty() ? 0 : x_faces.size() - 1; }
  [[nodiscard]] std::size_t nz() const { return z_faces.empty() ? 0 : z_faces.size() - 1; }
  /// Throws OutputError unless there are >= 2 faces each way, finite and strictly increasing,
  /// and y_thickness is finite and > 0.
  void validate() const;
};

struct CellField {
  std::string name;                ///< unique, non-empty; XML-escaped on output
  std::span<const double> values;  ///< nx * nz values, index i + nx * k
};

/// Writes one .vtr file (creating parent directories) with the fields as CellData and the
/// time as FieldData "TimeValue".
void write_vtr(const std::filesystem::path& file, const RectilinearGrid& grid,
               std::span<const CellField> fields, double time);

/// A time series of .vtr files in one directory plus the .pvd collection listing them.
class PvdCollection {
 public:
  struct Entry {
    double time;
    std::string file;  ///< relative to the directory
  };

  /// Starts an empty series <directory>/<basename>.pvd (written at once, with no data sets),
  /// steps named <basename>_NNNNNN.vtr.
  PvdCollection(std::filesystem::path directory, std::string basename);

  /// Continues an existing series for a restart: reads the .pvd, keeps the entries with time
  /// <= keep_through (rewriting the .pvd), and numbers new steps after them.
  static PvdCollection resume(std::filesystem::path directory, std::string basename,
                              double keep_through);

  /// Writes the next step (time must exceed the last one) and lists it for the next flush().
  /// Returns the path of the .vtr written.
  std::filesystem::path write_step(double time, const RectilinearGrid& grid,
                                   std::span<const CellField> fields);

  /// Rewrites the .pvd with every step written so far. Rewriting it after every step cost a
  /// replacement of the file per output (on ext4 a forced write-back of the new file).
  void flush() const;

  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  [[nodiscard]] std::filesystem::path collection_file() const;

 private:
  std::filesystem::path directory_;
  std::string basename_;
  std::vector<Entry> entries_;
  int next_index_ = 0;
};

}  // namespace polyseg::io
