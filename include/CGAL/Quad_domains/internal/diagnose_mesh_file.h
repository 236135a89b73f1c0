// Diagnosis of mesh files that CGAL's readers reject or should not be handed: names the file,
// line and element at fault (non-finite coordinates, missing records, corrupt counts).
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_DIAGNOSE_MESH_FILE_H
#define CGAL_QUAD_DOMAINS_INTERNAL_DIAGNOSE_MESH_FILE_H

#include <CGAL/Quad_domains/check_quad_mesh.h>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

enum class Mesh_file_format { off, obj, ply };

inline const char* format_name(Mesh_file_format f)
{
  switch(f) {
  case Mesh_file_format::off: return "OFF";
  case Mesh_file_format::obj: return "OBJ";
  case Mesh_file_format::ply: return "PLY";
  }
  return "";
}

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

inline bool is_blank(std::string_view s)
{
  for(char c : s)
    if(!is_space(c)) return false;
  return true;
}

inline std::vector<std::string_view> split_tokens(std::string_view s)
{
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while(i < s.size()) {
    while(i < s.size() && is_space(s[i])) ++i;
    const std::size_t b = i;
    while(i < s.size() && !is_space(s[i])) ++i;
    if(i > b) tokens.push_back(s.substr(b, i - b));
  }
  return tokens;
}

// The lines of a text from some offset on, numbered from 1, with what follows
// `comment` cut off (pass '\0' to keep everything).
class Text_lines
{
public:
  Text_lines(const std::string& text, std::size_t begin, std::size_t first_line, char comment)
    : m_text(text), m_pos(begin), m_next_line(first_line), m_comment(comment)
  {}

  bool next(std::string_view& line, std::size_t& number)
  {
    if(m_pos >= m_text.size()) return false;
    std::size_t end = m_text.find('\n', m_pos);
    if(end == std::string::npos) end = m_text.size();
    line = std::string_view(m_text).substr(m_pos, end - m_pos);
    if(m_comment != '\0') {
      const std::size_t c = line.find(m_comment);
      if(c != std::string_view::npos) line = line.substr(0, c);
    }
    number = m_next_line++;
    m_pos = end + 1;
    return true;
  }

  // Offset of the line `next()` returns next.
  std::size_t position() const { return m_pos; }

  // The next line that holds something, or false at the end of the text.
  bool next_non_blank(std::string_view& line, std::size_t& number)
  {
    while(next(line, number))
      if(!is_blank(line)) return true;
    return false;
  }

private:
  const std::string& m_text;
  std::size_t m_pos;
  std::size_t m_next_line;
  char m_comment;
};

// Whitespace-separated tokens of a text from some offset on, with the line of each.
class Text_tokens
{
public:
  Text_tokens(const std::string& text, std::size_t begin, std::size_t first_line)
    : m_text(text), m_pos(begin), m_line(first_line)
  {}

  bool next(std::string_view& token, std::size_t& line)
  {
    while(m_pos < m_text.size() && is_space(m_text[m_pos])) {
      if(m_text[m_pos] == '\n') ++m_line;
      ++m_pos;
    }
    if(m_pos >= m_text.size()) return false;
    const std::size_t b = m_pos;
    while(m_pos < m_text.size() && !is_space(m_text[m_pos])) ++m_pos;
    token = std::string_view(m_text).substr(b, m_pos - b);
    line = m_line;
    return true;
  }

private:
  const std::string& m_text;
  std::size_t m_pos;
  std::size_t m_line;
};

enum class Number_class { finite, non_finite, not_a_number };

// How a coordinate token reads: overflow ("1e400", or beyond the float range
// for single precision) counts as non-finite, since that is what it becomes.
inline Number_class classify_number(std::string_view token, bool single_precision = false)
{
  if(!token.empty() && token[0] == '+') token.remove_prefix(1); // from_chars rejects '+'
  if(token.empty()) return Number_class::not_a_number;
  double value = 0;
  const char* end = token.data() + token.size();
  const std::from_chars_result r = std::from_chars(token.data(), end, value);
  if(r.ptr != end) return Number_class::not_a_number;
  if(r.ec == std::errc::result_out_of_range) {
    // Overflow or underflow; only overflow is a problem. strtod tells them apart.
    const std::string copy(token);
    return std::isinf(std::strtod(copy.c_str(), nullptr)) ? Number_class::non_finite : Number_class::finite;
  }
  if(r.ec != std::errc()) return Number_class::not_a_number;
  if(!std::isfinite(value)) return Number_class::non_finite;
  if(single_precision && std::fabs(value) > static_cast<double>(FLT_MAX)) return Number_class::non_finite;
  return Number_class::finite;
}

