#include "io/xdmf.hpp"

#include "io/atomic_file.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace wingbeat::io {

namespace {

std::string header() {
  return "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n <Domain>\n";
}
std::string footer() { return " </Domain>\n</Xdmf>\n"; }

std::string data_item(const std::string& dims, int precision, const XdmfField& f) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"Float\" Precision=\"" +
         std::to_string(precision) + "\" Format=\"HDF\">" + f.file + ":/" + f.dataset + "</DataItem>";
}

}  // namespace

std::string xdmf_grid(const grid::Box& box, const XdmfSnapshot& s, int precision) {
  std::ostringstream o;
  o.precision(17);
  const std::string dims = std::to_string(box.n[2]) + " " + std::to_string(box.n[1]) + " " + std::to_string(box.n[0]);
  o << "   <Grid Name=\"t=" << s.time << "\" GridType=\"Uniform\">\n"
    << "    <Time Value=\"" << s.time << "\"/>\n"
    << "    <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << dims << "\"/>\n"
    << "    <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
    << "     <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">0 0 0</DataItem>\n"
    << "     <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
    << box.length[2] / box.n[2] << " " << box.length[1] / box.n[1] << " " << box.length[0] / box.n[0]
    << "</DataItem>\n    </Geometry>\n";
  std::map<std::string, const XdmfField*> by_name;
  for (const auto& f : s.fields) {
    by_name[f.name] = &f;
    o << "    <Attribute Name=\"" << f.name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n     "
      << data_item(dims, precision, f) << "\n    </Attribute>\n";
  }
  // Vectors from FLUSI's component names (ux uy uz -> u, vorx vory vorz -> vor).
  struct VectorName {
    const char* name;
    const char* parts[3];
  };
  const VectorName vectors[] = {{"u", {"ux", "uy", "uz"}}, {"vor", {"vorx", "vory", "vorz"}}, {"us", {"usx", "usy", "usz"}}};
  for (const auto& [name, parts] : vectors) {
    if (!by_name.count(parts[0]) || !by_name.count(parts[1]) || !by_name.count(parts[2])) continue;
    o << "    <Attribute Name=\"" << name << "\" AttributeType=\"Vector\" Center=\"Node\">\n"
      << "     <DataItem ItemType=\"Function\" Function=\"JOIN($0, $1, $2)\" Dimensions=\"" << dims << " 3\">\n";
    for (const char* p : parts) o << "      " << data_item(dims, precision, *by_name[p]) << "\n";
    o << "     </DataItem>\n    </Attribute>\n";
  }
  o << "   </Grid>\n";
  return o.str();
}

void write_snapshot_xmf(const std::string& path, const grid::Box& box, const XdmfSnapshot& s,
                        int precision, int rank) {
  if (rank != 0) return;
  write_file_atomically(path, header() + xdmf_grid(box, s, precision) + footer());
}

void write_series_xmf(const std::string& path, const grid::Box& box,
                      const std::vector<XdmfSnapshot>& series, int precision, int rank) {
  if (rank != 0) return;
  std::string text = header() + "  <Grid Name=\"series\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : series) text += xdmf_grid(box, s, precision);
  text += "  </Grid>\n" + footer();
  write_file_atomically(path, text);
}

}  // namespace wingbeat::io
