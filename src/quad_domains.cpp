// quad_domains: the command-line tool of the Quad_domains package.
//
// Exit codes: 0 success, 1 failure (e.g. an output cannot be written), 2 bad input or usage;
// every error is one line on stderr.

#include "report_html.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/simplify_quad_domain.h>

#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>
#include <CGAL/Quad_domains/write_separatrices_OBJ.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace {

namespace QD = CGAL::Quad_domains;
namespace fs = std::filesystem;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef QD::Separatrix_graph<Mesh> Graph;

// Exit code 2: the user's input or command line is wrong.
struct Bad_usage : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

const char* const main_help =
    "usage: quad_domains COMMAND [ARGS]\n"
    "\n"
    "Simple quad domains for field-aligned mesh parametrization (Tarini et al. 2011).\n"
    "\n"
    "commands:\n"
    "  stats INPUT [--json]          counts of the separatrix graph of a quad mesh\n"
    "  graph INPUT -o FILE.obj       the separatrices as OBJ polylines over the input's vertices\n"
    "  simplify INPUT -o DIR [...]   the whole pipeline: simplify the separatrix graph (Sec. 3),\n"
    "                                build the domain, parametrize and remesh (Sec. 4); writes\n"
    "                                DIR/summary.json, separatrices_before.obj, separatrices_after.obj,\n"
    "                                patches.ply, domain.json, parametrization.csv, remesh.obj\n"
    "  generate KIND [ARGS] -o FILE  write a procedural quad mesh (twisted-cube, helical-torus, grid)\n"
    "  demo [-o DIR]                 run the pipeline on a generated mesh (default DIR: out/demo)\n"
    "\n"
    "INPUT and FILE are OFF, OBJ or PLY, chosen by extension.\n"
    "Run 'quad_domains COMMAND --help' for the options of a command.\n"
    "Exit codes: 0 success, 1 failure, 2 bad input or usage.\n";

const std::map<std::string, std::string> command_help = {
    {"stats",
     "usage: quad_domains stats INPUT [--json]\n"
     "  Reads the quad mesh INPUT, checks it, extracts its graph of separatrices and prints:\n"
     "  vertices, faces, components, genus, singular nodes by valence, separatrices, their total\n"
     "  length in edges, crossings, patches, rectangular patches (disk, 4 corners, no singular\n"
     "  vertex inside) and the floor S + A - 2c + 2g (A: the anchor node of each torus without\n"
     "  singular vertices).\n"
     "  --json   print one JSON object instead of a table\n"},
    {"graph",
     "usage: quad_domains graph INPUT -o FILE.obj\n"
     "  Writes the input's vertices as 'v' lines in input order, then one 'l' line per\n"
     "  separatrix with its 1-based vertex indices from one port to the other.\n"
     "  -o FILE.obj   output file (required)\n"},
    {"simplify",
     "usage: quad_domains simplify INPUT -o DIR [OPTIONS]\n"
     "  Extracts the separatrix graph of the quad mesh INPUT, simplifies it by cycles of moves\n"
     "  (Tarini et al. 2011, Sec. 3), builds the domain of integer rectangles, parametrizes the mesh\n"
     "  over it and remeshes it (Sec. 4). Writes into DIR:\n"
     "    summary.json              counts, energy and drift before and after, search statistics,\n"
     "                              remesh quality, seconds per stage\n"
     "    separatrices_before.obj   the input's vertices, then one 'l' line per separatrix (port to port)\n"
     "    separatrices_after.obj    the same for the simplified graph\n"
     "    patches.ply               the input mesh with a per-face patch id and colour\n"
     "    domain.json               the rectangles, their integer sizes, the gluing of their sides, their\n"
     "                              opposite-side ratios, and each side class's size and spread\n"
     "    parametrization.csv       per input vertex (0-based): rectangle, u, v\n"
     "    remesh.obj                the quad remesh\n"
     "  The last three need every patch of the simplified graph to be a rectangle.\n"
     "  --edge-length L       target edge length of the remesh (default: the input's mean edge length)\n"
     "  --sizing FIT          shapes (default) or lengths: one length per class of sides that must be\n"
     "                        equal, fitted to the rectangles' shapes, or the paper's mean of the sides\n"
     "  --k K                 drift weight of the energy k * drift + extension (default 5)\n"
     "  --features MODE       none (default), freeze or snap. freeze: separatrices on creases are never\n"
     "                        deleted; snap: they may be (Sec. 3.7). With both, the smoothing pulls\n"
     "                        every crease edge near a rectangle side and along it onto the side (Sec. 4.5)\n"
     "  --crease-angle DEG    creases are edges with a dihedral angle above DEG (default 30 with\n"
     "                        --features freeze or snap; creases are not computed otherwise)\n"
     "  --snap-distance D     how far from a side (in quads of the remesh) a crease edge is pulled\n"
     "                        onto it (default 1)\n"
     "  --aspect-weight W     in [0, 1]: how much the smoothing prices a stretched triangle beside a\n"
     "                        sheared one (default 1, the paper's conformal energy; 0.5 squares the\n"
     "                        quads of strained layouts better, see the manual)\n"
     "  --no-unfold           keep every sample of the remesh at its integer point, even where four of\n"
     "                        them make a folded quad (by default such samples move a little to unfold it)\n"
     "  --moves-per-cycle N   moves the search of one cycle may make before giving up (default 200;\n"
     "                        doubled, up to 8 times, while the first scan finds no cycle for want of moves)\n"
     "  --max-class-spread S  refuse a cycle after which the sides that the sizing ties into one class run\n"
     "                        along numbers of input edges more than S times apart (equal on the input's\n"
     "                        layout); fewer patches, squarer quads (default: inf, the paper's search; see\n"
     "                        the manual)\n"
     "  --max-moves N         budget of moves for the whole run (default: none)\n"
     "  --time-limit S        budget of seconds for the simplification (default: none)\n"
     "  --opening-scan MODE   restart (default) or resume: where the next cycle's opening scan starts\n"
     "  --threads N           1, or 2 to run the two path searches of each step side by side (default:\n"
     "                        2 on a machine with two cores or more); the result is the same\n"
     "  --quiet               no progress on stderr\n"
     "  --report              also write DIR/report.html: one page, to open offline in a browser, with\n"
     "                        the input's separatrices, the simplified graph's patches and the remesh\n"
     "                        side by side under one camera, the domain's rectangles and the numbers\n"},
    {"generate",
     "usage: quad_domains generate KIND [ARGS] -o FILE\n"
     "  twisted-cube [--size N] [--twist K]\n"
     "      surface of an N x N x N grid cube, upper half turned by K grid steps along the belt\n"
     "      (defaults: N = 8, K = 1); 8 singularities of valence 3\n"
     "  helical-torus [--u U] [--v V] [--shift S] [--collapse I,J ...]\n"
     "      U x V torus grid whose rows wrap with a shift of S rows; each --collapse I,J merges\n"
     "      the diagonal of quad (I, J) (valence 6 plus two of valence 3)\n"
     "      (defaults: U = 24, V = 16, S = 5, one collapse at 3,3)\n"
     "  grid [--nx NX] [--ny NY] [--hole I,J ...]\n"
     "      flat NX x NY grid of unit quads without the quads listed as holes: a mesh with\n"
     "      boundaries (defaults: NX = NY = 5, one hole at 2,2)\n"
     "  -o FILE   output mesh, OFF, OBJ or PLY by extension (required)\n"},
    {"demo",
     "usage: quad_domains demo [-o DIR]\n"
     "  Generates a twisted cube (N = 8, K = 1), simplifies its separatrix graph and writes\n"
     "  DIR/twisted_cube.off and the outputs of 'simplify --report' into DIR (default DIR: out/demo).\n"},
};