// A whole token as an integer; "3.0" is accepted as CGAL's OFF reader does.
inline bool parse_integer(std::string_view token, long long& value)
{
  if(!token.empty() && token[0] == '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  std::from_chars_result r = std::from_chars(token.data(), end, value);
  if(r.ec == std::errc() && r.ptr == end) return true;
  double d = 0;
  r = std::from_chars(token.data(), end, d);
  if(r.ec != std::errc() || r.ptr != end || !std::isfinite(d) || d != std::floor(d) || std::fabs(d) > 9e18)
    return false;
  value = static_cast<long long>(d);
  return true;
}

// File content as a message may show it: control characters escaped ('\0', '\t', '\x1b'),
// since printed raw they are invisible or drive the terminal.
inline std::string escaped(std::string_view s)
{
  static const char hex[] = "0123456789abcdef";
  std::string e;
  for(char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if(u >= 0x20 && u != 0x7f) { e += c; continue; }
    switch(c) {
    case '\0': e += "\\0"; break;
    case '\t': e += "\\t"; break;
    case '\r': e += "\\r"; break;
    case '\n': e += "\\n"; break;
    default: e += std::string("\\x") + hex[u >> 4] + hex[u & 15];
    }
  }
  return e;
}

inline std::string quoted(std::string_view s)
{
  // Long garbage (a binary file read as text) is cut short.
  std::string q = escaped(s.substr(0, 40));
  if(s.size() > 40) q += "...";
  return "'" + q + "'";
}

// Preferred over std::quoted, which argument-dependent lookup finds for a std::string.
inline std::string quoted(const std::string& s) { return quoted(std::string_view(s)); }

inline std::string at_line(const std::string& fname, std::size_t line)
{
  return fname + ":" + std::to_string(line) + ": ";
}

inline std::string declared(long long nv, long long nf)
{
  return "header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces";
}

// Checks the coordinate tokens of vertex `i`; true when they are fine.
inline bool diagnose_coordinates(const std::vector<std::string_view>& coordinates, std::size_t i,
                                 const std::string& where, bool single_precision, Input_report& report)
{
  for(std::string_view t : coordinates) {
    const Number_class c = classify_number(t, single_precision);
    if(c == Number_class::non_finite) {
      report.add_error(Input_issue_kind::non_finite_coordinate, i,
                       where + "vertex " + std::to_string(i) + " has a non-finite coordinate " + quoted(t));
      return false;
    }
    if(c == Number_class::not_a_number) {
      report.add_error(Input_issue_kind::unreadable_file, i,
                       where + "vertex " + std::to_string(i) + " has a coordinate " + quoted(t) +
                       " that is not a number");
      return false;
    }
  }
  return true;
}

inline void diagnose_face_index(long long index, std::size_t face, std::size_t nv, const std::string& where,
                                const std::string& written, Input_report& report)
{
  if(index >= 0 && static_cast<unsigned long long>(index) < nv) return;
  report.add_error(Input_issue_kind::missing_vertex, face,
                   where + "face " + std::to_string(face) + " references vertex " + std::to_string(index) + written +
                   ", but " + there_are(nv));
}

// ----------------------------------------------------------------------------
// OFF

struct Off_header
{
  bool parsed = false;
  bool binary = false;
  bool homogeneous = false;
  bool dimensional = false;
  long long vertices = 0;
  long long faces = 0;
  std::size_t data_begin = 0; // offset of the first line after the counts
  std::size_t data_line = 1;  // its line number
};

// CGAL 5.5.1 reads "NOFF" but not "N OFF": join the two words, keeping the
// line breaks between them so that line numbers stay right.
inline void join_split_noff_keyword(std::string& text)
{
  std::size_t i = 0;
  for(;;) {
    while(i < text.size() && is_space(text[i])) ++i;
    if(i < text.size() && text[i] == '#') {
      while(i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    break;
  }
  if(i + 1 >= text.size() || text[i] != 'N' || !is_space(text[i + 1])) return;
  std::size_t j = i + 1;
  while(j < text.size() && is_space(text[j])) ++j;
  if(text.compare(j, 3, "OFF") != 0 || (j + 3 < text.size() && !is_space(text[j + 3]))) return;
  const std::size_t breaks = static_cast<std::size_t>(std::count(text.data() + i, text.data() + j, '\n'));
  text.replace(i, j + 3 - i, "NOFF" + std::string(breaks, '\n'));
}

// Parses the keyword and counts; on failure adds an error and returns false.
inline bool parse_off_header(const std::string& fname, const std::string& text, Off_header& h, Input_report& report)
{
  // Header tokens may be spread over lines and mixed with comments.
  std::size_t pos = 0, line = 1;
  auto next_token = [&](std::string_view& token, std::size_t& token_line) {
    for(;;) {
      while(pos < text.size() && is_space(text[pos])) {
        if(text[pos] == '\n') ++line;
        ++pos;
      }
      if(pos < text.size() && text[pos] == '#') {
        while(pos < text.size() && text[pos] != '\n') ++pos;
        continue;
      }
      break;
    }
    if(pos >= text.size()) return false;
    const std::size_t b = pos;
    while(pos < text.size() && !is_space(text[pos]) && text[pos] != '#') ++pos;
    token = std::string_view(text).substr(b, pos - b);
    token_line = line;
    return true;
  };

  std::string_view keyword;
  std::size_t keyword_line = 1;
  if(!next_token(keyword, keyword_line)) {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element, fname + ": the file is empty");
    return false;
  }
  // [ST][C][N][4][n]OFF
  std::string_view k = keyword;
  if(k.substr(0, 2) == "ST") k.remove_prefix(2);
  if(k.substr(0, 1) == "C") k.remove_prefix(1);
  if(k.substr(0, 1) == "N") k.remove_prefix(1);
  if(k.substr(0, 1) == "4") { h.homogeneous = true; k.remove_prefix(1); }
  if(k.substr(0, 1) == "n") { h.dimensional = true; k.remove_prefix(1); }
  if(k != "OFF") {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                     at_line(fname, keyword_line) + "not an OFF file: expected an OFF header, found " + quoted(keyword));
    return false;
  }

  std::string_view token;
  std::size_t token_line = keyword_line;
  const std::size_t after_keyword = pos;
  if(next_token(token, token_line) && token == "BINARY") {
    h.binary = true;
    const std::size_t eol = text.find('\n', pos);
    h.data_begin = (eol == std::string::npos) ? text.size() : eol + 1;
    h.data_line = token_line + 1;
    const std::size_t ints = h.dimensional ? 4 : 3;
    if(text.size() - h.data_begin < 4 * ints) {
      report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                       fname + ": the binary OFF file ends inside its header");
      return false;
    }
    auto read_int32 = [&](std::size_t at) {
      std::uint32_t u = 0;
      for(std::size_t b = 0; b < 4; ++b) u = (u << 8) | static_cast<unsigned char>(text[at + b]);
      return static_cast<long long>(static_cast<std::int32_t>(u));
    };
    std::size_t at = h.data_begin + (h.dimensional ? 4 : 0);
    h.vertices = read_int32(at);
    h.faces = read_int32(at + 4);
    h.data_begin += 4 * ints;
  } else {
    pos = after_keyword;
    line = keyword_line;
    const char* names[] = {"dimension", "vertex count", "face count", "edge count"};
    long long counts[4] = {0, 0, 0, 0};
    for(int c = h.dimensional ? 0 : 1; c < 4; ++c) {
      if(!next_token(token, token_line)) {
        report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                         fname + ": the file ends inside the OFF header (no " + names[c] + ")");
        return false;
      }
      if(!parse_integer(token, counts[c])) {
        report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                         at_line(fname, token_line) + "expected the " + names[c] + " of the OFF header, found " +
                         quoted(token));
        return false;
      }
    }
    h.vertices = counts[1];
    h.faces = counts[2];
    const std::size_t eol = text.find('\n', pos);
    h.data_begin = (eol == std::string::npos) ? text.size() : eol + 1;
    h.data_line = token_line + 1;
  }
  if(h.vertices < 0 || h.faces < 0) {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                     fname + ": " + declared(h.vertices, h.faces) + ", a negative count");
    return false;
  }
  h.parsed = true;
  return true;
}

