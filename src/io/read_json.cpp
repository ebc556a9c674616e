// JSON inputs: CG:SHOP 2025 instances, GeoJSON polygons, earcut-style rings.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/predicates.hpp"
#include "io/read_common.hpp"

namespace nicemesh::io::detail {
namespace {

using nlohmann::json;

[[noreturn]] void fail_at(const std::string& file, const std::string& json_path, const std::string& what) {
  throw InputError(file + ": " + what + " at JSON path " + (json_path.empty() ? "/" : json_path));
}

std::string type_name(const json& value) { return value.type_name(); }

double number_at(const std::string& file, const json& value, const std::string& json_path) {
  if (!value.is_number()) fail_at(file, json_path, "expected a number, found " + type_name(value));
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail_at(file, json_path, "coordinate is not finite");
  return v;
}

const json& member(const std::string& file, const json& object, const char* key,
                   const std::string& json_path) {
  const auto it = object.find(key);
  if (it == object.end()) fail_at(file, json_path, std::string("missing member \"") + key + "\"");
  return *it;
}

const json& array_member(const std::string& file, const json& object, const char* key,
                         const std::string& json_path) {
  const json& value = member(file, object, key, json_path);
  if (!value.is_array()) fail_at(file, json_path + "/" + key, "expected an array, found " + type_name(value));
  return value;
}

// A ring [[x, y], ...]; further coordinates (z) are ignored.
std::vector<Point> read_ring(const std::string& file, const json& ring, const std::string& json_path) {
  if (!ring.is_array())
    fail_at(file, json_path, "expected a ring (array of [x, y]), found " + type_name(ring));
  if (ring.empty()) fail_at(file, json_path, "ring has no vertices");
  std::vector<Point> points;
  points.reserve(ring.size());
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const std::string at = json_path + "/" + std::to_string(k);
    const json& xy = ring[k];
    if (!xy.is_array() || xy.size() < 2) fail_at(file, at, "expected a position [x, y], found " + xy.dump());
    points.push_back({number_at(file, xy[0], at + "/0"), number_at(file, xy[1], at + "/1")});
  }
  return points;
}

// A polygon [outer, hole, ...] appended to rings.
void read_polygon(const std::string& file, const json& polygon, const std::string& json_path,
                  std::vector<std::vector<std::vector<Point>>>& polygons) {
  if (!polygon.is_array()) fail_at(file, json_path, "expected polygon coordinates (array of rings)");
  if (polygon.empty()) fail_at(file, json_path, "polygon has no rings");
  std::vector<std::vector<Point>> rings;
  for (std::size_t r = 0; r < polygon.size(); ++r) {
    rings.push_back(read_ring(file, polygon[r], json_path + "/" + std::to_string(r)));
  }
  polygons.push_back(std::move(rings));
}

void read_geojson(const std::string& file, const json& object, const std::string& json_path,
                  std::vector<std::vector<std::vector<Point>>>& polygons) {
  if (!object.is_object()) fail_at(file, json_path, "expected a GeoJSON object, found " + type_name(object));
  const json& type = member(file, object, "type", json_path);
  if (!type.is_string()) fail_at(file, json_path + "/type", "expected a string");
  const std::string name = type.get<std::string>();
  if (name == "Polygon") {
    read_polygon(file, array_member(file, object, "coordinates", json_path), json_path + "/coordinates",
                 polygons);
  } else if (name == "MultiPolygon") {
    const json& coordinates = array_member(file, object, "coordinates", json_path);
    for (std::size_t k = 0; k < coordinates.size(); ++k) {
      read_polygon(file, coordinates[k], json_path + "/coordinates/" + std::to_string(k), polygons);
    }
  } else if (name == "Feature") {
    const json& geometry = member(file, object, "geometry", json_path);
    if (geometry.is_null()) fail_at(file, json_path + "/geometry", "Feature has no geometry (null)");
    read_geojson(file, geometry, json_path + "/geometry", polygons);
  } else if (name == "FeatureCollection") {
    const json& features = array_member(file, object, "features", json_path);
    for (std::size_t k = 0; k < features.size(); ++k) {
      read_geojson(file, features[k], json_path + "/features/" + std::to_string(k), polygons);
    }
  } else if (name == "GeometryCollection") {
    const json& geometries = array_member(file, object, "geometries", json_path);
    for (std::size_t k = 0; k < geometries.size(); ++k) {
      read_geojson(file, geometries[k], json_path + "/geometries/" + std::to_string(k), polygons);
    }
  } else {
    fail_at(file, json_path + "/type",
            "GeoJSON type \"" + name +
                "\" is not a polygon (expected Polygon, MultiPolygon, Feature or FeatureCollection)");
  }
}

Domain domain_of_polygons(const std::string& file,
                          const std::vector<std::vector<std::vector<Point>>>& polygons) {
  if (polygons.empty()) fail_at(file, "", "no polygons found");
  std::vector<std::vector<Point>> rings;
  for (const auto& polygon : polygons) rings.insert(rings.end(), polygon.begin(), polygon.end());
  Domain domain = Domain::from_rings(rings);
  // Several polygons: which ring is a hole of which outer ring follows from
  // nesting, so the rings are handed over as a PSLG (markers stay ring + 1).
  if (polygons.size() > 1) domain.ring_of_segment.clear();
  return domain;
}

std::uint32_t index_at(const std::string& file, const json& value, const std::string& json_path,
                       std::size_t size) {
  if (!value.is_number_integer()) fail_at(file, json_path, "expected a point index, found " + value.dump());
  const long long index = value.get<long long>();
  if (index < 0 || static_cast<std::size_t>(index) >= size) {
    fail_at(file, json_path,
            "point index " + std::to_string(index) + " out of range (" + std::to_string(size) + " points)");
  }
  return static_cast<std::uint32_t>(index);
}

Domain read_cgshop(const std::string& file, const json& object, const ReadOptions& options,
                   std::vector<std::string>& notes) {
  const json& xs = array_member(file, object, "points_x", "");
  const json& ys = array_member(file, object, "points_y", "");
  if (xs.size() != ys.size()) {
    fail_at(file, "/points_y",
            "points_x has " + std::to_string(xs.size()) + " entries but points_y has " +
                std::to_string(ys.size()));
  }
  Domain domain;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    domain.points.push_back({number_at(file, xs[i], "/points_x/" + std::to_string(i)),
                             number_at(file, ys[i], "/points_y/" + std::to_string(i))});
  }
  const json& boundary = array_member(file, object, "region_boundary", "");
  std::vector<std::uint32_t> ring;
  std::vector<bool> on_ring(domain.points.size(), false);
  for (std::size_t k = 0; k < boundary.size(); ++k) {
    ring.push_back(
        index_at(file, boundary[k], "/region_boundary/" + std::to_string(k), domain.points.size()));
    on_ring[ring.back()] = true;
  }
  if (ring.empty()) fail_at(file, "/region_boundary", "the region boundary is empty");
  const auto constraints_it = object.find("additional_constraints");
  if (constraints_it != object.end()) {
    const json& constraints = *constraints_it;
    if (!constraints.is_array()) fail_at(file, "/additional_constraints", "expected an array");
    for (std::size_t k = 0; k < constraints.size(); ++k) {
      const std::string at = "/additional_constraints/" + std::to_string(k);
      if (!constraints[k].is_array() || constraints[k].size() != 2)
        fail_at(file, at, "expected a pair [i, j]");
      index_at(file, constraints[k][0], at + "/0", domain.points.size());
      index_at(file, constraints[k][1], at + "/1", domain.points.size());
    }
    if (!constraints.empty() && options.boundary_only) {
      notes.push_back(file + ": left out the instance's " + std::to_string(constraints.size()) +
                      " additional constraints (--boundary-only)");
    } else if (!constraints.empty()) {
      throw UnsupportedError(file + ": the instance has " + std::to_string(constraints.size()) +
                             " additional constraints; interior constraints are not supported yet "
                             "(--boundary-only meshes the region boundary alone)");
    }
  }