// Command line: positional arguments, options with a value, and flags.
class Arguments
{
public:
  Arguments(int argc, char** argv, int first, const std::vector<std::string>& valued,
            const std::vector<std::string>& flags)
  {
    for(int i = first; i < argc; ++i) {
      std::string a = argv[i];
      if(a.size() > 1 && a[0] == '-' && !is_number(a)) {
        std::string value;
        const std::size_t eq = a.find('=');
        if(eq != std::string::npos) {
          value = a.substr(eq + 1);
          a = a.substr(0, eq);
        }
        if(std::find(flags.begin(), flags.end(), a) != flags.end()) {
          if(eq != std::string::npos) throw Bad_usage("option " + a + " takes no value");
          flags_.push_back(a);
        } else if(std::find(valued.begin(), valued.end(), a) != valued.end()) {
          if(eq == std::string::npos) {
            if(i + 1 >= argc) throw Bad_usage("option " + a + " needs a value");
            value = argv[++i];
          }
          options_.emplace_back(a, value);
        } else {
          throw Bad_usage("unknown option " + a);
        }
      } else {
        positional_.push_back(a);
      }
    }
  }

  bool flag(const std::string& name) const
  {
    return std::find(flags_.begin(), flags_.end(), name) != flags_.end();
  }
  std::vector<std::string> all(const std::string& name) const
  {
    std::vector<std::string> v;
    for(const auto& o : options_)
      if(o.first == name) v.push_back(o.second);
    return v;
  }
  std::string value(const std::string& name, const std::string& fallback = std::string()) const
  {
    const auto v = all(name);
    return v.empty() ? fallback : v.back();
  }
  std::size_t count(const std::string& name, std::size_t fallback) const
  {
    const std::string v = value(name);
    if(v.empty()) return fallback;
    std::size_t used = 0;
    long long n = -1;
    try {
      n = std::stoll(v, &used);
    } catch(const std::exception&) {
      used = 0;
    }
    if(used != v.size() || n < 0) throw Bad_usage("option " + name + " needs a non-negative integer, not '" + v + "'");
    return std::size_t(n);
  }
  const std::vector<std::string>& positional() const { return positional_; }

private:
  static bool is_number(const std::string& s)
  {
    return s.size() > 1 && (std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.');
  }
  std::vector<std::string> positional_, flags_;
  std::vector<std::pair<std::string, std::string>> options_;
};

std::string lower_extension(const fs::path& p)
{
  std::string e = p.extension().string();
  for(char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// Writes through a temporary file in the same folder and renames it at the end, so a failed
// run leaves no half-written output.
void write_atomically(const fs::path& target, const std::function<bool(const fs::path&)>& write)
{
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path tmp = dir / ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) +
                              target.extension().string());
  bool ok = false;
  try {
    ok = write(tmp);
  } catch(...) {
    fs::remove(tmp, ec);
    throw;
  }
  if(!ok) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + target.string());
  }
  fs::rename(tmp, target, ec);
  if(ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + target.string() + ": " + ec.message());
  }
}

void write_text(const fs::path& target, const std::string& text)
{
  write_atomically(target, [&](const fs::path& tmp) {
    std::ofstream os(tmp, std::ios::binary);
    os << text;
    return bool(os.flush());
  });
}

void write_mesh(const fs::path& target, const Mesh& mesh)
{
  const std::string e = lower_extension(target);
  if(e != ".off" && e != ".obj" && e != ".ply")
    throw Bad_usage("output " + target.string() + ": the extension must be .off, .obj or .ply");
  write_atomically(target, [&](const fs::path& tmp) {
    return CGAL::IO::write_polygon_mesh(tmp.string(), mesh, CGAL::parameters::stream_precision(17));
  });
}

Mesh read_input(const std::string& file)
{
  Mesh mesh;
  const QD::Input_report report = QD::read_quad_mesh(file, mesh);
  if(const QD::Input_issue* e = report.first_error()) throw Bad_usage(e->message);
  std::size_t shown = 0;
  for(const QD::Input_issue& w : report.issues) {
    if(w.is_error) continue;
    if(shown++ < 5) std::cerr << "quad_domains: warning: " << w.message << '\n';
  }
  if(shown > 5) std::cerr << "quad_domains: warning: ... and " << shown - 5 << " more warnings\n";
  return mesh;
}

std::string valences_json(const Graph& g)
{
  std::ostringstream os;
  os << '{';
  bool first = true;
  for(const auto& kv : g.singular_valences()) {
    os << (first ? "" : ", ") << '"' << kv.first << "\": " << kv.second;
    first = false;
  }
  os << '}';
  return os.str();
}

// S + A - 2c + 2g bounds the patches of closed meshes only: null (JSON) or "-" elsewhere.
std::string floor_text(const Graph& g, const char* none)
{
  return g.number_of_boundary_loops() == 0 ? std::to_string(g.patch_floor()) : std::string(none);
}

// The paper's Table 1 measures of a quad mesh and its folds.
std::string quality_json(const QD::Quad_mesh_quality& q)
{
  std::ostringstream os;
  os << std::setprecision(10) << "{\"angle_deviation_deg\": " << q.angle_deviation_deg << ", \"edge_ratio\": " << q.edge_ratio
     << ", \"folded_quads\": " << q.folded_quads << ", \"bow_ties\": " << q.bow_ties << "}";
  return os.str();
}