// Before handing the text to CGAL, which sizes its arrays from the header and
// each face from its first number: catch what the file cannot hold (a
// truncated file, a corrupt count that would make CGAL allocate gigabytes).
// False means "do not call CGAL"; diagnose_off() then says why, except for
// binary files, where the error is added here.
inline bool off_records_are_safe(const std::string& fname, const std::string& text, const Off_header& h,
                                 Input_report& report)
{
  if(h.dimensional) return true; // rare; left to CGAL
  if(h.binary) {
    // Lower bounds: 3 floats a vertex, one int a face.
    const unsigned long long per_vertex = h.homogeneous ? 16 : 12, per_face = 4;
    const unsigned long long needed = per_vertex * static_cast<unsigned long long>(h.vertices) +
                                      per_face * static_cast<unsigned long long>(h.faces);
    const std::size_t have = text.size() - h.data_begin;
    if(needed <= have) return true;
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                     fname + ": " + declared(h.vertices, h.faces) + " but the binary file holds only " +
                     std::to_string(have) + " bytes of data");
    return false;
  }
  // CGAL reads one vertex, then one face, per line.
  Text_lines lines(text, h.data_begin, h.data_line, '#');
  std::string_view l;
  std::size_t number = 0;
  const unsigned long long nv = static_cast<unsigned long long>(h.vertices);
  const unsigned long long wanted = nv + static_cast<unsigned long long>(h.faces);
  for(unsigned long long n = 0; n < wanted; ++n) {
    if(!lines.next_non_blank(l, number)) return false;
    if(n < nv) continue;
    // A face line: its size must be a count of the indices that follow, and those must be
    // integers of at least 0 (CGAL casts a negative one to an unsigned index).
    std::vector<std::string_view> t;
    std::size_t i = 0;
    while(i < l.size()) {
      while(i < l.size() && is_space(l[i])) ++i;
      const std::size_t b = i;
      while(i < l.size() && !is_space(l[i])) ++i;
      if(i == b) break;
      t.push_back(l.substr(b, i - b));
    }
    long long size = 0;
    if(t.empty() || !parse_integer(t[0], size) || size < 0 || static_cast<unsigned long long>(size) >= t.size()) return false;
    for(std::size_t k = 1; k <= static_cast<std::size_t>(size); ++k) {
      long long index = 0;
      if(!parse_integer(t[k], index) || index < 0) return false;
    }
  }
  return true;
}

