// The `nicemesh` command-line tool.
//
//   nicemesh [mesh] INPUT [-o BASE] [--format LIST] [--max-area A] [--max-size H] [--boundary-only]
//                   [--fine-boundary] [--quiet]
//   nicemesh check DOMAIN BASE [--boundary-only]
//
// Exit status: 0 meshed (or check passed), 1 could not mesh (MeshingError,
// UnsupportedError, internal error) or the checked mesh fails, 2 bad input or
// usage (InputError, bad arguments, unreadable input, unwritable output).
//
// Outputs are written atomically as a set: every file goes to a hidden
// temporary name in the target directory first and is renamed into place only
// after all of them were written, so a failed run never leaves a partial or
// stale-mixed result behind (guarantee G6).
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <nicemesh/nicemesh.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "io/formats.hpp"

namespace {

namespace fs = std::filesystem;

// The project version (CMakeLists.txt `project(nicemesh VERSION ...)`); the
// fallback must be kept in step until the build always passes it in.
#ifdef NICEMESH_VERSION
constexpr const char* kVersion = NICEMESH_VERSION;
#else
constexpr const char* kVersion = "0.1.0";
#endif

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

constexpr const char* kUsage = R"(usage:
  nicemesh [mesh] INPUT [-o BASE] [--format LIST] [--max-area A] [--max-size H]
                  [--boundary-only] [--fine-boundary] [--quiet]
  nicemesh check DOMAIN BASE [--boundary-only]
  nicemesh --help | --version

Meshes the polygonal domain INPUT into a nice triangulation: every angle at
most 90 degrees, no small angles, graded by the local feature size.

INPUT formats (by extension and content): Triangle .poly/.node, CG:SHOP 2025
instance .json, GeoJSON (.geojson/.json), rings .json (earcut style),
poly2tri .dat, JIGSAW .msh, CDT .txt.

mesh options:
  -o, --output BASE   write BASE.node, BASE.ele, BASE.poly and the --format
                      extras. If BASE ends in '/' or names an existing
                      directory, BASE becomes DIR/<input stem>. Without -o,
                      BASE is <input stem> in the current directory (the
                      input's file name without its last extension).
                      An output that would replace INPUT is refused.
  -f, --format LIST   comma-separated extra outputs: node (always written),
                      msh (BASE.msh, gmsh 4.1), msh22 (BASE.v22.msh, gmsh 2.2),
                      vtu (BASE.vtu), svg (BASE.svg), json (BASE.json, quality
                      report), all (every one of them)
  -a, --max-area A    upper bound on triangle areas (positive number)
  -s, --max-size H    upper bound on edge lengths (positive number)
  -b, --boundary-only mesh the rings alone: leave out points that lie on no
                      segment (a CG:SHOP instance's interior points, poly2tri
                      STEINER points) and CG:SHOP additional_constraints, with
                      a warning for each kind; they are not in the mesh.
                      Without it such input is refused as not supported yet
      --fine-boundary the default cells near the boundary (not the coarse
                      ones first, which are tried only without -a and -s)
                      and the smallest cell size near a small feature kept
                      along the boundary for up to 1,000 cells, not 16
                      (more triangles, smallest angles sometimes larger;
                      the report's coarse_cells, vertex_block and
                      crawl_generations say which run made the mesh)
      --interior-fans interior cells with hanging side midpoints fanned from
                      their centre (every interior angle 45 or 90 degrees,
                      two more triangles per such cell, blocks of four
                      cells not joined) instead of the fewest triangles
                      with every angle >= 26.57 degrees
  -q, --quiet         no summary line (warnings are still printed)

check DOMAIN BASE reads DOMAIN and the mesh BASE.node/BASE.ele (BASE.poly if
present), checks it exactly (conforming cover of the domain, non-obtuse) and
prints the report as JSON on stdout. --boundary-only reads DOMAIN as mesh
does with it.

Nothing is written unless the whole run succeeds. Messages go to stderr.

exit status: 0 success; 1 could not mesh (or the checked mesh fails);
2 bad input, bad usage, unreadable input or unwritable output.
)";

// A usage mistake: reported with a hint to --help, exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output file could not be written: exit 2 (the user's -o is unusable).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void print_error(const std::string& message) { std::cerr << "nicemesh: " << message << '\n'; }

// ---------------------------------------------------------------------------
// Arguments.

struct OutputKinds {
  bool msh41 = false;
  bool msh22 = false;
  bool vtu = false;
  bool svg = false;
  bool json = false;
};

struct MeshArgs {
  std::string input;
  std::optional<std::string> output;
  OutputKinds kinds;
  nicemesh::Options options;
  nicemesh::io::ReadOptions read;
  bool quiet = false;
};

// Parses a positive finite number; anything else (trailing junk, nan, inf,
// zero, negative) is a usage error naming the option.
double parse_positive(const std::string& option, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || !std::isfinite(value) ||
      !(value > 0)) {
    throw UsageError(option + " needs a positive finite number, got '" + text + "'");
  }
  return value;
}