std::string stats_json(const Mesh& mesh, const Graph& g, double seconds)
{
  std::ostringstream os;
  os << "{\n"
     << "  \"vertices\": " << num_vertices(mesh) << ",\n"
     << "  \"faces\": " << num_faces(mesh) << ",\n"
     << "  \"components\": " << g.number_of_components() << ",\n"
     << "  \"boundary_loops\": " << g.number_of_boundary_loops() << ",\n"
     << "  \"genus\": " << g.genus() << ",\n"
     << "  \"singular_nodes\": " << g.number_of_singular_nodes() << ",\n"
     << "  \"singular_valences\": " << valences_json(g) << ",\n"
     << "  \"separatrices\": " << g.number_of_separatrices() << ",\n"
     << "  \"separatrix_length\": " << g.total_separatrix_length() << ",\n"
     << "  \"crossings\": " << g.number_of_crossings() << ",\n"
     << "  \"patches\": " << g.number_of_patches() << ",\n"
     << "  \"rectangular_patches\": " << g.number_of_rectangular_patches() << ",\n"
     << "  \"floor\": " << floor_text(g, "null") << ",\n"
     << "  \"quality\": " << quality_json(QD::measure_quad_mesh(mesh)) << ",\n"
     << "  \"seconds\": {\"extraction\": " << seconds << "}\n"
     << "}\n";
  return os.str();
}

