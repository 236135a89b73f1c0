// quad_domains: the command-line tool of the Quad_domains package.
//
// Exit codes: 0 success, 1 failure (e.g. an output cannot be written), 2 bad input or usage;
// every error is one line on stderr.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>
#include <CGAL/Quad_domains/write_separatrices_OBJ.h>

#include <algorithm>
#include <cctype>
#include <chrono>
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
    "  generate KIND [ARGS] -o FILE  write a procedural quad mesh (twisted-cube, helical-torus)\n"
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
     "  vertex inside) and the floor S - 2c + 2g.\n"
     "  --json   print one JSON object instead of a table\n"},
    {"graph",
     "usage: quad_domains graph INPUT -o FILE.obj\n"
     "  Writes the input's vertices as 'v' lines in input order, then one 'l' line per\n"
     "  separatrix with its 1-based vertex indices from one port to the other.\n"
     "  -o FILE.obj   output file (required)\n"},
    {"generate",
     "usage: quad_domains generate KIND [ARGS] -o FILE\n"
     "  twisted-cube [--size N] [--twist K]\n"
     "      surface of an N x N x N grid cube, upper half turned by K grid steps along the belt\n"
     "      (defaults: N = 8, K = 1); 8 singularities of valence 3\n"
     "  helical-torus [--u U] [--v V] [--shift S] [--collapse I,J ...]\n"
     "      U x V torus grid whose rows wrap with a shift of S rows; each --collapse I,J merges\n"
     "      the diagonal of quad (I, J) (valence 6 plus two of valence 3)\n"
     "      (defaults: U = 24, V = 16, S = 5, one collapse at 3,3)\n"
     "  -o FILE   output mesh, OFF, OBJ or PLY by extension (required)\n"},
    {"demo",
     "usage: quad_domains demo [-o DIR]\n"
     "  Generates a twisted cube (N = 8, K = 1), extracts its separatrix graph and writes\n"
     "  DIR/twisted_cube.off, DIR/separatrices.obj and DIR/stats.json (default DIR: out/demo).\n"},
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
     << "  \"floor\": " << g.patch_floor() << ",\n"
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
    os << "  " << std::left << std::setw(22) << name << value << '\n';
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
  row("floor (S - 2c + 2g)", std::to_string(g.patch_floor()));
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

std::pair<std::size_t, std::size_t> parse_pair(const std::string& s)
{
  const std::size_t comma = s.find(',');
  try {
    std::size_t a_used = 0, b_used = 0;
    if(comma == std::string::npos) throw std::invalid_argument("no comma");
    const long long a = std::stoll(s.substr(0, comma), &a_used), b = std::stoll(s.substr(comma + 1), &b_used);
    if(a < 0 || b < 0 || a_used != comma || b_used != s.size() - comma - 1) throw std::invalid_argument("bad");
    return {std::size_t(a), std::size_t(b)};
  } catch(const std::exception&) {
    throw Bad_usage("--collapse needs I,J (two non-negative integers), not '" + s + "'");
  }
}

int run_generate(const Arguments& args)
{
  if(args.positional().size() != 1) throw Bad_usage("generate takes one KIND: twisted-cube or helical-torus");
  const std::string kind = args.positional().front();
  const fs::path out = required_output(args, "generate");
  Mesh mesh;
  try {
    if(kind == "twisted-cube") {
      QD::make_twisted_cube(args.count("--size", 8), args.count("--twist", 1), mesh);
    } else if(kind == "helical-torus") {
      std::vector<std::pair<std::size_t, std::size_t>> collapses;
      for(const std::string& c : args.all("--collapse")) collapses.push_back(parse_pair(c));
      if(collapses.empty()) collapses.emplace_back(3, 3);
      QD::make_helical_torus(args.count("--u", 24), args.count("--v", 16), args.count("--shift", 5), collapses, mesh);
    } else {
      throw Bad_usage("unknown mesh kind '" + kind + "' (twisted-cube or helical-torus)");
    }
  } catch(const std::invalid_argument& e) {
    throw Bad_usage(e.what());
  }
  write_mesh(out, mesh);
  std::cout << "wrote " << kind << " with " << num_vertices(mesh) << " vertices and " << num_faces(mesh)
            << " quads to " << out.string() << '\n';
  return 0;
}

int run_demo(const Arguments& args)
{
  if(!args.positional().empty()) throw Bad_usage("demo takes no positional argument (see quad_domains demo --help)");
  const fs::path dir = args.value("-o", "out/demo");
  Mesh mesh;
  QD::make_twisted_cube(8, 1, mesh);
  const auto t0 = std::chrono::steady_clock::now();
  const Graph g = QD::extract_separatrix_graph(mesh);
  const double seconds = seconds_since(t0);
  write_mesh(dir / "twisted_cube.off", mesh);
  write_graph_obj(dir / "separatrices.obj", g);
  write_text(dir / "stats.json", stats_json(mesh, g, seconds));
  std::cout << "Twisted cube, N = 8, K = 1 (the upper half turned by one grid step):\n"
            << stats_table(mesh, g) << "  " << std::left << std::setw(22) << "extraction" << std::fixed
            << std::setprecision(2) << seconds * 1000 << " ms\n"
            << "wrote " << (dir / "twisted_cube.off").string() << ", " << (dir / "separatrices.obj").string()
            << ", " << (dir / "stats.json").string() << '\n';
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
  if(command == "generate")
    return run_generate(Arguments(argc, argv, 2, {"-o", "--size", "--twist", "--u", "--v", "--shift", "--collapse"}, {}));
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