OutputKinds parse_formats(const std::string& list) {
  OutputKinds kinds;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    const std::string name =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (name == "node") {
      // Always written.
    } else if (name == "msh") {
      kinds.msh41 = true;
    } else if (name == "msh22") {
      kinds.msh22 = true;
    } else if (name == "vtu") {
      kinds.vtu = true;
    } else if (name == "svg") {
      kinds.svg = true;
    } else if (name == "json") {
      kinds.json = true;
    } else if (name == "all") {
      kinds = OutputKinds{true, true, true, true, true};
    } else {
      throw UsageError("--format: unknown format '" + name +
                       "' (known: node, msh, msh22, vtu, svg, json, all)");
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return kinds;
}

// Splits "--name=value" into name and value; other arguments are unchanged.
std::pair<std::string, std::optional<std::string>> split_inline_value(const std::string& arg) {
  if (arg.rfind("--", 0) == 0) {
    const std::size_t eq = arg.find('=');
    if (eq != std::string::npos) return {arg.substr(0, eq), arg.substr(eq + 1)};
  }
  return {arg, std::nullopt};
}

MeshArgs parse_mesh_args(const std::vector<std::string>& args) {
  MeshArgs parsed;
  bool only_positionals = false;
  std::vector<std::string> positionals;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (only_positionals || args[i].empty() || args[i][0] != '-' || args[i] == "-") {
      positionals.push_back(args[i]);
      continue;
    }
    if (args[i] == "--") {
      only_positionals = true;
      continue;
    }
    auto [name, inline_value] = split_inline_value(args[i]);
    auto value = [&, &name = name, &inline_value = inline_value]() -> std::string {
      if (inline_value) return *inline_value;
      if (i + 1 >= args.size()) throw UsageError(name + " needs a value");
      return args[++i];
    };
    if (name == "-o" || name == "--output") {
      parsed.output = value();
      if (parsed.output->empty()) throw UsageError(name + " needs a non-empty value");
    } else if (name == "-f" || name == "--format") {
      parsed.kinds = parse_formats(value());
    } else if (name == "-a" || name == "--max-area") {
      parsed.options.max_area = parse_positive("--max-area", value());
    } else if (name == "-s" || name == "--max-size") {
      parsed.options.max_size = parse_positive("--max-size", value());
    } else if ((name == "-q" || name == "--quiet") && !inline_value) {
      parsed.quiet = true;
    } else if ((name == "-b" || name == "--boundary-only") && !inline_value) {
      parsed.read.boundary_only = true;
    } else if (name == "--fine-boundary" && !inline_value) {
      parsed.options.grade_boundary = false;
    } else if (name == "--interior-fans" && !inline_value) {
      parsed.options.interior_fans = true;
    } else {
      throw UsageError("unknown option '" + args[i] + "'");
    }
  }
  if (positionals.empty()) throw UsageError("missing INPUT file");
  if (positionals.size() > 1) throw UsageError("more than one INPUT file: '" + positionals[1] + "'");
  parsed.input = positionals[0];
  return parsed;
}

// ---------------------------------------------------------------------------
// Atomic output: every file is written under a temporary name beside its
// final name and renamed into place only when all were written.

class OutputSet {
 public:
  // `base` is the final BASE (a path without extension).
  explicit OutputSet(fs::path base) : base_(std::move(base)) {
    fs::path dir = base_.parent_path();
    temp_base_ = dir / ("." + base_.filename().string() + ".tmp." + std::to_string(::getpid()));
  }
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet() { discard(); }

  // Registers an output with the given suffix (".node", ".v22.msh", ...)
  // and returns the temporary path the writer must write to.
  std::string add(const std::string& suffix) {
    suffixes_.push_back(suffix);
    return temp_path(suffix);
  }
  // The temporary BASE (without suffix), for writers that append suffixes.
  std::string temp_base() const { return temp_base_.string(); }
  std::string final_path(const std::string& suffix) const { return base_.string() + suffix; }

