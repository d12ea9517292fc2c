#include "jawsim/fem_disk/io/pvd_io.h"

#include <cmath>
#include <iomanip>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"
#include "text_input.h"
#include "xml_document.h"

namespace jawsim::fem {

void writePvd(const std::string& path, const std::vector<PvdFrame>& frames) {
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::string where = path + ": frame " + std::to_string(k);
    JAWSIM_THROW_UNLESS(std::isfinite(frames[k].time_s), where, "the time is not finite",
                        "give every frame a finite time in seconds");
    JAWSIM_THROW_UNLESS(!frames[k].file.empty(), where, "the file name is empty",
                        "give every frame its .vtu file");
  }
  AtomicFileWriter writer(path);
  std::ostream& out = writer.stream();
  out << std::setprecision(17)
      << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  for (const PvdFrame& frame : frames) {
    out << "    <DataSet timestep=\"" << frame.time_s << "\" group=\"\" part=\"0\" file=\""
        << io_detail::escapeXml(frame.file) << "\"/>\n";
  }
  out << "  </Collection>\n"
         "</VTKFile>\n";
  writer.commit();
}

std::vector<PvdFrame> readPvd(const std::string& path) {
  const std::string text = io_detail::readWholeFile(path);
  const io_detail::XmlElement root = io_detail::parseXml(path, text);
  const std::string root_where = path + ":" + std::to_string(root.line);
  const std::string* type = root.attribute("type");
  JAWSIM_THROW_UNLESS(root.name == "VTKFile" && type != nullptr && *type == "Collection",
                      root_where, "not a VTK Collection (.pvd) file",
                      "give a .pvd file written by ParaView or jawsim");
  const io_detail::XmlElement* collection = root.child("Collection");
  JAWSIM_THROW_UNLESS(collection != nullptr, root_where, "no <Collection> element",
                      "give a .pvd file written by ParaView or jawsim");
  std::vector<PvdFrame> frames;
  for (const io_detail::XmlElement* data_set : collection->childrenNamed("DataSet")) {
    const std::string where = path + ":" + std::to_string(data_set->line);
    const std::string* file = data_set->attribute("file");
    JAWSIM_THROW_UNLESS(file != nullptr && !file->empty(), where, "DataSet without a file",
                        "give every DataSet its file attribute");
    const std::string* timestep = data_set->attribute("timestep");
    const double time = timestep != nullptr ? io_detail::parseReal(*timestep, where, "timestep") : 0.0;
    frames.push_back({time, *file});
  }
  return frames;
}

}  // namespace jawsim::fem