// Walks the records of an ASCII OFF file and reports what CGAL's reader
// would stumble on: bad coordinates, bad indices, missing records.
inline void diagnose_off(const std::string& fname, const std::string& text, const Off_header& h,
                         Input_report& report)
{
  if(!h.parsed || h.binary || h.dimensional) return;
  const std::size_t nv = static_cast<std::size_t>(h.vertices), nf = static_cast<std::size_t>(h.faces);
  const std::size_t dimension = h.homogeneous ? 4 : 3;
  Text_lines lines(text, h.data_begin, h.data_line, '#');
  std::string_view l;
  std::size_t number = 0;
  for(std::size_t i = 0; i < nv; ++i) {
    if(!lines.next_non_blank(l, number)) {
      report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                       fname + ": " + declared(h.vertices, h.faces) + " but the file ends after " +
                       std::to_string(i) + " vertex lines");
      return;
    }
    std::vector<std::string_view> t = split_tokens(l);
    if(t.size() < dimension) {
      report.add_error(Input_issue_kind::unreadable_file, i,
                       at_line(fname, number) + "vertex " + std::to_string(i) + " has " + std::to_string(t.size()) +
                       " coordinates, expected " + std::to_string(dimension));
      continue;
    }
    t.resize(dimension);
    diagnose_coordinates(t, i, at_line(fname, number), false, report);
  }
  for(std::size_t j = 0; j < nf; ++j) {
    if(!lines.next_non_blank(l, number)) {
      report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                       fname + ": " + declared(h.vertices, h.faces) + " but the file ends after " +
                       std::to_string(j) + " face lines");
      return;
    }
    const std::vector<std::string_view> t = split_tokens(l);
    const std::string where = at_line(fname, number);
    long long size = 0;
    if(!parse_integer(t[0], size) || size < 0) {
      report.add_error(Input_issue_kind::unreadable_file, j,
                       where + "face " + std::to_string(j) + " starts with " + quoted(t[0]) +
                       ", which is not a vertex count");
      continue;
    }
    if(t.size() < static_cast<std::size_t>(size) + 1) {
      report.add_error(Input_issue_kind::unreadable_file, j,
                       where + "face " + std::to_string(j) + " declares " + std::to_string(size) +
                       " vertices but lists " + std::to_string(t.size() - 1));
      continue;
    }
    for(std::size_t c = 1; c <= static_cast<std::size_t>(size); ++c) {
      long long index = 0;
      if(!parse_integer(t[c], index)) {
        report.add_error(Input_issue_kind::unreadable_file, j,
                         where + "face " + std::to_string(j) + " has a vertex index " + quoted(t[c]) +
                         " that is not an integer");
        break;
      }
      diagnose_face_index(index, j, nv, where, "", report);
    }
  }
}

// ----------------------------------------------------------------------------
// OBJ

// What a reader skipped that holds no geometry we use, for the one warning naming it.
struct Ignored_content
{
  std::vector<std::pair<std::string, std::size_t> > statements; // OBJ keywords, in order of first use
  std::size_t trailing_nul_bytes = 0;
  std::size_t trailing_blank_lines = 0;
  std::size_t carriage_returns = 0; // of CRLF line ends
  std::size_t tabs = 0;

