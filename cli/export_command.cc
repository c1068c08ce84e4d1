// SPDX-License-Identifier: Apache-2.0
// `biimaps export PLAN --format geojson|kml [-o FILE] [--origin LAT,LON]`:
// the plan's geometry for GIS tools (docs/cli.md, "biimaps export"), from
// gis/geo_export.h. Also the sim command's --track option.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "cli/command.h"
#include "cli/sim_plan_io.h"
#include "cli/sim_track_io.h"
#include "compiler/atomic_file.h"
#include "gis/geo_export.h"

namespace biimaps::cli {
namespace {

struct ExportCommandOptions {
  std::string plan;
  std::string format = "geojson";
  std::string output = "-";
  std::string origin;  // LAT,LON
};

// The text to `path` ("-": stdout), atomically: an error leaves no file.
int WriteExport(const std::string& path, const std::string& text,
                const Io& io) {
  if (path == "-") {
    io.out << text;
    return kExitOk;
  }
  if (Status written = WriteFileAtomically(path, text); !written.ok()) {
    io.err << "error: " << written.message() << '\n';
    return kExitUsage;
  }
  return kExitOk;
}

std::optional<GeoFrame> FrameForExport(const Plan& plan,
                                       const std::string& origin_text,
                                       const Io& io) {
  std::optional<GeoPoint> origin;
  if (!origin_text.empty() && !(origin = gis::ParseLatLon(origin_text))) {
    io.err << "error: --origin wants LAT,LON in decimal degrees, got '"
           << origin_text << "'\n";
    return std::nullopt;
  }
  StatusOr<GeoFrame> frame = gis::ExportFrame(plan, origin);
  if (!frame.ok()) {
    io.err << "error: " << frame.status().message() << '\n';
    return std::nullopt;
  }
  return *frame;
}

int RunExport(const ExportCommandOptions& o, const Io& io) {
  SimPlan loaded = LoadSimPlan(o.plan, {}, io);
  if (!loaded.plan) return loaded.exit_code;
  std::optional<GeoFrame> frame = FrameForExport(*loaded.plan, o.origin, io);
  if (!frame) return kExitUsage;
  return WriteExport(o.output,
                     gis::ExportPlanGeometry(*loaded.plan, *frame,
                                             *gis::ParseGisFormat(o.format)),
                     io);
}

}  // namespace

int WriteTrackFile(const std::string& path, const Plan& plan,
                   const executor::sim::RunResult& run, const Io& io) {
  if (path.empty()) return kExitOk;
  std::optional<GeoFrame> frame = FrameForExport(plan, "", io);
  if (!frame) return kExitUsage;
  return WriteExport(path, gis::ExportTracks(plan, run, *frame), io);
}

void AddTrackOption(CLI::App& sub, std::string& path) {
  sub.add_option("--track", path,
                 "write each vehicle's track with times to FILE as GeoJSON "
                 "(needs a plan with a <geo-origin>)")
      ->type_name("FILE.geojson");
}

RunFn SetupExport(CLI::App& sub) {
  auto o = std::make_shared<ExportCommandOptions>();
  sub.add_option("plan", o->plan, "plan to export (XML or compiled .bpl)")
      ->required()
      ->type_name("PLAN");
  sub.add_option("--format", o->format, "output format")
      ->check(CLI::IsMember({"geojson", "kml"}))
      ->capture_default_str();
  sub.add_option("-o,--output", o->output, "output file, or '-' for stdout")
      ->capture_default_str()
      ->type_name("FILE");
  sub.add_option("--origin", o->origin,
                 "anchor a plan without <geo-origin>: local x = y = 0 at "
                 "this WGS84 latitude and longitude")
      ->type_name("LAT,LON");
  return [o](const Io& io) { return RunExport(*o, io); };
}

}  // namespace biimaps::cli