std::string stats_table(const Mesh& mesh, const Graph& g)
{
  std::ostringstream os;
  std::ostringstream val;
  for(const auto& kv : g.singular_valences()) val << " v" << kv.first << ':' << kv.second;
  auto row = [&os](const std::string& name, const std::string& value) {
    os << "  " << std::left << std::setw(26) << name << value << '\n';
  };
  row("vertices", std::to_string(num_vertices(mesh)));
  row("faces", std::to_string(num_faces(mesh)));
  row("components", std::to_string(g.number_of_components()));
  row("boundary loops", std::to_string(g.number_of_boundary_loops()));
  row("genus", std::to_string(g.genus()));
  row("singular nodes", std::to_string(g.number_of_singular_nodes()) + (val.str().empty() ? "" : " (" + val.str().substr(1) + ")"));
  row("separatrices", std::to_string(g.number_of_separatrices()));
  row("separatrix length", std::to_string(g.total_separatrix_length()) + " edges");
  row("crossings", std::to_string(g.number_of_crossings()));
  row("patches", std::to_string(g.number_of_patches()));
  row("rectangular patches", std::to_string(g.number_of_rectangular_patches()));
  row("floor (S + A - 2c + 2g)", floor_text(g, "- (not closed)"));
  return os.str();
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const std::string& single_input(const Arguments& args, const std::string& command)
{
  if(args.positional().size() != 1)
    throw Bad_usage(command + " takes exactly one INPUT file (see quad_domains " + command + " --help)");
  return args.positional().front();
}

int run_stats(const Arguments& args)
{
  const Mesh mesh = read_input(single_input(args, "stats"));
  const auto t0 = std::chrono::steady_clock::now();
  const Graph g = QD::extract_separatrix_graph(mesh);
  const double seconds = seconds_since(t0);
  std::cout << (args.flag("--json") ? stats_json(mesh, g, seconds) : stats_table(mesh, g));
  return 0;
}

fs::path required_output(const Arguments& args, const std::string& command)
{
  const std::string out = args.value("-o");
  if(out.empty()) throw Bad_usage(command + " needs an output: -o FILE (see quad_domains " + command + " --help)");
  return out;
}

void write_graph_obj(const fs::path& out, const Graph& g)
{
  write_atomically(out, [&](const fs::path& tmp) {
    std::ofstream os(tmp);
    return QD::write_separatrices_OBJ(os, g) && bool(os.flush());
  });
}

int run_graph(const Arguments& args)
{
  const std::string& input = single_input(args, "graph");
  const fs::path out = required_output(args, "graph");
  if(lower_extension(out) != ".obj") throw Bad_usage("graph writes OBJ: the output must end in .obj");
  const Mesh mesh = read_input(input);
  const Graph g = QD::extract_separatrix_graph(mesh);
  write_graph_obj(out, g);
  std::cout << "wrote " << g.number_of_separatrices() << " separatrices to " << out.string() << '\n';
  return 0;
}

std::pair<std::size_t, std::size_t> parse_pair(const std::string& s, const std::string& option)
{
  const std::size_t comma = s.find(',');
  try {
    std::size_t a_used = 0, b_used = 0;
    if(comma == std::string::npos) throw std::invalid_argument("no comma");
    const long long a = std::stoll(s.substr(0, comma), &a_used), b = std::stoll(s.substr(comma + 1), &b_used);
    if(a < 0 || b < 0 || a_used != comma || b_used != s.size() - comma - 1) throw std::invalid_argument("bad");
    return {std::size_t(a), std::size_t(b)};
  } catch(const std::exception&) {
    throw Bad_usage(option + " needs I,J (two non-negative integers), not '" + s + "'");
  }
}

int run_generate(const Arguments& args)
{
  if(args.positional().size() != 1) throw Bad_usage("generate takes one KIND: twisted-cube, helical-torus or grid");
  const std::string kind = args.positional().front();
  const fs::path out = required_output(args, "generate");
  Mesh mesh;
  try {
    if(kind == "twisted-cube") {
      QD::make_twisted_cube(args.count("--size", 8), args.count("--twist", 1), mesh);
    } else if(kind == "helical-torus") {
      std::vector<std::pair<std::size_t, std::size_t>> collapses;
      for(const std::string& c : args.all("--collapse")) collapses.push_back(parse_pair(c, "--collapse"));
      if(collapses.empty()) collapses.emplace_back(3, 3);
      QD::make_helical_torus(args.count("--u", 24), args.count("--v", 16), args.count("--shift", 5), collapses, mesh);
    } else if(kind == "grid") {
      std::vector<std::pair<std::size_t, std::size_t>> holes;
      for(const std::string& c : args.all("--hole")) holes.push_back(parse_pair(c, "--hole"));
      if(args.all("--hole").empty()) holes.emplace_back(2, 2);
      QD::make_quad_grid(args.count("--nx", 5), args.count("--ny", 5), holes, mesh);
    } else {
      throw Bad_usage("unknown mesh kind '" + kind + "' (twisted-cube, helical-torus or grid)");
    }
  } catch(const std::invalid_argument& e) {
    throw Bad_usage(e.what());
  }
  write_mesh(out, mesh);
  std::cout << "wrote " << kind << " with " << num_vertices(mesh) << " vertices and " << num_faces(mesh)
            << " quads to " << out.string() << '\n';
  return 0;
}

double real_option(const Arguments& args, const std::string& name, double fallback)
{
  const std::string v = args.value(name);
  if(v.empty()) return fallback;
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch(const std::exception&) {
    used = 0;
  }
  if(used != v.size() || !std::isfinite(x) || x < 0)
    throw Bad_usage("option " + name + " needs a non-negative number, not '" + v + "'");
  return x;
}

std::string counts_json(const QD::Graph_counts& c)
{
  std::ostringstream os;
  os << std::setprecision(10) << "{\"separatrices\": " << c.separatrices << ", \"crossings\": " << c.crossings
     << ", \"patches\": " << c.patches << ", \"rectangular_patches\": " << c.rectangular_patches
     << ", \"energy\": " << c.energy << ", \"drift\": " << c.drift << "}";
  return os.str();
}

struct Simplify_options
{
  double k = 5;
  QD::Feature_handling features = QD::Feature_handling::none;
  double crease_angle = -1; // negative: no crease map
  std::size_t moves_per_cycle = 200;
  double max_class_spread = std::numeric_limits<double>::infinity();
  std::size_t max_moves = std::numeric_limits<std::size_t>::max();
  double time_limit = std::numeric_limits<double>::infinity();
  QD::Opening_scan opening_scan = QD::Opening_scan::restart;
  unsigned threads = std::thread::hardware_concurrency() > 1 ? 2 : 1;
  double edge_length = 0; // 0: the input's mean
  double snap_distance = 1;
  double aspect_weight = QD::default_smoothing_aspect_weight;
  bool quiet = false;
  bool report = false; // also write report.html
  bool unfold = true;  // move samples of folded quads (--no-unfold: keep integer points)
  QD::Sizing_fit sizing = QD::Sizing_fit::shapes;
};

// The fit as --sizing names it.
const char* fit_name(QD::Sizing_fit fit) { return fit == QD::Sizing_fit::shapes ? "shapes" : "lengths"; }

Simplify_options simplify_options(const Arguments& args)
{
  Simplify_options o;
  o.k = real_option(args, "--k", 5);
  const std::string f = args.value("--features", "none");
  if(f == "none") o.features = QD::Feature_handling::none;
  else if(f == "freeze") o.features = QD::Feature_handling::freeze;
  else if(f == "snap") o.features = QD::Feature_handling::snap;
  else throw Bad_usage("--features takes none, freeze or snap, not '" + f + "'");
  o.crease_angle = real_option(args, "--crease-angle", o.features == QD::Feature_handling::none ? -1 : 30);
  if(o.crease_angle > 180) throw Bad_usage("--crease-angle must be between 0 and 180 degrees");
  o.moves_per_cycle = args.count("--moves-per-cycle", o.moves_per_cycle);
  if(args.value("--max-class-spread") != "inf") o.max_class_spread = real_option(args, "--max-class-spread", o.max_class_spread);
  if(!(o.max_class_spread >= 1)) throw Bad_usage("--max-class-spread must be at least 1 (or inf)");
  o.max_moves = args.count("--max-moves", o.max_moves);
  o.time_limit = real_option(args, "--time-limit", o.time_limit);
  const std::string scan = args.value("--opening-scan", "restart");
  if(scan == "restart") o.opening_scan = QD::Opening_scan::restart;
  else if(scan == "resume") o.opening_scan = QD::Opening_scan::resume;
  else throw Bad_usage("--opening-scan takes restart or resume, not '" + scan + "'");
  const std::size_t threads = args.count("--threads", o.threads);
  if(threads < 1 || threads > 2) throw Bad_usage("--threads takes 1 or 2");
  o.threads = unsigned(threads);
  o.edge_length = real_option(args, "--edge-length", 0);
  if(!args.value("--edge-length").empty() && !(o.edge_length > 0)) throw Bad_usage("--edge-length must be positive");
  o.snap_distance = real_option(args, "--snap-distance", o.snap_distance);
  if(!(o.snap_distance >= 0)) throw Bad_usage("--snap-distance must not be negative");
  o.aspect_weight = real_option(args, "--aspect-weight", o.aspect_weight);
  if(!(o.aspect_weight >= 0 && o.aspect_weight <= 1)) throw Bad_usage("--aspect-weight must be between 0 and 1");
  o.unfold = !args.flag("--no-unfold");
  const std::string fit = args.value("--sizing", "shapes");
  if(fit == "shapes") o.sizing = QD::Sizing_fit::shapes;
  else if(fit == "lengths") o.sizing = QD::Sizing_fit::lengths;
  else throw Bad_usage("--sizing takes shapes or lengths, not '" + fit + "'");
  o.quiet = args.flag("--quiet");
  o.report = args.flag("--report");
#ifndef QUAD_DOMAINS_WITH_REPORT
  if(o.report) throw Bad_usage("this build of quad_domains has no report (configure with -DQUAD_DOMAINS_REPORT=ON)");
#endif
  return o;
}

// A colour per patch, spread around the hue circle so that neighbours differ.
CGAL::IO::Color patch_colour(std::size_t p)
{
  const double h = std::fmod(double(p) * 0.618033988749895, 1.0) * 6.0, s = 0.55, v = 0.95;
  const int i = int(h);
  const double f = h - i, a = v * (1 - s), b = v * (1 - s * f), c = v * (1 - s * (1 - f));
  double r = v, g = c, bl = a;
  switch(i % 6) {
  case 1: r = b; g = v; bl = a; break;
  case 2: r = a; g = v; bl = c; break;
  case 3: r = a; g = b; bl = v; break;
  case 4: r = c; g = a; bl = v; break;
  case 5: r = v; g = a; bl = b; break;
  default: break;
  }
  auto u = [](double x) { return static_cast<unsigned char>(std::lround(255 * x)); };
  return CGAL::IO::Color(u(r), u(g), u(bl));
}

void write_patches_ply(const fs::path& target, const Mesh& mesh, const Graph& g)
{
  Mesh copy = mesh;
  if(auto c = copy.property_map<Mesh::Edge_index, bool>("e:crease"); c.second) copy.remove_property_map(c.first);
  auto id = copy.add_property_map<Mesh::Face_index, int>("f:patch", -1).first;
  auto colour = copy.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  for(Mesh::Face_index f : copy.faces()) {
    id[f] = int(g.patch_of_face(f));
    colour[f] = patch_colour(g.patch_of_face(f));
  }
  write_atomically(target, [&](const fs::path& tmp) {
    std::ofstream os(tmp, std::ios::binary);
    return CGAL::IO::write_PLY(os, copy, CGAL::parameters::stream_precision(17)) && bool(os.flush());
  });
}

std::string json_escape(const std::string& text)
{
  std::string out;
  for(char c : text) {
    if(c == '"' || c == '\\') out += '\\';
    if(static_cast<unsigned char>(c) < 0x20) c = ' ';
    out += c;
  }
  return out;
}

// "null", or the named parameter (and tool flag, without "--") that ran out.
std::string budget_json(QD::Budget b)
{
  switch(b) {
  case QD::Budget::max_moves: return "\"max_moves\"";
  case QD::Budget::time_limit: return "\"time_limit\"";
  default: return "null";
  }
}

// Where the layout is strained, computed once per run: per rectangle how far apart its opposite
// sides are on the surface, the largest of those ratios, and how far apart the numbers of input
// edges of tied sides are (1 on the input's own layout: what --max-class-spread bounds).
struct Layout_strain
{
  std::vector<std::array<double, 2>> opposite_side_ratios;
  double largest_opposite_side_ratio = 1;
  double largest_edge_count_spread = 1;
};

Layout_strain layout_strain(const QD::Quad_domain_result<Mesh>& r)
{
  Layout_strain s;
  if(!r.has_domain) return s;
  s.opposite_side_ratios = QD::opposite_side_ratios(r.domain, QD::surface_side_lengths(r.domain, r.simplified_graph));
  for(const auto& pair : s.opposite_side_ratios)
    s.largest_opposite_side_ratio = (std::max)({s.largest_opposite_side_ratio, pair[0], pair[1]});
  for(double spread : QD::class_spreads(r.domain, QD::side_edge_counts(r.domain, r.simplified_graph)))
    s.largest_edge_count_spread = (std::max)(s.largest_edge_count_spread, spread);
  return s;
}

std::string domain_summary_json(const QD::Quad_domain_result<Mesh>& r, const Layout_strain& strain)
{
  if(!r.has_domain) return "{\"built\": false, \"why_not\": \"" + json_escape(r.domain_error) + "\"}";
  std::ostringstream os;
  os << std::setprecision(10) << "{\"built\": true, \"rectangles\": " << r.domain.number_of_rectangles()
     << ", \"side_classes\": " << r.domain.number_of_side_classes() << ", \"scale\": " << r.sizing.scale
     << ", \"sizing\": \"" << fit_name(r.sizing.fit) << "\""
     << ", \"rounding_error\": " << r.sizing.rounding_error << ", \"largest_class_spread\": " << r.sizing.largest_class_spread
     << ", \"largest_opposite_side_ratio\": " << strain.largest_opposite_side_ratio
     << ", \"largest_edge_count_spread\": " << strain.largest_edge_count_spread << "}";
  return os.str();
}

std::string remesh_json(const QD::Quad_domain_result<Mesh>& r)
{
  if(!r.has_domain) return "null";
  const QD::Quad_mesh_quality& q = r.remesh_quality;
  std::ostringstream os;
  os << std::setprecision(10) << "{\"vertices\": " << q.vertices << ", \"faces\": " << q.faces
     << ", \"irregular_vertices\": " << q.irregular_vertices << ", \"angle_deviation_deg\": " << q.angle_deviation_deg
     << ", \"edge_ratio\": " << q.edge_ratio << ", \"folded_quads\": " << q.folded_quads << ", \"bow_ties\": " << q.bow_ties
     << ", \"input\": " << quality_json(r.input_quality)
     << ", \"fallback_rectangles\": " << r.parametrization.fallback_rectangles.size()
     << ", \"grid_rectangles\": " << r.parametrization.grid_rectangles.size()
     << ", \"folded_in_domain\": " << r.remeshing.folded_in_domain << ", \"moved_samples\": " << r.remeshing.moved_samples << ", \"unmapped_samples\": " << r.remeshing.unmapped_samples << ", \"snapped_crease_edges\": " << r.smoothing.snapped_edges << ", \"snap_residual\": " << r.smoothing.snap_residual << "}";
  return os.str();
}

// The rectangles with their integer sizes, corner nodes and the gluing of their sides: side k
// of rectangle r is glued to side "side" of rectangle "rectangle", turned by "quarter_turns"
// (null: on the mesh's boundary).
std::string domain_json(const QD::Quad_domain_result<Mesh>& r, const Layout_strain& strain)
{
  const QD::Quad_domain& d = r.domain;
  const auto& ratios = strain.opposite_side_ratios;
  std::ostringstream os;
  os << "{\n  \"sides\": \"0: (0,0)-(w,0), 1: (w,0)-(w,h), 2: (w,h)-(0,h), 3: (0,h)-(0,0)\",\n  \"rectangles\": [\n";
  for(std::size_t i = 0; i < d.number_of_rectangles(); ++i) {
    const QD::Quad_domain::Rectangle& rect = d.rectangle(i);
    os << "    {\"id\": " << i << ", \"patch\": " << rect.patch << ", \"width\": " << rect.size[0]
       << ", \"height\": " << rect.size[1] << ", \"side_classes\": [" << d.side_class({i, 0}) << ", " << d.side_class({i, 1})
       << "], \"opposite_side_ratios\": [" << ratios[i][0] << ", " << ratios[i][1]
       << "], \"corner_vertices\": [";
    for(unsigned k = 0; k < 4; ++k)
      os << (k ? ", " : "") << r.simplified_graph.indices()(r.simplified_graph.node(rect.corners[k]).vertex);
    os << "], \"glued\": [";
    for(unsigned k = 0; k < 4; ++k) {
      os << (k ? ", " : "");
      if(!d.is_glued({i, k})) os << "null"; // on the mesh's boundary
      else
        os << "{\"rectangle\": " << rect.glued[k].rectangle << ", \"side\": " << rect.glued[k].side
           << ", \"quarter_turns\": " << d.quarter_turns({i, k}) << "}";
    }
    os << "]}" << (i + 1 < d.number_of_rectangles() ? "," : "") << "\n";
  }
  os << "  ],\n  \"side_classes\": [\n";
  for(std::size_t c = 0; c < d.number_of_side_classes(); ++c)
    os << "    {\"id\": " << c << ", \"size\": " << r.sizing.class_sizes[c] << ", \"spread\": " << r.sizing.class_spreads[c] << "}"
       << (c + 1 < d.number_of_side_classes() ? "," : "") << "\n";
  os << "  ]\n}\n";
  return os.str();
}

std::string parametrization_csv(const Mesh& mesh, const QD::Quad_domain_result<Mesh>& r)
{
  std::ostringstream os;
  os << std::setprecision(17) << "vertex,rectangle,u,v\n";
  std::size_t i = 0;
  for(Mesh::Vertex_index v : mesh.vertices()) {
    const QD::Domain_point& p = r.parametrization.vertex_points[r.simplified_graph.indices()(v)];
    os << i++ << ',' << p.rectangle << ',' << p.u << ',' << p.v << '\n';
  }
  return os.str();
}

#ifdef QUAD_DOMAINS_WITH_REPORT
// The report's data: the input with its separatrices before and after, the remesh, the domain
// and the summary numbers.
std::string report_html(const Mesh& mesh, const QD::Quad_domain_result<Mesh>& r, const Layout_strain& strain,
                        const std::string& title, const std::vector<std::pair<std::string, std::string>>& summary)
{
  namespace T = quad_domains_tool;
  auto flatten = [](const Mesh& m, T::Report_mesh& out, auto group) {
    std::vector<std::uint32_t> number(m.number_of_vertices() + m.number_of_removed_vertices(), 0);
    std::uint32_t n = 0;
    for(auto v : m.vertices()) {
      number[std::size_t(v)] = n++;
      for(int k = 0; k < 3; ++k) out.points.push_back(m.point(v)[k]);
    }
    for(auto f : m.faces()) {
      for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) out.quads.push_back(number[std::size_t(v)]);
      out.groups.push_back(std::uint32_t(group(f)));
    }
    return number;
  };
  T::Report_data d;
  d.title = title;
  d.summary = summary;
  const std::vector<std::uint32_t> number =
      flatten(mesh, d.input, [&](Mesh::Face_index f) { return r.simplified_graph.patch_of_face(f); });
  auto chains = [&](const Graph& g, std::vector<std::vector<std::uint32_t>>& out) {
    for(const auto& sep : g.separatrices()) {
      if(sep.halfedges.empty()) continue;
      std::vector<std::uint32_t> c{number[std::size_t(mesh.source(sep.halfedges.front()))]};
      for(auto h : sep.halfedges) c.push_back(number[std::size_t(mesh.target(h))]);
      out.push_back(std::move(c));
    }
  };
  chains(r.initial_graph, d.before);
  chains(r.simplified_graph, d.after);
  if(r.has_domain) {
    const auto rect = r.remesh.property_map<Mesh::Face_index, std::size_t>("f:rectangle").first;
    flatten(r.remesh, d.remesh, [&](Mesh::Face_index f) { return rect[f]; });
    for(std::size_t i = 0; i < r.domain.number_of_rectangles(); ++i) d.rectangles.push_back(r.domain.rectangle(i).size);
    for(const auto& pair : strain.opposite_side_ratios) d.strain.push_back((std::max)(pair[0], pair[1]));
  }
  std::ostringstream os;
  T::write_report_html(os, d);
  return os.str();
}
#endif

