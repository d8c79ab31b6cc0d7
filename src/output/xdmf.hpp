#pragma once
// The XDMF index of a snapshot series: a small XML file describing, for every snapshot so far,
// where its particles' coordinates and fields are in the HDF5 files and at which time it was
// taken, so ParaView (File > Open particles.xmf) loads the whole series as one time-dependent
// point cloud. XDMF 3 syntax restricted to what the XDMF 2 reader also accepts; every element
// used here was checked with ParaView 5.11's three XDMF readers (docs/output_format.md).
#include "output/run_info.hpp"
#include "output/snapshot_layout.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace capsph {

struct XdmfField {
  std::string name;      // attribute name shown in ParaView
  std::string dataset;   // path inside the HDF5 file, e.g. "/fields/rho"
  bool integer = false;  // int32 (otherwise float64)
  int components = 1;    // 1: a scalar (N); 3: a vector (N, 3)
};

struct XdmfSnapshot {
  std::string file;  // HDF5 file, relative to the XDMF file's directory
  double time = 0;
  long step = 0;
  std::size_t particles = 0;
  std::string coordinates;  // (N, 3) float64 dataset
  std::string vertices;     // (N) int32 dataset 0..N-1: the vertex cells' connectivity
  std::vector<XdmfField> fields;
};

// The XDMF document: a temporal collection of one Polyvertex grid per snapshot, in the given
// order, with the run metadata as Information elements of the domain. Each grid also carries
// what ParaView shows as field data (grid-centred attributes, which hold numbers only): `step`,
// `time`, the run's numeric metadata, one label per named index value (`material=water` = 0,
// `kind=solid` = 1, `group=substrate` = 0) and one per single-line text entry of the metadata
// (`scene_name=tube_quick`, value 0: the name carries the text).
std::string xdmf_text(const std::vector<XdmfSnapshot>& snapshots, const RunInfo& info,
                      const SnapshotLegend& legend);

// `text` escaped for an XML attribute value (newlines and tabs as character references, so
// they survive attribute normalisation; characters XML 1.0 cannot carry become '?').
std::string xml_escape(const std::string& text);

}  // namespace capsph