  // Points not listed in region_boundary: those exactly on a boundary edge are
  // boundary vertices (inserted into the ring in order along the edge); any
  // other is an interior point.
  const std::size_t n = ring.size();
  std::vector<std::vector<std::uint32_t>> inserted(n);
  std::vector<std::uint32_t> interior;
  for (std::uint32_t i = 0; i < domain.points.size(); ++i) {
    if (on_ring[i]) continue;
    const Point& p = domain.points[i];
    bool placed = false;
    for (std::size_t k = 0; k < n && !placed; ++k) {
      const Point& a = domain.points[ring[k]];
      const Point& b = domain.points[ring[(k + 1) % n]];
      if (geometry::on_segment(p, a, b)) {
        inserted[k].push_back(i);
        placed = true;
      }
    }
    if (!placed) interior.push_back(i);
  }
  // Boundary only: they stay unused, and read_domain drops them.
  if (!interior.empty() && !options.boundary_only) {
    const Point& p = domain.points[interior.front()];
    throw UnsupportedError(file + ": " + std::to_string(interior.size()) +
                           " points lie strictly inside or outside the region boundary (the first is point " +
                           std::to_string(interior.front()) + " " + format_point(p) +
                           "); interior points not supported yet (--boundary-only meshes the region "
                           "boundary alone)");
  }
  std::vector<std::uint32_t> full_ring;
  for (std::size_t k = 0; k < n; ++k) {
    full_ring.push_back(ring[k]);
    const Point a = domain.points[ring[k]];
    std::vector<std::uint32_t>& extra = inserted[k];
    // Collinear with the edge, so the squared distance from its start orders
    // them exactly.
    std::sort(extra.begin(), extra.end(), [&](std::uint32_t u, std::uint32_t v) {
      const int c = geometry::compare_squared_distance(domain.points[u], a, domain.points[v], a);
      return c < 0 || (c == 0 && u < v);
    });
    full_ring.insert(full_ring.end(), extra.begin(), extra.end());
  }
  for (std::size_t k = 0; k < full_ring.size(); ++k) {
    domain.segments.push_back({full_ring[k], full_ring[(k + 1) % full_ring.size()], 1});
    domain.ring_of_segment.push_back(0);
  }
  return domain;
}

}  // namespace