// Runs extraction and simplification on `mesh` and writes the outputs of `simplify` into `dir`
// (only once everything is computed, so a failure leaves nothing half-written).
// The graphs of the result refer to `mesh`, which gets an "e:crease" property.
struct Written_run
{
  QD::Quad_domain_result<Mesh> result;
  Layout_strain strain;
};

Written_run simplify_and_write(Mesh& mesh, const Simplify_options& o, const fs::path& dir, double read_seconds,
                               const std::string& title)
{
  const auto t0 = std::chrono::steady_clock::now();
  auto crease = mesh.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  std::size_t crease_edges = 0;
  if(o.crease_angle >= 0) {
    CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, o.crease_angle, crease);
    for(auto e : mesh.edges()) crease_edges += crease[e] ? 1 : 0;
  }
  double last_print = 0;
  const bool quiet = o.quiet;
  auto progress = [&](const QD::Cycle_report& r) {
    if(quiet || r.seconds - last_print < 0.5) return;
    last_print = r.seconds;
    std::cerr << "simplify: " << r.cycle << " cycles, " << r.patches << " patches, " << r.crossings
              << " crossings, energy " << std::fixed << std::setprecision(1) << r.energy;
    if(r.openings > 0) std::cerr << ", opening " << r.openings_tried << "/" << r.openings << " led nowhere";
    std::cerr << ", " << r.seconds << " s\n" << std::defaultfloat;
  };
  // The smoothing runs twice, before and after the domain is sized again from its map (Sec. 4.6),
  // except on a map of grids, which it leaves as it is.
  std::size_t smoothing_run = 0;
  double smoothing_print = -1;
  auto smoothing_progress = [&](const QD::Smoothing_progress& p) {
    if(p.pass == 1) ++smoothing_run, smoothing_print = -1;
    if(quiet || p.seconds - smoothing_print < 0.5) return;
    smoothing_print = p.seconds;
    std::cerr << "smooth (" << (smoothing_run == 1 ? "first" : "after resizing") << "): pass " << p.pass << " of at most "
              << p.passes << ", energy " << std::setprecision(6) << p.energy << ", " << std::fixed << std::setprecision(1)
              << p.seconds << " s\n" << std::defaultfloat;
  };
  const auto np = QD::parameters::drift_weight(o.k)
                      .feature_handling(o.features)
                      .edge_is_constrained_map(crease)
                      .moves_per_cycle(o.moves_per_cycle)
                      .max_class_spread(o.max_class_spread)
                      .max_moves(o.max_moves)
                      .time_limit(o.time_limit)
                      .opening_scan(o.opening_scan)
                      .number_of_threads(o.threads)
                      .target_edge_length(o.edge_length)
                      .snapping_distance(o.snap_distance)
                      .smoothing_aspect_weight(o.aspect_weight)
                      .unfold_quads(o.unfold)
                      .sizing_fit(o.sizing)
                      .progress(std::function<void(const QD::Cycle_report&)>(progress))
                      .smoothing_progress(std::function<void(const QD::Smoothing_progress&)>(smoothing_progress));
  QD::Quad_domain_result<Mesh> r = CGAL::simplify_quad_domain(mesh, np);
  const Layout_strain strain = layout_strain(r);
  const double total = seconds_since(t0) + read_seconds;

  std::size_t frozen = 0;
  for(const auto& s : r.initial_graph.separatrices()) frozen += s.on_crease ? 1 : 0;
  const QD::Simplification_statistics& st = r.simplification;
  std::ostringstream js;
  js << std::setprecision(10) << "{\n"
     << "  \"vertices\": " << num_vertices(mesh) << ",\n"
     << "  \"faces\": " << num_faces(mesh) << ",\n"
     << "  \"singular_nodes\": " << r.initial_graph.number_of_singular_nodes() << ",\n"
     << "  \"genus\": " << r.initial_graph.genus() << ",\n"
     << "  \"components\": " << r.initial_graph.number_of_components() << ",\n"
     << "  \"floor\": " << floor_text(r.initial_graph, "null") << ",\n"
     << "  \"k\": " << o.k << ",\n"
     << "  \"features\": \"" << (o.features == QD::Feature_handling::none ? "none" : o.features == QD::Feature_handling::freeze ? "freeze" : "snap") << "\",\n"
     << "  \"crease_edges\": " << crease_edges << ",\n"
     << "  \"crease_separatrices\": " << frozen << ",\n"
     << "  \"before\": " << counts_json(r.before) << ",\n"
     << "  \"after\": " << counts_json(r.after) << ",\n"
     << "  \"cycles\": " << st.cycles << ",\n"
     << "  \"moves\": " << st.moves << ",\n"
     << "  \"rollbacks\": " << st.rollbacks << ",\n"
     << "  \"failed_openings\": " << st.failed_openings << ",\n"
     << "  \"openings_not_retried\": " << st.openings_not_retried << ",\n"
     << "  \"path_searches\": " << st.path_searches << ",\n"
     << "  \"open_corridors\": " << st.open_corridors << ",\n"
     << "  \"rejected_as_seen\": " << st.rejected_as_seen << ",\n"
     << "  \"cycle_budget_hits\": " << st.cycle_budget_hits << ",\n"
     << "  \"budget_doublings\": " << st.budget_doublings << ",\n"
     << "  \"spread_rejections\": " << st.spread_rejections << ",\n"
     << "  \"class_spread_bound\": " << (std::isfinite(st.class_spread_bound) ? std::to_string(st.class_spread_bound) : "null") << ",\n"
     << "  \"budget_exhausted\": " << (st.budget_exhausted ? "true" : "false") << ",\n"
     << "  \"exhausted_budget\": " << budget_json(st.exhausted_budget) << ",\n"
     << "  \"domain\": " << domain_summary_json(r, strain) << ",\n"
     << "  \"remesh\": " << remesh_json(r) << ",\n"
     << "  \"seconds\": {\"read\": " << read_seconds << ", \"extraction\": " << r.extraction_seconds
     << ", \"simplification\": " << r.simplification_seconds << ", \"domain\": " << r.domain_seconds
     << ", \"parametrization\": " << r.parametrization_seconds << ", \"remesh\": " << r.remesh_seconds
     << ", \"total\": " << total << "}\n"
     << "}\n";
  // "seconds" makes runs differ; everything else is byte-identical for the same input.
  write_graph_obj(dir / "separatrices_before.obj", r.initial_graph);
  write_graph_obj(dir / "separatrices_after.obj", r.simplified_graph);
  write_patches_ply(dir / "patches.ply", mesh, r.simplified_graph);
  if(r.has_domain) {
    write_text(dir / "domain.json", domain_json(r, strain));
    write_text(dir / "parametrization.csv", parametrization_csv(mesh, r));
    write_mesh(dir / "remesh.obj", r.remesh);
  } else {
    // No domain: the folder must not keep those of an earlier run, as if they were this run's.
    std::error_code ec;
    for(const char* name : {"domain.json", "parametrization.csv", "remesh.obj"}) fs::remove(dir / name, ec);
  }