  void add_statement(std::string_view keyword)
  {
    for(auto& s : statements)
      if(s.first == keyword) { ++s.second; return; }
    statements.emplace_back(std::string(keyword), 1);
  }

  bool empty() const
  {
    return statements.empty() && trailing_nul_bytes == 0 && trailing_blank_lines == 0 && carriage_returns == 0 &&
           tabs == 0;
  }

  // "3 'vt', 1 'usemtl', 2 trailing NUL bytes"
  std::string summary() const
  {
    std::string list;
    auto add = [&](std::size_t n, const std::string& one, const std::string& many) {
      if(n == 0) return;
      list += (list.empty() ? "" : ", ") + std::to_string(n) + " " + (n == 1 ? one : many);
    };
    for(const auto& s : statements) add(s.second, quoted(s.first), quoted(s.first));
    add(trailing_nul_bytes, "trailing NUL byte", "trailing NUL bytes");
    add(trailing_blank_lines, "trailing blank line", "trailing blank lines");
    add(carriage_returns, "carriage return (a CRLF line end)", "carriage returns (CRLF line ends)");
    add(tabs, "tab (read as a space)", "tabs (read as spaces)");
    return list;
  }
};

// Cuts the run of whitespace and NUL bytes that ends a text file down to one line break,
// counting the NUL bytes and (when asked) the blank lines in it: editors and exporters leave
// them, MeshLab and Blender read past them, CGAL's OBJ reader fails on a line holding a NUL.
inline void cut_trailing_junk(std::string& text, bool count_blank_lines, Ignored_content& ignored)
{
  std::size_t end = text.size();
  while(end > 0 && (is_space(text[end - 1]) || text[end - 1] == '\0')) --end;
  if(end == text.size()) return;
  const std::string_view junk = std::string_view(text).substr(end);
  ignored.trailing_nul_bytes += static_cast<std::size_t>(std::count(junk.begin(), junk.end(), '\0'));
  // Lines after the one the last record ends: blank unless they hold a NUL.
  const std::size_t first_break = junk.find('\n');
  for(std::size_t b = first_break; count_blank_lines && b != std::string_view::npos && b + 1 < junk.size();) {
    const std::size_t e = junk.find('\n', b + 1);
    const std::string_view line = junk.substr(b + 1, (e == std::string_view::npos ? junk.size() : e) - b - 1);
    if(line.find('\0') == std::string_view::npos) ++ignored.trailing_blank_lines;
    b = e;
  }
  text.resize(end);
  if(end > 0) text += '\n';
}

// The OBJ statements without geometry we use: faces and vertices only are read. CGAL 5.5.1's
// reader skips the other keywords too, but fails on 'l' and 'maplib'.
inline bool is_ignored_obj_statement(std::string_view s)
{
  static const char* const known[] = {
    "vt", "vn", "vp", "l", "p", "o", "g", "s", "mg", "usemtl", "mtllib", "maplib", "usemap", "bevel", "c_interp",
    "d_interp", "lod", "shadow_obj", "trace_obj", "ctech", "stech", "cstype", "deg", "bmat", "step", "curv", "curv2",
    "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con", "surf_1", "q0_1", "q1_1", "curv2d_1", "surf_2",
    "q0_2", "q1_2", "curv2d_2", "bsp", "bzp", "cdc", "cdp", "res"};
  for(const char* k : known)
    if(s == k) return true;
  return false;
}