  // Fails early (before meshing) if the outputs cannot go where asked.
  void check_target() const {
    const fs::path dir = base_.parent_path().empty() ? fs::path(".") : base_.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      throw OutputError("output directory '" + dir.string() + "' does not exist or is not a directory");
    }
    if (::access(dir.c_str(), W_OK | X_OK) != 0) {
      throw OutputError("output directory '" + dir.string() + "' is not writable");
    }
    for (const std::string& suffix : suffixes_) {
      if (fs::is_directory(final_path(suffix), ec)) {
        throw OutputError("output '" + final_path(suffix) + "' is a directory");
      }
    }
  }

  // Refuses to replace the input itself (e.g. `nicemesh A.poly` would write
  // A.poly over it): the input would be lost before anyone noticed.
  void check_not_overwriting(const std::string& input) const {
    for (const std::string& suffix : suffixes_) {
      std::error_code ec;
      if (fs::equivalent(input, final_path(suffix), ec)) {
        throw OutputError("output '" + final_path(suffix) +
                          "' would overwrite the input; choose another BASE with -o");
      }
    }
  }

  // Every temporary must exist after the writers ran: a writer that failed
  // to open its file without saying so must not go unnoticed.
  void verify_written() const {
    for (const std::string& suffix : suffixes_) {
      std::error_code ec;
      if (!fs::is_regular_file(temp_path(suffix), ec)) {
        throw OutputError("could not write '" + final_path(suffix) + "'");
      }
    }
  }

  void commit() {
    for (std::size_t k = 0; k < suffixes_.size(); ++k) {
      std::error_code ec;
      fs::rename(temp_path(suffixes_[k]), final_path(suffixes_[k]), ec);
      if (ec) {
        // Undo what was put in place so far: a half-updated set is worse than none.
        for (std::size_t j = 0; j < k; ++j) fs::remove(final_path(suffixes_[j]), ec);
        throw OutputError("could not rename into '" + final_path(suffixes_[k]) + "': " + ec.message());
      }
    }
    suffixes_.clear();
  }

  // Removes every temporary that was not committed (a no-op after commit()).
  void discard() noexcept {
    std::error_code ec;
    for (const std::string& suffix : suffixes_) fs::remove(temp_path(suffix), ec);
    suffixes_.clear();
  }

 private:
  std::string temp_path(const std::string& suffix) const { return temp_base_.string() + suffix; }

  fs::path base_;
  fs::path temp_base_;
  std::vector<std::string> suffixes_;
};

fs::path output_base(const MeshArgs& args) {
  const std::string stem = fs::path(args.input).stem().string();
  if (!args.output) return fs::path(stem);
  const std::string& out = *args.output;
  std::error_code ec;
  if (out.back() == '/' || fs::is_directory(out, ec)) return fs::path(out) / stem;
  return fs::path(out);
}

void require_readable(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw nicemesh::InputError(path + ": no such file");
  if (fs::is_directory(path, ec)) throw nicemesh::InputError(path + ": is a directory, not a file");
  if (::access(path.c_str(), R_OK) != 0) throw nicemesh::InputError(path + ": not readable");
}

std::size_t count_holes(const nicemesh::Domain& domain) {
  if (domain.ring_of_segment.empty()) return domain.holes.size();
  std::set<std::uint32_t> rings(domain.ring_of_segment.begin(), domain.ring_of_segment.end());
  return rings.empty() ? 0 : rings.size() - 1;
}

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << value;
  return out.str();
}