#ifdef QUAD_DOMAINS_WITH_REPORT
  if(o.report) {
    std::vector<std::pair<std::string, std::string>> rows;
    auto num = [](double x, int digits) {
      std::ostringstream s;
      s << std::fixed << std::setprecision(digits) << x;
      return s.str();
    };
    auto pair = [](const std::string& a, const std::string& b) { return a + " \u2192 " + b; };
    rows.push_back({"input", std::to_string(num_vertices(mesh)) + " vertices, " + std::to_string(num_faces(mesh)) + " quads, " +
                                 std::to_string(r.initial_graph.number_of_singular_nodes()) + " singular nodes, genus " +
                                 std::to_string(r.initial_graph.genus())});
    rows.push_back({"patches", pair(std::to_string(r.before.patches), std::to_string(r.after.patches)) +
                                   " (floor " + floor_text(r.initial_graph, "-") + ")"});
    rows.push_back({"crossings", pair(std::to_string(r.before.crossings), std::to_string(r.after.crossings))});
    rows.push_back({"energy (k = " + num(o.k, 1) + ")", pair(num(r.before.energy, 1), num(r.after.energy, 1))});
    rows.push_back({"drift", pair(num(r.before.drift, 1), num(r.after.drift, 1))});
    rows.push_back({"search", std::to_string(st.cycles) + " cycles, " + std::to_string(st.moves) + " moves, " +
                                  std::to_string(st.rollbacks) + " rollbacks"});
    if(r.has_domain) {
      const QD::Quad_mesh_quality& q = r.remesh_quality;
      rows.push_back({"domain", std::to_string(r.domain.number_of_rectangles()) + " rectangles, w = " + num(r.sizing.scale, 4)});
      rows.push_back({"remesh", std::to_string(q.faces) + " quads, " + std::to_string(q.irregular_vertices) +
                                    " irregular vertices, " + std::to_string(q.folded_quads) + " folded"});
      rows.push_back({"right-angle deviation", num(q.angle_deviation_deg, 2) + " degrees"});
      rows.push_back({"edge ratio", num(q.edge_ratio, 3)});
    } else {
      rows.push_back({"domain", "none: " + r.domain_error});
    }
    rows.push_back({"seconds", "extraction " + num(r.extraction_seconds, 2) + ", simplification " + num(r.simplification_seconds, 2) +
                                   ", domain " + num(r.domain_seconds, 2) + ", parametrization " + num(r.parametrization_seconds, 2) +
                                   ", remesh " + num(r.remesh_seconds, 2)});
    write_text(dir / "report.html", report_html(mesh, r, strain, title, rows));
  }
