// Readers and writers of the file formats (see README "Formats").
#pragma once

#include <nicemesh/nicemesh.hpp>

#include <string>
#include <vector>

namespace nicemesh::io {

// Reads a domain from a file; the format is chosen by extension and content:
// .poly/.node (Triangle), .json (CG:SHOP 2025 instance, GeoJSON, earcut-style
// rings), .geojson, .dat (poly2tri), .msh (JIGSAW), .txt (CDT). Throws
// InputError (with the file name and line or JSON path) on any problem;
// UnsupportedError for valid content beyond the engine (e.g. CG:SHOP
// additional_constraints).
Domain read_domain(const std::string& path);

// What read_domain may leave out.
struct ReadOptions {
  // The boundary alone (the CLI's --boundary-only): points that lie on no
  // segment (a CG:SHOP instance's points inside or outside its region
  // boundary, poly2tri STEINER points, isolated points of a PSLG) and a
  // CG:SHOP instance's additional_constraints are left out, and each kind
  // left out is named in a note. The mesh then has none of them as vertices
  // or edges (so it is no CG:SHOP solution). Off (the default), they are
  // UnsupportedError: the engine cannot make them mesh vertices or edges
  // yet. Points on a segment that is not theirs stay (validation rejects
  // them as T-junctions), as do interior segments of a PSLG.
  bool boundary_only = false;
};

// read_domain with options; `notes` gets one line per kind of thing left
// out (empty if nothing was), each naming the file, for the caller to show
// as warnings.
Domain read_domain(const std::string& path, const ReadOptions& options, std::vector<std::string>& notes);

// Every writer writes to exactly the path given (the CLI takes care of
// temporary names and renaming). Coordinates are written with 17
// significant digits so that they read back bit-for-bit.
void write_triangle(const std::string& base, const Mesh& mesh);  // BASE.node .ele .poly
void write_msh41(const std::string& path, const Mesh& mesh);
void write_msh22(const std::string& path, const Mesh& mesh);
void write_vtu(const std::string& path, const Mesh& mesh);
void write_svg(const std::string& path, const Mesh& mesh);
void write_report_json(const std::string& path, const Result& result);

// Reads a mesh written by write_triangle (BASE.node + BASE.ele, BASE.poly if
// present for the boundary markers). Used by `nicemesh check`.
Mesh read_triangle_mesh(const std::string& base);

}  // namespace nicemesh::io
