// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/mcm_family.h"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>

#include "compiler/xml_escape.h"
#include "executor/sim/random.h"

namespace biimaps::executor::sim {

std::string_view FleetKindName(FleetKind kind) {
  switch (kind) {
    case FleetKind::kIdentical:
      return "identical";
    case FleetKind::kRemusNessie:
      return "remus-nessie";
    case FleetKind::kRandom:
      return "random";
    case FleetKind::kAny:
      break;
  }
  return "any";
}

std::optional<FleetKind> ParseFleetKind(std::string_view name) {
  for (FleetKind k : {FleetKind::kIdentical, FleetKind::kRemusNessie,
                      FleetKind::kRandom, FleetKind::kAny}) {
    if (FleetKindName(k) == name) return k;
  }
  return std::nullopt;
}

namespace {

constexpr std::array kParams = {
    McmParamInfo{"--legs", "survey legs", &McmFamilySpec::legs, 1, 2, 60},
    McmParamInfo{"--leg-length", "length of a leg (m)",
                 &McmFamilySpec::leg_length_m, 0.1, 100, 2000},
    McmParamInfo{"--spacing", "distance between legs (m)",
                 &McmFamilySpec::spacing_m, 0.1, 10, 300},
    // A quarter-turn grid: the simulator places mines in the axis-aligned
    // box the tracks span (executor/sim/survey.h), which for a rotated
    // survey reaches past the legs' ends to where only the hop from one
    // leg to the next passes, so only a vehicle flying both in turn finds
    // a mine there -- a bias for fixed scripts that has nothing to do with
    // coordination (docs/experiment.md).
    McmParamInfo{"--heading", "heading of the odd legs (degrees, 0/90/180/270)",
                 &McmFamilySpec::heading_deg, 90, 0, 270},
    McmParamInfo{"--origin-x", "east of the first leg's start (m)",
                 &McmFamilySpec::origin_x_m, 0.1, -10000, 10000},
    McmParamInfo{"--origin-y", "north of the first leg's start (m)",
                 &McmFamilySpec::origin_y_m, 0.1, -10000, 10000},
    McmParamInfo{"--depth", "depth of the legs (m)", &McmFamilySpec::depth_m,
                 0.1, 1, 100},
    McmParamInfo{"--range", "sidescan range on each side (m)",
                 &McmFamilySpec::sidescan_range_m, 0.1, 10, 200},
    McmParamInfo{"--transit-speed", "speed of survey-only vehicles (m/s)",
                 &McmFamilySpec::transit_speed, 0.01, 0.3, 5},
    McmParamInfo{"--hover-speed", "speed of hovering vehicles (m/s)",
                 &McmFamilySpec::hover_speed, 0.01, 0.3, 5},
    McmParamInfo{"--inspect", "time to film a target (s)",
                 &McmFamilySpec::inspect_s, 1, 5, 1800},
};

}  // namespace

std::span<const McmParamInfo> McmFamilyParams() { return kParams; }

std::optional<ParamRange> ParseParamRange(std::string_view text) {
  auto number = [](std::string_view s, double& v) {
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && ec == std::errc() && p == s.data() + s.size() &&
           std::isfinite(v);
  };
  ParamRange r;
  const size_t colon = text.find(':');
  if (colon == std::string_view::npos) {
    if (!number(text, r.lo)) return std::nullopt;
    r.hi = r.lo;
    return r;
  }
  if (!number(text.substr(0, colon), r.lo) ||
      !number(text.substr(colon + 1), r.hi)) {
    return std::nullopt;
  }
  return r;
}

std::string FormatParamRange(ParamRange r) {
  if (r.lo == r.hi) return fmt::format("{:g}", r.lo);
  return fmt::format("{:g}:{:g}", r.lo, r.hi);
}

namespace {

// The grid points k * grid inside [lo, hi]: k from first to last.
struct GridSpan {
  int64_t first = 0;
  int64_t last = -1;
};

GridSpan SpanOf(ParamRange r, double grid) {
  // The tolerance keeps "0.3" (not exactly 3 * 0.1) on the grid.
  return {static_cast<int64_t>(std::ceil(r.lo / grid - 1e-9)),
          static_cast<int64_t>(std::floor(r.hi / grid + 1e-9))};
}

std::optional<std::string> CheckBound(const McmFamilySpec& spec,
                                      const McmParamInfo& b) {
  const ParamRange r = spec.*b.field;
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || r.lo > r.hi) {
    return fmt::format(
        "{}: {:g}:{:g} is not a range (want V or LO:HI with "
        "LO <= HI)",
        b.option, r.lo, r.hi);
  }
  if (r.lo < b.min || r.hi > b.max) {
    return fmt::format("{}: {:g}:{:g} is outside the allowed {:g}..{:g}",
                       b.option, r.lo, r.hi, b.min, b.max);
  }
  const GridSpan span = SpanOf(r, b.grid);
  if (span.first > span.last) {
    return fmt::format("{}: {:g}:{:g} holds no multiple of {:g}", b.option,
                       r.lo, r.hi, b.grid);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> ValidateMcmFamily(const McmFamilySpec& spec) {
  for (const McmParamInfo& b : kParams) {
    if (auto problem = CheckBound(spec, b)) return problem;
  }
  if (spec.fleet_size < 4 || spec.fleet_size > 8) {
    return fmt::format("--fleet-size: {} is outside the allowed 4..8",
                       spec.fleet_size);
  }
  // Neighbouring swaths must meet, or mines fall in the gaps unsurveyed.
  if (spec.spacing_m.hi > 2 * spec.sidescan_range_m.lo) {
    return fmt::format(
        "--spacing: up to {:g} m leaves gaps between swaths when --range is "
        "{:g} m; spacing must be at most twice the smallest range",
        spec.spacing_m.hi, spec.sidescan_range_m.lo);
  }
  return std::nullopt;
}

namespace {

// Exactly one draw per parameter, whether or not its range is fixed, so
// fixing one parameter leaves the others of a seed as they were.
class Drawer {
 public:
  explicit Drawer(uint64_t seed) : rng_(seed, Stream::kPlanFamily) {}

  double On(ParamRange r, double grid) {
    const GridSpan span = SpanOf(r, grid);
    const double u = rng_.Uniform();
    const auto count = static_cast<double>(span.last - span.first + 1);
    const auto k = std::min<int64_t>(
        span.first + static_cast<int64_t>(std::floor(u * count)), span.last);
    return static_cast<double>(k) * grid;
  }
  uint32_t Below(uint32_t n) {
    return std::min<uint32_t>(
        static_cast<uint32_t>(std::floor(rng_.Uniform() * n)), n - 1);
  }
  bool Coin() { return rng_.Chance(0.5); }

 private:
  Rng rng_;
};

std::vector<McmVehicle> DrawFleet(const McmFamilySpec& spec, FleetKind kind,
                                  Drawer& d) {
  std::vector<McmVehicle> fleet(spec.fleet_size);
  const double transit = d.On(spec.transit_speed, 0.01);
  const double hover = d.On(spec.hover_speed, 0.01);
  for (uint32_t i = 0; i < spec.fleet_size; ++i) {
    McmVehicle& v = fleet[i];
    const bool coin = d.Coin();
    const double own_transit = d.On(spec.transit_speed, 0.01);
    const double own_hover = d.On(spec.hover_speed, 0.01);
    if (kind == FleetKind::kIdentical) {
      v = {true, hover};
    } else if (kind == FleetKind::kRemusNessie) {
      v = i % 2 == 1 ? McmVehicle{true, hover} : McmVehicle{false, transit};
    } else {
      v = coin ? McmVehicle{true, own_hover} : McmVehicle{false, own_transit};
    }
  }
  // The first two must include an inspector: a 2-AUV run has to film.
  const uint32_t pick = d.Below(2);
  if (!fleet[0].hover && !fleet[1].hover) fleet[pick] = {true, hover};
  return fleet;
}

}  // namespace

McmPlanParams DrawMcmPlan(const McmFamilySpec& spec, uint64_t seed) {
  Drawer d(seed);
  McmPlanParams p;
  p.seed = seed;
  p.legs = static_cast<uint32_t>(d.On(spec.legs, 1));
  p.leg_length_m = d.On(spec.leg_length_m, 0.1);
  p.spacing_m = d.On(spec.spacing_m, 0.1);
  p.heading_deg = d.On(spec.heading_deg, 90);
  p.origin_x_m = d.On(spec.origin_x_m, 0.1);
  p.origin_y_m = d.On(spec.origin_y_m, 0.1);
  p.depth_m = d.On(spec.depth_m, 0.1);
  p.sidescan_range_m = d.On(spec.sidescan_range_m, 0.1);
  p.inspect_s = d.On(spec.inspect_s, 1);
  const FleetKind drawn =
      std::array{FleetKind::kIdentical, FleetKind::kRemusNessie,
                 FleetKind::kRandom}[d.Below(3)];
  p.fleet = spec.fleet == FleetKind::kAny ? drawn : spec.fleet;
  p.vehicles = DrawFleet(spec, p.fleet, d);
  return p;
}

namespace {

// Metres to the 0.1 m the XML prints, never "-0.0".
std::string Metres(double v) {
  double r = std::round(v * 10) / 10;
  if (r == 0) r = 0;
  return fmt::format("{:.1f}", r);
}

// The survey's frame: `along` the legs at the plan's heading, `right`
// across them (the lawnmower's own convention, executor/cost_model.cc).
struct Frame {
  double ox, oy, ax, ay, rx, ry;
  [[nodiscard]] std::string At(double right, double along) const {
    return fmt::format(R"(x="{}" y="{}")", Metres(ox + rx * right + ax * along),
                       Metres(oy + ry * right + ay * along));
  }
};

Frame FrameOf(const McmPlanParams& p) {
  const double h = p.heading_deg * std::numbers::pi / 180.0;
  return {p.origin_x_m, p.origin_y_m, std::sin(h),
          std::cos(h),  std::cos(h),  -std::sin(h)};
}

std::vector<std::string> VehicleNames(const McmPlanParams& p) {
  std::vector<std::string> names;
  uint32_t remus = 0, nessie = 0;
  for (const McmVehicle& v : p.vehicles) {
    names.push_back(v.hover ? fmt::format("Nessie {}", ++nessie)
                            : fmt::format("REMUS {}", ++remus));
  }
  return names;
}

// What was drawn, for a reader of the file. No "--" (not allowed in an
// XML comment).
void Comment(const McmPlanParams& p, std::string& xml) {
  xml += fmt::format(
      "<!--\n  Generated MCM plan, seed {} (biimaps generate mcm; see\n"
      "  docs/experiment.md, \"A family of generated plans\"). The same\n"
      "  options and seed give the same bytes.\n\n"
      "  Survey: {} legs of {} m, {} m apart, heading {:.0f} degrees, from\n"
      "  ({}, {}) at {} m depth; sidescan range {} m each side. Any\n"
      "  sidescan vehicle may fly any leg; odd legs run along the heading,\n"
      "  even legs back. Each mine found becomes a Target (hover and film\n"
      "  for {:.0f} s) at priority 10, above the legs.\n\n"
      "  Fleet ({}), of which a run takes the first N:\n",
      p.seed, p.legs, Metres(p.leg_length_m), Metres(p.spacing_m),
      p.heading_deg, Metres(p.origin_x_m), Metres(p.origin_y_m),
      Metres(p.depth_m), Metres(p.sidescan_range_m), p.inspect_s,
      FleetKindName(p.fleet));
  const std::vector<std::string> names = VehicleNames(p);
  for (size_t i = 0; i < p.vehicles.size(); ++i) {
    xml +=
        fmt::format("    {:<9} {:.2f} m/s  {}\n", names[i], p.vehicles[i].speed,
                    p.vehicles[i].hover ? "sidescan camera hover" : "sidescan");
  }
  xml += "-->\n";
}

void Preamble(const McmPlanParams& p, const Frame& f, std::string& xml) {
  xml += fmt::format(
      "  <definitions>\n"
      "    <coordinate name=\"recovery\" {} z=\"0\"/>\n"
      "    <coordinate name=\"recoveryTol\" x=\"5\" y=\"5\" z=\"1\"/>\n"
      "  </definitions>\n"
      "  <world>\n"
      "    <variable name=\"battery\" type=\"number\" min=\"0\" max=\"100\" "
      "initial=\"100\"\n              source=\"power\"/>\n"
      "    <variable name=\"leak\" type=\"bool\" initial=\"false\" "
      "source=\"leak-detector\"/>\n"
      "  </world>\n  <fleet>\n",
      f.At(-40, -40));
  const std::vector<std::string> names = VehicleNames(p);
  for (size_t i = 0; i < p.vehicles.size(); ++i) {
    // Two abreast behind the survey's start, as in plans/mcm-4auv.xml.
    const size_t row = i / 2;
    const double right = -30.0 - 10.0 * static_cast<double>(i % 2);
    const double along = -30.0 - 10.0 * static_cast<double>(row);
    xml += fmt::format(
        "    <vehicle name=\"{}\" id=\"{}\" speed=\"{:.2f}\" "
        "capabilities=\"{}\"\n             {} z=\"0\"/>\n",
        names[i], i + 1, p.vehicles[i].speed,
        p.vehicles[i].hover ? "sidescan camera hover" : "sidescan",
        f.At(right, along));
  }
  xml += fmt::format(
      "  </fleet>\n"
      "  <targets max-per-vehicle=\"16\" priority=\"10\">\n"
      "    <goal name=\"Target\"><operation><inspect duration=\"{:.0f}\"/>"
      "</operation></goal>\n"
      "  </targets>\n",
      p.inspect_s);
}

void Legs(const McmPlanParams& p, const Frame& f, std::string& xml) {
  xml += fmt::format(
      "    <goal name=\"Search\">\n"
      "      <operation><sidescan range=\"{}\"/></operation>\n",
      Metres(p.sidescan_range_m));
  for (uint32_t k = 0; k < p.legs; ++k) {
    const bool back = k % 2 == 1;
    const double heading = std::fmod(p.heading_deg + (back ? 180 : 0), 360);
    xml += fmt::format(
        "      <goal name=\"Leg {}\">\n"
        "        <operation>\n"
        "          <lawnmower legs=\"1\" leg-length=\"{}\" "
        "heading=\"{:.0f}\">\n"
        "            <origin {} z=\"{}\"/>\n"
        "          </lawnmower>\n"
        "        </operation>\n"
        "      </goal>\n",
        k + 1, Metres(p.leg_length_m), heading,
        f.At(p.spacing_m * k, back ? p.leg_length_m : 0), Metres(p.depth_m));
  }
  xml += "    </goal>\n";
}

constexpr std::string_view kHandlers =
    "    <goal name=\"Leak\" floating=\"true\" priority=\"10\">\n"
    "      <constraint><var name=\"leak\" op=\"eq\" value=\"true\"/>"
    "</constraint>\n"
    "      <operation><surface/></operation>\n"
    "    </goal>\n"
    "    <goal name=\"Low Battery\" floating=\"true\" priority=\"10\">\n"
    "      <constraint><var name=\"battery\" op=\"lt\" value=\"20\"/>"
    "</constraint>\n"
    "      <operation>\n"
    "        <waypoint>\n"
    "          <request><coordinate ref=\"recovery\"/></request>\n"
    "          <tolerance><coordinate ref=\"recoveryTol\"/></tolerance>\n"
    "        </waypoint>\n"
    "      </operation>\n"
    "    </goal>\n";

}  // namespace

std::string McmPlanXml(const McmPlanParams& params, std::string_view name) {
  const Frame f = FrameOf(params);
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  Comment(params, xml);
  // id-bits 16 as in plans/mcm-4auv.xml: the same status-frame capacity.
  xml += fmt::format("<plan name=\"{}\" format=\"1\" id-bits=\"16\">\n",
                     EscapeXml(name));
  Preamble(params, f, xml);
  xml += "  <goal name=\"Mission\">\n";
  Legs(params, f, xml);
  xml += kHandlers;
  xml += "  </goal>\n</plan>\n";
  return xml;
}

uint64_t FamilyMemberSeed(uint64_t family_seed, uint32_t index) {
  return Mix64(Mix64(family_seed) ^ (uint64_t{index} + 1)) >> 1;
}

std::string FamilyMemberName(uint64_t family_seed, uint32_t index) {
  return fmt::format("mcm-{}-{:03}", family_seed, index);
}

std::string SeededPlanName(uint64_t seed) {
  return fmt::format("mcm-seed-{}", seed);
}

}  // namespace biimaps::executor::sim
