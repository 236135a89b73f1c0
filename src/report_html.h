// The tool's visual report (`simplify --report`): one self-contained HTML page, with three.js
// inlined, that shows like the paper's Fig. 1 the input's separatrices, the simplified graph
// with its patches coloured and the remesh coloured by rectangle, side by side under one
// camera; a drawing of the domain's rectangles with their sizes; and the summary numbers.
#ifndef QUAD_DOMAINS_TOOL_REPORT_HTML_H
#define QUAD_DOMAINS_TOOL_REPORT_HTML_H

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace quad_domains_tool {

// A quad mesh: three coordinates per vertex, four vertex indices per quad, a group per quad
// (its patch or its rectangle, which picks its colour).
struct Report_mesh
{
  std::vector<double> points;
  std::vector<std::uint32_t> quads;
  std::vector<std::uint32_t> groups;
};

struct Report_data
{
  std::string title;
  Report_mesh input;                                // grouped by patch of the simplified graph
  std::vector<std::vector<std::uint32_t>> before;    // the input's separatrices, as vertex chains
  std::vector<std::vector<std::uint32_t>> after;     // the simplified graph's
  Report_mesh remesh;                               // grouped by rectangle; empty without a domain
  std::vector<std::array<std::size_t, 2>> rectangles; // width and height of each rectangle
  std::vector<double> strain; // per rectangle, the larger of its opposite-side ratios
  std::vector<std::pair<std::string, std::string>> summary; // rows of the summary table
};

// Writes the page. Built only with the CMake option QUAD_DOMAINS_REPORT (which defines
// QUAD_DOMAINS_WITH_REPORT), that fetches three.js with npm to embed it.
void write_report_html(std::ostream& os, const Report_data& data);

} // namespace quad_domains_tool

#endif