#endif
  write_text(dir / "summary.json", js.str());
  return {std::move(r), strain};
}

std::string before_after_table(const QD::Quad_domain_result<Mesh>& r)
{
  std::ostringstream os;
  auto row = [&os](const std::string& name, const std::string& a, const std::string& b) {
    os << "  " << std::left << std::setw(20) << name << std::right << std::setw(12) << a << std::setw(12) << b << '\n';
  };
  auto num = [](double x) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << x;
    return s.str();
  };
  row("", "before", "after");
  row("separatrices", std::to_string(r.before.separatrices), std::to_string(r.after.separatrices));
  row("crossings", std::to_string(r.before.crossings), std::to_string(r.after.crossings));
  row("patches", std::to_string(r.before.patches), std::to_string(r.after.patches));
  row("rectangular patches", std::to_string(r.before.rectangular_patches), std::to_string(r.after.rectangular_patches));
  row("energy", num(r.before.energy), num(r.after.energy));
  row("drift", num(r.before.drift), num(r.after.drift));
  os << "  floor (S + A - 2c + 2g): " << floor_text(r.initial_graph, "- (not closed)") << ";  cycles " << r.simplification.cycles
     << ", moves " << r.simplification.moves << ", rollbacks " << r.simplification.rollbacks
     << (r.simplification.budget_exhausted ? ", stopped by " + budget_json(r.simplification.exhausted_budget) : std::string())
     << '\n';
  return os.str();
}