Domain read_json(const std::string& path, const ReadOptions& options, std::vector<std::string>& notes) {
  const std::string text = read_file_text(path);
  if (std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c) != 0; })) {
    fail(path, 0, "the file is empty");
  }
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& e) {
    // Line and column from the byte offset nlohmann reports.
    const std::size_t offset = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    const std::size_t line =
        1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + offset, '\n'));
    const std::size_t line_start = text.rfind('\n', offset == 0 ? 0 : offset - 1);
    const std::size_t column = offset - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
    fail(path, line, "JSON syntax error at column " + std::to_string(column) + ": " + e.what());
  } catch (const json::exception& e) {
    // E.g. a number too large for a double ("number overflow parsing ...").
    fail(path, 0, std::string("invalid JSON: ") + e.what());
  }
  if (document.is_array()) {
    // earcut-style: [[[x, y], ...], ...], ring 0 outer, further rings holes.
    std::vector<std::vector<std::vector<Point>>> polygons;
    read_polygon(path, document, "", polygons);
    return domain_of_polygons(path, polygons);
  }
  if (!document.is_object()) {
    fail_at(path, "", "expected a JSON object or array, found " + type_name(document));
  }
  if (document.contains("points_x") || document.contains("region_boundary"))
    return read_cgshop(path, document, options, notes);
  if (document.contains("type")) {
    std::vector<std::vector<std::vector<Point>>> polygons;
    read_geojson(path, document, "", polygons);
    return domain_of_polygons(path, polygons);
  }
  fail_at(
      path, "",
      "unrecognised JSON input: expected a CG:SHOP instance (points_x, points_y, region_boundary), a GeoJSON "
      "Polygon/MultiPolygon/Feature/FeatureCollection or an array of rings");
}

}  // namespace nicemesh::io::detail
