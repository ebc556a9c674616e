// The JSON quality report.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/formats.hpp"

namespace nicemesh::io {

void write_report_json(const std::string& path, const Result& result) {
  const QualityReport& report = result.report;
  nlohmann::ordered_json json;
  json["vertices"] = report.vertices;
  json["triangles"] = report.triangles;
  json["steiner_points"] = report.steiner_points;
  json["min_angle_deg"] = report.min_angle_deg;
  json["max_angle_deg"] = report.max_angle_deg;
  json["min_steiner_angle_deg"] = report.min_steiner_angle_deg;
  json["angle_histogram"] = {{"bin_width_deg", 5}, {"counts", report.angle_histogram}};
  json["crawl_generations"] = report.crawl_generations;
  json["coarse_cells"] = report.coarse_cells;
  json["vertex_block"] = report.vertex_block;
  // A stage may be timed in several pieces: the pieces add up.
  nlohmann::ordered_json stages = nlohmann::ordered_json::object();
  for (const StageTime& stage : report.stage_seconds) {
    const double before = stages.contains(stage.stage) ? stages[stage.stage].get<double>() : 0.0;
    stages[stage.stage] = before + stage.seconds;
  }
  json["stage_seconds"] = stages;
  json["warnings"] = report.warnings;

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot open '" + path + "' for writing: " + std::strerror(errno));
  out << json.dump(2) << '\n';
  out.close();
  if (!out) throw Error("error writing '" + path + "'");
}

}  // namespace nicemesh::io
