#pragma once
/// @file
/// ParaView collection files (`.pvd`): a time series of `.vtu` frames.

#include <string>
#include <vector>

namespace jawsim::fem {

/// One frame of a time series.
struct PvdFrame {
  double time_s;     ///< simulation time [s]
  std::string file;  ///< the frame's .vtu file, best relative to the .pvd file's directory
};

/// Writes a VTK Collection listing the frames in the given order (`timestep` at `%.17g`),
/// atomically (see AtomicFileWriter). Throws InputError naming the file and the frame for a
/// non-finite time or an empty file name.
void writePvd(const std::string& path, const std::vector<PvdFrame>& frames);

/// Reads the `<DataSet timestep=… file=…>` entries of a VTK Collection, in file order.
/// Throws InputError("file:line", ...) for malformed XML, a file that is not a Collection, or a
/// DataSet without `file` or with a non-numeric `timestep`.
std::vector<PvdFrame> readPvd(const std::string& path);

}  // namespace jawsim::fem