// The text CGAL's OBJ reader is given: CRLF line ends as LF, tabs as spaces (the reader skips
// from one face index to the next space, so a tab-separated face would lose vertices), trailing
// junk cut, ignored statements blanked. Lines keep their numbers, tokens their spelling, so that
// diagnose_obj() can walk this text and name the lines of the file.
inline std::string clean_obj_text(const std::string& text, Ignored_content& ignored)
{
  std::string clean;
  clean.reserve(text.size() + 1);
  for(std::size_t i = 0; i < text.size(); ++i) {
    if(text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') { ++ignored.carriage_returns; continue; }
    if(text[i] == '\t') { ++ignored.tabs; clean += ' '; continue; }
    clean += text[i];
  }
  cut_trailing_junk(clean, true, ignored);
  for(std::size_t b = 0; b < clean.size();) {
    std::size_t e = clean.find('\n', b);
    if(e == std::string::npos) e = clean.size();
    std::size_t k = b;
    while(k < e && is_space(clean[k])) ++k;
    std::size_t k_end = k;
    while(k_end < e && !is_space(clean[k_end]) && clean[k_end] != '#') ++k_end;
    const std::string_view keyword = std::string_view(clean).substr(k, k_end - k);
    if(is_ignored_obj_statement(keyword)) {
      ignored.add_statement(keyword);
      std::fill(clean.begin() + std::ptrdiff_t(b), clean.begin() + std::ptrdiff_t(e), ' ');
    }
    b = e + 1;
  }
  return clean;
}

inline void diagnose_obj(const std::string& fname, const std::string& text, Input_report& report)
{
  std::size_t nv = 0, nf = 0;
  {
    Text_lines lines(text, 0, 1, '#');
    std::string_view l;
    std::size_t number = 0;
    while(lines.next(l, number)) {
      const std::vector<std::string_view> t = split_tokens(l);
      if(t.empty()) continue;
      if(t[0] == "v") ++nv;
      else if(t[0] == "f") ++nf;
    }
  }
  if(nf == 0) {
    report.add_error(Input_issue_kind::empty_mesh, Input_issue::no_element,
                     fname + ": the mesh has no faces" + (nv == 0 ? " and no vertices" : ""));
    return;
  }
  Text_lines lines(text, 0, 1, '#');
  std::string_view l;
  std::size_t number = 0, vertex = 0, face = 0;
  std::string unknown; // only worth saying when nothing else explains the failure
  while(lines.next(l, number)) {
    const std::vector<std::string_view> t = split_tokens(l);
    if(t.empty()) continue;
    const std::string where = at_line(fname, number);
    if(t[0] == "v") {
      if(t.size() < 4)
        report.add_error(Input_issue_kind::unreadable_file, vertex,
                         where + "vertex " + std::to_string(vertex) + " has " + std::to_string(t.size() - 1) +
                         " coordinates, expected 3");
      else
        diagnose_coordinates({t[1], t[2], t[3]}, vertex, where, false, report);
      ++vertex;
    } else if(t[0] == "f") {
      for(std::size_t c = 1; c < t.size(); ++c) {
        const std::string_view written = t[c].substr(0, t[c].find('/')); // "v/vt/vn"
        long long i = 0;
        if(!parse_integer(written, i)) {
          report.add_error(Input_issue_kind::unreadable_file, face,
                           where + "face " + std::to_string(face) + " has a vertex index " + quoted(t[c]) +
                           " that is not an integer");
          break;
        }
        // 1-based, or relative to the vertices read so far when negative.
        const long long index = (i > 0) ? i - 1 : static_cast<long long>(vertex) + i;
        if(i == 0)
          report.add_error(Input_issue_kind::missing_vertex, face,
                           where + "face " + std::to_string(face) + " references vertex 0, which does not exist" +
                           " in OBJ (indices start at 1)");
        else
          diagnose_face_index(index, face, nv, where, " (written " + std::string(written) + " in the file)", report);
      }
      ++face;
    } else if(unknown.empty() && !is_ignored_obj_statement(t[0])) {
      unknown = where + "unsupported OBJ statement " + quoted(t[0]);
    }
  }
  if(!report.has_errors() && !unknown.empty())
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element, unknown);
}

// ----------------------------------------------------------------------------
// PLY