std::string remesh_table(const QD::Quad_domain_result<Mesh>& r, const Layout_strain& strain)
{
  std::ostringstream os;
  if(!r.has_domain) {
    os << "  no domain: " << r.domain_error << '\n';
    return os.str();
  }
  const QD::Quad_mesh_quality& q = r.remesh_quality;
  os << "  domain: " << r.domain.number_of_rectangles() << " rectangles; remesh: " << q.faces << " quads, "
     << q.irregular_vertices << " irregular vertices, " << std::fixed << std::setprecision(2) << q.angle_deviation_deg
     << " deg from right angles, edge ratio " << std::setprecision(3) << q.edge_ratio << ", " << q.folded_quads
     << " folded, " << q.bow_ties << " bow ties, " << r.remeshing.folded_in_domain << " folded in the domain ("
     << r.remeshing.moved_samples << " samples moved to unfold quads, " << r.remeshing.unmapped_samples
     << " in no parametrized triangle)\n";
  const QD::Quad_mesh_quality& in = r.input_quality;
  os << "  input: " << std::setprecision(2) << in.angle_deviation_deg << " deg from right angles, edge ratio "
     << std::setprecision(3) << in.edge_ratio << ", " << in.folded_quads << " folded, " << in.bow_ties << " bow ties\n";
  if(!r.parametrization.fallback_rectangles.empty())
    os << "  parametrization: " << r.parametrization.fallback_rectangles.size()
       << " rectangles mapped by Tutte's barycentric map (their mean value map folded)\n";
  if(r.parametrization.grid_rectangles.size() == r.domain.number_of_rectangles())
    os << "  parametrization: every patch is a grid of the input's quads, each mapped by its grid (the input's own map: not smoothed)\n";
  else if(!r.parametrization.grid_rectangles.empty())
    os << "  parametrization: " << r.parametrization.grid_rectangles.size() << " of " << r.domain.number_of_rectangles()
       << " rectangles mapped by their grids of the input's quads (strips of grids that no cycle changed)\n";
  // Sides of one class get one size: lengths far apart there mean a stretched map (Sec. 4.6).
  os << "  sizing: " << fit_name(r.sizing.fit) << ", w = " << std::setprecision(4) << r.sizing.scale << ", side lengths within a class up to "
     << std::setprecision(1) << r.sizing.largest_class_spread << " times apart (in input edges " << strain.largest_edge_count_spread
     << "), opposite sides of a rectangle up to " << strain.largest_opposite_side_ratio;
  if(r.smoothing.snapped_edges > 0)
    os << "; " << r.smoothing.snapped_edges << " crease edges snapped, to within " << std::setprecision(2)
       << r.smoothing.snap_residual << " quads";
  os << '\n';
  return os.str();
}

std::string seconds_line(const QD::Quad_domain_result<Mesh>& r)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << "  seconds: extraction " << r.extraction_seconds << ", simplification "
     << r.simplification_seconds << ", domain " << r.domain_seconds << ", parametrization " << r.parametrization_seconds
     << ", remesh " << r.remesh_seconds << '\n';
  return os.str();
}

int run_simplify(const Arguments& args)
{
  const std::string& input = single_input(args, "simplify");
  const fs::path dir = required_output(args, "simplify");
  const Simplify_options o = simplify_options(args);
  const auto t0 = std::chrono::steady_clock::now();
  Mesh mesh = read_input(input);
  const Written_run run = simplify_and_write(mesh, o, dir, seconds_since(t0), fs::path(input).filename().string());
  const QD::Quad_domain_result<Mesh>& r = run.result;
  std::cout << input << ":\n" << before_after_table(r) << remesh_table(r, run.strain) << seconds_line(r) << "wrote " << dir.string() << "/{summary.json, "
            << "separatrices_before.obj, separatrices_after.obj, patches.ply"
            << (r.has_domain ? ", domain.json, parametrization.csv, remesh.obj" : "") << (o.report ? ", report.html" : "") << "}\n";
  return 0;
}

int run_demo(const Arguments& args)
{
  if(!args.positional().empty()) throw Bad_usage("demo takes no positional argument (see quad_domains demo --help)");
  const fs::path dir = args.value("-o", "out/demo");
  Mesh mesh;
  QD::make_twisted_cube(8, 1, mesh);
  Simplify_options o;
#ifdef QUAD_DOMAINS_WITH_REPORT
  o.report = true;
#endif
  const Written_run run = simplify_and_write(mesh, o, dir, 0, "Twisted cube 8/1 (the demo)");
  const QD::Quad_domain_result<Mesh>& r = run.result;
  write_mesh(dir / "twisted_cube.off", mesh);
  std::cout << "Twisted cube, N = 8, K = 1 (the upper half turned by one grid step, as in the paper's Fig. 4),\n"
            << "8 singularities of valence 3; its separatrix graph simplified (k = 5):\n"
            << before_after_table(r) << remesh_table(r, run.strain) << seconds_line(r) << "wrote " << dir.string()
            << "/{twisted_cube.off, summary.json, separatrices_before.obj, separatrices_after.obj, patches.ply"
            << (r.has_domain ? ", domain.json, parametrization.csv, remesh.obj" : "") << (o.report ? ", report.html" : "") << "}\n";
  return 0;
}

int dispatch(int argc, char** argv)
{
  if(argc < 2) throw Bad_usage("no command (see quad_domains --help)");
  const std::string command = argv[1];
  if(command == "--help" || command == "-h" || command == "help") {
    std::cout << main_help;
    return 0;
  }
  const auto help = command_help.find(command);
  if(help == command_help.end()) throw Bad_usage("unknown command '" + command + "' (see quad_domains --help)");
  for(int i = 2; i < argc; ++i)
    if(std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << help->second;
      return 0;
    }
  if(command == "stats") return run_stats(Arguments(argc, argv, 2, {}, {"--json"}));
  if(command == "graph") return run_graph(Arguments(argc, argv, 2, {"-o"}, {}));
  if(command == "simplify")
    return run_simplify(Arguments(argc, argv, 2,
                                  {"-o", "--k", "--features", "--crease-angle", "--snap-distance", "--moves-per-cycle", "--max-class-spread", "--max-moves",
                                   "--time-limit", "--opening-scan", "--threads", "--edge-length", "--sizing", "--aspect-weight"},
                                  {"--quiet", "--report", "--no-unfold"}));
  if(command == "generate")
    return run_generate(
        Arguments(argc, argv, 2, {"-o", "--size", "--twist", "--u", "--v", "--shift", "--collapse", "--nx", "--ny", "--hole"}, {}));
  return run_demo(Arguments(argc, argv, 2, {"-o"}, {}));
}

} // namespace

int main(int argc, char** argv)
{
  try {
    return dispatch(argc, argv);
  } catch(const Bad_usage& e) {
    std::cerr << "quad_domains: error: " << e.what() << '\n';
    return 2;
  } catch(const std::exception& e) {
    std::cerr << "quad_domains: error: " << e.what() << '\n';
    return 1;
  }
}