int run_mesh(const MeshArgs& args) {
  OutputSet outputs(output_base(args));
  outputs.add(".node");
  outputs.add(".ele");
  outputs.add(".poly");
  if (args.kinds.msh41) outputs.add(".msh");
  if (args.kinds.msh22) outputs.add(".v22.msh");
  if (args.kinds.vtu) outputs.add(".vtu");
  if (args.kinds.svg) outputs.add(".svg");
  if (args.kinds.json) outputs.add(".json");
  outputs.check_target();
  require_readable(args.input);
  outputs.check_not_overwriting(args.input);

  std::vector<std::string> notes;
  const nicemesh::Domain domain = nicemesh::io::read_domain(args.input, args.read, notes);
  for (const std::string& note : notes) print_error("warning: " + note);

  const auto start = std::chrono::steady_clock::now();
  nicemesh::Result result;
  try {
    result = nicemesh::mesh(domain, args.options);
  } catch (const nicemesh::InputError& e) {
    // Validation errors name indices and coordinates but not the file.
    throw nicemesh::InputError(args.input + ": " + e.what(), e.indices(), e.points());
  } catch (const nicemesh::UnsupportedError& e) {
    throw nicemesh::UnsupportedError(args.input + ": " + e.what());
  } catch (const nicemesh::MeshingError& e) {
    throw nicemesh::MeshingError(args.input + ": " + e.what(), e.where());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // What the reader left out goes into the report's warnings (BASE.json) too.
  result.report.warnings.insert(result.report.warnings.begin(), notes.begin(), notes.end());

  try {
    nicemesh::io::write_triangle(outputs.temp_base(), result.mesh);
    if (args.kinds.msh41) nicemesh::io::write_msh41(outputs.temp_base() + ".msh", result.mesh);
    if (args.kinds.msh22) nicemesh::io::write_msh22(outputs.temp_base() + ".v22.msh", result.mesh);
    if (args.kinds.vtu) nicemesh::io::write_vtu(outputs.temp_base() + ".vtu", result.mesh);
    if (args.kinds.svg) nicemesh::io::write_svg(outputs.temp_base() + ".svg", result.mesh);
    if (args.kinds.json) nicemesh::io::write_report_json(outputs.temp_base() + ".json", result);
    outputs.verify_written();
  } catch (const std::exception& e) {
    throw OutputError(std::string("writing outputs for '") + (outputs.final_path("")) +
                      "' failed: " + e.what());
  }
  outputs.commit();

  // The reader's notes were printed already, before meshing.
  for (std::size_t w = notes.size(); w < result.report.warnings.size(); ++w)
    print_error("warning: " + result.report.warnings[w]);
  if (!args.quiet) {
    const std::size_t holes = count_holes(domain);
    std::cerr << "nicemesh: " << args.input << ": " << domain.points.size() << " vertices, " << holes
              << (holes == 1 ? " hole" : " holes") << " -> " << result.mesh.triangles.size()
              << " triangles, min angle " << fixed(result.report.min_angle_deg, 1) << ", max angle "
              << fixed(result.report.max_angle_deg, 1) << " (" << fixed(seconds, 3) << " s) -> "
              << outputs.final_path(".*") << '\n';
  }
  return kExitOk;
}

int run_check(const std::vector<std::string>& args) {
  std::vector<std::string> positionals;
  nicemesh::io::ReadOptions read;
  for (const std::string& arg : args) {
    if (arg == "-b" || arg == "--boundary-only") {
      read.boundary_only = true;
      continue;
    }
    if (!arg.empty() && arg[0] == '-' && arg != "-") throw UsageError("check: unknown option '" + arg + "'");
    positionals.push_back(arg);
  }
  if (positionals.size() != 2) throw UsageError("check needs exactly two arguments: DOMAIN BASE");
  const std::string& domain_path = positionals[0];
  const std::string& base = positionals[1];
  require_readable(domain_path);
  require_readable(base + ".node");
  require_readable(base + ".ele");
  std::vector<std::string> notes;
  const nicemesh::Domain domain = nicemesh::io::read_domain(domain_path, read, notes);
  for (const std::string& note : notes) print_error("warning: " + note);
  const nicemesh::Mesh mesh = nicemesh::io::read_triangle_mesh(base);
  const nicemesh::CheckReport report = nicemesh::check(domain, mesh);
  const nlohmann::ordered_json json = {
      {"valid", report.valid},
      {"non_obtuse", report.non_obtuse},
      {"vertices", report.vertices},
      {"triangles", report.triangles},
      {"obtuse_triangles", report.obtuse_triangles},
      {"min_angle_deg", report.min_angle_deg},
      {"max_angle_deg", report.max_angle_deg},
      {"angles_over_90", report.angles_over_90},
      {"max_angle_excess_deg", report.max_angle_excess_deg},
      {"boundary_vertices_off_segment", report.boundary_vertices_off_segment},
      {"max_boundary_offset", report.max_boundary_offset},
      {"problems", report.problems},
  };
  std::cout << json.dump(2) << '\n';
  std::cout.flush();
  if (!std::cout) throw OutputError("could not write the report to stdout");
  return report.ok() ? kExitOk : kExitFailed;
}

int run(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("missing INPUT file");
  const std::string& first = args[0];
  if (first == "-h" || first == "--help" || first == "help") {
    std::cout << kUsage;
    return kExitOk;
  }
  if (first == "-V" || first == "--version") {
    std::cout << "nicemesh " << kVersion << '\n';
    return kExitOk;
  }
  for (const std::string& arg : args) {
    if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      return kExitOk;
    }
    if (arg == "--") break;
  }
  if (first == "check") return run_check({args.begin() + 1, args.end()});
  if (first == "mesh") return run_mesh(parse_mesh_args({args.begin() + 1, args.end()}));
  return run_mesh(parse_mesh_args(args));
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return run(args);
  } catch (const UsageError& e) {
    print_error(std::string(e.what()) + " (see 'nicemesh --help')");
    return kExitBadInput;
  } catch (const OutputError& e) {
    print_error(e.what());
    return kExitBadInput;
  } catch (const nicemesh::InputError& e) {
    print_error(e.what());
    return kExitBadInput;
  } catch (const nicemesh::UnsupportedError& e) {
    print_error(std::string("unsupported: ") + e.what());
    return kExitFailed;
  } catch (const nicemesh::MeshingError& e) {
    print_error(std::string("meshing failed: ") + e.what());
    return kExitFailed;
  } catch (const std::bad_alloc&) {
    print_error("internal error: out of memory");
    return kExitFailed;
  } catch (const std::exception& e) {
    print_error(std::string("internal error: ") + e.what());
    return kExitFailed;
  } catch (...) {
    print_error("internal error: unknown exception");
    return kExitFailed;
  }
}