// The size in bytes of a PLY scalar type; 0 for a type PLY does not have.
inline std::size_t ply_type_size(const std::string& type)
{
  if(type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if(type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if(type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" || type == "float32") return 4;
  if(type == "double" || type == "float64") return 8;
  return 0;
}

// The list of a PLY face's vertex indices, under either of its usual names.
inline bool is_face_index_list(const std::string& element, const std::string& property)
{
  return (element == "face" || element == "faces") && (property == "vertex_indices" || property == "vertex_index");
}

// Walks the records of a binary PLY file from `begin`, as its header declares them: every record
// must be in the file and every list no longer than what is left of it (CGAL sizes a list from
// its count before reading it, so a corrupt count could ask for gigabytes).
template <class Element>
void diagnose_binary_ply_records(const std::string& fname, const std::string& text, std::size_t begin,
                                 const std::vector<Element>& elements, Input_report& report)
{
  const bool big_endian = text.find("binary_big_endian") < begin;
  std::size_t at = (std::min)(begin, text.size()); // past the end when the file ends on its end_header line
  std::size_t vertex_count = 0;
  for(const Element& e : elements)
    if(e.name == "vertex") vertex_count = static_cast<std::size_t>(e.count);
  auto unsigned_value = [&](std::size_t size) {
    unsigned long long x = 0;
    for(std::size_t b = 0; b < size; ++b) {
      const unsigned long long byte = static_cast<unsigned char>(text[at + (big_endian ? b : size - 1 - b)]);
      x = (x << 8) | byte;
    }
    return x;
  };
  for(const Element& e : elements) {
    for(const auto& p : e.properties)
      for(const std::string& type : {p.list ? p.count_type : p.type, p.type})
        if(ply_type_size(type) == 0) {
          report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                           fname + ": the property " + quoted(p.name) + " of " + quoted(e.name) +
                           " has the unknown type " + quoted(type));
          return;
        }
    for(long long item = 0; item < e.count; ++item) {
      for(const auto& p : e.properties) {
        const std::size_t size = ply_type_size(p.list ? p.count_type : p.type);
        if(text.size() - at < size) {
          report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                           fname + ": the file ends inside " + escaped(e.name) + " " + std::to_string(item) + " of the " +
                           std::to_string(e.count) + " its header declares");
          return;
        }
        if(!p.list) {
          at += size;
          continue;
        }
        unsigned long long count = unsigned_value(size);
        const bool is_signed = p.count_type[0] != 'u';
        if(is_signed && (count >> (8 * size - 1)) != 0) {
          report.add_error(Input_issue_kind::unreadable_file, static_cast<std::size_t>(item),
                           fname + ": " + escaped(e.name) + " " + std::to_string(item) + " has a negative list size");
          return;
        }
        at += size;
        const std::size_t item_size = ply_type_size(p.type);
        if(count > (text.size() - at) / item_size) {
          report.add_error(Input_issue_kind::unreadable_file, static_cast<std::size_t>(item),
                           fname + ": the file ends inside " + escaped(e.name) + " " + std::to_string(item) + " of the " +
                           std::to_string(e.count) + " its header declares (a list of " + std::to_string(count) + " values)");
          return;
        }
        if(is_face_index_list(e.name, p.name)) {
          const bool signed_values = p.type[0] != 'u';
          for(unsigned long long k = 0; k < count; ++k, at += item_size) {
            unsigned long long v = unsigned_value(item_size);
            long long index = static_cast<long long>(v);
            if(signed_values && item_size < 8 && (v >> (8 * item_size - 1)) != 0)
              index = static_cast<long long>(v) - (1ll << (8 * item_size)); // two's complement
            else if(!signed_values && v > static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
              index = std::numeric_limits<long long>::max();
            diagnose_face_index(index, static_cast<std::size_t>(item), vertex_count, fname + ": ", "", report);
          }
          continue;
        }
        at += std::size_t(count) * item_size;
      }
    }
  }
}

inline void diagnose_ply(const std::string& fname, const std::string& text, Input_report& report)
{
  struct Property
  {
    bool list;
    bool single_precision;
    std::string name;
    std::string count_type, type; // count_type: of a list's size
  };
  struct Element
  {
    std::string name;
    long long count;
    std::vector<Property> properties;
  };
  std::vector<Element> elements;
  Text_lines lines(text, 0, 1, '\0');
  std::string_view l;
  std::size_t number = 0;
  if(!lines.next(l, number) || split_tokens(l).size() != 1 || split_tokens(l)[0] != "ply") {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                     fname + ":1: not a PLY file: the first line is not 'ply'");
    return;
  }
  bool ascii = false, ended = false;
  while(!ended && lines.next(l, number)) {
    const std::vector<std::string_view> t = split_tokens(l);
    if(t.empty()) continue;
    if(t[0] == "format") ascii = (t.size() > 1 && t[1] == "ascii");
    else if(t[0] == "element" && t.size() >= 3) {
      long long count = 0;
      if(!parse_integer(t[2], count) || count < 0) {
        report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                         at_line(fname, number) + "bad element count " + quoted(t[2]));
        return;
      }
      elements.push_back(Element{std::string(t[1]), count, {}});
    } else if(t[0] == "property") {
      // CGAL's reader gives a property outside any element to a null element (and crashes).
      if(elements.empty() || t.size() < 3 || (t[1] == "list" && t.size() < 5)) {
        report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                         at_line(fname, number) + (elements.empty() ? "a property before any element"
                                                                    : "a property line without a type and a name"));
        return;
      }
      const bool list = (t[1] == "list");
      const std::string_view type = list ? t[3] : t[1];
      elements.back().properties.push_back(Property{list, type == "float" || type == "float32", std::string(t.back()),
                                                    list ? std::string(t[2]) : std::string(), std::string(type)});
    } else if(t[0] == "end_header") ended = true;
  }
  if(!ended) {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                     fname + ": the PLY header has no end_header line");
    return;
  }
  if(!ascii) {
    diagnose_binary_ply_records(fname, text, lines.position(), elements, report);
    return;
  }

  long long nv = 0, nf = 0;
  for(const Element& e : elements) {
    if(e.name == "vertex" || e.name == "vertices") nv = e.count;
    if(e.name == "face" || e.name == "faces") nf = e.count;
  }
  // ASCII PLY records are whitespace-separated values, whatever the line breaks.
  Text_tokens tokens(text, lines.position(), number + 1);
  std::string_view token;
  std::size_t token_line = number;
  for(const Element& e : elements) {
    const bool is_vertex = (e.name == "vertex" || e.name == "vertices");
    const bool is_face = (e.name == "face" || e.name == "faces");
    for(long long item = 0; item < e.count; ++item) {
      const std::size_t i = static_cast<std::size_t>(item);
      std::vector<std::string_view> coordinates;
      bool single_precision = false;
      std::size_t first_line = 0;
      for(const Property& p : e.properties) {
        if(!tokens.next(token, token_line)) {
          const std::string what = is_vertex ? "vertices" : is_face ? "faces" : quoted(e.name) + " items";
          report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                           fname + ": " + declared(nv, nf) + " but the file ends after " + std::to_string(item) +
                           " " + what);
          return;
        }
        if(first_line == 0) first_line = token_line;
        if(!p.list) {
          if(is_vertex && (p.name == "x" || p.name == "y" || p.name == "z")) {
            coordinates.push_back(token);
            single_precision = single_precision || p.single_precision;
          }
          continue;
        }
        long long size = 0;
        if(!parse_integer(token, size) || size < 0) {
          report.add_error(Input_issue_kind::unreadable_file, i,
                           at_line(fname, token_line) + escaped(e.name) + " " + std::to_string(i) + " has a list size " +
                           quoted(token) + " that is not a count");
          return;
        }
        const bool indices = is_face_index_list(e.name, p.name);
        for(long long c = 0; c < size; ++c) {
          if(!tokens.next(token, token_line)) {
            report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                             fname + ": " + declared(nv, nf) + " but the file ends inside " + escaped(e.name) + " " +
                             std::to_string(i));
            return;
          }
          if(!indices) continue;
          long long index = 0;
          if(!parse_integer(token, index))
            report.add_error(Input_issue_kind::unreadable_file, i,
                             at_line(fname, token_line) + "face " + std::to_string(i) + " has a vertex index " +
                             quoted(token) + " that is not an integer");
          else
            diagnose_face_index(index, i, static_cast<std::size_t>(nv), at_line(fname, token_line), "", report);
        }
      }
      if(is_vertex)
        diagnose_coordinates(coordinates, i, at_line(fname, first_line), single_precision, report);
    }
  }
}

