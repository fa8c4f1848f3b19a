#pragma once
/// \file xdmf.hpp
/// XDMF 2 descriptions of the field files, so ParaView (reader "XDMF Reader") opens them: one
/// `.xmf` per snapshot and one temporal collection of the whole series. Minimal by design
/// (3DCoRectMesh + ORIGIN_DXDYDZ, one Attribute per field, vectors joined from components):
/// XDMF that does not validate crashes ParaView's reader.

#include <string>
#include <vector>

#include "grid/grid.hpp"

namespace wingbeat::io {

struct XdmfField {
  std::string name;     ///< attribute name shown in ParaView
  std::string file;     ///< HDF5 file, relative to the .xmf
  std::string dataset;  ///< dataset in that file
};

struct XdmfSnapshot {
  double time = 0.0;
  std::vector<XdmfField> fields;
};

/// The <Grid> element of one snapshot (used by both writers).
std::string xdmf_grid(const grid::Box& box, const XdmfSnapshot& s, int precision_bytes);
/// Writes a one-snapshot .xmf (rank 0 only; others return).
void write_snapshot_xmf(const std::string& path, const grid::Box& box, const XdmfSnapshot& s,
                        int precision_bytes, int rank);
/// Writes the temporal collection of all snapshots so far (rank 0 only), atomically.
void write_series_xmf(const std::string& path, const grid::Box& box,
                      const std::vector<XdmfSnapshot>& series, int precision_bytes, int rank);

}  // namespace wingbeat::io
