#include "output/xdmf.hpp"

#include <cstdio>
#include <type_traits>

namespace capsph {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += "&#9;";
        break;
      default:
        out += (c < 0x20) ? '?' : ch;
    }
  }
  return out;
}

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

void append_data_item(std::string& out, const std::string& dimensions, bool integer,
                      const std::string& reference) {
  out += "          <DataItem Dimensions=\"" + dimensions + "\" NumberType=\"" +
         (integer ? "Int\" Precision=\"4\"" : "Float\" Precision=\"8\"") + " Format=\"HDF\">" +
         xml_escape(reference) + "</DataItem>\n";
}

// One value of ParaView's field data: a grid-centred attribute with its value inline.
void append_field_data(std::string& out, const std::string& name, const char* number_type,
                       int precision, const std::string& value) {
  out += "        <Attribute Name=\"" + xml_escape(name) +
         "\" AttributeType=\"Scalar\" Center=\"Grid\">\n"
         "          <DataItem Dimensions=\"1\" NumberType=\"" +
         number_type + "\" Precision=\"" + std::to_string(precision) + "\" Format=\"XML\">" +
         value +
         "</DataItem>\n"
         "        </Attribute>\n";
}

// The field data every grid of a run shares: numeric metadata, the legend, one-line texts.
std::string shared_field_data(const RunInfo& info, const SnapshotLegend& legend) {
  std::string out;
  visit_run_info(info, [&out](const char* key, const auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>) {
      // Long or multi-line texts (the scene, the parameters) stay in the Information elements.
      if (value.find('\n') == std::string::npos && value.size() <= 200)
        append_field_data(out, std::string(key) + "=" + value, "Int", 4, "0");
    } else {
      append_field_data(out, key, "Int", 4, std::to_string(value));
    }
  });
  for (const auto& [field, names] : legend_entries(legend))
    for (std::size_t k = 0; k < names.size(); ++k)
      append_field_data(out, field + "=" + names[k], "Int", 4, std::to_string(k));
  return out;
}

}  // namespace

std::string xdmf_text(const std::vector<XdmfSnapshot>& snapshots, const RunInfo& info,
                      const SnapshotLegend& legend) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<!-- capsph particle snapshots (docs/output_format.md); open this file in ParaView -->\n"
      "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      "  <Domain>\n";
  visit_run_info(info, [&out](const char* key, const auto& value) {
    std::string text;
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>)
      text = value;
    else
      text = std::to_string(value);
    out += "    <Information Name=\"capsph." + std::string(key) + "\" Value=\"" + xml_escape(text) +
           "\"/>\n";
  });
  out += "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  const std::string shared = shared_field_data(info, legend);
  for (const XdmfSnapshot& s : snapshots) {
    const std::string n = std::to_string(s.particles);
    std::string grid_name = s.file.substr(s.file.find_last_of('/') + 1);
    grid_name = grid_name.substr(0, grid_name.rfind(".h5"));
    out += "      <Grid Name=\"" + xml_escape(grid_name) + "\" GridType=\"Uniform\">\n";
    out += "        <Time Value=\"" + number(s.time) + "\"/>\n";
    out += "        <Information Name=\"capsph.step\" Value=\"" + std::to_string(s.step) + "\"/>\n";
    // One vertex cell per particle, so every reader makes cells ParaView can draw and pick.
    out += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
           "\" NodesPerElement=\"1\">\n";
    append_data_item(out, n, true, s.file + ":" + s.vertices);
    out += "        </Topology>\n";
    out += "        <Geometry GeometryType=\"XYZ\">\n";
    append_data_item(out, n + " 3", false, s.file + ":" + s.coordinates);
    out += "        </Geometry>\n";
    for (const XdmfField& f : s.fields) {
      const bool vector = f.components == 3;
      out += "        <Attribute Name=\"" + xml_escape(f.name) + "\" AttributeType=\"" +
             (vector ? "Vector" : "Scalar") + "\" Center=\"Node\">\n";
      append_data_item(out, vector ? n + " 3" : n, f.integer, s.file + ":" + f.dataset);
      out += "        </Attribute>\n";
    }
    append_field_data(out, "step", "Int", 8, std::to_string(s.step));
    append_field_data(out, "time", "Float", 8, number(s.time));
    out += shared;
    out += "      </Grid>\n";
  }
  out += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return out;
}

}  // namespace capsph