// Whether the header says "format ascii": only then may trailing NUL bytes be junk.
inline bool ply_format_is_ascii(const std::string& text)
{
  Text_lines lines(text, 0, 1, '\0');
  std::string_view l;
  std::size_t number = 0;
  while(lines.next(l, number)) {
    const std::vector<std::string_view> t = split_tokens(l);
    if(t.empty()) continue;
    if(t[0] == "end_header") break;
    if(t[0] == "format") return t.size() > 1 && t[1] == "ascii";
  }
  return false;
}

// Whether CGAL's reader must not see the file before diagnose_ply() has: CGAL sizes each list
// from its count, so with counts wider than a byte (ASCII) or any binary count a corrupt file
// could ask for gigabytes; it reads as many records as an element declares, there or not; and
// it crashes on a property before any element.
inline bool ply_needs_diagnosis_first(const std::string& text)
{
  Text_lines lines(text, 0, 1, '\0');
  std::string_view l;
  std::size_t number = 0;
  bool ascii = false, wide = false, element = false;
  while(lines.next(l, number)) {
    const std::vector<std::string_view> t = split_tokens(l);
    if(t.empty()) continue;
    if(t[0] == "end_header") break;
    if(t[0] == "format") ascii = (t.size() > 1 && t[1] == "ascii");
    if(t[0] == "element") {
      element = true;
      // A negative count or one beyond what the file could hold: CGAL's reader would go on
      // reading records that are not there.
      long long count = 0;
      if(t.size() < 3 || !parse_integer(t[2], count) || count < 0 || static_cast<unsigned long long>(count) > text.size())
        return true;
    }
    if(t[0] == "property" && !element) return true;
    if(t[0] == "property" && t.size() > 2 && t[1] == "list")
      wide = wide || !(t[2] == "uchar" || t[2] == "uint8" || t[2] == "char" || t[2] == "int8");
  }
  return !ascii || wide;
}

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
